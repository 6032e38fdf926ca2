#!/usr/bin/python3
"""The link graph against the include graph: each library links exactly the libraries whose headers it
includes, directly, and what it includes is reachable through what it links.

A header belongs to the library whose sources are in its folder. Usage:
  check_layers.py SOURCE_ROOT LAYERS.tsv     (the build writes LAYERS.tsv: target, folder, sources, links)
  check_layers.py --self-test                (the check fails on a graph that breaks each rule)
"""
import os
import re
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def read_layers(path):
    targets = {}
    with open(path) as f:
        for line in f:
            if not line.strip():
                continue
            name, folder, sources, links = (line.rstrip("\n").split("\t") + [""] * 4)[:4]
            srcs = [s if os.path.isabs(s) else os.path.join(folder, s) for s in sources.split(";") if s]
            srcs = [os.path.normpath(s) for s in srcs if s.endswith((".cpp", ".h", ".inc"))]
            targets[name] = {"sources": srcs, "links": [l for l in links.split(";") if l]}
    return targets


def check(root, targets):
    """Returns the list of violations (one line each)."""
    root = os.path.normpath(root)
    owner = {}  # folder (relative to root) -> library
    for name, t in targets.items():
        for s in t["sources"]:
            rel = os.path.relpath(os.path.dirname(s), root)
            if owner.get(rel, name) != name and not name.startswith("exe:"):
                return [f"folder {rel}/ holds sources of both {owner[rel]} and {name}"]
            if not name.startswith("exe:"):
                owner[rel] = name
    ours = set(targets)
    errors = []

    def closure(name, seen=None):
        seen = set() if seen is None else seen
        for l in targets[name]["links"]:
            if l in ours and l not in seen:
                seen.add(l)
                closure(l, seen)
        return seen

    for name, t in sorted(targets.items()):
        files = set(t["sources"])
        for folder, o in owner.items():
            if o == name:
                d = os.path.join(root, folder)
                files |= {os.path.join(d, f) for f in os.listdir(d) if f.endswith((".h", ".inc"))}
        used = {}
        for f in sorted(files):
            with open(f, encoding="utf-8") as fh:
                for inc in INCLUDE.findall(fh.read()):
                    o = owner.get(os.path.dirname(inc))
                    if o is not None and o != name and os.path.exists(os.path.join(root, inc)):
                        used.setdefault(o, f"{os.path.relpath(f, root)} includes {inc}")
        reach = closure(name)
        direct = {l for l in t["links"] if l in ours}
        for o, why in sorted(used.items()):
            if o not in reach:
                errors.append(f"{name} does not link {o}: {why}")
            elif o not in direct:
                errors.append(f"{name} reaches {o} only through another library: link it directly ({why})")
        for l in sorted(direct - set(used)):
            errors.append(f"{name} links {l} but includes none of its headers")
    return errors


def self_test():
    with tempfile.TemporaryDirectory() as root:
        def write(path, text):
            os.makedirs(os.path.dirname(os.path.join(root, path)), exist_ok=True)
            with open(os.path.join(root, path), "w") as f:
                f.write(text)
        write("a/a.h", "")
        write("a/a.cpp", '#include "a/a.h"\n')
        write("b/b.h", '#include "a/a.h"\n')
        write("b/b.cpp", '#include "b/b.h"\n')
        write("c/c.cpp", '#include "b/b.h"\n#include "a/a.h"\n')
        def layers(links):
            return {"ft_a": {"sources": [f"{root}/a/a.cpp"], "links": links.get("a", [])},
                    "ft_b": {"sources": [f"{root}/b/b.cpp"], "links": links.get("b", [])},
                    "ft_c": {"sources": [f"{root}/c/c.cpp"], "links": links.get("c", [])}}
        good = layers({"b": ["ft_a"], "c": ["ft_b", "ft_a"]})
        cases = {
            "clean": (good, None),
            "missing link": (layers({"b": [], "c": ["ft_b", "ft_a"]}), "ft_b does not link ft_a"),
            "indirect only": (layers({"b": ["ft_a"], "c": ["ft_b"]}), "ft_c reaches ft_a only through"),
            "unused link": (layers({"a": [], "b": ["ft_a", "ft_c"], "c": ["ft_b", "ft_a"]}),
                            "ft_b links ft_c but includes none"),
        }
        ok = True
        for label, (graph, expect) in cases.items():
            errors = check(root, graph)
            hit = (not errors) if expect is None else any(expect in e for e in errors)
            print(f"self-test {label}: {'ok' if hit else 'FAILED'} {errors}")
            ok &= hit
        return ok


def main(argv):
    if argv[1:] == ["--self-test"]:
        return 0 if self_test() else 1
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    errors = check(argv[1], read_layers(argv[2]))
    for e in errors:
        print(e)
    print(f"{len(errors)} layering violation(s)" if errors else "layering: every library links what it includes")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
