// SPDX-License-Identifier: Apache-2.0
// URScript over the secondary interface into the emulator's interpreter: movel and movej reach the
// expected pose (checked with Ur3Kinematics), and the streaming program's watchdog stops the arm
// within its bound when the host stops sending heartbeats.
#include "cell/Ur3Kinematics.h"
#include "protocol/ur/UrScriptProgram.h"
#include "emulators/ur3/SecondaryServer.h"
#include "emulators/ur3/Ur3Emulator.h"
#include "drivers/ur3/RtdeClient.h"
#include "drivers/ur3/Ur3CellGeometry.h"
#include "drivers/ur3/Ur3RobotState.h"
#include "drivers/ur3/UrScriptSender.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTcpSocket>
#include <QTest>

using namespace snapid;

namespace {

emulators::Ur3EmulatorSettings runningRobot() {
    emulators::Ur3EmulatorSettings s;
    s.rtdePort = s.dashboardPort = s.secondaryPort = 0;
    s.controller.poweredOnAtStart = true;
    return s;
}

Eigen::Isometry3d flangeOf(emulators::Ur3Emulator& e) {
    return e.world().inspect([](const cell::VirtualCellWorld& w) {
        Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
        tool.translation() = w.settings().layout.toolOffset_m;
        return Eigen::Isometry3d(w.tcpInBase() * tool.inverse());
    });
}

bool moving(emulators::Ur3Emulator& e) {
    return e.world().inspect([](const cell::VirtualCellWorld& w) { return w.isMoving(); });
}

} // namespace

class TestUr3Motion : public QObject {
    Q_OBJECT
private slots:
    void movelReachesThePose() {
        emulators::Ur3Emulator emulator(runningRobot());
        emulator.start();
        ur3::UrScriptSender sender;
        QSignalSpy connected(&sender, &ur3::UrScriptSender::connected);
        sender.connectToRobot("127.0.0.1", emulator.secondaryPort());
        QVERIFY(connected.wait(3000));

        Eigen::Isometry3d target = flangeOf(emulator);
        target.translation() += Eigen::Vector3d(0.010, -0.020, 0.015);
        const auto p = ur3::urPoseFromIsometry(target);
        protocol::UrLinearMotion motion;
        motion.speed_m_s = 0.1;
        QVERIFY(sender.sendProgram(QString::fromStdString(
            protocol::makeLinearMoveProgram("to_target", "test", {{p[0], p[1], p[2], p[3], p[4], p[5]}}, motion))));
        QTRY_VERIFY(emulator.controller().interpreter().isRunning());
        QTRY_VERIFY_WITH_TIMEOUT(!emulator.controller().interpreter().isRunning(), 5000);

        const Eigen::Isometry3d reached = flangeOf(emulator);
        QVERIFY((reached.translation() - target.translation()).norm() < 1e-6);
        QVERIFY((reached.linear() - target.linear()).norm() < 1e-6);
        // The joint angles the controller reports put the flange there by the UR3's kinematics.
        const auto q = emulator.controller().snapshot().actualQ_rad;
        const Eigen::Isometry3d fk = cell::Ur3Kinematics().forward({q[0], q[1], q[2], q[3], q[4], q[5]});
        QVERIFY((fk.translation() - target.translation()).norm() < 1e-6);
        QVERIFY((fk.linear() - target.linear()).norm() < 1e-6);
        const auto reported = emulator.controller().snapshot().actualTcpPose;
        QVERIFY((ur3::isometryFromUrPose(reported).translation() - target.translation()).norm() < 1e-9);
    }

    void movejReachesTheJoints() {
        emulators::Ur3Emulator emulator(runningRobot());
        emulator.start();
        ur3::UrScriptSender sender;
        QSignalSpy connected(&sender, &ur3::UrScriptSender::connected);
        sender.connectToRobot("127.0.0.1", emulator.secondaryPort());
        QVERIFY(connected.wait(3000));
        QTRY_VERIFY(emulator.controller().snapshot().timestamp_s > 0.0);
        auto q = emulator.controller().snapshot().actualQ_rad;
        q[0] += 0.05;
        q[2] -= 0.04;
        q[5] += 0.1;
        QVERIFY(sender.sendProgram(QString::fromStdString(protocol::makeJointMoveProgram("to_joints", "test", {q}))));
        QTRY_VERIFY(emulator.controller().interpreter().isRunning());
        QTRY_VERIFY_WITH_TIMEOUT(!emulator.controller().interpreter().isRunning(), 5000);
        const auto reached = emulator.controller().snapshot().actualQ_rad;
        for (int i = 0; i < 6; ++i) QVERIFY2(std::abs(reached[i] - q[i]) < 1e-6, qPrintable(QString::number(i)));
    }

