// SPDX-License-Identifier: Apache-2.0
// UR3 (CB3) kinematics: standard DH forward kinematics and the closed-form inverse (8 branches).
#pragma once

#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <vector>

namespace snapid::cell {

using JointAngles = std::array<double, 6>; ///< rad, base .. wrist 3

/// Standard DH table (UR convention, theta offsets 0); docs/protocols.md §5.1, UR3 CB3 column.
struct Ur3DhParameters {
    std::array<double, 6> a_m{0.0, -0.24365, -0.21325, 0.0, 0.0, 0.0};
    std::array<double, 6> d_m{0.1519, 0.0, 0.0, 0.11235, 0.08535, 0.0819};
    std::array<double, 6> alpha_rad{1.5707963267948966, 0.0, 0.0, 1.5707963267948966,
                                    -1.5707963267948966, 0.0};
};

/// Joint position limits (rad). docs/protocols.md §5.2: +-360 deg on every joint; the elbow is
/// limited to +-180 deg as the ROS models do, because the arm cannot pass the shoulder.
struct JointLimits {
    JointAngles lower{-2 * 3.141592653589793, -2 * 3.141592653589793, -3.141592653589793,
                      -2 * 3.141592653589793, -2 * 3.141592653589793, -2 * 3.141592653589793};
    JointAngles upper{2 * 3.141592653589793, 2 * 3.141592653589793, 3.141592653589793,
                      2 * 3.141592653589793, 2 * 3.141592653589793, 2 * 3.141592653589793};
    bool contains(const JointAngles& q) const;
};

class Ur3Kinematics {
public:
    explicit Ur3Kinematics(const Ur3DhParameters& dh = {}, const JointLimits& limits = {});

    const Ur3DhParameters& dh() const { return _dh; }
    const JointLimits& limits() const { return _limits; }

    /// Flange pose in the base frame (metres).
    Eigen::Isometry3d forward(const JointAngles& q) const;

    /// Every closed-form solution for a flange pose, each wrapped into (-pi, pi]. Up to 8
    /// (shoulder left/right x wrist up/down x elbow up/down); none when out of reach. At a wrist
    /// singularity (sin q5 ~ 0) q6 is taken as `q6Hint`.
    std::vector<JointAngles> inverseAll(const Eigen::Isometry3d& flange, double q6Hint = 0.0) const;

    /// The solution nearest to `current` (each joint shifted by whole turns towards it, within the
    /// limits), or nothing when the pose is out of reach or every branch violates a limit.
    std::optional<JointAngles> inverseNearest(const Eigen::Isometry3d& flange, const JointAngles& current) const;

private:
    Eigen::Matrix4d link(int i, double theta) const;

    Ur3DhParameters _dh;
    JointLimits _limits;
};

} // namespace snapid::cell
