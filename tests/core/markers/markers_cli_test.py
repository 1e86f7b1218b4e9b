#!/usr/bin/env python3
"""Command-line tests of `waymark-cli markers detect`, `markers sheet`, `markers plan`,
`markers coverage` and `calibrate` (one case per run).

    markers_cli_test.py --cli PATH/waymark-cli --data tests/data/markers CASE

Standard library only.
"""

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

EXIT_OK, EXIT_BAD_INPUT = 0, 2


class CheckFailed(Exception):
    pass


def check(condition, message):
    """Fails the case with `message` (not `assert`: it must hold under python -O too)."""
    if not condition:
        raise CheckFailed(message)


def run(cli, *args):
    p = subprocess.run([cli, *args], capture_output=True, text=True, timeout=50)
    return p.returncode, p.stdout, p.stderr


def expected_text(png):
    with open(png[:-4] + ".txt", "rb") as f:
        return f.read().decode("latin-1")


def check_lines(out, images):
    lines = out.splitlines()
    check(len(lines) == len(images), f"expected {len(images)} lines, got:\n{out}")
    for line, image in zip(lines, images):
        obj = json.loads(line)
        check(list(obj) == ["image", "codes", "ms"], f"keys {list(obj)}")
        check(obj["image"] == image, obj["image"])
        check(isinstance(obj["ms"], (int, float)) and obj["ms"] >= 0, 'isinstance(obj["ms"], (int, float)) and obj["ms"] >= 0')
        check(len(obj["codes"]) == 1, f"{image}: {obj['codes']}")
        code = obj["codes"][0]
        check(code["label"] == expected_text(image), f"{image}: {code['label']!r}")
        check(len(code["corners"]) == 4, 'len(code["corners"]) == 4')
        check(all(len(p) == 2 and all(isinstance(v, (int, float)) for v in p)
                   for p in code["corners"]), 'all(len(p) == 2 and all(isinstance(v, (int, float)) for v in p)\n                   for p in code["corners"])')


def case_detect_json_lines(cli, data):
    images = [os.path.join(data, "photos", n) for n in ("dm-0.png", "dm-f.png")]
    code, out, err = run(cli, "markers", "detect", *images)
    check(code == EXIT_OK, f"exit {code}: {err}")
    check_lines(out, images)


def case_detect_unreadable_image(cli, data):
    good = os.path.join(data, "photos", "dm-0.png")
    with tempfile.TemporaryDirectory() as tmp:
        bad = os.path.join(tmp, "not-an-image.png")
        with open(bad, "w") as f:
            f.write("hello")
        missing = os.path.join(tmp, "missing.png")
        code, out, err = run(cli, "markers", "detect", bad, good, missing)
    check(code == EXIT_BAD_INPUT, f"exit {code}")
    check_lines(out, [good])  # the readable image is still processed
    check("not-an-image.png: cannot read image" in err, err)
    check("missing.png: cannot read image" in err, err)


def case_detect_help(cli, data):
    code, out, _ = run(cli, "markers", "detect", "--help")
    check(code == EXIT_OK and "one JSON line per image" in out, out)
    code, _, err = run(cli, "markers", "detect")
    check(code == EXIT_BAD_INPUT and "IMAGE" in err, err)
    code, _, err = run(cli, "markers", "detect", "--max-candidates", "abc", "x.png")
    check(code == EXIT_BAD_INPUT and "--max-candidates needs a positive whole number" in err, err)
    # Time budgets are gone (results must not depend on load): the old option says so.
    code, _, err = run(cli, "markers", "detect", "--budget", "150", "x.png")
    check(code == EXIT_BAD_INPUT and "count work, not time" in err, err)
    code, _, err = run(cli, "markers", "frobnicate")
    check(code == EXIT_BAD_INPUT, err)


