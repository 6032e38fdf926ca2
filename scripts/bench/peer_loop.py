#!/usr/bin/env python3
"""The co-simulation loop as users of peer tools write it, in Python on SUMO's own libsumo bindings:
pure pursuit on a kinematic bicycle model, the ego moved with moveToXY every step, one leader query.
`frenettrack bench cosim --python` runs it on the same scenario and compares steps per second.

Usage: /usr/bin/python3 scripts/bench/peer_loop.py SCENARIO.yaml [REPEATS]
Prints one JSON line: {"python_step_us": ..., "steps": ...}.
"""
import json
import math
import os
import sys
import time

os.environ.setdefault("SUMO_HOME", "/usr/share/sumo")
import libsumo  # noqa: E402  (Debian's sumo-tools: /usr/lib/python3/dist-packages/libsumo)
import yaml  # noqa: E402

WHEELBASE, FRONT = 2.9, 2.9 + 0.88


def route_polyline(route, lane):
    pts = []
    for i, edge in enumerate(route):
        lane_id = f"{edge}_{min(lane, libsumo.edge.getLaneNumber(edge) - 1)}"
        shape = libsumo.lane.getShape(lane_id)
        if i + 1 < len(route):
            for link in libsumo.lane.getLinks(lane_id):
                if link[0].startswith(route[i + 1] + "_"):
                    shape = list(shape) + list(libsumo.lane.getShape(link[4])) if link[4] else list(shape)
                    break
        pts.extend(shape)
    return pts


def main():
    path = sys.argv[1]
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    with open(path) as f:
        sc = yaml.safe_load(f)
    base = os.path.dirname(os.path.abspath(path))
    net = os.path.join(base, sc["net"])
    routes = ",".join(os.path.join(base, r) for r in sc.get("routes", []))
    ego = sc["ego"]
    dt = float(sc.get("step_length", 0.1))
    speed = float(ego.get("speed", 10.0))
    args = ["-n", net, "--step-length", str(dt), "--seed", str(sc.get("seed", 1)), "--no-step-log", "true",
            "--collision.action", "warn", "--collision.check-junctions", "true", "--lateral-resolution", "0.8",
            "--no-warnings", "true"] + (["-r", routes] if routes else [])
    total, steps_all = 0.0, 0
    for _ in range(repeats):
        libsumo.start(["sumo"] + args)
        libsumo.route.add("ego_route", ego["route"])
        libsumo.vehicle.add("ego", "ego_route", departPos=str(ego.get("depart_pos", 0.0)), departSpeed=str(speed),
                            departLane=str(ego.get("lane", 0)))
        libsumo.vehicle.setSpeedMode("ego", 0)
        libsumo.simulationStep()
        poly = route_polyline(ego["route"], int(ego.get("lane", 0)))
        fx, fy = libsumo.vehicle.getPosition("ego")
        th = math.radians(90.0 - libsumo.vehicle.getAngle("ego"))
        x, y, v, steer, idx = fx - FRONT * math.cos(th), fy - FRONT * math.sin(th), speed, 0.0, 0
        t0 = time.perf_counter()
        steps = 0
        end = sc.get("duration", 3600.0)
        while steps * dt < end:
            # Pure pursuit: the first polyline point at least Ld ahead of the rear axle.
            ld = 0.8 * v + 1.0
            while idx + 1 < len(poly) and ((poly[idx][0] - x) * math.cos(th) + (poly[idx][1] - y) * math.sin(th) < 0
                                           or math.hypot(poly[idx][0] - x, poly[idx][1] - y) < 2.0):
                idx += 1
            j = idx
            while j + 1 < len(poly) and math.hypot(poly[j][0] - x, poly[j][1] - y) < ld:
                j += 1
            if j + 1 >= len(poly):
                break
            alpha = math.atan2(poly[j][1] - y, poly[j][0] - x) - th
            steer = max(-0.52, min(0.52, math.atan(2 * WHEELBASE * math.sin(alpha) / ld)))
            leader = libsumo.vehicle.getLeader("ego", 100.0)
            accel = 1.0 * (speed - v)
            if leader and leader[1] < 2.0 + 1.5 * v:
                accel = -3.0
            v = max(0.0, v + accel * dt)
            x += v * math.cos(th) * dt
            y += v * math.sin(th) * dt
            th += v * math.tan(steer) / WHEELBASE * dt
            libsumo.vehicle.moveToXY("ego", "", 0, x + FRONT * math.cos(th), y + FRONT * math.sin(th),
                                     90.0 - math.degrees(th), 2)
            libsumo.simulationStep()
            steps += 1
        if os.environ.get("PEER_DEBUG"):
            print(steps, idx, len(poly), x, y, poly[-1], file=sys.stderr)
        total += time.perf_counter() - t0
        steps_all += steps
        libsumo.close()
    print(json.dumps({"python_step_us": 1e6 * total / steps_all, "steps": steps_all // repeats}))


if __name__ == "__main__":
    main()
