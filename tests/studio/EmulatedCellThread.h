// SPDX-License-Identifier: Apache-2.0
// The emulated UR3 and FT300 (in-process, on their own thread, loopback ports chosen by the
// system) for the Studio's tests, and a cell description naming its ports.
#pragma once

#include "emulators/cell/EmulatedCell.h"
#include "emulators/ft300/Ft300TcpEmulator.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QThread>

namespace snapid::test {

/// The emulated cell on its own thread: the Studio's worker blocks in the drivers' calls while
/// the emulator's event loop must keep serving them.
class EmulatedCellThread {
public:
    EmulatedCellThread() {
        snapid::emulators::EmulatedCellSettings settings;
        settings.robot.rtdePort = 0;
        settings.robot.dashboardPort = 0;
        settings.robot.secondaryPort = 0;
        settings.robot.controller.poweredOnAtStart = true; // no "power on" step in this test
        settings.urcapPort = 0;
        _thread.start();
        _context = new QObject;
        _context->moveToThread(&_thread);
        QMetaObject::invokeMethod(_context, [this, settings] {
            try {
                _cell = new snapid::emulators::EmulatedCell(settings);
                _cell->start();
            } catch (const std::exception& e) {
                _error = QString::fromStdString(e.what());
            }
        }, Qt::BlockingQueuedConnection);
    }
    ~EmulatedCellThread() {
        QMetaObject::invokeMethod(_context, [this] {
            delete _cell;
            delete _context;
        }, Qt::BlockingQueuedConnection);
        _thread.quit();
        _thread.wait();
    }
    EmulatedCellThread(const EmulatedCellThread&) = delete;
    EmulatedCellThread& operator=(const EmulatedCellThread&) = delete;

    QString error() const { return _error; }

    /// The URCap's sensor stream goes silent (true) or streams again: a stalled sensor, now.
    void setSensorStalled(bool stalled) {
        QMetaObject::invokeMethod(_context, [this, stalled] {
            if (auto* stream = _cell->urcapStream()) stream->setStalled(stalled);
        }, Qt::BlockingQueuedConnection);
    }

    /// A cell description naming this emulator's ports, with the virtual cell's abort limits (its
    /// contact is the virtual cell's, stiffer than a real part: see resources/cells/emulated.json).
    QString writeDescription(const QString& folder) {
        QJsonObject robot;
        QJsonObject sensor;
        QMetaObject::invokeMethod(_context, [&] {
            robot = {{"host", "127.0.0.1"},
                     {"rtdePort", _cell->robot().rtdePort()},
                     {"secondaryPort", _cell->robot().secondaryPort()},
                     {"dashboardPort", _cell->robot().dashboardPort()}};
            sensor = {{"link", "urcap"}, {"port", _cell->urcapPort()}};
        }, Qt::BlockingQueuedConnection);
        const QJsonObject cell{{"format", "snapid-cell"},
                               {"version", 1},
                               {"kind", "ur3"},
                               {"name", "emulated-test"},
                               {"robot", robot},
                               {"sensor", sensor},
                               // 250 ms: a loaded CI machine must not trip the sensor
                               // watchdog in tests that are not about it.
                               {"safety", QJsonObject{{"abortForce_N", 200}, {"abortTorque_Nm", 8},
                                                      {"watchdogTimeout_ms", 250}}}};
        const QString path = folder + QStringLiteral("/cell.json");
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly)) return {};
        f.write(QJsonDocument(cell).toJson());
        return path;
    }

private:
    QThread _thread;
    QObject* _context = nullptr;
    snapid::emulators::EmulatedCell* _cell = nullptr;
    QString _error;
};

} // namespace snapid::test
