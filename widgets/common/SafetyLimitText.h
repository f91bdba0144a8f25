// SPDX-License-Identifier: Apache-2.0
// A safety limit's name as the views show it: words, translated, in place of its field key
// ("abortForce_N"), which stays in the tooltips, the cell description and the campaign files.
#pragma once

#include <QString>

namespace snapid::widgets {

/// "Abort force |F|" for "abortForce_N"; the key itself for a key it does not know.
QString safetyLimitName(const QString& key);

} // namespace snapid::widgets
