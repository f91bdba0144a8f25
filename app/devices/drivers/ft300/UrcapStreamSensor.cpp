// SPDX-License-Identifier: Apache-2.0
#include "drivers/ft300/UrcapStreamSensor.h"

#include "drivers/ft300/SteadyClock.h"
#include "drivers/ft300/UrcapStreamLink.h"

namespace snapid::ft300 {

UrcapStreamSensor::UrcapStreamSensor(const UrcapStreamSettings& settings, QObject* parent)
    : QObject(parent), _settings(settings), _link(new UrcapStreamLink(settings, _fanout)) {
    qRegisterMetaType<snapid::ft300::SensorLinkState>();
    _thread.setObjectName(QStringLiteral("FT300 URCap I/O"));
    _link->moveToThread(&_thread);
    connect(&_thread, &QThread::finished, _link, &QObject::deleteLater);
    connect(_link, &UrcapStreamLink::stateChanged, this, &UrcapStreamSensor::stateChanged);
    connect(_link, &UrcapStreamLink::errorOccurred, this, &UrcapStreamSensor::errorOccurred);
    connect(_link, &UrcapStreamLink::streamStalled, this, &UrcapStreamSensor::streamStalled);
    connect(_link, &UrcapStreamLink::streamResumed, this, &UrcapStreamSensor::streamResumed);
    connect(_link, &UrcapStreamLink::malformedTuplesChanged, this,
            &UrcapStreamSensor::malformedTuplesChanged);
    _thread.start();
}

UrcapStreamSensor::~UrcapStreamSensor() {
    QMetaObject::invokeMethod(_link, &UrcapStreamLink::stop, Qt::BlockingQueuedConnection);
    _thread.quit();
    _thread.wait();
}

void UrcapStreamSensor::start() {
    QMetaObject::invokeMethod(_link, &UrcapStreamLink::start, Qt::QueuedConnection);
}

void UrcapStreamSensor::stop() {
    QMetaObject::invokeMethod(_link, &UrcapStreamLink::stop, Qt::QueuedConnection);
}

SensorLinkState UrcapStreamSensor::state() const {
    return _link->state();
}
QString UrcapStreamSensor::lastError() const {
    return _link->lastError();
}
snapid::protocol::UrcapStreamCounters UrcapStreamSensor::streamCounters() const {
    return _link->counters();
}
int UrcapStreamSensor::connectionsMade() const {
    return _link->connectionsMade();
}
double UrcapStreamSensor::now_s() const {
    return steadyClockNow_s();
}

} // namespace snapid::ft300
