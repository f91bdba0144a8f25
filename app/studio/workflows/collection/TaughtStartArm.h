// SPDX-License-Identifier: Apache-2.0
// The arm a campaign trial runs on once a start pose is taught: every move to a start pose goes to
// the taught pose displaced by the trial's offset (x and y added to the offset, then the height
// by a slow straight move); everything else passes through. It wraps the session's safe arm, so
// the envelope judges the shifted targets, and it is a RobotArmDecorator, so the runners find that
// envelope through it (safetyEnvelopeOf) and check their recovery steps against the cell's limits.
#pragma once

#include "workflows/collection/StartPoseShift.h"

#include "cell/RobotArmDecorator.h"

namespace snapid::studio {

class TaughtStartArm final : public snapid::cell::RobotArmDecorator {
public:
    /// The height change's speed: a move below the start height is a contact move for the envelope.
    static constexpr double kHeightSpeed_mm_s = 5.0;

    TaughtStartArm(snapid::cell::RobotArm& arm, const StartPoseShift& shift) : _arm(arm), _shift(shift) {}

    snapid::cell::MoveReport moveToStartPose(const snapid::cell::PoseOffset& offset,
                                             const snapid::cell::MotionSpeed& speed) override;
    snapid::cell::MoveReport moveRelative(const snapid::cell::RelativeMove& delta, const snapid::cell::MotionSpeed& speed,
                                          const snapid::cell::StopCondition& stop = {}) override {
        return _arm.moveRelative(delta, speed, stop);
    }
    void hold(double seconds) override { _arm.hold(seconds); }
    void stop() override { _arm.stop(); }
    snapid::cell::TaskPose tcpPose() const override { return _arm.tcpPose(); }
    std::array<double, 6> jointAngles() const override { return _arm.jointAngles(); }
    const snapid::cell::RobotArm& decorated() const override { return _arm; }

private:
    snapid::cell::RobotArm& _arm;
    StartPoseShift _shift;
};

} // namespace snapid::studio
