#include "method/TreeBuilder.h"

#include "method/Channel.h"
#include "method/Error.h"
#include "method/Folds.h"
#include "method/KernelSvmSolver.h"
#include "method/Parallel.h"
#include "method/SplitAccuracy.h"
#include "method/Svm.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <set>
#include <string>

namespace snapid {

namespace {

std::string where(Phase phase, int nodeId) {
    return "phase " + std::string(phaseKey(phase)) + ", node " + std::to_string(nodeId);
}

Eigen::MatrixXd selectRows(const Eigen::MatrixXd& m, const std::vector<int>& rows) {
    Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), m.cols());
    for (size_t i = 0; i < rows.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = m.row(rows[i]);
    return out;
}

// Held-out features of one fold of a node: the fPCA refitted without the fold's samples (so no
// held-out curve leaks into the basis, method.md), scores standardised on the training part.
struct FoldFeatures {
    std::vector<int> trainPos; // positions within the node's rows
    std::vector<int> testPos;
    std::array<Eigen::MatrixXd, 6> train;
    std::array<Eigen::MatrixXd, 6> test;
    // RBF kernels of the standardised scores, shared by every candidate split of the component:
    // the candidates differ only in their labels.
    std::array<Eigen::MatrixXd, 6> kernelTrain; // train x train
    std::array<Eigen::MatrixXd, 6> kernelTest;  // test x train
};

// Bitmask of a state set, used to seed a node's folds: the same node gets the same folds however
// the tree around it was numbered or edited.
uint64_t stateMask(const std::vector<int>& states) {
    uint64_t m = 0;
    for (int s : states) m |= uint64_t{1} << s;
    return m;
}

} // namespace

TreeBuilder::TreeBuilder(const PhaseTrainingData& data, const TrainingSettings& settings,
                         const TrainingControl& control)
    : _data(data), _settings(settings), _control(control) {
    if (data.trialCount() < 2)
        throw DataError("phase " + std::string(phaseKey(data.phase)) +
                        ": at least two labelled trials are needed to train, got " +
                        std::to_string(data.trialCount()));
    if (_settings.scope == FpcaScope::Global) {
        parallelFor(kChannelCount, _control.threads, [&](int j) {
            _globalFpca[static_cast<size_t>(j)] =
                fitFpca(_data.curves[static_cast<size_t>(j)], _data.dtSeconds, _settings.fpca);
        }, _control.cancel);
    }
}

TreeNode TreeBuilder::makeNode(int id, int parent, const std::vector<int>& rows) const {
    TreeNode node;
    node.id = id;
    node.parent = parent;
    std::set<int> states;
    for (int r : rows) {
        states.insert(_data.states[static_cast<size_t>(r)]);
        node.trialIds.push_back(_data.trialIds[static_cast<size_t>(r)]);
    }
    node.states.assign(states.begin(), states.end());
    return node;
}

