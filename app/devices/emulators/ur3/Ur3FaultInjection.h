// SPDX-License-Identifier: Apache-2.0
// Faults the UR3 emulator can inject, to rehearse every failure the driver must survive.
#pragma once

namespace snapid::emulators {

/// Zero disables a fault. Each time-triggered fault fires once per emulator run, so a driver can
/// reconnect or recover after it.
struct Ur3FaultInjection {
    /// Close every client connection (RTDE, dashboard, secondary) this long after the first RTDE
    /// client connected (world seconds).
    double dropConnectionAfter_s = 0.0;
    /// Delay every RTDE package and dashboard line by this much, in both directions.
    double latency_ms = 0.0;
    /// Protective stop during a streamed motion, this long after the first speedl of the emulator
    /// run (the streamed insertion starts it; a longer time lands in a later motion, e.g. a probe).
    double protectiveStopAfterStreaming_s = 0.0;
    /// Protective stop when |Fz| at the sensor (noise-free) exceeds this while a program runs.
    double protectiveStopAboveFz_N = 0.0;
    /// Emergency stop (the robot's e-stop button), timed as the protective stop.
    double emergencyStopAfterStreaming_s = 0.0;
    /// RTDE data packages stop (the socket stays open) this long after a client started streaming.
    double stallRtdeAfter_s = 0.0;
};

} // namespace snapid::emulators
