#!/usr/bin/env python3
"""`waymark --lang L --help` exits 0 and prints the help in L: the .qm files really load (a
translated phrase is there and, for another language than English, the English one is not)."""
import argparse
import os
import subprocess
import sys

ENGLISH = "map editor and mission console"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--studio", required=True)
    p.add_argument("--lang", required=True)
    p.add_argument("--expect", required=True)
    a = p.parse_args()
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    r = subprocess.run([a.studio, "--lang", a.lang, "--help"], capture_output=True, text=True,
                       env=env, timeout=50)
    out = r.stdout + r.stderr
    problems = []
    if r.returncode != 0:
        problems.append(f"exit code {r.returncode}")
    if a.expect not in out:
        problems.append(f"no '{a.expect}' in the help")
    if a.lang != "en" and ENGLISH in out:
        problems.append("the help is still in English")
    if problems:
        print(f"--lang {a.lang}: " + "; ".join(problems) + "\n" + out)
        sys.exit(1)
    print(f"--lang {a.lang}: help in that language, exit 0")


if __name__ == "__main__":
    main()
