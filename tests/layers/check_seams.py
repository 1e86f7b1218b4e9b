#!/usr/bin/env python3
"""The seams of docs/architecture.md, checked on the tree: the runtime names no modality (each
is a robot/*_modality unit selected by its name); neither core nor the daemon casts down
(the simulator is reached through RobotBackend::simulation(), a modality through
RobotRuntime::modality<M>()); and event.learn is built only from core/protocol's payload types
(protocol/learn_events.hpp), never as a LearnEvent with hand-written fields.

Usage: check_seams.py <source root>. Exit 0 when the seams hold, 1 with each offence named."""
import pathlib
import re
import sys

MODALITY_NAME = re.compile(r'"(lights|markers|topo|topological)"')


def offences(root: pathlib.Path):
    for name in ("robot_runtime.cpp", "robot_runtime.hpp"):
        path = root / "core" / "robot" / name
        for n, line in enumerate(path.read_text().splitlines(), 1):
            if MODALITY_NAME.search(line.split("//")[0]):
                yield f"{path.relative_to(root)}:{n}: the runtime names a modality: {line.strip()}"
    code = sorted((root / "app" / "robotd").glob("*.[ch]pp")) + \
        sorted((root / "core").rglob("*.[ch]pp"))
    for path in code:
        inside_protocol = path.parent.name == "protocol"
        for n, line in enumerate(path.read_text().splitlines(), 1):
            text = line.split("//")[0]
            if "dynamic_cast" in text:
                yield f"{path.relative_to(root)}:{n}: casts down instead of asking simulation() " \
                      f"or modality<M>(): {line.strip()}"
            if not inside_protocol and "LearnEvent{" in text:
                yield f"{path.relative_to(root)}:{n}: builds event.learn by hand instead of " \
                      f"protocol::learnEvent(): {line.strip()}"


def main():
    found = list(offences(pathlib.Path(sys.argv[1])))
    for o in found:
        print(o)
    print(f"{len(found)} offence(s)" if found else "seams hold")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
