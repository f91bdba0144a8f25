// SPDX-License-Identifier: Apache-2.0
// Measures whether the GUI thread blocks: a 10 ms timer whose lateness is the time the event
// loop could not run. Read by the status log, the tests and the benchmarks. Each stall is logged
// with what the GUI thread did meanwhile (its CPU time, how often it waited and how often it was
// preempted), and with SNAPID_STALL_BACKTRACE=1 with the GUI thread's stack while it is blocked.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <atomic>
#include <memory>

namespace snapid::studio {

class GuiStallMonitor : public QObject {
    Q_OBJECT
public:
    static constexpr int kPeriod_ms = 10;
    static constexpr double kStallThreshold_ms = 50.0; ///< the issue's bound on a blocked GUI thread

    explicit GuiStallMonitor(QObject* parent = nullptr);
    ~GuiStallMonitor() override;

    void start();
    void stop();
    /// Forgets the figures so far (e.g. before a measured interval).
    void reset();

    /// The largest lateness seen (ms): how long the event loop was blocked at worst.
    double maxLateness_ms() const { return _max_ms; }
    /// How many ticks came more than kStallThreshold_ms late.
    int stallCount() const { return _stalls; }
    int tickCount() const { return _ticks; }

    /// What the GUI thread did during one late tick (Linux; zeros elsewhere).
    struct StallCause {
        double lateness_ms = 0.0;
        double cpu_ms = 0.0;      ///< CPU time the GUI thread used meanwhile: busy computing
        long waits = 0;           ///< voluntary context switches: waited for a lock, I/O, a sleep
        long preemptions = 0;     ///< involuntary ones: other threads or processes had the cores
    };
    /// The worst stall's cause (the one of maxLateness_ms()).
    StallCause worstStall() const { return _worst; }

signals:
    /// A tick came more than kStallThreshold_ms late.
    void stalled(double lateness_ms);

private:
    class Watchdog;
    void tick();

    QTimer _timer;
    QElapsedTimer _clock;
    qint64 _last_ns = -1;
    double _lastCpu_ms = 0.0;
    long _lastWaits = 0, _lastPreemptions = 0;
    double _max_ms = 0.0;
    int _stalls = 0;
    int _ticks = 0;
    StallCause _worst;
    std::unique_ptr<Watchdog> _watchdog; // only with SNAPID_STALL_BACKTRACE
};

} // namespace snapid::studio
