"""The Debian packages, built by CPack from this build tree and checked as an installer would
see them: contents, dependencies, maintainer scripts; then extracted into a temporary root where
the installed programs run from /usr/share/waymark, not from the source tree.

Usage: packaging_test.py --build BUILD_DIR --version X.Y.Z
"""
import argparse
import glob
import gzip
import os
import re
import shutil
import subprocess
import sys
import tempfile

ARGS = None
FAILURES = []


def check(cond, what):
    if not cond:
        FAILURES.append(what)
        print("FAIL:", what, file=sys.stderr)


def run(cmd, ok=(0,), env=None, cwd=None, timeout=600):
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=cwd, timeout=timeout)
    if r.returncode not in ok:
        raise AssertionError(f"{' '.join(cmd)} exited {r.returncode}:\n{r.stdout}\n{r.stderr}")
    return r


def field(deb, name):
    return run(["dpkg-deb", "-f", deb, name]).stdout.strip()


def contents(deb):
    """The paths a package installs ("/usr/bin/waymarkd", ...), directories with a slash."""
    out = run(["dpkg-deb", "-c", deb]).stdout
    return [line.split(None, 5)[5].split(" -> ")[0][1:] for line in out.splitlines()]


# Where each package may put files (the FHS; /etc and /lib/systemd for the robot only).
ALLOWED = {
    "waymark-studio": ("/usr/bin/waymark", "/usr/share/applications/", "/usr/share/icons/hicolor/",
                       "/usr/share/metainfo/", "/usr/share/mime/packages/",
                       "/usr/share/waymark/translations/", "/usr/share/doc/waymark-studio/",
                       "/usr/share/man/man1/waymark.1.gz"),
    "waymark-robot": ("/usr/bin/waymarkd", "/usr/bin/waymark-vda5050", "/etc/waymark/waymarkd.conf",
                      "/lib/systemd/system/waymarkd.service", "/usr/share/waymark/robot/",
                      "/usr/share/doc/waymark-robot/", "/usr/share/man/man1/waymarkd.1.gz",
                      "/usr/share/man/man1/waymark-vda5050.1.gz"),
    "waymark-tools": ("/usr/bin/waymark-cli", "/usr/share/waymark/worlds/",
                      "/usr/share/waymark/scenarios/", "/usr/share/doc/waymark-tools/",
                      "/usr/share/man/man1/waymark-cli.1.gz"),
}
# Runtime libraries dpkg-shlibdeps must have found for each package.
NEEDS = {
    "waymark-studio": ("libqt6widgets6", "libqcustomplot2.1-qt6", "libopencv-core", "libdmtx0b",
                       "qt6-qpa-plugins"),
    "waymark-robot": ("libqt6network6", "libopencv-core", "libdmtx0b", "adduser", "libmosquitto1"),
    "waymark-tools": ("libqt6core6", "libopencv-core", "libdmtx0b"),
}


def build_packages(out):
    run(["cpack", "-G", "DEB", "-B", out, "--config", os.path.join(ARGS.build, "CPackConfig.cmake")],
        timeout=900)
    debs = {}
    for deb in glob.glob(os.path.join(out, "*.deb")):
        debs[field(deb, "Package")] = deb
    check(sorted(debs) == sorted(ALLOWED), f"packages built: {sorted(debs)}")
    return debs


def check_package(name, deb):
    check(field(deb, "Version") == ARGS.version + "-1", f"{name}: version {field(deb, 'Version')}")
    depends = field(deb, "Depends")
    for lib in NEEDS[name]:
        check(lib in depends, f"{name}: Depends lacks {lib}: {depends}")
    check("waymark-" not in depends, f"{name}: a package depends on another: {depends}")
    for path in contents(deb):
        if path.endswith("/"):
            continue
        # An entry ending in "/" is a directory the package fills; any other names one file.
        allowed = any(path.startswith(a) if a.endswith("/") else path == a for a in ALLOWED[name])
        check(allowed, f"{name}: {path} is outside its places")
        check("/usr/local" not in path and "/build/" not in path, f"{name}: {path}")
    text = run(["dpkg-deb", "-I", deb]).stdout
    if name == "waymark-robot":
        for script in ("postinst", "prerm", "postrm", "conffiles"):
            check(script in text, f"waymark-robot: no {script}")
        ctl = tempfile.mkdtemp()
        run(["dpkg-deb", "-e", deb, ctl])
        check(open(os.path.join(ctl, "conffiles")).read().split() == ["/etc/waymark/waymarkd.conf"],
              "waymark-robot: conffiles")
        for script in ("postinst", "prerm", "postrm"):
            path = os.path.join(ctl, script)
            check(os.stat(path).st_mode & 0o777 == 0o755, f"{script} mode")
            run(["sh", "-n", path])
        shutil.rmtree(ctl)


