// SPDX-License-Identifier: Apache-2.0
// A campaign's durations as the wizard shows them ("0.3 s", "12 s", "4 min", "1.5 h"): the
// virtual cell without pacing runs a trial in well under a second, which must not read "0 s".
#pragma once

#include <QString>

namespace snapid::studio {

/// `seconds` in the user's language with C-locale digits; below 0.05 s "under 0.1 s".
QString durationText(double seconds);

} // namespace snapid::studio
