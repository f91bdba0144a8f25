// SPDX-License-Identifier: Apache-2.0
#include "TerminationSignals.h"

#include <QSocketNotifier>

#include <csignal>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>

namespace snapid::studio {

namespace {
int gPipe[2] = {-1, -1}; // [0] read in the event loop, [1] written by the handler
constexpr int kSignals[] = {SIGTERM, SIGINT, SIGHUP};

void onSignal(int signal) {
    const char byte = static_cast<char>(signal);
    [[maybe_unused]] const ssize_t written = ::write(gPipe[1], &byte, 1); // async-signal-safe
}
} // namespace

TerminationSignals::TerminationSignals(QObject* parent) : QObject(parent) {
    if (gPipe[0] >= 0) throw std::logic_error("TerminationSignals: one instance per process");
    if (::socketpair(AF_UNIX, SOCK_STREAM, 0, gPipe) != 0) throw std::runtime_error("TerminationSignals: socketpair failed");
    _notifier = new QSocketNotifier(gPipe[0], QSocketNotifier::Read, this);
    connect(_notifier, &QSocketNotifier::activated, this, &TerminationSignals::onReadable);
    struct sigaction action = {};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    for (int s : kSignals) ::sigaction(s, &action, nullptr);
}

TerminationSignals::~TerminationSignals() {
    for (int s : kSignals) std::signal(s, SIG_DFL);
    delete _notifier;
    ::close(gPipe[0]);
    ::close(gPipe[1]);
    gPipe[0] = gPipe[1] = -1;
}

void TerminationSignals::onReadable() {
    char byte = 0;
    if (::read(gPipe[0], &byte, 1) == 1) emit terminationRequested(static_cast<unsigned char>(byte));
}

} // namespace snapid::studio
