// SPDX-License-Identifier: Apache-2.0
// RTDE client against the emulator's RTDE server: handshake, v2 -> v1 fallback, NOT_FOUND and
// IN_USE refusals, streaming at the configured rate, inputs into the registers.
#include "protocol/ur/UrScriptProgram.h"
#include "emulators/ur3/Ur3Emulator.h"
#include "drivers/ur3/RtdeClient.h"
#include "drivers/ur3/Ur3RobotState.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

#include <memory>

using namespace snapid;
using snapid::ur3::RtdeClient;
using snapid::ur3::RtdeClientSettings;

namespace {

emulators::Ur3EmulatorSettings loopbackSettings() {
    emulators::Ur3EmulatorSettings s;
    s.rtdePort = s.dashboardPort = s.secondaryPort = 0;
    return s;
}

RtdeClientSettings clientSettings(double frequency_Hz = 0.0) {
    RtdeClientSettings c;
    c.frequency_Hz = frequency_Hz;
    c.outputs = ur3::ur3OutputRecipeNames({24});
    c.inputs = protocol::streamingInputRecipeNames();
    return c;
}

} // namespace

class TestUr3Rtde : public QObject {
    Q_OBJECT
private slots:
    void handshakeNegotiatesV2AndStreams() {
        emulators::Ur3Emulator emulator(loopbackSettings());
        emulator.start();
        RtdeClient client;
        QSignalSpy ready(&client, &RtdeClient::ready);
        QSignalSpy data(&client, &RtdeClient::dataReceived);
        client.connectToRobot("127.0.0.1", emulator.rtdePort(), clientSettings());
        QVERIFY(ready.wait(5000));
        QCOMPARE(client.protocolVersion(), 2);
        QCOMPARE(client.controllerVersion().text(), std::string("3.15.7.106331"));
        QCOMPARE(client.frequency_Hz(), 125.0); // CB3 maximum when none is asked for
        QCOMPARE(client.outputRecipe().names.size(), clientSettings().outputs.size());
        QVERIFY(client.outputRecipe().indexOf("actual_TCP_pose").has_value());
        QVERIFY(data.wait(2000));
        const auto state = ur3::decodeUr3RobotState(client.outputRecipe(), data.last().at(0).value<std::vector<protocol::RtdeValue>>());
        QCOMPARE(state.robotMode, static_cast<std::int32_t>(protocol::UrRobotMode::PowerOff));
        QCOMPARE(state.safetyMode, static_cast<std::int32_t>(protocol::UrSafetyMode::Normal));
        // The pose is the emulated flange: about 20 cm above the TCP, which sits above the fixture.
        QVERIFY(state.actualTcpPose[2] > 0.2);
    }

    void fallsBackToV1OnAnOldController() {
        auto settings = loopbackSettings();
        settings.maxRtdeProtocolVersion = 1;
        emulators::Ur3Emulator emulator(settings);
        emulator.start();
        RtdeClient client;
        QSignalSpy ready(&client, &RtdeClient::ready);
        QSignalSpy data(&client, &RtdeClient::dataReceived);
        client.connectToRobot("127.0.0.1", emulator.rtdePort(), clientSettings(50.0));
        QVERIFY(ready.wait(5000));
        QCOMPARE(client.protocolVersion(), 1);
        QCOMPARE(client.frequency_Hz(), 125.0); // v1 carries no frequency: the robot's maximum
        QVERIFY(data.wait(2000));               // v1 data packages (no recipe id) decode
    }

    void unknownOutputIsAClearError() {
        emulators::Ur3Emulator emulator(loopbackSettings());
        emulator.start();
        RtdeClient client;
        QSignalSpy errors(&client, &RtdeClient::errorOccurred);
        auto c = clientSettings();
        c.outputs.push_back("actual_TCP_pose_typo");
        client.connectToRobot("127.0.0.1", emulator.rtdePort(), c);
        QVERIFY(errors.wait(5000));
        const QString message = errors.first().at(0).toString();
        QVERIFY2(message.contains("actual_TCP_pose_typo"), qPrintable(message));
        QTRY_COMPARE(client.state(), RtdeClient::State::Disconnected);
    }

    void inputInUseIsAClearError() {
        auto settings = loopbackSettings();
        settings.rtdeInputsInUse = {"input_int_register_24"};
        emulators::Ur3Emulator emulator(settings);
        emulator.start();
        RtdeClient client;
        QSignalSpy errors(&client, &RtdeClient::errorOccurred);
        client.connectToRobot("127.0.0.1", emulator.rtdePort(), clientSettings());
        QVERIFY(errors.wait(5000));
        const QString message = errors.first().at(0).toString();
        QVERIFY2(message.contains("input_int_register_24") && message.contains("in use"), qPrintable(message));
    }

