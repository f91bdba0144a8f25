// SPDX-License-Identifier: Apache-2.0
// The FT300 on a pseudo-terminal: Modbus RTU slave, then the 100 Hz binary stream until the jam.
#pragma once

#include "protocol/ft300/Ft300Emulation.h"
#include "emulators/ft300/FramePacer.h"
#include "emulators/ft300/Ft300EmulatorFaults.h"
#include "emulators/ft300/Ft300ReadingSource.h"
#include "emulators/ft300/PseudoTerminal.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <random>

class QSocketNotifier;

namespace snapid::emulators {

struct Ft300PtyEmulatorSettings {
    snapid::protocol::Ft300Identity identity; ///< what registers 500..514 report
    std::uint8_t slave = snapid::protocol::ft300::kSlaveId;
    /// false: a device that never answers Modbus (rehearses "no reply": wrong wiring or baud).
    bool answerModbus = true;
    double rate_Hz = 100.0;
    Ft300EmulatorFaults faults;
    std::uint64_t seed = 1; ///< the default resting source and the garbage bytes
};

/// Plays a Robotiq FT300 behind a USB/RS-485 adapter on a local pseudo-terminal (nothing leaves
/// the machine). Runs on the thread that owns it (its event loop must run): the reading source is
/// called there at the frame rate, also while not streaming (registers 180..185 stay current).
class Ft300PtyEmulator : public QObject {
    Q_OBJECT
public:
    explicit Ft300PtyEmulator(const Ft300PtyEmulatorSettings& settings = {},
                              QObject* parent = nullptr);
    ~Ft300PtyEmulator() override;

    /// Opens the pseudo-terminal and starts answering; false with errorString() on failure.
    bool start();
    /// Closes the terminal (a driver holding it sees a hang-up).
    void stop();
    bool isRunning() const { return _pty.isOpen(); }

    /// The path a driver opens, e.g. "/dev/pts/3" (empty before start()).
    QString slavePath() const { return _pty.slavePath(); }
    /// One line for the user: where it is and that it is local.
    QString description() const;
    QString errorString() const { return _error; }

    void setSource(Ft300ReadingSource source);
    const Ft300PtyEmulatorSettings& settings() const { return _settings; }

    // Faults at run time, on top of the settings.
    void setStalled(bool stalled);
    void setSaturated(bool saturated);
    /// Sends `bytes` of line noise before the next frame (never 0x20, the first header byte, so a
    /// driver's CRC error count stays equal to the bad frames sent).
    void injectGarbage(int bytes);
    /// The next `frames` frames carry a wrong CRC.
    void corruptNextCrcs(int frames);
    /// Stops the periodic garbage and bad-CRC faults of the settings.
    void clearPeriodicFaults();
    /// Closes the terminal now, as an unplugged adapter.
    void hangUp();

    bool isStreaming() const { return _sensor.isStreaming(); }
    std::uint64_t framesSent() const { return _framesSent; }
    std::uint64_t badCrcFramesSent() const { return _badCrcFramesSent; }
    std::uint64_t garbageBytesSent() const { return _garbageBytesSent; }
    std::uint64_t modbusRepliesSent() const { return _modbusReplies; }
    /// The emulator's clock (s since construction), as passed to the source.
    double now_s() const { return static_cast<double>(_clock.nsecsElapsed()) * 1e-9; }

signals:
    void streamStarted();
    void streamStopped();
    void hungUp();

private:
    void _readHost();
    void _tick();
    void _send(std::vector<std::uint8_t> bytes);
    void _streamingChanged();
    void _applyTimedFaults(double streamTime_s);
    std::vector<std::uint8_t> _garbage(int bytes);

    Ft300PtyEmulatorSettings _settings;
    Ft300ReadingSource _source;
    snapid::protocol::Ft300EmulatedSensor _sensor;
    PseudoTerminal _pty;
    QSocketNotifier* _readNotifier = nullptr;
    QTimer _timer;
    QElapsedTimer _clock;
    FramePacer _pacer;
    std::mt19937 _noise;
    QString _error;
    bool _wasStreaming = false;
    bool _manualStall = false;
    bool _periodicFaults = true;
    bool _saturationLogged = false;
    double _streamStart_s = 0.0;
    std::uint64_t _streamFrames = 0; ///< frames of the current stream (fault periods count these)
    std::uint64_t _framesSent = 0;
    std::uint64_t _badCrcFramesSent = 0;
    std::uint64_t _garbageBytesSent = 0;
    std::uint64_t _modbusReplies = 0;
};

} // namespace snapid::emulators
