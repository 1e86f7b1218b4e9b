"""Starts the real parts of a Waymark fleet on loopback: a mosquitto broker, simulated waymarkd
robots with a learnt lights map, and waymark-vda5050 bridges, each child ending with this
process (Linux parent-death signal). Shared by the bridge tests and `tools/fleet_sim.py`."""
import ctypes
import json
import os
import shutil
import signal
import socket
import subprocess
import threading
import time

import paho.mqtt.client as mqtt


def _end_with_parent():
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for_port(port, timeout=20):
    end = time.time() + timeout
    while time.time() < end:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.5).close()
            return
        except OSError:
            time.sleep(0.05)
    raise RuntimeError(f"nothing listens on port {port} after {timeout} s")


class Child:
    """A program started with its output in a log file; stop() ends it (SIGTERM, then SIGKILL)."""

    def __init__(self, argv, log_path):
        self.argv = argv
        self.log_path = log_path
        self.log = open(log_path, "a")
        self.proc = subprocess.Popen(argv, stdout=self.log, stderr=subprocess.STDOUT,
                                     preexec_fn=_end_with_parent)

    def stop(self, sig=signal.SIGTERM):
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()

    def text(self):
        with open(self.log_path) as f:
            return f.read()


class Broker:
    """mosquitto on a loopback port; with `secure`, TLS (a certificate made for 127.0.0.1, its
    own authority: `self.ca`) and one user (`self.user`, `self.password`), anonymous refused."""

    def __init__(self, mosquitto, work, port=None, secure=False):
        self.mosquitto, self.work = mosquitto, work
        self.port = port or free_port()
        self.conf = os.path.join(work, "mosquitto.conf")
        lines = [f"listener {self.port} 127.0.0.1", "persistence false"]
        self.ca = self.user = self.password = None
        if secure:
            key, self.ca = os.path.join(work, "broker.key"), os.path.join(work, "broker.crt")
            subprocess.run(["openssl", "req", "-x509", "-newkey", "ec", "-pkeyopt",
                            "ec_paramgen_curve:prime256v1", "-nodes", "-keyout", key, "-out",
                            self.ca, "-days", "2", "-subj", "/CN=127.0.0.1", "-addext",
                            "subjectAltName=IP:127.0.0.1"], check=True, capture_output=True)
            self.user, self.password = "fleet", "s3cret-word"
            pw = os.path.join(work, "passwords")
            passwd = shutil.which("mosquitto_passwd") or "/usr/bin/mosquitto_passwd"
            subprocess.run([passwd, "-b", "-c", pw, self.user, self.password], check=True,
                           capture_output=True)
            lines += [f"certfile {self.ca}", f"keyfile {key}", "allow_anonymous false",
                      f"password_file {pw}"]
            # Started as root, mosquitto reads its files as the user "mosquitto".
            os.chmod(work, 0o755)
            for f in (key, self.ca, pw):
                os.chmod(f, 0o644)
        else:
            lines.append("allow_anonymous true")
        with open(self.conf, "w") as f:
            f.write("\n".join(lines) + "\n")
        self.child = None
        self.start()

    def start(self):
        self.child = Child([self.mosquitto, "-c", self.conf], os.path.join(self.work, "mosquitto.log"))
        wait_for_port(self.port)

    def kill(self):
        self.child.stop(signal.SIGKILL)


class Robot:
    """waymarkd --sim on a scenario, its lights map learnt by the scenario's tour (at once, or
    by learn() when `learn` is false: several robots may learn in parallel threads, but the
    daemon must be started by the main thread, whose end its parent-death signal follows)."""

    def __init__(self, daemon, cli, scenario, work, name, speed=20, learn=True):
        self.work = os.path.join(work, name)
        os.makedirs(self.work, exist_ok=True)
        port_file = os.path.join(self.work, "port")
        self.child = Child([daemon, "--sim", scenario, "--listen", "127.0.0.1:0", "--port-file",
                            port_file, "--speed", str(speed)], os.path.join(self.work, "waymarkd.log"))
        end = time.time() + 20
        while not (os.path.exists(port_file) and open(port_file).read().strip()):
            if time.time() > end or self.child.proc.poll() is not None:
                raise RuntimeError(f"waymarkd did not start: {self.child.text()}")
            time.sleep(0.05)
        self.port = int(open(port_file).read())
        self.robot_map = os.path.join(self.work, "robot-map.json")
        self.user_map = os.path.join(self.work, "user-map.json")
        self.cli, self.scenario = cli, scenario
        if learn:
            self.learn()

    def learn(self):
        subprocess.run([self.cli, "robot", "learn", "--robot", f"127.0.0.1:{self.port}",
                        "--scenario", self.scenario, "-o", self.robot_map, "--user-map",
                        self.user_map], check=True, timeout=600, capture_output=True, text=True)
        with open(self.user_map) as f:
            self.user = json.load(f)
        with open(self.robot_map) as f:
            self.robot = json.load(f)


