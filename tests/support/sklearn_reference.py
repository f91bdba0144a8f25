#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""A straightforward scikit-learn implementation of SnapID's identification, for comparison.

A measurement tool (docs/method.md, "Held-out measurements"), not run by CI. It reads SnapID
dataset folders (docs/formats.md) and implements the paper's algorithm as simply as scikit-learn
allows, with SnapID's default settings:

- each phase's profiles resampled linearly onto [0, t_span] at the rate (the first value held
  before the first sample);
- Algorithm 1 per phase: at a node of states S, every component j (Fx..Tz) and every bipartition
  C of S is scored by stratified k-fold: PCA with p scores on the node's training curves of j
  (fPCA of discretised curves), standardised, an RBF SVC (C, gamma); Platt's sigmoid fitted on
  the held-out decision values; eq. (1) = 1/2 [mean P(C|x) over C + mean P(rest|x) over the rest].
  The best (j, C) splits the node; its classifier is refitted on all of the node's trials, and
  its leave-one-out eq. (1) is the node accuracy used online;
- online: the assembly path is uncertain when a visited node has |decision value| <= 0.2 or
  accuracy <= 0.85; then the probing tree chosen by the weakest-node-accuracy policy decides.

A random forest on the raw resampled assembly samples is the baseline.

usage: sklearn_reference.py TRAIN VALID [--t-span S] [--rate HZ] [--components P] [--folds K]
                              [--nodes] [--compare MODEL IDENTIFY_JSON]

