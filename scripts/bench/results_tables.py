#!/usr/bin/env python3
"""The benchmark tables (docs/benchmark.md) from the CSVs scripts/bench/benchmark.sh writes, and the counts the
paragraph on the goals quotes (failures per controller and condition, who is lower where).
The nets, conditions and controllers are defined here only: `--plan` prints them for benchmark.sh.
Usage: python3 scripts/bench/results_tables.py OUT_DIR [--readme] | --plan   (--readme: the README's table only)"""
import csv
import os
import sys

NET_FILES = {"mountain": "scenarios/mountain.yaml", "overpass": "scenarios/overpass.yaml",
             "acosta": "scenarios/corpus/acosta.yaml", "pasubio": "scenarios/corpus/pasubio.yaml",
             "joined": "scenarios/corpus/joined.yaml", "osm_town": "scenarios/corpus/osm_town.yaml"}
NETS = list(NET_FILES)
# name, steering lag (s), delay (s), plant, table title
PLAN = [("nominal", "0.2", "0.1", "dynamic", "Dynamic plant, nominal actuator (lag 0.2 s, delay 0.1 s)"),
        ("inside", "0.3", "0.2", "dynamic", "Dynamic plant, lag 0.3 s / delay 0.2 s (inside the training range; the classic controllers assume the nominal)"),
        ("slower", "0.4", "0.3", "dynamic", "Dynamic plant, lag 0.4 s / delay 0.3 s (outside the training range, slower)"),
        ("faster", "0.05", "0.02", "dynamic", "Dynamic plant, lag 0.05 s / delay 0.02 s (outside the training range, faster)"),
        ("kinematic", "0.2", "0.1", "kinematic", "Kinematic plant, nominal actuator (MPC's and LQR's model is exact)")]
CONDITIONS = [(name, title) for name, _, _, _, title in PLAN]
CONTROLLERS = ["ddpg", "td3", "ppo", "ddpg_cartesian", "ppo_cartesian", "feedforward", "mpc_dynamic", "lqr_dynamic",
               "mpc", "lqr", "pure_pursuit", "stanley"]
# Run again with `eval --shield`, in their own CSV ({cond}_{net}_shield.csv); their columns are "<name>+shield".
SHIELDED = ["ddpg"]
# DDPG's residual on the adaptive MPC and that base alone, in their own CSV ({cond}_{net}_residual.csv).
RESIDUAL = ["ddpg_mpc", "mpc_adaptive"]
# CSV suffix, controllers, shield|plain, column suffix
GROUPS = [("", CONTROLLERS, "plain", ""), ("_shield", SHIELDED, "shield", "+shield"), ("_residual", RESIDUAL, "plain", "")]
COLUMNS = [c + column for _, controllers, _, column in GROUPS for c in controllers]
LEARNED = ["ddpg", "ddpg_mpc"]  # the ones compared against every other column
# The README's headline table: the nominal condition, these columns, four decimals.
README_COLUMNS = ["ddpg", "ddpg_mpc", "mpc_adaptive", "mpc_dynamic", "lqr_dynamic", "mpc", "pure_pursuit", "ddpg+shield"]
CAUSES = [("failed_off_road", "off road"), ("failed_collision", "collision"), ("failed_insertion", "insertion"),
          ("failed_time_limit", "time limit"), ("failed_sumo_abort", "SUMO abort"), ("failed_other", "other")]


def load(out):
    rows = {}
    for cond, _ in CONDITIONS:
        for net in NETS:
            for suffix, _, _, column in GROUPS:
                path = os.path.join(out, f"{cond}_{net}{suffix}.csv")
                if not os.path.exists(path):
                    continue
                for r in csv.DictReader(open(path)):
                    rows[cond, net, float(r["speed"]), r["controller"] + column] = r
    return rows


