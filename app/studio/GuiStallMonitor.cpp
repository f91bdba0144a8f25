#include "GuiStallMonitor.h"

#include <QLoggingCategory>

namespace snapid::studio {

Q_LOGGING_CATEGORY(lcStall, "snapid.studio.stall")

GuiStallMonitor::GuiStallMonitor(QObject* parent) : QObject(parent) {
    _timer.setTimerType(Qt::PreciseTimer);
    _timer.setInterval(kPeriod_ms);
    connect(&_timer, &QTimer::timeout, this, &GuiStallMonitor::tick);
}

void GuiStallMonitor::start() {
    _clock.start();
    _last_ns = -1;
    _timer.start();
}

void GuiStallMonitor::stop() { _timer.stop(); }

void GuiStallMonitor::reset() {
    _max_ms = 0.0;
    _stalls = 0;
    _ticks = 0;
    _last_ns = -1;
}

void GuiStallMonitor::tick() {
    const qint64 now_ns = _clock.nsecsElapsed();
    if (_last_ns >= 0) {
        const double lateness_ms = static_cast<double>(now_ns - _last_ns) / 1e6 - kPeriod_ms;
        ++_ticks;
        if (lateness_ms > _max_ms) _max_ms = lateness_ms;
        if (lateness_ms > kStallThreshold_ms) {
            ++_stalls;
            qCInfo(lcStall, "GUI thread blocked for %.0f ms", lateness_ms);
            emit stalled(lateness_ms);
        }
    }
    _last_ns = now_ns;
}

} // namespace snapid::studio