--nodes prints each tree node by node (its states, component and positive side, its k-fold and
leave-one-out eq. (1), and on VALID the trials that reached it and the share it sent to the side
of their true state); --compare does the same for SnapID's assembly tree (MODEL, and its walks
in `snapid identify MODEL VALID --json` saved as IDENTIFY_JSON) and counts the trials both decide
alike, so the two implementations can be compared node by node on the same data.
"""
import argparse
import itertools
import json
import os
import sys

import numpy as np
from sklearn.decomposition import PCA
from sklearn.ensemble import RandomForestClassifier
from sklearn.linear_model import LogisticRegression
from sklearn.model_selection import StratifiedKFold
from sklearn.preprocessing import StandardScaler
from sklearn.svm import SVC

PHASES = ("assembly", "probe_px", "probe_nx")


def load(folder, names=None):
    """[(state, {phase: (t, samples n x 6)})] of the labelled trials; their ids into names."""
    with open(os.path.join(folder, "dataset.json"), encoding="utf-8") as f:
        doc = json.load(f)
    trials = []
    for trial in doc["trials"]:
        if "state" not in trial:
            continue
        phases = {}
        for phase, path in trial["phases"].items():
            data = np.loadtxt(os.path.join(folder, path), delimiter=",", comments="#", skiprows=1, ndmin=2)
            phases[phase] = (data[:, 0], data[:, 1:7])
        trials.append((trial["state"], phases))
        if names is not None:
            names.append(trial["id"])
    return trials


def resample(profile, t_span, rate):
    t, w = profile
    grid = np.arange(int(round(t_span * rate)) + 1) / rate
    if t[-1] < grid[-1] - 1e-9:
        raise ValueError(f"profile of {t[-1]} s is shorter than t_span {t_span} s")
    return np.stack([np.interp(grid, t, w[:, c]) for c in range(6)])  # 6 x n


def probe_t_span(trials, rate):
    shortest = min(p[phase][0][-1] for _, p in trials for phase in ("probe_px", "probe_nx"))
    margin = np.floor((shortest - 1.0 / rate) * rate + 1e-9) / rate
    return margin if margin > 0 else np.floor(shortest * rate + 1e-9) / rate


def platt_eq1(decisions, labels):
    """eq. (1) of held-out decision values through a Platt sigmoid fitted on them."""
    y = (labels > 0).astype(int)
    sigmoid = LogisticRegression(C=1e6).fit(decisions.reshape(-1, 1), y)
    p = sigmoid.predict_proba(decisions.reshape(-1, 1))[:, 1]
    if sigmoid.coef_[0, 0] <= 0:  # a decreasing sigmoid is no information (SnapID: the prior)
        p = np.full_like(p, (y.sum() + 1.0) / (len(y) + 2.0))
    return 0.5 * (p[y == 1].mean() + (1 - p[y == 0]).mean())


class Node:
    def __init__(self, states):
        self.states = states
        self.component = None


class Tree:
    def __init__(self, args):
        self.args = args

    def classifier(self):
        return SVC(C=self.args.C, gamma=self.args.gamma, kernel="rbf")

    def features(self, curves, train, test):
        pca = PCA(n_components=self.args.components).fit(curves[train])
        scaler = StandardScaler().fit(pca.transform(curves[train]))
        return scaler.transform(pca.transform(curves[train])), scaler.transform(pca.transform(curves[test])), (pca, scaler)

    def held_out_decisions(self, curves, labels, splits):
        decisions = np.zeros(len(labels))
        for train, test, xtr, xte in splits:
            if len(set(labels[train])) < 2:
                decisions[test] = labels[train][0]
            else:
                decisions[test] = self.classifier().fit(xtr, labels[train]).decision_function(xte)
        return decisions

    def fit(self, X, states):
        """X: trials x 6 x n; states: trials."""
        self.X, self.y = X, np.asarray(states)
        self.root = self.grow(sorted(set(states)))
        return self

    def grow(self, states):
        node = Node(states)
        if len(states) == 1:
            return node
        rows = np.flatnonzero(np.isin(self.y, states))
        k = min(self.args.folds, len(rows))
        folds = list(StratifiedKFold(n_splits=k, shuffle=True, random_state=self.args.seed).split(rows, self.y[rows]))
        best = None
        for j in range(6):
            curves = self.X[rows, j, :]
            splits = [(tr, te, *self.features(curves, tr, te)[:2]) for tr, te in folds]
            for size in range(1, len(states)):
                for c in itertools.combinations(states[:-1], size):
                    labels = np.where(np.isin(self.y[rows], c), 1, -1)
                    eq1 = platt_eq1(self.held_out_decisions(curves, labels, splits), labels)
                    if best is None or eq1 > best[0]:
                        best = (eq1, j, list(c))
        node.selection, node.component, positive = best
        curves = self.X[rows, node.component, :]
        labels = np.where(np.isin(self.y[rows], positive), 1, -1)
        all_rows = np.arange(len(rows))
        xtr, _, node.transform = self.features(curves, all_rows, all_rows[:1])
        node.svm = self.classifier().fit(xtr, labels)
        loo = [(np.delete(all_rows, i), np.array([i])) for i in all_rows]
        node.accuracy = platt_eq1(self.held_out_decisions(
            curves, labels, [(tr, te, *self.features(curves, tr, te)[:2]) for tr, te in loo]), labels)
        node.positive = self.grow(positive)
        node.negative = self.grow([s for s in states if s not in positive])
        node.positive.parent_states = node.negative.parent_states = states
        return node

    def walk(self, x, routes=None):
        """(leaf state, [(|decision|, accuracy) of each visited node]); routes: the sides taken."""
        node, visits = self.root, []
        while len(node.states) > 1:
            pca, scaler = node.transform
            score = node.svm.decision_function(scaler.transform(pca.transform(x[node.component][None, :])))[0]
            visits.append((abs(score), node.accuracy))
            node = node.positive if score > 0 else node.negative
            if routes is not None:
                routes.append((node.parent_states, node.states))
        return node.states[0], visits

    def nodes(self):
        """The internal nodes, breadth-first, positive child first (SnapID's numbering)."""
        out, queue = [], [self.root]
        while queue:
            node = queue.pop(0)
            if len(node.states) > 1:
                out.append(node)
                queue += [node.positive, node.negative]
        return out


def identify(trees, trial, args):
    """(assembly state, probing state or None, final state)."""
    assembly, visits = trees["assembly"].walk(trial["assembly"])
    if "probe_px" not in trees:
        return assembly, None, assembly
    px, vpx = trees["probe_px"].walk(trial["probe_px"])
    nx, vnx = trees["probe_nx"].walk(trial["probe_nx"])
    weakest = lambda v: (min((a for _, a in v), default=1.0), min((s for s, _ in v), default=np.inf))
    (apx, spx), (anx, snx) = weakest(vpx), weakest(vnx)
    probing = (px if apx > anx else nx) if apx != anx else (nx if snx > spx else px)
    uncertain = any(s <= 0.2 or a <= 0.85 for s, a in visits)
    return assembly, probing, probing if uncertain else assembly


COMPONENTS = ("Fx", "Fy", "Fz", "Tx", "Ty", "Tz")


def routing_table(rows, routes, truth):
    """Per node (its state set): VALID trials that reached it and the share sent towards their state."""
    reached, right = {}, {}
    for path, state in zip(routes, truth):
        for parent, side in path:
            key = tuple(parent)
            reached[key] = reached.get(key, 0) + 1
            right[key] = right.get(key, 0) + (state in side)
    for key, text in rows:
        n = reached.get(key, 0)
        print(f"  {text}  valid {n:4d}  right side {100.0 * right.get(key, 0) / n if n else float('nan'):5.1f} %")


def print_nodes(tree, routes, truth):
    rows = []
    for node in tree.nodes():
        negative = [s for s in node.states if s not in node.positive.states]
        rows.append((tuple(node.states), f"{str(node.states):27s} {COMPONENTS[node.component]} "
                     f"{str(node.positive.states):>24s} | {str(negative):24s} k-fold eq1 {100 * node.selection:5.1f} "
                     f"LOO eq1 {100 * node.accuracy:5.1f}"))
    routing_table(rows, routes, truth)


def compare_snapid(model_path, identify_path, names, results, truth):
    """The routing table of SnapID's assembly tree on VALID, and the decisions both make alike."""
    with open(model_path, encoding="utf-8") as f:
        model = json.load(f)
    with open(identify_path, encoding="utf-8") as f:
        by_id = {t["id"]: t for t in json.load(f)["trials"]}
    nodes = {n["id"]: n for n in next(p for p in model["phases"] if p["phase"] == "assembly")["tree"]["nodes"]}
    routes, agree = [], 0
    for name, result in zip(names, results):
        trial = by_id[name]["assembly"]
        agree += trial["state"] == result[0]
        routes.append([(nodes[v["node"]]["states"], nodes[v["node"]][v["side"] + "_states"]) for v in trial["visits"]])
    rows = []
    for node in sorted(nodes.values(), key=lambda n: n["id"]):
        if "component" not in node or len(node["states"]) < 2:
            continue
        rows.append((tuple(node["states"]), f"{str(node['states']):27s} {COMPONENTS[node['component']]} "
                     f"{str(node['positive_states']):>24s} | {str(node['negative_states']):24s} k-fold eq1 "
                     f"{100 * node['selection_accuracy']:5.1f} LOO eq1 {100 * node['loo_accuracy']:5.1f}"))
    print(f"SnapID ({model_path}), phase assembly:")
    routing_table(rows, routes, truth)
    print(f"  same assembly decision as scikit-learn on {agree} of {len(names)} trials")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("train")
    parser.add_argument("valid")
    parser.add_argument("--t-span", type=float, default=2.0)
    parser.add_argument("--rate", type=float, default=100.0)
    parser.add_argument("--components", type=int, default=2)
    parser.add_argument("--folds", type=int, default=5)
    parser.add_argument("--C", type=float, default=1.0)
    parser.add_argument("--gamma", type=float, default=0.5)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--nodes", action="store_true")
    parser.add_argument("--compare", nargs=2, metavar=("MODEL", "IDENTIFY_JSON"))
    args, _ = parser.parse_known_args()  # SnapID's other options (--basis-size) do not apply

    valid_names = []
    train, valid = load(args.train), load(args.valid, valid_names)
    phases = ["assembly"]
    if all("probe_px" in p and "probe_nx" in p for _, p in train):
        phases = list(PHASES)
    spans = {"assembly": args.t_span}
    if len(phases) > 1:
        spans["probe_px"] = spans["probe_nx"] = probe_t_span(train, args.rate)
    curves = lambda trials, phase: np.stack([resample(p[phase], spans[phase], args.rate) for _, p in trials])
    states = [s for s, _ in train]
    trees = {phase: Tree(args).fit(curves(train, phase), states) for phase in phases}

    truth = [s for s, _ in valid]
    valid_curves = {phase: curves(valid, phase) for phase in phases}
    results = [identify(trees, {ph: valid_curves[ph][i] for ph in phases}, args) for i in range(len(valid))]
    if args.nodes:
        for phase in phases:
            routes = []
            for i in range(len(valid)):
                routes.append([])
                trees[phase].walk(valid_curves[phase][i], routes[-1])
            print(f"scikit-learn, phase {phase}:")
            print_nodes(trees[phase], routes, truth)
    if args.compare:
        compare_snapid(*args.compare, valid_names, results, truth)
    rate = lambda k: 100.0 * np.mean([r[k] == t for r, t in zip(results, truth)])
    forest = RandomForestClassifier(n_estimators=500, random_state=0)
    flat = lambda trials: curves(trials, "assembly").reshape(len(trials), -1)
    forest_rate = 100.0 * np.mean(forest.fit(flat(train), states).predict(flat(valid)) == np.asarray(truth))
    line = f"trials {len(valid)}: assembly only {rate(0):.1f} %"
    if len(phases) > 1:
        line += f", probing only {rate(1):.1f} %, final {rate(2):.1f} %"
    print(line + f"; random forest (raw assembly samples) {forest_rate:.1f} %")


if __name__ == "__main__":
    sys.exit(main())
