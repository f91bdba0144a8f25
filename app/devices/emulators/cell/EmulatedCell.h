// SPDX-License-Identifier: Apache-2.0
// The whole emulated cell in one process: the UR3 emulator and the FT300 emulators fed by the same
// EmulatedWorld, so the sensor reads the contact forces of the motion the robot emulator makes.
#pragma once

#include "emulators/ft300/Ft300EmulatorFaults.h"
#include "emulators/ur3/Ur3Emulator.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <memory>

namespace snapid::emulators {

class Ft300PtyEmulator;
class Ft300TcpEmulator;

struct EmulatedCellSettings {
    Ur3EmulatorSettings robot;
    bool urcapStream = true;        ///< the URCap's FT300 stream server, as on the real controller
    quint16 urcapPort = 63351;      ///< 0: any free port
    bool serialPty = false;         ///< also the FT300 on a pseudo-terminal (Modbus RTU + stream)
    Ft300EmulatorFaults sensorFaults;
};

/// Construct, then start() on the thread whose event loop runs it. Everything binds to
/// settings.robot.bindAddress (loopback unless asked).
class EmulatedCell : public QObject {
    Q_OBJECT
public:
    explicit EmulatedCell(const EmulatedCellSettings& settings = {}, QObject* parent = nullptr);
    ~EmulatedCell() override;

    /// Starts every server. Throws std::runtime_error with a one-line reason.
    void start();
    void stop();

    /// One line per endpoint for the user ("RTDE 127.0.0.1:30004 (loopback only)", the pty path).
    QStringList endpoints() const;

    Ur3Emulator& robot() { return _robot; }
    Ft300TcpEmulator* urcapStream() { return _urcap.get(); }
    Ft300PtyEmulator* serialPty() { return _pty.get(); }
    quint16 urcapPort() const;

private:
    EmulatedCellSettings _settings;
    Ur3Emulator _robot;
    std::unique_ptr<Ft300TcpEmulator> _urcap;
    std::unique_ptr<Ft300PtyEmulator> _pty;
};

} // namespace snapid::emulators
