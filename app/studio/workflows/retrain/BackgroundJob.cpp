// SPDX-License-Identifier: Apache-2.0
#include "workflows/retrain/BackgroundJob.h"
#include "CoreMessageText.h"

#include "method/Error.h"

#include <QMutexLocker>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>

namespace snapid::studio {

void BackgroundJob::Context::report(const QString& text, int done, int total) {
    QMutexLocker lock(&_mutex);
    _text = text;
    _done = done;
    _total = total;
    _changed = true;
}

BackgroundJob::BackgroundJob(QObject* parent) : QObject(parent) {
    _poll.setInterval(100);
    connect(&_poll, &QTimer::timeout, this, &BackgroundJob::pollProgress);
    connect(&_watcher, &QFutureWatcher<Outcome>::finished, this, &BackgroundJob::onFinished);
}

BackgroundJob::~BackgroundJob() {
    // The work holds only its shared context and its own copies; it must not outlive the
    // objects its captures point to, so a window closing mid-training waits for it here.
    if (_running) {
        _context->_cancel = true;
        _watcher.waitForFinished();
    }
}

bool BackgroundJob::start(const QString& name, Work work) {
    if (_running) return false;
    _name = name;
    _running = true;
    _context = std::make_shared<Context>();
    std::shared_ptr<Context> context = _context;
    _watcher.setFuture(QtConcurrent::run([context, work = std::move(work)]() -> Outcome {
        Outcome outcome;
        try {
            work(*context);
            outcome.cancelled = context->_cancel.load();
        } catch (const snapid::Cancelled&) {
            outcome.cancelled = true;
        } catch (const std::exception& e) {
            outcome.error = coreMessageText(e);
            if (outcome.error.isEmpty()) outcome.error = QStringLiteral("unknown error");
        }
        return outcome;
    }));
    _poll.start();
    return true;
}

void BackgroundJob::cancel() {
    if (_running) _context->_cancel = true;
}

void BackgroundJob::pollProgress() {
    if (!_context) return;
    QString text;
    int done = 0, total = 0;
    {
        QMutexLocker lock(&_context->_mutex);
        if (!_context->_changed) return;
        _context->_changed = false;
        text = _context->_text;
        done = _context->_done;
        total = _context->_total;
    }
    emit progress(text, done, total);
}

void BackgroundJob::onFinished() {
    _poll.stop();
    pollProgress();
    Outcome outcome = _watcher.result();
    // A cancel asked for before the result reached the GUI wins: the user must never see a
    // model deployed after pressing Cancel.
    if (_context->_cancel && outcome.error.isEmpty()) outcome.cancelled = true;
    _running = false;
    emit finished(_name, outcome.cancelled, outcome.error);
}

} // namespace snapid::studio
