// SPDX-License-Identifier: Apache-2.0
// Closing and quitting: a motion under way is stopped first, a workflow's unsaved work written first
// (asked unless SIGTERM).
#include "MainWindow.h"

#include "MainWindowLog.h"

#include <QApplication>
#include <QCloseEvent>
#include <QMessageBox>
#include <QPushButton>
#include <QTimer>

namespace snapid::studio {

namespace {
// How long a close waits for the stopped job to end (a stop takes a controller cycle or two, the
// back-off of an abort a second) before the window closes anyway.
constexpr int kStopBeforeClose_ms = 10000;

/// The close question (objectName `name`), open in `*question` while asked (a SIGTERM answers it);
/// true on Yes.
bool askBeforeClose(QWidget* parent, QMessageBox** question, const QString& name, const QString& title,
                    const QString& text, const QString& details, const QString& yes) {
    QMessageBox box(QMessageBox::Warning, title, text, QMessageBox::Yes | QMessageBox::Cancel, parent);
    box.setObjectName(name);
    box.setInformativeText(details);
    box.button(QMessageBox::Yes)->setText(yes);
    box.setDefaultButton(QMessageBox::Cancel);
    box.setEscapeButton(QMessageBox::Cancel);
    *question = &box;
    const int answer = box.exec();
    *question = nullptr;
    return answer == QMessageBox::Yes;
}
} // namespace

void MainWindow::closeEvent(QCloseEvent* event) {
    if (_cell->isBusy() && !_closeWhenStopped) {
        // A motion (or a job between motions) is under way: ask, then stop it and let its job end,
        // so the run log and the campaign record what was done before the window goes.
        event->ignore();
        // (A SIGTERM may also come while the question is open: it answers it.)
        if (_quitWithoutAsking || confirmCloseDuringMotion())
            stopThenClose(_quitWithoutAsking ? "the Studio got SIGTERM during a motion" : "the Studio was closed during a motion");
        return;
    }
    if (const UnsavedWork* work = _closeWhenSaved ? nullptr : unsavedWork()) {
        event->ignore();
        const QString what = work->what();
        if (_quitWithoutAsking || confirmCloseWithUnsavedWork(what))
            saveThenClose(*work, _quitWithoutAsking ? tr("the Studio got SIGTERM before the confirmation")
                                                    : tr("confirmed when the Studio was closed"));
        return;
    }
    saveLayout();
    _cell->stop();
    QMainWindow::closeEvent(event);
    if (event->isAccepted() && _quitWithoutAsking) QTimer::singleShot(0, qApp, &QCoreApplication::quit);
}

bool MainWindow::confirmCloseDuringMotion() {
    if (!_interactive) return true;
    return askBeforeClose(this, &_closeQuestion, QStringLiteral("closeDuringMotionQuestion"), tr("Quit during a motion"),
                          tr("The arm of %1 is moving. Stop it and quit?").arg(_cell->robotName()),
                          tr("The arm stops now; the run log records the run as stopped with what was done, and the "
                             "collection keeps every trial already recorded (the campaign resumes later)."),
                          tr("Stop the Arm and Quit")) ||
           _quitWithoutAsking;
}

void MainWindow::stopThenClose(const std::string& reason) {
    if (_closeWhenStopped) return;
    _closeWhenStopped = true;
    qCWarning(lcWindow).noquote() << tr("Closing: %1; the arm is stopped first").arg(QString::fromStdString(reason));
    _cell->stopFor(reason);
    auto closeOnce = [this] { QTimer::singleShot(0, this, &QWidget::close); };
    connect(_cell, &CellSession::busyChanged, this, [closeOnce](bool busy) { if (!busy) closeOnce(); }, Qt::SingleShotConnection);
    if (!_cell->isBusy()) closeOnce();
    // A job that does not end (a driver that hangs) does not keep the window open for ever.
    QTimer::singleShot(kStopBeforeClose_ms, this, &QWidget::close);
}

void MainWindow::addUnsavedWork(QObject* owner, UnsavedWork work) {
    std::erase_if(_unsavedWork, [](const auto& w) { return w.first.isNull(); });
    _unsavedWork.emplace_back(owner, std::move(work));
}

const MainWindow::UnsavedWork* MainWindow::unsavedWork() const {
    for (const auto& [owner, work] : _unsavedWork)
        if (owner && !work.what().isEmpty()) return &work;
    return nullptr;
}

bool MainWindow::confirmCloseWithUnsavedWork(const QString& what) {
    if (!_interactive) return true;
    return askBeforeClose(this, &_closeQuestion, QStringLiteral("closeWithUnsavedWorkQuestion"), tr("Quit with a trial to confirm"),
                          tr("%1. Record it and quit?").arg(what),
                          tr("The trial is written to the dataset with the outcome selected in the collection wizard, "
                             "its note saying it was confirmed on closing; the campaign resumes with the next trial."),
                          tr("Record the Trial and Quit")) ||
           _quitWithoutAsking;
}

void MainWindow::saveThenClose(const UnsavedWork& work, const QString& reason) {
    if (_closeWhenSaved) return;
    _closeWhenSaved = true;
    qCWarning(lcWindow).noquote() << tr("Closing: %1 - written first (%2)").arg(work.what(), reason);
    work.save(reason, [this] { QTimer::singleShot(0, this, &QWidget::close); });
    // A write that does not end does not keep the window open for ever.
    QTimer::singleShot(kStopBeforeClose_ms, this, &QWidget::close);
}

void MainWindow::quitWithoutAsking() {
    _quitWithoutAsking = true;
    if (_closeQuestion) _closeQuestion->reject(); // the question's answer no longer matters
    else close();
}

} // namespace snapid::studio
