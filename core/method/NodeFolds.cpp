// SPDX-License-Identifier: Apache-2.0
// The held-out machinery of one tree node (method.md): folds with refitted fPCA, shared kernels,
// held-out decision values and their eq. (1) score. Shared by the split ranking and the search.
#include "method/NodeFolds.h"

#include "method/Error.h"
#include "method/Folds.h"
#include "method/KernelSvmSolver.h"
#include "method/Parallel.h"
#include "method/SplitAccuracy.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace snapid::detail {


std::string where(Phase phase, int nodeId) {
    return "phase " + std::string(phaseKey(phase)) + ", node " + std::to_string(nodeId);
}

Eigen::MatrixXd selectRows(const Eigen::MatrixXd& m, const std::vector<int>& rows) {
    Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), m.cols());
    for (size_t i = 0; i < rows.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = m.row(rows[i]);
    return out;
}


// Bitmask of a state set, used to seed a node's folds: the same node gets the same folds however
// the tree around it was numbered or edited.
uint64_t stateMask(const std::vector<int>& states) {
    uint64_t m = 0;
    for (int s : states) m |= uint64_t{1} << s;
    return m;
}



// The training samples that reach a node are exactly those whose state is in its set:
// Algorithm 1 routes training data by its labels.
std::vector<int> rowsWithStates(const PhaseTrainingData& data, const std::vector<int>& states) {
    std::vector<int> rows;
    for (int i = 0; i < data.trialCount(); ++i)
        if (std::binary_search(states.begin(), states.end(), data.states[static_cast<size_t>(i)]))
            rows.push_back(i);
    return rows;
}


// Builds the folds in [firstFold, lastFold) (all by default); the others stay empty and are
// skipped, so leave-one-out can stream through its n folds in batches of bounded memory.
std::vector<FoldFeatures> prepareFolds(const NodeContext& ctx, const std::vector<int>& foldOf,
                                       int foldCount, const std::vector<int>& components,
                                       int firstFold, int lastFold) {
    if (lastFold < 0) lastFold = foldCount;
    const int n = static_cast<int>(ctx.rows.size());
    std::vector<FoldFeatures> folds(static_cast<size_t>(foldCount));
    for (int i = 0; i < n; ++i) {
        const int k = foldOf[static_cast<size_t>(i)];
        if (k >= firstFold && k < lastFold) folds[static_cast<size_t>(k)].testPos.push_back(i);
    }
    for (int k = firstFold; k < lastFold; ++k) {
        auto& f = folds[static_cast<size_t>(k)];
        for (int i = 0; i < n; ++i)
            if (foldOf[static_cast<size_t>(i)] != k) f.trainPos.push_back(i);
    }
    // The rows an fPCA of this node may see: the node's own (scope node) or the whole phase
    // (scope global), less the fold's held-out rows.
    std::vector<int> scopeRows;
    if (ctx.settings.scope == FpcaScope::Node) {
        scopeRows = ctx.rows;
    } else {
        scopeRows.resize(static_cast<size_t>(ctx.data.trialCount()));
        std::iota(scopeRows.begin(), scopeRows.end(), 0);
    }
    // The node's curves per component, copied once: every fold scores all of them.
    std::array<Eigen::MatrixXd, 6> nodeCurves;
    for (int j : components) nodeCurves[static_cast<size_t>(j)] = selectRows(ctx.data.curves[static_cast<size_t>(j)], ctx.rows);
    const int jobs = (lastFold - firstFold) * static_cast<int>(components.size());
    parallelFor(jobs, ctx.control.threads, [&](int job) {
        const int k = firstFold + job / static_cast<int>(components.size());
        const int j = components[static_cast<size_t>(job % static_cast<int>(components.size()))];
        auto& f = folds[static_cast<size_t>(k)];
        std::vector<int> heldOut;
        for (int p : f.testPos) heldOut.push_back(ctx.rows[static_cast<size_t>(p)]);
        std::vector<int> fitRows;
        for (int r : scopeRows)
            if (!std::binary_search(heldOut.begin(), heldOut.end(), r)) fitRows.push_back(r);
        const auto& curves = ctx.data.curves[static_cast<size_t>(j)];
        if (static_cast<int>(fitRows.size()) <= ctx.settings.fpca.components)
            throw DataError(where(ctx.data.phase, ctx.nodeId) + ": only " +
                            std::to_string(fitRows.size()) + " trials left to fit " +
                            std::to_string(ctx.settings.fpca.components) +
                            " fPCA components; collect more trials of its states");
        const FpcaFit fit = fitFpca(selectRows(curves, fitRows), ctx.data.dtSeconds, ctx.settings.fpca);
        const Eigen::MatrixXd scores = fit.scoresOfRows(nodeCurves[static_cast<size_t>(j)]);
        const Eigen::MatrixXd trainScores = selectRows(scores, f.trainPos);
        const Standardiser st = Standardiser::fit(trainScores);
        f.train[static_cast<size_t>(j)] = st.applyRows(trainScores);
        f.test[static_cast<size_t>(j)] = st.applyRows(selectRows(scores, f.testPos));
        if (ctx.sharedKernels && !ctx.settings.svm.gridSearch) {
            const double gamma = ctx.settings.svm.gamma;
            f.kernelTrain[static_cast<size_t>(j)] =
                rbfKernelMatrix(f.train[static_cast<size_t>(j)], f.train[static_cast<size_t>(j)], gamma);
            f.kernelTest[static_cast<size_t>(j)] =
                rbfKernelMatrix(f.test[static_cast<size_t>(j)], f.train[static_cast<size_t>(j)], gamma);
        }
    }, ctx.control.cancel);
    return folds;
}

