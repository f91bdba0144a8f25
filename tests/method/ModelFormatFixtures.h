// SPDX-License-Identifier: Apache-2.0
// What the model file suites (tst_modelformat_*) share: a realistic model built by hand (every
// field set, values whose shortest text is tricky), a field-by-field bit-exact comparison, file
// helpers (FileText.h) and the message of a DataError.
#pragma once

#include "FileText.h"

#include "method/Channel.h"
#include "method/Error.h"
#include "method/ModelFormat.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace snapid::modelformat_test {

// ---- a realistic model, built by hand ----------------------------------------------------------

/// fPCA on the grid of one phase: smooth harmonics, decreasing eigenvalues, quadrature projection.
inline FpcaFit makeFit(int n, int p, double dtSeconds, double levelN, std::mt19937_64& rng) {
    std::normal_distribution<double> noise(0.0, 0.05);
    const double tEnd = dtSeconds * (n - 1);
    FpcaFit fit;
    fit.dtSeconds = dtSeconds;
    fit.mean.resize(n);
    fit.eigenfunctions.resize(n, p);
    fit.projection.resize(p, n);
    for (int i = 0; i < n; ++i) {
        const double t = i * dtSeconds;
        fit.mean[i] = levelN * (t / tEnd) * (t / tEnd) + noise(rng);
        for (int k = 0; k < p; ++k)
            fit.eigenfunctions(i, k) = std::sqrt(2.0 / tEnd) * std::sin((k + 1) * std::numbers::pi * t / tEnd);
    }
    fit.eigenvalues.resize(p);
    fit.explainedRatio.resize(p);
    double total = 0.0;
    for (int k = 0; k < p; ++k) total += fit.eigenvalues[k] = 4.0 / ((k + 1) * (k + 1)) + noise(rng) * 0.1;
    for (int k = 0; k < p; ++k) fit.explainedRatio[k] = fit.eigenvalues[k] / (total * 1.07);
    fit.projection = fit.eigenfunctions.transpose() * dtSeconds;
    return fit;
}

inline ProbabilisticSvm makeClassifier(int d, int m, int trainingRows, std::mt19937_64& rng) {
    std::normal_distribution<double> normal(0.0, 1.0);
    ProbabilisticSvm c;
    c.standardiser.mean.resize(d);
    c.standardiser.scale.resize(d);
    for (int k = 0; k < d; ++k) {
        c.standardiser.mean[k] = 3.0 * normal(rng);
        c.standardiser.scale[k] = 0.5 + std::abs(normal(rng));
    }
    c.svm.gamma = 0.5;
    c.svm.C = 10.0;
    c.svm.rho = 0.1 * normal(rng);
    c.svm.supportVectors.resize(m, d);
    c.svm.coefficients.resize(m);
    for (int i = 0; i < m; ++i) {
        for (int k = 0; k < d; ++k) c.svm.supportVectors(i, k) = normal(rng);
        c.svm.coefficients[i] = (i % 2 ? -1.0 : 1.0) * std::min(10.0, std::abs(3.0 * normal(rng)));
        c.svm.supportIndices.push_back((i * 7) % trainingRows);
    }
    c.sigmoid.A = -2.0 - std::abs(normal(rng));
    c.sigmoid.B = 0.05 * normal(rng);
    return c;
}

/// Five trials per state: "s<state>_<k>".
inline std::vector<std::string> trialsOf(const std::vector<int>& states) {
    std::vector<std::string> ids;
    for (int s : states)
        for (int k = 0; k < 5; ++k)
            ids.push_back(std::string("s").append(std::to_string(s)).append("_").append(std::to_string(k)));
    return ids;
}

