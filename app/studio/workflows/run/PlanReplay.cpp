// SPDX-License-Identifier: Apache-2.0
#include "workflows/run/PlanReplay.h"

#include <QDateTime>

namespace snapid::studio::run {

PlanReplay::PlanReplay(QObject* parent) : QObject(parent) {
    _timer.setInterval(33);
    connect(&_timer, &QTimer::timeout, this, &PlanReplay::onTick);
}

void PlanReplay::start(std::vector<ReplayFrame> frames) {
    _frames = std::move(frames);
    _index = 0;
    if (_frames.empty()) return;
    _start_ms = QDateTime::currentMSecsSinceEpoch();
    _timer.start();
}

void PlanReplay::onTick() {
    const double t = _frames.empty() ? 0.0 : _frames.front().t_s + (QDateTime::currentMSecsSinceEpoch() - _start_ms) / 1000.0;
    while (_index + 1 < _frames.size() && _frames[_index + 1].t_s <= t) ++_index;
    if (_index < _frames.size()) emit frame(_frames[_index]);
    if (_index + 1 >= _frames.size()) {
        _timer.stop();
        emit finished();
    }
}

} // namespace snapid::studio::run
