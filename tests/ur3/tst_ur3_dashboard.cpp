// SPDX-License-Identifier: Apache-2.0
// Dashboard client against the emulator's dashboard server: greeting, power on and brake release,
// modes, model and version, program state, protective stop and its explicit unlock.
#include "protocol/ur/DashboardProtocol.h"
#include "emulators/ur3/Ur3Emulator.h"
#include "drivers/ur3/DashboardClient.h"

#include <QSignalSpy>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTest>

using namespace snapid;
using protocol::DashboardCommand;
using ur3::DashboardClient;

namespace {
emulators::Ur3EmulatorSettings loopbackSettings() {
    emulators::Ur3EmulatorSettings s;
    s.rtdePort = s.dashboardPort = s.secondaryPort = 0;
    return s;
}
} // namespace

class TestUr3Dashboard : public QObject {
    Q_OBJECT

    // Sends one command and returns its reply line.
    QString ask(DashboardClient& client, DashboardCommand command) {
        QSignalSpy replies(&client, &DashboardClient::replyReceived);
        const int id = client.send(command);
        if (id == 0 || !replies.wait(3000)) return QStringLiteral("<no reply>");
        return replies.first().at(2).toString();
    }

private slots:
    void commandsAndReplies() {
        emulators::Ur3Emulator emulator(loopbackSettings());
        emulator.start();
        DashboardClient client;
        QSignalSpy connected(&client, &DashboardClient::connected);
        client.connectToRobot("127.0.0.1", emulator.dashboardPort());
        QVERIFY(connected.wait(3000));
        QVERIFY(client.isConnected());

        QCOMPARE(protocol::parseRobotModelReply(ask(client, DashboardCommand::GetRobotModel).toStdString()), std::string("UR3"));
        QCOMPARE(protocol::parsePolyscopeVersionReply(ask(client, DashboardCommand::PolyscopeVersion).toStdString()),
                 std::string("3.15.7.106331"));
        QCOMPARE(protocol::parseRobotModeReply(ask(client, DashboardCommand::RobotMode).toStdString()), protocol::UrRobotMode::PowerOff);
        QCOMPARE(protocol::parseSafetyStatusReply(ask(client, DashboardCommand::SafetyStatus).toStdString()), protocol::UrSafetyMode::Normal);
        QCOMPARE(protocol::parseProgramStateReply(ask(client, DashboardCommand::ProgramState).toStdString()).state,
                 protocol::DashboardProgramRunState::Stopped);

        // Brakes cannot be released before power on.
        QVERIFY(!protocol::parseDashboardActionReply(DashboardCommand::BrakeRelease, ask(client, DashboardCommand::BrakeRelease).toStdString()).succeeded);
        QVERIFY(protocol::parseDashboardActionReply(DashboardCommand::PowerOn, ask(client, DashboardCommand::PowerOn).toStdString()).succeeded);
        QTRY_COMPARE(protocol::parseRobotModeReply(ask(client, DashboardCommand::RobotMode).toStdString()), protocol::UrRobotMode::Idle);
        QVERIFY(protocol::parseDashboardActionReply(DashboardCommand::BrakeRelease, ask(client, DashboardCommand::BrakeRelease).toStdString()).succeeded);
        QTRY_COMPARE(protocol::parseRobotModeReply(ask(client, DashboardCommand::RobotMode).toStdString()), protocol::UrRobotMode::Running);

        // A running program shows as PLAYING; stop ends it.
        QCOMPARE(emulator.controller().startProgram("def waiting():\n  sleep(30.0)\nend\n"), std::string());
        QTRY_COMPARE(protocol::parseProgramStateReply(ask(client, DashboardCommand::ProgramState).toStdString()).state,
                     protocol::DashboardProgramRunState::Playing);
        QCOMPARE(protocol::parseProgramStateReply(ask(client, DashboardCommand::ProgramState).toStdString()).programName, std::string("waiting"));
        QVERIFY(protocol::parseDashboardActionReply(DashboardCommand::Stop, ask(client, DashboardCommand::Stop).toStdString()).succeeded);
        QTRY_COMPARE(protocol::parseProgramStateReply(ask(client, DashboardCommand::ProgramState).toStdString()).state,
                     protocol::DashboardProgramRunState::Stopped);

        // A protective stop stays until the explicit unlock.
        emulator.controller().triggerProtectiveStop("test");
        QTRY_COMPARE(protocol::parseSafetyModeReply(ask(client, DashboardCommand::SafetyMode).toStdString()), protocol::UrSafetyMode::ProtectiveStop);
        QVERIFY(!emulator.controller().startProgram("def p():\n  sleep(0.1)\nend\n").empty());
        QVERIFY(protocol::parseDashboardActionReply(DashboardCommand::CloseSafetyPopup, ask(client, DashboardCommand::CloseSafetyPopup).toStdString()).succeeded);
        QVERIFY(protocol::parseDashboardActionReply(DashboardCommand::UnlockProtectiveStop,
                                                ask(client, DashboardCommand::UnlockProtectiveStop).toStdString()).succeeded);
        QTRY_COMPARE(protocol::parseSafetyModeReply(ask(client, DashboardCommand::SafetyMode).toStdString()), protocol::UrSafetyMode::Normal);

        QVERIFY(protocol::parseDashboardActionReply(DashboardCommand::PowerOff, ask(client, DashboardCommand::PowerOff).toStdString()).succeeded);
        QTRY_COMPARE(protocol::parseRobotModeReply(ask(client, DashboardCommand::RobotMode).toStdString()), protocol::UrRobotMode::PowerOff);
    }

    void notADashboardServerIsAClearError() {
        emulators::Ur3Emulator emulator(loopbackSettings());
        emulator.start();
        DashboardClient client;
        QSignalSpy errors(&client, &DashboardClient::errorOccurred);
        client.connectToRobot("127.0.0.1", emulator.rtdePort(), 1.0); // RTDE sends no greeting
        QVERIFY(errors.wait(3000));
        QVERIFY2(errors.first().at(0).toString().contains("greeting"), qPrintable(errors.first().at(0).toString()));
    }

    // A peer that greets like a dashboard server and then sends a line without end: the client
    // refuses it at 4096 bytes instead of buffering forever.
    void endlessReplyLineIsAClearError() {
        QTcpServer peer;
        QVERIFY(peer.listen(QHostAddress::LocalHost, 0));
        DashboardClient client;
        QSignalSpy connected(&client, &DashboardClient::connected);
        QSignalSpy errors(&client, &DashboardClient::errorOccurred);
        client.connectToRobot("127.0.0.1", peer.serverPort());
        QVERIFY(peer.waitForNewConnection(3000));
        QTcpSocket* socket = peer.nextPendingConnection();
        socket->write("Connected: Universal Robots Dashboard Server\n");
        QVERIFY(connected.wait(3000));
        socket->write(QByteArray(64 * 1024, 'x'));
        QTRY_VERIFY(!errors.isEmpty());
        QVERIFY2(errors.first().at(0).toString().contains("a line longer than 4096 bytes"),
                 qPrintable(errors.first().at(0).toString()));
        QVERIFY(!client.isConnected());
    }
};

QTEST_GUILESS_MAIN(TestUr3Dashboard)
#include "tst_ur3_dashboard.moc"
