#!/usr/bin/env python3
"""Command-line contract tests for waymark-cli (DESIGN.md §5).

One invocation runs one named case, so that CTest reports each check on its own:

    cli_test.py --cli PATH/waymark-cli --data tests/cli/data CASE
    cli_test.py --list                     prints every case name

The CLI runs with the fixture directory as its working directory and relative scenario paths,
so the file names in its messages are predictable. Outputs go to a fresh temporary directory.
Standard library only.
"""

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2
TINY = "tiny.scenario.json"


class CheckFailed(Exception):
    pass


class Run:
    """The outcome of one waymark-cli invocation, printable for failure reports."""

    def __init__(self, argv, completed):
        self.argv = argv
        self.code = completed.returncode
        self.out = completed.stdout
        self.err = completed.stderr

    def describe(self):
        return (f"  command: {' '.join(self.argv)}\n  exit status: {self.code}\n"
                f"  stdout:\n{indent(self.out)}\n  stderr:\n{indent(self.err)}")


def indent(text, limit=4000):
    if len(text) > limit:
        text = text[:limit] + f"\n... ({len(text) - limit} more characters)"
    return "\n".join("    | " + line for line in text.splitlines()) or "    | (empty)"


class Context:
    def __init__(self, cli, data, work):
        self.cli, self.data, self.work = cli, data, work
        self.last = None

    def run(self, *args, timeout=120):
        argv = [self.cli, *args]
        completed = subprocess.run(argv, cwd=self.data, capture_output=True, text=True,
                                   timeout=timeout)
        self.last = Run(argv, completed)
        return self.last

    def out(self, name):
        return os.path.join(self.work, name)


def check(condition, message, run=None):
    if not condition:
        detail = f"\n{run.describe()}" if run is not None else ""
        raise CheckFailed(message + detail)


def expect_exit(run, code):
    check(run.code == code, f"expected exit status {code}, got {run.code}", run)


def expect_in(needle, haystack, what, run):
    check(needle in haystack, f"expected {what} to contain:\n    {needle!r}", run)


def expect_usage_on_stdout(run):
    expect_exit(run, EXIT_OK)
    check(re.match(r"usage: waymark-cli\b", run.out) is not None,
          "expected stdout to start with a 'usage: waymark-cli ...' line", run)
    check(run.err == "", "expected nothing on stderr for --help", run)


def expect_nothing_written(ctx, run):
    left = sorted(os.listdir(ctx.work))
    check(not left, f"expected no output (not even a temporary file), found: {left}", run)


# --- help and usage -------------------------------------------------------------------------

def case_help(ctx):
    run = ctx.run("--help")
    expect_usage_on_stdout(run)
    for command in ("learn", "scenario run"):
        expect_in(command, run.out, "the usage", run)


def case_learn_help(ctx):
    run = ctx.run("learn", "--help")
    expect_usage_on_stdout(run)
    expect_in("usage: waymark-cli learn SCENARIO.json -o", run.out, "stdout", run)


def case_scenario_help(ctx):
    run = ctx.run("scenario", "--help")
    expect_usage_on_stdout(run)
    expect_in("usage: waymark-cli scenario run SCENARIO.json --report", run.out, "stdout", run)


def usage_error(argv, message):
    def case(ctx):
        run = ctx.run(*[ctx.out(a[4:]) if a.startswith("OUT:") else a for a in argv])
        expect_exit(run, EXIT_BAD_INPUT)
        expect_in(message, run.err, "stderr", run)
        expect_nothing_written(ctx, run)
    return case


USAGE_CASES = {
    "usage.no_arguments": ([], "usage: waymark-cli COMMAND"),
    "usage.unknown_command": (["frobnicate"], "waymark-cli: unknown command 'frobnicate'"),
    "usage.learn_missing_output": (["learn", TINY],
                                   "waymark-cli learn: missing option -o FILE"),
    "usage.learn_output_without_value": (["learn", TINY, "-o"],
                                         "waymark-cli learn: option -o needs a value"),
    "usage.learn_unknown_option": (["learn", TINY, "-o", "OUT:map.json", "--fast"],
                                   "waymark-cli learn: unknown option --fast"),
    "usage.learn_no_scenario": (["learn", "-o", "OUT:map.json"],
                                "waymark-cli learn: expected one SCENARIO file"),
    "usage.scenario_missing_report": (["scenario", "run", TINY],
                                      "waymark-cli scenario: missing option --report"),
    "usage.scenario_unknown_subcommand": (["scenario", "walk", TINY, "--report", "OUT:r.json"],
                                          "waymark-cli scenario: unknown sub-command 'walk'"),
    "usage.scenario_unknown_option": (["scenario", "run", TINY, "--report", "OUT:r.json",
                                       "--bogus"],
                                      "waymark-cli scenario: unknown option --bogus"),
}


