"""Daemon tests: waymarkd started for real, spoken to over TCP with waymark_client.py.

Usage: daemon_test.py --daemon PATH --scenario PATH CASE
Each case starts its own daemon on a free loopback port and, where it makes sense, checks at
the end that the daemon still serves a fresh client.
"""
import argparse
import hashlib
import json
import math
import os
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from waymark_client import Client, ProtocolError  # noqa: E402

ARGS = None


def end_with_parent():
    """In the child before exec: SIGTERM when this test process dies (Linux prctl), so a killed
    or crashed test leaves no daemon behind."""
    import ctypes
    PR_SET_PDEATHSIG = 1
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGTERM)


class Daemon:
    def __init__(self, extra=(), speed=50):
        self.dir = tempfile.mkdtemp(prefix="waymarkd-test-")
        port_file = os.path.join(self.dir, "port")
        self.log = open(os.path.join(self.dir, "log"), "w+")
        self.proc = subprocess.Popen(
            [ARGS.daemon, "--sim", ARGS.scenario, "--listen", "127.0.0.1:0", "--port-file", port_file,
             "--speed", str(speed), *extra],
            stdout=self.log, stderr=subprocess.STDOUT, preexec_fn=end_with_parent)
        deadline = time.monotonic() + 30
        while not (os.path.exists(port_file) and open(port_file).read().strip()):
            if self.proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError("waymarkd did not start:\n" + self.output())
            time.sleep(0.05)
        self.port = int(open(port_file).read())

    def output(self):
        self.log.flush()
        self.log.seek(0)
        return self.log.read()

    def client(self, tls=False):
        return Client("127.0.0.1", self.port, tls=tls)

    def stop(self):
        self.proc.terminate()
        try:
            rc = self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            raise AssertionError("waymarkd ignored SIGTERM")
        return rc


def expect(cond, what, daemon=None):
    if not cond:
        raise AssertionError(what + ("\n--- daemon log ---\n" + daemon.output() if daemon else ""))


def expect_error(fn, code, daemon=None):
    try:
        fn()
    except ProtocolError as e:
        expect(e.code == code, f"expected error {code}, got {e.code}: {e.message}", daemon)
        return e
    raise AssertionError(f"expected error {code}, got success")


def still_serves(d):
    c = d.client()
    c.hello(role="observer", client="after")
    st = c.request("status")
    expect(st["state"] in ("idle", "learning", "navigating", "paused", "stopped"), "status works", d)
    c.close()


def read_close_error(c):
    """Reads until the robot closes; returns the error replies seen."""
    errors = []
    while True:
        try:
            m = c.read_message()
        except (ConnectionResetError, socket.timeout):
            break
        if m is None:
            break
        if m.get("type") == "reply" and not m["ok"]:
            errors.append(m)
    return errors


def learn(c):
    """Learns the scenario's tour; returns the robot map."""
    c.request("learn.start", modality="lights")
    scenario = json.load(open(ARGS.scenario))
    c.request("learn.tour", via=scenario["learn"]["tour"])
    c.wait_event(lambda e: e["type"] == "event.learn" and e.get("state") == "tour-done", timeout=300)
    map_id = c.request("learn.stop")["map_id"]
    m = c.request("map.get")["map"]
    expect(m["map_id"] == map_id and m["format"] == "waymark-robot-map", "map.get returns the map")
    return m


def back_mission(c, m, far=False):
    """A mission from the robot's pose estimate back to the light recorded 3 records before the
    last one: a corridor the robot has just driven."""
    st = c.request("status")
    x, y = st["pose"]["x"], st["pose"]["y"]
    target = m["lights"][-3]
    start = [x + 50.0, y] if far else [x, y]
    return {"format": "waymark-mission", "version": 1, "map_id": m["map_id"], "name": "back",
            "steps": [{"kind": "segment", "from": start, "to": [target["x"], target["y"]]}]}


# --- Cases -----------------------------------------------------------------------------------

def case_garbage_bytes():
    d = Daemon()
    try:
        c = d.client()
        c.send_raw(b"GET / HTTP/1.1\r\nHost: x\r\n\r\n")
        errs = read_close_error(c)
        expect(errs and errs[0]["error"]["code"] == "frame-too-large" and errs[0]["re"] is None,
               f"garbage gets frame-too-large then close: {errs}", d)
        still_serves(d)
    finally:
        d.stop()


def case_oversized_length():
    d = Daemon()
    try:
        c = d.client()
        c.send_raw(struct.pack(">I", 16 * 1024 * 1024 + 1) + b"{}")
        errs = read_close_error(c)
        expect(errs and errs[0]["error"]["code"] == "frame-too-large", f"oversized: {errs}", d)
        c2 = d.client()
        c2.send_raw(struct.pack(">I", 0))
        errs = read_close_error(c2)
        expect(errs and errs[0]["error"]["code"] == "bad-frame", f"zero length: {errs}", d)
        still_serves(d)
    finally:
        d.stop()


def case_invalid_json():
    d = Daemon()
    try:
        c = d.client()
        payload = b'{"type": "status", "id": '
        c.send_raw(struct.pack(">I", len(payload)) + payload)
        errs = read_close_error(c)
        expect(errs and errs[0]["error"]["code"] == "bad-json", f"invalid json: {errs}", d)
        still_serves(d)
    finally:
        d.stop()


def case_unknown_type():
    d = Daemon()
    try:
        c = d.client()
        c.hello()
        e = expect_error(lambda: c.request("fly.to.moon"), "unknown-type", d)
        expect("fly.to.moon" in e.message, "the message names the type", d)
        c.request("status")  # the connection stays usable
        still_serves(d)
    finally:
        d.stop()


def case_request_before_hello():
    d = Daemon()
    try:
        c = d.client()
        expect_error(lambda: c.request("status"), "not-hello", d)
        c.hello()
        c.request("status")
        still_serves(d)
    finally:
        d.stop()


