#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Every `snapid` / `snapid-studio` command shown in README.md and docs/*.md runs.

Usage: commands_in_docs.py REPO SNAPID SNAPID_STUDIO [--tool NAME=PATH ...] [--only FILE] [-v]

The convention (also in docs/README.md, "Commands in the docs"):

- Runnable blocks are fenced ```sh, ```bash or ```console. In ```sh / ```bash every line is a
  command; in ```console only the lines starting with "$ " are (the rest is output). A line
  ending in "\\" continues on the next. Plain ``` blocks are text or output and are not run.
- A command runs when its program (after `VAR=value` assignments and an `xvfb-run [options]`
  prefix) is `snapid`, `snapid-studio` or a --tool NAME (`./NAME` too), or one of the file
  preparers in PREPARERS (`mkdir`, `echo ... > FILE` ...); other programs (cmake, sudo, g++ ...)
  are the reader's and are not run. `cd DIR` on its own changes the directory of
  the following commands of the same file. A command ending in "&" starts in the background
  (the test waits until it prints "ready") and is stopped at the end of its file; an emulator
  whose port (its default or the one its options name) is taken fails at once, naming the port.
- Trailing markers: `# needs hardware` (a real UR3 / FT300 / serial device): only checked for
  parsing, i.e. the subcommand and every option exist in its --help; `# long`: run with the quick
  variant in quick_variant() below; `# not run`: skipped. An HTML comment right before a block,
  `<!-- docs-test: needs hardware -->`, `<!-- docs-test: long -->` or
  `<!-- docs-test: not run (why) -->`, marks every command of the block.
