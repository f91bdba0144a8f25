// SPDX-License-Identifier: Apache-2.0
#include "drivers/ft300/Ft300SerialSensor.h"

#include "drivers/ft300/Ft300SerialLink.h"
#include "drivers/ft300/SteadyClock.h"

namespace snapid::ft300 {

Ft300SerialSensor::Ft300SerialSensor(const Ft300SerialSettings& settings, QObject* parent)
    : QObject(parent), _settings(settings), _link(new Ft300SerialLink(settings, _fanout)) {
    qRegisterMetaType<snapid::ft300::SensorLinkState>();
    qRegisterMetaType<snapid::ft300::Ft300DeviceInfo>();
    _thread.setObjectName(QStringLiteral("FT300 serial I/O"));
    _link->moveToThread(&_thread);
    connect(&_thread, &QThread::finished, _link, &QObject::deleteLater);
    // Signal to signal: queued onto this object's thread.
    connect(_link, &Ft300SerialLink::stateChanged, this, &Ft300SerialSensor::stateChanged);
    connect(_link, &Ft300SerialLink::deviceInfoRead, this, &Ft300SerialSensor::deviceInfoRead);
    connect(_link, &Ft300SerialLink::errorOccurred, this, &Ft300SerialSensor::errorOccurred);
    connect(_link, &Ft300SerialLink::streamStalled, this, &Ft300SerialSensor::streamStalled);
    connect(_link, &Ft300SerialLink::streamResumed, this, &Ft300SerialSensor::streamResumed);
    connect(_link, &Ft300SerialLink::crcErrorsChanged, this, &Ft300SerialSensor::crcErrorsChanged);
    _thread.start();
}

Ft300SerialSensor::~Ft300SerialSensor() {
    QMetaObject::invokeMethod(_link, &Ft300SerialLink::shutdown, Qt::BlockingQueuedConnection);
    _thread.quit();
    _thread.wait();
}

void Ft300SerialSensor::start() {
    QMetaObject::invokeMethod(
        _link, [link = _link] { link->start(true); }, Qt::QueuedConnection);
}

void Ft300SerialSensor::readDeviceInfo() {
    QMetaObject::invokeMethod(
        _link, [link = _link] { link->start(false); }, Qt::QueuedConnection);
}

void Ft300SerialSensor::stop() {
    QMetaObject::invokeMethod(_link, &Ft300SerialLink::stop, Qt::QueuedConnection);
}

SensorLinkState Ft300SerialSensor::state() const {
    return _link->state();
}
QString Ft300SerialSensor::lastError() const {
    return _link->lastError();
}
Ft300DeviceInfo Ft300SerialSensor::deviceInfo() const {
    return _link->deviceInfo();
}
snapid::protocol::Ft300StreamCounters Ft300SerialSensor::streamCounters() const {
    return _link->counters();
}
double Ft300SerialSensor::now_s() const {
    return steadyClockNow_s();
}

} // namespace snapid::ft300