    void connectionRefusedIsAClearError() {
        quint16 closedPort = 0;
        {
            emulators::Ur3Emulator emulator(loopbackSettings());
            emulator.start();
            closedPort = emulator.rtdePort();
        }
        RtdeClient client;
        QSignalSpy errors(&client, &RtdeClient::errorOccurred);
        client.connectToRobot("127.0.0.1", closedPort, clientSettings());
        QVERIFY(errors.wait(5000));
        QVERIFY2(errors.first().at(0).toString().contains("refused"), qPrintable(errors.first().at(0).toString()));
    }

    void streamsAtTheConfiguredRate_data() {
        QTest::addColumn<int>("major");
        QTest::addColumn<double>("requested_Hz");
        QTest::addColumn<double>("expected_Hz");
        QTest::newRow("CB3 default") << 3 << 0.0 << 125.0;
        QTest::newRow("CB3 25 Hz") << 3 << 25.0 << 25.0;
        QTest::newRow("CB3 capped") << 3 << 500.0 << 125.0;
        QTest::newRow("e-Series 250 Hz") << 5 << 250.0 << 250.0;
    }
    void streamsAtTheConfiguredRate() {
        QFETCH(int, major);
        QFETCH(double, requested_Hz);
        QFETCH(double, expected_Hz);
        auto settings = loopbackSettings();
        settings.controllerVersion = {static_cast<std::uint32_t>(major), major == 5 ? 11u : 15u, 7u, 106331u};
        emulators::Ur3Emulator emulator(settings);
        emulator.start();
        RtdeClient client;
        QSignalSpy ready(&client, &RtdeClient::ready);
        std::vector<double> stamps;
        connect(&client, &RtdeClient::dataReceived, this, [&](const std::vector<protocol::RtdeValue>& v) {
            stamps.push_back(ur3::decodeUr3RobotState(client.outputRecipe(), v).timestamp_s);
        });
        client.connectToRobot("127.0.0.1", emulator.rtdePort(), clientSettings(requested_Hz));
        QVERIFY(ready.wait(5000));
        QCOMPARE(client.frequency_Hz(), expected_Hz);
        // Count packages over one wall-clock second (tolerant: a loaded machine delays some) ...
        QElapsedTimer wall;
        wall.start();
        const std::size_t before = stamps.size();
        QTRY_VERIFY_WITH_TIMEOUT(wall.elapsed() >= 1000, 3000);
        const double received = static_cast<double>(stamps.size() - before) * 1000.0 / static_cast<double>(wall.elapsed());
        QVERIFY2(received > 0.6 * expected_Hz && received < 1.4 * expected_Hz, qPrintable(QString::number(received)));
        // ... and on the controller clock the spacing is exactly the period.
        QVERIFY(stamps.size() > 10);
        const double spacing = (stamps.back() - stamps.front()) / static_cast<double>(stamps.size() - 1);
        QVERIFY2(std::abs(spacing - 1.0 / expected_Hz) < 0.05 / expected_Hz, qPrintable(QString::number(spacing)));
    }

    void inputsReachTheRegisters() {
        emulators::Ur3Emulator emulator(loopbackSettings());
        emulator.start();
        RtdeClient client;
        QSignalSpy ready(&client, &RtdeClient::ready);
        client.connectToRobot("127.0.0.1", emulator.rtdePort(), clientSettings());
        QVERIFY(ready.wait(5000));
        QVERIFY(client.sendInputs({std::int32_t{7}, std::int32_t{1}, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6}));
        QTRY_COMPARE(emulator.controller().registers().inputInt(24), 7);
        QCOMPARE(emulator.controller().registers().inputInt(25), 1);
        QCOMPARE(emulator.controller().registers().inputDouble(29), 0.6);
    }

    void textMessagesAreSignalled() {
        emulators::Ur3Emulator emulator(loopbackSettings());
        emulator.start();
        RtdeClient client;
        QSignalSpy ready(&client, &RtdeClient::ready);
        QSignalSpy messages(&client, &RtdeClient::textMessageReceived);
        client.connectToRobot("127.0.0.1", emulator.rtdePort(), clientSettings());
        QVERIFY(ready.wait(5000));
        emulator.controller().startProgram("def p():\n  sleep(0.1)\nend\n"); // refused: powered off
        QVERIFY(messages.wait(2000));
        QVERIFY2(messages.first().at(0).toString().contains("POWER_OFF"), qPrintable(messages.first().at(0).toString()));
    }
};

QTEST_GUILESS_MAIN(TestUr3Rtde)
#include "tst_ur3_rtde.moc"
