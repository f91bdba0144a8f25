// SPDX-License-Identifier: Apache-2.0
// How to reach an FT300 on a serial line (USB/RS-485 adapter), with the protocol's defaults.
#pragma once

#include "protocol/ft300/Ft300Modbus.h"
#include "protocol/ft300/Ft300Range.h"

#include <QString>

#include <cstdint>

namespace snapid::ft300 {

/// Defaults are the documented ones (docs/protocols.md §6.1): 19200 baud 8N1, slave 9.
struct Ft300SerialSettings {
    QString portName = QStringLiteral("/dev/ttyUSB0");
    qint32 baudRate = snapid::protocol::ft300::kBaudRate; ///< 8 data bits, no parity, 1 stop bit
    std::uint8_t slaveId = snapid::protocol::ft300::kSlaveId;
    int modbusTimeout_ms = 300; ///< per request; a reply at 19200 baud takes ~10 ms
    int modbusRetries = 2;
    /// Listen this long before talking Modbus: a sensor left streaming is jammed first.
    int listenBeforeConnect_ms = 100;
    int stallTimeout_ms = 50;       ///< issue 4: a stalled stream is detected within 50 ms
    int jamQuiet_ms = 100;          ///< after a jam the line must stay silent this long
    int jamAttempts = 10;           ///< jam sequences sent before giving up
    snapid::protocol::Ft300Range range; ///< readings at the limit are flagged saturated
};

} // namespace snapid::ft300
