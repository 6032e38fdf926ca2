#!/usr/bin/python3
"""What each of setup.sh's package sets brings in, on a machine where they are installed: the packages of
their Depends closure beyond Debian's required/important base, and their installed size. A lower bound
(apt also installs Recommends). Usage: /usr/bin/python3 scripts/setup_size.py"""
import pathlib
import re
import subprocess


def package_sets():
    text = (pathlib.Path(__file__).parent / "setup.sh").read_text()
    sets = {}
    for name in ("run_packages", "test_packages"):
        body = re.search(name + r"=\((.*?)\n\)", text, re.S).group(1)
        sets[name] = [w for line in body.splitlines() for w in line.split("#")[0].split()]
    return sets["run_packages"], sets["test_packages"]


def installed():
    out = subprocess.run(["dpkg-query", "-W", "-f=${Package}\t${Installed-Size}\t${Priority}\t${Depends}, ${Pre-Depends}\t${Provides}\n"],
                         capture_output=True, text=True, check=True).stdout
    info, provides = {}, {}
    for line in out.splitlines():
        pkg, size, prio, deps, prov = line.split("\t")
        alts = [[re.sub(r"[ (:].*", "", a.strip()) for a in d.split("|")] for d in deps.split(",") if d.strip()]
        info[pkg] = (int(size or 0), prio, alts)
        for p in prov.split(","):
            p = re.sub(r"[ (].*", "", p.strip())
            if p:
                provides.setdefault(p, pkg)
    return info, provides


def closure(roots, info, provides):
    seen, stack = set(), list(roots)
    while stack:
        p = stack.pop()
        p = p if p in info else provides.get(p)
        if not p or p in seen:
            continue
        seen.add(p)
        for alt in info[p][2]:
            found = next((a if a in info else provides.get(a) for a in alt if a in info or a in provides), None)
            if found:
                stack.append(found)
    return seen


def main():
    run, test = package_sets()
    info, provides = installed()
    missing = [p for p in run + test if p not in info]
    if missing:
        raise SystemExit("setup_size.py: not installed here: " + " ".join(missing) + " (run bash scripts/setup.sh test)")
    base = closure([p for p, v in info.items() if v[1] in ("required", "important")], info, provides)
    first = closure(run, info, provides) - base
    second = closure(run + test, info, provides) - base - first
    mib = lambda s: sum(info[p][0] for p in s) / 1024
    print(f"setup.sh:      {len(run)} named, {len(first)} packages, {mib(first):.0f} MiB installed")
    print(f"setup.sh test: {len(test)} more named, {len(second)} more packages, {mib(second):.0f} MiB more")


if __name__ == "__main__":
    main()
