// SPDX-License-Identifier: Apache-2.0
// How to reach the Robotiq URCap's FT300 stream on a UR controller (TCP port 63351).
#pragma once

#include "protocol/ft300/Ft300Range.h"
#include "protocol/ft300/UrcapStreamParser.h"

#include <QString>

namespace snapid::ft300 {

/// The FT300 is wired to the UR tool flange; the URCap on the controller republishes its
/// readings as text on port 63351 (docs/protocols.md §6.9).
struct UrcapStreamSettings {
    QString host;                                  ///< the robot's IP address or name
    quint16 port = snapid::protocol::kUrcapStreamPort; ///< 63351
    int connectTimeout_ms = 2000;
    int stallTimeout_ms = 50;
    bool reconnect = true; ///< after a lost connection, try again (until stop())
    int reconnectDelay_ms = 500;
    snapid::protocol::Ft300Range range; ///< readings at the limit are flagged saturated
};

} // namespace snapid::ft300
