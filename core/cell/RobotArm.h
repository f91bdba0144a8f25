// SPDX-License-Identifier: Apache-2.0
// The robot arm as the trial, campaign and recovery procedures use it: a device-neutral interface
// implemented by the virtual cell now and by the UR3 driver later.
#pragma once

#include "cell/TaskFrame.h"

#include <array>
#include <stdexcept>
#include <string_view>

namespace snapid::cell {

/// Speed and acceleration bounds of one linear tool move (the arm caps them to its own limits).
struct MotionSpeed {
    double speed_mm_s = 10.0;
    double accel_mm_s2 = 100.0;
    double angularSpeed_deg_s = 20.0;
    double angularAccel_deg_s2 = 100.0;
};

/// When a move ends early. Zero disables a condition. Force and torque are the magnitudes of the
/// zeroed sensor reading (|F| in N, |T| in N m); the duration counts from the start of the move.
/// Each ends the move by decelerating to rest.
struct StopCondition {
    double force_N = 0.0;
    double torque_Nm = 0.0;
    double maxDuration_s = 0.0;
};

/// A relative tool move in the task frame (the tool frame at the nominal start pose, z the
/// insertion direction); rotations are about the TCP, applied as Rz Ry Rx.
struct RelativeMove {
    double dx_mm = 0.0;
    double dy_mm = 0.0;
    double dz_mm = 0.0;
    double dtheta_x_deg = 0.0;
    double dtheta_y_deg = 0.0;
    double dtheta_z_deg = 0.0;
};

enum class MoveEnd {
    Completed,   ///< reached the target
    ForceLimit,  ///< StopCondition::force_N reached
    TorqueLimit, ///< StopCondition::torque_Nm reached
    TimeLimit,   ///< StopCondition::maxDuration_s elapsed
    Stopped,     ///< stop() was called
};

std::string_view moveEndKey(MoveEnd end); ///< "completed" | "force-limit" | "torque-limit" | "time-limit" | "stopped"

struct MoveReport {
    MoveEnd end = MoveEnd::Completed;
    double duration_s = 0.0; ///< from the start of the move until the tool is at rest
};

/// A move the arm refuses or cannot make (reach, joint limits, bad parameters, protective stop).
class ArmError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A 6-axis arm holding the male part. Motion calls block until the tool is at rest and are meant
/// to run on one worker thread; stop() may be called from any thread. Throws ArmError.
class RobotArm {
public:
    virtual ~RobotArm() = default;

    /// Linear move to the nominal start pose above the fixture displaced by `offset`.
    virtual MoveReport moveToStartPose(const PoseOffset& offset, const MotionSpeed& speed) = 0;
    /// Linear move by `delta` from the current pose; ends early on `stop`.
    virtual MoveReport moveRelative(const RelativeMove& delta, const MotionSpeed& speed,
                                    const StopCondition& stop = {}) = 0;
    /// Holds still for `seconds` (the sensor keeps streaming).
    virtual void hold(double seconds) = 0;
    /// Ends the running move (decelerating); thread-safe; no effect when at rest.
    virtual void stop() = 0;

    /// The TCP pose in the task frame.
    virtual TaskPose tcpPose() const = 0;
    /// Joint angles, base to wrist 3 (rad).
    virtual std::array<double, 6> jointAngles() const = 0;
};

} // namespace snapid::cell
