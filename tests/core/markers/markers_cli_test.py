#!/usr/bin/env python3
"""Command-line tests of `waymark-cli markers detect` and `calibrate` (one case per run).

    markers_cli_test.py --cli PATH/waymark-cli --data tests/data/markers CASE

Standard library only.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

EXIT_OK, EXIT_BAD_INPUT = 0, 2


def run(cli, *args):
    p = subprocess.run([cli, *args], capture_output=True, text=True, timeout=50)
    return p.returncode, p.stdout, p.stderr


def expected_text(png):
    with open(png[:-4] + ".txt", "rb") as f:
        return f.read().decode("latin-1")


def check_lines(out, images):
    lines = out.splitlines()
    assert len(lines) == len(images), f"expected {len(images)} lines, got:\n{out}"
    for line, image in zip(lines, images):
        obj = json.loads(line)
        assert list(obj) == ["image", "codes", "ms"], f"keys {list(obj)}"
        assert obj["image"] == image, obj["image"]
        assert isinstance(obj["ms"], (int, float)) and obj["ms"] >= 0
        assert len(obj["codes"]) == 1, f"{image}: {obj['codes']}"
        code = obj["codes"][0]
        assert code["label"] == expected_text(image), f"{image}: {code['label']!r}"
        assert len(code["corners"]) == 4
        assert all(len(p) == 2 and all(isinstance(v, (int, float)) for v in p)
                   for p in code["corners"])


def case_detect_json_lines(cli, data):
    images = [os.path.join(data, "photos", n) for n in ("dm-0.png", "dm-f.png")]
    code, out, err = run(cli, "markers", "detect", *images)
    assert code == EXIT_OK, f"exit {code}: {err}"
    check_lines(out, images)


def case_detect_unreadable_image(cli, data):
    good = os.path.join(data, "photos", "dm-0.png")
    with tempfile.TemporaryDirectory() as tmp:
        bad = os.path.join(tmp, "not-an-image.png")
        with open(bad, "w") as f:
            f.write("hello")
        missing = os.path.join(tmp, "missing.png")
        code, out, err = run(cli, "markers", "detect", bad, good, missing)
    assert code == EXIT_BAD_INPUT, f"exit {code}"
    check_lines(out, [good])  # the readable image is still processed
    assert "not-an-image.png: cannot read image" in err, err
    assert "missing.png: cannot read image" in err, err


def case_detect_help(cli, data):
    code, out, _ = run(cli, "markers", "detect", "--help")
    assert code == EXIT_OK and "one JSON line per image" in out, out
    code, _, err = run(cli, "markers", "detect")
    assert code == EXIT_BAD_INPUT and "IMAGE" in err, err
    code, _, err = run(cli, "markers", "detect", "--budget", "abc", "x.png")
    assert code == EXIT_BAD_INPUT and "--budget" in err, err
    code, _, err = run(cli, "markers", "frobnicate")
    assert code == EXIT_BAD_INPUT, err


def case_calibrate_bad_input(cli, data):
    code, _, err = run(cli, "calibrate", "a.png", "--board", "9by6", "-o", "x.yaml")
    assert code == EXIT_BAD_INPUT and "--board" in err, err
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "camera.yaml")
        # Photos of codes hold no chessboard: too few views, nothing written.
        photos = [os.path.join(data, "photos", "dm-0.png")] * 3
        code, _, err = run(cli, "calibrate", *photos, "-o", out)
        assert code == EXIT_BAD_INPUT and "at least 3" in err, err
        assert not os.path.exists(out)
        # Views of different sizes come from different camera modes: refused.
        mixed = [os.path.join(data, "photos", n) for n in ("dm-0.png", "dm-f.png")]
        code, _, err = run(cli, "calibrate", *mixed, "-o", out)
        assert code == EXIT_BAD_INPUT and "one camera mode" in err, err


def main():
    cases = {n[5:]: f for n, f in globals().items() if n.startswith("case_")}
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("case", choices=sorted(cases))
    a = ap.parse_args()
    try:
        cases[a.case](a.cli, a.data)
    except AssertionError as e:
        print(f"FAILED {a.case}: {e}", file=sys.stderr)
        return 1
    print(f"ok {a.case}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
