#!/usr/bin/python3
"""waymark-vda5050 against a real mosquitto and a simulated waymarkd: every message the bridge
publishes is validated against the VDA 5050 2.0.0 schemas, and orders drive the robot.

    bridge_test.py --mosquitto M --daemon D --bridge B --cli C --schemas DIR --scenario S CASE
"""
import argparse
import json
import math
import os
import shutil
import sys
import tempfile
import time

import jsonschema

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "daemon"))
import fleet_harness as fh  # noqa: E402
import waymark_client  # noqa: E402  (the protocol client of the daemon tests)

SERIAL = "sim1"
PREFIX = f"uagv/v2/Waymark/{SERIAL}/"


def load_schemas(folder):
    """Validators per subtopic. The factsheet file of the 2.0.0 release lists its properties
    beside `required` instead of under `properties`, so as it stands it checks only the required
    top-level keys; it is used as it is, and also wrapped so the property schemas apply."""
    out = {}
    for topic in ("connection", "state", "visualization", "order", "instantActions"):
        with open(os.path.join(folder, f"{topic}.schema")) as f:
            out[topic] = [jsonschema.Draft202012Validator(json.load(f))]
    with open(os.path.join(folder, "factsheet.json")) as f:
        fs = json.load(f)
    wrapped = {"$schema": fs["$schema"], "type": "object", "required": fs["required"],
               "properties": {k: v for k, v in fs.items()
                              if isinstance(v, dict) and "type" in v}}
    out["factsheet"] = [jsonschema.Draft202012Validator(fs),
                        jsonschema.Draft202012Validator(wrapped)]
    return out


class Fleet:
    def __init__(self, args, via_proxy=False, secure=False):
        self.args = args
        self.work = tempfile.mkdtemp(prefix="waymark-vda-")
        self.schemas = load_schemas(args.schemas)
        self.broker = fh.Broker(args.mosquitto, self.work, secure=secure)
        self.robot = fh.Robot(args.daemon, args.cli, args.scenario, self.work, "r1")
        self.observer = fh.Observer(self.broker.port, broker=self.broker)
        self.proxy = fh.Proxy(self.robot.port) if via_proxy else None
        self.bridge = fh.Bridge(args.bridge, self.broker, self.robot, SERIAL,
                                ["--state-interval", "2", "--visualization-hz", "2"],
                                robot_port=self.proxy.port if self.proxy else None)
        self.map_id = self.robot.user["robot_map_id"]
        self.header_id = 0
        self.sent = 0.0  # when the test last published an order or instant actions
        self.checked = 0
        # The robot's pose on the user map, once the bridge knows it.
        state = self.state(lambda s: s.get("agvPosition", {}).get("positionInitialized"), 60,
                           "a state with the robot's position")
        self.start_pose = (state["agvPosition"]["x"], state["agvPosition"]["y"])

    def close(self):
        self.bridge.child.stop()
        self.observer.close()
        self.robot.child.stop()
        self.broker.child.stop()

    def validate_all(self):
        """Every message the bridge published so far validates against its topic's schema."""
        for _, topic, body in self.observer.since(0):
            sub = topic[len(PREFIX):] if topic.startswith(PREFIX) else None
            if sub not in ("connection", "state", "visualization", "factsheet"):
                continue
            if not isinstance(body, dict):
                raise AssertionError(f"{topic}: not JSON: {body[:80]!r}")
            for v in self.schemas[sub]:
                errors = sorted(v.iter_errors(body), key=lambda e: list(e.path))
                if errors:
                    raise AssertionError(f"{topic} fails its schema: {errors[0].message} at "
                                         f"{list(errors[0].path)}\n{json.dumps(body)[:400]}")
            self.checked += 1

    def state(self, predicate, timeout, what, after=None):
        """The first state for which predicate holds, received after the call (or since time
        `after`: the moment a message was sent, so a quick answer is not missed)."""
        return self.observer.wait(lambda t, b: t == PREFIX + "state" and isinstance(b, dict)
                                  and predicate(b), timeout, what, after)[2]

    def send_order(self, points, released, order_id, update_id=0, first_seq=0, names=None):
        self.header_id += 1
        o = fh.make_order(SERIAL, self.header_id, order_id, update_id, points, released,
                          self.map_id, first_seq, names)
        for v in self.schemas["order"]:
            v.validate(o)  # the test's own orders are spec-valid
        self.sent = time.time()
        self.observer.publish(PREFIX + "order", o)
        return o

    def send_actions(self, *actions):
        self.header_id += 1
        m = dict(fh.header(SERIAL, self.header_id),
                 actions=[{"actionType": t, "actionName": t, "actionId": i, "blockingType": "HARD"}
                          for t, i in actions])
        for v in self.schemas["instantActions"]:
            v.validate(m)
        self.sent = time.time()
        self.observer.publish(PREFIX + "instantActions", m)

    def route(self, count):
        pts = fh.route_back(self.robot.user, self.robot.robot, count)
        # The first node is where the robot stands (trivially reachable).
        return [self.start_pose] + pts[1:] if dist(pts[0], self.start_pose) < 1.0 else \
            [self.start_pose] + pts[: count - 1]


