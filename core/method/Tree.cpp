// SPDX-License-Identifier: Apache-2.0
#include "method/Tree.h"

#include <deque>
#include <stdexcept>

namespace snapid {

int Tree::internalNodeCount() const {
    int n = 0;
    for (const auto& node : nodes)
        if (!node.isLeaf()) ++n;
    return n;
}

std::vector<const TreeNode*> Tree::internalNodes() const {
    std::vector<const TreeNode*> out;
    for (const auto& node : nodes)
        if (!node.isLeaf()) out.push_back(&node);
    return out;
}

void Tree::renumber() {
    if (nodes.empty()) return;
    // Algorithm 1 numbers nodes in the order it processes them (breadth-first, positive child
    // first), so a breadth-first walk from the root reproduces its ids.
    std::vector<TreeNode> ordered;
    ordered.reserve(nodes.size());
    std::vector<int> newId(nodes.size(), -1);
    std::deque<int> queue{0};
    while (!queue.empty()) {
        const int old = queue.front();
        queue.pop_front();
        if (old < 0 || old >= static_cast<int>(nodes.size()) || newId[static_cast<size_t>(old)] >= 0)
            throw std::logic_error("tree links are broken at node " + std::to_string(old));
        newId[static_cast<size_t>(old)] = static_cast<int>(ordered.size());
        ordered.push_back(nodes[static_cast<size_t>(old)]);
        const auto& n = nodes[static_cast<size_t>(old)];
        if (!n.isLeaf()) {
            queue.push_back(n.positiveChild);
            queue.push_back(n.negativeChild);
        }
    }
    for (auto& n : ordered) {
        if (n.parent >= 0) n.parent = newId[static_cast<size_t>(n.parent)];
        if (!n.isLeaf()) {
            n.positiveChild = newId[static_cast<size_t>(n.positiveChild)];
            n.negativeChild = newId[static_cast<size_t>(n.negativeChild)];
        }
    }
    for (size_t i = 0; i < ordered.size(); ++i) ordered[i].id = static_cast<int>(i);
    nodes = std::move(ordered);
}

} // namespace snapid