    void watchdogStopsTheArmWhenHeartbeatsStop() {
        emulators::Ur3Emulator emulator(runningRobot());
        emulator.start();
        protocol::UrStreamingProgramSettings program; // watchdog 0.1 s, registers 24.., CB3 cycle
        ur3::RtdeClient rtde;
        ur3::RtdeClientSettings rs;
        rs.outputs = ur3::ur3OutputRecipeNames({program.statusOutputIntRegister});
        rs.inputs = protocol::streamingInputRecipeNames(program);
        QSignalSpy ready(&rtde, &ur3::RtdeClient::ready);
        rtde.connectToRobot("127.0.0.1", emulator.rtdePort(), rs);
        QVERIFY(ready.wait(3000));
        ur3::UrScriptSender sender;
        QSignalSpy connected(&sender, &ur3::UrScriptSender::connected);
        sender.connectToRobot("127.0.0.1", emulator.secondaryPort());
        QVERIFY(connected.wait(3000));

        // The host: one heartbeat and a 10 mm/s downward twist per state package, until told to stop.
        std::int32_t heartbeat = 0;
        bool beating = true;
        int statusSeen = 0;
        connect(&rtde, &ur3::RtdeClient::dataReceived, this, [&](const std::vector<protocol::RtdeValue>& v) {
            statusSeen = ur3::decodeUr3RobotState(rtde.outputRecipe(), v).outputInt[24];
            if (beating) rtde.sendInputs({++heartbeat, std::int32_t{0}, 0.0, 0.0, -0.01, 0.0, 0.0, 0.0});
        });
        QVERIFY(sender.sendProgram(QString::fromStdString(protocol::makeStreamingProgram(program))));
        QTRY_COMPARE(statusSeen, static_cast<int>(protocol::UrStreamingStatus::Running));
        QTRY_VERIFY(moving(emulator));
        const double z0 = flangeOf(emulator).translation().z();
        QTRY_VERIFY(flangeOf(emulator).translation().z() < z0 - 0.001); // it streams downwards

        beating = false;
        QTRY_COMPARE_WITH_TIMEOUT(statusSeen, static_cast<int>(protocol::UrStreamingStatus::WatchdogStopped), 3000);
        QTRY_VERIFY(!moving(emulator));
        QVERIFY(!emulator.controller().interpreter().isRunning());
        // On the controller clock: stopped within the watchdog bound after the last heartbeat.
        const auto& reg = emulator.controller().registers();
        const double stale_s = reg.outputIntChanged_s(24) - reg.inputIntChanged_s(24);
        QVERIFY2(stale_s >= program.watchdog_s - program.cycle_s && stale_s <= program.watchdog_s + 3 * program.cycle_s,
                 qPrintable(QString::number(stale_s)));
        // The snapshot's speed is the pose change over the last cycle: zero one cycle after the stop.
        QTRY_VERIFY(emulator.controller().snapshot().actualTcpSpeed[2] == 0.0);
    }

    void syntaxErrorsAreReported() {
        emulators::Ur3Emulator emulator(runningRobot());
        emulator.start();
        QSignalSpy received(&emulator.secondaryServer(), &emulators::SecondaryServer::programReceived);
        ur3::UrScriptSender sender;
        QSignalSpy connected(&sender, &ur3::UrScriptSender::connected);
        sender.connectToRobot("127.0.0.1", emulator.secondaryPort());
        QVERIFY(connected.wait(3000));
        QVERIFY(sender.sendProgram("def broken():\n  movel(p[0.1, 0.2], a=1.0\nend\n"));
        QVERIFY(received.wait(3000));
        QVERIFY2(received.first().at(1).toString().contains("line 2"), qPrintable(received.first().at(1).toString()));
        QVERIFY(!emulator.controller().interpreter().isRunning());
    }

