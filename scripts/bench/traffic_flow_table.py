#!/usr/bin/env python3
"""The traffic table from what scripts/bench/traffic_flow.sh writes (NET_dD_sK.json, .out, .rc): per net and
density the runs, how they ended, the background vehicles generated, SUMO's junction collisions and teleports
(among all vehicles, per run), and the ego's standing as a share of its time by what held it.
Usage: python3 scripts/bench/traffic_flow_table.py OUT_DIR"""
import glob
import json
import os
import re
import statistics
import sys


def main(out):
    cells = {}
    for out_file in sorted(glob.glob(os.path.join(out, "*_d*_s*.out"))):
        stem = out_file[:-len(".out")]
        m = re.fullmatch(r"(.+)_d([0-9.]+)_s(\d+)", os.path.basename(stem))
        if not m:
            continue
        net, density = m.group(1), float(m.group(2))
        with open(out_file) as f:
            text = f.read()
        ended = re.search(r"^ended +(.+?) after", text, re.M)
        run = {"ended": ended.group(1) if ended else None}
        if os.path.exists(stem + ".rc") or not os.path.exists(stem + ".json"):
            with open(stem + ".err") as f:
                lines = [l for l in f.read().splitlines() if l.strip()]
            last = lines[-1] if lines else "no output"
            run["ended"] = "SUMO abort" if "SUMO ended the process" in last else "failed: " + last[:80]
        else:
            with open(stem + ".json") as f:
                run.update(json.load(f))
        cells.setdefault((net, density), []).append(run)
    print("| net | density (veh/lane-km) | runs | ended | background vehicles, mean | SUMO junction collisions, "
          "mean (max) per run | SUMO teleports, mean (max) per run | ego standing, share of the time: at lights "
          "/ yielding / behind cars / other |")
    print("|---|---|---|---|---|---|---|---|")
    order = []
    for key in cells:
        if key[0] not in order:
            order.append(key[0])
    for net in order:
        for density in sorted(d for n, d in cells if n == net):
            runs = cells[(net, density)]
            ended = {}
            for r in runs:
                ended[r["ended"]] = ended.get(r["ended"], 0) + 1
            ended_text = ", ".join(f"{n} {e}" for e, n in sorted(ended.items(), key=lambda x: -x[1]))
            ok = [r for r in runs if "sim_time_s" in r]

            def mean_max(key):
                values = [r[key] for r in ok]
                return f"{statistics.mean(values):.1f} ({max(values)})" if values else "-"

            time = sum(r["sim_time_s"] for r in ok)
            if time > 0:
                parts = [sum(r[k] for r in ok) for k in ("ego_wait_signal_s", "ego_wait_right_of_way_s",
                                                          "ego_wait_traffic_s")]
                parts.append(max(0.0, sum(r["ego_wait_s"] for r in ok) - sum(parts)))
                standing = " / ".join(f"{p / time:.1%}" for p in parts)
            else:
                standing = "-"
            vehicles = f"{statistics.mean(r['background_vehicles'] for r in ok):.0f}" if ok else "-"
            print(f"| {net} | {density:g} | {len(runs)} | {ended_text} | {vehicles} | "
                  f"{mean_max('sumo_junction_collisions')} | {mean_max('sumo_teleports')} | {standing} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
