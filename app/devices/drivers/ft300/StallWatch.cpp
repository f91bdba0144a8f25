// SPDX-License-Identifier: Apache-2.0
#include "drivers/ft300/StallWatch.h"

#include "drivers/ft300/SteadyClock.h"

#include <QTimer>

#include <algorithm>
#include <cmath>

namespace snapid::ft300 {

StallWatch::StallWatch(double timeout_s, QObject* parent)
    : QObject(parent), _detector(timeout_s), _timer(new QTimer(this)) {
    _timer->setSingleShot(true);
    _timer->setTimerType(Qt::PreciseTimer);
    connect(_timer, &QTimer::timeout, this, &StallWatch::_check);
}

void StallWatch::_armFor(double remaining_s) {
    // +1 ms so the check lands after the bound, not on it.
    _timer->start(std::max(1, static_cast<int>(std::ceil(remaining_s * 1000.0)) + 1));
}

void StallWatch::start(double t_s) {
    _detector.start(t_s);
    _reported = false;
    _armFor(_detector.timeout_s());
}

void StallWatch::stop() {
    _detector.stop();
    _timer->stop();
    _reported = false;
}

void StallWatch::frameReceived(double t_s) {
    _detector.frameReceived(t_s);
    _reported = false;
    // Re-arming on every frame costs one timer restart per 10 ms; cheaper than a polling timer.
    _armFor(_detector.timeout_s());
}

void StallWatch::_check() {
    const double now = steadyClockNow_s();
    const auto silence = _detector.silence_s(now);
    if (!silence)
        return;
    if (_detector.isStalled(now)) {
        if (!_reported) {
            _reported = true;
            emit stalled(*silence);
        }
        return;
    }
    _armFor(_detector.timeout_s() - *silence);
}

} // namespace snapid::ft300
