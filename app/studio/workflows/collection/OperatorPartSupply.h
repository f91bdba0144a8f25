// SPDX-License-Identifier: Apache-2.0
// A real cell's part supply through the operator: the worker thread's "put a new part in the
// gripper" and "is the part seated?" become prompts on the GUI thread (the collection wizard's Run
// page, else a small non-modal box), and the worker waits for the answer. The GUI thread never
// waits; the worker's wait ends with snapid::Cancelled when the cell is stopped.
#pragma once

#include <QObject>
#include <QString>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>

namespace snapid::studio {

class OperatorPartSupply : public QObject {
    Q_OBJECT
public:
    enum class Question { NewPart, PartSeated };

    explicit OperatorPartSupply(QObject* parent = nullptr);

    // ---- worker thread ----
    /// Blocks until the operator placed a new part; throws snapid::Cancelled when cancelled.
    void askForNewPart(std::uint64_t trialSeed);
    /// Blocks until the operator answered; throws snapid::Cancelled when cancelled.
    bool askPartSeated();
    /// The running job's cancel flag (nullptr: none); checked while waiting.
    void setJobCancelFlag(const std::atomic<bool>* cancel) { _jobCancel = cancel; }

    // ---- GUI thread ----
    bool isAsking() const;
    Question question() const { return _question; }
    QString questionText() const { return _text; }

public slots:
    /// The operator's answer to the open question (true: done / yes).
    void answer(bool yes);
    /// Ends the worker's wait with snapid::Cancelled (the window's Stop).
    void cancel();

signals:
    /// GUI thread: a question is open (show it until questionClosed).
    void questionAsked(snapid::studio::OperatorPartSupply::Question question, const QString& text);
    void questionClosed();

private:
    bool ask(Question question, const QString& text);

    mutable std::mutex _mutex;
    std::condition_variable _answered;
    std::optional<bool> _answer;
    bool _open = false;
    bool _cancelled = false;
    std::atomic<const std::atomic<bool>*> _jobCancel{nullptr};
    Question _question = Question::NewPart; // GUI thread
    QString _text;                           // GUI thread
};

} // namespace snapid::studio
