// SPDX-License-Identifier: Apache-2.0
// Names of the UR controller's program (runtime) states as the dashboard server spells them
// (docs/protocols.md §1.9).
#include "protocol/ur/UrRuntimeState.h"

#include "protocol/ur/UrEnumNames.h"

namespace snapid::protocol {
namespace {

constexpr ur_names::Table<UrRuntimeState, 6> kRuntimeStateNames{{
    {UrRuntimeState::Stopping, "STOPPING"},
    {UrRuntimeState::Stopped, "STOPPED"},
    {UrRuntimeState::Playing, "PLAYING"},
    {UrRuntimeState::Pausing, "PAUSING"},
    {UrRuntimeState::Paused, "PAUSED"},
    {UrRuntimeState::Resuming, "RESUMING"},
}};

} // namespace

std::string_view urRuntimeStateName(UrRuntimeState state) {
    return ur_names::nameOf(kRuntimeStateNames, state);
}
std::optional<UrRuntimeState> urRuntimeStateFromName(std::string_view name) {
    return ur_names::fromName(kRuntimeStateNames, name);
}
std::optional<UrRuntimeState> urRuntimeStateFromValue(std::uint32_t value) {
    return ur_names::fromValue(kRuntimeStateNames, value);
}

} // namespace snapid::protocol
