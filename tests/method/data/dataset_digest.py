#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Independent reference for snapid::datasetDigest (canonical form version 1).

Usage: dataset_digest.py DATASET_FOLDER  -> prints the SHA-256 hex digest.
Python's float() rounds correctly, as std::from_chars does, so the doubles are the same.
"""
import hashlib, json, struct, sys

PHASES = ["assembly", "probe_px", "probe_nx"]

def text(s):
    b = s.encode("utf-8")
    return struct.pack("<Q", len(b)) + b

def f64(x):
    return struct.pack("<d", 0.0 if x == 0.0 else x)  # -0 is written as +0

def read_csv(path):
    rows, header = [], False
    with open(path, encoding="utf-8-sig", newline="") as f:
        for line in f.read().splitlines():
            line = line.strip(" \t")
            if not line or line.startswith("#"):
                continue
            if not header:
                header = True
                continue
            rows.append([float(v.strip(" \t")) for v in line.split(",")])
    return rows

def digest(folder):
    doc = json.load(open(f"{folder}/dataset.json", encoding="utf-8"))
    out = bytearray(b"snapid-dataset-digest-1")
    out += struct.pack("<Q", len(doc["trials"]))
    for trial in doc["trials"]:
        out += text(trial["id"])
        offset = trial.get("offset")
        out += struct.pack("<B", offset is not None)
        if offset is not None:
            out += f64(float(offset["dx_mm"])) + f64(float(offset["dtheta_z_deg"]))
        out += struct.pack("<B", "state" in trial)
        if "state" in trial:
            out += struct.pack("<Q", trial["state"])
        out += struct.pack("<B", "outcome" in trial)
        if "outcome" in trial:
            out += text(trial["outcome"])
        phases = [p for p in PHASES if p in trial["phases"]]
        out += struct.pack("<Q", len(phases))
        for p in phases:
            rows = read_csv(f"{folder}/{trial['phases'][p]}")
            out += text(p) + struct.pack("<Q", len(rows))
            for row in rows:
                for v in row:
                    out += f64(v)
    return hashlib.sha256(bytes(out)).hexdigest()

if __name__ == "__main__":
    print(digest(sys.argv[1]))
