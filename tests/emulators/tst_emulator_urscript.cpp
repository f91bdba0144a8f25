// SPDX-License-Identifier: Apache-2.0
// The emulated controller's URScript interpreter: programs run cycle by cycle on a single-stepped
// world (no wall clock), and their effects are read back from the registers and the arm's pose.
#include "emulators/ur3/EmulatedUrController.h"
#include "emulators/ur3/EmulatedWorld.h"

#include <QSignalSpy>
#include <QTest>

#include <Eigen/Geometry>

#include <string>

using namespace snapid::emulators;

namespace {

/// A world that only moves when stepped, and a controller that is powered on with brakes released.
struct SteppedController {
    EmulatedWorld world;
    EmulatedUrController controller{world, EmulatedUrControllerSettings{.poweredOnAtStart = true},
                                    Ur3FaultInjection{}};

    /// Steps until the running program ends or `maxCycles` have run; returns the cycles run.
    int runToEnd(int maxCycles) {
        int cycles = 0;
        while (controller.interpreter().isRunning() && cycles < maxCycles) {
            world.stepCycles(1);
            ++cycles;
        }
        return cycles;
    }
};

} // namespace

class TestEmulatorUrScript : public QObject {
    Q_OBJECT
private slots:
    void loopsAndBranchesComputeOnRegisters();
    void sleepBlocksForWholeCycles();
    void movelReachesTheTargetPose();
    void syntaxErrorIsRefusedWithItsLine();
    void runtimeErrorEndsTheProgramWithItsCause();
    void programIsRefusedWhilePoweredOff();
};

void TestEmulatorUrScript::loopsAndBranchesComputeOnRegisters() {
    SteppedController c;
    c.controller.registers().setInputInt(2, 5, 0.0);
    QSignalSpy ended(&c.controller.interpreter(), &UrScriptInterpreter::programEnded);
    const std::string program = "def sum_to_n():\n"
                                "  n = read_input_integer_register(2)\n"
                                "  i = 0\n"
                                "  s = 0\n"
                                "  while i < n:\n"
                                "    i = i + 1\n"
                                "    s = s + i\n"
                                "  end\n"
                                "  if s == 15:\n"
                                "    write_output_integer_register(3, s)\n"
                                "  elif s > 15:\n"
                                "    write_output_integer_register(3, -1)\n"
                                "  else:\n"
                                "    write_output_integer_register(3, -2)\n"
                                "  end\n"
                                "  write_output_float_register(4, s / 2)\n"
                                "end\n";
    QCOMPARE(c.controller.startProgram(program), std::string());
    QVERIFY(c.controller.interpreter().isRunning());
    QCOMPARE(c.controller.interpreter().programName(), std::string("sum_to_n"));
    c.runToEnd(100);
    QVERIFY(!c.controller.interpreter().isRunning());
    QCOMPARE(c.controller.registers().outputInt(3), 15);
    QCOMPARE(c.controller.registers().outputDouble(4), 7.5);
    QCOMPARE(ended.count(), 1);
    QCOMPARE(ended.at(0).at(0).toString(), QStringLiteral("sum_to_n"));
    QCOMPARE(ended.at(0).at(1).toString(), QString()); // ran to its end
}

void TestEmulatorUrScript::sleepBlocksForWholeCycles() {
    SteppedController c;
    const std::string program = "def wait_a_bit():\n"
                                "  write_output_integer_register(5, 1)\n"
                                "  sleep(0.1)\n"
                                "  write_output_integer_register(5, 2)\n"
                                "end\n";
    QCOMPARE(c.controller.startProgram(program), std::string());
    c.world.stepCycles(2);
    QCOMPARE(c.controller.registers().outputInt(5), 1);
    // 0.1 s is 12.5 cycles of 8 ms: after 10 more cycles the program still sleeps.
    c.world.stepCycles(10);
    QCOMPARE(c.controller.registers().outputInt(5), 1);
    QVERIFY(c.controller.interpreter().isRunning());
    c.world.stepCycles(8);
    QCOMPARE(c.controller.registers().outputInt(5), 2);
    QVERIFY(!c.controller.interpreter().isRunning());
}

