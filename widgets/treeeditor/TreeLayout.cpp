// SPDX-License-Identifier: Apache-2.0
#include "treeeditor/TreeLayout.h"

#include <algorithm>
#include <limits>

namespace snapid::widgets {

const TreeLayoutNode* TreeLayout::find(int id) const {
    for (const auto& n : nodes)
        if (n.id == id) return &n;
    return nullptr;
}

namespace {

// The left and right edge of a subtree at each depth below its root, relative to the root's centre.
struct Contour {
    std::vector<double> left;
    std::vector<double> right;
};

struct Layouter {
    const Tree& tree;
    const std::set<int>& folded;
    double boxWidth;
    double gap;
    std::vector<double> offsetFromParent; // per node id
    std::vector<bool> visible;

    bool drawnAsLeaf(const TreeNode& n) const { return n.isLeaf() || folded.count(n.id) != 0; }

    // Post-order: each subtree is laid out alone, then the right one is placed as close to the
    // left one as their contours allow at every common depth (Reingold & Tilford 1981).
    Contour layout(int id) {
        visible[static_cast<size_t>(id)] = true;
        const TreeNode& n = tree.node(id);
        Contour c{{-boxWidth / 2}, {boxWidth / 2}};
        if (drawnAsLeaf(n)) return c;
        const Contour a = layout(n.positiveChild);
        const Contour b = layout(n.negativeChild);
        double separation = boxWidth + gap;
        const size_t common = std::min(a.right.size(), b.left.size());
        for (size_t d = 0; d < common; ++d) separation = std::max(separation, a.right[d] - b.left[d] + gap);
        offsetFromParent[static_cast<size_t>(n.positiveChild)] = -separation / 2;
        offsetFromParent[static_cast<size_t>(n.negativeChild)] = separation / 2;
        const size_t depth = std::max(a.left.size(), b.left.size());
        for (size_t d = 0; d < depth; ++d) {
            const bool inA = d < a.left.size();
            const bool inB = d < b.left.size();
            c.left.push_back(inA ? a.left[d] - separation / 2 : b.left[d] + separation / 2);
            c.right.push_back(inB ? b.right[d] + separation / 2 : a.right[d] - separation / 2);
        }
        return c;
    }
};

} // namespace

TreeLayout layoutTree(const Tree& tree, const std::set<int>& foldedIds, double boxWidth, double gap) {
    TreeLayout out;
    if (tree.nodes.empty()) return out;
    Layouter l{tree, foldedIds, boxWidth, gap, std::vector<double>(tree.nodes.size(), 0.0),
               std::vector<bool>(tree.nodes.size(), false)};
    l.layout(0);

    // Absolute positions: nodes are in breadth-first id order, so a parent precedes its children.
    std::vector<double> x(tree.nodes.size(), 0.0);
    std::vector<int> depth(tree.nodes.size(), 0);
    double minLeft = std::numeric_limits<double>::max();
    double maxRight = std::numeric_limits<double>::lowest();
    for (const auto& n : tree.nodes) {
        const auto i = static_cast<size_t>(n.id);
        if (!l.visible[i]) continue;
        if (n.parent >= 0) {
            x[i] = x[static_cast<size_t>(n.parent)] + l.offsetFromParent[i];
            depth[i] = depth[static_cast<size_t>(n.parent)] + 1;
        }
        minLeft = std::min(minLeft, x[i] - boxWidth / 2);
        maxRight = std::max(maxRight, x[i] + boxWidth / 2);
    }
    for (const auto& n : tree.nodes) {
        const auto i = static_cast<size_t>(n.id);
        if (!l.visible[i]) continue;
        TreeLayoutNode ln;
        ln.id = n.id;
        ln.depth = depth[i];
        ln.x = x[i] - minLeft;
        ln.folded = !n.isLeaf() && foldedIds.count(n.id) != 0;
        if (ln.folded) {
            std::vector<int> stack{n.positiveChild, n.negativeChild};
            while (!stack.empty()) {
                const TreeNode& d = tree.node(stack.back());
                stack.pop_back();
                ++ln.hiddenCount;
                if (!d.isLeaf()) {
                    stack.push_back(d.positiveChild);
                    stack.push_back(d.negativeChild);
                }
            }
        }
        out.depthCount = std::max(out.depthCount, ln.depth + 1);
        out.nodes.push_back(ln);
    }
    out.width = maxRight - minLeft;
    return out;
}

} // namespace snapid::widgets
