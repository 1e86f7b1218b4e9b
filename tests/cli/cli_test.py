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
    for command in ("learn", "correct", "route convert", "export --geojson", "scenario run"):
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
    "usage.sweep_bad_noise": (["scenario", "sweep", TINY, "--noise", "0.01,x",
                               "--report", "OUT:s.json"],
                              'waymark-cli scenario: --noise: "x" is not a non-negative number'),
    "usage.sweep_bad_seeds": (["scenario", "sweep", TINY, "--seeds", "0", "--report", "OUT:s.json"],
                              "waymark-cli scenario: --seeds: expected a whole number from 1 "
                              "to 1000, got 0"),
    "usage.sweep_lights_off_above_one": (["scenario", "sweep", TINY, "--lights-off", "1.5",
                                          "--report", "OUT:s.json"],
                                         "waymark-cli scenario: --lights-off: expected one "
                                         "share from 0 to 1, got 1.5"),
    "usage.option_given_twice": (["learn", TINY, "-o", "OUT:a.json", "-o", "OUT:b.json"],
                                 "waymark-cli learn: option -o given 2 times; it takes one value"),
    "usage.sweep_option_on_run": (["scenario", "run", TINY, "--noise", "0.01",
                                   "--report", "OUT:r.json"],
                                  "waymark-cli scenario: --noise is an option of "
                                  "'scenario sweep'"),
    "usage.route_bad_gap_limit": (["route", "convert", "--robot-map", "r.json", "--user-map",
                                   "u.json", "--route", "route.json", "-o", "OUT:m.json",
                                   "--gap-limit", "ten"],
                                  "waymark-cli route: --gap-limit needs a positive length in "
                                  "metres, got 'ten'"),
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


# --- correct, route convert, export (maps learned from the tiny scenario) --------------------

def case_scenario_sweep_tiny(ctx):
    report_path = ctx.out("sweep.json")
    run = ctx.run("scenario", "sweep", TINY, "--noise", "0.002,0.01", "--seeds", "2",
                  "--jobs", "2", "--report", report_path)
    expect_exit(run, EXIT_OK)
    report = load_json(report_path, run)
    check(report.get("format") == "waymark-sweep", f"format is {report.get('format')!r}", run)
    cells = report.get("cells")
    check(isinstance(cells, list) and len(cells) == 2, f"expected 2 cells, got {cells!r}", run)
    for cell, noise in zip(cells, [0.002, 0.01]):
        check(cell["noise"] == noise and cell["runs"] == 2, f"cell {cell!r}", run)
        check(0 <= cell["reached"] <= cell["routes"], f"cell {cell!r}", run)
        for key in ("worst_arrival_error_m", "median_arrival_error_m", "median_user_map_rms_m",
                    "duplicate_lights_left", "false_merges", "wrong_corrections"):
            check(is_number(cell.get(key)), f"cell has no number {key}: {cell!r}", run)
    lines = run.out.splitlines()
    check(lines and lines[0].split()[:3] == ["noise", "spacing", "reached"],
          "expected the table header on stdout", run)
    check(len(lines) >= 3 and lines[1].startswith("0.002") and lines[2].startswith("0.01"),
          "expected one table line per cell", run)
    expect_in("sweep: 4 of 4 runs", run.err, "stderr (progress)", run)


def learned_map(ctx):
    """Learns the tiny scenario into robot-map.json; returns (path, map object)."""
    path = ctx.out("robot-map.json")
    run = ctx.run("learn", TINY, "-o", path)
    expect_exit(run, EXIT_OK)
    return path, load_json(path, run)


def corrected_map(ctx):
    """Learns and corrects the tiny scenario; returns (robot path, robot map, user path, user map)."""
    robot_path, robot = learned_map(ctx)
    user_path = ctx.out("user-map.json")
    run = ctx.run("correct", robot_path, "-o", user_path)
    expect_exit(run, EXIT_OK)
    return robot_path, robot, user_path, load_json(user_path, run)


def write_json(path, obj):
    with open(path, "w", encoding="utf-8") as f:
        json.dump(obj, f)
    return path


def expect_files(ctx, names, run):
    left = sorted(os.listdir(ctx.work))
    check(left == sorted(names), f"expected exactly {sorted(names)} in the output directory, "
          f"found {left}", run)


