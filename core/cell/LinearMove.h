// SPDX-License-Identifier: Apache-2.0
// Straight-line tool moves with a trapezoidal speed profile (bounded speed and acceleration).
#pragma once

#include "cell/TaskFrame.h"

#include <Eigen/Core>

#include <vector>

namespace snapid::cell {

/// 1-D trapezoidal (or triangular) profile from rest to rest over `distance`; can be cut short by
/// a decelerating stop at any time.
class TrapezoidalProfile {
public:
    TrapezoidalProfile() = default;
    /// distance >= 0; speed and acceleration > 0.
    TrapezoidalProfile(double distance, double maxSpeed, double maxAcceleration);

    double duration() const;
    double position(double t) const;
    double velocity(double t) const;
    /// Final position (the distance, or less after stopAt()).
    double finalPosition() const { return position(duration()); }
    /// Replaces the rest of the profile by a stop at `deceleration` starting at time t.
    void stopAt(double t, double deceleration);

private:
    struct Segment { double duration; double acceleration; };
    std::vector<Segment> _segments;
};


/// Linear motion between two task poses: position along the straight line, rotation along the
/// shortest arc, both on one trapezoidal profile so that neither the tool speed/acceleration nor
/// the angular ones exceed their bounds.
class LinearToolMove {
public:
    LinearToolMove(const TaskPose& from, const TaskPose& to, double speed_mm_s, double accel_mm_s2,
                   double angularSpeed_rad_s, double angularAccel_rad_s2);

    double duration() const { return _profile.duration(); }
    TaskPose pose(double t) const;
    Eigen::Vector3d velocity_mm_s(double t) const; ///< task frame
    void stopAt(double t, double deceleration_mm_s2);
    const TaskPose& from() const { return _from; }
    const TaskPose& to() const { return _to; }

private:
    TaskPose _from, _to;
    Eigen::Vector3d _delta;
    Eigen::Vector3d _axis = Eigen::Vector3d::UnitZ();
    double _angle = 0.0;
    double _pathScale_mm = 1.0; // mm of travel per unit of the profile parameter
    TrapezoidalProfile _profile; // over the parameter 0..1
};

} // namespace snapid::cell
