// SPDX-License-Identifier: Apache-2.0
#include "drivers/ur3/Ur3RobotState.h"

#include <cmath>

namespace snapid::ur3 {

double Ur3RobotState::linearSpeed_m_s() const {
    return std::sqrt(actualTcpSpeed[0] * actualTcpSpeed[0] + actualTcpSpeed[1] * actualTcpSpeed[1] +
                     actualTcpSpeed[2] * actualTcpSpeed[2]);
}

std::vector<std::string> ur3OutputRecipeNames(const std::vector<int>& registers, const std::vector<int>& echoes) {
    std::vector<std::string> names{"timestamp",  "actual_TCP_pose", "actual_TCP_speed", "actual_q",
                                   "robot_mode", "safety_mode",     "runtime_state"};
    for (int r : registers) names.push_back("output_int_register_" + std::to_string(r));
    for (int r : echoes) names.push_back("input_int_register_" + std::to_string(r));
    return names;
}

Ur3RobotState decodeUr3RobotState(const snapid::protocol::RtdeRecipe& recipe, const std::vector<snapid::protocol::RtdeValue>& values) {
    Ur3RobotState s;
    const std::string prefix = "output_int_register_";
    const std::string inputPrefix = "input_int_register_";
    for (std::size_t i = 0; i < recipe.names.size() && i < values.size(); ++i) {
        const std::string& n = recipe.names[i];
        const auto& v = values[i];
        if (n == "timestamp") s.timestamp_s = std::get<double>(v);
        else if (n == "actual_TCP_pose") s.actualTcpPose = std::get<std::array<double, 6>>(v);
        else if (n == "actual_TCP_speed") s.actualTcpSpeed = std::get<std::array<double, 6>>(v);
        else if (n == "actual_q") s.actualQ_rad = std::get<std::array<double, 6>>(v);
        else if (n == "robot_mode") s.robotMode = std::get<std::int32_t>(v);
        else if (n == "safety_mode") s.safetyMode = std::get<std::int32_t>(v);
        else if (n == "runtime_state") s.runtimeState = std::get<std::uint32_t>(v);
        else if (n.rfind(prefix, 0) == 0) {
            const int r = std::stoi(n.substr(prefix.size()));
            if (r >= 0 && r < 48) s.outputInt[static_cast<std::size_t>(r)] = std::get<std::int32_t>(v);
        } else if (n.rfind(inputPrefix, 0) == 0) {
            const int r = std::stoi(n.substr(inputPrefix.size()));
            if (r >= 0 && r < 48) s.inputInt[static_cast<std::size_t>(r)] = std::get<std::int32_t>(v);
        }
    }
    return s;
}

} // namespace snapid::ur3