class Proxy:
    """A TCP relay on loopback whose connections can be cut on purpose: a robot link lost
    (a Wi-Fi drop) without the robot or the bridge noticing anything but the socket."""

    def __init__(self, target_port):
        self.target = target_port
        self.server = socket.socket()
        self.server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.server.bind(("127.0.0.1", 0))
        self.server.listen(8)
        self.port = self.server.getsockname()[1]
        self.pairs = []
        self.lock = threading.Lock()
        threading.Thread(target=self._accept, daemon=True).start()

    def _accept(self):
        while True:
            try:
                a, _ = self.server.accept()
            except OSError:
                return
            b = socket.create_connection(("127.0.0.1", self.target))
            with self.lock:
                self.pairs.append((a, b))
            for src, dst in ((a, b), (b, a)):
                threading.Thread(target=self._pump, args=(src, dst), daemon=True).start()

    @staticmethod
    def _pump(src, dst):
        try:
            while True:
                data = src.recv(65536)
                if not data:
                    break
                dst.sendall(data)
        except OSError:
            pass
        for s in (src, dst):
            try:
                s.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass

    def cut(self):
        """Closes every relayed connection (new ones are relayed again)."""
        with self.lock:
            pairs, self.pairs = self.pairs, []
        for a, b in pairs:
            for s in (a, b):
                try:
                    s.shutdown(socket.SHUT_RDWR)
                    s.close()
                except OSError:
                    pass


class Bridge:
    def __init__(self, bridge, broker, robot, serial, extra=(), robot_port=None):
        self.serial = serial
        scheme = "mqtts" if broker.ca else "mqtt"
        self.argv = [bridge, "--broker", f"{scheme}://127.0.0.1:{broker.port}", "--robot",
                     f"127.0.0.1:{robot_port or robot.port}", "--user-map", robot.user_map,
                     "--serial", serial, *extra]
        if broker.ca:
            secret = os.path.join(robot.work, "mqtt-password")
            with open(secret, "w") as f:
                f.write(broker.password + "\n")
            self.argv += ["--mqtt-ca", broker.ca, "--mqtt-user", broker.user,
                          "--mqtt-password-file", secret]
        self.child = Child(self.argv, os.path.join(robot.work, f"bridge-{serial}.log"))


class Observer:
    """An MQTT client that records every message of the vehicles' topics (reconnecting)."""

    def __init__(self, port, topic="uagv/v2/#", broker=None):
        self.messages = []  # (receive time, topic, parsed JSON or the raw bytes)
        self.lock = threading.Condition()
        self.client = mqtt.Client(client_id=f"observer-{os.getpid()}-{time.time()}",
                                  clean_session=True)
        if broker is not None and broker.ca:
            self.client.tls_set(ca_certs=broker.ca)
            self.client.username_pw_set(broker.user, broker.password)
        self.client.on_connect = lambda c, u, f, rc: c.subscribe(topic, qos=1)
        self.client.on_message = self._on_message
        self.client.reconnect_delay_set(1, 2)
        self.client.connect("127.0.0.1", port, keepalive=5)
        self.client.loop_start()

    def _on_message(self, client, userdata, msg):
        try:
            body = json.loads(msg.payload)
        except ValueError:
            body = msg.payload
        with self.lock:
            self.messages.append((time.time(), msg.topic, body))
            self.lock.notify_all()

    def publish(self, topic, body):
        self.client.publish(topic, json.dumps(body), qos=0)

    def wait(self, predicate, timeout, what, after=None):
        """The first message (time, topic, body) received after the call (or since time `after`)
        for which predicate holds."""
        end = time.time() + timeout
        with self.lock:
            start = len(self.messages) if after is None else \
                next((i for i, m in enumerate(self.messages) if m[0] >= after), len(self.messages))
            while True:
                for m in self.messages[start:]:
                    if predicate(m[1], m[2]):
                        return m
                start = len(self.messages)
                left = end - time.time()
                if left <= 0:
                    raise AssertionError(f"timed out after {timeout} s waiting for {what}")
                self.lock.wait(left)

    def since(self, t):
        with self.lock:
            return [m for m in self.messages if m[0] >= t]

    def close(self):
        self.client.loop_stop()
        self.client.disconnect()


def header(serial, header_id):
    return {"headerId": header_id, "timestamp": time.strftime("%Y-%m-%dT%H:%M:%S.00Z", time.gmtime()),
            "version": "2.0.0", "manufacturer": "Waymark", "serialNumber": serial}


def make_order(serial, header_id, order_id, update_id, points, released, map_id, first_seq=0,
               names=None):
    """An order through `points` (user-map x, y), the first `released` nodes released."""
    names = names or [f"n{first_seq // 2 + i}" for i in range(len(points))]
    nodes, edges = [], []
    for i, (x, y) in enumerate(points):
        nodes.append({"nodeId": names[i], "sequenceId": first_seq + 2 * i, "released": i < released,
                      "nodePosition": {"x": x, "y": y, "mapId": map_id, "allowedDeviationXy": 1.0},
                      "actions": []})
        if i:
            edges.append({"edgeId": f"{names[i - 1]}-{names[i]}", "sequenceId": first_seq + 2 * i - 1,
                          "released": i < released, "startNodeId": names[i - 1],
                          "endNodeId": names[i], "actions": []})
    return dict(header(serial, header_id), orderId=order_id, orderUpdateId=update_id, nodes=nodes,
                edges=edges)


def route_back(user_map, robot_map, count, spacing=3.0):
    """`count` user-map points along the learning drive backwards from its end, at least
    `spacing` m apart: places the robot can drive to from where the tour left it."""
    records = sorted(robot_map["lights"], key=lambda l: l["index"], reverse=True)
    owner = {}
    for light in user_map["lights"]:
        for inst in light["instances"]:
            owner[inst] = light
    points = []
    for rec in records:
        light = owner.get(rec["id"])
        if light is None:
            continue
        p = (light["x"], light["y"])
        if points and min(((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2) ** 0.5 for q in points) < spacing:
            continue
        points.append(p)
        if len(points) == count:
            return points
    raise RuntimeError(f"only {len(points)} distinct lights along the drive")