def case_calibrate_bad_input(cli, data):
    code, _, err = run(cli, "calibrate", "a.png", "--board", "9by6", "-o", "x.yaml")
    check(code == EXIT_BAD_INPUT and "--board" in err, err)
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "camera.yaml")
        # Photos of codes hold no chessboard: too few views, nothing written.
        photos = [os.path.join(data, "photos", "dm-0.png")] * 3
        code, _, err = run(cli, "calibrate", *photos, "-o", out)
        check(code == EXIT_BAD_INPUT and "at least 3" in err, err)
        check(not os.path.exists(out), 'not os.path.exists(out)')
        # Views of different sizes come from different camera modes: refused.
        mixed = [os.path.join(data, "photos", n) for n in ("dm-0.png", "dm-f.png")]
        code, _, err = run(cli, "calibrate", *mixed, "-o", out)
        check(code == EXIT_BAD_INPUT and "one camera mode" in err, err)


def pdf_pages(path):
    """Number of page objects (/Type /Page, not the /Pages tree) of a PDF file."""
    with open(path, "rb") as f:
        data = f.read()
    check(data.startswith(b"%PDF-"), f"{path} is not a PDF: {data[:16]!r}")
    check(data.rstrip().endswith(b"%%EOF"), f"{path} is truncated")
    return len(re.findall(rb"/Type\s*/Page(?![A-Za-z])", data))


def case_sheet_pdf_pages(cli, data):
    with tempfile.TemporaryDirectory() as tmp:
        # 8 cm codes: 2 x 2 per A4 or Letter page, so forty codes take ten pages.
        for paper, labels, size, pages in (("a4", "A01-A40", "0.08", 10),
                                           ("letter", "A01-A40", "0.08", 10),
                                           ("a4", "A01,A05,B10-B12", "0.08", 2),
                                           ("a4", "A01-A40", "0.03", 2),
                                           ("a4", "A1", "0.16", 1)):
            out = os.path.join(tmp, f"codes-{paper}-{size}.pdf")
            code, _, err = run(cli, "markers", "sheet", "--labels", labels, "--size", size,
                               "--paper", paper, "-o", out)
            check(code == EXIT_OK, f"{labels} {size} {paper}: exit {code}: {err}")
            check(f"{pages} page" in err, err)
            check(pdf_pages(out) == pages, f"{labels} {size} {paper}: {pdf_pages(out)} pages")
        # The defaults: 8 cm, A4, 10x10; the temporary beside the output is gone.
        out = os.path.join(tmp, "default.pdf")
        code, _, err = run(cli, "markers", "sheet", "--labels", "A01-A05", "-o", out)
        check(code == EXIT_OK, err)
        check(pdf_pages(out) == 2, 'pdf_pages(out) == 2')
        check("side 8.0 cm" in err, err)
        # Longer labels fit once the symbol size is automatic.
        out = os.path.join(tmp, "auto.pdf")
        code, _, err = run(cli, "markers", "sheet", "--labels", "DOOR1-DOOR3", "--symbol", "0",
                           "-o", out)
        check(code == EXIT_OK, err)
        check(pdf_pages(out) == 1, 'pdf_pages(out) == 1')
        check(sorted(os.listdir(tmp)) == sorted(
            [f"codes-{p}-{s}.pdf" for p, s in (("a4", "0.08"), ("letter", "0.08"),
                                               ("a4", "0.03"), ("a4", "0.16"))]
            + ["default.pdf", "auto.pdf"]), os.listdir(tmp))


