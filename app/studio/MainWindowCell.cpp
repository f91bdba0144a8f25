// SPDX-License-Identifier: Apache-2.0
// The cell: opening a cell description (recent cells, the toolbar's selector), the cell session's
// signals, one live trial, Stop and the safety stop's acknowledgement, the live views' snapshots.
#include "MainWindow.h"
#include "CoreMessageText.h"

#include "MainWindowLog.h"
#include "StudioStatusBar.h"
#include "ViewDock.h"

#include "cell/OffsetPlan.h"

#include <QAction>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QRandomGenerator>
#include <QSettings>
#include <QSignalBlocker>

namespace snapid::studio {

namespace {
const char* kRecentCellsKey = "cells/recent";
constexpr int kMaxRecentCells = 8;
// The cell selector's fixed rows; the recent cell descriptions follow them.
constexpr int kVirtualRow = 0;
constexpr int kDescriptionRow = 1;

QStringList recentCells() { return QSettings().value(kRecentCellsKey).toStringList(); }

void addRecentCell(const QString& file) {
    QStringList files = recentCells();
    files.removeAll(file);
    files.prepend(file);
    while (files.size() > kMaxRecentCells) files.removeLast();
    QSettings().setValue(kRecentCellsKey, files);
}
} // namespace

void MainWindow::connectCellSession() {
    connect(_cell, &CellSession::trialFinished, this, &MainWindow::onTrialFinished);
    // Every trial or job that ends (a campaign's trial is a job, not runTrial) gets one more
    // snapshot with its last samples and phase starts: all of them when it began and ended
    // between two ticks of the snapshot timer, which never saw it busy.
    connect(_cell, &CellSession::busyChanged, this, [this](bool busy) {
        if (!busy) _liveViewsNeedUpdate = true;
    });
    connect(_cell, &CellSession::cellOpened, this, &MainWindow::onCellOpened);
    connect(_cell, &CellSession::cellFailed, this, [this](const QString& error) {
        reportError(tr("Cannot connect the cell"), error);
        _statusBar->showMessage(error);
        _statusBar->showCell(*_cell);
        updateCellSelector();
    });
    connect(_cell, &CellSession::connectingChanged, this, [this](bool connecting) {
        _runTrial->setEnabled(!connecting && !_cell->isBusy());
        if (connecting)
            _statusBar->showMessage(tr("Connecting to the cell '%1'…").arg(QString::fromStdString(_cell->description().name)));
        _statusBar->showCell(*_cell);
    });
}

void MainWindow::stopCell() {
    _cell->stop();
    qCWarning(lcWindow).noquote() << tr("Stop: the arm was told to stop");
}

bool MainWindow::runOneTrial() {
    if (_cell->needsUser()) {
        _statusBar->showMessage(tr("A safety stop is latched: acknowledge it (status bar) before the arm moves again"), 5000);
        return false;
    }
    static const std::vector<snapid::cell::PoseOffset> grid = snapid::cell::gridOffsets();
    const auto& offset = grid[QRandomGenerator::global()->bounded(static_cast<int>(grid.size()))];
    const QString id = QStringLiteral("live-%1").arg(++_liveTrialCount);
    if (!_cell->runTrial(id, offset, QRandomGenerator::global()->generate64())) {
        qCWarning(lcWindow).noquote() << tr("A trial is already running");
        return false;
    }
    for (ViewDock* d : _docks) d->liveTrialStarted();
    qCInfo(lcWindow).noquote() << tr("Trial %1 started at dx %2 mm, dθz %3°").arg(id).arg(offset.dx_mm, 0, 'f', 2).arg(offset.dtheta_z_deg, 0, 'f', 2);
    return true;
}

bool MainWindow::openCellDescription(const QString& fileOrVirtual) {
    if (_cell->isBusy() || _cell->isConnecting()) {
        reportError(tr("Cannot change the cell"), tr("A trial is running or a cell is connecting: stop it first"));
        return false;
    }
    snapid::cell::CellDescription description;
    try {
        description = snapid::cell::cellDescriptionFromArgument(fileOrVirtual.toStdString());
    } catch (const std::exception& e) {
        reportError(tr("Cannot open the cell description"), QString::fromStdString(e.what()));
        return false;
    }
    if (fileOrVirtual != QLatin1String("virtual")) addRecentCell(QFileInfo(fileOrVirtual).absoluteFilePath());
    qCInfo(lcWindow).noquote() << tr("Cell: opening '%1' (%2)").arg(QString::fromStdString(description.name), fileOrVirtual);
    _cellFile = fileOrVirtual;
    const bool ok = _cell->openCell(description);
    _statusBar->setSafetyLimits(_cell->safetyLimits());
    _statusBar->showCell(*_cell);
    updateCellSelector();
    return ok;
}

void MainWindow::chooseCellDescription() {
    const QStringList recent = recentCells();
    const QString file = QFileDialog::getOpenFileName(this, tr("Open a Cell Description"),
                                                      recent.isEmpty() ? QString() : QFileInfo(recent.first()).path(),
                                                      tr("Cell descriptions (*.json);;All files (*)"));
    if (!file.isEmpty()) openCellDescription(file);
}

void MainWindow::fillRecentCellsMenu() {
    _recentCellsMenu->clear();
    for (const QString& file : recentCells())
        _recentCellsMenu->addAction(QFileInfo(file).fileName(), this, [this, file] { openCellDescription(file); })
            ->setToolTip(file);
    _recentCellsMenu->setToolTipsVisible(true);
    if (_recentCellsMenu->isEmpty()) _recentCellsMenu->addAction(tr("(none)"))->setEnabled(false);
}

void MainWindow::updateCellSelector() {
    if (!_cellBox) return;
    const QSignalBlocker block(_cellBox);
    _cellBox->clear();
    _cellBox->addItem(tr("Virtual cell"), QStringLiteral("virtual"));
    _cellBox->addItem(tr("Cell description…"));
    _cellBox->setItemData(kDescriptionRow, tr("Opens a cell description file (a UR3 and its FT300, real or emulated)"),
                          Qt::ToolTipRole);
    for (const QString& file : recentCells()) {
        _cellBox->addItem(QFileInfo(file).completeBaseName(), file);
        _cellBox->setItemData(_cellBox->count() - 1, file, Qt::ToolTipRole);
    }
    const int open = _cell->kind() == CellSession::Kind::Virtual && _cellFile == QLatin1String("virtual")
                         ? kVirtualRow
                         : _cellBox->findData(QFileInfo(_cellFile).absoluteFilePath());
    _cellBox->setCurrentIndex(open >= 0 ? open : kVirtualRow);
}

void MainWindow::onCellSelectorActivated(int row) {
    if (row == kVirtualRow) openCellDescription(QStringLiteral("virtual"));
    else if (row == kDescriptionRow) chooseCellDescription();
    else openCellDescription(_cellBox->itemData(row).toString());
    updateCellSelector(); // back to the open cell until the new one connects
}

void MainWindow::onCellOpened() {
    _statusBar->setSafetyLimits(_cell->safetyLimits());
    _statusBar->showCell(*_cell);
    _runTrial->setEnabled(!_cell->isBusy());
    _liveViewsNeedUpdate = true;
    if (_cell->kind() == CellSession::Kind::Virtual) {
        qCInfo(lcWindow).noquote() << tr("Cell: the virtual cell");
    } else {
        const QString line = tr("Cell '%1' connected: %2")
                                 .arg(QString::fromStdString(_cell->description().name), _cell->robotName());
        qCInfo(lcWindow, "%s", qPrintable(line));
        _statusBar->showMessage(line, 10000);
    }
    updateCellSelector();
}

bool MainWindow::acknowledgeSafetyStop() {
    const auto stop = _cell->safetyStop();
    if (!stop) return false;
    if (!_cell->acknowledgeSafetyStop()) {
        _statusBar->showMessage(tr("The stopped job is still ending: acknowledge once the arm is at rest"), 5000);
        return false;
    }
    qCInfo(lcWindow).noquote() << tr("Safety stop acknowledged by the user: %1").arg(coreMessageText(stop->reason));
    _statusBar->showCell(*_cell);
    return true;
}

void MainWindow::onSnapshotTimer() {
    _statusBar->showCell(*_cell);
    // Idle virtual cells do not move: the views get one more snapshot after a trial, then none. A
    // connected UR3's sensor streams all the time.
    const bool streaming = _cell->kind() == CellSession::Kind::Ur3 && _cell->robotConnected();
    if (!_cell->isBusy() && !_liveViewsNeedUpdate && !streaming) return;
    _liveViewsNeedUpdate = _cell->isBusy();
    const CellSnapshot snapshot = _cell->takeSnapshot();
    for (ViewDock* d : _docks) d->showSnapshot(snapshot);
}

void MainWindow::onTrialFinished(const TrialRunResult& result) {
    switch (result.end) {
    case TrialRunResult::End::Completed: {
        const auto& trial = result.trial->trial;
        for (ViewDock* d : _docks) d->liveTrialRecorded(*result.trial);
        qCInfo(lcWindow).noquote() << tr("Trial %1: %2, state %3")
                                          .arg(result.id, trial.outcome ? QString::fromStdString(*trial.outcome) : QStringLiteral("?"),
                                               trial.state ? QString::number(*trial.state) : tr("unlabelled"));
        break;
    }
    case TrialRunResult::End::Stopped:
        qCWarning(lcWindow).noquote() << tr("Trial %1 stopped: %2").arg(result.id, result.message);
        break;
    case TrialRunResult::End::Failed:
        reportError(tr("The trial failed"), tr("Trial %1: %2").arg(result.id, result.message));
        break;
    }
}

} // namespace snapid::studio