namespace {

// The training samples that reach a node are exactly those whose state is in its set:
// Algorithm 1 routes training data by its labels.
std::vector<int> rowsWithStates(const PhaseTrainingData& data, const std::vector<int>& states) {
    std::vector<int> rows;
    for (int i = 0; i < data.trialCount(); ++i)
        if (std::binary_search(states.begin(), states.end(), data.states[static_cast<size_t>(i)]))
            rows.push_back(i);
    return rows;
}

struct NodeContext {
    const PhaseTrainingData& data;
    const TrainingSettings& settings;
    const TrainingControl& control;
    const std::vector<int>& rows;
    int nodeId;
};

// Builds the folds in [firstFold, lastFold) (all by default); the others stay empty and are
// skipped, so leave-one-out can stream through its n folds in batches of bounded memory.
std::vector<FoldFeatures> prepareFolds(const NodeContext& ctx, const std::vector<int>& foldOf,
                                       int foldCount, const std::vector<int>& components,
                                       int firstFold = 0, int lastFold = -1) {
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
        if (!ctx.settings.svm.gridSearch) {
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
                      int threads = 1, const std::vector<double>* fullAlpha = nullptr) {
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
SplitCandidate scoreDecisions(int j, const std::vector<int>& labels, const std::vector<double>& decisions) {
    const int n = static_cast<int>(labels.size());
    const Sigmoid sigmoid = increasingSigmoid(fitSigmoid(decisions, labels), labels);
    std::vector<double> prob(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) prob[static_cast<size_t>(i)] = sigmoid.probability(decisions[static_cast<size_t>(i)]);
    const SplitAccuracy acc = splitAccuracy(labels, prob, decisions);
    SplitCandidate c;
    c.component = j;
    c.eq1 = acc.eq1;
    c.balanced = acc.balanced;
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

// Every bipartition of the states once: C never holds the largest state (its complement does),
// so a node of m states has 2^(m-1) - 1 candidates per component.
std::vector<std::vector<int>> bipartitions(const std::vector<int>& states) {
    std::vector<std::vector<int>> out;
    const int m = static_cast<int>(states.size());
    if (m < 2) return out;
    for (uint32_t mask = 1; mask < (uint32_t{1} << (m - 1)); ++mask) {
        std::vector<int> c;
        for (int b = 0; b < m - 1; ++b)
            if (mask & (uint32_t{1} << b)) c.push_back(states[static_cast<size_t>(b)]);
        out.push_back(std::move(c));
    }
    return out;
}

bool betterCandidate(const SplitCandidate& a, const SplitCandidate& b) {
    if (a.eq1 != b.eq1) return a.eq1 > b.eq1;
    return a.balanced > b.balanced;
}

} // namespace

std::vector<SplitCandidate> TreeBuilder::rankCandidates(const std::vector<int>& rows,
                                                        const ForcedSplit& forced, int nodeId) {
    std::vector<int> states;
    {
        std::set<int> s;
        for (int r : rows) s.insert(_data.states[static_cast<size_t>(r)]);
        states.assign(s.begin(), s.end());
    }
    std::vector<int> components;
    if (forced.component) components = {*forced.component};
    else components = {0, 1, 2, 3, 4, 5};
    std::vector<std::vector<int>> sets;
    if (forced.positiveStates) {
        auto c = *forced.positiveStates;
        std::sort(c.begin(), c.end());
        sets.push_back(c);
    } else {
        sets = bipartitions(states);
    }

    const NodeContext ctx{_data, _settings, _control, rows, nodeId};
    const uint64_t seed = _settings.seed ^ (stateMask(states) * 0x9E3779B97F4A7C15ull);
    std::vector<int> classes;
    for (int r : rows) classes.push_back(_data.states[static_cast<size_t>(r)]);
    const bool loo = _settings.selection == Selection::LeaveOneOut;
    const int foldCount = loo ? static_cast<int>(rows.size())
                              : std::clamp(_settings.folds, 2, static_cast<int>(rows.size()));
    std::vector<int> foldOf;
    if (loo) {
        foldOf.resize(rows.size());
        std::iota(foldOf.begin(), foldOf.end(), 0);
    } else {
        foldOf = stratifiedFolds(classes, foldCount, seed);
    }
    const auto folds = prepareFolds(ctx, foldOf, foldCount, components);

    const int total = static_cast<int>(components.size() * sets.size());
    std::vector<SplitCandidate> results(static_cast<size_t>(total));
    std::mutex progressMutex;
    int done = 0;
    auto report = [&](int count) {
        if (!_control.onProgress) return;
        std::lock_guard lock(progressMutex);
        const int before = done;
        done += count;
        if (done / 16 != before / 16 || done == total)
            _control.onProgress({_data.phase, nodeId, done, total, _nodesDone});
    };
    parallelFor(total, _control.threads, [&](int i) {
        const int j = components[static_cast<size_t>(i) / sets.size()];
        const auto& c = sets[static_cast<size_t>(i) % sets.size()];
        SplitCandidate cand = evaluate(ctx, folds, j, labelsFor(_data, rows, c), seed);
        cand.positiveStates = c;
        results[static_cast<size_t>(i)] = std::move(cand);
        report(1);
    }, _control.cancel);

    // Enumeration order (component, then bipartition) breaks ties: deterministic.
    std::stable_sort(results.begin(), results.end(), betterCandidate);
    return results;
}

void TreeBuilder::splitNode(TreeNode& node, const std::vector<int>& rows, const ForcedSplit& forced,
                            const std::optional<SplitCandidate>& keep) {
    ForcedSplit effective = forced;
    if (keep) {
        effective.component = keep->component;
        effective.positiveStates = keep->positiveStates;
    }
    std::vector<SplitCandidate> ranked = rankCandidates(rows, effective, node.id);
    if (ranked.empty())
        throw DataError(where(_data.phase, node.id) + ": no candidate split matches the request");
    SplitCandidate best = ranked.front();
    if (!forced.component && !forced.positiveStates && !keep) {
        node.candidates.assign(ranked.begin(),
                               ranked.begin() + std::min<size_t>(ranked.size(),
                                                                 std::max(1, _settings.keptCandidates)));
    } else {
        // An imposed split keeps the node's ranked alternatives for the editor (a node regrown
        // from scratch has none), with the imposed split inserted in rank order when missing.
        const auto same = [&](const SplitCandidate& c) {
            return c.component == best.component && c.positiveStates == best.positiveStates;
        };
        if (std::none_of(node.candidates.begin(), node.candidates.end(), same))
            node.candidates.insert(std::upper_bound(node.candidates.begin(), node.candidates.end(), best,
                                                    betterCandidate),
                                   best);
    }
    const int j = best.component;
    std::vector<int> positive = best.positiveStates;
    std::vector<int> negative;
    std::set_difference(node.states.begin(), node.states.end(), positive.begin(), positive.end(),
                        std::back_inserter(negative));
    if (!std::includes(node.states.begin(), node.states.end(), positive.begin(), positive.end()))
        throw DataError(where(_data.phase, node.id) +
                        ": the requested positive states are not all states of this node");
    if (positive.empty() || negative.empty())
        throw DataError(where(_data.phase, node.id) +
                        ": a split needs states on both sides; got positive {" +
                        std::to_string(positive.size()) + "} of " + std::to_string(node.states.size()));
    node.component = j;
    node.positiveStates = positive;
    node.negativeStates = negative;
    node.selectionAccuracy = best.eq1;

    // The node's classifier: fPCA on the node's curves (or the phase's), SVM with Platt.
    const auto labels = labelsFor(_data, rows, positive);
    const auto& curves = _data.curves[static_cast<size_t>(j)];
    const Eigen::MatrixXd nodeCurves = selectRows(curves, rows);
    FpcaFit fit;
    if (_settings.scope == FpcaScope::Node) {
        fit = fitFpca(nodeCurves, _data.dtSeconds, _settings.fpca);
        node.fpca = fit;
    } else {
        fit = *_globalFpca[static_cast<size_t>(j)];
        node.fpca.reset();
    }
    const uint64_t seed = _settings.seed ^ (stateMask(node.states) * 0x9E3779B97F4A7C15ull);
    node.classifier = trainProbabilisticSvm(fit.scoresOfRows(nodeCurves), labels, _settings.svm, seed);
    node.classifier.sigmoid = increasingSigmoid(node.classifier.sigmoid, labels);

    // The node's reported accuracy is always leave-one-out (the paper's Table 1).
    if (_settings.selection == Selection::LeaveOneOut) {
        node.looAccuracy = best.eq1;
        node.looBalancedAccuracy = best.balanced;
    } else {
        const NodeContext ctx{_data, _settings, _control, rows, node.id};
        std::vector<int> foldOf(rows.size());
        std::iota(foldOf.begin(), foldOf.end(), 0);
        std::vector<double> fullAlpha;
        const bool twoClasses = std::count(labels.begin(), labels.end(), 1) > 0 &&
                                std::count(labels.begin(), labels.end(), -1) > 0;
        if (!_settings.svm.gridSearch && twoClasses) {
            // The node's own problem on all rows, in the space of the final classifier, seeds
            // every leave-one-out fold.
            const Eigen::MatrixXd X = node.classifier.standardiser.applyRows(fit.scoresOfRows(nodeCurves));
            KernelSvmWorkspace work;
            fullAlpha = solveKernelSvm(rbfKernelMatrix(X, X, _settings.svm.gamma), labels, _settings.svm.C, work).alpha;
        }
        // Stream through the n folds in batches: all of them at once would hold n kernels of
        // (n-1)^2 doubles (hundreds of MB for a few hundred trials).
        const int n = static_cast<int>(rows.size());
        const int batch = 16 * resolveThreadCount(_control.threads);
        std::vector<double> decisions(rows.size(), 0.0);
        for (int first = 0; first < n; first += batch) {
            const int last = std::min(n, first + batch);
            const auto folds = prepareFolds(ctx, foldOf, n, {j}, first, last);
            heldOutDecisions(ctx, folds, j, labels, seed, decisions, _control.threads,
                             fullAlpha.empty() ? nullptr : &fullAlpha);
        }
        const SplitCandidate loo = scoreDecisions(j, labels, decisions);
        node.looAccuracy = loo.eq1;
        node.looBalancedAccuracy = loo.balanced;
    }
}

void TreeBuilder::growFrom(Tree& tree, size_t first, int forcedNode, const ForcedSplit& forced,
                           const LockedSplits& locked) {
    auto process = [&](size_t idx) {
        if (tree.nodes[idx].isLeaf()) return;
        const std::vector<int> states = tree.nodes[idx].states;
        const auto rows = rowsWithStates(_data, states);
        const bool isForced = static_cast<int>(idx) == forcedNode &&
                              (forced.component || forced.positiveStates);
        std::optional<SplitCandidate> keep;
        if (!isForced)
            if (auto it = locked.find(states); it != locked.end()) keep = it->second;
        splitNode(tree.nodes[idx], rows, isForced ? forced : ForcedSplit{}, keep);
        if (keep) tree.nodes[idx].locked = true;
        const int id = tree.nodes[idx].id;
        TreeNode pos = makeNode(static_cast<int>(tree.nodes.size()), id,
                                rowsWithStates(_data, tree.nodes[idx].positiveStates));
        TreeNode neg = makeNode(static_cast<int>(tree.nodes.size()) + 1, id,
                                rowsWithStates(_data, tree.nodes[idx].negativeStates));
        tree.nodes[idx].positiveChild = pos.id;
        tree.nodes[idx].negativeChild = neg.id;
        tree.nodes.push_back(std::move(pos));
        tree.nodes.push_back(std::move(neg));
        ++_nodesDone;
    };
    if (forcedNode >= 0) process(static_cast<size_t>(forcedNode));
    // Algorithm 1: process ids in increasing order; children are appended as max_id+1, +2.
    for (size_t i = first; i < tree.nodes.size(); ++i) process(i);
}

Tree TreeBuilder::build() {
    Tree tree;
    std::vector<int> all(static_cast<size_t>(_data.trialCount()));
    std::iota(all.begin(), all.end(), 0);
    tree.nodes.push_back(makeNode(0, -1, all));
    _nodesDone = 0;
    growFrom(tree, 0, -1, {}, {});
    return tree;
}

Tree TreeBuilder::rebuildSubtree(const Tree& original, int nodeId, const ForcedSplit& forced) {
    if (nodeId < 0 || nodeId >= static_cast<int>(original.nodes.size()))
        throw std::out_of_range("rebuildSubtree: no node " + std::to_string(nodeId));
    // The node's descendants are dropped and grown again; locked ones (and the node itself when
    // locked and nothing is forced) keep their splits, found again by their state sets.
    std::vector<bool> drop(original.nodes.size(), false);
    std::vector<int> stack;
    const TreeNode& start = original.node(nodeId);
    if (!start.isLeaf()) stack = {start.positiveChild, start.negativeChild};
    while (!stack.empty()) {
        const int id = stack.back();
        stack.pop_back();
        drop[static_cast<size_t>(id)] = true;
        const auto& n = original.node(id);
        if (!n.isLeaf()) {
            stack.push_back(n.positiveChild);
            stack.push_back(n.negativeChild);
        }
    }
    LockedSplits locked;
    for (size_t i = 0; i < original.nodes.size(); ++i) {
        const auto& n = original.nodes[i];
        if (n.locked && !n.isLeaf() && (drop[i] || n.id == nodeId)) {
            SplitCandidate c;
            c.component = n.component;
            c.positiveStates = n.positiveStates;
            locked[n.states] = c;
        }
    }
    Tree tree;
    std::vector<int> newId(original.nodes.size(), -1);
    for (size_t i = 0; i < original.nodes.size(); ++i)
        if (!drop[i]) {
            newId[i] = static_cast<int>(tree.nodes.size());
            tree.nodes.push_back(original.nodes[i]);
        }
    const int target = newId[static_cast<size_t>(nodeId)];
    for (auto& n : tree.nodes) {
        n.id = newId[static_cast<size_t>(n.id)];
        if (n.parent >= 0) n.parent = newId[static_cast<size_t>(n.parent)];
        if (n.isLeaf()) continue;
        if (n.id == target) {
            n.positiveChild = n.negativeChild = -1;
        } else {
            n.positiveChild = newId[static_cast<size_t>(n.positiveChild)];
            n.negativeChild = newId[static_cast<size_t>(n.negativeChild)];
        }
    }
    _nodesDone = 0;
    growFrom(tree, tree.nodes.size(), target, forced, locked);
    tree.renumber();
    return tree;
}

} // namespace snapid
