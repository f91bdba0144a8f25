// SPDX-License-Identifier: Apache-2.0
// The serial FT300 emulator. The protocol itself (register answers, frames, jam detection) is
// protocol::Ft300EmulatedSensor; this class adds the terminal, the clock, the source and the faults.
#include "emulators/ft300/Ft300PtyEmulator.h"

#include "emulators/FaultClock.h"

#include <QDebug>

#include <QSocketNotifier>

#include <cerrno>
#include <unistd.h>

namespace snapid::emulators {

Ft300PtyEmulator::Ft300PtyEmulator(const Ft300PtyEmulatorSettings& settings, QObject* parent)
    : QObject(parent), _settings(settings), _source(restingFt300Source(settings.seed)),
      _sensor(settings.identity, settings.slave), _pacer(settings.rate_Hz),
      _noise(static_cast<std::mt19937::result_type>(settings.seed)) {
    _clock.start();
    _timer.setTimerType(Qt::PreciseTimer);
    // Half the period: the pacer sends what is due, so late firings do not lower the rate.
    _timer.setInterval(std::max(1, static_cast<int>(500.0 / settings.rate_Hz)));
    connect(&_timer, &QTimer::timeout, this, &Ft300PtyEmulator::_tick);
    if (settings.faults.saturated && settings.faults.faultsAfter_s <= 0.0)
        _sensor.encoder().setSaturated(true);
}

Ft300PtyEmulator::~Ft300PtyEmulator() {
    stop();
}

bool Ft300PtyEmulator::start() {
    stop();
    if (!_pty.open()) {
        _error = tr("cannot open a pseudo-terminal: %1").arg(_pty.errorString());
        return false;
    }
    _readNotifier = new QSocketNotifier(_pty.masterFd(), QSocketNotifier::Read, this);
    connect(_readNotifier, &QSocketNotifier::activated, this, &Ft300PtyEmulator::_readHost);
    _pacer.restart(now_s());
    _timer.start();
    _error.clear();
    return true;
}

void Ft300PtyEmulator::stop() {
    _timer.stop();
    delete _readNotifier;
    _readNotifier = nullptr;
    _pty.close();
}

QString Ft300PtyEmulator::description() const {
    return tr("FT300 emulator on pseudo-terminal %1 (local to this machine): Modbus RTU slave %2, "
              "%3 Hz stream")
        .arg(slavePath())
        .arg(_settings.slave)
        .arg(_settings.rate_Hz);
}

void Ft300PtyEmulator::setSource(Ft300ReadingSource source) {
    _source = std::move(source);
}

void Ft300PtyEmulator::setStalled(bool stalled) {
    // The onset on the monotonic clock, as for a timed stall: tests measure onset to stop.
    if (stalled && !_manualStall)
        qWarning().noquote() << "injected fault: FT300 serial stream stalled" << monotonicStamp();
    _manualStall = stalled;
    _sensor.encoder().setStalled(stalled);
}

void Ft300PtyEmulator::setSaturated(bool saturated) {
    _sensor.encoder().setSaturated(saturated);
}

std::vector<std::uint8_t> Ft300PtyEmulator::_garbage(int bytes) {
    std::vector<std::uint8_t> out;
    std::uniform_int_distribution<int> byte(0, 255);
    while (static_cast<int>(out.size()) < bytes) {
        const auto b = static_cast<std::uint8_t>(byte(_noise));
        if (b != snapid::protocol::kFt300FrameHeader0)
            out.push_back(b);
    }
    return out;
}

void Ft300PtyEmulator::injectGarbage(int bytes) {
    const auto garbage = _garbage(bytes);
    _sensor.encoder().injectGarbage(garbage);
    _garbageBytesSent += garbage.size();
}

void Ft300PtyEmulator::corruptNextCrcs(int frames) {
    _sensor.encoder().corruptNextCrcs(frames);
    _badCrcFramesSent += static_cast<std::uint64_t>(frames);
}

void Ft300PtyEmulator::clearPeriodicFaults() {
    _periodicFaults = false;
}

void Ft300PtyEmulator::hangUp() {
    if (!_pty.isOpen())
        return;
    stop();
    emit hungUp();
}

void Ft300PtyEmulator::_send(std::vector<std::uint8_t> bytes) {
    if (bytes.empty())
        return;
    const auto write = [this, bytes] {
        _pty.write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
    };
    if (_settings.faults.latency_ms > 0)
        QTimer::singleShot(_settings.faults.latency_ms, Qt::PreciseTimer, this, write);
    else
        write();
}

void Ft300PtyEmulator::_readHost() {
    std::uint8_t buffer[512];
    for (;;) {
        const ssize_t n = ::read(_pty.masterFd(), buffer, sizeof buffer);
        if (n <= 0)
            break; // EAGAIN: drained (EIO cannot happen: we hold the slave open)
        if (!_settings.answerModbus && !_sensor.isStreaming())
            continue; // a silent device
        auto reply =
            _sensor.receive(std::span<const std::uint8_t>(buffer, static_cast<std::size_t>(n)));
        if (!reply.empty()) {
            ++_modbusReplies;
            _send(std::move(reply));
        }
        _streamingChanged();
    }
}

void Ft300PtyEmulator::_streamingChanged() {
    const bool streaming = _sensor.isStreaming();
    if (streaming == _wasStreaming)
        return;
    _wasStreaming = streaming;
    if (streaming) {
        _streamStart_s = now_s();
        _streamFrames = 0;
        _periodicFaults = true;
        _pacer.restart(_streamStart_s);
        emit streamStarted();
    } else {
        emit streamStopped();
    }
}

void Ft300PtyEmulator::_applyTimedFaults(double streamTime_s) {
    const Ft300EmulatorFaults& faults = _settings.faults;
    if (faults.dropAfter_s > 0.0 && streamTime_s >= faults.dropAfter_s) {
        qWarning().noquote() << "injected fault: FT300 serial line hung up" << monotonicStamp();
        hangUp();
        return;
    }
    if (faults.stallAfter_s > 0.0 && !_manualStall) {
        const bool stalled =
            streamTime_s >= faults.stallAfter_s &&
            (faults.stallFor_s <= 0.0 || streamTime_s < faults.stallAfter_s + faults.stallFor_s);
        if (stalled && !_sensor.encoder().isStalled())
            qWarning().noquote() << "injected fault: FT300 serial stream stalled" << monotonicStamp();
        _sensor.encoder().setStalled(stalled);
    }
    if (faults.saturated && streamTime_s >= faults.faultsAfter_s && !_saturationLogged) {
        _saturationLogged = true;
        qWarning().noquote() << "injected fault: FT300 serial stream saturated" << monotonicStamp();
        _sensor.encoder().setSaturated(true);
    }
}

void Ft300PtyEmulator::_tick() {
    const double t_s = now_s();
    const int frames = _pacer.due(t_s);
    if (_sensor.isStreaming()) {
        _applyTimedFaults(t_s - _streamStart_s);
        if (!_pty.isOpen())
            return;
    }
    const Ft300EmulatorFaults& faults = _settings.faults;
    for (int i = 0; i < frames; ++i) {
        const auto reading = _source(t_s);
        const bool sending = _sensor.isStreaming() && !_sensor.encoder().isStalled();
        if (sending && _periodicFaults && t_s - _streamStart_s >= faults.faultsAfter_s) {
            // Faults land on the last frame of each period: the first frames of a stream are clean.
            const std::uint64_t index = _streamFrames + 1;
            if (faults.garbageEveryFrames > 0 && index % faults.garbageEveryFrames == 0) {
                qWarning().noquote() << "injected fault: FT300 serial line noise" << monotonicStamp();
                injectGarbage(faults.garbageLength_bytes);
            }
            if (faults.badCrcEveryFrames > 0 && index % faults.badCrcEveryFrames == 0) {
                qWarning().noquote() << "injected fault: FT300 serial frame with a wrong CRC" << monotonicStamp();
                corruptNextCrcs(1);
            }
        }
        auto bytes = _sensor.tick(reading.wrench);
        if (!bytes.empty()) {
            ++_streamFrames;
            ++_framesSent;
            _send(std::move(bytes));
        }
    }
}

} // namespace snapid::emulators
