// SPDX-License-Identifier: Apache-2.0
// The emulated controller's RTDE server against a client written on the protocol layer's encoders
// (not the driver): version negotiation, controller version, output and input recipes, the
// streamed controller state on a single-stepped world, refusals, and a bad package.
#include "emulators/ur3/EmulatedUrController.h"
#include "emulators/ur3/EmulatedWorld.h"
#include "emulators/ur3/RtdeServer.h"

#include <QElapsedTimer>
#include <QTcpSocket>
#include <QTest>

#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <vector>

using namespace snapid::cell;
using namespace snapid::protocol;
using namespace snapid::emulators;

namespace {

/// An RTDE client on a raw socket: sends encoded packages, cuts replies with RtdeFrameReader.
class RawRtdeClient {
public:
    explicit RawRtdeClient(quint16 port) {
        _socket.connectToHost(QHostAddress::LocalHost, port);
        if (!_socket.waitForConnected(2000)) throw std::runtime_error("cannot connect to the RTDE server");
    }
    void send(const RtdeBytes& bytes) {
        _socket.write(reinterpret_cast<const char*>(bytes.data()), static_cast<qsizetype>(bytes.size()));
        _socket.flush();
    }
    /// The next package, waiting (with the event loop running, so the server answers) up to 2 s.
    std::optional<RtdePackage> next(int timeout_ms = 2000) {
        QElapsedTimer clock;
        clock.start();
        while (true) {
            if (auto p = _reader.next()) return p;
            if (clock.elapsed() > timeout_ms) return std::nullopt;
            QTest::qWait(2);
            const QByteArray bytes = _socket.readAll();
            _reader.feed(std::span(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                   static_cast<std::size_t>(bytes.size())));
        }
    }
    /// The next package of `type`, skipping text messages.
    RtdePackage expect(RtdePackageType type) {
        while (auto p = next()) {
            if (p->type == type) return *p;
            if (p->type != RtdePackageType::TextMessage)
                throw std::runtime_error("unexpected package " + rtdePackageTypeDescription(static_cast<std::uint8_t>(p->type)));
        }
        throw std::runtime_error("no reply of type " + rtdePackageTypeDescription(static_cast<std::uint8_t>(type)));
    }
    bool negotiate(std::uint16_t version) {
        send(encodeRequestProtocolVersion(version));
        return decodeAcceptedReply(expect(RtdePackageType::RequestProtocolVersion),
                                   RtdePackageType::RequestProtocolVersion);
    }
    RtdeRecipeSetupResult setupOutputs(double frequency_Hz, const std::vector<std::string>& names) {
        send(encodeSetupOutputsRequest(2, frequency_Hz, names));
        const RtdeSetupReply reply = decodeSetupReply(expect(RtdePackageType::SetupOutputs), RtdePackageType::SetupOutputs, 2);
        return interpretSetupReply(RtdePackageType::SetupOutputs, names, reply);
    }
    RtdeRecipeSetupResult setupInputs(const std::vector<std::string>& names) {
        send(encodeSetupInputsRequest(names));
        const RtdeSetupReply reply = decodeSetupReply(expect(RtdePackageType::SetupInputs), RtdePackageType::SetupInputs, 2);
        return interpretSetupReply(RtdePackageType::SetupInputs, names, reply);
    }
    bool start() {
        send(encodeStartRequest());
        return decodeAcceptedReply(expect(RtdePackageType::Start), RtdePackageType::Start);
    }
    /// Every package received within `wait_ms`.
    std::vector<RtdePackage> drain(int wait_ms) {
        std::vector<RtdePackage> packages;
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < wait_ms)
            if (auto p = next(wait_ms - static_cast<int>(clock.elapsed()))) packages.push_back(*p);
        return packages;
    }
    QTcpSocket& socket() { return _socket; }

private:
    QTcpSocket _socket;
    RtdeFrameReader _reader;
};

/// A powered-on controller on a world that moves only when stepped, behind an RTDE server on a
/// free port.
struct ServedController {
    explicit ServedController(RtdeServerSettings settings = {}) : server(controller, withFreePort(settings), faults) {
        server.listen();
    }
    static RtdeServerSettings withFreePort(RtdeServerSettings s) {
        s.port = 0;
        return s;
    }
    Ur3FaultInjection faults;
    EmulatedWorld world;
    EmulatedUrController controller{world, EmulatedUrControllerSettings{.poweredOnAtStart = true}, faults};
    RtdeServer server;
};