// Platt's sigmoid may come out decreasing (A > 0) when held-out decision values are
// anti-correlated with the labels, which leave-one-out produces on pure noise (removing a sample
// shifts the class balance against it). Inverting such a classifier would score it near 1 in
// eq. (1); a node classifier must not be trusted against its own sign, so a decreasing fit is
// replaced by the constant prior: no information, eq. (1) = 0.5.
Sigmoid increasingSigmoid(Sigmoid s, const std::vector<int>& labels) {
    if (s.A <= 0) return s;
    const double pos = static_cast<double>(std::count(labels.begin(), labels.end(), 1));
    const double neg = static_cast<double>(labels.size()) - pos;
    return Sigmoid{0.0, std::log((neg + 1.0) / (pos + 1.0))};
}

// Held-out decision values of one candidate split over all folds, then Platt's sigmoid on them
// (as libsvm calibrates on cross-validated decision values) and eq. (1) on the probabilities.
// Alpha seeding (DeCoste & Wagstaff 2000): a fold's problem starts from the solution on all of
// the node's rows, less the held-out ones, rebalanced so that y'a = 0 again. Leave-one-out folds
// then converge in a handful of iterations instead of ~2n.
std::vector<double> seededAlpha(const std::vector<double>& full, const std::vector<int>& trainPos,
                                const std::vector<int>& y) {
    std::vector<double> a(trainPos.size());
    double imbalance = 0.0, positive = 0.0, negative = 0.0;
    for (size_t k = 0; k < trainPos.size(); ++k) {
        a[k] = full[static_cast<size_t>(trainPos[k])];
        imbalance += y[k] * a[k];
        (y[k] > 0 ? positive : negative) += a[k];
    }
    // Scale the heavier side down (stays inside the box) until the sums match.
    if (imbalance > 0 && positive > 0) {
        const double f = std::max(0.0, (positive - imbalance) / positive);
        for (size_t k = 0; k < a.size(); ++k)
            if (y[k] > 0) a[k] *= f;
    } else if (imbalance < 0 && negative > 0) {
        const double f = std::max(0.0, (negative + imbalance) / negative);
        for (size_t k = 0; k < a.size(); ++k)
            if (y[k] < 0) a[k] *= f;
    }
    return a;
}

