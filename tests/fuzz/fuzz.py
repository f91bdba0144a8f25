#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Builds and runs SnapID's fuzz targets (docs/robustness.md).

  fuzz.py build --source DIR                 configure and build the `fuzz` preset (build/fuzz)
  fuzz.py run --source DIR [--seconds N] [--work W] T
                                             run target T: first every regression input once,
                                             then N seconds of fuzzing on the committed corpus
                                             (new inputs and findings in W, default build/fuzz)

A crash, a sanitizer report, a leak, a timeout (10 s) or more than 2 GB of memory fails the run;
libFuzzer writes the input to build/fuzz/findings/T/. Keep it as a regression input: copy it to
tests/fuzz/regressions/T/ (or json/ for a JSON reader), fix the code, and add the case to the
Qt Test suite of that reader.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

JSON_TARGETS = {"dataset_json", "model_json", "part_json", "cell_json", "project_files"}
DICTIONARIES = {**{t: "json.dict" for t in JSON_TARGETS}, "phase_csv": "csv.dict", "offset_csv": "csv.dict",
                "urscript": "urscript.dict", "urscript_interpreter": "urscript.dict", "dashboard": "dashboard.dict",
                "dashboard_server": "dashboard.dict", "urcap_stream": "urcap.dict"}


def build(source: Path) -> int:
    if not shutil.which("clang++"):
        print("fuzz: clang++ not found; installer/install-deps.sh installs clang and libFuzzer", file=sys.stderr)
        return 1
    for command in (["cmake", "--preset", "fuzz"], ["cmake", "--build", "--preset", "fuzz"]):
        print("fuzz:", " ".join(command), flush=True)
        if subprocess.call(command, cwd=source) != 0:
            return 1
    return 0


# Targets that also run another target's regression inputs (the same text, read by more code).
RELATED_REGRESSIONS = {"urscript_interpreter": "urscript", "dashboard_server": "dashboard"}


def regression_inputs(here: Path, target: str):
    folders = [here / "regressions" / target]
    if target in JSON_TARGETS:
        folders.append(here / "regressions" / "json")
    if target in RELATED_REGRESSIONS:
        folders.append(here / "regressions" / RELATED_REGRESSIONS[target])
    return sorted(f for folder in folders if folder.is_dir() for f in folder.iterdir() if f.is_file())


def run(source: Path, target: str, seconds: int, work: Path) -> int:
    here = source / "tests" / "fuzz"
    build_dir = source / "build" / "fuzz"
    work = work or build_dir
    exe = build_dir / "tests" / "fuzz" / f"fuzz_{target}"
    if not exe.exists():
        print(f"fuzz: {exe} is missing: run 'fuzz.py build' (the fuzz_build test) first", file=sys.stderr)
        return 1
    findings = work / "findings" / target
    findings.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1",
               ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0")
    limits = ["-timeout=10", "-rss_limit_mb=2048", "-malloc_limit_mb=1024", f"-artifact_prefix={findings}/"]

    inputs = regression_inputs(here, target)
    if inputs:
        result = subprocess.run([str(exe), *limits, *map(str, inputs)], env=env, capture_output=True, text=True)
        if result.returncode != 0:
            print(result.stderr[-20000:], file=sys.stderr)
            print(f"fuzz {target}: a regression input fails again", file=sys.stderr)
            return 1
        print(f"fuzz {target}: {len(inputs)} regression inputs pass")

    scratch = work / "corpus" / target  # new inputs go here, the committed corpus stays as it is
    scratch.mkdir(parents=True, exist_ok=True)
    command = [str(exe), *limits, f"-max_total_time={seconds}", "-print_final_stats=1", str(scratch),
               str(here / "corpus" / target)]
    if target in DICTIONARIES:
        command.insert(1, f"-dict={here / 'dict' / DICTIONARIES[target]}")
    result = subprocess.run(command, env=env, capture_output=True, text=True)
    log = result.stderr
    (findings / "last-run.log").write_text(log)
    executions = re.findall(r"stat::number_of_executed_units:\s*(\d+)", log)
    coverage = re.findall(r"cov: (\d+) ft: (\d+)", log)
    summary = (f"fuzz {target}: {seconds} s, {executions[-1] if executions else '?'} executions, "
               f"coverage {coverage[-1][0] if coverage else '?'} edges / {coverage[-1][1] if coverage else '?'} features, "
               f"corpus {sum(1 for _ in scratch.iterdir())} inputs")
    if result.returncode != 0:
        print(log[-20000:], file=sys.stderr)
        artifacts = [p.name for p in findings.iterdir() if p.name != "last-run.log"]
        print(f"{summary}: FAILED; input(s) in {findings}: {artifacts}; keep as a regression input "
              f"(tests/fuzz/regressions/{target}/)", file=sys.stderr)
        return 1
    print(summary)
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("command", choices=["build", "run"])
    parser.add_argument("target", nargs="?")
    parser.add_argument("--source", type=Path, default=Path(__file__).resolve().parents[2])
    parser.add_argument("--seconds", type=int, default=30)
    parser.add_argument("--work", type=Path, help="folder for the new corpus and findings (default build/fuzz)")
    args = parser.parse_intermixed_args()
    if args.command == "build":
        return build(args.source.resolve())
    if not args.target:
        parser.error("run needs a target")
    return run(args.source.resolve(), args.target, args.seconds, args.work)


if __name__ == "__main__":
    sys.exit(main())
