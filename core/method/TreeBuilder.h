// SPDX-License-Identifier: Apache-2.0
// Algorithm 1: grows the decision tree of one phase, choosing each node's component and split.
#pragma once

#include "method/Phase.h"
#include "method/SearchGuard.h"
#include "method/Tree.h"
#include "method/TrainingSettings.h"

#include <Eigen/Core>

#include <array>
#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace snapid {

/// The labelled curves of one phase, resampled onto the phase's grid.
struct PhaseTrainingData {
    Phase phase = Phase::Assembly;
    double dtSeconds = 0.01;
    std::vector<std::string> trialIds;
    std::vector<int> states;                 ///< 1..9, one per trial
    std::array<Eigen::MatrixXd, 6> curves;   ///< per component: trials x grid points

    int trialCount() const { return static_cast<int>(states.size()); }
};

struct TrainingProgress {
    Phase phase = Phase::Assembly;
    int nodeId = 0;
    int candidatesDone = 0;
    int candidatesTotal = 0;
    int nodesDone = 0;        ///< internal nodes finished in this phase
};

/// Progress and cancellation of long training work. The progress callback is called from
/// worker threads (serialised, never concurrently) and must be cheap.
struct TrainingControl {
    std::function<void(const TrainingProgress&)> onProgress;
    const std::atomic<bool>* cancel = nullptr;
    int threads = 0;          ///< 0: all cores; results are identical for any count
};

/// A split imposed on a node by the tree editor.
struct ForcedSplit {
    std::optional<int> component;                  ///< only this component
    std::optional<std::vector<int>> positiveStates; ///< exactly this C on the positive side
};

class TreeBuilder {
public:
    TreeBuilder(const PhaseTrainingData& data, const TrainingSettings& settings,
                const TrainingControl& control = {});

    /// Scope global: the phase's fPCA per component fitted on all trials (empty for scope node).
    const std::array<std::optional<FpcaFit>, 6>& globalFpca() const { return _globalFpca; }

    /// Algorithm 1 from the root holding every state present.
    Tree build();

    /// build() with the splits of `splits` imposed: a node whose state set is that of one of
    /// `splits` (internal nodes) gets its component and positive side, the others grow as in
    /// build(); the classifiers (and, with the search, their settings) are chosen on these trials
    /// as build() chooses them. The out-of-fold trees of an edited tree (EditRecalibration.h).
    Tree buildWithSplits(const std::vector<TreeNode>& splits);

    /// Retrains the subtree under `nodeId` (the node itself with `forced` applied, when given);
    /// locked descendants keep their split. Returns the whole tree, renumbered breadth-first.
    Tree rebuildSubtree(const Tree& tree, int nodeId, const ForcedSplit& forced = {});

    /// Ranked candidates of a node holding `sampleRows` (rows of the data), as the selection
    /// scheme scores them; with `forced`, only those that match.
    std::vector<SplitCandidate> rankCandidates(const std::vector<int>& sampleRows,
                                               const ForcedSplit& forced = {}, int nodeId = 0);

    /// What the small-data fallbacks did (method.md, "Small data"), one line per node and fact,
    /// e.g. "phase probe_px, node 5: 3 trials: 1 fPCA score instead of 2". Cleared by build().
    const std::vector<std::string>& warnings() const { return _warnings; }

    /// Whether each node's leave-one-out accuracy (Table 1) is computed (default); without it a
    /// node reports its selection accuracy there (for trees that are only walked, e.g. the
    /// outer folds of the held-out estimate).
    void setNodeAccuracy(bool on) { _nodeAccuracy = on; }

    /// With settings.search: the one (p, C, gamma) that maximises the held-out eq. (1) of the
    /// last build's searched nodes, weighted by their trial counts (the per-tree search's best
    /// point; the tree's setting unless search.guard stepped back to a simpler one).
    std::optional<ClassifierSetting> bestTreeSetting() const;

    /// The setting the last build() chose for the whole tree (search per tree), else empty.
    const std::optional<ClassifierSetting>& treeSetting() const { return _treeSetting; }

private:
    using LockedSplits = std::map<std::vector<int>, SplitCandidate>;
    /// How a node is cross-validated with the trials it has (small-data fallbacks).
    struct NodePlan {
        bool leaf = false;      ///< too few trials to cross-validate any split
        bool loo = false;       ///< leave-one-out folds
        int folds = 0;
        int maxComponents = 0;  ///< the largest p every fold's fPCA (and the final one) allows
    };
    Tree grow(const LockedSplits& locked);
    NodePlan planNode(const std::vector<int>& rows) const;
    TrainingSettings plannedSettings(const NodePlan& plan) const;
    std::vector<int> foldAssignment(const std::vector<int>& rows, const NodePlan& plan, uint64_t seed) const;
    void warnAboutPlan(const TreeNode& node, const NodePlan& plan);
    void collapseToLeaf(Tree& tree, size_t idx, const std::vector<int>& rows);
    TrainingSettings searchNode(const std::vector<int>& rows, const NodePlan& plan, int nodeId,
                                const std::vector<SplitCandidate>& pool, bool recordTable,
                                SplitCandidate& best);
    void fitClassifier(TreeNode& node, const std::vector<int>& rows, const std::vector<int>& positive,
                       const NodePlan& plan, const TrainingSettings& ns, const SplitCandidate& best);
    void fitTreeSetting(Tree& tree);
    TreeNode makeNode(int id, int parent, const std::vector<int>& rows) const;
    void splitNode(TreeNode& node, const std::vector<int>& rows, const ForcedSplit& forced,
                   const std::optional<SplitCandidate>& keep);
    void growFrom(Tree& tree, size_t first, int forcedNode, const ForcedSplit& forced,
                  const LockedSplits& locked);

    const PhaseTrainingData& _data;
    TrainingSettings _settings;
    TrainingControl _control;
    std::array<std::optional<FpcaFit>, 6> _globalFpca;
    int _nodesDone = 0;
    bool _nodeAccuracy = true;
    std::vector<std::string> _warnings;
    /// Per searched node (by id): its trials and its best split's scores (and the trials' shares
    /// of them) at each point of the full grid.
    std::map<int, detail::NodeGridTable> _gridTables;
    detail::TreePointChoice treePointChoice() const;
    bool _deferClassifiers = false; ///< per-tree build: classifiers wait for the tree's setting
    std::optional<ClassifierSetting> _treeSetting;
    struct GrownSplit {
        size_t node;
        std::vector<int> rows;     ///< the trials it was split with
        std::vector<int> positive; ///< its positive side then
    };
    std::vector<GrownSplit> _grown; ///< nodes split since build() or rebuildSubtree() began
};

} // namespace snapid