def case_sheet_bad_input(cli, data):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "codes.pdf")
        cases = [
            (["--labels", "A40-A01", "-o", out], "A40-A01: range runs backwards"),
            (["--labels", "A01-B05", "-o", out], "different prefixes"),
            (["--labels", "A01,,A03", "-o", out], "item 2 of the list is empty"),
            (["--labels", "", "-o", out], "no labels given"),
            (["--labels", "ABCD", "-o", out], 'label "ABCD" does not fit a 10x10'),
            (["--labels", "ABCD", "-o", out], "shorter labels"),
            (["--labels", "A01", "--size", "0", "-o", out], "--size needs a positive length"),
            (["--labels", "A01", "--size", "-0.08", "-o", out], "--size needs a positive length"),
            (["--labels", "A01", "--size", "8cm", "-o", out], "--size needs a positive length"),
            (["--labels", "A01", "--size", "0.5", "-o", out], "does not fit on an A4 page"),
            (["--labels", "A01", "--size", "0.5", "--paper", "letter", "-o", out],
             "does not fit on a Letter page"),
            (["--labels", "A01", "--size", "0.0001", "-o", out], "too small"),
            (["--labels", "A01", "--paper", "a3", "-o", out], "--paper is a4 or letter"),
            (["--labels", "A01", "--symbol", "11", "-o", out], "no square DataMatrix symbol"),
            (["--labels", "A01", "--symbol", "x", "-o", out], "--symbol needs"),
            (["--labels", "A01"], "missing option -o"),
            (["-o", out], "missing option --labels"),
            (["--labels", "A01", "-o", out, "--frobnicate"], "unknown option --frobnicate"),
        ]
        for args, message in cases:
            code, _, err = run(cli, "markers", "sheet", *args)
            check(code == EXIT_BAD_INPUT, f"{args}: exit {code}: {err}")
            check(message in err, f"{args}: expected {message!r} in: {err}")
            check(not os.path.exists(out), f"{args}: wrote {out}")
        # A directory that does not exist: a run-time failure, nothing written.
        missing = os.path.join(tmp, "no-such-dir", "codes.pdf")
        code, _, err = run(cli, "markers", "sheet", "--labels", "A01", "-o", missing)
        check(code == 1 and "cannot write" in err, f"exit {code}: {err}")
        check(os.listdir(tmp) == [], os.listdir(tmp))


def worlds_dir(data):
    return os.path.join(data, "..", "..", "..", "resources", "worlds")


def case_plan_world(cli, data):
    world = os.path.join(worlds_dir(data), "two-rooms.world.json")
    with tempfile.TemporaryDirectory() as tmp:
        # The hand-placed layout of the sample leaves places without a readable code.
        code, out, err = run(cli, "markers", "coverage", world)
        check(code == EXIT_OK, f"exit {code}: {err}")
        have = json.loads(out)
        check(have["k"] == 1 and len(have["codes"]) == 16, out)
        check(0 < have["coverage"] < 1, out)
        planned = os.path.join(tmp, "planned.world.json")
        sheet = os.path.join(tmp, "codes.pdf")
        code, out, err = run(cli, "markers", "plan", world, "--size", "0.08", "-o", planned,
                             "--sheet", sheet)
        check(code == EXIT_OK, f"exit {code}: {err}")
        plan = json.loads(out)
        check(plan["coverage"] == 1.0 and plan["covered"] == plan["places"], out)
        check(plan["places"] == have["places"], "same reachable places either way")
        check("100.0 % of" in err, err)
        with open(planned) as f:
            w = json.load(f)
        check(w["format"] == "waymark-world", w.get("format"))
        labels = [c["label"] for c in w["codes"]]
        check(labels == [c["label"] for c in plan["codes"]] and labels[0] == "A01", labels)
        check(all(c["size"] == 0.08 for c in w["codes"]), w["codes"])
        check(w["walls"] == json.load(open(world))["walls"], "walls kept")
        check(pdf_pages(sheet) == (len(labels) + 3) // 4, f"{len(labels)} codes, "
              f"{pdf_pages(sheet)} pages")
        # The planned world covers itself fully, by the coverage command's own count.
        code, out, err = run(cli, "markers", "coverage", planned)
        check(code == EXIT_OK and json.loads(out)["coverage"] == 1.0, out + err)
        # A cap on the codes: fewer codes, the coverage reached is reported.
        capped = os.path.join(tmp, "capped.world.json")
        code, out, err = run(cli, "markers", "plan", world, "--max-codes", "5", "-o", capped)
        check(code == EXIT_OK, err)
        c = json.loads(out)
        check(len(c["codes"]) == 5 and c["coverage"] < 1.0, out)
        # k = 2 needs more codes than k = 1.
        code, out, err = run(cli, "markers", "plan", world, "--k", "2", "-o", capped)
        check(code == EXIT_OK, err)
        two = json.loads(out)
        check(two["k"] == 2 and len(two["codes"]) > len(plan["codes"]), out)
        check(two["coverage"] == 1.0, out)


