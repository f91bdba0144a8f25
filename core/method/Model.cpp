// SPDX-License-Identifier: Apache-2.0
#include "method/Model.h"

#include <stdexcept>
#include <string>

namespace snapid {

const FpcaFit& PhaseModel::fpcaOf(const TreeNode& node) const {
    if (node.fpca) return *node.fpca;
    if (node.component >= 0 && node.component < 6 && globalFpca[static_cast<size_t>(node.component)])
        return *globalFpca[static_cast<size_t>(node.component)];
    throw std::logic_error("phase " + std::string(phaseKey(phase)) + ", node " +
                           std::to_string(node.id) + ": no fPCA for its component");
}

const PhaseModel* Model::phase(Phase p) const {
    for (const auto& pm : phases)
        if (pm.phase == p) return &pm;
    return nullptr;
}

PhaseModel* Model::phase(Phase p) {
    for (auto& pm : phases)
        if (pm.phase == p) return &pm;
    return nullptr;
}

} // namespace snapid
