// SPDX-License-Identifier: Apache-2.0
#include "treeeditor/TreeDiff.h"

#include "common/PhaseText.h"

#include "method/Channel.h"

#include <QCoreApplication>

#include <cmath>
#include <map>

namespace snapid::widgets {

namespace {

// The translation context of these free functions; lupdate reads it from the macro.
struct TreeDiffText {
    Q_DECLARE_TR_FUNCTIONS(snapid::widgets::TreeDiff)
};

QString percent(double v, int decimals) { return QString::number(100.0 * v, 'f', decimals) + QStringLiteral(" %"); }

QString nodeName(const TreeNode& n) {
    return QStringLiteral("#%1 %2").arg(n.id).arg(stateSetText(n.states));
}

QString nodeSplit(const TreeNode& n) {
    return n.isLeaf() ? TreeDiffText::tr("leaf")
                      : splitText(n.component, n.positiveStates, n.negativeStates);
}

/// The split and accuracy changes of split node `n` against `o` (named `name`).
void appendSplitChanges(std::vector<TreeNodeChange>& out, Phase phase, const QString& key, const QString& name,
                        const TreeNode& o, const TreeNode& n) {
    using Kind = TreeNodeChange::Kind;
    if (o.component != n.component || o.positiveStates != n.positiveStates)
        out.push_back({Kind::SplitChanged, phase, n.id,
                       TreeDiffText::tr("%1 %2: split %3 \u2192 %4")
                           .arg(key, name, nodeSplit(o), nodeSplit(n))});
    if (std::abs(o.looAccuracy - n.looAccuracy) > 1e-9) {
        // Enough decimals that the two numbers differ on screen.
        int decimals = 1;
        while (decimals < 6 && percent(o.looAccuracy, decimals) == percent(n.looAccuracy, decimals)) ++decimals;
        out.push_back({Kind::AccuracyChanged, phase, n.id,
                       TreeDiffText::tr("%1 %2: LOO eq. (1) %3 \u2192 %4")
                           .arg(key, name, percent(o.looAccuracy, decimals),
                                percent(n.looAccuracy, decimals))});
    }
}

/// The changes of node `n` (edited) against `o`, the deployed node with the same states.
void appendNodeChanges(std::vector<TreeNodeChange>& out, Phase phase, const QString& key, const TreeNode& o,
                       const TreeNode& n) {
    using Kind = TreeNodeChange::Kind;
    const QString name =
        nodeName(n) + (o.id != n.id ? TreeDiffText::tr(" (was #%1)").arg(o.id) : QString());
    // A leaf has only its trials to change; a split node's split and accuracy come first.
    if (!n.isLeaf()) appendSplitChanges(out, phase, key, name, o, n);
    if (o.sampleCount() != n.sampleCount())
        out.push_back({Kind::SamplesChanged, phase, n.id,
                       TreeDiffText::tr("%1 %2: n %3 \u2192 %4")
                           .arg(key, name)
                           .arg(o.sampleCount())
                           .arg(n.sampleCount())});
    if (!n.isLeaf() && o.locked != n.locked)
        out.push_back({Kind::LockChanged, phase, n.id,
                       n.locked ? TreeDiffText::tr("%1 %2: locked").arg(key, name)
                                : TreeDiffText::tr("%1 %2: unlocked").arg(key, name)});
}

} // namespace

QString stateSetText(const std::vector<int>& states) {
    QStringList parts;
    for (int s : states) parts << QString::number(s);
    return QLatin1Char('{') + parts.join(QLatin1Char(',')) + QLatin1Char('}');
}

QString splitText(int component, const std::vector<int>& positive, const std::vector<int>& negative) {
    return QStringLiteral("%1 %2 | %3")
        .arg(QString::fromUtf8(channelInfo(component).label.data(),
                               static_cast<qsizetype>(channelInfo(component).label.size())),
             stateSetText(positive), stateSetText(negative));
}

std::vector<TreeNodeChange> diffModels(const Model& deployed, const Model& edited) {
    std::vector<TreeNodeChange> out;
    using Kind = TreeNodeChange::Kind;
    for (Phase phase : kAllPhases) {
        const PhaseModel* a = deployed.phase(phase);
        const PhaseModel* b = edited.phase(phase);
        const QString key = phaseLabelText(phase);
        if (!a && !b) continue;
        if (!a) {
            out.push_back(
                {Kind::PhaseAdded, phase, -1, TreeDiffText::tr("%1: tree added").arg(key)});
            continue;
        }
        if (!b) {
            out.push_back(
                {Kind::PhaseRemoved, phase, -1, TreeDiffText::tr("%1: tree removed").arg(key)});
            continue;
        }
        if (std::abs(a->tSpanSeconds - b->tSpanSeconds) > 1e-12)
            out.push_back({Kind::TSpanChanged, phase, -1,
                           TreeDiffText::tr("%1: t_span %2 s \u2192 %3 s")
                               .arg(key)
                               .arg(a->tSpanSeconds, 0, 'f', 2)
                               .arg(b->tSpanSeconds, 0, 'f', 2)});
        std::map<std::vector<int>, const TreeNode*> before;
        for (const auto& n : a->tree.nodes) before[n.states] = &n;
        std::map<std::vector<int>, const TreeNode*> after;
        for (const auto& n : b->tree.nodes) after[n.states] = &n;

        for (const auto& n : b->tree.nodes) {
            const auto it = before.find(n.states);
            if (it == before.end()) {
                out.push_back(
                    {Kind::NodeAdded, phase, n.id,
                     TreeDiffText::tr("%1: added %2 (%3)").arg(key, nodeName(n), nodeSplit(n))});
                continue;
            }
            appendNodeChanges(out, phase, key, *it->second, n);
        }
        for (const auto& o : a->tree.nodes)
            if (!after.count(o.states))
                out.push_back(
                    {Kind::NodeRemoved, phase, -1,
                     TreeDiffText::tr("%1: removed %2 (%3)").arg(key, nodeName(o), nodeSplit(o))});
    }
    return out;
}

QStringList diffText(const std::vector<TreeNodeChange>& changes) {
    QStringList lines;
    for (const auto& c : changes) lines << c.text;
    return lines;
}

} // namespace snapid::widgets
