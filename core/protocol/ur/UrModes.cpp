// SPDX-License-Identifier: Apache-2.0
// Names of the UR controller's modes as the dashboard server spells them (protocols.md §1.9, §3).
#include "protocol/ur/UrModes.h"

#include <array>
#include <utility>

namespace snapid::cell {
namespace {

constexpr std::array<std::pair<UrRobotMode, std::string_view>, 10> kRobotModeNames{{
    {UrRobotMode::NoController, "NO_CONTROLLER"},
    {UrRobotMode::Disconnected, "DISCONNECTED"},
    {UrRobotMode::ConfirmSafety, "CONFIRM_SAFETY"},
    {UrRobotMode::Booting, "BOOTING"},
    {UrRobotMode::PowerOff, "POWER_OFF"},
    {UrRobotMode::PowerOn, "POWER_ON"},
    {UrRobotMode::Idle, "IDLE"},
    {UrRobotMode::Backdrive, "BACKDRIVE"},
    {UrRobotMode::Running, "RUNNING"},
    {UrRobotMode::UpdatingFirmware, "UPDATING_FIRMWARE"},
}};

constexpr std::array<std::pair<UrSafetyMode, std::string_view>, 13> kSafetyModeNames{{
    {UrSafetyMode::Normal, "NORMAL"},
    {UrSafetyMode::Reduced, "REDUCED"},
    {UrSafetyMode::ProtectiveStop, "PROTECTIVE_STOP"},
    {UrSafetyMode::Recovery, "RECOVERY"},
    {UrSafetyMode::SafeguardStop, "SAFEGUARD_STOP"},
    {UrSafetyMode::SystemEmergencyStop, "SYSTEM_EMERGENCY_STOP"},
    {UrSafetyMode::RobotEmergencyStop, "ROBOT_EMERGENCY_STOP"},
    {UrSafetyMode::Violation, "VIOLATION"},
    {UrSafetyMode::Fault, "FAULT"},
    {UrSafetyMode::ValidateJointId, "VALIDATE_JOINT_ID"},
    {UrSafetyMode::UndefinedSafetyMode, "UNDEFINED_SAFETY_MODE"},
    {UrSafetyMode::AutomaticModeSafeguardStop, "AUTOMATIC_MODE_SAFEGUARD_STOP"},
    {UrSafetyMode::SystemThreePositionEnablingStop, "SYSTEM_THREE_POSITION_ENABLING_STOP"},
}};

constexpr std::array<std::pair<UrRuntimeState, std::string_view>, 6> kRuntimeStateNames{{
    {UrRuntimeState::Stopping, "STOPPING"},
    {UrRuntimeState::Stopped, "STOPPED"},
    {UrRuntimeState::Playing, "PLAYING"},
    {UrRuntimeState::Pausing, "PAUSING"},
    {UrRuntimeState::Paused, "PAUSED"},
    {UrRuntimeState::Resuming, "RESUMING"},
}};

template <typename Enum, std::size_t N>
std::string_view nameOf(const std::array<std::pair<Enum, std::string_view>, N>& table, Enum value) {
    for (const auto& [e, name] : table)
        if (e == value) return name;
    return "UNKNOWN";
}

template <typename Enum, std::size_t N>
std::optional<Enum> fromName(const std::array<std::pair<Enum, std::string_view>, N>& table,
                             std::string_view name) {
    for (const auto& [e, n] : table)
        if (n == name) return e;
    return std::nullopt;
}

template <typename Enum, std::size_t N, typename Value>
std::optional<Enum> fromValue(const std::array<std::pair<Enum, std::string_view>, N>& table,
                              Value value) {
    for (const auto& [e, n] : table)
        if (static_cast<Value>(e) == value) return e;
    return std::nullopt;
}

} // namespace

std::string_view urRobotModeName(UrRobotMode mode) { return nameOf(kRobotModeNames, mode); }
std::string_view urSafetyModeName(UrSafetyMode mode) { return nameOf(kSafetyModeNames, mode); }
std::string_view urRuntimeStateName(UrRuntimeState state) { return nameOf(kRuntimeStateNames, state); }

std::optional<UrRobotMode> urRobotModeFromName(std::string_view name) {
    return fromName(kRobotModeNames, name);
}
std::optional<UrSafetyMode> urSafetyModeFromName(std::string_view name) {
    return fromName(kSafetyModeNames, name);
}
std::optional<UrRuntimeState> urRuntimeStateFromName(std::string_view name) {
    return fromName(kRuntimeStateNames, name);
}

std::optional<UrRobotMode> urRobotModeFromValue(std::int32_t value) {
    return fromValue(kRobotModeNames, value);
}
std::optional<UrSafetyMode> urSafetyModeFromValue(std::int32_t value) {
    return fromValue(kSafetyModeNames, value);
}
std::optional<UrRuntimeState> urRuntimeStateFromValue(std::uint32_t value) {
    return fromValue(kRuntimeStateNames, value);
}

} // namespace snapid::cell
