// SPDX-License-Identifier: Apache-2.0
#include "method/TreeBuilder.h"

#include "method/Channel.h"
#include "method/Error.h"
#include "method/Folds.h"
#include "method/KernelSvmSolver.h"
#include "method/NodeFolds.h"
#include "method/NodeSearch.h"
#include "method/SearchGuard.h"
#include "method/Parallel.h"
#include "method/SplitAccuracy.h"
#include "method/Svm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <set>
#include <string>

namespace snapid {

using namespace detail;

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

// Small-data fallbacks (method.md, "Small data"). With the settings' folds, every fold's fPCA is
// fitted on the node's trials less the largest fold (ceil(n / k): stratifiedFolds deals evenly)
// and needs more curves than scores; the leave-one-out accuracy needs n - 1 > p. A node whose
// folds leave fewer than two curves uses leave-one-out; one of two trials or fewer cannot be
// cross-validated and becomes a leaf. Data that trains with the settings as given is untouched.
TreeBuilder::NodePlan TreeBuilder::planNode(const std::vector<int>& rows) const {
    NodePlan plan;
    const int n = static_cast<int>(rows.size());
    if (n <= 2) {
        plan.leaf = true;
        return plan;
    }
    const int scopeSize = _settings.scope == FpcaScope::Node ? n : _data.trialCount();
    plan.loo = _settings.selection == Selection::LeaveOneOut;
    plan.folds = plan.loo ? n : std::clamp(_settings.folds, 2, n);
    const auto fewestFitCurves = [&] { return scopeSize - (n + plan.folds - 1) / plan.folds; };
    if (!plan.loo && fewestFitCurves() < 2) {
        plan.loo = true;
        plan.folds = n;
    }
    plan.maxComponents = std::min(fewestFitCurves() - 1, scopeSize - 2);
    return plan;
}

TrainingSettings TreeBuilder::plannedSettings(const NodePlan& plan) const {
    TrainingSettings s = _settings;
    s.fpca.components = std::min(s.fpca.components, std::max(1, plan.maxComponents));
    return s;
}

std::vector<int> TreeBuilder::foldAssignment(const std::vector<int>& rows, const NodePlan& plan,
                                             uint64_t seed) const {
    if (plan.loo) {
        std::vector<int> foldOf(rows.size());
        std::iota(foldOf.begin(), foldOf.end(), 0);
        return foldOf;
    }
    std::vector<int> classes;
    for (int r : rows) classes.push_back(_data.states[static_cast<size_t>(r)]);
    return stratifiedFolds(classes, plan.folds, seed);
}

void TreeBuilder::warnAboutPlan(const TreeNode& node, const NodePlan& plan) {
    const std::string at = where(_data.phase, node.id) + ": " + std::to_string(node.sampleCount()) + " trials: ";
    if (plan.loo && _settings.selection == Selection::KFold)
        _warnings.push_back(at + "leave-one-out instead of " + std::to_string(_settings.folds) + " folds");
    else if (!plan.loo && plan.folds < _settings.folds)
        _warnings.push_back(at + std::to_string(plan.folds) + " folds instead of " + std::to_string(_settings.folds));
    if (plan.maxComponents < _settings.fpca.components)
        _warnings.push_back(at + std::to_string(plan.maxComponents) + " fPCA score" +
                            (plan.maxComponents == 1 ? "" : "s") + " instead of " +
                            std::to_string(_settings.fpca.components));
}

// A node of one or two trials (and two states) becomes a leaf of its state with the most trials
// (ties: the lower number); the other states leave this node and its ancestors (their sides and
// candidate splits), so the tree stays consistent and never names a state it cannot reach.
void TreeBuilder::collapseToLeaf(Tree& tree, size_t idx, const std::vector<int>& rows) {
    TreeNode& node = tree.nodes[idx];
    std::map<int, int> count;
    for (int r : rows) ++count[_data.states[static_cast<size_t>(r)]];
    int keep = node.states.front();
    for (int s : node.states)
        if (count[s] > count[keep]) keep = s;
    std::vector<int> dropped;
    for (int s : node.states)
        if (s != keep) dropped.push_back(s);
    const auto strip = [&](std::vector<int>& v) {
        v.erase(std::remove_if(v.begin(), v.end(), [&](int s) {
                    return std::find(dropped.begin(), dropped.end(), s) != dropped.end();
                }), v.end());
    };
    std::string droppedText;
    for (int s : dropped) droppedText += (droppedText.empty() ? "" : ", ") + std::to_string(s);
    _warnings.push_back(where(_data.phase, node.id) + ": " + std::to_string(rows.size()) +
                        " trial(s) are too few to cross-validate a split: a leaf of state " +
                        std::to_string(keep) + "; state(s) " + droppedText +
                        " cannot be identified by this tree");
    node.states = {keep};
    for (int a = node.parent; a >= 0; a = tree.nodes[static_cast<size_t>(a)].parent) {
        TreeNode& an = tree.nodes[static_cast<size_t>(a)];
        strip(an.states);
        strip(an.positiveStates);
        strip(an.negativeStates);
        std::vector<SplitCandidate> kept;
        for (SplitCandidate c : an.candidates) {
            strip(c.positiveStates);
            const bool empty = c.positiveStates.empty() || c.positiveStates.size() == an.states.size();
            const bool repeated = std::any_of(kept.begin(), kept.end(), [&](const SplitCandidate& k) {
                return k.component == c.component && k.positiveStates == c.positiveStates;
            });
            if (!empty && !repeated) kept.push_back(std::move(c));
        }
        an.candidates = std::move(kept);
    }
}

// The search at a node: the pool's splits at every grid point on the node's selection folds; the
// best one becomes `best` and the returned settings carry its p, C and gamma. With recordTable,
// the node's best eq. (1) per point of the full grid (and its trials' shares) is kept for the
// per-tree choice. With search.fold_repeats > 1 the scores are averaged over that many fold
// splits, the first the split ranking's, the others of seeds derived from it.
TrainingSettings TreeBuilder::searchNode(const std::vector<int>& rows, const NodePlan& plan, int nodeId,
                                         const std::vector<SplitCandidate>& pool, bool recordTable,
                                         SplitCandidate& best) {
    TrainingSettings settings = plannedSettings(plan);
    std::vector<int> states;
    for (int r : rows) states.push_back(_data.states[static_cast<size_t>(r)]);
    std::sort(states.begin(), states.end());
    states.erase(std::unique(states.begin(), states.end()), states.end());
    const uint64_t seed = _settings.seed ^ (stateMask(states) * 0x9E3779B97F4A7C15ull);
    const NodeContext ctx{_data, settings, _control, rows, nodeId};
    const SearchGrid grid = searchGrid(_settings, plan.maxComponents);
    const int repeats = plan.loo ? 1 : std::max(1, _settings.searchFoldRepeats); // leave-one-out is one split
    // Only the one-standard-error guards read the trials' shares.
    const bool wantShares = recordTable && (_settings.searchGuard == SearchGuard::OneSe ||
                                            _settings.searchGuard == SearchGuard::OneSeScores);
    GridShares shares;
    const auto scores = scoreGridRepeated(
        ctx,
        [&](int r) { // the split ranking's folds first, then seeds derived from its seed
            return foldAssignment(rows, plan, r == 0 ? seed : seed + 0xD1B54A32D192ED03ull * static_cast<uint64_t>(r));
        },
        repeats, plan.folds, pool, grid, wantShares ? &shares : nullptr);
    const SearchChoice choice = bestOfGrid(scores);
    best = scores[choice.candidate][choice.point];
    const ClassifierSetting chosen = grid.at(choice.point);
    settings.fpca.components = chosen.components;
    settings.svm.C = chosen.C;
    settings.svm.gamma = chosen.gamma;
    settings.svm.gridSearch = false;
    if (recordTable) {
        // The node's scores on the full grid (a p above the node's limit counts as its limit),
        // best over the pool, for the per-tree choice.
        const SearchGrid full = searchGrid(_settings, std::numeric_limits<int>::max());
        const size_t perP = full.C.size() * full.gamma.size();
        detail::NodeGridTable table{rows, std::vector<SplitCandidate>(full.size()),
                                    std::vector<std::vector<double>>(full.size())};
        for (size_t i = 0; i < full.size(); ++i) {
            const int p = std::min(full.at(i).components, grid.components.back());
            const size_t pi = static_cast<size_t>(std::find(grid.components.begin(), grid.components.end(), p) -
                                                  grid.components.begin());
            for (size_t c = 0; c < scores.size(); ++c)
                if (betterCandidate(scores[c][pi * perP + i % perP], table.scores[i])) {
                    table.scores[i] = scores[c][pi * perP + i % perP];
                    if (wantShares) table.shares[i] = shares[c][pi * perP + i % perP];
                }
        }
        _gridTables[nodeId] = std::move(table);
    }
    return settings;
}

detail::TreePointChoice TreeBuilder::treePointChoice() const {
    std::vector<detail::NodeGridTable> tables;
    for (const auto& [id, table] : _gridTables) tables.push_back(table);
    return chooseTreePoint(tables, searchGrid(_settings, std::numeric_limits<int>::max()), _settings.searchGuard,
                           static_cast<size_t>(_data.trialCount()));
}

std::optional<ClassifierSetting> TreeBuilder::bestTreeSetting() const {
    if (_gridTables.empty()) return std::nullopt;
    return searchGrid(_settings, std::numeric_limits<int>::max()).at(treePointChoice().best);
}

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