- Each file runs in its own scratch folder laid out like the repository root (`resources/` links
  to the repository's, `docs/images/` is empty, --tool programs are linked in), its blocks in
  order, so a command may use what an earlier command of the same file wrote. `snapid` and
  `snapid-studio` on the PATH are the built binaries; studio commands without their own xvfb-run
  run under one, with their settings (XDG_CONFIG_HOME) in the scratch folder.
- A code block just after a paragraph naming `docs/examples/FILE` must be that file verbatim. A failure names FILE:LINE, the command and its stderr.
"""
import os
import re
import shlex
import signal
import socket
import subprocess
import sys
import tempfile
import time

COMMAND_TIMEOUT_S = 120
MARKERS = ("needs hardware", "long", "not run")
RUNNABLE = ("sh", "bash", "console")
# Programs that only make files for the commands after them (a project.json, a folder).
PREPARERS = ("echo", "printf", "mkdir", "cp")


def quick_variant(text):
    """The quick form of a command marked `# long` (the whole test stays under about a minute)."""
    if re.search(r"\bsnapid demo\b", text):
        return re.sub(r"\bsnapid demo\b", "snapid demo --quick", text, count=1)
    if re.search(r"\bsnapid collect\b.*--count \d+", text):
        return re.sub(r"--count \d+", "--count 1", text, count=1)
    raise ValueError("no quick variant is known for this long command (add one to quick_variant)")


class Command:
    def __init__(self, doc, line, text, marker):
        self.doc, self.line, self.text, self.marker = doc, line, text, marker

    def where(self):
        return f"{self.doc}:{self.line}"


def block_marker(previous_lines):
    """The docs-test marker of an HTML comment just before a block (blank lines allowed)."""
    for line in reversed(previous_lines[-3:]):
        m = re.match(r"^\s*<!--\s*docs-test:\s*(.*?)\s*-->\s*$", line)
        if m:
            for marker in MARKERS:
                if m.group(1).startswith(marker):
                    return marker
            raise ValueError(f"unknown docs-test marker '{m.group(1)}'")
        if line.strip():
            return None
    return None


def split_marker(text):
    """A command without its trailing comment, and the marker that comment holds (`cmd   # long`)."""
    m = re.search(r"\s+#([^'\"]*)$", text)
    if not m:
        return text, None
    marker = re.match(r"^\s*(needs hardware|long|not run)\b", m.group(1))
    return text[:m.start()].rstrip(), marker.group(1) if marker else None


def commands_of(doc_path, doc_name):
    lines = open(doc_path, encoding="utf-8").read().split("\n")
    commands, i = [], 0
    while i < len(lines):
        m = re.match(r"^```(\w*)\s*$", lines[i])
        if not m:
            i += 1
            continue
        lang, start = m.group(1), i
        i += 1
        body = []
        while i < len(lines) and not lines[i].startswith("```"):
            body.append((i + 1, lines[i]))
            i += 1
        i += 1
        if lang not in RUNNABLE:
            continue
        try:
            marker_of_block = block_marker(lines[:start])
        except ValueError as e:
            raise SystemExit(f"{doc_name}:{start}: {e}")
        pending, pending_line = None, 0
        for number, text in body:
            if pending is None:
                if lang == "console":
                    if not text.startswith("$ "):
                        continue
                    text = text[2:]
                if not text.strip() or text.lstrip().startswith("#"):
                    continue
                pending, pending_line = "", number
            if text.endswith("\\"):
                pending += text[:-1] + " "
                continue
            command, marker = split_marker(pending + text)
            commands.append(Command(doc_name, pending_line, command.strip(), marker or marker_of_block))
            pending = None
    return commands


def program_words(text):
    """The command's words from its program on: without VAR=value and an xvfb-run prefix."""
    words = shlex.split(text, comments=True)
    while words and re.match(r"^[A-Za-z_]\w*=", words[0]):
        words = words[1:]
    wrapped = bool(words) and words[0] == "xvfb-run"
    if wrapped:
        words = words[1:]
        while words and words[0].startswith("-"):
            takes_value = words[0] in ("-s", "-n", "-e", "-f", "-p", "--server-args", "--server-num")
            words = words[2:] if takes_value else words[1:]
    return words, wrapped


def help_of(program, subcommand):
    result = subprocess.run([program, *subcommand, "--help"], capture_output=True, text=True,
                            timeout=30, env=dict(os.environ, QT_QPA_PLATFORM="offscreen"))
    return result.returncode, result.stdout + result.stderr


def check_parses(command, words, programs):
    """A `# needs hardware` command: its subcommand and every option exist in the --help."""
    program = programs[os.path.basename(words[0])]
    subcommand = []
    for word in words[1:3]:
        if word.startswith("-") or "/" in word or "." in word:
            break
        code, _ = help_of(program, subcommand + [word])
        if code != 0:
            break
        subcommand.append(word)
    if not subcommand and len(words) > 1 and not words[1].startswith("-"):
        code, text = help_of(program, [words[1]])
        return f"'{words[0]} {words[1]} --help' exits {code}: {text.strip()[-300:]}"
    code, text = help_of(program, subcommand)
    if code != 0:
        return f"'{' '.join(words[:1] + subcommand)} --help' exits {code}: {text.strip()}"
    known = set(re.findall(r"(?<![\w-])(--?[A-Za-z][\w-]*)", text))
    unknown = [w.split("=")[0] for w in words[1:]
               if w.startswith("-") and w.split("=")[0] not in known]
    if unknown:
        return f"'{' '.join(words[:1] + subcommand)}' has no option {', '.join(unknown)}"
    return None


# The TCP ports a background emulator listens on unless its options say otherwise (`snapid
# emulate ur3 --help`, `snapid emulate ft300 --help`); option 0 means any free port.
EMULATOR_PORTS = {"ur3": {"rtde": 30004, "secondary": 30002, "dashboard": 29999, "urcap": 63351},
                  "ft300": {"tcp": None}}


def emulator_ports(words):
    """(option, port) pairs the background command `words` will listen on."""
    if len(words) < 3 or os.path.basename(words[0]) != "snapid" or words[1] != "emulate":
        return []
    ports = dict(EMULATOR_PORTS.get(words[2], {}))
    for i, word in enumerate(words[3:-1], start=3):
        name = word[2:] if word.startswith("--") else None
        if name in ports and words[i + 1].isdigit():
            ports[name] = int(words[i + 1])
    return [(name, port) for name, port in ports.items() if port]


def taken_ports(words):
    """The ports of `words` another program on this machine already listens on (loopback)."""
    taken = []
    for name, port in emulator_ports(words):
        with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
            probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            try:
                probe.bind(("127.0.0.1", port))
            except OSError:
                taken.append(f"{port} (--{name})")
    return taken


def wait_until_ready(process, log_path, timeout_s=20):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if process.poll() is not None:
            return False
        with open(log_path, encoding="utf-8", errors="replace") as log:
            if "ready" in log.read():
                return True
        time.sleep(0.1)
    return False


def stop(process):
    if process.poll() is None:
        os.killpg(process.pid, signal.SIGTERM)
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()


def scratch_folder(repo, tools):
    folder = tempfile.mkdtemp(prefix="snapid-docs-")
    os.symlink(os.path.join(repo, "resources"), os.path.join(folder, "resources"))
    os.makedirs(os.path.join(folder, "docs", "images"))
    for name, path in tools.items():
        os.symlink(path, os.path.join(folder, name))
    return folder


def example_copies_differ(repo, doc_name):
    """A code block right after a paragraph naming `docs/examples/FILE` must be that file, verbatim
    (the worked example shows the program the test builds)."""
    lines = open(os.path.join(repo, doc_name), encoding="utf-8").read().split("\n")
    failures = []
    for i, line in enumerate(lines):
        if not re.match(r"^```\w+\s*$", line) or i < 2:
            continue
        named = re.findall(r"`(docs/examples/[\w.-]+)`", "\n".join(lines[max(0, i - 4):i]))
        if not named:
            continue
        end = next((j for j in range(i + 1, len(lines)) if lines[j].startswith("```")), len(lines))
        shown = "\n".join(lines[i + 1:end]) + "\n"
        path = os.path.join(repo, named[-1])
        if not os.path.exists(path) or open(path, encoding="utf-8").read() != shown:
            failures.append(f"{doc_name}:{i + 2}: the block is not {named[-1]} verbatim")
    return failures


def run_doc(repo, doc_name, programs, tools, bin_dir, verbose):
    failures, ran = example_copies_differ(repo, doc_name), 0
    folder = scratch_folder(repo, tools)
    cwd = folder
    env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ.get("PATH", ""), LC_ALL="C.UTF-8")
    env.pop("DISPLAY", None)
    # The Studio's settings (last project, layout) go to the scratch folder, not the user's.
    env["XDG_CONFIG_HOME"] = os.path.join(folder, ".config")
    background = []
    try:
        for command in commands_of(os.path.join(repo, doc_name), doc_name):
            text = command.text
            if re.match(r"^cd\s+\S+$", text):
                cwd = os.path.normpath(os.path.join(cwd, os.path.expanduser(text.split()[1])))
                continue
            try:
                words, wrapped = program_words(text.rstrip("&").strip())
            except ValueError as e:
                failures.append(f"{command.where()}: cannot parse '{text}': {e}")
                continue
            name = os.path.basename(words[0]) if words else ""
            if (name not in programs and name not in PREPARERS) or command.marker == "not run":
                if verbose:
                    print(f"{command.where()}: not run: {text}")
                continue
            if command.marker == "needs hardware" and name in programs:
                problem = check_parses(command, words, programs)
                if problem:
                    failures.append(f"{command.where()}: {text}\n  {problem}")
                elif verbose:
                    print(f"{command.where()}: parses (needs hardware): {text}")
                ran += 1
                continue
            if command.marker == "long":
                try:
                    text = quick_variant(text)
                except ValueError as e:
                    failures.append(f"{command.where()}: {text}\n  {e}")
                    continue
            if name == "snapid-studio" and not wrapped:
                text = 'xvfb-run -a -s "-screen 0 1600x1000x24" ' + text
            ran += 1
            if verbose:
                print(f"{command.where()}: {text}", flush=True)
            if text.endswith("&"):
                # The docs show the emulators on their default ports (what a user types); when
                # something else holds one, say which instead of failing obscurely later.
                taken = taken_ports(shlex.split(text.rstrip("&")))
                if taken:
                    failures.append(f"{command.where()}: {text}\n  port {', '.join(taken)} is taken by another "
                                    "program on this machine; stop it (or run this page when it is free)")
                    continue
                log_path = os.path.join(folder, f".background-{command.line}.log")
                log = open(log_path, "w")
                process = subprocess.Popen(["bash", "-c", "exec " + text.rstrip("&").strip()], cwd=cwd,
                                           env=env, stdout=log, stderr=subprocess.STDOUT,
                                           start_new_session=True)
                background.append(process)
                if not wait_until_ready(process, log_path):
                    failures.append(f"{command.where()}: {text}\n  did not print 'ready': "
                                    + open(log_path, encoding="utf-8", errors="replace").read()[-2000:])
                continue
            process = subprocess.Popen(["bash", "-o", "pipefail", "-c", text], cwd=cwd, env=env,
                                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                       start_new_session=True)
            try:
                _, stderr = process.communicate(timeout=COMMAND_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                stop(process)
                failures.append(f"{command.where()}: {text}\n  did not finish in {COMMAND_TIMEOUT_S} s")
                continue
            if process.returncode != 0:
                failures.append(f"{command.where()}: {text}\n  exit {process.returncode}; stderr:\n"
                                + "\n".join("    " + l for l in stderr.strip().split("\n")[-15:]))
    finally:
        for process in background:
            stop(process)
        subprocess.run(["rm", "-rf", folder])
    return ran, failures


def main():
    args = sys.argv[1:]
    verbose = "-v" in args
    args = [a for a in args if a != "-v"]
    only = None
    if "--only" in args:
        i = args.index("--only")
        only = args[i + 1]
        del args[i:i + 2]
    tools = {}
    while "--tool" in args:
        i = args.index("--tool")
        name, path = args[i + 1].split("=", 1)
        tools[name] = os.path.abspath(path)
        del args[i:i + 2]
    repo, snapid, studio = (os.path.abspath(a) for a in args[:3])
    programs = {"snapid": snapid, "snapid-studio": studio, **tools}

    bin_dir = tempfile.mkdtemp(prefix="snapid-docs-bin-")
    for name, path in programs.items():
        os.symlink(path, os.path.join(bin_dir, name))
    docs = ["README.md"] + sorted("docs/" + f for f in os.listdir(os.path.join(repo, "docs"))
                                  if f.endswith(".md"))
    total, failures = 0, []
    try:
        for doc in docs:
            if only and doc != only:
                continue
            ran, failed = run_doc(repo, doc, programs, tools, bin_dir, verbose)
            total += ran
            failures += failed
    finally:
        subprocess.run(["rm", "-rf", bin_dir])
    for f in failures:
        print(f)
    print(f"{total - len(failures)} of {total} commands in the docs ran, {len(failures)} failed")
    return 1 if failures or total == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