def cell(r, digits=3):
    if r is None:
        return "not measured"
    done = int(r["completed"])
    text = "-" if done == 0 else f"{float(r['lateral_rmse_mean_m']):.{digits}f}"
    if done >= 2:
        text += f" ± {float(r['lateral_rmse_ci95_m']):.{digits}f}"
    fails = [f"{int(r[k])} {name}" for k, name in CAUSES if int(r[k]) > 0]
    if fails:
        text += " [" + ", ".join(fails) + "]"
    # A run that ended in a collision counts once above; what is left collided and went on.
    more = int(r["collisions"]) - int(r["failed_collision"])
    if more > 0:
        text += f" (+{more} coll.)"
    return text


def plan():
    """One line per eval for benchmark.sh: condition lag delay plant net_name net_file controllers shield|plain suffix."""
    for name, lag, delay, plant, _ in PLAN:
        for net, path in NET_FILES.items():
            for suffix, controllers, shield, _ in GROUPS:
                print(name, lag, delay, plant, net, path, ",".join(controllers), shield, suffix or "-")


def table(rows, cond, text, columns=COLUMNS):
    """One table of a condition: a row per net and speed, `text(row or None)` per controller."""
    print("| scenario | speed | " + " | ".join(columns) + " |")
    print("|---|---|" + "---|" * len(columns))
    for net in NETS:
        for v in (10.0, 20.0):
            print(f"| {net} | {v:.0f} | " + " | ".join(text(rows.get((cond, net, v, c))) for c in columns) + " |")
    print()


def lower_in(rows, cond, column, learned="ddpg"):
    """For each other controller: in how many cells `learned`'s `column` is lower, of the cells where both have it."""
    parts = []
    for c in COLUMNS:
        if c == learned:
            continue
        lower = total = 0
        for net in NETS:
            for v in (10.0, 20.0):
                a, b = rows.get((cond, net, v, learned)), rows.get((cond, net, v, c))
                if a is None or b is None or not a.get(column) or not b.get(column):
                    continue
                total += 1
                lower += float(a[column]) < float(b[column])
        parts.append(f"{c} {lower}/{total}")
    return f"  {cond}: " + ", ".join(parts)


def steer_rate(r):
    x = r.get("steer_rate_rms_mean_rad_s") if r else None
    return f"{float(x):.3f}" if x else "-"


def main():
    if sys.argv[1:] == ["--plan"]:
        plan()
        return
    out = sys.argv[1]
    rows = load(out)
    if sys.argv[2:] == ["--readme"]:
        table(rows, "nominal", lambda r: cell(r, 4), README_COLUMNS)
        return
    for cond, title in CONDITIONS:
        print(f"**{title}**\n")
        table(rows, cond, cell)
    # Comfort beside accuracy: the steering rate (road wheels, rad/s), RMS over a run, mean of the completed
    # runs; not a goal, but a controller that tracks closer by steering busier should say so.
    comfort = any(r.get("steer_rate_rms_mean_rad_s") is not None for r in rows.values())
    if comfort:
        print("**Steering rate RMS (rad/s, road wheels), dynamic plant, nominal actuator: mean over the completed runs**\n")
        table(rows, "nominal", steer_rate)
    print("Failed runs out of the runs measured, per condition:")
    for cond, _ in CONDITIONS:
        parts = []
        for c in COLUMNS:
            rs = [r for (k, n, v, cc), r in rows.items() if k == cond and cc == c]
            aborts = sum(int(r["failed_sumo_abort"]) for r in rs)
            parts.append(f"{c} {sum(int(r['runs']) - int(r['completed']) for r in rs)}/{sum(int(r['runs']) for r in rs)}"
                         + (f" ({aborts} SUMO aborts)" if aborts else ""))
        print(f"  {cond}: " + ", ".join(parts))
    # A cell without completed runs has an empty mean, so it is left out.
    for learned in LEARNED:
        print(f"{learned}'s RMSE against each other controller (cells where both completed runs), lower in / of:")
        for cond, _ in CONDITIONS:
            print(lower_in(rows, cond, "lateral_rmse_mean_m", learned))
        if comfort:
            print(f"{learned}'s steering rate RMS against each other controller (nominal; cells where both completed runs), lower in / of:")
            print(lower_in(rows, "nominal", "steer_rate_rms_mean_rad_s", learned))


if __name__ == "__main__":
    main()
