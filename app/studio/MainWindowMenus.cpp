// SPDX-License-Identifier: Apache-2.0
// The window's actions, menus and toolbar, and their texts (retranslated on a language change).
#include "MainWindow.h"

#include "LanguageMenu.h"
#include "LanguageSetting.h"
#include "RecentProjects.h"
#include "SafetyStopBar.h"
#include "StudioStatusBar.h"
#include "ViewDock.h"

#include "method/BuildInfo.h"

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QToolBar>
#include <QToolButton>

namespace snapid::studio {

void MainWindow::createActions() {
    _newProject = new QAction(this);
    _newProject->setObjectName(QStringLiteral("newProjectAction"));
    _newProject->setShortcut(QKeySequence::New);
    connect(_newProject, &QAction::triggered, this, &MainWindow::chooseNewProject);
    _openProject = new QAction(this);
    _openProject->setObjectName(QStringLiteral("openProjectAction"));
    _openProject->setShortcut(QKeySequence::Open);
    connect(_openProject, &QAction::triggered, this, &MainWindow::chooseOpenProject);
    _quit = new QAction(this);
    _quit->setShortcut(QKeySequence::Quit);
    _quit->setMenuRole(QAction::QuitRole);
    connect(_quit, &QAction::triggered, this, &QWidget::close);

    _undoGroup.setDefaultStack(&_undoStack);
    _undo = _undoGroup.createUndoAction(this);
    _undo->setShortcut(QKeySequence::Undo);
    _redo = _undoGroup.createRedoAction(this);
    _redo->setShortcut(QKeySequence::Redo);

    _runTrial = new QAction(this);
    _runTrial->setObjectName(QStringLiteral("runTrialAction"));
    _runTrial->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    connect(_runTrial, &QAction::triggered, this, &MainWindow::runOneTrial);
    connect(_cell, &CellSession::busyChanged, _runTrial, [this](bool busy) { _runTrial->setEnabled(!busy); });

    // Stop wins over everything: never disabled, bound to Esc wherever the focus is.
    _stop = new QAction(this);
    _stop->setObjectName(QStringLiteral("stopAction"));
    _stop->setShortcuts({QKeySequence(Qt::Key_Escape), QKeySequence(Qt::CTRL | Qt::Key_Period)});
    _stop->setShortcutContext(Qt::ApplicationShortcut);
    connect(_stop, &QAction::triggered, this, &MainWindow::stopCell);
    addAction(_stop);

    _acknowledge = new QAction(this);
    _acknowledge->setObjectName(QStringLiteral("acknowledgeSafetyStopAction"));
    connect(_acknowledge, &QAction::triggered, this, &MainWindow::acknowledgeSafetyStop);
    connect(_statusBar->safetyStopBar(), &SafetyStopBar::acknowledgeRequested, this, &MainWindow::acknowledgeSafetyStop);

    _cellVirtual = new QAction(this);
    _cellVirtual->setObjectName(QStringLiteral("virtualCellAction"));
    connect(_cellVirtual, &QAction::triggered, this, [this] { openCellDescription(QStringLiteral("virtual")); });
    _cellDescription = new QAction(this);
    _cellDescription->setObjectName(QStringLiteral("cellDescriptionAction"));
    _cellDescription->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C));
    connect(_cellDescription, &QAction::triggered, this, &MainWindow::chooseCellDescription);

    _resetLayout = new QAction(this);
    _resetLayout->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_0));
    connect(_resetLayout, &QAction::triggered, this, &MainWindow::resetLayout);
    _about = new QAction(this);
    _about->setShortcut(QKeySequence::HelpContents);
    _about->setMenuRole(QAction::AboutRole);
    connect(_about, &QAction::triggered, this, &MainWindow::about);
}

void MainWindow::createMenus() {
    _fileMenu = menuBar()->addMenu(QString());
    _fileMenu->addAction(_newProject);
    _fileMenu->addAction(_openProject);
    _recentMenu = _fileMenu->addMenu(QString());
    connect(_recentMenu, &QMenu::aboutToShow, this, &MainWindow::fillRecentMenu);
    _fileMenu->addSeparator();
    _fileMenu->addAction(_quit);

    _editMenu = menuBar()->addMenu(QString());
    _editMenu->addAction(_undo);
    _editMenu->addAction(_redo);

    _viewMenu = menuBar()->addMenu(QString());
    int key = Qt::Key_1;
    for (ViewDock* dock : _docks) {
        QAction* toggle = dock->toggleViewAction();
        toggle->setShortcut(QKeySequence(Qt::ALT | static_cast<Qt::Key>(key++)));
        _viewMenu->addAction(toggle);
    }
    _viewMenu->addSeparator();
    _viewMenu->addAction(_resetLayout);
    _viewMenu->addMenu(new LanguageMenu(_options.language.isEmpty() ? storedLanguage() : _options.language, this));

    _cellMenu = menuBar()->addMenu(QString());
    _cellMenu->setToolTipsVisible(true);
    _cellMenu->addAction(_cellVirtual);
    _cellMenu->addAction(_cellDescription);
    _recentCellsMenu = _cellMenu->addMenu(QString());
    connect(_recentCellsMenu, &QMenu::aboutToShow, this, &MainWindow::fillRecentCellsMenu);
    _cellMenu->addSeparator();
    _cellMenu->addAction(_runTrial);
    _cellMenu->addAction(_stop);
    _cellMenu->addAction(_acknowledge);

    _modelMenu = menuBar()->addMenu(QString());
    _modelMenu->setObjectName(QStringLiteral("modelMenu"));

    _helpMenu = menuBar()->addMenu(QString());
    _helpMenu->addAction(_about);
}

