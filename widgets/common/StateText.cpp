// SPDX-License-Identifier: Apache-2.0
#include "common/StateText.h"

#include "method/State.h"

#include <QCoreApplication>

namespace snapid::widgets {

namespace {
// The translation context of the state words; lupdate reads it from the macro.
struct StateText {
    Q_DECLARE_TR_FUNCTIONS(snapid::widgets::StateText)
};
} // namespace

QString stateLabelText(int state) {
    if (!isValidState(state)) return StateText::tr("(%1) unknown state %1").arg(state);
    // Only "success" is a word; the error states are offset signs (dx, dθz), which read the same
    // in every language.
    const QString description = state == kSuccessState
                                    ? StateText::tr("success")
                                    : QString::fromStdString(stateDescription(state));
    return StateText::tr("(%1) %2").arg(state).arg(description);
}

} // namespace snapid::widgets