def dist(a, b):
    return math.hypot(a[0] - b[0], a[1] - b[1])


def check(cond, message):
    if not cond:
        raise AssertionError(message)


def done_with(order_id, last):
    return lambda s: (s["orderId"] == order_id and s["lastNodeId"] == last and not s["nodeStates"]
                      and not s["driving"])


def progression(fleet, t0, order_id):
    """The lastNodeId values of the order's states since t0, in order, without repeats."""
    seen = []
    for _, topic, body in fleet.observer.since(t0):
        if topic == PREFIX + "state" and body["orderId"] == order_id:
            if not seen or seen[-1] != body["lastNodeId"]:
                seen.append(body["lastNodeId"])
    return seen


# --- Cases -----------------------------------------------------------------------------------

def case_order_drives_to_last_node(fleet):
    pts = fleet.route(4)
    t0 = time.time()
    fleet.send_order(pts, 4, "o-drive")
    s = fleet.state(lambda s: s["orderId"] == "o-drive", 20, "the order accepted", after=fleet.sent)
    check([n["nodeId"] for n in s["nodeStates"]] == ["n1", "n2", "n3"],
          f"nodeStates after acceptance: {s['nodeStates']}")
    check(s["lastNodeId"] == "n0", f"lastNodeId {s['lastNodeId']}")
    s = fleet.state(done_with("o-drive", "n3"), 300, "the order driven to n3", after=fleet.sent)
    seq = progression(fleet, t0, "o-drive")
    check(seq == ["n0", "n1", "n2", "n3"], f"lastNodeId went {seq}")
    p = (s["agvPosition"]["x"], s["agvPosition"]["y"])
    check(dist(p, pts[-1]) < 0.6, f"the robot stands {dist(p, pts[-1]):.2f} m from n3 ({p} vs {pts[-1]})")
    # nodeStates shrank one node at a time, in order.
    counts = [len(b["nodeStates"]) for _, t, b in fleet.observer.since(t0)
              if t == PREFIX + "state" and b["orderId"] == "o-drive"]
    check(counts == sorted(counts, reverse=True), f"nodeStates grew again: {counts}")
    print(f"order of 4 nodes driven; lastNodeId {seq}; {dist(p, pts[-1]):.2f} m from the last node")


def case_order_update_extends(fleet):
    pts = fleet.route(4)
    fleet.send_order(pts, 2, "o-upd")  # base n0 n1, horizon n2 n3
    s = fleet.state(lambda s: s["orderId"] == "o-upd" and s["lastNodeId"] == "n1"
                    and not s["driving"], 300, "the base driven to n1", after=fleet.sent)
    check([(n["nodeId"], n["released"]) for n in s["nodeStates"]] == [("n2", False), ("n3", False)],
          f"horizon kept: {s['nodeStates']}")
    time.sleep(1.0)
    s = fleet.state(lambda s: True, 5, "a state")
    check(s["lastNodeId"] == "n1" and not s["driving"], "the robot drove into the horizon")
    fleet.send_order(pts[1:], 3, "o-upd", update_id=1, first_seq=2, names=["n1", "n2", "n3"])
    s = fleet.state(done_with("o-upd", "n3"), 300, "the update driven to n3", after=fleet.sent)
    check(s["orderUpdateId"] == 1, f"orderUpdateId {s['orderUpdateId']}")
    # A stale update is refused with orderUpdateError and changes nothing.
    fleet.send_order(pts[1:], 3, "o-upd", update_id=0, first_seq=2, names=["n1", "n2", "n3"])
    s = fleet.state(lambda s: any(e["errorType"] == "orderUpdateError" for e in s["errors"]), 20,
                    "orderUpdateError", after=fleet.sent)
    check(s["orderUpdateId"] == 1 and s["lastNodeId"] == "n3", "a stale update changed the state")
    print("base driven, horizon held, update driven; stale update refused")


