// SPDX-License-Identifier: Apache-2.0
// A tidy layout of a binary decision tree (Reingold-Tilford): children below their parent, the
// parent centred over its two children, subtrees pushed apart only as far as their contours need.
#pragma once

#include "method/Tree.h"

#include <set>
#include <vector>

namespace snapid::widgets {

struct TreeLayoutNode {
    int id = 0;
    int depth = 0;
    double x = 0.0;     ///< centre of the node's box, >= boxWidth / 2
    bool folded = false; ///< drawn as a leaf: its subtree is hidden
    int hiddenCount = 0; ///< nodes hidden under a folded node
};

struct TreeLayout {
    std::vector<TreeLayoutNode> nodes; ///< the visible nodes, in id order
    double width = 0.0;                ///< from the leftmost box edge (0) to the rightmost
    int depthCount = 0;

    const TreeLayoutNode* find(int id) const;
};

/// Lays out the nodes reachable from the root without passing a folded node. Boxes are
/// `boxWidth` wide; boxes at one depth are at least `gap` apart.
TreeLayout layoutTree(const Tree& tree, const std::set<int>& foldedIds, double boxWidth, double gap);

} // namespace snapid::widgets
