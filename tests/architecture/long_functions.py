#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Lists C++ functions longer than a limit (default 80 lines), by a rough brace count: comments,
strings and character literals are blanked, then every brace block whose statement has a ')' and
sits in a namespace, a class or at file level is a function (lambdas inside it count with it).
A tool for reviews, not a test: it prints FILE:LINE: NAME: N lines, longest first.
"""
import argparse
import os
import re
import sys

TOKENS = re.compile(r'//[^\n]*|/\*.*?\*/|R"(?P<d>[^(]*)\(.*?\)(?P=d)"|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'',
                    re.S)


def blank(text):
    """Comments and literals replaced by spaces, newlines kept (so line numbers stay)."""
    return TOKENS.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), text)


def functions(text):
    """(first line, last line, name) of each function definition in `text`."""
    code = blank(text)
    stack = []          # kinds of the open blocks: ns, class, fn, other
    statement = []      # the characters since the last ; { or }
    line = 1
    found = []
    for ch in code:
        if ch == "\n":
            line += 1
        if ch == "{":
            head = "".join(statement)
            outer = not stack or stack[-1][0] in ("ns", "class")
            if re.search(r"\bnamespace\b", head) or re.search(r'\bextern\s*$', head):
                kind = "ns"
            elif outer and ")" in head and not re.search(r"=\s*$", head):
                kind = "fn"
            elif re.search(r"\b(class|struct|union|enum)\b", head):
                kind = "class"
            else:
                kind = "other"
            name = ""
            if kind == "fn":
                m = re.search(r"([~\w:]+(?:operator\s*\S+)?)\s*\(", head)
                name = m.group(1) if m else "?"
            stack.append((kind, line, name))
            statement = []
        elif ch == "}":
            if stack:
                kind, start, name = stack.pop()
                if kind == "fn":
                    found.append((start, line, name))
            statement = []
        elif ch == ";":
            statement = []
        else:
            statement.append(ch)
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("paths", nargs="+", help="files or folders")
    parser.add_argument("--limit", type=int, default=80)
    args = parser.parse_args()
    long = []
    for path in args.paths:
        files = [path] if os.path.isfile(path) else [
            os.path.join(d, f) for d, _, fs in os.walk(path) for f in fs if f.endswith((".cpp", ".h"))]
        for file in sorted(files):
            with open(file, encoding="utf-8", errors="replace") as f:
                for start, end, name in functions(f.read()):
                    if end - start + 1 > args.limit:
                        long.append((end - start + 1, file, start, name))
    for length, file, start, name in sorted(long, key=lambda x: (-x[0], x[1])):
        print(f"{file}:{start}: {name}: {length} lines")
    print(f"{len(long)} function(s) over {args.limit} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
