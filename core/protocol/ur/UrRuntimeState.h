// SPDX-License-Identifier: Apache-2.0
// The UR controller's program (runtime) states, shared by RTDE and the dashboard.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace snapid::protocol {

/// RTDE `runtime_state` (UINT32); PAUSED is also reported during a protective stop
/// (docs/protocols.md §1.9).
enum class UrRuntimeState : std::uint32_t {
    Stopping = 0,
    Stopped = 1,
    Playing = 2,
    Pausing = 3,
    Paused = 4,
    Resuming = 5,
};

/// The controller's spelling ("PLAYING", "PAUSED"); "UNKNOWN" if unnamed.
std::string_view urRuntimeStateName(UrRuntimeState state);
/// Inverse of urRuntimeStateName; nullopt for a name the controller does not use.
std::optional<UrRuntimeState> urRuntimeStateFromName(std::string_view name);
/// Numeric value as sent over RTDE to the enum; nullopt when out of the named range.
std::optional<UrRuntimeState> urRuntimeStateFromValue(std::uint32_t value);

} // namespace snapid::protocol