def check_installed(root):
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", LC_ALL="C.UTF-8")
    env.pop("WAYMARK_RESOURCE_DIR", None)
    bin_ = os.path.join(root, "usr/bin")
    share = os.path.join(root, "usr/share")
    # --version names the version and a commit.
    for program in ("waymark-cli", "waymarkd", "waymark", "waymark-vda5050"):
        v = run([os.path.join(bin_, program), "--version"], env=env).stdout.strip()
        check(re.fullmatch(re.escape(program) + " " + re.escape(ARGS.version) + r" \(git \S+\)", v)
              is not None, f"{program} --version: {v!r}")
    # A sample scenario from /usr/share/waymark, its world found beside it.
    work = tempfile.mkdtemp(prefix="waymark-pkg-run-")
    scenario = os.path.join(share, "waymark/scenarios/tsukuba.scenario.json")
    r = run([os.path.join(bin_, "waymark-cli"), "scenario", "run", scenario,
             "--report", os.path.join(work, "report.json")], env=env, cwd=work, timeout=600)
    check(os.path.getsize(os.path.join(work, "report.json")) > 0, "no scenario report")
    # The shipped configuration, whose simulated robot is found from the install prefix.
    conf = os.path.join(root, "etc/waymark/waymarkd.conf")
    r = run([os.path.join(bin_, "waymarkd"), "--check-config", "--config", conf], env=env)
    check("is valid" in r.stdout and os.path.join(share, "waymark/robot/sim.scenario.json") in
          r.stdout.replace("//", "/"), f"check-config: {r.stdout}")
    check("127.0.0.1:7600" in r.stdout and "/var/lib/waymark" in r.stdout,
          f"check-config reads another file: {r.stdout}")
    # The studio's translations come from <prefix>/share/waymark/translations.
    r = run([os.path.join(bin_, "waymark"), "--lang", "fr", "--help"], env=env)
    check("éditeur de cartes" in r.stdout, f"installed studio not translated: {r.stdout[:200]}")
    # Desktop entry, metainfo, MIME type.
    desktop = os.path.join(share, "applications/io.waymark.Studio.desktop")
    run(["desktop-file-validate", desktop])
    check("MimeType=application/x-waymark-project;" in open(desktop).read(), "desktop MimeType")
    run(["appstreamcli", "validate", "--no-net",
         os.path.join(share, "metainfo/io.waymark.Studio.metainfo.xml")])
    mime = tempfile.mkdtemp(prefix="waymark-mime-")
    shutil.copytree(os.path.join(share, "mime"), os.path.join(mime, "mime"))
    run(["update-mime-database", os.path.join(mime, "mime")])
    globs = open(os.path.join(mime, "mime/globs2")).read()
    check("application/x-waymark-project:*.waymark" in globs, "the *.waymark glob is not registered")
    for size in (16, 32, 48, 64, 128, 256):
        check(os.path.exists(os.path.join(share, f"icons/hicolor/{size}x{size}/apps/io.waymark.Studio.png")),
              f"icon {size}")
    # Man pages: one per program, each subcommand of waymark-cli in it.
    for page in ("waymark", "waymarkd", "waymark-cli", "waymark-vda5050"):
        text = gzip.open(os.path.join(share, f"man/man1/{page}.1.gz")).read().decode("utf-8")
        check(text.startswith(f'.TH "{page.upper()}" 1'), f"{page}.1 header")
        check(".SH EXIT STATUS" in text, f"{page}.1 has no exit status")
    cli_page = gzip.open(os.path.join(share, "man/man1/waymark-cli.1.gz")).read().decode("utf-8")
    for sub in ("learn", "correct", "route", "export", "scenario", "markers", "markers sheet",
                "markers plan", "calibrate"):
        check(".SS waymark\\-cli " + sub + "\n" in cli_page, f"waymark-cli.1 lacks {sub}")
    d_page = gzip.open(os.path.join(share, "man/man1/waymarkd.1.gz")).read().decode("utf-8")
    for option in ("\\-\\-state\\-dir", "\\-\\-check\\-config", "\\-\\-config"):
        check(option in d_page, f"waymarkd.1 lacks {option}")
    # The unit, checked by systemd: a copy whose programs are the extracted ones (the host has
    # none at /usr/bin), every directive known, every program there.
    unit = os.path.join(root, "lib/systemd/system/waymarkd.service")
    if shutil.which("systemd-analyze"):
        check_dir = tempfile.mkdtemp(prefix="waymark-unit-")
        copy = os.path.join(check_dir, "waymarkd.service")
        with open(copy, "w") as f:
            f.write(open(unit).read().replace("/usr/bin/waymarkd", os.path.join(bin_, "waymarkd")))
        r = run(["systemd-analyze", "verify", "--man=no", copy], ok=(0, 1))
        problems = [l for l in (r.stdout + r.stderr).splitlines() if "waymarkd.service" in l]
        check(r.returncode == 0 and not problems, f"systemd-analyze verify: {problems}")
    text = open(unit).read()
    for want in ("User=waymark", "ProtectSystem=strict", "NoNewPrivileges=yes",
                 "StateDirectory=waymark", "Restart=on-failure",
                 "ExecStart=/usr/bin/waymarkd --config /etc/waymark/waymarkd.conf"):
        check(want in text, f"unit lacks {want}")


def main():
    global ARGS
    p = argparse.ArgumentParser()
    p.add_argument("--build", required=True)
    p.add_argument("--version", required=True)
    ARGS = p.parse_args()
    tmp = tempfile.mkdtemp(prefix="waymark-packaging-")
    try:
        debs = build_packages(os.path.join(tmp, "debs"))
        root = os.path.join(tmp, "root")
        for name, deb in sorted(debs.items()):
            check_package(name, deb)
            run(["dpkg-deb", "-x", deb, root])
        check_installed(root)
        # The robot package alone: its configuration needs nothing from the others.
        robot = os.path.join(tmp, "robot-only")
        run(["dpkg-deb", "-x", debs["waymark-robot"], robot])
        r = run([os.path.join(robot, "usr/bin/waymarkd"), "--check-config", "--config",
                 os.path.join(robot, "etc/waymark/waymarkd.conf")], ok=(0, 2))
        check(r.returncode == 0, f"waymark-robot alone: check-config: {r.stdout}{r.stderr}")
        for name, deb in sorted(debs.items()):
            print(f"{os.path.basename(deb)}  {os.path.getsize(deb)} bytes, "
                  f"installed {field(deb, 'Installed-Size')} KiB")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if FAILURES:
        print(f"{len(FAILURES)} check(s) failed", file=sys.stderr)
        sys.exit(1)
    print("ok packaging")


if __name__ == "__main__":
    main()
