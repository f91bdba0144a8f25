// SPDX-License-Identifier: Apache-2.0
// The faults an FT300 emulator can inject, so a driver's fault handling can be rehearsed.
#pragma once

namespace snapid::emulators {

/// Fault injection settings shared by the pseudo-terminal and the TCP emulator. Times count from
/// the start of the stream (pty: the write to register 410; TCP: the client's connection). A zero
/// or negative value switches a fault off. Faults are deterministic: they happen on the given
/// frames, so runs repeat.
struct Ft300EmulatorFaults {
    /// pty: hang up (close the terminal, as an unplugged USB adapter); TCP: close the client.
    double dropAfter_s = 0.0;
    /// Delay added to every reply and frame (ms), as a slow converter or network.
    int latency_ms = 0;
    /// Every N frames, `garbageLength_bytes` bytes of line noise before the frame.
    int garbageEveryFrames = 0;
    int garbageLength_bytes = 7;
    /// Every N frames, a frame with a wrong CRC (TCP: a tuple whose field is not a number).
    int badCrcEveryFrames = 0;
    /// The stream goes silent after this time, for `stallFor_s` (<= 0: for good).
    double stallAfter_s = 0.0;
    double stallFor_s = 0.0;
    /// An overloaded sensor: every channel reads its full range with the sign of the true value.
    bool saturated = false;
    /// The saturation, the wrong CRCs / bad tuples and the line noise start this far into the
    /// stream (0: at its start), so they can land mid-motion. Each is logged with its monotonic
    /// time: the saturation's onset, and every bad frame (a rate detector's onset is its N-th).
    double faultsAfter_s = 0.0;
};

} // namespace snapid::emulators
