// SPDX-License-Identifier: Apache-2.0
// A phase's name as the views show it: its key ("assembly", "probe_px", "probe_nx"), translated.
#pragma once

#include "method/Phase.h"

#include <QString>

namespace snapid::widgets {

/// The phase's name for labels, menus and messages. In English it is the key itself, the name the
/// dataset, the model file and the command line use; settings and file names keep using phaseKey().
QString phaseLabelText(Phase phase);
/// The phase's key as a QString, untranslated: for settings and file names.
QString phaseKeyText(Phase phase);

} // namespace snapid::widgets