/// A tree in Algorithm 1's breadth-first numbering: each node splits its states into the first
/// half (positive) and the rest. Scope node: every internal node has its own fPCA.
inline Tree makeTree(const std::vector<int>& rootStates, bool ownFpca, int n, int p, double dt,
                     std::mt19937_64& rng) {
    Tree tree;
    tree.nodes.push_back({});
    tree.nodes[0].states = rootStates;
    std::deque<int> queue{0};
    while (!queue.empty()) {
        const int id = queue.front();
        queue.pop_front();
        TreeNode& node = tree.nodes[static_cast<size_t>(id)];
        node.id = id;
        node.trialIds = trialsOf(node.states);
        if (node.isLeaf()) continue;
        node.component = (2 + id) % kChannelCount;
        const auto half = node.states.begin() + static_cast<std::ptrdiff_t>(node.states.size() / 2);
        node.positiveStates.assign(node.states.begin(), half);
        node.negativeStates.assign(half, node.states.end());
        if (ownFpca) node.fpca = makeFit(n, p, dt, -5.0 * (id + 1), rng);
        const int rows = node.sampleCount();
        node.classifier = makeClassifier(p, std::min(rows, 3 + id), rows, rng);
        node.looAccuracy = 0.93 - 0.01 * id;
        node.looBalancedAccuracy = 0.95 - 0.02 * id;
        node.selectionAccuracy = 1.0 / 3.0 + 0.5;
        node.candidates.push_back({node.component, node.positiveStates, node.selectionAccuracy, 0.96});
        node.candidates.push_back({(node.component + 1) % kChannelCount, {node.states.back()}, 0.71, 0.5});
        node.locked = id == 0;
        node.positiveChild = static_cast<int>(tree.nodes.size());
        node.negativeChild = node.positiveChild + 1;
        TreeNode positive, negative;
        positive.parent = negative.parent = id;
        positive.states = node.positiveStates;
        negative.states = node.negativeStates;
        queue.push_back(node.positiveChild);
        queue.push_back(node.negativeChild);
        tree.nodes.push_back(std::move(positive)); // invalidates `node`
        tree.nodes.push_back(std::move(negative));
    }
    return tree;
}

inline PhaseModel makePhase(Phase phase, double tSpan, const std::vector<int>& states, bool globalScope,
                            std::mt19937_64& rng) {
    PhaseModel pm;
    pm.phase = phase;
    pm.tSpanSeconds = tSpan;
    pm.rateHz = 100.0;
    const int n = static_cast<int>(std::lround(tSpan * pm.rateHz)) + 1;
    const double dt = 1.0 / pm.rateHz;
    if (globalScope)
        for (int j = 0; j < kChannelCount; ++j)
            pm.globalFpca[static_cast<size_t>(j)] = makeFit(n, 2, dt, j < 3 ? -8.0 : 0.3, rng);
    pm.tree = makeTree(states, !globalScope, n, 2, dt, rng);
    return pm;
}

inline Model makeSettingsAndMetadata() {
    Model model;
    model.settings.tSpanSeconds = 1.9;
    model.settings.probeTSpanSeconds = 1.1;
    model.settings.fpca.method = FpcaMethod::Discrete;
    model.settings.fpca.basisSize = 25;
    model.settings.fpca.roughnessPenalty = 3e-7;
    model.settings.scope = FpcaScope::Global;
    model.settings.selection = Selection::LeaveOneOut;
    model.settings.folds = 10;
    model.settings.seed = std::numeric_limits<std::uint64_t>::max();
    model.settings.svm.gridSearch = true;
    model.settings.svm.gridC = {0.1, 1.0, 10.0};
    model.settings.keptCandidates = 12;
    model.metadata.datasetName = "bench-2024-05 (UR3 + FT300)";
    model.metadata.datasetDigest = std::string(64, 'a').replace(10, 4, "0f9e");
    model.metadata.trialCount = 131;
    model.metadata.createdUtc = "2024-05-01T12:34:56Z";
    model.metadata.snapidVersion = SNAPID_VERSION;
    model.metadata.trainingSeconds = 12.625;
    model.metadata.note = "d\u03b8z grid, t_span 1.9 s";
    return model;
}

