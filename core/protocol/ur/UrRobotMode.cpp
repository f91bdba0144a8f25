// SPDX-License-Identifier: Apache-2.0
// Names of the UR controller's robot modes as the dashboard server spells them (docs/protocols.md
// §1.9).
#include "protocol/ur/UrRobotMode.h"

#include "protocol/ur/UrEnumNames.h"

namespace snapid::protocol {
namespace {

constexpr ur_names::Table<UrRobotMode, 10> kRobotModeNames{{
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

} // namespace

std::string_view urRobotModeName(UrRobotMode mode) {
    return ur_names::nameOf(kRobotModeNames, mode);
}
std::optional<UrRobotMode> urRobotModeFromName(std::string_view name) {
    return ur_names::fromName(kRobotModeNames, name);
}
std::optional<UrRobotMode> urRobotModeFromValue(std::int32_t value) {
    return ur_names::fromValue(kRobotModeNames, value);
}

} // namespace snapid::protocol
