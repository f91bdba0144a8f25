// Algorithm 1: grows the decision tree of one phase, choosing each node's component and split.
#pragma once

#include "method/Phase.h"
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

    /// Retrains the subtree under `nodeId` (the node itself with `forced` applied, when given);
    /// locked descendants keep their split. Returns the whole tree, renumbered breadth-first.
    Tree rebuildSubtree(const Tree& tree, int nodeId, const ForcedSplit& forced = {});

    /// Ranked candidates of a node holding `sampleRows` (rows of the data), as the selection
    /// scheme scores them; with `forced`, only those that match.
    std::vector<SplitCandidate> rankCandidates(const std::vector<int>& sampleRows,
                                               const ForcedSplit& forced = {}, int nodeId = 0);

private:
    using LockedSplits = std::map<std::vector<int>, SplitCandidate>;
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
};

} // namespace snapid
