// SPDX-License-Identifier: Apache-2.0
// What changed between two models' trees (the deployed one and the one being edited), node by
// node, as lines of text for the tree editor's "changes" list.
#pragma once

#include "method/Model.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace snapid::widgets {

struct TreeNodeChange {
    enum class Kind { PhaseAdded, PhaseRemoved, NodeAdded, NodeRemoved, SplitChanged, AccuracyChanged,
                      SamplesChanged, LockChanged, TSpanChanged };
    Kind kind = Kind::SplitChanged;
    Phase phase = Phase::Assembly;
    int nodeId = -1;   ///< in the edited model (-1 for a removed node or phase)
    QString text;      ///< one line, translated
};

/// Nodes are matched by their state set, which is unique within a tree (every child holds a
/// strict subset of its parent's states), so renumbering alone is not a change. Accuracies
/// that differ by less than 1e-9 are equal.
std::vector<TreeNodeChange> diffModels(const Model& deployed, const Model& edited);

/// The changes as text lines.
QStringList diffText(const std::vector<TreeNodeChange>& changes);

/// "{2,3,4}"
QString stateSetText(const std::vector<int>& states);

/// "Fx {2} | {3,4}"
QString splitText(int component, const std::vector<int>& positive, const std::vector<int>& negative);

} // namespace snapid::widgets
