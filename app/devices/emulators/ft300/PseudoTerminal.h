// SPDX-License-Identifier: Apache-2.0
// A pseudo-terminal pair: the emulator holds the master, a serial driver opens the slave path.
#pragma once

#include <QString>

namespace snapid::emulators {

/// Opens a pty (posix_openpt, grantpt, unlockpt) and keeps the slave side open as well. Without
/// that, the master reports a hang-up (POLLHUP, read() fails with EIO) whenever no driver has the
/// port open -- as between the driver's Modbus client closing it and its stream port reopening
/// it -- and a read notifier on the master would spin. Held open, the terminal's termios settings
/// also persist, and bytes written while the driver has it closed wait in the slave's input
/// queue as in a USB adapter's buffer. The slave is set raw (no echo, no line editing, no CR/LF
/// mapping), so the binary protocol passes unchanged whatever the driver's settings.
class PseudoTerminal {
public:
    PseudoTerminal() = default;
    ~PseudoTerminal() { close(); }
    PseudoTerminal(const PseudoTerminal&) = delete;
    PseudoTerminal& operator=(const PseudoTerminal&) = delete;

    /// Opens a new pair; false with errorString() on failure.
    bool open();
    /// Closes both sides: a driver with the slave open sees a hang-up.
    void close();
    bool isOpen() const { return _master >= 0; }

    /// Non-blocking master descriptor (what the device side reads and writes).
    int masterFd() const { return _master; }
    /// e.g. "/dev/pts/3".
    const QString& slavePath() const { return _slavePath; }
    const QString& errorString() const { return _error; }

    /// Writes to the master; bytes the slave's full input queue refuses are dropped, as a real
    /// line drops them when nobody reads. Returns the bytes written.
    qint64 write(const char* data, qint64 size);

private:
    int _master = -1;
    int _slave = -1;
    QString _slavePath;
    QString _error;
};

} // namespace snapid::emulators