    const NodePlan plan = planNode(rows);
    if (plan.leaf) return {};
    const TrainingSettings settings = plannedSettings(plan);
    const NodeContext ctx{_data, settings, _control, rows, nodeId};
    const uint64_t seed = _settings.seed ^ (stateMask(states) * 0x9E3779B97F4A7C15ull);
    const std::vector<int> foldOf = foldAssignment(rows, plan, seed);
    const auto folds = prepareFolds(ctx, foldOf, plan.folds, components);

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
    const NodePlan plan = planNode(rows);
    if (plan.leaf)
        throw DataError(where(_data.phase, node.id) + ": " + std::to_string(rows.size()) +
                        " trial(s) are too few to cross-validate a split");
    warnAboutPlan(node, plan);
    std::vector<SplitCandidate> ranked = rankCandidates(rows, effective, node.id);
    if (ranked.empty())
        throw DataError(where(_data.phase, node.id) + ": no candidate split matches the request");
    SplitCandidate best = ranked.front();
    const bool free = !forced.component && !forced.positiveStates && !keep;
    TrainingSettings ns = plannedSettings(plan); // the node's settings: planned, then searched
    if (_settings.search && _deferClassifiers) {
        // Per tree: the ranked split stays; its scores on the grid feed the tree's one setting,
        // and the classifier is fitted with that setting once the tree has grown.
        SplitCandidate searched;
        searchNode(rows, plan, node.id, {ranked.front()}, true, searched);
    } else if (_settings.search) {
        const size_t pool = free ? static_cast<size_t>(std::max(1, _settings.searchCandidates)) : 1;
        ns = searchNode(rows, plan, node.id, {ranked.begin(), ranked.begin() + std::min(pool, ranked.size())},
                        false, best);
    }
    if (free) {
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
    if (!_deferClassifiers) fitClassifier(node, rows, node.positiveStates, plan, ns, best);
}

// The node's classifier for its split: fPCA on the node's curves (or the phase's), SVM with
// Platt, and its leave-one-out accuracy (Table 1) under the node's settings `ns`.
void TreeBuilder::fitClassifier(TreeNode& node, const std::vector<int>& rows, const std::vector<int>& positive,
                                const NodePlan& plan, const TrainingSettings& ns, const SplitCandidate& best) {
    const int j = node.component;
    const auto labels = labelsFor(_data, rows, positive);
    const auto& curves = _data.curves[static_cast<size_t>(j)];
    const Eigen::MatrixXd nodeCurves = selectRows(curves, rows);
    FpcaFit fit;
    if (ns.scope == FpcaScope::Node) {
        fit = fitFpca(nodeCurves, _data.dtSeconds, ns.fpca);
        node.fpca = fit;
    } else {
        fit = *_globalFpca[static_cast<size_t>(j)];
        node.fpca.reset();
    }
    const uint64_t seed = _settings.seed ^ (stateMask(node.states) * 0x9E3779B97F4A7C15ull);
    node.classifier = trainProbabilisticSvm(fit.scoresOfRows(nodeCurves), labels, ns.svm, seed);
    node.classifier.sigmoid = increasingSigmoid(node.classifier.sigmoid, labels);

    // The node's reported accuracy is always leave-one-out (the paper's Table 1).
    if (plan.loo || !_nodeAccuracy) {
        node.looAccuracy = best.eq1;
        node.looBalancedAccuracy = best.balanced;
    } else {
        const NodeContext ctx{_data, ns, _control, rows, node.id};
        std::vector<int> foldOf(rows.size());
        std::iota(foldOf.begin(), foldOf.end(), 0);
        std::vector<double> fullAlpha;
        const bool twoClasses = std::count(labels.begin(), labels.end(), 1) > 0 &&
                                std::count(labels.begin(), labels.end(), -1) > 0;
        if (!ns.svm.gridSearch && twoClasses) {
            // The node's own problem on all rows, in the space of the final classifier, seeds
            // every leave-one-out fold.
            const Eigen::MatrixXd X = node.classifier.standardiser.applyRows(fit.scoresOfRows(nodeCurves));
            KernelSvmWorkspace work;
            fullAlpha = solveKernelSvm(rbfKernelMatrix(X, X, ns.svm.gamma), labels, ns.svm.C, work).alpha;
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
        if (!isForced && !keep && planNode(rows).leaf) {
            collapseToLeaf(tree, idx, rows);
            return;
        }
        splitNode(tree.nodes[idx], rows, isForced ? forced : ForcedSplit{}, keep);
        if (keep) tree.nodes[idx].locked = true;
        _grown.push_back({idx, rows, tree.nodes[idx].positiveStates});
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

Tree TreeBuilder::build() { return grow({}); }

Tree TreeBuilder::buildWithSplits(const std::vector<TreeNode>& splits) {
    LockedSplits locked;
    for (const TreeNode& n : splits)
        if (!n.isLeaf()) {
            SplitCandidate c;
            c.component = n.component;
            c.positiveStates = n.positiveStates;
            locked[n.states] = c;
        }
    return grow(locked);
}

Tree TreeBuilder::grow(const LockedSplits& locked) {
    Tree tree;
    std::vector<int> all(static_cast<size_t>(_data.trialCount()));
    std::iota(all.begin(), all.end(), 0);
    tree.nodes.push_back(makeNode(0, -1, all));
    _nodesDone = 0;
    _warnings.clear();
    _gridTables.clear();
    _treeSetting.reset();
    _grown.clear();
    _deferClassifiers = _settings.search && _settings.searchScope == SearchScope::Tree;
    growFrom(tree, 0, -1, {}, locked);
    if (_deferClassifiers) {
        _deferClassifiers = false;
        if (!_gridTables.empty()) {
            _treeSetting = searchGrid(_settings, std::numeric_limits<int>::max()).at(treePointChoice().chosen);
            fitTreeSetting(tree);
        }
    }
    return tree;
}

// Per tree: every node grown since the last reset gets its classifier fitted with the tree's one
// setting (p limited by the node's plan), its selection accuracy the grid's at that setting.
void TreeBuilder::fitTreeSetting(Tree& tree) {
    const SearchGrid full = searchGrid(_settings, std::numeric_limits<int>::max());
    size_t chosen = 0;
    while (chosen + 1 < full.size() && !(full.at(chosen).components == _treeSetting->components &&
                                         full.at(chosen).C == _treeSetting->C &&
                                         full.at(chosen).gamma == _treeSetting->gamma))
        ++chosen;
    // Each node is fitted on the trials and sides it was split with: a descendant that became a
    // leaf may since have removed a state from its sides (collapseToLeaf).
    for (const GrownSplit& grown : _grown) {
        TreeNode& node = tree.nodes[grown.node];
        const NodePlan plan = planNode(grown.rows);
        TrainingSettings ns = plannedSettings(plan);
        ns.fpca.components = std::min(_treeSetting->components, std::max(1, plan.maxComponents));
        ns.svm.C = _treeSetting->C;
        ns.svm.gamma = _treeSetting->gamma;
        ns.svm.gridSearch = false;
        SplitCandidate best;
        if (auto it = _gridTables.find(node.id); it != _gridTables.end() && chosen < it->second.scores.size())
            best = it->second.scores[chosen];
        node.selectionAccuracy = best.eq1;
        fitClassifier(node, grown.rows, grown.positive, plan, ns, best);
    }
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
    _grown.clear();
    _gridTables.clear();
    // Per tree: the regrown nodes take the setting the tree's classifiers already share (the
    // root's, whose p no small-data limit lowers).
    _deferClassifiers = _settings.search && _settings.searchScope == SearchScope::Tree &&
                        !original.root().isLeaf();
    if (_deferClassifiers) {
        const TreeNode& root = original.root();
        const int p = root.fpca ? root.fpca->componentCount() : _settings.fpca.components;
        _treeSetting = ClassifierSetting{p, root.classifier.svm.C, root.classifier.svm.gamma};
    }
    growFrom(tree, tree.nodes.size(), target, forced, locked);
    if (_deferClassifiers) {
        _deferClassifiers = false;
        fitTreeSetting(tree);
    }
    tree.renumber();
    return tree;
}

} // namespace snapid