def case_second_controller_busy():
    d = Daemon()
    try:
        a = d.client()
        a.hello(role="controller", client="first")
        b = d.client()
        expect_error(lambda: b.hello(role="controller", client="second"), "busy", d)
        b.hello(role="observer", client="second")  # may stay as an observer
        a.request("status")
        still_serves(d)
    finally:
        d.stop()


def case_observer_forbidden():
    d = Daemon()
    try:
        o = d.client()
        o.hello(role="observer")
        for t, f in [("learn.start", {"modality": "lights"}), ("estop", {}), ("teleop", {"v": 0.1, "w": 0})]:
            expect_error(lambda: o.request(t, **f), "forbidden", d)
        o.request("status")
        still_serves(d)
    finally:
        d.stop()


def case_token_required():
    tok = tempfile.NamedTemporaryFile("w", delete=False)
    tok.write("s3cret\n")
    tok.close()
    d = Daemon(extra=["--token-file", tok.name])
    try:
        c = d.client()
        expect_error(lambda: c.hello(), "unauthorized", d)
        expect_error(lambda: c.hello(token="wrong"), "unauthorized", d)
        expect_error(lambda: c.hello(token="s3cre"), "unauthorized", d)  # a prefix
        expect_error(lambda: c.hello(token="s3cret2"), "unauthorized", d)  # an extension
        c.hello(token="s3cret")
        c.request("status")
    finally:
        d.stop()
    # Beyond loopback without a token the daemon refuses to start.
    p = subprocess.run([ARGS.daemon, "--sim", ARGS.scenario, "--listen", "0.0.0.0:0"],
                       capture_output=True, text=True, timeout=30)
    expect(p.returncode == 2 and "requires --token-file" in p.stderr, f"refused: {p.stderr}")


def case_wrong_checksum():
    d = Daemon()
    try:
        c = d.client()
        c.hello()
        m = learn(c)
        text = json.dumps(back_mission(c, m))
        expect_error(lambda: c.request("mission.upload", mission_json=text, sha256="0" * 64), "checksum", d)
        # Nothing was stored: no mission m1 exists to start, and the next upload is m1
        # (`status.mission` is the running mission, null after any upload, so it proves nothing).
        expect_error(lambda: c.request("mission.start", mission_id="m1"), "unknown-mission", d)
        sha = hashlib.sha256(text.encode("utf-8")).hexdigest()
        got = c.request("mission.upload", mission_json=text, sha256=sha)["mission_id"]
        expect(got == "m1", f"the refused upload took an id: the next one is {got!r}", d)
        still_serves(d)
    finally:
        d.stop()


def micrometres(j):
    """`j` with every float rounded to 6 decimals."""
    if isinstance(j, float):
        return round(j, 6)
    if isinstance(j, list):
        return [micrometres(x) for x in j]
    if isinstance(j, dict):
        return {k: micrometres(v) for k, v in j.items()}
    return j


def case_mission_read_back():
    """mission.get returns the stored mission, as the robot serialises it, with its digest; an
    observer may ask; an unknown id is unknown-mission."""
    d = Daemon()
    try:
        c = d.client()
        c.hello()
        m = learn(c)
        sent = back_mission(c, m)
        text = json.dumps(sent, indent=1)  # any spacing: the robot answers in its own
        sha = hashlib.sha256(text.encode("utf-8")).hexdigest()
        mid = c.request("mission.upload", mission_json=text, sha256=sha)["mission_id"]
        o = d.client()
        o.hello(role="observer")
        for who in (c, o):
            got = who.request("mission.get", mission_id=mid)
            expect(got["mission_id"] == mid, f"mission.get answered for {got['mission_id']!r}", d)
            back = got["mission_json"]
            expect(hashlib.sha256(back.encode("utf-8")).hexdigest() == got["sha256"],
                   "the read-back digest is not that of the read-back text", d)
            # The robot writes coordinates to the micrometre (formats.md): compare at that.
            expect(micrometres(json.loads(back)) == micrometres(sent),
                   f"the robot stored another mission: {back}", d)
        expect_error(lambda: c.request("mission.get", mission_id="m99"), "unknown-mission", d)
        still_serves(d)
    finally:
        d.stop()