/// Assembly (node scope, 9 nodes), probe_px (global scope, 7 nodes, node 2 with its own p = 3
/// fPCA and a constant classifier) and probe_nx (global scope, 3 nodes).
inline Model makeModel() {
    std::mt19937_64 rng(20240501);
    Model model = makeSettingsAndMetadata();
    model.phases.push_back(makePhase(Phase::Assembly, 1.9, {1, 2, 3, 4, 5}, false, rng));
    model.phases.push_back(makePhase(Phase::ProbePx, 1.1, {2, 3, 6, 7}, true, rng));
    model.phases.push_back(makePhase(Phase::ProbeNx, 1.1, {4, 5}, true, rng));

    TreeNode& override = model.phases[1].tree.nodes[2];
    override.fpca = makeFit(111, 3, 0.01, 1.5, rng);
    override.classifier = makeClassifier(3, 0, override.sampleCount(), rng);
    override.classifier.svm.supportVectors.resize(0, 3);
    override.classifier.svm.rho = 1.0; // constant decision value -1

    // Values whose shortest text form is tricky: they must come back bit for bit.
    FpcaFit& fit = *model.phases[0].tree.nodes[0].fpca;
    fit.mean[0] = 0.1 + 0.2;
    fit.mean[1] = 1.0 / 3.0;
    fit.mean[2] = std::numeric_limits<double>::denorm_min();
    fit.mean[3] = -std::numeric_limits<double>::max();
    fit.mean[4] = -0.0;
    fit.mean[5] = 123456789.0;
    fit.mean[6] = 1e-300;
    return model;
}

/// 17 nodes per tree (all nine states), node-scope fPCA everywhere: the online-path budget case.
inline Model makeLargeModel() {
    std::mt19937_64 rng(7);
    Model model = makeSettingsAndMetadata();
    const std::vector<int> all{1, 2, 3, 4, 5, 6, 7, 8, 9};
    model.phases.push_back(makePhase(Phase::Assembly, 1.9, all, false, rng)); // settings.t_span_s
    model.phases.push_back(makePhase(Phase::ProbePx, 1.1, all, false, rng));
    model.phases.push_back(makePhase(Phase::ProbeNx, 1.1, all, false, rng));
    return model;
}

// ---- exact comparison --------------------------------------------------------------------------

inline bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

inline bool same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
    for (Eigen::Index i = 0; i < a.size(); ++i)
        if (!same(a.data()[i], b.data()[i])) return false;
    return true;
}

inline bool same(const FpcaFit& a, const FpcaFit& b) {
    return same(a.dtSeconds, b.dtSeconds) && same(a.mean, b.mean) &&
           same(a.eigenfunctions, b.eigenfunctions) && same(a.eigenvalues, b.eigenvalues) &&
           same(a.explainedRatio, b.explainedRatio) && same(a.projection, b.projection);
}

inline bool same(const std::optional<FpcaFit>& a, const std::optional<FpcaFit>& b) {
    return a.has_value() == b.has_value() && (!a || same(*a, *b));
}

