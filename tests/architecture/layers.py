#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The layer map of docs/architecture.md, checked on the sources: which project folders a file may
include from, and where Qt may appear. Prints one line per violation (FILE:LINE: what) and fails.

--selftest writes a small tree that breaks each rule once and fails unless every break is found.
"""
import argparse
import os
import re
import sys
import tempfile

WIDGETS = ("common", "trialbrowser", "partviewer", "ftplot", "scorescatter", "treeeditor", "camera")
DEVICES = ("drivers", "emulators", "cellconfig")
CORE = ("method", "protocol", "cell", "project")

# folder -> project include prefixes it may use ("" = any), and whether Qt is allowed.
RULES = [
    ("core/method", ("method",), False),
    ("core/protocol", ("protocol",), False),
    ("core/cell", ("method", "protocol", "cell"), False),
    ("core/project", ("method", "project"), False),
    ("app/devices/drivers", CORE + ("drivers",), True),
    ("app/devices/emulators", CORE + ("emulators",), True),  # never the drivers
    ("app/devices/cellconfig", CORE + DEVICES, True),
    ("widgets", CORE + WIDGETS, True),
]
# core/protocol is the standard library only: an angle include there has no '/' and no '.h'.
STANDARD_ONLY = ("core/protocol",)

# The Studio's workflows see the window only through workflows/WorkflowContext.h (docs/architecture.md,
# "The Studio's workflows"): no file under WORKFLOWS includes the window's header.
WORKFLOWS = "app/studio/workflows"
WINDOW_HEADER = "MainWindow.h"
# Files allowed to include it anyway (none: every workflow is on the context).
WINDOW_ALLOWED = frozenset()

INCLUDE = re.compile(r'\s*#\s*include\s*([<"])([^>"]+)[>"]')

# core/protocol declares only snapid::protocol (and namespaces inside it, or anonymous ones), so a
# qualifier says the layer as the include path does: protocol::RtdePackage, cell::VirtualCell.
PROTOCOL_FOLDER = "core/protocol"
PROTOCOL_NAMESPACE = "snapid::protocol"
NAMESPACE = re.compile(r"^\s*(?:inline\s+)?namespace\s+([A-Za-z_][\w:]*)?\s*\{")


def rule_for(rel):
    for folder, allowed, qt in RULES:
        if rel == folder or rel.startswith(folder + "/"):
            return folder, allowed, qt
    return None


def check_source(root, rel, problems):
    rule = rule_for(rel)
    if rule is None:
        return
    folder, allowed, qt = rule
    known = CORE + DEVICES + WIDGETS
    with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            kind, name = m.groups()
            where = f"{rel}:{number}"
            if kind == "<":
                if not qt and re.match(r"Q[A-Za-z]*(/|$)", name):
                    problems.append(f"{where}: Qt header <{name}> in {folder} (no Qt below app/devices/)")
                elif folder in STANDARD_ONLY and ("/" in name or name.endswith(".h")):
                    problems.append(f"{where}: <{name}> in {folder}: the standard library only")
                continue
            top = name.split("/", 1)[0]
            if "/" in name and top in known and top not in allowed:
                problems.append(f"{where}: {folder} includes \"{name}\" ({top}/ is not below it)")


def check_workflow_source(root, rel, problems, window_allowed):
    if not rel.startswith(WORKFLOWS + "/") or rel in window_allowed:
        return
    with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if m and m.group(2).rsplit("/", 1)[-1] == WINDOW_HEADER:
                problems.append(f"{rel}:{number}: a workflow includes \"{m.group(2)}\" "
                                f"(workflows see the window through workflows/WorkflowContext.h)")
def check_protocol_namespace(root, rel, problems):
    """A file under core/protocol opens no namespace but snapid::protocol and those inside it."""
    if not rel.startswith(PROTOCOL_FOLDER + "/"):
        return
    outer = []  # the named namespaces open at each depth, to resolve a nested `namespace ft300 {`
    depth = 0
    with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            code = line.split("//", 1)[0]
            m = NAMESPACE.match(code)
            if m and m.group(1):
                name = m.group(1)
                full = name if name.startswith("snapid") or not outer else outer[-1][1] + "::" + name
                if full != PROTOCOL_NAMESPACE and not full.startswith(PROTOCOL_NAMESPACE + "::"):
                    problems.append(f"{rel}:{number}: namespace {full} in {PROTOCOL_FOLDER} "
                                    f"(only {PROTOCOL_NAMESPACE})")
                outer.append((depth, full))
            depth += code.count("{") - code.count("}")
            while outer and depth <= outer[-1][0]:
                outer.pop()


def check_cmake(root, rel, problems):
    if not rel.startswith("core/"):
        return
    with open(os.path.join(root, rel), encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            code = line.split("#", 1)[0]
            if re.search(r"\bQt6?\b|Qt6::", code):
                problems.append(f"{rel}:{number}: Qt in a core/ CMake file")


def check(root, window_allowed=WINDOW_ALLOWED):
    problems = []
    for top in ("core", "app/devices", "widgets", WORKFLOWS):
        for folder, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                rel = os.path.relpath(os.path.join(folder, name), root).replace(os.sep, "/")
                if name.endswith((".h", ".cpp")):
                    check_source(root, rel, problems)
                    check_workflow_source(root, rel, problems, window_allowed)
                    check_protocol_namespace(root, rel, problems)
                elif name == "CMakeLists.txt" or name.endswith(".cmake"):
                    check_cmake(root, rel, problems)
    return problems


def selftest():
    breaks = {
        "core/protocol/ur/A.h": '#include <QByteArray>\n',
        "core/protocol/ft300/B.h": '#include "cell/SnapFitContact.h"\n',
        "core/protocol/C.h": '#include <Eigen/Core>\n',
        "core/method/D.cpp": '#include "protocol/ur/RtdeProtocol.h"\n',
        "core/cell/E.cpp": '#include "drivers/ur3/Ur3Arm.h"\n',
        "app/devices/emulators/ur3/F.cpp": '#include "drivers/ur3/RtdeClient.h"\n',
        "app/devices/drivers/ft300/G.cpp": '#include "emulators/ft300/Ft300PtyEmulator.h"\n',
        "widgets/ftplot/H.cpp": '#include "cellconfig/CellConnection.h"\n',
        "core/cell/CMakeLists.txt": 'find_package(Qt6 REQUIRED COMPONENTS Core)\n',
        "app/studio/workflows/retrain/I.cpp": '#include "MainWindow.h"\n',
        "app/studio/workflows/J.h": '#include "../MainWindow.h"\n',
        "core/protocol/ur/I.h": 'namespace snapid::cell {\nstruct RtdePackage {};\n}\n',
        "core/protocol/ft300/J.h": 'namespace snapid {\nnamespace cell {\n}\n}\n',
    }
    fine = {
        "core/cell/Ok.cpp": '#include "protocol/SensorSample.h"\n#include <Eigen/Core>\n',
        "core/protocol/ft300/Ok.h": 'namespace snapid::protocol {\nnamespace ft300 {\n}\nnamespace {\n}\n}\n',
        "app/devices/drivers/ur3/Ok.cpp": '#include <QTcpSocket>\n#include "protocol/ur/RtdeProtocol.h"\n',
        "app/studio/workflows/run/Ok.cpp": '#include "workflows/WorkflowContext.h"\n#include "MainWindowContext.h"\n',
        "app/studio/workflows/legacy/Allowed.cpp": '#include "MainWindow.h"\n',
        "app/studio/MainWindowOk.cpp": '#include "MainWindow.h"\n',
    }
    with tempfile.TemporaryDirectory() as root:
        for rel, text in {**breaks, **fine}.items():
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w", encoding="utf-8") as f:
                f.write(text)
        problems = check(root, window_allowed={"app/studio/workflows/legacy/Allowed.cpp"})
    found = {p.split(":", 1)[0] for p in problems}
    missed = sorted(set(breaks) - found)
    wrong = sorted(found - set(breaks))
    for rel in missed:
        print(f"selftest: the break in {rel} was not found")
    for rel in wrong:
        print(f"selftest: {rel} was reported although it follows the map")
    return 1 if missed or wrong else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--source", help="the repository's root")
    parser.add_argument("--selftest", action="store_true")
    args = parser.parse_args()
    if args.selftest:
        return selftest()
    problems = check(args.source)
    for p in problems:
        print(p)
    print(f"{len(problems)} layer violation(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
