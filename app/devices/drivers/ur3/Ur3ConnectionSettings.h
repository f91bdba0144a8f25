// SPDX-License-Identifier: Apache-2.0
// How SnapID reaches a UR3: host, ports, RTDE rate, watchdog and timeouts (plain values).
#pragma once

#include "protocol/ur/UrScriptProgram.h"

#include <QString>

namespace snapid::ur3 {

struct Ur3ConnectionSettings {
    QString host = QStringLiteral("127.0.0.1");
    quint16 rtdePort = 30004;
    quint16 secondaryPort = 30002;  ///< URScript programs
    quint16 dashboardPort = 29999;
    /// RTDE output rate; 0 = the controller's maximum (125 Hz on CB3, 500 Hz on e-Series). Higher
    /// requests are capped to that maximum.
    double rtdeFrequency_Hz = 0.0;
    /// The streaming program stops the arm when SnapID's heartbeat is older than this.
    double watchdog_s = 0.100;
    /// A motion ends with stopl when the newest sensor sample is older than this (checked every
    /// RTDE cycle); the force stop never reads an older sample. The cell's watchdogTimeout_ms.
    double sensorTimeout_s = 0.100;
    double connectTimeout_s = 3.0;      ///< TCP connect + handshake of each interface
    double replyTimeout_s = 2.0;        ///< dashboard replies and RTDE setup replies
    double stateTimeout_s = 0.250;      ///< no RTDE state for this long = stalled stream
    double programStartTimeout_s = 2.0; ///< a sent program must report that it runs within this
    /// Output int registers of SnapID's programs: the streaming status, and the sequence number of
    /// the program that started / ended (so a stale value of a previous program never counts).
    int statusOutputRegister = 24;
    int startedOutputRegister = 25;
    int endedOutputRegister = 26;
    /// Input registers the streaming program reads (heartbeat, command, six doubles).
    int heartbeatInputRegister = 24;
    int commandInputRegister = 25;
    int firstDoubleInputRegister = 24;
    double stopDeceleration_m_s2 = 1.0; ///< stopl at the end of a streamed move and on stop()
};

} // namespace snapid::ur3
