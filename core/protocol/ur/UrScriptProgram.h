// SPDX-License-Identifier: Apache-2.0
// The URScript programs SnapID sends to the UR secondary interface: moves and the streamed,
// watchdog-guarded insertion/probing loop.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace snapid::protocol {

/// A tool pose in the robot base frame as URScript writes it: p[x, y, z, rx, ry rz] (m, axis-angle rad).
struct UrScriptPose {
    double x_m = 0, y_m = 0, z_m = 0;
    double rx_rad = 0, ry_rad = 0, rz_rad = 0;
};

/// movel parameters; conservative defaults for approach and retreat near the fixture.
struct UrLinearMotion {
    double acceleration_m_s2 = 0.5;
    double speed_m_s = 0.05;
    double blendRadius_m = 0.0;
};

/// movej parameters.
struct UrJointMotion {
    double acceleration_rad_s2 = 1.0;
    double speed_rad_s = 0.5;
    double blendRadius_m = 0.0;
};

/// Program text: `def name():`, an indented header comment (`purpose`), one movel per waypoint,
/// `end`. Throws std::invalid_argument for a bad name (^[A-Za-z_][A-Za-z0-9_]*$) or no waypoint.
std::string makeLinearMoveProgram(std::string_view programName, std::string_view purpose,
                                  const std::vector<UrScriptPose>& waypoints,
                                  const UrLinearMotion& motion = {});
std::string makeJointMoveProgram(std::string_view programName, std::string_view purpose,
                                 const std::vector<std::array<double, 6>>& jointTargets_rad,
                                 const UrJointMotion& motion = {});

/// What the streamed loop reads from its double registers each cycle.
enum class UrStreamingMode {
    Speeds,   ///< a tool twist [m/s, rad/s] -> speedl(xd, a, cycle)
    Targets,  ///< a small target pose -> movel(p, a, v, t=cycle), reached within one cycle
};

/// Status the program writes to its output int register (read back over RTDE).
enum class UrStreamingStatus : int { NotStarted = 0, Running = 1, WatchdogStopped = 2, Finished = 3 };

/// The insertion/probing program. Registers 24..47 are those meant for external RTDE clients
/// (docs/protocols.md §1.8).
struct UrStreamingProgramSettings {
    std::string programName = "snapid_stream";
    std::string purpose = "SnapID insertion/probing: streams tool commands from RTDE input registers";
    UrStreamingMode mode = UrStreamingMode::Speeds;
    int heartbeatIntRegister = 24;   ///< host increments it every cycle
    int commandIntRegister = 25;     ///< 0 = run, 1 = finish (stop and end the program)
    int firstDoubleRegister = 24;    ///< six doubles: twist or pose
    int statusOutputIntRegister = 24;
    double watchdog_s = 0.100;       ///< stop when the heartbeat is older than this
    double cycle_s = 0.008;          ///< one controller cycle on CB3 (125 Hz)
    double acceleration_m_s2 = 0.5;  ///< speedl acceleration
    double speed_m_s = 0.01;         ///< movel speed bound in Targets mode (insertion <= 10 mm/s)
    double stopDeceleration_m_s2 = 1.0;
};

inline constexpr int kUrStreamingCommandRun = 0;
inline constexpr int kUrStreamingCommandFinish = 1;

/// The program text. Throws std::invalid_argument for a bad name, register outside 0..47 (the
/// doubles need 6), or non-positive watchdog, cycle or accelerations, or watchdog < cycle.
std::string makeStreamingProgram(const UrStreamingProgramSettings& settings = {});
/// RTDE input recipe names the program reads, in the order the host should send them:
/// heartbeat int, command int, then the six doubles.
std::vector<std::string> streamingInputRecipeNames(const UrStreamingProgramSettings& settings = {});
/// RTDE output name of the status register ("output_int_register_24").
std::string streamingStatusOutputName(const UrStreamingProgramSettings& settings = {});

/// URScript literal of a number: shortest round-trip decimal, always with a '.' or exponent.
std::string urScriptNumber(double value);

} // namespace snapid::protocol
