// SPDX-License-Identifier: Apache-2.0
// Names of the UR controller's safety modes as the dashboard server spells them (docs/protocols.md
// §1.9).
#include "protocol/ur/UrSafetyMode.h"

#include "protocol/ur/UrEnumNames.h"

namespace snapid::protocol {
namespace {

constexpr ur_names::Table<UrSafetyMode, 13> kSafetyModeNames{{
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

} // namespace

std::string_view urSafetyModeName(UrSafetyMode mode) {
    return ur_names::nameOf(kSafetyModeNames, mode);
}
std::optional<UrSafetyMode> urSafetyModeFromName(std::string_view name) {
    return ur_names::fromName(kSafetyModeNames, name);
}
std::optional<UrSafetyMode> urSafetyModeFromValue(std::int32_t value) {
    return ur_names::fromValue(kSafetyModeNames, value);
}

} // namespace snapid::protocol
