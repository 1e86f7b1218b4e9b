#!/usr/bin/env python3
"""The seams of docs/architecture.md, checked on the tree: the runtime names no modality (each
is a robot/*_modality unit selected by its name), and the daemon reaches the simulator only
through RobotBackend::simulation() (no dynamic_cast to a backend type).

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
    for path in sorted((root / "app" / "robotd").glob("*.[ch]pp")):
        for n, line in enumerate(path.read_text().splitlines(), 1):
            if "dynamic_cast" in line.split("//")[0]:
                yield f"{path.relative_to(root)}:{n}: the daemon casts instead of asking " \
                      f"simulation(): {line.strip()}"


def main():
    found = list(offences(pathlib.Path(sys.argv[1])))
    for o in found:
        print(o)
    print(f"{len(found)} offence(s)" if found else "seams hold")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