void TestEmulatorUrScript::movelReachesTheTargetPose() {
    SteppedController c;
    c.world.stepCycles(1);
    const Eigen::Isometry3d start = c.controller.interpreter().flangeInBase();
    const auto pose = c.controller.snapshot().actualTcpPose;
    const Eigen::Vector3d rotation(pose[3], pose[4], pose[5]);
    // 10 mm up in the base frame, same orientation.
    const std::string program = "def lift():\n"
                                "  movel(p[" + std::to_string(pose[0]) + ", " + std::to_string(pose[1]) + ", " +
                                std::to_string(pose[2] + 0.010) + ", " + std::to_string(rotation[0]) + ", " +
                                std::to_string(rotation[1]) + ", " + std::to_string(rotation[2]) +
                                "], a=1.2, v=0.05)\n"
                                "  write_output_integer_register(6, 1)\n"
                                "end\n";
    QCOMPARE(c.controller.startProgram(program), std::string());
    c.world.stepCycles(5);
    QCOMPARE(c.controller.registers().outputInt(6), 0); // still moving: the next line waits
    const int cycles = c.runToEnd(1000);
    QVERIFY2(!c.controller.interpreter().isRunning(), "movel did not finish in 8 s");
    QVERIFY(cycles > 20); // 10 mm at <= 50 mm/s takes >= 0.2 s = 25 cycles
    QCOMPARE(c.controller.registers().outputInt(6), 1);
    const Eigen::Isometry3d end = c.controller.interpreter().flangeInBase();
    const Eigen::Vector3d moved = end.translation() - start.translation();
    // std::to_string keeps 6 decimals (1 um): the pose is exact to that.
    QVERIFY2((moved - Eigen::Vector3d(0.0, 0.0, 0.010)).norm() < 1e-5,
             qPrintable(QStringLiteral("moved %1 %2 %3").arg(moved.x()).arg(moved.y()).arg(moved.z())));
    QVERIFY(Eigen::AngleAxisd(start.linear().transpose() * end.linear()).angle() < 1e-5);
}

void TestEmulatorUrScript::syntaxErrorIsRefusedWithItsLine() {
    SteppedController c;
    const std::string refusal = c.controller.startProgram("def broken():\n  x = = 1\nend\n");
    QVERIFY2(refusal.rfind("line 2:", 0) == 0, refusal.c_str());
    QVERIFY(!c.controller.interpreter().isRunning());
}

void TestEmulatorUrScript::runtimeErrorEndsTheProgramWithItsCause() {
    SteppedController c;
    QSignalSpy errors(&c.controller.interpreter(), &UrScriptInterpreter::runtimeError);
    QSignalSpy ended(&c.controller.interpreter(), &UrScriptInterpreter::programEnded);
    QCOMPARE(c.controller.startProgram("def bad_register():\n"
                                       "  write_output_integer_register(3, 1)\n"
                                       "  write_output_integer_register(99, 1)\n"
                                       "  write_output_integer_register(3, 2)\n"
                                       "end\n"),
             std::string());
    c.runToEnd(10);
    QVERIFY(!c.controller.interpreter().isRunning());
    QCOMPARE(c.controller.registers().outputInt(3), 1); // the line after the error never ran
    QCOMPARE(errors.count(), 1);
    const QString message = errors.at(0).at(0).toString();
    QVERIFY2(message.contains(QStringLiteral("register")) && message.contains(QStringLiteral("99")),
             qPrintable(message));
    QCOMPARE(ended.count(), 1);
    QVERIFY(!ended.at(0).at(1).toString().isEmpty());
}

void TestEmulatorUrScript::programIsRefusedWhilePoweredOff() {
    EmulatedWorld world;
    EmulatedUrController controller(world, EmulatedUrControllerSettings{}, Ur3FaultInjection{});
    const std::string refusal = controller.startProgram("def p():\n  sleep(0.1)\nend\n");
    QVERIFY2(refusal.find("POWER_OFF") != std::string::npos, refusal.c_str());
    QVERIFY(!controller.interpreter().isRunning());
}

QTEST_GUILESS_MAIN(TestEmulatorUrScript)
#include "tst_emulator_urscript.moc"
