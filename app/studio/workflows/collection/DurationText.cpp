// SPDX-License-Identifier: Apache-2.0
#include "workflows/collection/DurationText.h"

#include <QObject>

namespace snapid::studio {

QString durationText(double seconds) {
    // QString::arg(double) writes '.' whatever the locale (only %L1 would follow it).
    if (seconds < 0.05) return QObject::tr("under 0.1 s");
    if (seconds < 9.95) return QObject::tr("%1 s").arg(seconds, 0, 'f', 1);
    if (seconds < 90) return QObject::tr("%1 s").arg(seconds, 0, 'f', 0);
    if (seconds < 5400) return QObject::tr("%1 min").arg(seconds / 60.0, 0, 'f', 0);
    return QObject::tr("%1 h").arg(seconds / 3600.0, 0, 'f', 1);
}

} // namespace snapid::studio