def case_plan_bad_input(cli, data):
    world = os.path.join(worlds_dir(data), "two-rooms.world.json")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "planned.world.json")
        no_node = os.path.join(tmp, "no-node.world.json")
        with open(no_node, "w") as f:
            json.dump({"format": "waymark-world", "version": 1, "name": "empty",
                       "corridors": {"width": 1.0, "nodes": {}, "edges": []},
                       "walls": [[[0, 0], [4, 0], [4, 3], [0, 3], [0, 0]]]}, f)
        cases = [
            ([world], "missing option -o"),
            ([world, "--k", "0", "-o", out], "--k needs a positive whole number"),
            ([world, "--max-codes", "x", "-o", out], "--max-codes needs a positive whole"),
            ([world, "--size", "0", "-o", out], "--size needs a positive length"),
            ([world, "--first-letter", "a", "-o", out], "--first-letter needs one capital"),
            ([no_node, "-o", out], "must contain at least one node"),
            ([os.path.join(tmp, "missing.json"), "-o", out], "missing.json"),
            (["-o", out], "give one WORLD.json"),
        ]
        for args, message in cases:
            code, _, err = run(cli, "markers", "plan", *args)
            check(code == EXIT_BAD_INPUT, f"{args}: exit {code}: {err}")
            check(message in err, f"{args}: expected {message!r} in: {err}")
            check(not os.path.exists(out), f"{args}: wrote {out}")


def case_free_floor(cli, data):
    def code(label, x, y, yaw):
        return {"label": label, "x": x, "y": y, "yaw": yaw, "z": 0.55, "size": 0.08,
                "corner_sd_px": 0.05, "samples": 5}
    # Two points 2 m apart in a corridor, each reading two codes on each wall.
    up, down = 1.5707963, -1.5707963
    def seen(dx):
        return [code(l, x - dx, y, yaw) for l, x, y, yaw in
                (("N1", 0.5, 1.5, down), ("N2", 1.5, 1.5, down),
                 ("S1", 0.5, -1.5, up), ("S2", 1.5, -1.5, up))]
    doc = {"format": "waymark-marker-map", "version": 1, "local_maps": [
        {"observation_point": "P", "codes": seen(0.0)},
        {"observation_point": "Q", "codes": seen(2.0)}]}
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "marker-map.json")
        with open(path, "w") as f:
            json.dump(doc, f)
        image = os.path.join(tmp, "free.png")
        code_, out, err = run(cli, "markers", "free-floor", path, "--image", image)
        check(code_ == EXIT_OK, f"exit {code_}: {err}")
        summary = json.loads(out)
        check(summary["global_map"] == 0 and summary["cell_m"] == 0.05, out)
        # The corridor between the walls, 3 m wide, is open over most of the 2 m between P and Q.
        check(4.0 < summary["free_area_m2"] < 12.0, out)
        check(0.8 < summary["max_clearance_m"] <= 1.5, out)
        with open(image, "rb") as f:
            check(f.read(8) == b"\x89PNG\r\n\x1a\n", "not a PNG")
        for args, message in [([path, "--global-map", "7"], "no global map 7"),
                              ([os.path.join(tmp, "missing.json")], "missing.json"),
                              ([], "give one MARKER-MAP.json")]:
            code_, _, err = run(cli, "markers", "free-floor", *args)
            check(code_ == EXIT_BAD_INPUT, f"{args}: exit {code_}: {err}")
            check(message in err, f"{args}: expected {message!r} in: {err}")


def case_sheet_help(cli, data):
    code, out, _ = run(cli, "markers", "sheet", "--help")
    check(code == EXIT_OK, code)
    for word in ("--labels", "--size", "--paper", "--symbol", "A01-A40", "actual size"):
        check(word in out, f"{word} not in:\n{out}")
    code, out, _ = run(cli, "--help")
    check(code == EXIT_OK and "markers sheet" in out, out)
    code, out, _ = run(cli, "markers", "--help")
    check(code == EXIT_OK and "markers sheet" in out, out)


def main():
    cases = {n[5:]: f for n, f in globals().items() if n.startswith("case_")}
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("case", choices=sorted(cases))
    a = ap.parse_args()
    try:
        cases[a.case](a.cli, a.data)
    except (CheckFailed, AssertionError) as e:
        print(f"FAILED {a.case}: {e}", file=sys.stderr)
        return 1
    print(f"ok {a.case}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