def case_whole_or_nothing():
    """A good mission, then refused uploads (wrong checksum, other map, a frame cut off when
    the connection drops): the good one is still the stored one, still starts, and ids go on."""
    d = Daemon(speed=5)
    try:
        c = d.client()
        c.hello()
        m = learn(c)
        good = back_mission(c, m)
        expect(c.upload_mission(good) == "m1", "the first upload is m1", d)
        # The refused missions differ in their steps too: a robot that stored one over m1
        # would hand back other steps under m1.
        other = back_mission(c, m)
        other["name"] = "other"
        target = m["lights"][-5]
        other["steps"].append({"kind": "segment", "from": other["steps"][0]["to"],
                               "to": [target["x"], target["y"]]})
        text = json.dumps(other)
        expect_error(lambda: c.request("mission.upload", mission_json=text, sha256="0" * 64),
                     "checksum", d)
        foreign = dict(other, map_id="f" * 64)
        expect_error(lambda: c.upload_mission(foreign), "map-mismatch", d)
        # Half an upload frame, then the connection drops: nothing of it may be stored.
        digest = hashlib.sha256(text.encode("utf-8")).hexdigest()
        payload = json.dumps({"type": "mission.upload", "id": 99, "mission_json": text,
                              "sha256": digest}).encode("utf-8")
        frame = struct.pack(">I", len(payload)) + payload
        c.send_raw(frame[:len(frame) // 2])
        c.close()
        # The controller slot frees once the robot has seen the connection go.
        deadline = time.monotonic() + 30
        while True:
            c2 = d.client()
            try:
                c2.hello()
                break
            except ProtocolError as e:
                c2.close()
                expect(e.code == "busy" and time.monotonic() < deadline,
                       f"hello after the drop: {e.code}", d)
                time.sleep(0.1)
        expect_error(lambda: c2.request("mission.start", mission_id="m2"), "unknown-mission", d)
        stored = json.loads(c2.request("mission.get", mission_id="m1")["mission_json"])
        expect(micrometres(stored) == micrometres(good),
               f"m1 is no longer the good mission after the refused uploads: {stored}", d)
        c2.request("mission.start", mission_id="m1")
        st = c2.request("status")
        expect(st["state"] == "navigating" and (st["mission"] or {}).get("id") == "m1",
               f"m1 runs after the refused uploads: {st}", d)
        c2.request("mission.abort")
        expect(c2.upload_mission(good) == "m2", "the refused uploads took no id", d)
        still_serves(d)
    finally:
        d.stop()


def case_error_codes():
    """Documented refusals (docs/protocol.md §8) by their codes, each leaving the robot serving."""
    d = Daemon()
    try:
        c = d.client()
        expect_error(lambda: c.request("hello", protocol=2, client="future", role="controller"),
                     "protocol-version", d)
        c.hello()  # the refused hello left the connection open and un-greeted
        expect_error(lambda: c.hello(), "bad-state", d)  # a second hello
        expect_error(lambda: c.request("map.get"), "no-map", d)
        expect_error(lambda: c.upload_mission({"format": "waymark-mission", "version": 1,
                                               "map_id": "0" * 64, "name": "x",
                                               "steps": [{"kind": "segment", "from": [0, 0],
                                                          "to": [1, 0]}]}),
                     "no-map", d)
        c.request("learn.start", modality="lights")
        e = expect_error(lambda: c.request("learn.stop"), "learning-failed", d)
        expect(e.message, "learning-failed says why", d)
        expect(c.request("status")["state"] == "idle", "idle after a failed learning", d)
        still_serves(d)
    finally:
        d.stop()


def case_controller_loss_aborts():
    """The controller's connection drops mid-mission: observers hear the mission aborted, with
    the reason, and the controller slot is free again."""
    d = Daemon(speed=5)
    try:
        c = d.client()
        c.hello()
        m = learn(c)
        mid = c.upload_mission(back_mission(c, m))
        o = d.client()
        o.hello(role="observer")
        c.request("mission.start", mission_id=mid)
        c.close()
        ev = o.wait_event(lambda e: e["type"] == "event.mission" and e.get("state") != "running",
                          timeout=60)
        expect(ev["state"] == "aborted" and ev.get("reason") == "controller disconnected",
               f"expected aborted (controller disconnected), got {ev}", d)
        c2 = d.client()
        c2.hello()  # the slot is free: the robot handled the drop before telling observers
        still_serves(d)
    finally:
        d.stop()


def case_sim_bad_scenario():
    """waymarkd --sim with a malformed scenario exits 2 naming the file and the problem."""
    with tempfile.TemporaryDirectory() as tmp:
        bad = os.path.join(tmp, "bad.json")
        with open(bad, "w") as f:
            f.write('{"format": "waymark-scenario", "version": 1, ')
        p = subprocess.run([ARGS.daemon, "--sim", bad, "--listen", "127.0.0.1:0"],
                           capture_output=True, text=True, timeout=30)
        expect(p.returncode == 2 and bad in p.stderr, f"exit {p.returncode}: {p.stderr}")
        p = subprocess.run([ARGS.daemon, "--sim", os.path.join(tmp, "missing.json"),
                            "--listen", "127.0.0.1:0"], capture_output=True, text=True, timeout=30)
        expect(p.returncode == 2 and "missing.json" in p.stderr, f"exit {p.returncode}: {p.stderr}")


def case_map_mismatch():
    d = Daemon()
    try:
        c = d.client()
        c.hello()
        m = learn(c)
        mission = back_mission(c, m)
        mission["map_id"] = "f" * 64
        expect_error(lambda: c.upload_mission(mission), "map-mismatch", d)
        still_serves(d)
    finally:
        d.stop()


def case_not_at_start():
    d = Daemon()
    try:
        c = d.client()
        c.hello()
        m = learn(c)
        mid = c.upload_mission(back_mission(c, m, far=True))
        expect_error(lambda: c.request("mission.start", mission_id=mid), "not-at-start", d)
        expect(c.request("status")["state"] == "idle", "still idle", d)
        still_serves(d)
    finally:
        d.stop()


def case_controller_disconnect_stops():
    d = Daemon(speed=5)
    try:
        c = d.client()
        c.hello()
        m = learn(c)
        mid = c.upload_mission(back_mission(c, m))
        c.request("mission.start", mission_id=mid)
        c.request("telemetry.subscribe", rate_hz=20)
        c.wait_event(lambda e: e["type"] == "event.telemetry" and e["velocity"]["v"] > 0.05, timeout=60)
        c.close()
        o = d.client()
        o.hello(role="observer")
        o.request("telemetry.subscribe", rate_hz=20)
        ev = o.wait_event(lambda e: e["type"] == "event.telemetry", timeout=30)
        expect(ev["state"] == "stopped" and ev["velocity"]["v"] == 0 and ev["velocity"]["w"] == 0,
               f"robot stopped: {ev}", d)
        still_serves(d)
    finally:
        d.stop()


def case_twenty_observers():
    d = Daemon()
    try:
        obs = []
        for i in range(20):
            c = d.client()
            c.hello(role="observer", client=f"obs{i}")
            c.request("telemetry.subscribe", rate_hz=20)
            obs.append(c)
        for c in obs:
            for _ in range(3):
                ev = c.wait_event(lambda e: e["type"] == "event.telemetry", timeout=30)
                expect("pose" in ev and "t" in ev, "telemetry has pose and time", d)
        still_serves(d)
    finally:
        d.stop()


def case_full_mission():
    """The whole loop: learn a tour, download the map, upload a mission, follow it to the end."""
    d = Daemon()
    try:
        c = d.client()
        hello = c.hello()
        expect(hello["simulation"] is True, "simulated robot", d)
        m = learn(c)
        expect(len(m["lights"]) >= 5 and len(m["trajectory"]) > 100, "a real map", d)
        mid = c.upload_mission(back_mission(c, m))
        c.request("mission.start", mission_id=mid)
        c.request("telemetry.subscribe", rate_hz=10)
        done = c.wait_event(lambda e: e["type"] == "event.mission" and e["state"] in ("done", "failed", "aborted"),
                            timeout=300)
        expect(done["state"] == "done", f"mission done: {done}", d)
        target = m["lights"][-3]
        st = c.request("status")
        err = math.hypot(st["pose"]["x"] - target["x"], st["pose"]["y"] - target["y"])
        expect(err < 0.25, f"estimate at the goal ({err:.3f} m)", d)
        rc = d.stop()
        expect(rc == 0, f"clean exit on SIGTERM (rc {rc})", d)
    finally:
        if d.proc.poll() is None:
            d.stop()


def case_cli_scenario_over_tcp():
    """waymark-cli scenario run --robot drives a running daemon through a whole scenario."""
    d = Daemon(speed=100)
    try:
        report = os.path.join(d.dir, "report.json")
        p = subprocess.run([ARGS.cli, "scenario", "run", ARGS.scenario, "--robot", f"127.0.0.1:{d.port}",
                            "--report", report], capture_output=True, text=True, timeout=280)
        expect(p.returncode == 0, f"cli exit {p.returncode}: {p.stderr}", d)
        r = json.load(open(report))
        expect(r["robot"] == "remote" and r["learning"]["light_instances"] > 0, f"report: {r}", d)
        for route in r["routes"]:
            expect(route["end_state"] == "done" and route["reached"], f"route: {route}", d)
            expect(route["arrival_error_m"] < 0.3, f"arrival: {route}", d)
        still_serves(d)
    finally:
        d.stop()


def case_converted_mission_with_report():
    """A mission written by `waymark-cli route convert`, route-health report included, is the
    file the robot takes: its map learned here, corrected and converted by the CLI, uploaded as
    written."""
    d = Daemon()
    try:
        c = d.client()
        c.hello()
        m = learn(c)
        robot_path = os.path.join(d.dir, "robot-map.json")
        with open(robot_path, "w", encoding="utf-8") as f:
            json.dump(m, f)
        user_path = os.path.join(d.dir, "user-map.json")
        p = subprocess.run([ARGS.cli, "correct", robot_path, "-o", user_path],
                           capture_output=True, text=True, timeout=60)
        expect(p.returncode == 0, f"correct: exit {p.returncode}: {p.stderr}", d)
        lights = json.load(open(user_path))["lights"]
        # From the light furthest from the tour's start (A, the map's origin, where the corridor
        # ends toward -x) to 15 m beyond A: too long without a light, so the report warns.
        a = min(lights, key=lambda l: math.hypot(l["x"], l["y"]))
        far = max(lights, key=lambda l: math.hypot(l["x"] - a["x"], l["y"] - a["y"]))
        route_path = os.path.join(d.dir, "route.json")
        with open(route_path, "w", encoding="utf-8") as f:
            json.dump({"format": "waymark-route", "version": 1, "name": "long",
                       "waypoints": [{"light": far["id"]},
                                     {"light": a["id"], "offset": [-15.0, 0.0]}]}, f)
        mission_path = os.path.join(d.dir, "mission.json")
        p = subprocess.run([ARGS.cli, "route", "convert", "--robot-map", robot_path, "--user-map",
                            user_path, "--route", route_path, "-o", mission_path],
                           capture_output=True, text=True, timeout=60)
        expect(p.returncode == 0, f"route convert: exit {p.returncode}: {p.stderr}", d)
        expect("warning: segment" in p.stderr, f"a gap warning: {p.stderr}", d)
        text = open(mission_path, encoding="utf-8").read()
        expect(json.loads(text)["report"]["health"], "the mission carries its report", d)
        sha = hashlib.sha256(text.encode("utf-8")).hexdigest()
        got = c.request("mission.upload", mission_json=text, sha256=sha)["mission_id"]
        expect(got == "m1", f"uploaded as {got!r}", d)
        still_serves(d)
    finally:
        d.stop()


def case_markers_mission():
    """Markers over TCP: learn at the scenario's observation points (carried there with
    sim.place), download the marker map, walk to a destination. Needs a markers scenario."""
    scenario = json.load(open(ARGS.scenario))
    points = scenario["learn"]["observation_points"]
    task = scenario["tasks"][0]
    d = Daemon(speed=200)
    try:
        c = d.client()
        c.hello()
        c.request("learn.start", modality="markers")
        for p in points:
            c.request("sim.place", x=p["x"], y=p["y"], theta=p.get("theta", 0.0))
            if p is points[0]:
                # The reply comes when the head sweep has ended; meanwhile the daemon serves
                # others, and a later request on this connection is answered after it.
                first, second = c.next_id, c.next_id + 1
                c.next_id += 2
                c.send(dict(type="learn.mark", id=first, observation_point=p["name"]))
                c.send(dict(type="status", id=second))
                o = d.client()
                o.hello(role="observer", client="watcher")
                expect(o.request("status")["state"] == "learning", "an observer is served", d)
                o.close()
                replies = []
                while len(replies) < 2:
                    msg = c.read_message()
                    expect(msg is not None, "connection open", d)
                    if msg["type"] == "reply":
                        replies.append(msg)
                    else:
                        c.events.append(msg)
                expect([m["re"] for m in replies] == [first, second], f"replies in order: {replies}", d)
                expect(all(m["ok"] for m in replies), f"replies ok: {replies}", d)
                r = replies[0]
            else:
                r = c.request("learn.mark", observation_point=p["name"])
            expect(r["observation_point"] == p["name"] and len(r["codes"]) >= 2 and r["added"],
                   f"codes mapped at {p['name']}: {r}", d)
            ev = c.wait_event(lambda e: e["type"] == "event.learn" and e["state"] == "observation-point",
                              timeout=60)
            expect(ev["observation_point"] == p["name"], f"event.learn: {ev}", d)
        map_id = c.request("learn.stop")["map_id"]
        expect(len(map_id) == 64, "marker map id", d)
        reply = c.request("map.get")
        expect("map" not in reply, "no robot map beside the marker map", d)
        m = reply["marker_map"]
        expect(m["format"] == "waymark-marker-map" and len(m["local_maps"]) == len(points),
               f"marker map: {len(m['local_maps'])} local maps", d)
        expect(len(m["global_maps"]) == 1, f"one global map, got {len(m['global_maps'])}", d)
        gid = m["global_maps"][0]["id"]
        expect(c.request("status")["map_id"] == map_id, "status names the marker map", d)
        # The global map's frame is the first observation point's (facing +x).
        o1 = points[0]
        dest = [task["to"][0] - o1["x"], task["to"][1] - o1["y"]]
        mission = {"format": "waymark-marker-mission", "version": 1, "name": task["name"],
                   "global_map": gid, "destination": dest}
        expect_error(lambda: c.upload_mission(dict(mission, global_map=gid + 5)), "map-mismatch", d)
        expect_error(lambda: c.upload_mission(dict(mission, destination=[1, "x"])), "bad-mission", d)
        mid = c.upload_mission(mission)
        c.request("sim.place", x=task["from"][0], y=task["from"][1], theta=task["from"][2])
        c.request("telemetry.subscribe", rate_hz=5)
        c.request("mission.start", mission_id=mid)
        end = c.wait_event(lambda e: e["type"] == "event.mission" and e["state"] in ("done", "failed", "aborted"),
                           timeout=600)
        expect(end["state"] == "done", f"mission done: {end}", d)
        tel = c.wait_event(lambda e: e["type"] == "event.telemetry" and e["state"] == "idle", timeout=60)
        truth = tel["truth_pose"]
        err = math.hypot(truth["x"] - task["to"][0], truth["y"] - task["to"][1])
        # done: the estimate within the 0.1 m arrival tolerance; the truth adds the
        # localisation error.
        expect(err < 0.15, f"true final position {err:.3f} m from the goal", d)
        est = math.hypot(tel["pose"]["x"] - dest[0], tel["pose"]["y"] - dest[1])
        expect(est <= 0.1 + 1e-6, f"estimate {est:.3f} m from the destination", d)
        still_serves(d)
    finally:
        d.stop()


def case_topo_exploration():
    """The topological modality over TCP: learn.start topo explores by itself until every
    corridor is explored, map.get returns the topo_map, and a localisation mission after being
    carried ends done with the robot's state in telemetry. Needs a topological scenario."""
    scenario = json.load(open(ARGS.scenario))
    d = Daemon(speed=40)
    try:
        c = d.client()
        c.hello()
        c.request("telemetry.subscribe", rate_hz=50)
        c.request("learn.start", modality="topo")
        end = c.wait_event(lambda m: m.get("type") == "event.learn" and
                           m.get("state") in ("explored", "exploration-limit"), timeout=300)
        expect(end["state"] == "explored", f"exploration complete: {end}", d)
        map_id = c.request("learn.stop")["map_id"]
        topo = c.request("map.get")["topo_map"]
        expect(topo["format"] == "waymark-topo-map" and topo["map_id"] == map_id,
               f"map.get topo_map: {topo.get('format')} {topo.get('map_id')}", d)
        expect(len(topo["nodes"]) >= 3 and len(topo["branches"]) >= 3,
               f"a map of junctions: {len(topo['nodes'])} nodes", d)
        mission = json.dumps({"format": "waymark-topo-mission", "version": 1, "map_id": map_id})
        up = c.request("mission.upload", mission_json=mission,
                       sha256=hashlib.sha256(mission.encode()).hexdigest())
        c.request("mission.start", mission_id=up["mission_id"])
        topo_t = []  # telemetry of the mission carries the topological state or the belief

        def mission_end(m):
            if m.get("type") == "event.telemetry" and "topo" in m:
                topo_t.append(m["topo"])
            return m.get("type") == "event.mission" and m.get("state") in ("done", "failed",
                                                                            "aborted")
        done = c.wait_event(mission_end, timeout=300)
        expect(done["state"] == "done", f"localised: {done}", d)
        expect(topo_t and all("belief" in t and "state" in t for t in topo_t),
               f"telemetry carries `topo` during the mission: {topo_t[:2]}", d)
        # A mission to a node the map does not have is refused whole.
        bad = json.dumps({"format": "waymark-topo-mission", "version": 1, "map_id": map_id,
                          "destination": {"node": "lab", "toward": "n1", "distance": 1}})
        expect_error(lambda: c.request("mission.upload", mission_json=bad,
                                       sha256=hashlib.sha256(bad.encode()).hexdigest()),
                     "bad-mission", d)
        c.close()
    finally:
        d.stop()


def upload(c, doc):
    text = json.dumps(doc)
    return c.request("mission.upload", mission_json=text,
                     sha256=hashlib.sha256(text.encode("utf-8")).hexdigest())["mission_id"]


def case_state_survives_restart():
    """--state-dir: a daemon killed without warning (SIGKILL) and started again on the same
    directory serves the map and the missions it had, byte for byte, under the same ids; the
    next upload gets a new id; a state file that cannot be read is kept aside and the robot
    starts without a map, still serving."""
    state = tempfile.mkdtemp(prefix="waymarkd-state-")
    d = Daemon(extra=("--state-dir", state))
    try:
        c = d.client()
        c.hello()
        m = learn(c)
        m1 = upload(c, back_mission(c, m))
        m2 = upload(c, back_mission(c, m))
        before_map = c.request_raw("map.get")
        before = [c.request_raw("mission.get", mission_id=i) for i in (m1, m2)]
        expect(os.path.exists(os.path.join(state, "robot-state.json")), "no state file written", d)
        leftovers = [f for f in os.listdir(state) if f != "robot-state.json"]
        expect(not leftovers, f"temporary files left in the state directory: {leftovers}", d)
    finally:
        d.proc.kill()  # a crash: no shutdown handler runs
        d.proc.wait()
    d = Daemon(extra=("--state-dir", state))
    try:
        expect("restored map " + m["map_id"] in d.output(), "the log does not say what it restored", d)
        c = d.client()
        c.hello()
        expect(c.request("status").get("map_id") == m["map_id"], "status names another map", d)
        expect(c.request_raw("map.get") == before_map, "map.get differs after the restart", d)
        after = [c.request_raw("mission.get", mission_id=i) for i in (m1, m2)]
        expect(after == before, "mission.get differs after the restart", d)
        m3 = upload(c, back_mission(c, m))
        expect(m3 not in (m1, m2), f"a new mission reuses an id: {m3}", d)
        # Known and checked against the restored map (the simulated robot restarted at its start,
        # far from the mission's first point): not unknown-mission.
        expect_error(lambda: c.request("mission.start", mission_id=m1), "not-at-start", d)
    finally:
        d.stop()
    # The file damaged (a disk error, a hand edit): kept as .bad, the robot serves without a map.
    path = os.path.join(state, "robot-state.json")
    with open(path, "r+") as f:
        text = f.read()
        f.seek(0)
        f.write(text[: len(text) // 2])
        f.truncate()
    d = Daemon(extra=("--state-dir", state))
    try:
        expect("state unusable" in d.output() and os.path.exists(path + ".bad"),
               "a damaged state file was not set aside", d)
        c = d.client()
        c.hello()
        expect_error(lambda: c.request("map.get"), "no-map", d)
        still_serves(d)
    finally:
        d.stop()


def case_config_file():
    """--config: the file's keys run the daemon; a command-line option wins; --check-config says
    what is wrong with a file, naming its line, and exits 2 (0 for a valid one)."""
    tmp = tempfile.mkdtemp(prefix="waymarkd-conf-")
    conf = os.path.join(tmp, "waymarkd.conf")
    state = os.path.join(tmp, "state")
    with open(conf, "w") as f:
        f.write("# a comment\nlisten = 127.0.0.1:1\nbackend = sim\n"
                f"sim_scenario = {os.path.abspath(ARGS.scenario)}\nstate_dir = {state}\n")
    ok = subprocess.run([ARGS.daemon, "--check-config", "--config", conf], capture_output=True,
                        text=True, timeout=60)
    expect(ok.returncode == 0 and "is valid" in ok.stdout, f"valid file refused: {ok.stderr}")
    bad_files = {
        "listen = here\n": ":1: listen: expected HOST:PORT",
        "lisen = 1\n": ':1: unknown key "lisen"',
        "backend = sim\nbackend = sim\n": ':2: "backend" is given twice',
        "backend = ros\n": ':1: backend: "ros" is not a backend',
        "just words\n": ":1: expected key = value",
        "listen = 192.0.2.1:7600\nsim_scenario = " + os.path.abspath(ARGS.scenario) + "\n":
            "listening beyond loopback",
    }
    for text, message in bad_files.items():
        with open(conf + ".bad", "w") as f:
            f.write(text)
        r = subprocess.run([ARGS.daemon, "--check-config", "--config", conf + ".bad"],
                           capture_output=True, text=True, timeout=60)
        expect(r.returncode == 2 and message in r.stderr,
               f"{text!r}: expected exit 2 and {message!r}, got {r.returncode}: {r.stderr}")
    # Run from the file; the command line's --listen (port 0, from Daemon) wins over port 1.
    d = Daemon(extra=("--config", conf))
    try:
        expect(d.port != 1, "the command line did not win over the file", d)
        expect(os.path.isdir(state), "state_dir from the file was not used", d)
        still_serves(d)
    finally:
        d.stop()


def case_client_limit():
    """--max-clients 3: two observers fill the observers' slots (the last is the controller's), a
    third observer is refused with too-many-clients and closed, the controller still gets in,
    and a fourth connection is refused at once."""
    d = Daemon(extra=["--max-clients", "3"])
    try:
        observers = [d.client() for _ in range(2)]
        for i, o in enumerate(observers):
            o.hello(role="observer", client=f"observer {i}")
        third = d.client()
        third.send({"type": "hello", "id": 1, "protocol": 1, "client": "third", "role": "observer"})
        errs = read_close_error(third)
        expect([(e["error"]["code"], e["re"]) for e in errs] == [("too-many-clients", 1)],
               f"a third observer's hello gets too-many-clients, then the connection closes: {errs}", d)
        controller = d.client()
        controller.hello(role="controller", client="controller")
        expect(controller.request("status")["state"] == "idle", "the controller is served", d)
        fourth = d.client()
        errs = read_close_error(fourth)
        expect(errs and errs[0]["error"]["code"] == "too-many-clients" and errs[0]["re"] is None,
               f"a connection beyond 3 is refused before any request: {errs}", d)
        expect("at most 3 connections" in errs[0]["error"]["message"], errs[0]["error"]["message"])
        observers[0].close()
        deadline = time.monotonic() + 30
        while True:
            try:
                still_serves(d)
                break
            except (ProtocolError, ConnectionError, socket.timeout):
                expect(time.monotonic() < deadline, "a slot frees when an observer leaves", d)
                time.sleep(0.2)
    finally:
        d.stop()
    for option, value in (("--max-clients", "1"), ("--max-queue", "100"), ("--hello-timeout", "0")):
        p = subprocess.run([ARGS.daemon, "--sim", ARGS.scenario, option, value],
                           capture_output=True, text=True, timeout=30)
        expect(p.returncode == 2 and option + ": expected" in p.stderr, f"{option} {value}: {p.stderr}")


def case_hello_timeout():
    """A connection that says nothing gets hello-timeout and is closed; one that said hello
    stays."""
    d = Daemon(extra=["--hello-timeout", "0.5"])
    try:
        greeted = d.client()
        greeted.hello(role="observer", client="greeted")
        silent = d.client()
        errs = read_close_error(silent)
        expect([e["error"]["code"] for e in errs] == ["hello-timeout"],
               f"silence gets hello-timeout, then close: {errs}", d)
        expect(errs[0]["error"]["message"] == "no hello within 0.5 s", errs[0]["error"]["message"])
        time.sleep(1.0)  # well past the timeout: the greeted connection must still be there
        expect(greeted.request("status")["state"] == "idle", "a greeted client is kept", d)
        still_serves(d)
    finally:
        d.stop()


def case_slow_observer_dropped():
    """An observer that sends requests but never reads its replies is dropped once 64 KiB wait
    unsent; the controller, connected all along, is served throughout, and so are new clients."""
    d = Daemon(extra=["--max-queue", "65536"])
    try:
        controller = d.client()
        controller.hello(role="controller", client="controller")
        slow = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        slow.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)  # a small window: Qt queues
        slow.connect(("127.0.0.1", d.port))
        def frame(obj):
            b = json.dumps(obj).encode()
            return struct.pack(">I", len(b)) + b
        slow.sendall(frame({"type": "hello", "id": 1, "protocol": 1, "client": "slow",
                            "role": "observer"}))
        burst = b"".join(frame({"type": "status", "id": i}) for i in range(2, 5002))
        dropped = False
        for _ in range(200):  # at most 1M requests; each ~200-byte reply stays unread
            try:
                slow.sendall(burst)
            except (BrokenPipeError, ConnectionResetError):
                dropped = True
                break
            expect(controller.request("status")["state"] == "idle",
                   "the controller is answered while an observer lags", d)
            if "reads too slowly" in d.output():
                dropped = True
                break
        expect(dropped, "the slow observer was dropped", d)
        expect("dropping a client that reads too slowly" in d.output(), "the drop is logged", d)
        expect(controller.request("status")["state"] == "idle", "the controller is still served", d)
        slow.close()
        still_serves(d)
    finally:
        d.stop()

TLS_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "tls")
# `openssl x509 -noout -fingerprint -sha256 -in tests/data/tls/robot.crt`
ROBOT_SHA256 = ("38:BA:6F:3C:6A:C9:F9:E5:14:84:EF:15:9A:E3:19:1B:F7:6A:2F:A6:98:63:EB:E8:6A:79:"
                "5C:6D:12:9A:C6:D8")


def tls_args(name="robot"):
    return ("--tls-cert", os.path.join(TLS_DIR, name + ".crt"),
            "--tls-key", os.path.join(TLS_DIR, name + ".key"))


def cli_status(d, *extra):
    """Runs `waymark-cli robot status` against daemon `d` with stdin not a terminal."""
    return subprocess.run([ARGS.cli, "robot", "status", "--robot", f"127.0.0.1:{d.port}", *extra],
                          capture_output=True, text=True, timeout=60, stdin=subprocess.DEVNULL)


def case_tls_session():
    """A TLS robot: a TLS client is served (the token inside the encryption) and sees the
    certificate the daemon logs; a plain client gets tls-required in plain text."""
    token = os.path.join(tempfile.mkdtemp(prefix="waymark-tls-"), "token")
    with open(token, "w") as f:
        f.write("s3cret\n")
    d = Daemon(extra=(*tls_args(), "--token-file", token, "--hello-timeout", "2"))
    try:
        # A client that starts a handshake and stalls is cut off at the hello timeout.
        stall = socket.create_connection(("127.0.0.1", d.port), timeout=30)
        stall.sendall(b"\x16\x03\x01\x00\x40")  # a TLS record header, no body
        expect(stall.recv(100) == b"", "a stalled handshake is closed", d)
        expect("closing a connection during its TLS handshake: hello-timeout" in d.output(),
               "the stalled handshake is logged", d)
        stall.close()
        expect("TLS, certificate SHA-256 " + ROBOT_SHA256 in d.output(),
               "the daemon logs its certificate's fingerprint", d)
        c = d.client(tls=True)
        expect(c.certificate_sha256 == ROBOT_SHA256, f"served {c.certificate_sha256}", d)
        expect_error(lambda: c.hello(token="wrong"), "unauthorized", d)
        c.hello(token="s3cret")
        expect(c.request("status")["state"] == "idle", "status over TLS", d)
        # Telemetry flows over TLS too.
        c.request("telemetry.subscribe", rate_hz=20)
        c.wait_event(lambda e: e["type"] == "event.telemetry", timeout=30)
        c.close()
        # A plain client: a readable error, not a reset.
        plain = d.client()
        plain.send({"type": "hello", "id": 1, "protocol": 1, "client": "plain", "role": "observer"})
        errors = read_close_error(plain)
        expect(len(errors) == 1 and errors[0]["error"]["code"] == "tls-required" and
               errors[0]["re"] is None and "TLS connections only" in errors[0]["error"]["message"],
               f"plain client to a TLS port: {errors}", d)
        expect(d.proc.poll() is None, "the daemon still runs", d)
        c = d.client(tls=True)
        c.hello(role="observer", token="s3cret")
        c.request("status")
    finally:
        d.stop()


def case_tls_refusal():
    """Over the connection limit a TLS client is refused after its handshake, so it can read
    too-many-clients instead of meeting a plain frame in the middle of TLS."""
    d = Daemon(extra=(*tls_args(), "--max-clients", "2"))
    try:
        idle = [socket.create_connection(("127.0.0.1", d.port), timeout=30) for _ in range(2)]
        c = d.client(tls=True)
        errors = read_close_error(c)
        expect(len(errors) == 1 and errors[0]["error"]["code"] == "too-many-clients",
               f"a TLS client over the limit: {errors}", d)
        for s_ in idle:
            s_.close()
        # Served again once the daemon has seen the two closes, which may come after the next
        # connection (sanitizer CI: refused once so): a refused client tries again.
        for _ in range(200):
            still_serves_tls = d.client(tls=True)
            try:
                still_serves_tls.hello(role="observer")
                break
            except ConnectionError:
                still_serves_tls.close()
                time.sleep(0.05)
        still_serves_tls.request("status")
    finally:
        d.stop()


def case_tls_pinning():
    """waymark-cli pins the robot's certificate like ssh: an unknown robot is refused in a
    script, trusted with --accept-new and remembered; a changed certificate is refused; a wrong
    --fingerprint is refused; plain against TLS and TLS against plain say what is wrong."""
    d = Daemon(extra=tls_args())
    work = tempfile.mkdtemp(prefix="waymark-pin-")
    known = os.path.join(work, "conf", "known_robots")
    address = f"127.0.0.1:{d.port}"
    try:
        r = cli_status(d, "--tls", "--known-robots", known)
        expect(r.returncode == 1 and f"the robot {address} is not in {known}" in r.stderr and
               ROBOT_SHA256 in r.stderr and "--accept-new" in r.stderr,
               f"unknown robot in a script: {r.returncode} {r.stderr}", d)
        expect(not os.path.exists(known), "nothing was remembered", d)

        r = cli_status(d, "--tls", "--accept-new", "--known-robots", known)
        expect(r.returncode == 0, f"--accept-new: {r.stderr}", d)
        out = json.loads(r.stdout)
        expect(out["certificate_sha256"] == ROBOT_SHA256 and out["status"]["state"] == "idle",
               f"status over TLS: {r.stdout}", d)
        expect(f"{address} {ROBOT_SHA256}" in open(known).read(), "the robot was remembered", d)

        r = cli_status(d, "--tls", "--known-robots", known)
        expect(r.returncode == 0, f"a known robot: {r.stderr}", d)

        r = cli_status(d, "--fingerprint", ROBOT_SHA256.replace(":", "").lower())
        expect(r.returncode == 0, f"--fingerprint, right: {r.stderr}", d)
        wrong = "00" + ROBOT_SHA256[2:]
        r = cli_status(d, "--fingerprint", wrong)
        expect(r.returncode == 1 and "not connecting" in r.stderr, f"--fingerprint, wrong: {r.stderr}", d)
        r = cli_status(d, "--fingerprint", "abc")
        expect(r.returncode == 2 and "expected 64 hex digits" in r.stderr, f"bad --fingerprint: {r.stderr}", d)

        r = cli_status(d)
        expect(r.returncode == 1 and "tls-required" in r.stderr, f"plain CLI to TLS: {r.stderr}", d)
    finally:
        d.stop()
    # The same address, another certificate (re-keyed, or someone else): refused, list kept.
    d = Daemon(extra=(*tls_args("other"), "--listen", address))
    try:
        r = cli_status(d, "--tls", "--accept-new", "--known-robots", known)
        expect(r.returncode == 1 and "has CHANGED" in r.stderr and ROBOT_SHA256 in r.stderr,
               f"changed certificate: {r.stderr}", d)
        expect(f"{address} {ROBOT_SHA256}" in open(known).read(), "the list was not changed", d)
    finally:
        d.stop()
    d = Daemon()
    try:
        r = cli_status(d, "--tls", "--accept-new", "--known-robots", known)
        expect(r.returncode == 1 and "TLS handshake" in r.stderr and "without --tls" in r.stderr,
               f"TLS CLI to a plain robot: {r.stderr}", d)
        still_serves(d)
    finally:
        d.stop()


def case_tls_options():
    """Beyond loopback a plain listener needs --insecure; TLS options are checked at start."""
    token = os.path.join(tempfile.mkdtemp(prefix="waymark-tlsopt-"), "token")
    with open(token, "w") as f:
        f.write("s3cret\n")
    base = [ARGS.daemon, "--check-config", "--sim", ARGS.scenario, "--token-file", token]

    def check(*extra):
        return subprocess.run([*base, *extra], capture_output=True, text=True, timeout=60)

    r = check("--listen", "0.0.0.0:7600")
    expect(r.returncode == 2 and "without TLS" in r.stderr and "--insecure" in r.stderr,
           f"plain beyond loopback: {r.stderr}")
    r = check("--listen", "0.0.0.0:7600", "--insecure")
    expect(r.returncode == 0 and "plain" in r.stdout, f"--insecure: {r.stdout} {r.stderr}")
    r = check("--listen", "0.0.0.0:7600", *tls_args())
    expect(r.returncode == 0 and ROBOT_SHA256 in r.stdout, f"TLS: {r.stdout} {r.stderr}")
    r = check("--tls-cert", os.path.join(TLS_DIR, "robot.crt"))
    expect(r.returncode == 2 and "--tls-cert needs --tls-key" in r.stderr, r.stderr)
    r = check("--tls-cert", os.path.join(TLS_DIR, "robot.crt"),
              "--tls-key", os.path.join(TLS_DIR, "other.key"))
    expect(r.returncode == 2 and "does not belong to the certificate" in r.stderr, r.stderr)
    conf = os.path.join(os.path.dirname(token), "waymarkd.conf")
    with open(conf, "w") as f:
        f.write(f"listen = 0.0.0.0:7600\ntoken_file = {token}\n"
                f"sim_scenario = {os.path.abspath(ARGS.scenario)}\ninsecure = maybe\n")
    r = subprocess.run([ARGS.daemon, "--check-config", "--config", conf], capture_output=True,
                       text=True, timeout=60)
    expect(r.returncode == 2 and ":4: insecure: expected true or false" in r.stderr, r.stderr)


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}

if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("--daemon", required=True)
    p.add_argument("--scenario", required=True)
    p.add_argument("--cli", default="waymark-cli")
    p.add_argument("case", nargs="?")
    p.add_argument("--list", action="store_true")
    ARGS = p.parse_args()
    if ARGS.list:
        print("\n".join(CASES))
        sys.exit(0)
    if ARGS.case not in CASES:
        print("unknown case", ARGS.case, file=sys.stderr)
        sys.exit(2)
    CASES[ARGS.case]()
    print("ok", ARGS.case)
