// SPDX-License-Identifier: Apache-2.0
// Connection state of a real F/T sensor link, as the drivers report it.
#pragma once

#include <QMetaType>
#include <QString>

namespace snapid::ft300 {

enum class SensorLinkState {
    Disconnected, ///< not started, or stopped on request
    Connecting,   ///< opening the port/socket, reading the device, starting the stream; or
                  ///< reconnecting after a lost connection
    Streaming,    ///< frames arrive
    Stalled,      ///< connected, but no frame within the stall timeout
    Stopping,     ///< stopping the stream (serial: the jam sequence)
    Failed,       ///< stopped by an error; lastError() says which
};

/// "streaming", "stalled", ... (for logs and the CLI).
inline QString sensorLinkStateName(SensorLinkState state) {
    switch (state) {
    case SensorLinkState::Disconnected:
        return QStringLiteral("disconnected");
    case SensorLinkState::Connecting:
        return QStringLiteral("connecting");
    case SensorLinkState::Streaming:
        return QStringLiteral("streaming");
    case SensorLinkState::Stalled:
        return QStringLiteral("stalled");
    case SensorLinkState::Stopping:
        return QStringLiteral("stopping");
    case SensorLinkState::Failed:
        return QStringLiteral("failed");
    }
    return {};
}

} // namespace snapid::ft300

Q_DECLARE_METATYPE(snapid::ft300::SensorLinkState)