void MainWindow::createToolBar() {
    _toolBar = addToolBar(QString());
    _toolBar->setObjectName(QStringLiteral("mainToolBar"));
    _toolBar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    _toolBar->addAction(_stop);
    if (auto* stopButton = qobject_cast<QToolButton*>(_toolBar->widgetForAction(_stop))) {
        stopButton->setObjectName(QStringLiteral("stopButton"));
        // Red and bold so it is found without looking; sizes follow the font (high-DPI clean).
        stopButton->setStyleSheet(QStringLiteral(
            "QToolButton { background: #d01919; color: white; font-weight: bold; padding: 0.25em 1.2em;"
            " border: 1px solid #8a0e0e; border-radius: 3px; }"
            "QToolButton:pressed { background: #9a1010; }"));
    }
    _toolBar->addSeparator();
    _toolBar->addAction(_runTrial);
    _toolBar->addSeparator();
    _cellBox = new QComboBox(_toolBar);
    _cellBox->setObjectName(QStringLiteral("cellSelector"));
    _toolBar->addWidget(_cellBox);
    updateCellSelector();
    connect(_cellBox, &QComboBox::activated, this, &MainWindow::onCellSelectorActivated);
}

void MainWindow::retranslateUi() {
    setWindowTitle(_project ? tr("SnapID Studio — %1").arg(QString::fromStdString(_project->name()))
                            : tr("SnapID Studio"));
    _fileMenu->setTitle(tr("&File"));
    _recentMenu->setTitle(tr("Open &Recent"));
    _editMenu->setTitle(tr("&Edit"));
    _viewMenu->setTitle(tr("&View"));
    _cellMenu->setTitle(tr("&Cell"));
    _modelMenu->setTitle(tr("&Model"));
    _helpMenu->setTitle(tr("&Help"));
    _toolBar->setWindowTitle(tr("Main toolbar"));
    _newProject->setText(tr("&New Project…"));
    _openProject->setText(tr("&Open Project…"));
    _quit->setText(tr("&Quit"));
    _undo->setText(tr("&Undo"));
    _redo->setText(tr("&Redo"));
    _runTrial->setText(tr("&Run One Trial"));
    _runTrial->setToolTip(tr("Runs one insertion on the open cell at a random offset of the paper's grid, to watch "
                             "the cell; the trial is not recorded (Collect Data records trials) (%1)")
                              .arg(_runTrial->shortcut().toString(QKeySequence::NativeText)));
    _stop->setText(tr("&Stop"));
    _stop->setToolTip(tr("Stops the robot now (Esc)"));
    _acknowledge->setText(tr("&Acknowledge Safety Stop"));
    _acknowledge->setToolTip(tr("Clears a latched safety stop so that the arm may move again"));
    _cellVirtual->setText(tr("&Virtual Cell"));
    _cellVirtual->setToolTip(tr("The simulated UR3 and FT300 (always available)"));
    _cellDescription->setText(tr("Cell &Description…"));
    _cellDescription->setToolTip(tr("Opens a cell description: a UR3 with its FT300, real or emulated "
                                    "(resources/cells/emulated.json for `snapid emulate ur3`)"));
    _recentCellsMenu->setTitle(tr("Recent C&ells"));
    _resetLayout->setText(tr("Reset &Layout"));
    _about->setText(tr("&About SnapID Studio"));
    _cellBox->setToolTip(tr("The cell the Studio drives"));
    updateCellSelector();
}

void MainWindow::fillRecentMenu() {
    _recentMenu->clear();
    const QStringList recent = RecentProjects::list();
    for (const QString& folder : recent)
        _recentMenu->addAction(QDir::toNativeSeparators(folder), this, [this, folder] { openProject(folder); });
    if (recent.isEmpty()) _recentMenu->addAction(tr("No recent projects"))->setEnabled(false);
}

void MainWindow::about() {
    QMessageBox::about(this, tr("About SnapID Studio"),
                       tr("SnapID Studio %1\nSnap-fit assembly error identification and recovery.")
                           .arg(QString::fromStdString(snapid::snapidVersionString())));
}

} // namespace snapid::studio
