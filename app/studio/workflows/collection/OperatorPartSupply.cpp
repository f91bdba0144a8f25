// SPDX-License-Identifier: Apache-2.0
#include "workflows/collection/OperatorPartSupply.h"

#include "method/Error.h"

#include <QMetaObject>

#include <chrono>

namespace snapid::studio {

OperatorPartSupply::OperatorPartSupply(QObject* parent) : QObject(parent) {}

void OperatorPartSupply::askForNewPart(std::uint64_t trialSeed) {
    (void)trialSeed; // a real part has no seed
    ask(Question::NewPart, tr("Pull the assembled part apart, put a new male part in the gripper, then press Done."));
}

bool OperatorPartSupply::askPartSeated() {
    return ask(Question::PartSeated, tr("Is the part fully snapped in and seated?"));
}

bool OperatorPartSupply::ask(Question question, const QString& text) {
    {
        std::lock_guard<std::mutex> lock(_mutex);
        _answer.reset();
        _open = true;
        _cancelled = false;
    }
    QMetaObject::invokeMethod(this, [this, question, text] {
        _question = question;
        _text = text;
        emit questionAsked(question, text);
    }, Qt::QueuedConnection);

    std::unique_lock<std::mutex> lock(_mutex);
    // Wakes on the answer or Stop; polls the job's own cancel flag (set by CellSession::stop).
    for (;;) {
        if (_answer || _cancelled) break;
        const std::atomic<bool>* job = _jobCancel.load();
        if (job && job->load()) _cancelled = true;
        else _answered.wait_for(lock, std::chrono::milliseconds(20));
    }
    _open = false;
    const bool cancelled = _cancelled && !_answer;
    const bool yes = _answer.value_or(false);
    lock.unlock();
    QMetaObject::invokeMethod(this, [this] { emit questionClosed(); }, Qt::QueuedConnection);
    if (cancelled) throw snapid::Cancelled();
    return yes;
}

bool OperatorPartSupply::isAsking() const {
    std::lock_guard<std::mutex> lock(_mutex);
    return _open;
}

void OperatorPartSupply::answer(bool yes) {
    std::lock_guard<std::mutex> lock(_mutex);
    if (!_open) return;
    _answer = yes;
    _answered.notify_all();
}

void OperatorPartSupply::cancel() {
    std::lock_guard<std::mutex> lock(_mutex);
    if (!_open) return;
    _cancelled = true;
    _answered.notify_all();
}

} // namespace snapid::studio