def expect_last_line(run, expected):
    lines = run.err.splitlines()
    check(lines and lines[-1] == expected,
          f"expected the last line of stderr to be exactly:\n    {expected!r}", run)


def user_light(user, truth):
    for light in user["lights"]:
        if light.get("truth") == truth:
            return light
    raise CheckFailed(f"the user map has no light of {truth}")


def records_of(robot, truth):
    return [l for l in robot["lights"] if l["truth"] == truth]


def check_user_map(u, robot, run, where):
    def ok(cond, what):
        check(cond, f"{where}: {what}", run)

    ok(u.get("format") == "waymark-user-map", f"format is {u.get('format')!r}")
    ok(u.get("version") == 1, f"version is {u.get('version')!r}")
    ok(u.get("robot_map_id") == robot["map_id"], "robot_map_id is not the robot map's map_id")
    ok(len(u.get("trajectory", [])) == len(robot["trajectory"]),
       "the trajectory does not have the robot map's rows")
    for i, row in enumerate(u["trajectory"]):
        ok(isinstance(row, list) and len(row) == 4 and all(is_number(v) for v in row),
           f"/trajectory/{i} is not [t, x, y, theta]")
        ok(row[0] == robot["trajectory"][i][0], f"/trajectory/{i}: time differs from the robot map")
    instances = []
    for i, light in enumerate(u["lights"]):
        for key in ("id", "x", "y", "theta", "instances"):
            ok(key in light, f"/lights/{i} has no {key!r}")
        ok(isinstance(light["instances"], list) and light["instances"],
           f"/lights/{i}/instances is empty")
        instances += light["instances"]
    ok(sorted(instances) == sorted(l["id"] for l in robot["lights"]),
       "the user lights do not hold every robot-map record exactly once")
    for i, c in enumerate(u.get("cycles", [])):
        ok(c.get("kind") in ("loop", "dead-end"), f"/cycles/{i}/kind is {c.get('kind')!r}")
        ok(isinstance(c.get("p"), int), f"/cycles/{i}/p is not an integer")
        ok(is_number(c.get("heading_change")) and is_number(c.get("offset_m"))
           and c["offset_m"] >= 0, f"/cycles/{i}: heading_change or offset_m is not a number")


def case_correct_tiny(ctx):
    robot_path, robot = learned_map(ctx)
    user_path = ctx.out("user-map.json")
    run = ctx.run("correct", robot_path, "-o", user_path)
    expect_exit(run, EXIT_OK)
    u = load_json(user_path, run)
    check_user_map(u, robot, run, user_path)
    # The tour A-B-C-B: B's two records close the dead end B-C-B.
    b = [l["id"] for l in records_of(robot, "N:B")]
    check(len(b) == 2, f"expected two records of N:B, got {b}", run)
    check([(c["from"], c["to"], c["kind"]) for c in u["cycles"]] == [(b[0], b[1], "dead-end")],
          f"expected the one cycle {b[0]} - {b[1]} (dead-end), got {u['cycles']}", run)
    # One user light per physical light.
    truths = [l["truth"] for l in u["lights"]]
    check(sorted(truths) == sorted(set(l["truth"] for l in robot["lights"])),
          f"expected one user light per world light, got {truths}", run)
    expect_in("closed 1 cycles", run.err, "stderr", run)
    expect_files(ctx, ["robot-map.json", "user-map.json"], run)


def case_correct_manual_pairs(ctx):
    robot_path, robot, _, from_labels = corrected_map(ctx)
    b = [l["id"] for l in records_of(robot, "N:B")]
    # Reversed on purpose: the record driven first becomes `from`.
    pairs = write_json(ctx.out("pairs.json"), {"pairs": [[b[1], b[0]]]})
    for extra in (["--pair", f"{b[0]}:{b[1]}"], ["--pairs", pairs]):
        out = ctx.out("manual.json")
        run = ctx.run("correct", robot_path, "-o", out, "--no-crossings", *extra)
        expect_exit(run, EXIT_OK)
        manual = load_json(out, run)
        check(manual == from_labels, "a pair given by hand should close like the crossing labels",
              run)
    run = ctx.run("correct", robot_path, "-o", ctx.out("none.json"), "--no-crossings")
    expect_exit(run, EXIT_OK)
    none = load_json(ctx.out("none.json"), run)
    check(none["cycles"] == [], f"--no-crossings without pairs closed {none['cycles']}", run)


