// SPDX-License-Identifier: Apache-2.0
#include "emulators/cell/EmulatedCell.h"

#include "emulators/ft300/Ft300PtyEmulator.h"
#include "emulators/ft300/Ft300TcpEmulator.h"

#include <QHostAddress>

#include <stdexcept>

namespace snapid::emulators {

namespace {

QString where(const QString& address, quint16 port) {
    const bool loopback = QHostAddress(address).isLoopback();
    return QStringLiteral("%1:%2%3").arg(address).arg(port).arg(loopback ? QStringLiteral(" (loopback only)")
                                                                         : QStringLiteral(" (reachable from the network)"));
}

} // namespace

EmulatedCell::EmulatedCell(const EmulatedCellSettings& settings, QObject* parent)
    : QObject(parent), _settings(settings), _robot(settings.robot) {
    // Both sensor faces read the robot emulator's world: the raw wrench of the contact model.
    EmulatedWorld* world = &_robot.world();
    const Ft300ReadingSource fromWorld = [world](double) { return world->latestRawSample(); };
    if (_settings.urcapStream) {
        Ft300TcpEmulatorSettings tcp;
        tcp.bindAddress = QHostAddress(_settings.robot.bindAddress);
        tcp.port = _settings.urcapPort;
        tcp.faults = _settings.sensorFaults;
        _urcap = std::make_unique<Ft300TcpEmulator>(tcp);
        _urcap->setSource(fromWorld);
    }
    if (_settings.serialPty) {
        Ft300PtyEmulatorSettings pty;
        pty.faults = _settings.sensorFaults;
        _pty = std::make_unique<Ft300PtyEmulator>(pty);
        _pty->setSource(fromWorld);
    }
}

EmulatedCell::~EmulatedCell() = default;

void EmulatedCell::start() {
    _robot.start();
    if (_urcap && !_urcap->start())
        throw std::runtime_error("FT300 URCap stream on port " + std::to_string(_settings.urcapPort) + ": " +
                                 _urcap->errorString().toStdString());
    if (_pty && !_pty->start())
        throw std::runtime_error("FT300 pseudo-terminal: " + _pty->errorString().toStdString());
}

void EmulatedCell::stop() {
    if (_pty) _pty->stop();
    if (_urcap) _urcap->stop();
    _robot.stop();
}

quint16 EmulatedCell::urcapPort() const { return _urcap ? _urcap->port() : 0; }

QStringList EmulatedCell::endpoints() const {
    const QString address = _settings.robot.bindAddress;
    QStringList lines;
    lines << tr("UR3 RTDE                  %1").arg(where(address, _robot.rtdePort()))
          << tr("UR3 secondary (URScript)  %1").arg(where(address, _robot.secondaryPort()))
          << tr("UR3 dashboard             %1").arg(where(address, _robot.dashboardPort()));
    if (_urcap) lines << tr("FT300 URCap stream        %1").arg(where(address, _urcap->port()));
    if (_pty) lines << tr("FT300 serial (Modbus RTU) %1 (this machine only)").arg(_pty->slavePath());
    return lines;
}

} // namespace snapid::emulators
