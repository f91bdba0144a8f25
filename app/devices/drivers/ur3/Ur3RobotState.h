// SPDX-License-Identifier: Apache-2.0
// One RTDE state package as the driver uses it: pose, speed, joints, modes, SnapID's registers.
#pragma once

#include "protocol/ur/RtdeProtocol.h"
#include "protocol/ur/UrRobotMode.h"
#include "protocol/ur/UrRuntimeState.h"
#include "protocol/ur/UrSafetyMode.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace snapid::ur3 {

struct Ur3RobotState {
    double timestamp_s = 0.0;                  ///< controller clock
    std::array<double, 6> actualTcpPose{};     ///< controller TCP in base: m, axis-angle rad
    std::array<double, 6> actualTcpSpeed{};    ///< m/s, rad/s
    std::array<double, 6> actualQ_rad{};
    std::int32_t robotMode = static_cast<std::int32_t>(snapid::protocol::UrRobotMode::Disconnected);
    std::int32_t safetyMode = static_cast<std::int32_t>(snapid::protocol::UrSafetyMode::Normal);
    std::uint32_t runtimeState = static_cast<std::uint32_t>(snapid::protocol::UrRuntimeState::Stopped);
    std::array<std::int32_t, 48> outputInt{}; ///< only the registers in the recipe are filled
    std::array<std::int32_t, 48> inputInt{};  ///< echo of input int registers asked for as outputs

    double linearSpeed_m_s() const;
};

/// The output recipe SnapID asks for: the fields plus the given output int registers.
std::vector<std::string> ur3OutputRecipeNames(const std::vector<int>& outputIntRegisters,
                                              const std::vector<int>& inputIntEchoRegisters = {});
/// Reads the known fields of a data package (unknown ones are ignored).
Ur3RobotState decodeUr3RobotState(const snapid::protocol::RtdeRecipe& recipe, const std::vector<snapid::protocol::RtdeValue>& values);

} // namespace snapid::ur3
