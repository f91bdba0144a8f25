// SPDX-License-Identifier: Apache-2.0
// What the safety suites (tst_cell_safety_*) share: short moves and speeds, the virtual cell's
// start pose, and an arm that fails the way a real one does.
#pragma once

#include "cell/RobotArm.h"
#include "cell/SafetyStopCause.h"
#include "cell/TaskFrame.h"

#include <Eigen/Core>

#include <array>

namespace snapid::cell::safety_test {

inline PoseOffset offset(double dx, double dth) {
    PoseOffset o;
    o.dx_mm = dx;
    o.dtheta_z_deg = dth;
    return o;
}

inline RelativeMove down(double dz) {
    RelativeMove m;
    m.dz_mm = dz;
    return m;
}

inline MotionSpeed linear(double speed_mm_s, double accel_mm_s2 = 30.0) {
    MotionSpeed s;
    s.speed_mm_s = speed_mm_s;
    s.accel_mm_s2 = accel_mm_s2;
    return s;
}

// The nominal start pose of the virtual cell: 3.3 mm above the rim.
inline TaskPose start() {
    TaskPose p;
    p.position_mm = Eigen::Vector3d(0.0, 0.0, -3.3);
    return p;
}

inline TaskPose at(double x, double y, double zFromStart) {
    TaskPose p = start();
    p.position_mm += Eigen::Vector3d(x, y, zFromStart);
    return p;
}

// A wrapped arm that fails the way a real one does: the n-th relative move throws (a lost
// connection) or ends Stopped without being asked (a protective stop).
class FaultyArm final : public RobotArm {
public:
    enum class Fault { Throw, StopByItself, ProtectiveStop };
    FaultyArm(RobotArm& arm, int failAt, Fault fault) : _arm(arm), _failAt(failAt), _fault(fault) {}
    MoveReport moveToStartPose(const PoseOffset& o, const MotionSpeed& s) override { return _arm.moveToStartPose(o, s); }
    MoveReport moveRelative(const RelativeMove& d, const MotionSpeed& s, const StopCondition& c = {}) override {
        if (++_calls == _failAt) {
            if (_fault == Fault::Throw) throw ArmError("ur3: connection to 127.0.0.1:30002 lost");
            if (_fault == Fault::ProtectiveStop) throw DeviceFault(SafetyStopCause::ProtectiveStop, "protective stop during the streamed move");
            return {MoveEnd::Stopped, 0.0};
        }
        return _arm.moveRelative(d, s, c);
    }
    void hold(double seconds) override { _arm.hold(seconds); }
    void stop() override { _arm.stop(); }
    TaskPose tcpPose() const override { return _arm.tcpPose(); }
    std::array<double, 6> jointAngles() const override { return _arm.jointAngles(); }
    int calls() const { return _calls; }

private:
    RobotArm& _arm;
    int _failAt;
    Fault _fault;
    int _calls = 0;
};

} // namespace snapid::cell::safety_test