def case_correct_method(ctx):
    robot_path, robot, _, default = corrected_map(ctx)
    check(default.get("method") == "least-squares",
          f"expected the default method least-squares, got {default.get('method')!r}")
    out = ctx.out("paper.json")
    run = ctx.run("correct", robot_path, "-o", out, "--method", "eq1-2")
    expect_exit(run, EXIT_OK)
    paper = load_json(out, run)
    check_user_map(paper, robot, run, out)
    check(paper["method"] == "eq1-2", f"method is {paper['method']!r}", run)
    check([l["instances"] for l in paper["lights"]] == [l["instances"] for l in default["lights"]],
          "both methods should hold the same records in the same user lights", run)
    check(paper["trajectory"] != default["trajectory"],
          "least squares should move the trajectory away from eq. 1-2's", run)
    expect_in("closed 1 cycles (eq1-2)", run.err, "stderr", run)
    run = ctx.run("correct", robot_path, "-o", ctx.out("bad.json"), "--method", "magic")
    expect_exit(run, EXIT_BAD_INPUT)
    expect_in("--method expects least-squares or eq1-2, got magic", run.err, "stderr", run)
    expect_files(ctx, ["robot-map.json", "user-map.json", "paper.json"], run)


def case_correct_unknown_pair(ctx):
    robot_path, _ = learned_map(ctx)
    run = ctx.run("correct", robot_path, "-o", ctx.out("user-map.json"), "--pair", "l1:nope")
    expect_exit(run, EXIT_BAD_INPUT)
    expect_last_line(run, f"waymark-cli correct: {robot_path}: cycle l1 - nope: unknown light nope")
    expect_files(ctx, ["robot-map.json"], run)


def case_correct_repeated_pair(ctx):
    # Every --pair counts: the unknown one given first is named, although a good one follows
    # (the option parser once kept only the last value of an option).
    robot_path, robot = learned_map(ctx)
    b = [l["id"] for l in records_of(robot, "N:B")]
    run = ctx.run("correct", robot_path, "-o", ctx.out("user-map.json"), "--no-crossings",
                  "--pair", "l1:nope", "--pair", f"{b[0]}:{b[1]}")
    expect_exit(run, EXIT_BAD_INPUT)
    expect_last_line(run, f"waymark-cli correct: {robot_path}: cycle l1 - nope: unknown light nope")
    expect_files(ctx, ["robot-map.json"], run)


def case_correct_same_record(ctx):
    robot_path, _ = learned_map(ctx)
    run = ctx.run("correct", robot_path, "-o", ctx.out("user-map.json"), "--pair", "l2:l2")
    expect_exit(run, EXIT_BAD_INPUT)
    expect_last_line(run, f"waymark-cli correct: {robot_path}: cycle l2 - l2: both ends are the "
                          "same record")
    expect_files(ctx, ["robot-map.json"], run)


def case_correct_damaged_map(ctx):
    robot_path, robot = learned_map(ctx)
    robot["lights"][0]["x"] += 0.5
    write_json(robot_path, robot)
    run = ctx.run("correct", robot_path, "-o", ctx.out("user-map.json"))
    expect_exit(run, EXIT_BAD_INPUT)
    expect_last_line(run, f"{robot_path}: /map_id: does not match the content (file edited or "
                          "damaged?)")
    expect_files(ctx, ["robot-map.json"], run)


def case_correct_help(ctx):
    run = ctx.run("correct", "--help")
    expect_usage_on_stdout(run)
    expect_in("usage: waymark-cli correct robot-map.json -o user-map.json", run.out, "stdout", run)


def make_route(ctx, name, waypoints, file="route.json"):
    return write_json(ctx.out(file), {"format": "waymark-route", "version": 1, "name": name,
                                      "waypoints": waypoints})


def convert(ctx, robot_path, user_path, route_path):
    return ctx.run("route", "convert", "--robot-map", robot_path, "--user-map", user_path,
                   "--route", route_path, "-o", ctx.out("mission.json"))


