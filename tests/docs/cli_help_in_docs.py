#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""docs/cli.md shows every command's --help verbatim: check that it matches the binary.

Each section headed "## `snapid COMMAND`" must start with a fenced block equal to
`snapid COMMAND --help`; the section "## `snapid --help`, `--version`" with `snapid --help`.
Usage: cli_help_in_docs.py SNAPID DOC [--fix]   (--fix rewrites the blocks from the binary)
"""
import re
import subprocess
import sys


def help_text(snapid, command):
    args = [snapid] + (command.split() if command else []) + ["--help"]
    return subprocess.run(args, capture_output=True, text=True, check=True).stdout.rstrip("\n")


def main():
    snapid, doc = sys.argv[1], sys.argv[2]
    fix = "--fix" in sys.argv[3:]
    text = open(doc, encoding="utf-8").read()
    lines = text.split("\n")
    out, i, failures, checked = [], 0, [], 0
    while i < len(lines):
        line = lines[i]
        out.append(line)
        m = re.match(r"^## `snapid ([\w ]+?)`", line)
        top = line.startswith("## `snapid --help`")
        if not (m or top):
            i += 1
            continue
        command = None if top else m.group(1)
        # Copy up to the first fence, then replace the block.
        i += 1
        while i < len(lines) and not lines[i].startswith("```"):
            out.append(lines[i])
            i += 1
        if i == len(lines):
            failures.append(f"{doc}: section '{line}' has no fenced help block")
            break
        out.append(lines[i])
        start = i + 1
        end = start
        while end < len(lines) and not lines[end].startswith("```"):
            end += 1
        documented = "\n".join(lines[start:end])
        actual = help_text(snapid, command)
        checked += 1
        if documented != actual:
            failures.append(f"{doc}:{start + 1}: the help of 'snapid {command or ''}' differs from the binary's")
        out.extend(actual.split("\n"))
        out.append(lines[end])
        i = end + 1
    if fix:
        open(doc, "w", encoding="utf-8").write("\n".join(out))
        print(f"rewrote {checked} help blocks in {doc}")
        return 0
    for f in failures:
        print(f)
    print(f"{checked - len(failures)} passed, {len(failures)} failed")
    return 1 if failures or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
