#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Fresh draws of a synthetic labelled set: SnapID (defaults and --no-search), the scikit-learn
implementation, the random forest and the Bayes rule on each, and their means (method.md 14.4).

A measurement tool, not run by CI: decisions about the method are made on these replicas, never
on the documented draw (replica 0). Run with /usr/bin/python3 (Debian's python3-sklearn).

usage: ladder_replicas.py SNAPID WRITE_LABELLED_SETS FIRST LAST [--set ladder-5] [--dir DIR]
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def snapid_final(snapid, folder, t_span, *options):
    """The final decision's success rate of `snapid evaluate` (Table 4)."""
    out = run([snapid, "evaluate", f"{folder}/train", f"{folder}/valid", *t_span, *options])
    return float(re.search(r"Table 4.*?\n.*?\n\s*\S+.*?([0-9.]+) %", out, re.S).group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("snapid")
    parser.add_argument("writer")
    parser.add_argument("first", type=int)
    parser.add_argument("last", type=int)
    parser.add_argument("--set", default="ladder-5")
    parser.add_argument("--dir", default=None)
    args = parser.parse_args()
    root = args.dir or tempfile.mkdtemp(prefix="snapid-replicas-")
    columns = ("defaults", "--no-search", "scikit-learn", "forest", "Bayes rule")
    print("replica " + " ".join(f"{c:>12s}" for c in columns))
    sums = [0.0] * len(columns)
    for replica in range(args.first, args.last + 1):
        out = os.path.join(root, f"r{replica}")
        written = run([args.writer, out, str(replica)])
        bayes = float(re.search(rf"Bayes rule on {args.set}/valid: ([0-9.]+) %", written).group(1))
        folder = os.path.join(out, args.set)
        with open(os.path.join(folder, "settings.txt"), encoding="utf-8") as f:
            t_span = f.read().split()
        reference = run([sys.executable, os.path.join(HERE, "sklearn_reference.py"), f"{folder}/train",
                         f"{folder}/valid", *t_span])
        sk, forest = (float(v) for v in re.search(r"assembly only ([0-9.]+) %.* ([0-9.]+) %", reference).groups())
        row = (snapid_final(args.snapid, folder, t_span), snapid_final(args.snapid, folder, t_span, "--no-search"),
               sk, forest, bayes)
        sums = [s + v for s, v in zip(sums, row)]
        print(f"{replica:7d} " + " ".join(f"{v:11.1f}%" for v in row), flush=True)
    count = args.last - args.first + 1
    print("   mean " + " ".join(f"{s / count:11.2f}%" for s in sums))


if __name__ == "__main__":
    sys.exit(main())