def case_route_convert_tiny(ctx):
    robot_path, robot, user_path, user = corrected_map(ctx)
    c, a = user_light(user, "N:C"), user_light(user, "N:A")
    route = make_route(ctx, "C to A", [{"light": c["id"], "instance": None, "offset": [0, 0]},
                                       {"light": a["id"], "offset": [0.5, 0]}])
    run = convert(ctx, robot_path, user_path, route)
    expect_exit(run, EXIT_OK)
    m = load_json(ctx.out("mission.json"), run)
    check(m.get("format") == "waymark-mission" and m.get("version") == 1,
          f"not a waymark-mission v1: {m.get('format')!r} {m.get('version')!r}", run)
    check(m.get("map_id") == robot["map_id"], "mission map_id is not the robot map's", run)
    check(m.get("name") == "C to A", f"mission name is {m.get('name')!r}", run)
    steps = m.get("steps", [])
    segments = [s for s in steps if s.get("kind") == "segment"]
    check(segments and all(s["kind"] in ("segment", "jump") for s in steps),
          f"unexpected steps {steps}", run)
    rc, ra = records_of(robot, "N:C")[0], records_of(robot, "N:A")[0]

    def near(p, x, y):
        return abs(p[0] - x) < 1e-5 and abs(p[1] - y) < 1e-5

    check(near(segments[0]["from"], rc["x"], rc["y"]),
          f"the first segment should start at the record of C {rc['x'], rc['y']}", run)
    check(near(segments[-1]["to"], ra["x"] + 0.5, ra["y"]),
          f"the last segment should end 0.5 m past the record of A {ra['x'], ra['y']}", run)
    for prev, nxt in zip(segments, segments[1:]):
        check(near(nxt["from"], *prev["to"]), f"segments do not chain: {prev} then {nxt}", run)
    expect_in('mission "C to A": ', run.err, "stderr", run)
    # Lights every few metres: a report with one entry per segment and no warning.
    health = check_health_report(m, 10, run)
    check(not any(h["warning"] for h in health), f"unexpected warnings in {health}", run)
    check("warning:" not in run.err, "expected no warning on stderr", run)
    expect_files(ctx, ["robot-map.json", "user-map.json", "route.json", "mission.json"], run)


WARNING_LINE = re.compile(r"warning: segment (\d+) \(step (\d+)\): (\d+\.\d) m without a mapped "
                          r"light \(limit (\d+\.\d) m\), (\d+) lights? passed")


def check_health_report(m, limit, run):
    """Checks the mission's route-health report against its steps; returns its entries."""
    report = m.get("report")
    check(isinstance(report, dict), f"the mission has no report object: {report!r}", run)
    health = report.get("health")
    check(isinstance(health, list), f"report.health is not a list: {health!r}", run)
    check(report.get("limit_m") == limit, f"report.limit_m is {report.get('limit_m')!r}", run)
    segments = [i for i, s in enumerate(m["steps"]) if s["kind"] == "segment"]
    check([h.get("step") for h in health] == segments and
          [h.get("segment") for h in health] == list(range(len(segments))),
          f"report.health does not follow the segment steps {segments}: {health}", run)
    for h in health:
        step = m["steps"][h["step"]]
        length = ((step["to"][0] - step["from"][0]) ** 2 + (step["to"][1] - step["from"][1]) ** 2) ** 0.5
        check(abs(h["length_m"] - length) < 1e-5, f"length_m of {h} is not the segment's", run)
        check(0 <= h["longest_gap_m"] <= h["length_m"] + 1e-9, f"longest_gap_m out of range: {h}",
              run)
        check(isinstance(h["lights_passed"], int) and h["lights_passed"] >= 0, f"bad {h}", run)
        check(h["warning"] == (h["longest_gap_m"] > limit), f"warning flag wrong in {h}", run)
    check(abs(report.get("max_gap_m", -1) - max(h["longest_gap_m"] for h in health)) < 1e-9,
          f"report.max_gap_m is not the longest gap: {report}", run)
    return health


def long_route(ctx, user):
    """C to A, then on for 15 m past A where no light was ever mapped."""
    c, a = user_light(user, "N:C"), user_light(user, "N:A")
    return make_route(ctx, "C to past A", [{"light": c["id"]},
                                           {"light": a["id"], "offset": [-15.0, 0.0]}])