# --- bad input files ------------------------------------------------------------------------

# fixture (under data/bad) -> the exact message the core produces for it.
BAD_INPUTS = {
    "syntax_error": "bad/syntax_error.scenario.json: 4:34: syntax error while parsing object "
                    "key - unexpected '}'; expected string literal",
    "wrong_format": 'bad/wrong_format.scenario.json: /format: expected "waymark-scenario", '
                    'got "waymark-world"',
    "wrong_version": "bad/wrong_version.scenario.json: /version: unsupported version 2 "
                     "(this reader supports version 1)",
    "negative_wheel_base": "bad/negative_wheel_base.scenario.json: /robot/wheel_base: "
                           "must be > 0, got -0.4",
    "unknown_tour_node": 'bad/unknown_tour_node.scenario.json: /learn/tour/2: unknown node "Z"',
    "bad_edge": 'bad/bad_edge.world.json: /corridors/edges/1/1: unknown node "Q"',
    "inline_bad_node": "bad/inline_bad_node.scenario.json: /world/corridors/nodes/B/1: "
                       "expected a number, got string",
    "missing_world": "bad/no_such.world.json: cannot open file: No such file or directory",
    "missing_scenario": "bad/missing_scenario.scenario.json: cannot open file: "
                        "No such file or directory",
}


def expect_bad_input(ctx, run, name):
    expect_exit(run, EXIT_BAD_INPUT)
    expected = BAD_INPUTS[name]
    lines = run.err.splitlines()
    check(lines and lines[-1] == expected,
          f"expected the last line of stderr to be exactly:\n    {expected!r}", run)
    expect_nothing_written(ctx, run)


def bad_learn(name):
    def case(ctx):
        run = ctx.run("learn", f"bad/{name}.scenario.json", "-o", ctx.out("robot-map.json"))
        expect_bad_input(ctx, run, name)
    return case


def bad_scenario_run(name):
    def case(ctx):
        run = ctx.run("scenario", "run", f"bad/{name}.scenario.json",
                      "--report", ctx.out("report.json"), "--out", ctx.out("maps"))
        expect_bad_input(ctx, run, name)
    return case


# --- a tiny valid scenario ------------------------------------------------------------------

TINY_WORLD_LIGHTS = {"N:A", "N:B", "N:C", "E:A-B:1", "E:A-B:2", "E:B-C:1"}
LEARNING_KEYS = ["distance_m", "light_instances", "world_lights_passed", "false_detections",
                 "missed_lights"]


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def load_json(path, run):
    check(os.path.isfile(path), f"expected {path} to exist", run)
    with open(path, encoding="utf-8") as f:
        try:
            return json.load(f)
        except json.JSONDecodeError as e:
            raise CheckFailed(f"{path} is not valid JSON: {e}\n{run.describe()}")


def check_robot_map(m, run, where):
    def ok(cond, what):
        check(cond, f"{where}: {what}", run)

    ok(isinstance(m, dict), "expected a JSON object")
    ok(m.get("format") == "waymark-robot-map", f"format is {m.get('format')!r}")
    ok(m.get("version") == 1 and not isinstance(m.get("version"), bool),
       f"version is {m.get('version')!r}")
    ok(isinstance(m.get("map_id"), str) and re.fullmatch(r"[0-9a-f]{64}", m["map_id"]),
       f"map_id {m.get('map_id')!r} is not 64 lowercase hex digits")

    traj = m.get("trajectory")
    ok(isinstance(traj, list) and traj, "trajectory is missing or empty")
    last_t = None
    for i, row in enumerate(traj):
        ok(isinstance(row, list) and len(row) == 4 and all(is_number(v) for v in row),
           f"/trajectory/{i} is not [t, x, y, theta]: {row!r}")
        ok(last_t is None or row[0] >= last_t, f"/trajectory/{i}: time goes backwards")
        last_t = row[0]

    lights = m.get("lights")
    ok(isinstance(lights, list) and lights, "lights is missing or empty")
    ids = set()
    for i, light in enumerate(lights):
        at = f"/lights/{i}"
        ok(isinstance(light, dict), f"{at} is not an object")
        for key in ("id", "x", "y", "theta", "index", "crossing", "truth"):
            ok(key in light, f"{at} has no {key!r}")
        ok(isinstance(light["id"], str) and light["id"], f"{at}/id is not a non-empty string")
        ok(light["id"] not in ids, f"{at}/id {light['id']!r} is used twice")
        ids.add(light["id"])
        for key in ("x", "y", "theta"):
            ok(is_number(light[key]), f"{at}/{key} is not a number")
        ok(isinstance(light["index"], int) and not isinstance(light["index"], bool)
           and 0 <= light["index"] < len(traj), f"{at}/index is not a trajectory row")
        ok(light["crossing"] is None or isinstance(light["crossing"], str),
           f"{at}/crossing is neither null nor a string")
        ok(light["truth"] in TINY_WORLD_LIGHTS,
           f"{at}/truth {light['truth']!r} is not a light of the tiny world")
    # The tour A-B-C-B visits B twice, so the simulated operator marks it as a crossing.
    crossings = {l["crossing"] for l in lights if l["crossing"] is not None}
    ok(crossings == {"B"}, f"expected crossing labels {{'B'}}, got {crossings}")


