#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The shipped .ts files are complete: lupdate finds no string that is not in them, and every
entry is translated with the source's placeholders, accelerator and HTML tags.

Usage: check_translations.py --lupdate LUPDATE TS_FILE SOURCE_DIR [TS_FILE SOURCE_DIR ...]

For each pair, lupdate runs on SOURCE_DIR into a temporary copy of TS_FILE with the options the
shipped files are made with (translations/CMakeLists.txt), so the shipped file is never touched.
It fails, naming the file, the context and the source text, when
  - a message is new (in the sources, not in the shipped .ts: run lupdate and translate it),
  - a message is no longer in the sources (the shipped .ts is stale: run lupdate),
  - an entry is unfinished, vanished or empty (any numerus form too),
  - %1..%99 / %n, the '&' accelerator or the HTML tags differ between source and translation,
  - lupdate warns (e.g. "lacks Q_OBJECT macro": such a class's tr() looks up another context at
    run time, so its strings would show untranslated).
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

LUPDATE_OPTIONS = ["-locations", "none", "-no-obsolete", "-silent"]
PLACEHOLDER = re.compile(r"%(?:L?[1-9][0-9]?|n)")
TAG = re.compile(r"</?([A-Za-z][A-Za-z0-9]*)")


def messages(path):
    """{(context, source, comment): (numerus, [translation texts], type)} of one .ts file."""
    result = {}
    for context in ET.parse(path).getroot().iter("context"):
        name = context.findtext("name")
        for message in context.iter("message"):
            key = (name, message.findtext("source") or "", message.findtext("comment") or "")
            translation = message.find("translation")
            forms = [f.text or "" for f in translation.iter("numerusform")] if translation is not None else []
            if not forms and translation is not None:
                forms = [translation.text or ""]
            kind = translation.get("type", "") if translation is not None else "missing"
            result[key] = (message.get("numerus") == "yes", forms, kind)
    return result


def accelerator(text):
    """The accelerator letter's presence: one '&' that is not '&&'."""
    return bool(re.search(r"&(?!&)[^&\s]", text.replace("&&", "")))


def problems_of_entry(source, numerus, forms, kind):
    found = []
    if kind in ("unfinished", "vanished", "obsolete", "missing"):
        found.append(f"entry is {kind}")
    if not forms or any(not f.strip() for f in forms):
        found.append("translation is empty")
    for form in forms:
        if not form.strip():
            continue
        want, got = sorted(set(PLACEHOLDER.findall(source))), sorted(set(PLACEHOLDER.findall(form)))
        if want != got:
            found.append(f"placeholders {want} in the source, {got} in {form!r}")
        if accelerator(source) != accelerator(form):
            found.append(f"accelerator ('&') differs: {form!r}")
        if sorted(TAG.findall(source)) != sorted(TAG.findall(form)):
            found.append(f"HTML tags differ: {form!r}")
    return found


def check(lupdate, ts_file, source_dir, scratch):
    problems = []
    copy = os.path.join(scratch, os.path.basename(ts_file))
    shutil.copyfile(ts_file, copy)
    run = subprocess.run([lupdate, *LUPDATE_OPTIONS, source_dir, "-ts", copy], capture_output=True, text=True)
    if run.returncode != 0:
        return [f"{ts_file}: lupdate failed (exit {run.returncode}): {run.stderr.strip()}"]
    for line in run.stderr.splitlines():
        if line.strip():
            problems.append(f"{ts_file}: lupdate: {line.strip()}")
    shipped, current = messages(ts_file), messages(copy)
    for key in current.keys() - shipped.keys():
        problems.append(f"{ts_file}: {key[0]}: {key[1]!r}: not in the shipped file (run lupdate, then translate it)")
    for key in shipped.keys() - current.keys():
        problems.append(f"{ts_file}: {key[0]}: {key[1]!r}: no longer in {source_dir} (run lupdate)")
    for key, (numerus, forms, kind) in sorted(current.items()):
        if key not in shipped:
            continue
        for what in problems_of_entry(key[1], numerus, forms, kind):
            problems.append(f"{ts_file}: {key[0]}: {key[1]!r}: {what}")
    language = ET.parse(ts_file).getroot().get("language")
    if not language:
        problems.append(f"{ts_file}: the <TS> element has no language attribute")
    print(f"{ts_file}: {len(current)} messages, language {language}, {len(problems)} problem(s)")
    return problems


def main(argv):
    if len(argv) < 4 or argv[0] != "--lupdate" or len(argv[2:]) % 2:
        sys.exit(__doc__)
    lupdate, pairs = argv[1], argv[2:]
    problems, checked = [], 0
    with tempfile.TemporaryDirectory() as scratch:
        for ts_file, source_dir in zip(pairs[0::2], pairs[1::2]):
            checked += 1
            if not os.path.isfile(ts_file):
                problems.append(f"{ts_file}: missing (create it with lupdate over {source_dir})")
                continue
            problems += check(lupdate, ts_file, source_dir, scratch)
    for p in problems:
        print(p)
    print(f"{checked - len({p.split(':')[0] for p in problems})} passed, "
          f"{len({p.split(':')[0] for p in problems})} failed")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
