// SPDX-License-Identifier: Apache-2.0
#include "emulators/ft300/PseudoTerminal.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

namespace snapid::emulators {

namespace {
QString systemError(const char* what) {
    return QStringLiteral("%1: %2").arg(QLatin1String(what),
                                        QString::fromLocal8Bit(std::strerror(errno)));
}
} // namespace

bool PseudoTerminal::open() {
    close();
    _master = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (_master < 0) {
        _error = systemError("posix_openpt");
        return false;
    }
    if (::grantpt(_master) != 0 || ::unlockpt(_master) != 0) {
        _error = systemError("grantpt/unlockpt");
        close();
        return false;
    }
    const char* name = ::ptsname(_master);
    if (!name) {
        _error = systemError("ptsname");
        close();
        return false;
    }
    _slavePath = QString::fromLocal8Bit(name);
    _slave = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (_slave < 0) {
        _error = systemError("open slave");
        close();
        return false;
    }
    termios settings{};
    if (::tcgetattr(_slave, &settings) != 0) {
        _error = systemError("tcgetattr");
        close();
        return false;
    }
    ::cfmakeraw(&settings);
    settings.c_cflag |= CLOCAL | CREAD;
    ::cfsetispeed(&settings, B19200);
    ::cfsetospeed(&settings, B19200);
    if (::tcsetattr(_slave, TCSANOW, &settings) != 0) {
        _error = systemError("tcsetattr");
        close();
        return false;
    }
    _error.clear();
    return true;
}

void PseudoTerminal::close() {
    if (_slave >= 0)
        ::close(_slave);
    if (_master >= 0)
        ::close(_master);
    _slave = -1;
    _master = -1;
}

qint64 PseudoTerminal::write(const char* data, qint64 size) {
    if (_master < 0)
        return -1;
    qint64 written = 0;
    while (written < size) {
        const ssize_t n = ::write(_master, data + written, static_cast<size_t>(size - written));
        if (n < 0) {
            if (errno == EINTR)
                continue;
            break; // EAGAIN: the queue is full; the rest is lost as on a real line
        }
        written += n;
    }
    return written;
}

} // namespace snapid::emulators
