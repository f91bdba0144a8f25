// SPDX-License-Identifier: Apache-2.0
// The UR controller's robot modes, safety modes and program states, shared by RTDE and the dashboard.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace snapid::cell {

/// RTDE `robot_mode` (INT32) and dashboard `Robotmode:` values (protocols.md §1.9, §3).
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

/// RTDE `safety_mode` / `safety_status` (INT32) and dashboard `Safetymode:` / `Safetystatus:`
/// values (protocols.md §1.9). Values 14+ (newer e-Series) are not named here.
enum class UrSafetyMode : std::int32_t {
    Normal = 1,
    Reduced = 2,
    ProtectiveStop = 3,
    Recovery = 4,
    SafeguardStop = 5,
    SystemEmergencyStop = 6,
    RobotEmergencyStop = 7,
    Violation = 8,
    Fault = 9,
    ValidateJointId = 10,
    UndefinedSafetyMode = 11,
    AutomaticModeSafeguardStop = 12,
    SystemThreePositionEnablingStop = 13,
};

/// RTDE `runtime_state` (UINT32); PAUSED is also reported during a protective stop (§1.9).
enum class UrRuntimeState : std::uint32_t {
    Stopping = 0,
    Stopped = 1,
    Playing = 2,
    Pausing = 3,
    Paused = 4,
    Resuming = 5,
};

/// The controller's spelling of a mode ("POWER_OFF", "PROTECTIVE_STOP", "PLAYING").
std::string_view urRobotModeName(UrRobotMode mode);
std::string_view urSafetyModeName(UrSafetyMode mode);
std::string_view urRuntimeStateName(UrRuntimeState state);

/// Inverse of the name functions; nullopt for a name the controller does not use.
std::optional<UrRobotMode> urRobotModeFromName(std::string_view name);
std::optional<UrSafetyMode> urSafetyModeFromName(std::string_view name);
std::optional<UrRuntimeState> urRuntimeStateFromName(std::string_view name);

/// Numeric value as sent over RTDE to the enum; nullopt when out of the named range.
std::optional<UrRobotMode> urRobotModeFromValue(std::int32_t value);
std::optional<UrSafetyMode> urSafetyModeFromValue(std::int32_t value);
std::optional<UrRuntimeState> urRuntimeStateFromValue(std::uint32_t value);

} // namespace snapid::cell