def case_cancel_stops(fleet):
    pts = fleet.route(4)
    fleet.send_order(pts, 4, "o-cancel")
    fleet.state(lambda s: s["orderId"] == "o-cancel" and s["driving"], 60, "driving", after=fleet.sent)
    fleet.send_actions(("cancelOrder", "c1"))
    s = fleet.state(lambda s: any(a["actionId"] == "c1" and a["actionStatus"] == "FINISHED"
                                  for a in s["actionStates"]), 30, "cancelOrder finished", after=fleet.sent)
    check(not s["nodeStates"] and not s["edgeStates"], f"nodes left: {s['nodeStates']}")
    check(s["orderId"] == "o-cancel", "the orderId was not kept")
    time.sleep(1.0)
    s = fleet.state(lambda s: True, 5, "a state")
    check(not s["driving"], "still driving after cancelOrder")
    check(s["lastNodeId"] != "n3", "the order was driven to its end")
    # A second cancel has nothing to cancel.
    fleet.send_actions(("cancelOrder", "c2"))
    s = fleet.state(lambda s: any(e["errorType"] == "noOrderToCancel" for e in s["errors"]), 20,
                    "noOrderToCancel", after=fleet.sent)
    err = [e for e in s["errors"] if e["errorType"] == "noOrderToCancel"][0]
    check(err["errorReferences"] == [{"referenceKey": "actionId", "referenceValue": "c2"}],
          f"references {err['errorReferences']}")
    print(f"cancelOrder stopped the robot after node {s['lastNodeId']}")


def case_pause_and_resume(fleet):
    pts = fleet.route(4)
    fleet.send_order(pts, 4, "o-pause")
    fleet.state(lambda s: s["orderId"] == "o-pause" and s["driving"], 60, "driving",
                after=fleet.sent)
    fleet.send_actions(("startPause", "p1"))
    s = fleet.state(lambda s: s["paused"] and not s["driving"], 30, "paused and standing",
                    after=fleet.sent)
    check(any(a["actionId"] == "p1" and a["actionStatus"] == "FINISHED" for a in s["actionStates"]),
          f"startPause: {s['actionStates']}")
    check(s["nodeStates"], "the order ended while paused")
    time.sleep(2.0)
    s = fleet.state(lambda s: True, 5, "a state")
    check(s["paused"] and not s["driving"] and s["lastNodeId"] != "n3", "the robot drove on paused")
    held = s["lastNodeId"]
    fleet.send_actions(("stopPause", "p2"))
    s = fleet.state(done_with("o-pause", "n3"), 300, "the order completed after stopPause",
                    after=fleet.sent)
    check(not s["paused"], "still paused")
    print(f"paused after node {held}, resumed and completed")