def case_route_convert_gap_warning(ctx):
    robot_path, robot, user_path, user = corrected_map(ctx)
    run = convert(ctx, robot_path, user_path, long_route(ctx, user))
    expect_exit(run, EXIT_OK)
    m = load_json(ctx.out("mission.json"), run)
    health = check_health_report(m, 10, run)
    warned = [h for h in health if h["warning"]]
    check(len(warned) == 1 and warned[0] is health[-1],
          f"expected a warning on the last segment only: {health}", run)
    check(14.0 < warned[0]["longest_gap_m"] < 16.0,
          f"expected about 15 m without a light past A: {warned[0]}", run)
    lines = [l for l in run.err.splitlines() if l.startswith("warning:")]
    expected = [f"warning: segment {h['segment']} (step {h['step']}): {h['longest_gap_m']:.1f} m "
                f"without a mapped light (limit 10.0 m), {h['lights_passed']} "
                f"light{'' if h['lights_passed'] == 1 else 's'} passed" for h in warned]
    check(lines == expected, f"expected the warning lines {expected}", run)
    check(all(WARNING_LINE.fullmatch(l) for l in lines), "warning lines of the wrong shape", run)
    expect_in('mission "C to past A": ', run.err, "stderr", run)
    expect_files(ctx, ["robot-map.json", "user-map.json", "route.json", "mission.json"], run)


def case_route_convert_gap_limit(ctx):
    """--gap-limit moves the threshold: the 15 m stretch is fine under 20 m, 3 m flags more."""
    robot_path, _, user_path, user = corrected_map(ctx)
    route = long_route(ctx, user)
    for limit, text in ((20, "20"), (3, "3.0")):
        run = ctx.run("route", "convert", "--robot-map", robot_path, "--user-map", user_path,
                      "--route", route, "-o", ctx.out("mission.json"), "--gap-limit", text)
        expect_exit(run, EXIT_OK)
        health = check_health_report(load_json(ctx.out("mission.json"), run), limit, run)
        warned = [h for h in health if h["warning"]]
        lines = [l for l in run.err.splitlines() if l.startswith("warning:")]
        check(len(lines) == len(warned), f"{len(warned)} warned segments, {len(lines)} lines", run)
        if limit == 20:
            check(not warned, f"no warning expected under 20 m: {health}", run)
        else:
            check(len(warned) >= 2, f"expected more warnings under 3 m: {health}", run)
            check(all(f"(limit {limit:.1f} m)" in l for l in lines), "limit not in the lines", run)


def route_refusal(kind):
    """A route convert refused: exit 2, the route file and the problem on stderr, no mission."""
    def case(ctx):
        robot_path, robot, user_path, user = corrected_map(ctx)
        c, a = user_light(user, "N:C"), user_light(user, "N:A")
        wc, wa = {"light": c["id"]}, {"light": a["id"]}
        files = ["robot-map.json", "user-map.json", "route.json"]
        if kind == "one_waypoint":
            route, message = make_route(ctx, "r", [wc]), 'route "r" needs at least two waypoints, has 1'
        elif kind == "unknown_light":
            route = make_route(ctx, "r", [wc, {"light": "u999"}])
            message = 'waypoint 2: unknown user-map light "u999"'
        elif kind == "unknown_instance":
            route = make_route(ctx, "r", [{"light": c["id"], "instance": "l999"}, wa])
            message = 'waypoint 1: unknown robot-map light "l999"'
        elif kind == "foreign_instance":
            other = a["instances"][0]
            route = make_route(ctx, "r", [wc, {"light": c["id"], "instance": other}])
            message = f'waypoint 2: robot-map light "{other}" is not an instance of "{c["id"]}"'
        elif kind == "does_not_move":
            route = make_route(ctx, "r", [wc, wc])
            message = 'route "r" does not move: all its waypoints coincide'
        elif kind == "other_robot_map":
            # Another robot map: the same drive with one record moved (map_id left out, so the
            # reader computes it).
            robot["lights"][0]["x"] += 0.5
            del robot["map_id"]
            robot_path = write_json(ctx.out("other-robot-map.json"), robot)
            run = ctx.run("correct", robot_path, "-o", ctx.out("other-user-map.json"))
            expect_exit(run, EXIT_OK)
            new_id = load_json(ctx.out("other-user-map.json"), run)["robot_map_id"]
            files += ["other-robot-map.json", "other-user-map.json"]
            route = make_route(ctx, "r", [wc, wa])
            message = ("the user map was made from another robot map (" +
                       user["robot_map_id"][:12] + "\u2026, this one is " + new_id[:12] + "\u2026)")
        else:
            raise CheckFailed(f"unknown refusal {kind}")
        run = convert(ctx, robot_path, user_path, route)
        expect_exit(run, EXIT_BAD_INPUT)
        expect_last_line(run, f"{route}: {message}")
        expect_files(ctx, files, run)
    return case


