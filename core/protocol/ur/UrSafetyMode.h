// SPDX-License-Identifier: Apache-2.0
// The UR controller's safety modes, shared by RTDE and the dashboard.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace snapid::protocol {

/// RTDE `safety_mode` / `safety_status` (INT32) and dashboard `Safetymode:` / `Safetystatus:`
/// values (docs/protocols.md §1.9). Values 14+ (newer e-Series) are not named here.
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

/// The controller's spelling ("NORMAL", "PROTECTIVE_STOP"); "UNKNOWN" if unnamed.
std::string_view urSafetyModeName(UrSafetyMode mode);
/// Inverse of urSafetyModeName; nullopt for a name the controller does not use.
std::optional<UrSafetyMode> urSafetyModeFromName(std::string_view name);
/// Numeric value as sent over RTDE to the enum; nullopt when out of the named range.
std::optional<UrSafetyMode> urSafetyModeFromValue(std::int32_t value);

} // namespace snapid::protocol