// Fills the held-out decision values of the folds' test rows (folds without test rows skipped).
void heldOutDecisions(const NodeContext& ctx, const std::vector<FoldFeatures>& folds, int j,
                      const std::vector<int>& labels, uint64_t seed, std::vector<double>& decisions,
                      int threads, const std::vector<double>* fullAlpha) {
    const auto& svm = ctx.settings.svm;
    parallelFor(static_cast<int>(folds.size()), threads, [&](int k) {
        const auto& f = folds[static_cast<size_t>(k)];
        if (f.testPos.empty()) return;
        std::vector<int> y;
        y.reserve(f.trainPos.size());
        for (int p : f.trainPos) y.push_back(labels[static_cast<size_t>(p)]);
        const bool oneClass = std::all_of(y.begin(), y.end(), [&](int v) { return v == y.front(); });
        const auto& Xtrain = f.train[static_cast<size_t>(j)];
        const auto& Xtest = f.test[static_cast<size_t>(j)];
        if (oneClass) {
            // libsvm's rule for a fold that sees one class: its held-out values are that label.
            for (int p : f.testPos) decisions[static_cast<size_t>(p)] = y.empty() ? 0.0 : y.front();
        } else if (svm.gridSearch) {
            const ProbabilisticSvm model = trainProbabilisticSvm(Xtrain, y, svm, seed);
            for (size_t t = 0; t < f.testPos.size(); ++t)
                decisions[static_cast<size_t>(f.testPos[t])] =
                    model.decisionValue(Xtest.row(static_cast<Eigen::Index>(t)).transpose());
        } else {
            // The same dual problem libsvm solves (C-SVC, RBF, eps 1e-3), on the node's shared
            // precomputed kernel: no kernel evaluations inside the solver.
            thread_local KernelSvmWorkspace work;
            thread_local std::vector<double> out;
            std::vector<double> seedAlpha;
            if (fullAlpha) seedAlpha = seededAlpha(*fullAlpha, f.trainPos, y);
            const KernelSvmSolution sol = solveKernelSvm(f.kernelTrain[static_cast<size_t>(j)], y, svm.C, work,
                                                         1e-3, fullAlpha ? &seedAlpha : nullptr);
            kernelSvmDecisions(f.kernelTest[static_cast<size_t>(j)], y, sol, out);
            for (size_t t = 0; t < f.testPos.size(); ++t) decisions[static_cast<size_t>(f.testPos[t])] = out[t];
        }
    }, ctx.control.cancel);
}

// eq. (1) and the balanced accuracy of held-out decision values, through Platt's sigmoid fitted
// on them (as libsvm calibrates on cross-validated decision values).
SplitCandidate scoreDecisions(int j, const std::vector<int>& labels, const std::vector<double>& decisions,
                              std::vector<double>* probabilities) {
    const int n = static_cast<int>(labels.size());
    const Sigmoid sigmoid = increasingSigmoid(fitSigmoid(decisions, labels), labels);
    std::vector<double> prob(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) prob[static_cast<size_t>(i)] = sigmoid.probability(decisions[static_cast<size_t>(i)]);
    const SplitAccuracy acc = splitAccuracy(labels, prob, decisions);
    SplitCandidate c;
    c.component = j;
    c.eq1 = acc.eq1;
    c.balanced = acc.balanced;
    if (probabilities) *probabilities = std::move(prob);
    return c;
}

SplitCandidate evaluate(const NodeContext& ctx, const std::vector<FoldFeatures>& folds, int j,
                        const std::vector<int>& labels, uint64_t seed) {
    std::vector<double> decisions(labels.size(), 0.0);
    heldOutDecisions(ctx, folds, j, labels, seed, decisions);
    return scoreDecisions(j, labels, decisions);
}

std::vector<int> labelsFor(const PhaseTrainingData& data, const std::vector<int>& rows,
                           const std::vector<int>& positiveStates) {
    std::vector<int> y;
    y.reserve(rows.size());
    for (int r : rows)
        y.push_back(std::binary_search(positiveStates.begin(), positiveStates.end(),
                                       data.states[static_cast<size_t>(r)]) ? +1 : -1);
    return y;
}

} // namespace snapid::detail