def case_unreachable_node_rejected(fleet):
    pts = fleet.route(3)
    far = (pts[-1][0] + 500.0, pts[-1][1] + 500.0)
    fleet.send_order([pts[0], pts[1], far], 3, "o-far")
    s = fleet.state(lambda s: any(e["errorType"] == "noRouteError" for e in s["errors"]), 20,
                    "noRouteError", after=fleet.sent)
    err = [e for e in s["errors"] if e["errorType"] == "noRouteError"][0]
    check({"referenceKey": "nodeId", "referenceValue": "n2"} in err["errorReferences"],
          f"references {err['errorReferences']}")
    check(s["orderId"] != "o-far" and not s["nodeStates"], "the refused order was taken")
    time.sleep(1.0)
    s = fleet.state(lambda s: True, 5, "a state")
    check(not s["driving"], "the robot drives a refused order")
    # Nothing reached the robot: it stores no mission (ids count from m1).
    robot = waymark_client.Client("127.0.0.1", fleet.robot.port)
    robot.hello(role="observer")
    try:
        robot.request("mission.get", mission_id="m1")
        raise AssertionError("the robot stores a mission m1")
    except waymark_client.ProtocolError as e:
        check(e.code == "unknown-mission", f"mission.get m1: {e.code}")
    robot.close()
    # A malformed order: validationError; a first node far from the robot: noRouteError.
    fleet.header_id += 1
    bad = fh.make_order(SERIAL, fleet.header_id, "o-bad", 0, pts, 3, fleet.map_id)
    del bad["edges"][0]["startNodeId"]
    fleet.sent = time.time()
    fleet.observer.publish(PREFIX + "order", bad)
    s = fleet.state(lambda s: any(e["errorType"] == "validationError" for e in s["errors"]), 20,
                    "validationError", after=fleet.sent)
    err = [e for e in s["errors"] if e["errorType"] == "validationError"][0]
    check("/edges/0/startNodeId: missing required field" in err["errorDescription"],
          err["errorDescription"])
    fleet.send_order([pts[2], pts[1]], 2, "o-away")
    s = fleet.state(lambda s: any("not trivially reachable" in e["errorDescription"]
                                  for e in s["errors"]), 20, "first node unreachable", after=fleet.sent)
    print("unreachable, malformed and far-start orders refused; nothing uploaded")


def case_instant_requests(fleet):
    t0 = time.time()
    fleet.send_actions(("factsheetRequest", "f1"), ("stateRequest", "s1"), ("fly", "x1"))
    fleet.observer.wait(lambda t, b: t == PREFIX + "factsheet", 20, "a factsheet", after=fleet.sent)
    s = fleet.state(lambda s: any(a["actionId"] == "x1" for a in s["actionStates"]), 20,
                    "the actions' states", after=fleet.sent)
    st = {a["actionId"]: a["actionStatus"] for a in s["actionStates"]}
    check(st == {"f1": "FINISHED", "s1": "FINISHED", "x1": "FAILED"}, f"action states {st}")
    # The state comes at least every --state-interval (2 s here).
    time.sleep(5)
    times = [m[0] for m in fleet.observer.since(t0) if m[1] == PREFIX + "state"]
    gaps = [b - a for a, b in zip(times, times[1:])]
    check(max(gaps) < 3.0, f"state gaps {gaps}")
    vis = [m for m in fleet.observer.since(t0) if m[1] == PREFIX + "visualization"]
    check(len(vis) >= 6, f"{len(vis)} visualization messages in ~5 s at 2 Hz")
    conn = [m for m in fleet.observer.since(0) if m[1] == PREFIX + "connection"]
    check(conn and conn[-1][2]["connectionState"] == "ONLINE", "no ONLINE connection message")
    print(f"factsheet and state on request; states every {max(gaps):.1f} s at most")


def case_broker_restart_mid_order(fleet):
    pts = fleet.route(4)
    fleet.send_order(pts, 4, "o-broker")
    fleet.state(lambda s: s["orderId"] == "o-broker" and s["driving"], 60, "driving", after=fleet.sent)
    fleet.broker.kill()
    time.sleep(3.0)
    fleet.broker.start()
    t1 = time.time()
    fleet.observer.wait(lambda t, b: t == PREFIX + "connection" and b["connectionState"] == "ONLINE",
                        60, "ONLINE again after the broker came back", after=t1)
    s = fleet.state(done_with("o-broker", "n3"), 300, "the order completed after the broker loss",
                    after=fleet.sent)
    check(dist((s["agvPosition"]["x"], s["agvPosition"]["y"]), pts[-1]) < 0.6, "not at n3")
    # The state goes on: the next periodic one (--state-interval 2) says the same.
    again = fleet.state(lambda s: True, 10, "a state after the order")
    check(done_with("o-broker", "n3")(again), f"the state after: {again['lastNodeId']}")
    states = [m for m in fleet.observer.since(t1) if m[1] == PREFIX + "state"]
    print(f"broker killed for 3 s mid-order; the order completed, {len(states)} states since")


