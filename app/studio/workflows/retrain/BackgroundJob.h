// SPDX-License-Identifier: Apache-2.0
// One piece of long work of the retrain workflow (training, validation, a t_span sweep) on a
// worker thread, with progress the GUI polls and a cancel flag; the GUI thread never waits on it.
#pragma once

#include <QFutureWatcher>
#include <QMutex>
#include <QObject>
#include <QString>
#include <QTimer>

#include <atomic>
#include <functional>
#include <memory>

namespace snapid::studio {

class BackgroundJob : public QObject {
    Q_OBJECT
public:
    /// What the work sees: the cancel flag, and report() to publish progress (any thread, cheap:
    /// the GUI picks up the latest value ten times a second).
    class Context {
    public:
        const std::atomic<bool>& cancel() const { return _cancel; }
        void report(const QString& text, int done, int total);

    private:
        friend class BackgroundJob;
        std::atomic<bool> _cancel{false};
        QMutex _mutex;
        QString _text;
        int _done = 0;
        int _total = 0;
        bool _changed = false;
    };
    /// Runs on the worker thread. Throws snapid::Cancelled when it saw the cancel flag.
    using Work = std::function<void(Context& context)>;

    explicit BackgroundJob(QObject* parent = nullptr);
    ~BackgroundJob() override;

    /// Starts `work`; false (nothing starts) while another work runs.
    bool start(const QString& name, Work work);
    bool isRunning() const { return _running; }
    QString name() const { return _name; }
    /// Asks the running work to stop; finished(name, true, {}) follows once it has.
    void cancel();

signals:
    void progress(const QString& text, int done, int total);
    /// On the GUI thread. `error` is empty when the work completed; `cancelled` when it stopped early.
    void finished(const QString& name, bool cancelled, const QString& error);

private:
    struct Outcome {
        bool cancelled = false;
        QString error;
    };
    void pollProgress();
    void onFinished();

    QString _name;
    bool _running = false;
    std::shared_ptr<Context> _context;
    QFutureWatcher<Outcome> _watcher;
    QTimer _poll;
};

} // namespace snapid::studio
