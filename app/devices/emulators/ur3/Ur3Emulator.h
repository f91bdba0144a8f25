// SPDX-License-Identifier: Apache-2.0
// The whole emulated UR3 on loopback: world, controller, RTDE, dashboard and secondary servers,
// and the fault injection, built from one settings struct.
#pragma once

#include "protocol/ur/RtdeProtocol.h"
#include "emulators/ur3/EmulatedUrController.h"
#include "emulators/ur3/EmulatedWorld.h"
#include "emulators/ur3/Ur3FaultInjection.h"

#include <QObject>
#include <QString>

#include <memory>
#include <string>
#include <vector>

namespace snapid::emulators {

class RtdeServer;
class DashboardServer;
class SecondaryServer;

struct Ur3EmulatorSettings {
    QString bindAddress = QStringLiteral("127.0.0.1"); ///< loopback unless asked otherwise
    quint16 rtdePort = 30004;      ///< 0: any free port (see Ur3Emulator::rtdePort())
    quint16 dashboardPort = 29999;
    quint16 secondaryPort = 30002;
    /// 3.x = CB3 (125 Hz controller), 5.x = e-Series (500 Hz); sets the controller period.
    snapid::protocol::UrControlVersion controllerVersion{3, 15, 7, 106331};
    std::uint16_t maxRtdeProtocolVersion = 2;
    std::vector<std::string> rtdeInputsInUse; ///< answered IN_USE (a fieldbus owns them)
    std::string robotModel = "UR3";
    std::string polyscopeVersionReply = "URSoftware 3.15.7.106331 (Mar 03 2023)";
    EmulatedWorldSettings world;          ///< controllerPeriod_s is overwritten from the version
    EmulatedUrControllerSettings controller;
    Ur3FaultInjection faults;
};

/// Construct, then start() on the thread whose event loop will run it (the CLI's main thread, or a
/// worker QThread in tests). Everything runs on that thread; world().inspect()/latestRawSample()
/// and controller().snapshot()/registers() may be read from others.
class Ur3Emulator : public QObject {
    Q_OBJECT
public:
    explicit Ur3Emulator(const Ur3EmulatorSettings& settings = {}, QObject* parent = nullptr);
    ~Ur3Emulator() override;

    /// Listens on the three ports and starts the world clock. Throws std::runtime_error with a
    /// one-line reason (e.g. the port is in use).
    void start();
    void stop();

    quint16 rtdePort() const;
    quint16 dashboardPort() const;
    quint16 secondaryPort() const;

    EmulatedWorld& world() { return *_world; }
    EmulatedUrController& controller() { return *_controller; }
    RtdeServer& rtdeServer() { return *_rtde; }
    SecondaryServer& secondaryServer() { return *_secondary; }
    const Ur3EmulatorSettings& settings() const { return _settings; }

    /// Closes every client connection now (also what the dropConnectionAfter_s fault does).
    void dropAllConnections();

private:
    Ur3EmulatorSettings _settings;
    std::unique_ptr<EmulatedWorld> _world;
    std::unique_ptr<EmulatedUrController> _controller;
    std::unique_ptr<RtdeServer> _rtde;
    std::unique_ptr<DashboardServer> _dashboard;
    std::unique_ptr<SecondaryServer> _secondary;
    std::optional<double> _firstClient_s;
    bool _dropFired = false;
};

} // namespace snapid::emulators