def case_learn_tiny(ctx):
    out = ctx.out("robot-map.json")
    run = ctx.run("learn", TINY, "-o", out)
    expect_exit(run, EXIT_OK)
    m = load_json(out, run)
    check_robot_map(m, run, out)
    expect_in(f"map_id {m['map_id']}", run.err, "stderr (the learned map's id)", run)
    left = sorted(os.listdir(ctx.work))
    check(left == ["robot-map.json"], f"expected only robot-map.json to be written, found {left}",
          run)


def case_scenario_run_tiny(ctx):
    report_path, maps = ctx.out("report.json"), ctx.out("maps")
    run = ctx.run("scenario", "run", TINY, "--report", report_path, "--out", maps)
    expect_exit(run, EXIT_OK)
    report = load_json(report_path, run)
    check(report.get("scenario") == "tiny-out-and-back",
          f"report scenario is {report.get('scenario')!r}", run)
    check(report.get("modality") == "lights", f"report modality is {report.get('modality')!r}",
          run)
    learning = report.get("learning")
    check(isinstance(learning, dict), "report has no learning object", run)
    for key in LEARNING_KEYS:
        check(key in learning and is_number(learning[key]) and learning[key] >= 0,
              f"report /learning/{key} is missing or not a number >= 0: {learning.get(key)!r}",
              run)
    check(learning["distance_m"] > 20, f"learning distance {learning['distance_m']} is too short "
          "for the 26 m tour", run)
    try:
        printed = json.loads(run.out)
    except json.JSONDecodeError:
        printed = None
    check(printed == report, "expected stdout to hold the same report as the file", run)

    m = load_json(os.path.join(maps, "robot-map.json"), run)
    check_robot_map(m, run, "maps/robot-map.json")
    check(learning["light_instances"] == len(m["lights"]),
          f"light_instances {learning['light_instances']} != {len(m['lights'])} lights in the map",
          run)


CASES = {
    "help": case_help,
    "learn.help": case_learn_help,
    "scenario.help": case_scenario_help,
    "learn.tiny": case_learn_tiny,
    "scenario.run.tiny": case_scenario_run_tiny,
}
CASES.update({name: usage_error(*spec) for name, spec in USAGE_CASES.items()})
CASES.update({f"bad.learn.{name}": bad_learn(name) for name in BAD_INPUTS})
CASES.update({f"bad.scenario.{name}": bad_scenario_run(name) for name in BAD_INPUTS})


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cli", help="path of the waymark-cli executable")
    parser.add_argument("--data", help="the fixture directory (tests/cli/data)")
    parser.add_argument("--list", action="store_true", help="print the case names and exit")
    parser.add_argument("case", nargs="?")
    args = parser.parse_args()
    if args.list:
        print("\n".join(sorted(CASES)))
        return 0
    if not args.case or not args.cli or not args.data:
        parser.error("--cli, --data and CASE are required")
    if args.case not in CASES:
        parser.error(f"unknown case {args.case!r}; try --list")
    with tempfile.TemporaryDirectory(prefix="waymark-cli-test-") as work:
        ctx = Context(os.path.abspath(args.cli), os.path.abspath(args.data), work)
        try:
            CASES[args.case](ctx)
        except CheckFailed as e:
            print(f"FAIL {args.case}: {e}", file=sys.stderr)
            return 1
        except subprocess.TimeoutExpired as e:
            print(f"FAIL {args.case}: waymark-cli timed out after {e.timeout} s: {e.cmd}",
                  file=sys.stderr)
            return 1
    print(f"ok {args.case}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
