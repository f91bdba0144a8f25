#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Regenerates the libsvm fixtures of tst_svm (see README.md). Deterministic: no random numbers,
# the points follow additive (Kronecker) sequences and a fixed curved boundary with label noise.
set -eu
cd "$(dirname "$0")"
LC_ALL=C awk 'function frac(v) { return v - int(v) }
BEGIN {
  for (i = 1; i <= 40; ++i) {
    x = sprintf("%.4f", 4 * frac(i * 0.7548776662) - 2) + 0
    y = sprintf("%.4f", 4 * frac(i * 0.5698402910) - 2) + 0
    inside = (x * x + 0.8 * y * y + 0.6 * sin(2 * x) < 1.5)
    if (i % 9 == 4) inside = !inside
    if (i == 1) inside = 0                     # first row -1: exercises the label order
    printf "%s 1:%.4f 2:%.4f\n", (inside ? "+1" : "-1"), x, y
  }
}' > svm_train.libsvm
LC_ALL=C awk 'function frac(v) { return v - int(v) }
BEGIN {
  for (i = 1; i <= 30; ++i) {
    x = 4.4 * frac(i * 0.6180339887) - 2.2
    y = 4.4 * frac(i * 0.4142135624) - 2.2
    inside = (x * x + 0.8 * y * y + 0.6 * sin(2 * x) < 1.5)
    printf "%s 1:%.4f 2:%.4f\n", (inside ? "+1" : "-1"), x, y
  }
}' > svm_test.libsvm
svm-train -s 0 -t 2 -c 1 -g 0.5 svm_train.libsvm svm_c1_g0.5.model
svm-predict svm_test.libsvm svm_c1_g0.5.model svm_c1_g0.5.predict
svm-train -s 0 -t 2 -c 10 -g 2 svm_train.libsvm svm_c10_g2.model
svm-predict svm_test.libsvm svm_c10_g2.model svm_c10_g2.predict
