// SPDX-License-Identifier: Apache-2.0
#include "emulators/FaultClock.h"
#include "emulators/ur3/Ur3Emulator.h"

#include "emulators/ur3/DashboardServer.h"
#include "emulators/ur3/RtdeServer.h"
#include "emulators/ur3/SecondaryServer.h"

#include <QHostAddress>
#include <QLoggingCategory>

#include <stdexcept>

Q_LOGGING_CATEGORY(lcUr3Emulator, "snapid.emulator.ur3")

namespace snapid::emulators {

namespace {
EmulatedWorldSettings worldSettingsFor(const Ur3EmulatorSettings& s) {
    EmulatedWorldSettings w = s.world;
    w.controllerPeriod_s = 1.0 / s.controllerVersion.maxOutputFrequency_Hz();
    return w;
}
QHostAddress addressOf(const QString& text) {
    QHostAddress a;
    if (text == QLatin1String("localhost")) return QHostAddress::LocalHost;
    if (!a.setAddress(text)) throw std::invalid_argument("UR3 emulator: bind address '" + text.toStdString() + "' is not an IP address");
    return a;
}
} // namespace

Ur3Emulator::Ur3Emulator(const Ur3EmulatorSettings& settings, QObject* parent) : QObject(parent), _settings(settings) {
    const QHostAddress bind = addressOf(settings.bindAddress);
    _world = std::make_unique<EmulatedWorld>(worldSettingsFor(settings));
    _controller = std::make_unique<EmulatedUrController>(*_world, settings.controller, settings.faults);
    RtdeServerSettings rtde;
    rtde.bindAddress = bind;
    rtde.port = settings.rtdePort;
    rtde.controllerVersion = settings.controllerVersion;
    rtde.maxProtocolVersion = settings.maxRtdeProtocolVersion;
    rtde.inputsInUse = settings.rtdeInputsInUse;
    _rtde = std::make_unique<RtdeServer>(*_controller, rtde, settings.faults);
    DashboardServerSettings dash;
    dash.bindAddress = bind;
    dash.port = settings.dashboardPort;
    dash.robotModel = settings.robotModel;
    dash.polyscopeVersionReply = settings.polyscopeVersionReply;
    dash.latency_ms = settings.faults.latency_ms;
    _dashboard = std::make_unique<DashboardServer>(*_controller, dash);
    SecondaryServerSettings secondary;
    secondary.bindAddress = bind;
    secondary.port = settings.secondaryPort;
    _secondary = std::make_unique<SecondaryServer>(*_controller, secondary);

    connect(_rtde.get(), &RtdeServer::clientConnected, this, [this] {
        if (!_firstClient_s) _firstClient_s = _world->time_s();
    });
    connect(_controller.get(), &EmulatedUrController::cycleDone, this, [this](double t_s) {
        const double after = _settings.faults.dropConnectionAfter_s;
        if (after > 0.0 && !_dropFired && _firstClient_s && t_s - *_firstClient_s >= after) {
            _dropFired = true;
            qCWarning(lcUr3Emulator).noquote() << "injected fault: dropping every client connection" << monotonicStamp();
            dropAllConnections();
        }
    });
}

Ur3Emulator::~Ur3Emulator() = default;

void Ur3Emulator::start() {
    _rtde->listen();
    _dashboard->listen();
    _secondary->listen();
    _world->start();
    qCInfo(lcUr3Emulator).noquote() << "UR3 emulator running, controller"
                                    << QString::fromStdString(_settings.controllerVersion.text()) << "at"
                                    << 1.0 / _world->controllerPeriod_s() << "Hz";
}

void Ur3Emulator::stop() {
    _world->stop();
    dropAllConnections();
}

quint16 Ur3Emulator::rtdePort() const { return _rtde->port(); }
quint16 Ur3Emulator::dashboardPort() const { return _dashboard->port(); }
quint16 Ur3Emulator::secondaryPort() const { return _secondary->port(); }

void Ur3Emulator::dropAllConnections() {
    _rtde->dropAllConnections();
    _dashboard->dropAllConnections();
    _secondary->dropAllConnections();
}

} // namespace snapid::emulators
