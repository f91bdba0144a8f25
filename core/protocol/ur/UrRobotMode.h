// SPDX-License-Identifier: Apache-2.0
// The UR controller's robot modes, shared by RTDE and the dashboard.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace snapid::protocol {

/// RTDE `robot_mode` (INT32) and dashboard `Robotmode:` values (docs/protocols.md §1.9, §3).
enum class UrRobotMode : std::int32_t {
    NoController = -1,
    Disconnected = 0,
    ConfirmSafety = 1,
    Booting = 2,
    PowerOff = 3,
    PowerOn = 4,
    Idle = 5,
    Backdrive = 6,
    Running = 7,
    UpdatingFirmware = 8,
};

/// The controller's spelling ("POWER_OFF", "RUNNING"); "UNKNOWN" if unnamed.
std::string_view urRobotModeName(UrRobotMode mode);
/// Inverse of urRobotModeName; nullopt for a name the controller does not use.
std::optional<UrRobotMode> urRobotModeFromName(std::string_view name);
/// Numeric value as sent over RTDE to the enum; nullopt when out of the named range.
std::optional<UrRobotMode> urRobotModeFromValue(std::int32_t value);

} // namespace snapid::protocol
