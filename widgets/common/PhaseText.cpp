// SPDX-License-Identifier: Apache-2.0
#include "common/PhaseText.h"

#include <QCoreApplication>

namespace snapid::widgets {

namespace {
// The translation context of the phase names; lupdate reads it from the macro.
struct PhaseText {
    Q_DECLARE_TR_FUNCTIONS(snapid::widgets::PhaseText)
};
} // namespace

QString phaseLabelText(Phase phase) {
    switch (phase) {
    //: The insertion motion of a trial (its phase key in files).
    case Phase::Assembly: return PhaseText::tr("assembly");
    //: The probing move in +x after an uncertain assembly (its phase key in files).
    case Phase::ProbePx: return PhaseText::tr("probe_px");
    //: The probing move in -x after an uncertain assembly (its phase key in files).
    case Phase::ProbeNx: return PhaseText::tr("probe_nx");
    }
    return phaseKeyText(phase);
}

QString phaseKeyText(Phase phase) {
    const std::string_view key = phaseKey(phase);
    return QString::fromLatin1(key.data(), static_cast<qsizetype>(key.size()));
}

} // namespace snapid::widgets