ROUTE_REFUSALS = ["one_waypoint", "unknown_light", "unknown_instance", "foreign_instance",
                  "does_not_move", "other_robot_map"]


def case_route_convert_bad_route_file(ctx):
    robot_path, _, user_path, _ = corrected_map(ctx)
    route = write_json(ctx.out("route.json"), {"format": "waymark-route", "version": 1,
                                               "name": "r", "waypoints": [{"light": ""}]})
    run = convert(ctx, robot_path, user_path, route)
    expect_exit(run, EXIT_BAD_INPUT)
    expect_last_line(run, f"{route}: /waypoints/0/light: must not be empty")
    expect_files(ctx, ["robot-map.json", "user-map.json", "route.json"], run)


def write_text(path, text):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


def case_malformed_inputs(ctx):
    """Every file input of correct, route convert and export: a malformed one exits 2 with the
    file named, and nothing is written."""
    robot_path, robot, user_path, user = corrected_map(ctx)
    broken = write_text(ctx.out("broken.json"), '{"format": "waymark-robot-map", ')
    bad_user = dict(user)
    del bad_user["lights"]
    bad_user_path = write_json(ctx.out("bad-user.json"), bad_user)
    bad_pairs = write_json(ctx.out("pairs.json"), {"pairs": [["l1"]]})
    c, a = user_light(user, "N:C"), user_light(user, "N:A")
    route = make_route(ctx, "C to A", [{"light": c["id"]}, {"light": a["id"]}])
    cases = [
        (("correct", broken, "-o", ctx.out("o.json")), broken),
        (("correct", robot_path, "-o", ctx.out("o.json"), "--pairs", bad_pairs),
         f"{bad_pairs}: /pairs/0: expected [first, second]"),
        (("route", "convert", "--robot-map", broken, "--user-map", user_path, "--route", route,
          "-o", ctx.out("o.json")), broken),
        (("route", "convert", "--robot-map", robot_path, "--user-map", bad_user_path, "--route",
          route, "-o", ctx.out("o.json")), f"{bad_user_path}: /lights"),
        (("export", "--geojson", "--robot-map", robot_path, "--user-map", bad_user_path,
          "-o", ctx.out("o.geojson")), f"{bad_user_path}: /lights"),
        (("export", "--geojson", "--robot-map", broken, "--user-map", user_path,
          "-o", ctx.out("o.geojson")), broken),
    ]
    before = sorted(os.listdir(ctx.work))
    for args, needle in cases:
        run = ctx.run(*args)
        expect_exit(run, EXIT_BAD_INPUT)
        expect_in(needle, run.err, "stderr", run)
        check(sorted(os.listdir(ctx.work)) == before, f"{args[0]} wrote a file", run)


def case_route_help(ctx):
    run = ctx.run("route", "--help")
    expect_usage_on_stdout(run)
    expect_in("usage: waymark-cli route convert --robot-map R --user-map U --route", run.out,
              "stdout", run)
    expect_in("--gap-limit M", run.out, "stdout", run)


