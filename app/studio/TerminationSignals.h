// SPDX-License-Identifier: Apache-2.0
// SIGTERM, SIGINT and SIGHUP as a Qt signal on the GUI thread, so the Studio stops a motion under
// way and quits in order (run log, campaign, settings written) instead of dying mid-move. The
// handler only writes one byte to a socket pair; a QSocketNotifier reads it in the event loop.
#pragma once

#include <QObject>

class QSocketNotifier;

namespace snapid::studio {

class TerminationSignals : public QObject {
    Q_OBJECT
public:
    /// Installs the handlers (one instance per process); the destructor restores the defaults.
    explicit TerminationSignals(QObject* parent = nullptr);
    ~TerminationSignals() override;

signals:
    /// One of the signals arrived (its number).
    void terminationRequested(int signal);

private:
    void onReadable();

    QSocketNotifier* _notifier = nullptr;
};

} // namespace snapid::studio
