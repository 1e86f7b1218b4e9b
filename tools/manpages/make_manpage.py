#!/usr/bin/env python3
"""Writes a program's man page from its own --help and --version, so the page cannot drift
from what the program says (issue: one source for both).

  make_manpage.py --program PATH --name NAME --out NAME.1.gz [--subcommands]

--subcommands (waymark-cli): the top --help's "commands:" list names the subcommands; each
one's `NAME CMD --help` becomes a subsection, and so does every further `NAME ... --help`
those pages point to. Qt-style help ("Usage:", "Options:", "Arguments:") becomes SYNOPSIS,
DESCRIPTION and OPTIONS; a line "Exit status: ..." becomes EXIT STATUS.
The .gz is written with mtime 0, so the same help makes the same bytes.
"""
import argparse
import gzip
import os
import re
import subprocess
import sys


def run(cmd):
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", LC_ALL="C.UTF-8", LANG="C.UTF-8")
    env.pop("LANGUAGE", None)
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=60)
    if r.returncode != 0:
        sys.exit(f"make_manpage: {' '.join(cmd)} exited {r.returncode}: {r.stderr.strip()}")
    return r.stdout


def esc(text):
    """roff-escapes one line of text."""
    text = text.replace("\\", "\\e").replace("-", "\\-")
    if text.startswith((".", "'")):
        text = "\\&" + text
    return text


def verbatim(lines):
    out = [".nf"]
    out += [esc(l) for l in lines]
    out.append(".fi")
    return out


def split_exit_status(lines):
    """Removes the "Exit status: ..." paragraph from `lines`; returns (rest, its text)."""
    for i, l in enumerate(lines):
        if l.startswith("Exit status:"):
            j = i + 1
            while j < len(lines) and lines[j].strip():
                j += 1
            status = " ".join(x.strip() for x in lines[i:j])[len("Exit status:"):].strip()
            return lines[:i] + lines[j:], status
    return lines, ""


def qt_help(name, text):
    """Sections of a QCommandLineParser help text."""
    lines, status = split_exit_status(text.rstrip("\n").split("\n"))
    synopsis = lines[0][len("Usage: "):] if lines and lines[0].startswith("Usage: ") else name
    # Qt prints the program as it was started (a build path): the page names it.
    synopsis = re.sub(r"^\S+", name, synopsis)
    blocks, current = {"description": []}, "description"
    for l in lines[1:]:
        if l in ("Options:", "Arguments:"):
            current = l[:-1].lower()
            blocks[current] = []
            continue
        blocks[current].append(l)
    out = [".SH SYNOPSIS", esc(synopsis), ".SH DESCRIPTION"]
    out += [esc(l.strip()) if l.strip() else ".PP" for l in blocks["description"]]
    for title in ("options", "arguments"):
        if title not in blocks:
            continue
        out.append(".SH " + title.upper())
        for l in blocks[title]:
            m = re.match(r"^  (\S.*?)\s{2,}(\S.*)$", l)
            if m:
                out += [".TP", ".B " + esc(m.group(1)), esc(m.group(2))]
            elif l.strip():
                out.append(esc(l.strip()))
    return out, status, synopsis


def cli_help(name, program, text):
    """Sections of waymark-cli's own help and of each subcommand's."""
    lines, status = split_exit_status(text.rstrip("\n").split("\n"))
    synopsis = lines[0][len("usage: "):] if lines[0].startswith("usage: ") else name
    commands, seen = [], set()
    in_commands = False
    description = []
    for l in lines[1:]:
        if l == "commands:":
            in_commands = True
            continue
        if in_commands and l and not l.startswith(" "):
            in_commands = False
        if in_commands:
            m = re.match(r"^  ([a-z][a-z-]*)\b", l)
            if m and m.group(1) not in seen:
                seen.add(m.group(1))
                commands.append([m.group(1)])
        else:
            description.append(l)
    out = [".SH SYNOPSIS", esc(synopsis), ".SH DESCRIPTION"]
    out += [esc(l.strip()) if l.strip() else ".PP" for l in description]
    out.append(".SH COMMANDS")
    out += verbatim([l for l in lines if l.startswith("  ")])
    done = set()
    while commands:
        words = commands.pop(0)
        if tuple(words) in done:
            continue
        done.add(tuple(words))
        sub = run([program, *words, "--help"])
        out.append(".SS " + esc(" ".join([name, *words])))
        out += verbatim(sub.rstrip("\n").split("\n"))
        for m in re.finditer(r"see '" + re.escape(name) + r" ([a-z ]+?) --help'", sub):
            commands.append(m.group(1).split())
    return out, status, synopsis


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--program", required=True)
    p.add_argument("--name", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--subcommands", action="store_true")
    p.add_argument("--see-also", default="")
    a = p.parse_args()
    version = run([a.program, "--version"]).strip()
    text = run([a.program, "--help"])
    if a.subcommands:
        body, status, _ = cli_help(a.name, a.program, text)
    else:
        body, status, _ = qt_help(a.name, text)
    first = next((l.strip() for l in text.split("\n")[1:] if l.strip()), a.name)
    summary = re.sub(r"^" + re.escape(a.name) + r":\s*", "", first)
    summary = re.split(r"(?<=[a-z])\. ", summary)[0].rstrip(".")  # the first sentence
    page = [f'.TH "{a.name.upper()}" 1 "" "{esc(version)}" "Waymark manual"',
            ".SH NAME", f"{esc(a.name)} \\- {esc(summary)}"] + body
    if status:
        page += [".SH EXIT STATUS", esc(status)]
    page += [".SH VERSION", esc(version)]
    if a.see_also:
        page += [".SH SEE ALSO",
                 ", ".join(f"\\fB{esc(s)}\\fR(1)" for s in a.see_also.split(","))]
    data = ("\n".join(page) + "\n").encode("utf-8")
    tmp = a.out + ".tmp"
    with open(tmp, "wb") as f:
        with gzip.GzipFile(filename="", mode="wb", fileobj=f, mtime=0) as g:
            g.write(data)
    os.replace(tmp, a.out)


if __name__ == "__main__":
    main()
