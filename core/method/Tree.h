// SPDX-License-Identifier: Apache-2.0
// The decision tree of one phase (Algorithm 1): nodes, their splits, classifiers and accuracies.
#pragma once

#include "method/Fpca.h"
#include "method/Svm.h"

#include <optional>
#include <string>
#include <vector>

namespace snapid {

/// One candidate split of a node: component j and the states C on the positive side.
struct SplitCandidate {
    int component = -1;
    std::vector<int> positiveStates; ///< C (sorted); the rest go to the negative side
    double eq1 = 0.0;                ///< eq. (1) on held-out samples of the selection scheme
    double balanced = 0.0;           ///< hard balanced accuracy beside it
};

struct TreeNode {
    int id = 0;
    int parent = -1;
    std::vector<int> states;             ///< sorted; one state makes a leaf
    std::vector<std::string> trialIds;   ///< training trials that reached this node

    // Internal nodes only.
    int component = -1;                  ///< 0..5, Fx Fy Fz Tx Ty Tz
    std::vector<int> positiveStates;     ///< C: the first child's states (decision value > 0)
    std::vector<int> negativeStates;     ///< the rest: the second child's states
    int positiveChild = -1;
    int negativeChild = -1;
    std::optional<FpcaFit> fpca;         ///< the node's own fPCA (scope node)
    ProbabilisticSvm classifier;
    double looAccuracy = 0.0;            ///< eq. (1), leave-one-out (the paper's Table 1)
    double looBalancedAccuracy = 0.0;    ///< hard balanced accuracy, leave-one-out
    double selectionAccuracy = 0.0;      ///< eq. (1) of the selection scheme for the chosen split
    std::vector<SplitCandidate> candidates; ///< ranked, best first (the chosen one included)
    bool locked = false;                 ///< retraining keeps this node's split

    bool isLeaf() const { return states.size() == 1; }
    int leafState() const { return states.size() == 1 ? states.front() : 0; }
    int sampleCount() const { return static_cast<int>(trialIds.size()); }
};

/// Nodes in breadth-first id order: nodes[i].id == i, root 0, children of a node are
/// max_id + 1 and max_id + 2 at the time it is split (Algorithm 1).
struct Tree {
    std::vector<TreeNode> nodes;

    const TreeNode& root() const { return nodes.front(); }
    const TreeNode& node(int id) const { return nodes.at(static_cast<size_t>(id)); }
    int internalNodeCount() const;
    /// The internal nodes in id order (the paper's Table 1 numbers them 1, 2, ... this way).
    std::vector<const TreeNode*> internalNodes() const;
    /// Re-numbers the nodes breadth-first from the root (after an edit), keeping their order
    /// among siblings, and updates parent and child links.
    void renumber();
};

} // namespace snapid