def case_export_geojson(ctx):
    robot_path, _, user_path, user = corrected_map(ctx)
    c, a = user_light(user, "N:C"), user_light(user, "N:A")
    route = make_route(ctx, "C to A", [{"light": c["id"]}, {"light": a["id"]}])
    out = ctx.out("map.geojson")
    run = ctx.run("export", "--geojson", "--robot-map", robot_path, "--user-map", user_path,
                  "--route", route, "-o", out)
    expect_exit(run, EXIT_OK)
    g = load_json(out, run)
    check(g.get("type") == "FeatureCollection", f"type is {g.get('type')!r}", run)
    features = g.get("features")
    check(isinstance(features, list) and features, "no features", run)

    def is_int(v):
        return isinstance(v, int) and not isinstance(v, bool)

    def is_position(p):
        return isinstance(p, list) and len(p) == 2 and all(is_number(v) for v in p)

    nodes, edges, routes = {}, [], []
    for i, f in enumerate(features):
        at = f"/features/{i}"
        check(f.get("type") == "Feature", f"{at}/type is {f.get('type')!r}", run)
        geometry, props = f.get("geometry", {}), f.get("properties")
        check(isinstance(props, dict), f"{at} has no properties object", run)
        kind = geometry.get("type")
        if kind == "Point":
            check(is_position(geometry.get("coordinates")), f"{at}: bad Point coordinates", run)
            check(is_int(props.get("id")), f"{at}: Point id {props.get('id')!r} is not an integer",
                  run)
            check(props["id"] not in nodes, f"{at}: node id {props['id']} used twice", run)
            nodes[props["id"]] = (geometry["coordinates"], props)
        elif kind == "MultiLineString":
            lines = geometry.get("coordinates")
            check(isinstance(lines, list) and lines and
                  all(isinstance(l, list) and len(l) >= 2 and all(is_position(p) for p in l)
                      for l in lines), f"{at}: bad MultiLineString coordinates", run)
            for key in ("id", "startid", "endid"):
                check(is_int(props.get(key)), f"{at}: {key} {props.get(key)!r} is not an integer",
                      run)
            edges.append((at, lines, props))
        elif kind == "LineString":
            check(isinstance(geometry.get("coordinates"), list) and
                  all(is_position(p) for p in geometry["coordinates"]),
                  f"{at}: bad LineString coordinates", run)
            routes.append(props)
        else:
            raise CheckFailed(f"{at}: unexpected geometry {kind!r}\n{run.describe()}")
    check(len(nodes) == len(user["lights"]), f"{len(nodes)} Point features for "
          f"{len(user['lights'])} user lights", run)
    check(sorted(p["name"] for _, p in nodes.values()) == sorted(l["id"] for l in user["lights"]),
          "Point names are not the user light ids", run)
    check(edges, "no MultiLineString edges", run)
    edge_ids = set()
    for at, lines, props in edges:
        check(props["startid"] in nodes and props["endid"] in nodes,
              f"{at}: startid/endid {props['startid']}/{props['endid']} name no node", run)
        check(props["startid"] != props["endid"], f"{at}: an edge from a node to itself", run)
        check(props["id"] not in nodes and props["id"] not in edge_ids,
              f"{at}: edge id {props['id']} clashes with another id", run)
        edge_ids.add(props["id"])
        start, end = nodes[props["startid"]][0], nodes[props["endid"]][0]
        check(lines[0][0] == start and lines[-1][-1] == end,
              f"{at}: the line does not run from node {props['startid']} to {props['endid']}", run)
    # Nav2 edges are directed: every corridor both ways.
    pairs = {(p["startid"], p["endid"]) for _, _, p in edges}
    check(all((b, a) in pairs for a, b in pairs), "edges are not given in both directions", run)
    check([r.get("route") for r in routes] == ["C to A"], f"route features: {routes}", run)


def case_export_needs_a_format(ctx):
    robot_path, _, user_path, _ = corrected_map(ctx)
    run = ctx.run("export", "--robot-map", robot_path, "--user-map", user_path,
                  "-o", ctx.out("map.geojson"))
    expect_exit(run, EXIT_BAD_INPUT)
    expect_in("waymark-cli export: choose a format: --geojson", run.err, "stderr", run)
    expect_files(ctx, ["robot-map.json", "user-map.json"], run)


CASES = {
    "help": case_help,
    "learn.help": case_learn_help,
    "scenario.help": case_scenario_help,
    "learn.tiny": case_learn_tiny,
    "scenario.run.tiny": case_scenario_run_tiny,
    "scenario.sweep.tiny": case_scenario_sweep_tiny,
    "correct.help": case_correct_help,
    "correct.tiny": case_correct_tiny,
    "correct.method": case_correct_method,
    "malformed_inputs": case_malformed_inputs,
    "correct.manual_pairs": case_correct_manual_pairs,
    "correct.unknown_pair": case_correct_unknown_pair,
    "correct.repeated_pair": case_correct_repeated_pair,
    "correct.same_record": case_correct_same_record,
    "correct.damaged_map": case_correct_damaged_map,
    "route.help": case_route_help,
    "route.convert.tiny": case_route_convert_tiny,
    "route.convert.bad_route_file": case_route_convert_bad_route_file,
    "route.convert.gap_warning": case_route_convert_gap_warning,
    "route.convert.gap_limit": case_route_convert_gap_limit,
    "export.geojson": case_export_geojson,
    "export.needs_a_format": case_export_needs_a_format,
}
CASES.update({f"route.convert.refused.{kind}": route_refusal(kind) for kind in ROUTE_REFUSALS})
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