    // Regression inputs of the URScript fuzz target: a 10,000-deep list killed the emulator (stack
    // overflow in the parser); now each is refused naming the line and the emulator lives on.
    void deepProgramsAreRefusedAndTheEmulatorLives() {
        emulators::Ur3Emulator emulator(runningRobot());
        emulator.start();
        QSignalSpy received(&emulator.secondaryServer(), &emulators::SecondaryServer::programReceived);
        QTcpSocket socket;
        socket.connectToHost("127.0.0.1", emulator.secondaryPort());
        QVERIFY(socket.waitForConnected(3000));
        for (const char* name : {"deep-list", "deep-parentheses", "deep-unary-minus", "deep-while"}) {
            QFile file(QStringLiteral(SNAPID_FUZZ_REGRESSIONS "/urscript/%1.script").arg(name));
            QVERIFY2(file.open(QIODevice::ReadOnly), name);
            socket.write(file.readAll());
            QTRY_COMPARE(received.count(), 1);
            const QString error = received.takeFirst().at(1).toString();
            QVERIFY2(error.contains("nested deeper than 100 levels"), qPrintable(error));
            QVERIFY2(error.startsWith("line "), qPrintable(error));
        }
        // A program without 'end' is refused at 1 MiB and its connection closed.
        const QByteArray endless = "def endless():\n" + QByteArray("  sleep(1)\n").repeated(120000);
        socket.write(endless);
        QTRY_COMPARE_WITH_TIMEOUT(received.count(), 1, 10000);
        QVERIFY2(received.first().at(1).toString().contains("without 'end' refused"),
                 qPrintable(received.first().at(1).toString()));
        QTRY_COMPARE(socket.state(), QAbstractSocket::UnconnectedState);
        // The emulator still runs programs from a new connection.
        received.clear();
        QTcpSocket next;
        next.connectToHost("127.0.0.1", emulator.secondaryPort());
        QVERIFY(next.waitForConnected(3000));
        next.write("def fine():\n  sleep(0.01)\nend\n");
        QTRY_COMPARE(received.count(), 1);
        QCOMPARE(received.first().at(1).toString(), QString());
    }

    // Regression inputs of fuzz_urscript_interpreter (tests/fuzz/regressions/urscript_interpreter):
    // programs that parse but fail when run (a register index or an integer out of range was
    // undefined behaviour, a refused move named no line). Each ends with an error naming its line.
    void runtimeErrorsOfFuzzInputsNameTheLine() {
        emulators::Ur3Emulator emulator(runningRobot());
        emulator.start();
        QSignalSpy received(&emulator.secondaryServer(), &emulators::SecondaryServer::programReceived);
        QSignalSpy errors(&emulator.controller().interpreter(), &emulators::UrScriptInterpreter::runtimeError);
        QTcpSocket socket;
        socket.connectToHost("127.0.0.1", emulator.secondaryPort());
        QVERIFY(socket.waitForConnected(3000));
        const QDir folder(QStringLiteral(SNAPID_FUZZ_REGRESSIONS "/urscript_interpreter"));
        const QStringList names = folder.entryList({QStringLiteral("*.script")}, QDir::Files);
        QVERIFY(names.size() >= 3);
        for (const QString& name : names) {
            received.clear();
            errors.clear();
            QFile file(folder.filePath(name));
            QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(name));
            socket.write(file.readAll());
            QTRY_COMPARE(received.count(), 1);
            QCOMPARE(received.first().at(1).toString(), QString()); // it parses and starts
            QTRY_COMPARE(errors.count(), 1);
            const QString message = errors.first().at(0).toString();
            QVERIFY2(message.contains(QRegularExpression(QStringLiteral(", line [1-9][0-9]*: "))), qPrintable(name + ": " + message));
            QTRY_VERIFY(!emulator.controller().interpreter().isRunning());
        }
    }
};

QTEST_GUILESS_MAIN(TestUr3Motion)
#include "tst_ur3_motion.moc"
