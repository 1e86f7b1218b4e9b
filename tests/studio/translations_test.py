#!/usr/bin/env python3
"""Checks that translations/*.ts are complete: lupdate run over the studio and widget sources
(on copies, the tree is left alone) finds no new string, and every message has a finished,
non-empty translation.

    translations_test.py --lupdate PATH/lupdate --source-dir REPO

Standard library only.
"""

import argparse
import glob
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lupdate", required=True)
    ap.add_argument("--source-dir", required=True)
    a = ap.parse_args()
    root = a.source_dir
    sources = sorted(glob.glob(os.path.join(root, "app", "studio", "*.cpp")) +
                     glob.glob(os.path.join(root, "app", "link", "*.cpp")) +
                     glob.glob(os.path.join(root, "widgets", "*.cpp")))
    problems = []
    with tempfile.TemporaryDirectory() as tmp:
        # lupdate writes locations relative to the .ts file: keep the tree's layout.
        os.mkdir(os.path.join(tmp, "translations"))
        copies = []
        for ts in sorted(glob.glob(os.path.join(root, "translations", "*.ts"))):
            copy = os.path.join(tmp, "translations", os.path.basename(ts))
            shutil.copy(ts, copy)
            copies.append(copy)
        if not copies:
            print("no translations/*.ts found", file=sys.stderr)
            return 1
        p = subprocess.run([a.lupdate, "-silent", *sources, "-ts", *copies],
                           capture_output=True, text=True, timeout=120)
        if p.returncode != 0:
            print(p.stdout + p.stderr, file=sys.stderr)
            return 1
        for copy in copies:
            name = os.path.basename(copy)
            for context in ET.parse(copy).getroot().iter("context"):
                ctx = context.findtext("name")
                for message in context.iter("message"):
                    source = message.findtext("source")
                    tr = message.find("translation")
                    kind = tr.get("type") if tr is not None else "missing"
                    if kind in ("vanished", "obsolete"):
                        problems.append(f"{name}: {ctx}: {source!r}: no longer in the sources")
                    elif kind == "unfinished" or tr is None or not "".join(tr.itertext()).strip():
                        problems.append(f"{name}: {ctx}: {source!r}: not translated")
    for line in problems:
        print(line, file=sys.stderr)
    if problems:
        print(f"FAILED: {len(problems)} translation problems", file=sys.stderr)
        return 1
    print(f"ok: {len(copies)} translation files complete")
    return 0


if __name__ == "__main__":
    sys.exit(main())
