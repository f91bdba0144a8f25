// SPDX-License-Identifier: Apache-2.0
// UR3 model: DH forward kinematics, the closed-form inverse, trapezoidal tool moves, the cell layout.
#include "cell/LinearMove.h"
#include "cell/Ur3Kinematics.h"
#include "cell/VirtualCellWorld.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace snapid::cell;

namespace {
double poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}
} // namespace

class TestCellRobot : public QObject {
    Q_OBJECT
private slots:
    // At q = 0 the UR arm lies stretched along -x: x = a2 + a3, y = -(d4 + d6), z = d1 - d5, and the
    // flange z axis points along -y (from the DH table in docs/protocols.md §5.1).
    void forwardKinematicsAtZeroFollowsTheDhTable() {
        const Ur3Kinematics ur3;
        const Eigen::Isometry3d t = ur3.forward({0, 0, 0, 0, 0, 0});
        QVERIFY(std::abs(t.translation().x() - (-0.24365 - 0.21325)) < 1e-12);
        QVERIFY(std::abs(t.translation().y() - (-(0.11235 + 0.0819))) < 1e-12);
        QVERIFY(std::abs(t.translation().z() - (0.1519 - 0.08535)) < 1e-12);
        QVERIFY((t.linear().col(2) - Eigen::Vector3d(0, -1, 0)).norm() < 1e-12);
    }
    // q2 = -90 deg turns the stretched arm (and the d5 offset with it) a quarter turn about the
    // shoulder axis: both links point straight up and the wrist-2 offset now points along -x.
    void forwardKinematicsWithTheArmUp() {
        const Ur3Kinematics ur3;
        const Eigen::Isometry3d t = ur3.forward({0, -std::numbers::pi / 2, 0, 0, 0, 0});
        QVERIFY(std::abs(t.translation().z() - (0.1519 + 0.24365 + 0.21325)) < 1e-9);
        QVERIFY(std::abs(t.translation().x() - (-0.08535)) < 1e-9);
        QVERIFY(std::abs(t.translation().y() - (-(0.11235 + 0.0819))) < 1e-9);
    }
    void inverseKinematicsRoundTrips() {
        const Ur3Kinematics ur3;
        const JointAngles samples[] = {{0.3, -1.2, 1.4, -1.8, -1.57, 0.2},
                                       {-1.0, -2.0, -1.0, 0.5, 1.2, -2.5},
                                       {2.0, -0.7, 2.1, -2.9, -0.4, 1.0},
                                       {0.0, -1.5707963, 1.5707963, -1.5707963, -1.5707963, 0.0}};
        for (const JointAngles& q : samples) {
            const Eigen::Isometry3d t = ur3.forward(q);
            const auto all = ur3.inverseAll(t);
            QVERIFY(all.size() >= 2);
            for (const JointAngles& s : all) QVERIFY2(poseError(ur3.forward(s), t) < 1e-9, "every branch reaches the pose");
            const auto nearest = ur3.inverseNearest(t, q);
            QVERIFY(nearest.has_value());
            for (int i = 0; i < 6; ++i) QVERIFY(std::abs((*nearest)[i] - q[i]) < 1e-7);
        }
    }
    void unreachablePoseHasNoSolution() {
        const Ur3Kinematics ur3;
        Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
        far.translation() = Eigen::Vector3d(0.9, 0.0, 0.2);
        QVERIFY(ur3.inverseAll(far).empty());
        QVERIFY(!ur3.inverseNearest(far, {0, 0, 0, 0, 0, 0}).has_value());
    }
    // method.md: 2 mm probing moves of about 1.1 s: 2 mm/s with 20 mm/s^2 takes 2/2 + 2/20 s.
    void trapezoidalProfileTiming() {
        const TrapezoidalProfile probe(2.0, 2.0, 20.0);
        QVERIFY(std::abs(probe.duration() - 1.1) < 1e-12);
        QVERIFY(std::abs(probe.finalPosition() - 2.0) < 1e-12);
        QVERIFY(std::abs(probe.velocity(0.5) - 2.0) < 1e-12);
        QVERIFY(std::abs(probe.position(0.05) - 0.025) < 1e-12);
        const TrapezoidalProfile shortMove(0.1, 10.0, 10.0); // triangular: never reaches 10 mm/s
        QVERIFY(std::abs(shortMove.duration() - 2.0 * std::sqrt(0.01)) < 1e-12);
        TrapezoidalProfile stopped(6.0, 3.0, 30.0);
        stopped.stopAt(1.0, 30.0);
        QVERIFY(std::abs(stopped.duration() - 1.1) < 1e-12);
        QVERIFY(std::abs(stopped.finalPosition() - (0.5 * 30 * 0.01 + 3.0 * 0.9 + 0.15)) < 1e-9);
    }
    void linearMoveInterpolatesPoseAndRespectsBounds() {
        TaskPose a, b;
        b.position_mm = Eigen::Vector3d(10.0, 0.0, 0.0);
        b.rotation = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const LinearToolMove move(a, b, 5.0, 50.0, 0.01, 1.0); // rotation is the slower bound
        QVERIFY(move.duration() > 10.0);
        const TaskPose half = move.pose(move.duration() / 2);
        QVERIFY(std::abs(half.position_mm.x() - 5.0) < 1e-9);
        QVERIFY(std::abs(Eigen::AngleAxisd(half.rotation).angle() - 0.05) < 1e-9);
    }
    void worldPlacesTheStartPoseAtTheLayout() {
        VirtualCellWorld world(PartDescription::fourHookBox());
        world.moveToStartPose({}, MoveOptions{});
        const Eigen::Isometry3d tcp = world.tcpInBase();
        QVERIFY((tcp.translation() - world.settings().layout.startTcpInBase_m).norm() < 1e-12);
        QVERIFY((tcp.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12); // tool down
        const JointAngles q = world.jointAngles();
        Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
        tool.translation() = world.settings().layout.toolOffset_m;
        QVERIFY(poseError(Ur3Kinematics().forward(q) * tool, tcp) < 1e-9);
        // 1 mm down in the task frame is 1 mm down in the base frame
        world.moveRelative({0.0, 0.0, 1.0}, MoveOptions{});
        QVERIFY(std::abs(world.tcpInBase().translation().z() - (tcp.translation().z() - 0.001)) < 1e-12);
    }
    void unreachableMoveIsRefused() {
        VirtualCellWorld world(PartDescription::fourHookBox());
        QVERIFY_THROWS_EXCEPTION(MotionError, world.moveRelative({600.0, 0.0, 0.0}, MoveOptions{}));
        QVERIFY_THROWS_EXCEPTION(MotionError, world.moveRelative({1.0, 0.0, 0.0}, MoveOptions{0.0}));
    }
};

QTEST_APPLESS_MAIN(TestCellRobot)
#include "tst_cell_robot.moc"