/// The first difference between two models, or "" when they are identical field for field.
inline std::string difference(const Model& a, const Model& b) {
    const auto& s = a.settings;
    const auto& t = b.settings;
    if (a.schemaVersion != b.schemaVersion) return "schemaVersion";
    if (!same(s.tSpanSeconds, t.tSpanSeconds) || s.probeTSpanSeconds != t.probeTSpanSeconds ||
        !same(s.rateHz, t.rateHz))
        return "settings: t_span or rate";
    if (s.fpca.method != t.fpca.method || s.fpca.components != t.fpca.components ||
        s.fpca.basisSize != t.fpca.basisSize || !same(s.fpca.roughnessPenalty, t.fpca.roughnessPenalty))
        return "settings.fpca";
    if (s.scope != t.scope || s.selection != t.selection || s.folds != t.folds || s.seed != t.seed ||
        s.keptCandidates != t.keptCandidates)
        return "settings: scope, selection, folds, seed or kept";
    if (!same(s.svm.C, t.svm.C) || !same(s.svm.gamma, t.svm.gamma) ||
        s.svm.gridSearch != t.svm.gridSearch || s.svm.gridC != t.svm.gridC ||
        s.svm.gridGamma != t.svm.gridGamma || s.svm.gridFolds != t.svm.gridFolds)
        return "settings.svm";
    const auto& m = a.metadata;
    const auto& n = b.metadata;
    if (m.datasetName != n.datasetName || m.datasetDigest != n.datasetDigest ||
        m.trialCount != n.trialCount || m.createdUtc != n.createdUtc ||
        m.snapidVersion != n.snapidVersion || !same(m.trainingSeconds, n.trainingSeconds) ||
        m.note != n.note)
        return "metadata";
    if (a.phases.size() != b.phases.size()) return "phase count";
    for (size_t i = 0; i < a.phases.size(); ++i) {
        const auto& p = a.phases[i];
        const auto& q = b.phases[i];
        const std::string at = "phases[" + std::to_string(i) + "]";
        if (p.phase != q.phase || !same(p.tSpanSeconds, q.tSpanSeconds) || !same(p.rateHz, q.rateHz))
            return at;
        for (size_t j = 0; j < 6; ++j)
            if (!same(p.globalFpca[j], q.globalFpca[j])) return at + ".global_fpca";
        if (p.tree.nodes.size() != q.tree.nodes.size()) return at + ": node count";
        for (size_t k = 0; k < p.tree.nodes.size(); ++k) {
            const TreeNode& x = p.tree.nodes[k];
            const TreeNode& y = q.tree.nodes[k];
            const std::string node = at + ".nodes[" + std::to_string(k) + "]";
            if (x.id != y.id || x.parent != y.parent || x.states != y.states || x.trialIds != y.trialIds)
                return node + ": id, parent, states or trials";
            if (x.component != y.component || x.positiveStates != y.positiveStates ||
                x.negativeStates != y.negativeStates || x.positiveChild != y.positiveChild ||
                x.negativeChild != y.negativeChild || x.locked != y.locked)
                return node + ": split";
            if (!same(x.fpca, y.fpca)) return node + ".fpca";
            const auto& c = x.classifier;
            const auto& d = y.classifier;
            if (!same(c.standardiser.mean, d.standardiser.mean) ||
                !same(c.standardiser.scale, d.standardiser.scale) || !same(c.svm.gamma, d.svm.gamma) ||
                !same(c.svm.C, d.svm.C) || !same(c.svm.rho, d.svm.rho) ||
                !same(c.svm.supportVectors, d.svm.supportVectors) ||
                !same(c.svm.coefficients, d.svm.coefficients) ||
                c.svm.supportIndices != d.svm.supportIndices || !same(c.sigmoid.A, d.sigmoid.A) ||
                !same(c.sigmoid.B, d.sigmoid.B))
                return node + ".classifier";
            if (!same(x.looAccuracy, y.looAccuracy) || !same(x.looBalancedAccuracy, y.looBalancedAccuracy) ||
                !same(x.selectionAccuracy, y.selectionAccuracy))
                return node + ": accuracies";
            if (x.candidates.size() != y.candidates.size()) return node + ".candidates";
            for (size_t c2 = 0; c2 < x.candidates.size(); ++c2) {
                const auto& u = x.candidates[c2];
                const auto& v = y.candidates[c2];
                if (u.component != v.component || u.positiveStates != v.positiveStates ||
                    !same(u.eq1, v.eq1) || !same(u.balanced, v.balanced))
                    return node + ".candidates[" + std::to_string(c2) + "]";
            }
        }
    }
    return {};
}

using testing::readAll;
using testing::writeText;

/// The message of the DataError that `f` throws, or "" when it throws nothing (any other
/// exception type fails the test by escaping).
inline std::string dataErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const DataError& e) {
        return e.what();
    }
    return {};
}

} // namespace snapid::modelformat_test
