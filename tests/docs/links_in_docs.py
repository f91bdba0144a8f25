#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Every relative link and image in README.md and docs/*.md points to a file that exists, and a
`#anchor` to a heading of that file.

Usage: links_in_docs.py REPO
Links are Markdown's [text](target) and ![alt](target) outside code; http(s)/mailto targets are
not fetched. Anchors are GitHub's heading slugs (lower case, punctuation dropped, spaces to '-').
"""
import os
import re
import sys

LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")


def slug(heading):
    text = re.sub(r"[`*_]", "", heading.strip().lower())
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors_of(path):
    anchors, seen, fenced = set(), {}, False
    for line in open(path, encoding="utf-8"):
        if line.startswith("```"):
            fenced = not fenced
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if m and not fenced:
            base = slug(m.group(1))
            n = seen.get(base, 0)
            seen[base] = n + 1
            anchors.add(base if n == 0 else f"{base}-{n}")
    return anchors


def links_of(path):
    """(line number, target) of every link outside fenced blocks and inline code."""
    fenced = False
    for number, line in enumerate(open(path, encoding="utf-8"), 1):
        if line.startswith("```"):
            fenced = not fenced
            continue
        if fenced:
            continue
        for m in LINK.finditer(re.sub(r"`[^`]*`", "", line)):
            yield number, m.group(1)


def main():
    repo = os.path.abspath(sys.argv[1])
    docs = ["README.md"] + sorted("docs/" + f for f in os.listdir(os.path.join(repo, "docs"))
                                  if f.endswith(".md"))
    failures, checked = [], 0
    for doc in docs:
        doc_path = os.path.join(repo, doc)
        for number, target in links_of(doc_path):
            if re.match(r"^[a-z]+:", target):
                continue
            checked += 1
            file_part, _, anchor = target.partition("#")
            path = os.path.normpath(os.path.join(os.path.dirname(doc_path), file_part)) if file_part \
                else doc_path
            if not os.path.exists(path):
                failures.append(f"{doc}:{number}: link to '{target}': {os.path.relpath(path, repo)} does not exist")
            elif anchor and path.endswith(".md") and anchor not in anchors_of(path):
                failures.append(f"{doc}:{number}: link to '{target}': {os.path.relpath(path, repo)} "
                                f"has no heading with the anchor #{anchor}")
    for f in failures:
        print(f)
    print(f"{checked - len(failures)} of {checked} relative links resolve, {len(failures)} broken")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
