// SPDX-License-Identifier: Apache-2.0
// The safety envelope's verdict on a move (workspace box, speeds, accelerations) and on recovery
// steps and retries: allowed, or refused with a reason naming the limit and the values.
#pragma once

#include "cell/RobotArm.h"
#include "cell/SafetyLimits.h"
#include "cell/TaskFrame.h"
#include "method/RecoveryPlanner.h"

#include <string>

namespace snapid::cell {

/// A linear tool move as the envelope judges it: from the current pose to the target.
struct MoveRequest {
    TaskPose from;
    TaskPose to;
    MotionSpeed speed;
};

/// The envelope's answer. `reason` is empty when allowed; otherwise one line naming the limit (its
/// SafetyLimits field name) and the requested and allowed values.
struct SafetyVerdict {
    bool allowed = true;
    std::string reason;
};

/// The limits around one nominal start pose (offset zero, in the task frame). Judges only; it
/// never changes a request (nothing is clamped).
class SafetyEnvelope {
public:
    /// Throws std::invalid_argument naming the field when a limit is not positive and finite
    /// (maxRetries: negative).
    explicit SafetyEnvelope(const SafetyLimits& limits = {}, const TaskPose& nominalStart = {});

    const SafetyLimits& limits() const { return _limits; }
    const TaskPose& nominalStart() const { return _nominalStart; }

    /// The move's target inside the workspace box (the box is convex: a linear move between two
    /// poses inside it stays inside; a move from outside back into it is allowed); its linear
    /// speed within maxInsertionSpeed_mm_s for a contact move (the target below the start height,
    /// or a start below it with more than a straight -z retreat), else within maxSpeed_mm_s;
    /// accelerations and angular speeds within theirs; all positive.
    SafetyVerdict check(const MoveRequest& move) const;
    /// True when `pose` is more than 0.05 mm (the tolerance of a TCP read back) below the start height.
    bool belowStartHeight(const TaskPose& pose) const;
    /// True when `from` is below the start height and the move to `to` is more than a straight -z
    /// retreat: a sideways or turning move while the part may still be in the fixture.
    bool movesSidewaysBelowTheStartHeight(const TaskPose& from, const TaskPose& to) const;
    /// One recovery step: |dx| <= maxRecoveryStepX_mm and |dtheta_z| <= maxRecoveryStepTheta_deg
    /// (the step's speed and pose are judged by check() when it is executed).
    SafetyVerdict checkRecoveryStep(const snapid::MotionStep& step) const;
    /// A recovery allowed `retries` corrections: refused above maxRetries.
    SafetyVerdict checkRetries(int retries) const;

    /// The target of moveToStartPose(offset): the nominal start displaced by the offset (rotation
    /// Rz Ry Rx about the TCP).
    TaskPose startPoseTarget(const PoseOffset& offset) const;
    /// The target of moveRelative(delta) from `from` (position + delta; rotation Rz Ry Rx applied
    /// in the task frame about the TCP).
    static TaskPose relativeTarget(const TaskPose& from, const RelativeMove& delta);

private:
    SafetyLimits _limits;
    TaskPose _nominalStart;
};

} // namespace snapid::cell
