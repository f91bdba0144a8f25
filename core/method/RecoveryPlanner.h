// SPDX-License-Identifier: Apache-2.0
// Recovery motions from an identified state (method.md "Recovery"), bounded by settings.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace snapid {

struct RecoverySettings {
    double insertionDepth_mm = 6.0;   ///< full insertion travel from the start pose
    double stepX_mm = 1.0;            ///< correction along x, opposite to the identified dx
    double stepThetaZ_deg = 1.0;      ///< correction about z, opposite to the identified dtheta_z
    double maxStepX_mm = 2.0;         ///< bound on stepX_mm (the cell's recovery step bound)
    double maxStepThetaZ_deg = 2.0;   ///< bound on stepThetaZ_deg
    double approachSpeed_mm_s = 10.0; ///< retreat and shift moves
    double insertionSpeed_mm_s = 3.0; ///< insertion moves
    int maxRetries = 3;
};

enum class MotionKind {
    Continue, ///< finish the insertion in +z (state 1)
    Retreat,  ///< back in -z to the start height
    Shift,    ///< correct the offset: translate in x and/or rotate about z
    Insert,   ///< insert again in +z over the whole depth
};

std::string_view motionKindKey(MotionKind k); ///< "continue" | "retreat" | "shift" | "insert"

/// One tool-frame relative move.
struct MotionStep {
    MotionKind kind = MotionKind::Continue;
    double dx_mm = 0.0;
    double dy_mm = 0.0;
    double dz_mm = 0.0;        ///< +z is the insertion direction
    double dthetaZ_deg = 0.0;
    double speed_mm_s = 0.0;
    std::string description;   ///< one line for logs and the Studio
};

struct MotionPlan {
    int state = 0;
    std::vector<MotionStep> steps;
};

/// The plan for `state` after the assembly motion stopped `insertedDepth_mm` below the start
/// pose. Throws std::invalid_argument when a setting is out of its bound (a step above its
/// maximum, a non-positive speed or depth) or the state is not 1..9.
MotionPlan planRecovery(int state, double insertedDepth_mm, const RecoverySettings& settings);

} // namespace snapid
