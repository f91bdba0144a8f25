// SPDX-License-Identifier: Apache-2.0
// Where an FT300 emulator's readings come from: a function called once per 100 Hz frame.
#pragma once

#include "cell/Ft300Model.h"
#include "protocol/SensorSample.h"

#include <cstdint>
#include <functional>

namespace snapid::emulators {

/// Returns the raw reading (Fx Fy Fz N, Mx My Mz N m, bias included, no zero applied) at `t_s`,
/// the emulator's clock (s since it started). Called on the emulator's thread at the frame rate;
/// only `wrench` is used (the wire carries nothing else). The contact-model source of the
/// emulated cell plugs in here.
using Ft300ReadingSource = std::function<snapid::protocol::SensorSample(double t_s)>;

/// A sensor at rest: no load, the virtual FT300's bias, drift, noise and quantisation
/// (cell::Ft300Model) with the given seed.
Ft300ReadingSource restingFt300Source(std::uint64_t seed = 1,
                                      const snapid::cell::Ft300Settings& settings = {});

/// A constant reading (tests, and rehearsing a known load).
Ft300ReadingSource constantFt300Source(const std::array<double, 6>& wrench_N_Nm);

} // namespace snapid::emulators