std::vector<RtdeDataPackage> dataPackages(const std::vector<RtdePackage>& packages, const RtdeRecipe& recipe) {
    std::vector<RtdeDataPackage> data;
    for (const RtdePackage& p : packages)
        if (p.type == RtdePackageType::DataPackage)
            data.push_back(decodeDataPackage(p, 2, RtdeDataDirection::RobotToClient, recipe));
    return data;
}

} // namespace

class TestEmulatorRtdeServer : public QObject {
    Q_OBJECT
private slots:
    void handshakeNegotiatesVersionAndReportsTheController();
    void olderControllerRefusesVersion2();
    void outputRecipeStreamsTheControllerStateEachCycle();
    void outputFrequencyIsHonoured();
    void unknownOutputIsNotFoundAndStartIsRefused();
    void inputRecipeWritesTheRegisters();
    void inputOwnedByAnotherClientIsInUse();
    void badPackageClosesTheConnection();
};

void TestEmulatorRtdeServer::handshakeNegotiatesVersionAndReportsTheController() {
    RtdeServerSettings settings;
    settings.controllerVersion = {3, 15, 7, 106331};
    ServedController c(settings);
    QVERIFY(c.server.port() != 0);
    RawRtdeClient client(c.server.port());
    QVERIFY(client.negotiate(2));
    QCOMPARE(c.server.clientCount(), 1);
    client.send(encodeGetUrControlVersionRequest());
    const UrControlVersion version = decodeUrControlVersionReply(client.expect(RtdePackageType::GetUrControlVersion));
    QCOMPARE(version.text(), std::string("3.15.7.106331"));
    QCOMPARE(version.maxOutputFrequency_Hz(), kRtdeCb3MaxFrequency_Hz);
}

void TestEmulatorRtdeServer::olderControllerRefusesVersion2() {
    RtdeServerSettings settings;
    settings.maxProtocolVersion = 1;
    ServedController c(settings);
    RawRtdeClient client(c.server.port());
    QVERIFY(!client.negotiate(2));
    QCOMPARE(rtdeFallbackProtocolVersion(2), std::optional<std::uint16_t>(1));
    QVERIFY(client.negotiate(1));
}

void TestEmulatorRtdeServer::outputRecipeStreamsTheControllerStateEachCycle() {
    ServedController c;
    RawRtdeClient client(c.server.port());
    QVERIFY(client.negotiate(2));
    const std::vector<std::string> names{"timestamp", "robot_mode", "safety_mode", "runtime_state",
                                         "output_int_register_3", "actual_TCP_pose"};
    const RtdeRecipeSetupResult setup = client.setupOutputs(125.0, names);
    QVERIFY2(setup.ok(), setup.errorText().c_str());
    const std::vector<RtdeType> types{RtdeType::Double, RtdeType::Int32, RtdeType::Int32,
                                      RtdeType::Uint32, RtdeType::Int32, RtdeType::Vector6d};
    QVERIFY(setup.recipe->types == types);
    c.controller.registers().setOutputInt(3, 77, 0.0);
    QVERIFY(client.start());

    c.world.stepCycles(10);
    const auto data = dataPackages(client.drain(300), *setup.recipe);
    QCOMPARE(static_cast<int>(data.size()), 10); // 125 Hz: one package per 8 ms cycle
    const UrControllerSnapshot last = c.controller.snapshot();
    for (std::size_t i = 0; i < data.size(); ++i) {
        const auto& v = data[i].values;
        QCOMPARE(int(data[i].recipeId), int(setup.recipe->id));
        QCOMPARE(std::get<std::int32_t>(v[1]), static_cast<std::int32_t>(UrRobotMode::Running));
        QCOMPARE(std::get<std::int32_t>(v[2]), static_cast<std::int32_t>(UrSafetyMode::Normal));
        QCOMPARE(std::get<std::uint32_t>(v[3]), static_cast<std::uint32_t>(UrRuntimeState::Stopped));
        QCOMPARE(std::get<std::int32_t>(v[4]), 77);
        if (i > 0)
            QVERIFY(std::abs(std::get<double>(v[0]) - std::get<double>(data[i - 1].values[0]) - 0.008) < 1e-9);
    }
    QCOMPARE(std::get<double>(data.back().values[0]), last.timestamp_s);
    QVERIFY((std::get<std::array<double, 6>>(data.back().values[5]) == last.actualTcpPose));
    QCOMPARE(c.server.dataPackagesSent(), 10LL);
}

