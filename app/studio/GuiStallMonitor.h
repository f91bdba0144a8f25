// Measures whether the GUI thread blocks: a 10 ms timer whose lateness is the time the event
// loop could not run. Read by the status log, the tests and the benchmarks.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace snapid::studio {

class GuiStallMonitor : public QObject {
    Q_OBJECT
public:
    static constexpr int kPeriod_ms = 10;
    static constexpr double kStallThreshold_ms = 50.0; ///< the issue's bound on a blocked GUI thread

    explicit GuiStallMonitor(QObject* parent = nullptr);

    void start();
    void stop();
    /// Forgets the figures so far (e.g. before a measured interval).
    void reset();

    /// The largest lateness seen (ms): how long the event loop was blocked at worst.
    double maxLateness_ms() const { return _max_ms; }
    /// How many ticks came more than kStallThreshold_ms late.
    int stallCount() const { return _stalls; }
    int tickCount() const { return _ticks; }

signals:
    /// A tick came more than kStallThreshold_ms late.
    void stalled(double lateness_ms);

private:
    void tick();

    QTimer _timer;
    QElapsedTimer _clock;
    qint64 _last_ns = -1;
    double _max_ms = 0.0;
    int _stalls = 0;
    int _ticks = 0;
};

} // namespace snapid::studio
