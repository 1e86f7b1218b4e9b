#!/usr/bin/env python3
"""Checks that core's layers include only layers below them (docs/architecture.md).

usage: check_layers.py CORE_DIR

Each directory of core/ is a layer; a file may include its own layer and the layers listed
before it. Layers on one line are peers: they may not include each other. core never includes
Qt. Prints one line per offending include (file:line: what is wrong) and exits 1; exits 0 when
every include keeps the order.
"""
import pathlib
import re
import sys

# Bottom up. A new layer (topo) goes beside its peers; a new directory must be listed here.
LAYERS = [
    ["base"],               # input errors, JSON cursor and atomic files, sha256
    ["geometry"],           # Pose2, angles
    ["camera"],             # camera model and calibration: real hardware, not simulation
    ["lights", "markers", "topo"],  # the modalities' algorithms and their formats
    ["route"],              # routes, local view, conversion to robot routes, GeoJSON
    ["nav"],                # on-robot navigation
    ["protocol", "vda5050"],  # the wire format; VDA 5050 orders and states (the fleet bridge)
    ["robot"],              # the on-robot runtime and the backend interface
    ["sim"],                # the simulated world and backends, scenarios, ground truth
    ["eval"],               # scenario runners, sweeps, figures against ground truth
]
RANK = {name: rank for rank, names in enumerate(LAYERS) for name in names}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def layer_of(core: pathlib.Path, source: pathlib.Path, target: str, quoted: bool):
    """The layer an include lands in, or None outside core (system and library headers).

    A quoted include may be relative to the including file ("../sim/world.hpp", "x.hpp"); any
    include may name a layer from core's root, in quotes or brackets (<sim/world.hpp>): the
    compiler finds both through the include path, so both count."""
    if quoted:
        beside = (source.parent / target).resolve()
        try:
            rel = beside.relative_to(core.resolve())
        except ValueError:
            rel = None
        if rel is not None and (beside.exists() or target.startswith(".")):
            return rel.parts[0] if len(rel.parts) > 1 and rel.parts[0] in RANK else None
        if target.startswith("."):
            return None  # leaves core: not a layer
    first = pathlib.PurePosixPath(target).parts[0] if "/" in target else None
    return first if first in RANK else None


def check(core: pathlib.Path) -> list[str]:
    problems = []
    for layer_dir in sorted(p for p in core.iterdir() if p.is_dir()):
        layer = layer_dir.name
        if layer not in RANK:
            problems.append(f"{layer_dir}: directory '{layer}' is no layer of the order; "
                            "add it to check_layers.py LAYERS")
            continue
        for path in sorted(layer_dir.rglob("*")):
            if path.suffix not in (".hpp", ".cpp", ".h"):
                continue
            for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = m.group(2)
                where = f"{path}:{number}"
                if m.group(1) == "<" and re.match(r"Q[A-Za-z]", target):
                    problems.append(f"{where}: core includes Qt <{target}>")
                    continue
                other = layer_of(core, path, target, m.group(1) == '"')
                named = f'"{target}"' if m.group(1) == '"' else f"<{target}>"
                if other is None or other == layer:
                    continue
                if RANK[other] > RANK[layer]:
                    problems.append(f"{where}: layer '{layer}' includes {named} "
                                    f"('{other}' is above '{layer}')")
                elif RANK[other] == RANK[layer]:
                    problems.append(f"{where}: layer '{layer}' includes {named} "
                                    f"('{other}' is its peer)")
    return problems


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    core = pathlib.Path(sys.argv[1])
    if not core.is_dir():
        print(f"{core}: not a directory", file=sys.stderr)
        return 2
    problems = check(core)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} include(s) against the layer order")
        return 1
    print(f"{core}: every include keeps the layer order")
    return 0


if __name__ == "__main__":
    sys.exit(main())
