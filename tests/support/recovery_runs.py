#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Recovery from seeded random offsets with `snapid run` (a measurement, not run by CI).

usage: recovery_runs.py SNAPID MODEL [--count 30] [--range-x 2] [--range-theta 2] [--seed 2026]
       [-- other snapid run options]

Offset i is uniform in [-range-x, range-x] x [-range-theta, range-theta] (Python's
random.Random(seed), the same offsets on every Python 3) and runs with `--seed i+1` on the
virtual cell (default retries). Prints each run and then: seated N of COUNT, mean attempts.
"""
import argparse
import json
import random
import subprocess
import sys


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("snapid")
    parser.add_argument("model")
    parser.add_argument("--count", type=int, default=30)
    parser.add_argument("--range-x", type=float, default=2.0)
    parser.add_argument("--range-theta", type=float, default=2.0)
    parser.add_argument("--seed", type=int, default=2026)
    args, extra = parser.parse_known_args()
    extra = [a for a in extra if a != "--"]
    rng = random.Random(args.seed)
    seated, attempts, first = 0, [], 0
    for i in range(args.count):
        dx = rng.uniform(-args.range_x, args.range_x)
        dtheta = rng.uniform(-args.range_theta, args.range_theta)
        out = subprocess.run([args.snapid, "run", "--model", args.model, "--offset", f"{dx:.3f},{dtheta:.3f}",
                              "--seed", str(i + 1), "--json", *extra], check=True, capture_output=True, text=True)
        run = json.loads(out.stdout)
        seated += run["seated"]
        attempts.append(run["attempts"])
        first += run["seated"] and run["attempts"] == 1
        states = [d["state"] for d in run["decisions"]]
        planned = [d.get("planned_state", d["state"]) for d in run["decisions"]]
        print(f"{i + 1:2d}  dx {dx:+.3f} mm  dtheta_z {dtheta:+.3f} deg  {run['outcome']:<10} attempts {run['attempts']}"
              f"  decided {states}" + (f" planned {planned}" if planned != states else ""))
    print(f"seated {seated} of {args.count}; mean attempts {sum(attempts) / len(attempts):.2f}"
          f" ({first} seated at the first attempt)")


if __name__ == "__main__":
    sys.exit(main())
