#!/usr/bin/env python3
"""The studio's demo robot never outlives the studio: `waymark --demo` starts a `waymarkd`
child; after SIGTERM, SIGINT or SIGHUP (the studio quits cleanly and keeps its layout) and after
SIGKILL (it cannot clean up: the
child's parent-death signal ends it) that child is gone.

    demo_child_test.py --studio PATH/waymark --daemon PATH/waymarkd --signal TERM|INT|HUP|KILL

Standard library only. Waits poll /proc with generous limits; nothing depends on timing.
"""

import argparse
import os
import signal
import subprocess
import sys
import tempfile
import time


def children(pid):
    """Pids whose parent is `pid` (from /proc/*/stat)."""
    out = []
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as f:
                stat = f.read()
        except OSError:
            continue
        # pid (comm) state ppid ...: comm may hold spaces, so split after the last ')'.
        fields = stat[stat.rindex(")") + 2:].split()
        if int(fields[1]) == pid:
            out.append(int(d))
    return out


def alive(pid):
    """True while `pid` exists and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            stat = f.read()
    except OSError:
        return False
    return stat[stat.rindex(")") + 2:].split()[0] != "Z"


def exe(pid):
    try:
        return os.path.basename(os.readlink(f"/proc/{pid}/exe"))
    except OSError:
        return ""


def wait_for(what, predicate, limit_s):
    end = time.monotonic() + limit_s
    while time.monotonic() < end:
        value = predicate()
        if value:
            return value
        time.sleep(0.1)
    sys.exit(f"FAIL: {what} (after {limit_s} s)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--studio", required=True)
    ap.add_argument("--daemon", required=True)
    ap.add_argument("--signal", choices=["TERM", "INT", "HUP", "KILL"], required=True)
    a = ap.parse_args()
    sig = getattr(signal, "SIG" + a.signal)
    clean = sig != signal.SIGKILL
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, QT_QPA_PLATFORM="offscreen", WAYMARKD=a.daemon,
                   XDG_CONFIG_HOME=tmp, HOME=tmp)
        studio = subprocess.Popen([a.studio, "--demo", "--speed", "10"], env=env,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        try:
            kids = wait_for("the studio started no waymarkd",
                            lambda: [c for c in children(studio.pid) if exe(c) == "waymarkd"], 60)
            child = kids[0]
            print(f"studio {studio.pid}, demo robot {child}; sending SIG{a.signal}")
            studio.send_signal(sig)
            code = studio.wait(timeout=60)
            err = studio.stderr.read()
            print(f"studio ended with {code}")
            if clean:
                if code != 0:
                    sys.exit(f"FAIL: the studio ended with {code} on SIG{a.signal}, not 0:\n{err}")
                if f"signal {int(sig)}: quitting" not in err:
                    sys.exit(f"FAIL: no quit message on stderr:\n{err}")
                # A signal quits like the window's close: the layout is kept for the next start.
                conf = os.path.join(tmp, "Waymark", "waymark.conf")
                text = open(conf).read() if os.path.exists(conf) else ""
                if "state=" not in text or "geometry=" not in text:
                    sys.exit(f"FAIL: the layout was not saved on SIG{a.signal} ({conf}):\n{text}")
            wait_for(f"the demo robot {child} outlived the studio",
                     lambda: not alive(child), 30)
            print("PASS: the demo robot ended with the studio")
        finally:
            if studio.poll() is None:
                studio.kill()


if __name__ == "__main__":
    main()
