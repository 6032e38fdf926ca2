#!/usr/bin/env python3
"""The README's real-network table from what scripts/bench/real_networks.sh writes (eval.json, reference.json):
per net, controller and speed the runs completed, collisions, failures by cause, the mean speed as a share
of the free-flow speed (speed_ratio), the lateral RMSE and MPC's standing time by what held it (a light, a
junction foe, a car ahead) over the completed runs; per net the routes whose reference keeps p99 |dkappa/ds|
within 0.01 1/m^2.
Usage: python3 scripts/bench/real_networks_table.py OUT_DIR"""
import json
import os
import statistics
import sys

# The goals differ by kind of road: motorway and rural nets, and city nets with traffic.
KIND = {"a10kw": "motorway", "highway": "motorway", "ramp": "motorway", "drt": "city", "bs3d": "city",
        "acosta": "city", "pasubio": "city", "joined": "city", "osm_town": "city"}
RATIO_GOAL = {"motorway": 0.90, "city": 0.75}
DKAPPA_GOAL = 0.01


def net_of(path):
    return os.path.splitext(os.path.basename(path))[0]


def main(out):
    with open(os.path.join(out, "eval.json")) as f:
        runs = json.load(f)
    with open(os.path.join(out, "reference.json")) as f:
        refs = json.load(f)
    p99 = {}
    for r in refs:
        p99.setdefault(net_of(r["scenario"]), []).append(r["dkappa_p99"])
    cells = {}
    for r in runs:
        cells.setdefault((net_of(r["scenario"]), r["controller"], r["speed"]), []).append(r)
    controllers = ("mpc", "ddpg")
    print("| net | kind | speed (m/s) | completed, mpc / ddpg | collisions | not completed, by cause | "
          "speed ratio, mean (min), mpc / ddpg | lateral RMSE (m), mpc / ddpg | "
          "mpc standing, share of the time: at lights / yielding / behind cars | routes with p99 dkappa/ds <= 0.01 |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for net in KIND:
        for speed in sorted({k[2] for k in cells if k[0] == net}):
            done, causes, ratio, rmse = {}, {}, [], []
            collisions = 0
            for controller in controllers:
                cell = cells.get((net, controller, speed), [])
                done[controller] = [r for r in cell if r["failure"] is None]
                for r in cell:
                    collisions += r["collisions"]
                    if r["failure"] is not None:
                        key = f"{r['failure']} ({controller})"
                        causes[key] = causes.get(key, 0) + 1
                ratios = [r["speed_ratio"] for r in done[controller]]
                ratio.append(f"{statistics.mean(ratios):.2f} ({min(ratios):.2f})" if ratios else "-")
                rmse.append(f"{statistics.mean(r['lateral_rmse_m'] for r in done[controller]):.3f}"
                            if done[controller] else "-")
            mpc_time = sum(r["sim_time_s"] for r in done["mpc"])
            standing = " / ".join(
                f"{sum(r[key] for r in done['mpc']) / mpc_time:.1%}"
                if mpc_time > 0 and all(key in r for r in done["mpc"]) else "-"
                for key in ("ego_wait_signal_s", "ego_wait_right_of_way_s", "ego_wait_traffic_s"))
            runs = {c: len(cells.get((net, c, speed), [])) for c in controllers}
            completed = " / ".join(f"{len(done[c])}/{runs[c]}" for c in controllers)
            failed = ", ".join(f"{n} {c}" for c, n in sorted(causes.items())) or "-"
            routes = p99.get(net, [])
            smooth = f"{sum(x <= DKAPPA_GOAL for x in routes)}/{len(routes)}" if routes else "-"
            print(f"| {net} | {KIND[net]} | {speed:g} | {completed} | {collisions} | {failed} | {' / '.join(ratio)} | "
                  f"{' / '.join(rmse)} | {standing} | {smooth} |")
    print()
    print(f"Goals: every run completed, 0 collisions, speed ratio >= {RATIO_GOAL['motorway']} on motorway nets and "
          f">= {RATIO_GOAL['city']} on city nets, p99 |dkappa/ds| <= {DKAPPA_GOAL} 1/m^2 on every motorway route.")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
