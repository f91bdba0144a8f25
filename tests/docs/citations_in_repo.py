#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""What the repository cites is in the repository.

Usage: citations_in_repo.py REPO

Fails when a file of the repository (tracked or new, outside build/):
  (a) points at the team's unpublished notes beside the checkout, by path or by their file
      names (a user who clones the repository has nothing there), or
  (b) cites `protocols.md §N.M` for a section that docs/protocols.md does not have as a heading,
      or cites it other than as `docs/protocols.md` (so a reader of a source file knows where it
      is); docs/protocols.md's own `§N.M` cross-references must name its headings too.
Each failure is printed as FILE:LINE with what is wrong.
"""
import os
import re
import subprocess
import sys

# Built from parts, so that this file does not match itself.
FORBIDDEN = ["../" + "shared"] + ["shared/" + d for d in ("reference", "spec", "design", "paper")]
# The unpublished notes by file name alone (a citation without its path).
FORBIDDEN += [name + ".md" for name in ("physics-and-" + "method", "dataset-" + "format")]
PROTOCOLS = "docs/protocols.md"
NUMBER = r"\d+(?:\.\d+)*"
# "docs/protocols.md §1.1-1.3", "§6.3/6.4/6.9", "§2.2/§4", "§6.3, §6.4", "§1.9, §3"; the citation may
# continue on the next comment line ("(protocols.md" / "/// §2.2)").
CITATION = re.compile(
    r"protocols\.md[ \t]*(?:\n[ \t]*(?://+|#|\*|<!--)?[ \t]*)?"
    r"(?P<refs>§[ \t]*" + NUMBER + r"(?:[ \t]*(?:[-–/]|,[ \t]*§|/[ \t]*§|and[ \t]+§)[ \t]*§?[ \t]*"
    + NUMBER + r")*)")
SECTION_REF = re.compile(r"§[ \t]*(" + NUMBER + r")(?:[ \t]*[-–][ \t]*(" + NUMBER + r"))?")
HEADING = re.compile(r"^#{2,6}[ \t]+(" + NUMBER + r")\.?[ \t]")


def repository_files(repo):
    """Tracked and new (not ignored) files; every file when REPO is not a git checkout."""
    try:
        out = subprocess.run(["git", "-C", repo, "ls-files", "-z", "--cached", "--others",
                              "--exclude-standard"], check=True, capture_output=True).stdout
        files = [f for f in out.decode("utf-8", "replace").split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        files = []
        for root, dirs, names in os.walk(repo):
            dirs[:] = [d for d in dirs if d not in (".git", "build")]
            files += [os.path.relpath(os.path.join(root, n), repo) for n in names]
    return sorted(f for f in set(files) if not f.startswith("build/")
                  and os.path.isfile(os.path.join(repo, f)))


def text_of(path):
    with open(path, "rb") as f:
        data = f.read()
    return None if b"\0" in data else data.decode("utf-8", "replace")


def sections_of(text):
    sections, fenced = set(), False
    for line in text.splitlines():
        if line.startswith("```"):
            fenced = not fenced
        m = HEADING.match(line)
        if m and not fenced:
            sections.add(m.group(1))
    return sections


def cited_sections(refs):
    """Every section a citation names; a range "6.1-6.4" names 6.1, 6.2, 6.3 and 6.4."""
    cited = []
    for first, last in re.findall(r"(" + NUMBER + r")(?:[ \t]*[-–][ \t]*(" + NUMBER + r"))?", refs):
        cited.append(first)
        if last:
            a, b = first.split("."), last.split(".")
            if len(a) == len(b) == 2 and a[0] == b[0] and int(a[1]) < int(b[1]):
                cited += [f"{a[0]}.{n}" for n in range(int(a[1]) + 1, int(b[1]))]
            cited.append(last)
    return cited


def line_of(text, offset):
    return text.count("\n", 0, offset) + 1


def check_file(name, text, sections, failures):
    for word in FORBIDDEN:
        for m in re.finditer(re.escape(word), text):
            failures.append(f"{name}:{line_of(text, m.start())}: points at '{word}', outside the "
                            "repository: cite the public source, or the repository's own docs")
    for m in CITATION.finditer(text):
        line = line_of(text, m.start())
        if not text.endswith("docs/", 0, m.start()):
            failures.append(f"{name}:{line}: cites 'protocols.md {m.group('refs')}': write "
                            f"'{PROTOCOLS} {m.group('refs')}'")
        for section in cited_sections(m.group("refs")):
            if sections is not None and section not in sections:
                failures.append(f"{name}:{line}: cites {PROTOCOLS} §{section}, which has no "
                                "such section heading")
    return len(list(CITATION.finditer(text)))


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    repo = os.path.abspath(sys.argv[1])
    protocols_path = os.path.join(repo, PROTOCOLS)
    sections = sections_of(text_of(protocols_path)) if os.path.exists(protocols_path) else None
    failures, citations, files = [], 0, 0
    for name in repository_files(repo):
        text = text_of(os.path.join(repo, name))
        if text is None:
            continue
        files += 1
        citations += check_file(name, text, sections, failures)
        if name == PROTOCOLS:
            for m in SECTION_REF.finditer(text):
                for section in cited_sections(m.group(0)):
                    if section not in sections:
                        failures.append(f"{name}:{line_of(text, m.start())}: refers to §{section}, "
                                        "which has no section heading")
    if sections is None and citations:
        failures.append(f"{PROTOCOLS} does not exist, and {citations} citations of it point nowhere")
    for f in failures:
        print(f)
    print(f"{files} files, {citations} citations of {PROTOCOLS}"
          + (f" ({len(sections)} numbered sections)" if sections is not None else "")
          + f", {len(failures)} problems")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
