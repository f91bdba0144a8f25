#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Fresh draws of a synthetic labelled set: SnapID (defaults and --no-search, or the variants
given), the scikit-learn implementation, the random forest and the Bayes rule on each, and their
means (method.md 14.4).

A measurement tool, not run by CI: decisions about the method are made on these replicas, never
on the documented draw (replica 0). Run with /usr/bin/python3 (Debian's python3-sklearn).
With --dir the drawn sets and the reference figures (which do not depend on SnapID) are kept in
DIR and reused by the next run; --variant NAME=OPTIONS (repeatable) replaces SnapID's two
columns by one per variant, each with its mean paired difference to the first column and that
difference's standard error over the draws.

usage: ladder_replicas.py SNAPID WRITE_LABELLED_SETS FIRST LAST [--set ladder-5] [--dir DIR]
                          [--variant NAME=OPTIONS ...] [--no-reference]
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def cached(path, produce):
    """The text stored at `path`, else `produce()` written there first (atomically)."""
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            return f.read()
    text = produce()
    with open(path + ".part", "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(path + ".part", path)
    return text


def snapid_final(snapid, folder, t_span, *options):
    """The final decision's success rate of `snapid evaluate` (Table 4)."""
    out = run([snapid, "evaluate", f"{folder}/train", f"{folder}/valid", *t_span, *options])
    return float(re.search(r"Table 4.*?\n.*?\n\s*\S+.*?([0-9.]+) %", out, re.S).group(1))


def variants_from(args):
    if not args.variant:
        return [("defaults", []), ("--no-search", ["--no-search"])]
    out = []
    for v in args.variant:
        name, _, options = v.partition("=")
        out.append((name, options.split()))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("snapid")
    parser.add_argument("writer")
    parser.add_argument("first", type=int)
    parser.add_argument("last", type=int)
    parser.add_argument("--set", default="ladder-5")
    parser.add_argument("--dir", default=None)
    parser.add_argument("--variant", action="append", default=[])
    parser.add_argument("--no-reference", action="store_true")
    args = parser.parse_args()
    root = args.dir or tempfile.mkdtemp(prefix="snapid-replicas-")
    variants = variants_from(args)
    columns = [name for name, _ in variants]
    if not args.no_reference:
        columns += ["scikit-learn", "forest"]
    columns.append("Bayes rule")
    print("replica " + " ".join(f"{c:>12s}" for c in columns))
    rows = []
    for replica in range(args.first, args.last + 1):
        out = os.path.join(root, f"r{replica}")
        os.makedirs(out, exist_ok=True)
        folder = os.path.join(out, args.set)
        written = cached(os.path.join(out, "written.txt"), lambda: run([args.writer, out, str(replica)]))
        bayes = float(re.search(rf"Bayes rule on {args.set}/valid: ([0-9.]+) %", written).group(1))
        with open(os.path.join(folder, "settings.txt"), encoding="utf-8") as f:
            t_span = f.read().split()
        row = [snapid_final(args.snapid, folder, t_span, *options) for _, options in variants]
        if not args.no_reference:
            reference = cached(os.path.join(folder, "reference.txt"), lambda: run(
                [sys.executable, os.path.join(HERE, "sklearn_reference.py"), f"{folder}/train", f"{folder}/valid",
                 *t_span]))
            row += [float(v) for v in re.search(r"assembly only ([0-9.]+) %.* ([0-9.]+) %", reference).groups()]
        row.append(bayes)
        rows.append(row)
        print(f"{replica:7d} " + " ".join(f"{v:11.1f}%" for v in row), flush=True)
    count = len(rows)
    print("   mean " + " ".join(f"{sum(r[i] for r in rows) / count:11.2f}%" for i in range(len(columns))))
    for i in range(1, len(variants)):
        d = [r[i] - r[0] for r in rows]
        mean = sum(d) / count
        se = math.sqrt(sum((x - mean) ** 2 for x in d) / (count - 1) / count) if count > 1 else float("nan")
        print(f"{columns[i]} - {columns[0]}: {mean:+.2f} points (standard error {se:.2f}; "
              f"higher on {sum(x > 0 for x in d)}, lower on {sum(x < 0 for x in d)} of {count})")


if __name__ == "__main__":
    sys.exit(main())
