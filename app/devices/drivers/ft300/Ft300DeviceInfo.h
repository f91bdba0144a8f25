// SPDX-License-Identifier: Apache-2.0
// What an FT300 says about itself over Modbus (registers 500..514).
#pragma once

#include <QMetaType>
#include <QString>

namespace snapid::ft300 {

struct Ft300DeviceInfo {
    QString firmware;     ///< e.g. "FTS-3.0.2"
    QString serialNumber; ///< e.g. "EMU-0042"; "UNKNOWN" when the sensor reports 0
    int productionYear = 0;

    /// "firmware FTS-3.0.2, serial EMU-0042, made 2024".
    QString describe() const {
        return QStringLiteral("firmware %1, serial %2, made %3")
            .arg(firmware, serialNumber)
            .arg(productionYear);
    }
};

} // namespace snapid::ft300

Q_DECLARE_METATYPE(snapid::ft300::Ft300DeviceInfo)
