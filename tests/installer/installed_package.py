#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The Debian package as a user gets it: cpack -G DEB on the build tree, the .deb unpacked into a
scratch root (dpkg -x), and the programs run from there, away from the source and build trees.

Usage: installed_package.py BUILD_DIR VERSION SNAPID STUDIO
(SNAPID and STUDIO are the built programs; they must exist, the package is made from them).
Exits non-zero with every failed check listed.
"""
import gzip
import os
import re
import shutil
import subprocess
import sys
import tempfile

APP_ID = "org.snapid.Studio"
failures = []


def check(condition, what):
    print(("ok    " if condition else "FAIL  ") + what, flush=True)
    if not condition:
        failures.append(what)
    return condition


def run(cmd, env=None, timeout=120):
    started = subprocess.run(cmd, env=env, timeout=timeout, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, encoding="utf-8", errors="replace")
    return started.returncode, started.stdout, started.stderr


def options_of(help_text):
    return set(re.findall(r"(?<![\w-])--[a-z][a-z0-9-]*", help_text))


def main():
    build_dir, version, built_snapid, built_studio = sys.argv[1:5]
    for program in (built_snapid, built_studio):
        if not os.path.isfile(program):
            print(f"{program}: not built; build snapid and snapid-studio first", file=sys.stderr)
            return 1

    scratch = tempfile.mkdtemp(prefix="snapid-installer-test-")
    try:
        return check_package(build_dir, version, scratch)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def check_package(build_dir, version, scratch):
    out_dir = os.path.join(scratch, "packages")
    # -B: the package and CPack's staging go to the scratch folder, not into the build tree.
    code, out, err = run(["cpack", "-G", "DEB", "-B", out_dir, "--config",
                          os.path.join(build_dir, "CPackConfig.cmake")], timeout=300)
    if not check(code == 0, "cpack -G DEB succeeds"):
        print(out, err)
        return 1
    debs = [f for f in os.listdir(out_dir) if f.endswith(".deb")]
    if not check(len(debs) == 1, f"one .deb written ({debs})"):
        return 1
    deb = os.path.join(out_dir, debs[0])

    # The control fields: one version, dependencies from shlibdeps.
    _, fields, _ = run(["dpkg-deb", "--field", deb, "Package", "Version", "Depends"])
    print(fields)
    check(re.search(rf"^Version: {re.escape(version)}$", fields, re.M) is not None, f"package version is {version}")
    depends = re.search(r"^Depends: (.*)$", fields, re.M)
    depends = depends.group(1) if depends else ""
    for library in ("libqt6widgets6", "libqt6opengl6", "libassimp5", "liburdfdom-model", "libsvm3", "libc6"):
        check(library in depends, f"Depends (shlibdeps) names {library}")

    # lintian, as a distribution would run it: no error (maintainer address, changelog,
    # copyright, compressed man pages ...); its warnings and notes are printed, not failed.
    code, out, err = run(["lintian", "--fail-on", "error", "--tag-display-limit", "0", deb], timeout=300)
    errors = [line for line in out.splitlines() if line.startswith("E: ")]
    print(out.strip() or "lintian: no tags")
    check(code == 0 and not errors, f"lintian reports no error ({len(errors)} errors, exit {code})")
    if code != 0 and not errors:
        print(err)

    root = os.path.join(scratch, "root")
    code, _, err = run(["dpkg", "-x", deb, root])
    if not check(code == 0, "dpkg -x unpacks the package"):
        print(err)
        return 1
    usr = os.path.join(root, "usr")
    share = os.path.join(usr, "share")
    resources = os.path.join(share, "snapid", "resources")
    for relative in ("bin/snapid", "bin/snapid-studio",
                     "share/snapid/resources/robots/ur3/ur3.urdf",
                     "share/snapid/resources/robots/ur3/meshes/base.stl",
                     "share/snapid/resources/parts/four-hook-box.json",
                     "share/snapid/resources/cells/virtual.json",
                     "share/snapid/resources/cells/emulated.json",
                     f"share/applications/{APP_ID}.desktop",
                     f"share/metainfo/{APP_ID}.metainfo.xml",
                     f"share/icons/hicolor/scalable/apps/{APP_ID}.svg",
                     "share/man/man1/snapid.1.gz", "share/man/man1/snapid-studio.1.gz",
                     "share/doc/snapid/CHANGELOG.md", "share/doc/snapid/changelog.gz",
                     "share/doc/snapid/copyright",
                     "share/snapid/translations/snapid_studio_ja.qm",
                     "share/snapid/translations/snapid_widgets_ja.qm"):
        check(os.path.exists(os.path.join(usr, relative)), f"the package installs /usr/{relative}")

    # The installed programs, with a home of their own and no hint towards the source tree.
    env = {k: v for k, v in os.environ.items() if not k.startswith("SNAPID_")}
    home = os.path.join(scratch, "home")
    os.makedirs(home)
    env.update(HOME=home, XDG_CONFIG_HOME=os.path.join(home, ".config"),
               XDG_DATA_HOME=os.path.join(home, ".local/share"), XDG_RUNTIME_DIR=home, LC_ALL="C.UTF-8")
    snapid = os.path.join(usr, "bin", "snapid")
    studio = os.path.join(usr, "bin", "snapid-studio")

    code, out, _ = run([snapid, "--version"], env)
    check(code == 0 and re.match(rf"snapid {re.escape(version)}( \(\w+\))?$", out.strip()) is not None,
          f"installed snapid --version says {version} ({out.strip()!r})")
    code, out, _ = run([studio, "--version"], env)
    check(code == 0 and out.startswith(f"snapid-studio {version} "),
          f"installed snapid-studio --version says {version} ({out.strip()!r})")

    code, out, err = run([snapid, "demo", "--quick", "--threads", "2"], env, timeout=120)
    check(code == 0 and "demo finished" in out and "Table 2" in out, "installed snapid demo --quick runs to the end")
    if code != 0:
        print(out[-2000:], err[-2000:])

    code, out, err = run([snapid, "devices", "--cell", os.path.join(resources, "cells", "virtual.json")], env)
    check(code == 0, "installed snapid devices reads the installed cells/virtual.json")
    if code != 0:
        print(out, err)

    # The Studio under Xvfb: the window renders, and the 3-D view's robot is the installed URDF.
    shot = os.path.join(scratch, "studio.png")
    code, out, err = run(["xvfb-run", "-a", "-s", "-screen 0 1600x1000x24", studio, "--screenshot", shot], env)
    check(code == 0 and os.path.isfile(shot) and os.path.getsize(shot) > 10000,
          "installed snapid-studio --screenshot writes the window as PNG")
    loaded = re.search(r"3-D view: robot from (\S+)", err)
    urdf = loaded.group(1) if loaded else "(not logged)"
    check(os.path.realpath(urdf) == os.path.realpath(os.path.join(resources, "robots", "ur3", "ur3.urdf")),
          f"installed Studio loads the URDF of the scratch root ({urdf})")
    if code != 0 or not loaded:
        print(out[-2000:], err[-3000:])

    # In Japanese, the installed Studio reads the installed catalogues (not the built-in copies).
    code, out, err = run(["xvfb-run", "-a", "-s", "-screen 0 1600x1000x24", studio, "--language", "ja",
                          "--screenshot", os.path.join(scratch, "studio-ja.png")], env)
    installed_qm = os.path.realpath(os.path.join(share, "snapid", "translations", "snapid_studio_ja.qm"))
    loaded = re.search(r"(?:Language|言語) ja\S*: (.+)", err)  # logged in the language it installed
    files = [os.path.realpath(f.strip()) for f in loaded.group(1).split(",")] if loaded else []
    check(code == 0 and installed_qm in files,
          f"installed snapid-studio --language ja loads {installed_qm} ({loaded.group(1) if loaded else 'not logged'})")
    if code != 0 or not loaded:
        print(out[-2000:], err[-3000:])

    # The shipped desktop files validate.
    desktop = os.path.join(share, "applications", f"{APP_ID}.desktop")
    code, out, err = run(["desktop-file-validate", desktop])
    check(code == 0 and not out.strip(), f"desktop-file-validate passes ({out.strip() or 'clean'})")
    metainfo = os.path.join(share, "metainfo", f"{APP_ID}.metainfo.xml")
    code, out, err = run(["appstreamcli", "validate", "--no-net", metainfo])
    check(code == 0, "appstreamcli validate --no-net passes")
    if code != 0:
        print(out, err)
    with open(metainfo, encoding="utf-8") as f:
        text = f.read()
        check(f'<release version="{version}"' in text, f"the metainfo's release is {version}")
        check("<project_license>Apache-2.0</project_license>" in text, "the metainfo's project_license is Apache-2.0")
    with open(os.path.join(share, "doc", "snapid", "copyright"), encoding="utf-8") as f:
        check("License: Apache-2.0" in f.read(), "the copyright file licenses the package under Apache-2.0")
    with gzip.open(os.path.join(share, "doc", "snapid", "changelog.gz"), "rt", encoding="utf-8") as f:
        check(f.readline().startswith(f"snapid ({version}) "), f"the Debian changelog's first entry is {version}")

    # The man pages (installed gzipped, unpacked here) are current with the installed programs'
    # --help, render cleanly, and name every command and option the --help texts show.
    man_dir = os.path.join(scratch, "man1")
    os.makedirs(man_dir)
    for page in ("snapid.1", "snapid-studio.1"):
        with gzip.open(os.path.join(share, "man", "man1", page + ".gz"), "rb") as packed, \
                open(os.path.join(man_dir, page), "wb") as unpacked:
            shutil.copyfileobj(packed, unpacked)
    man_pages = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "installer", "man_pages.py")
    code, out, err = run([sys.executable, man_pages, snapid, studio, man_dir, "--check"], env)
    check(code == 0, "the installed man pages are what installer/man_pages.py makes of the programs' --help")
    if code != 0:
        print(out, err)
    for page, program in (("snapid.1", snapid), ("snapid-studio.1", studio)):
        path = os.path.join(man_dir, page)
        code, rendered, warnings = run(["groff", "-man", "-Tutf8", "-ww", "-z", path])
        check(code == 0 and not warnings.strip(), f"{page} renders without groff warnings {warnings.strip()!r}")
        with open(path, encoding="utf-8") as f:
            text = f.read().replace("\\-", "-")
        _, top_help, _ = run([program, "--help"], env)
        helps = {"": top_help}
        if program == snapid:
            for command in re.findall(r"^  ([a-z]+)  ", top_help, re.M):
                check(re.search(rf"^\.SS snapid {command}\b", text, re.M) is not None, f"{page} has a section for snapid {command}")
                helps[command] = run([program, command, "--help"], env)[1]
        for command, help_text in helps.items():
            for option in sorted(options_of(help_text)):
                check(option in text, f"{page} names {('snapid ' + command + ' ') if command else ''}{option}")

    if failures:
        print(f"\n{len(failures)} check(s) failed:\n  " + "\n  ".join(failures))
        return 1
    print("\nall checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
