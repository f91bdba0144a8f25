// SPDX-License-Identifier: Apache-2.0
#include "GuiStallMonitor.h"

#include <QLoggingCategory>

#include <chrono>
#include <thread>

#ifdef __linux__
#include <execinfo.h>
#include <pthread.h>
#include <signal.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>
#endif

namespace snapid::studio {

// A developer's diagnostic: debug messages, off unless QT_LOGGING_RULES="snapid.studio.stall.debug=true"
// (then on stderr and in the Messages dock); the counts above are always kept.
Q_LOGGING_CATEGORY(lcStall, "snapid.studio.stall", QtInfoMsg)

namespace {

struct ThreadUsage {
    double cpu_ms = 0.0;
    long waits = 0, preemptions = 0;
};

// The calling thread's CPU time and context switches.
ThreadUsage threadUsage() {
    ThreadUsage u;
#ifdef __linux__
    timespec ts{};
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) == 0) u.cpu_ms = ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
    rusage r{};
    if (getrusage(RUSAGE_THREAD, &r) == 0) {
        u.waits = r.ru_nvcsw;
        u.preemptions = r.ru_nivcsw;
    }
#endif
    return u;
}

#ifdef __linux__
// Async-signal-safe enough for a diagnostic: backtrace() was called once before (loads libgcc),
// backtrace_symbols_fd() writes without allocating.
void printStack(int) {
    void* frames[48];
    const int n = backtrace(frames, 48);
    static const char header[] = "snapid.studio.stall: GUI thread stack while blocked:\n";
    [[maybe_unused]] const auto written = write(STDERR_FILENO, header, sizeof header - 1);
    backtrace_symbols_fd(frames, n, STDERR_FILENO);
}
#endif

} // namespace

/// Watches the ticks from another thread; when the GUI thread is 50 ms late it signals it, and the
/// signal handler prints the GUI thread's stack (where it is blocked, once per stall).
class GuiStallMonitor::Watchdog {
public:
    explicit Watchdog(const QElapsedTimer& clock) : _clock(clock) {
#ifdef __linux__
        _gui = pthread_self();
        void* warm[2];
        backtrace(warm, 2);
        struct sigaction action {};
        action.sa_handler = printStack;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART;
        sigaction(SIGUSR2, &action, nullptr);
        _thread = std::thread([this] { run(); });
#endif
    }
    ~Watchdog() {
        _quit = true;
        if (_thread.joinable()) _thread.join();
    }
    void ticked(qint64 now_ns) {
        _lastTick_ns = now_ns;
        _signalled = false;
    }

private:
    void run() {
#ifdef __linux__
        while (!_quit) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            const qint64 last = _lastTick_ns.load();
            if (last < 0 || _signalled) continue;
            const double late_ms = double(_clock.nsecsElapsed() - last) / 1e6 - kPeriod_ms;
            if (late_ms > kStallThreshold_ms) {
                _signalled = true;
                pthread_kill(_gui, SIGUSR2);
            }
        }
#endif
    }
    const QElapsedTimer& _clock;
    std::atomic<qint64> _lastTick_ns{-1};
    std::atomic<bool> _signalled{false};
    std::atomic<bool> _quit{false};
#ifdef __linux__
    pthread_t _gui{};
#endif
    std::thread _thread;
};

GuiStallMonitor::GuiStallMonitor(QObject* parent) : QObject(parent) {
    _timer.setTimerType(Qt::PreciseTimer);
    _timer.setInterval(kPeriod_ms);
    connect(&_timer, &QTimer::timeout, this, &GuiStallMonitor::tick);
}

GuiStallMonitor::~GuiStallMonitor() = default;

void GuiStallMonitor::start() {
    _clock.start();
    _last_ns = -1;
    if (!_watchdog && qEnvironmentVariableIntValue("SNAPID_STALL_BACKTRACE") == 1)
        _watchdog = std::make_unique<Watchdog>(_clock);
    _timer.start();
}

void GuiStallMonitor::stop() {
    _timer.stop();
    _watchdog.reset();
}

void GuiStallMonitor::reset() {
    _max_ms = 0.0;
    _stalls = 0;
    _ticks = 0;
    _last_ns = -1;
    _worst = {};
}

void GuiStallMonitor::tick() {
    const qint64 now_ns = _clock.nsecsElapsed();
    const ThreadUsage usage = threadUsage();
    if (_last_ns >= 0) {
        const double lateness_ms = static_cast<double>(now_ns - _last_ns) / 1e6 - kPeriod_ms;
        ++_ticks;
        const StallCause cause{lateness_ms, usage.cpu_ms - _lastCpu_ms, usage.waits - _lastWaits,
                               usage.preemptions - _lastPreemptions};
        if (lateness_ms > _max_ms) {
            _max_ms = lateness_ms;
            _worst = cause;
        }
        if (lateness_ms > kStallThreshold_ms) {
            ++_stalls;
            qCDebug(lcStall, "GUI thread blocked for %.0f ms (its CPU time meanwhile %.0f ms, %ld waits, %ld preemptions)",
                   lateness_ms, cause.cpu_ms, cause.waits, cause.preemptions);
            emit stalled(lateness_ms);
        }
    }
    _last_ns = now_ns;
    _lastCpu_ms = usage.cpu_ms;
    _lastWaits = usage.waits;
    _lastPreemptions = usage.preemptions;
    if (_watchdog) _watchdog->ticked(now_ns);
}

} // namespace snapid::studio
