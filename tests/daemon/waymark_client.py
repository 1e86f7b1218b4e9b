"""A Waymark protocol client written from docs/protocol.md alone (standard library only).

Frames are a 4-byte big-endian length and that many bytes of UTF-8 JSON; every request carries
"type" and an integer "id" and gets exactly one reply; events ("event.*") arrive at any time.
"""
import hashlib
import json
import socket
import ssl
import struct
import time


class ProtocolError(Exception):
    def __init__(self, code, message):
        super().__init__(f"{code}: {message}")
        self.code = code
        self.message = message


class Client:
    def __init__(self, host, port, timeout=30.0, tls=False):
        self.sock = socket.create_connection((host, port), timeout=timeout)
        self.certificate_sha256 = None
        if tls:
            # A robot's certificate is self-signed: the client pins its SHA-256 instead of
            # verifying it (docs/protocol.md §4.7).
            ctx = ssl.SSLContext(ssl.PROTOCOL_TLS_CLIENT)
            ctx.check_hostname = False
            ctx.verify_mode = ssl.CERT_NONE
            self.sock = ctx.wrap_socket(self.sock, server_hostname=host)
            der = self.sock.getpeercert(binary_form=True)
            self.certificate_sha256 = ":".join(f"{b:02X}" for b in hashlib.sha256(der).digest())
        self.buf = b""
        self.next_id = 1
        self.events = []

    def close(self):
        self.sock.close()

    def send_raw(self, data: bytes):
        self.sock.sendall(data)

    def send(self, obj):
        payload = json.dumps(obj).encode("utf-8")
        self.sock.sendall(struct.pack(">I", len(payload)) + payload)

    def read_payload(self):
        """Returns the next frame's payload (bytes), or None when the robot closed."""
        while True:
            if len(self.buf) >= 4:
                n = struct.unpack(">I", self.buf[:4])[0]
                if len(self.buf) >= 4 + n:
                    payload, self.buf = self.buf[4:4 + n], self.buf[4 + n:]
                    return payload
            chunk = self.sock.recv(65536)
            if not chunk:
                return None
            self.buf += chunk

    def read_message(self):
        """Returns the next message (dict), or None when the robot closed the connection."""
        payload = self.read_payload()
        return None if payload is None else json.loads(payload.decode("utf-8"))

    def request_raw(self, type_, rid=900000, **fields):
        """Sends a request under id `rid` and returns its ok reply's frame payload, byte for
        byte (so two sessions asking under the same id can compare what the robot sent)."""
        self.send(dict(type=type_, id=rid, **fields))
        while True:
            payload = self.read_payload()
            if payload is None:
                raise ConnectionError("connection closed while waiting for the reply to " + type_)
            msg = json.loads(payload.decode("utf-8"))
            if msg.get("type") == "reply" and msg.get("re") == rid:
                if not msg["ok"]:
                    raise ProtocolError(msg["error"]["code"], msg["error"]["message"])
                return payload

    def request(self, type_, **fields):
        """Sends a request and returns its reply's fields; raises ProtocolError on ok: false."""
        rid = self.next_id
        self.next_id += 1
        self.send(dict(type=type_, id=rid, **fields))
        while True:
            msg = self.read_message()
            if msg is None:
                raise ConnectionError("connection closed while waiting for the reply to " + type_)
            if msg.get("type") == "reply" and msg.get("re") == rid:
                if not msg["ok"]:
                    raise ProtocolError(msg["error"]["code"], msg["error"]["message"])
                return msg
            if msg.get("type", "").startswith("event."):
                self.events.append(msg)

    def hello(self, role="controller", token=None, client="python-test"):
        fields = dict(protocol=1, client=client, role=role)
        if token is not None:
            fields["token"] = token
        return self.request("hello", **fields)

    def wait_event(self, predicate, timeout=120.0):
        """Returns the first event (queued or new) satisfying predicate."""
        deadline = time.monotonic() + timeout
        while True:
            for i, ev in enumerate(self.events):
                if predicate(ev):
                    return self.events.pop(i)
            self.events.clear()
            if time.monotonic() > deadline:
                raise TimeoutError("no matching event")
            msg = self.read_message()
            if msg is None:
                raise ConnectionError("connection closed while waiting for an event")
            if msg.get("type", "").startswith("event."):
                self.events.append(msg)

    def upload_mission(self, mission):
        text = json.dumps(mission)
        digest = hashlib.sha256(text.encode("utf-8")).hexdigest()
        return self.request("mission.upload", mission_json=text, sha256=digest)["mission_id"]