def case_robot_link_lost_mid_order(fleet):
    """The bridge's link to the robot is cut while it drives (the robot stops: its controller
    went); the bridge reconnects and drives the rest of the order from where the robot stands."""
    pts = fleet.route(4)
    fleet.send_order(pts, 4, "o-link")
    fleet.state(lambda s: s["orderId"] == "o-link" and s["driving"], 60, "driving",
                after=fleet.sent)
    t1 = time.time()
    fleet.proxy.cut()
    s = fleet.state(lambda s: s["operatingMode"] == "SERVICE", 20, "the robot reported lost",
                    after=t1)
    check(s["nodeStates"], "the order was dropped with the robot link")
    s = fleet.state(done_with("o-link", "n3"), 300, "the order completed after the link came back",
                    after=t1)
    check(dist((s["agvPosition"]["x"], s["agvPosition"]["y"]), pts[-1]) < 0.6, "not at n3")
    check(s["operatingMode"] == "AUTOMATIC", s["operatingMode"])
    check(not any(e["errorType"] == "driveError" for e in s["errors"]),
          f"errors: {s['errors']}")
    print("robot link cut mid-order; the bridge reconnected and the order completed")


def case_tls_and_credentials(fleet):
    """A broker that speaks only TLS and refuses anonymous clients: the bridge connects with
    --mqtt-ca and its user and password file, and orders are driven as before."""
    case_order_drives_to_last_node(fleet)
    # Without the password the broker refuses the bridge: no ONLINE from a second vehicle.
    t0 = time.time()
    other = fh.Child([fleet.args.bridge, "--broker", f"mqtts://127.0.0.1:{fleet.broker.port}",
                      "--mqtt-ca", fleet.broker.ca, "--robot", f"127.0.0.1:{fleet.robot.port}",
                      "--user-map", fleet.robot.user_map, "--serial", "intruder"],
                     os.path.join(fleet.work, "intruder.log"))
    time.sleep(4)
    other.stop()
    heard = [m for m in fleet.observer.since(t0) if "/intruder/" in m[1]]
    check(not heard, f"an anonymous client published: {heard[:1]}")
    check("not authorised" in other.text().lower() or "refused" in other.text().lower(),
          f"the refused bridge says: {other.text()[-300:]}")
    print("TLS with credentials: driven; an anonymous bridge refused")


def case_shutdown_offline(fleet):
    t0 = time.time()
    fleet.bridge.child.stop()
    m = fleet.observer.wait(lambda t, b: t == PREFIX + "connection", 20, "a connection message",
                            after=t0)
    check(m[2]["connectionState"] == "OFFLINE", f"{m[2]['connectionState']} on a clean stop")
    print("OFFLINE on SIGTERM")


def case_last_will(fleet):
    t0 = time.time()
    fleet.bridge.child.stop(sig=9)
    m = fleet.observer.wait(lambda t, b: t == PREFIX + "connection", 40, "the last will", after=t0)
    check(m[2]["connectionState"] == "CONNECTIONBROKEN", f"{m[2]['connectionState']}")
    print("CONNECTIONBROKEN from the broker when the bridge is killed")


CASES = {name[5:]: f for name, f in globals().items() if name.startswith("case_")}


def main():
    ap = argparse.ArgumentParser()
    for a in ("mosquitto", "daemon", "bridge", "cli", "schemas", "scenario"):
        ap.add_argument("--" + a, required=True)
    ap.add_argument("case", choices=sorted(CASES))
    args = ap.parse_args()
    fleet = Fleet(args, via_proxy=args.case == "robot_link_lost_mid_order",
                  secure=args.case == "tls_and_credentials")
    ok = False
    try:
        CASES[args.case](fleet)
        fleet.validate_all()
        print(f"{fleet.checked} published messages validate against the VDA 5050 schemas")
        ok = True
    finally:
        if not ok:
            for child in (fleet.bridge.child, fleet.robot.child):
                print(f"--- {child.log_path}\n{child.text()[-3000:]}", file=sys.stderr)
        fleet.close()
        if ok:
            shutil.rmtree(fleet.work, ignore_errors=True)


if __name__ == "__main__":
    main()
