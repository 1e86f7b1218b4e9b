#!/usr/bin/python3
"""A simulated Waymark fleet on loopback: one mosquitto, N `waymarkd --sim` robots (each learns
the scenario's lights map first) and N `waymark-vda5050` bridges; each vehicle is then sent a
VDA 5050 order back along its learning drive, like a fleet manager would, and the figures are
printed as JSON: state messages per second per robot, order completion times.

    tools/fleet_sim.py --robots 5 --build build/dev [--scenario S] [--nodes 4] [--hold 0]

--hold S keeps the fleet running S seconds after the orders (for a studio or a fleet manager to
look at); the broker's port is printed first.
"""
import argparse
import concurrent.futures
import json
import os
import statistics
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "vda5050"))
import fleet_harness as fh  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--robots", type=int, default=5)
    ap.add_argument("--build", default=os.path.join(HERE, "..", "build", "dev"))
    ap.add_argument("--scenario", default=os.path.join(HERE, "..", "resources", "scenarios",
                                                       "grid.scenario.json"))
    ap.add_argument("--nodes", type=int, default=4)
    ap.add_argument("--speed", type=float, default=20, help="simulated seconds per second")
    ap.add_argument("--hold", type=float, default=0)
    ap.add_argument("--mosquitto", default="/usr/sbin/mosquitto")
    args = ap.parse_args()
    b = os.path.abspath(args.build)
    daemon, cli = os.path.join(b, "app/robotd/waymarkd"), os.path.join(b, "app/cli/waymark-cli")
    bridge = os.path.join(b, "app/vda5050/waymark-vda5050")
    work = tempfile.mkdtemp(prefix="waymark-fleet-")
    broker = fh.Broker(args.mosquitto, work)
    print(json.dumps({"broker": f"mqtt://127.0.0.1:{broker.port}", "work": work}), flush=True)
    t0 = time.time()
    # The robots learn their maps at once (each is its own process); the daemons are started
    # here, in the main thread, which their parent-death signal follows.
    robots = [fh.Robot(daemon, cli, args.scenario, work, f"r{i + 1}", args.speed, learn=False)
              for i in range(args.robots)]
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.robots) as pool:
        list(pool.map(lambda r: r.learn(), robots))
    learnt = time.time() - t0
    observer = fh.Observer(broker.port)
    t_bridges = time.time()
    bridges = [fh.Bridge(bridge, broker, r, f"sim{i + 1}") for i, r in enumerate(robots)]
    starts = {}
    for i, r in enumerate(robots):
        serial = f"sim{i + 1}"
        s = observer.wait(lambda t, m, s=serial: t == f"uagv/v2/Waymark/{s}/state"
                          and m.get("agvPosition", {}).get("positionInitialized"), 60,
                          f"{serial}'s position", after=t_bridges)[2]
        here = (s["agvPosition"]["x"], s["agvPosition"]["y"])
        pts = fh.route_back(r.user, r.robot, args.nodes)
        pts = [here] + pts[1:]
        order = fh.make_order(serial, 1, f"fleet-{serial}", 0, pts, len(pts), r.user["robot_map_id"])
        starts[serial] = time.time()
        observer.publish(f"uagv/v2/Waymark/{serial}/order", order)
    done = {}
    end = time.time() + 600
    while len(done) < len(robots) and time.time() < end:
        time.sleep(0.2)
        for received, topic, m in observer.since(min(starts.values())):
            parts = topic.split("/")
            if parts[-1] == "state" and isinstance(m, dict) and m["orderId"].startswith("fleet-") \
                    and not m["nodeStates"] and not m["driving"] and parts[3] not in done:
                done[parts[3]] = received - starts[parts[3]]
    window_end = time.time()
    per_robot = []
    for i in range(len(robots)):
        serial = f"sim{i + 1}"
        mine = [m for m in observer.since(starts[serial]) if m[0] <= window_end]
        st = [m for m in mine if m[1] == f"uagv/v2/Waymark/{serial}/state"]
        vis = [m for m in mine if m[1] == f"uagv/v2/Waymark/{serial}/visualization"]
        span = window_end - starts[serial]
        gaps = [b2[0] - a[0] for a, b2 in zip(st, st[1:])]
        during = [m for m in st if m[0] <= starts[serial] + done.get(serial, span)]
        per_robot.append({
            "robot": serial,
            "order_completed_s": round(done[serial], 1) if serial in done else None,
            "states_during_order": len(during),
            "states": len(st), "window_s": round(span, 1),
            "longest_state_gap_s": round(max(gaps), 2) if gaps else None,
            "visualization_hz": round(len(vis) / span, 2)})
    report = {"robots": len(robots), "scenario": os.path.basename(args.scenario),
              "sim_speed": args.speed, "learning_all_s": round(learnt, 1),
              "orders_completed": len(done),
              "completion_s_mean": round(statistics.mean(done.values()), 1) if done else None,
              "completion_s_max": round(max(done.values()), 1) if done else None,
              "per_robot": per_robot}
    print(json.dumps(report, indent=1), flush=True)
    if args.hold:
        time.sleep(args.hold)
    for x in bridges:
        x.child.stop()
    observer.close()
    for r in robots:
        r.child.stop()
    broker.child.stop()
    sys.exit(0 if len(done) == len(robots) else 1)


if __name__ == "__main__":
    main()