void TestEmulatorRtdeServer::outputFrequencyIsHonoured() {
    ServedController c;
    RawRtdeClient client(c.server.port());
    QVERIFY(client.negotiate(2));
    const RtdeRecipeSetupResult setup = client.setupOutputs(25.0, {"timestamp"});
    QVERIFY(setup.ok());
    QVERIFY(client.start());
    c.world.stepCycles(50); // 0.4 s of controller time
    const auto data = dataPackages(client.drain(300), *setup.recipe);
    QVERIFY2(data.size() >= 9 && data.size() <= 11, qPrintable(QString::number(data.size())));
    for (std::size_t i = 1; i < data.size(); ++i) {
        const double gap = std::get<double>(data[i].values[0]) - std::get<double>(data[i - 1].values[0]);
        QVERIFY2(gap > 0.04 - 0.008 - 1e-9 && gap < 0.04 + 0.008 + 1e-9, qPrintable(QString::number(gap)));
    }
}

void TestEmulatorRtdeServer::unknownOutputIsNotFoundAndStartIsRefused() {
    ServedController c;
    RawRtdeClient client(c.server.port());
    QVERIFY(client.negotiate(2));
    const RtdeRecipeSetupResult setup = client.setupOutputs(125.0, {"timestamp", "no_such_field"});
    QVERIFY(!setup.ok());
    QVERIFY(setup.notFound == std::vector<std::string>{"no_such_field"});
    QVERIFY(!client.start()); // no output recipe: nothing to stream
}

void TestEmulatorRtdeServer::inputRecipeWritesTheRegisters() {
    ServedController c;
    RawRtdeClient client(c.server.port());
    QVERIFY(client.negotiate(2));
    const RtdeRecipeSetupResult setup = client.setupInputs({"input_int_register_24", "input_double_register_25"});
    QVERIFY2(setup.ok(), setup.errorText().c_str());
    client.send(encodeDataPackage(2, RtdeDataDirection::ClientToRobot, *setup.recipe,
                                  {RtdeValue(std::int32_t{42}), RtdeValue(1.5)}));
    QTRY_COMPARE_WITH_TIMEOUT(c.controller.registers().inputInt(24), 42, 2000);
    QCOMPARE(c.controller.registers().inputDouble(25), 1.5);
}

void TestEmulatorRtdeServer::inputOwnedByAnotherClientIsInUse() {
    ServedController c;
    RawRtdeClient first(c.server.port());
    QVERIFY(first.negotiate(2));
    QVERIFY(first.setupInputs({"input_int_register_24"}).ok());
    RawRtdeClient second(c.server.port());
    QVERIFY(second.negotiate(2));
    const RtdeRecipeSetupResult refused = second.setupInputs({"input_int_register_24"});
    QVERIFY(!refused.ok());
    QVERIFY(refused.inUse == std::vector<std::string>{"input_int_register_24"});
    QVERIFY(second.setupInputs({"input_int_register_25"}).ok()); // another register is free
}

void TestEmulatorRtdeServer::badPackageClosesTheConnection() {
    ServedController c;
    RawRtdeClient client(c.server.port());
    QVERIFY(client.negotiate(2));
    client.send(RtdeBytes{0x00, 0x03, 'X'}); // a type letter RTDE does not have
    const auto message = client.next();
    QVERIFY(message && message->type == RtdePackageType::TextMessage);
    const RtdeTextMessage text = decodeTextMessage(*message, 2);
    QCOMPARE(text.level, RtdeMessageLevel::Error);
    QTRY_COMPARE_WITH_TIMEOUT(client.socket().state(), QAbstractSocket::UnconnectedState, 2000);
    QTRY_COMPARE_WITH_TIMEOUT(c.server.clientCount(), 0, 2000);
}

QTEST_GUILESS_MAIN(TestEmulatorRtdeServer)
#include "tst_emulator_rtde_server.moc"
