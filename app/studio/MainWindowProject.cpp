// SPDX-License-Identifier: Apache-2.0
// The documents: opening, creating and closing a project, reading its dataset and model, the
// excluded trials (saved in project.json).
#include "MainWindow.h"

#include "MainWindowLog.h"
#include "RecentProjects.h"
#include "StudioStatusBar.h"
#include "ViewDock.h"

#include "method/ModelFormat.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QSet>
#include <QSignalBlocker>

#include <memory>
#include <set>
#include <utility>

namespace snapid::studio {

bool MainWindow::openProject(const QString& folder) {
    std::optional<Project> project;
    try {
        project = Project::open(QDir(folder).absolutePath().toStdString());
    } catch (const std::exception& e) {
        reportError(tr("Cannot open the project"), QString::fromStdString(e.what()));
        return false;
    }
    closeProject();
    _project = std::move(project);
    RecentProjects::add(QString::fromStdString(_project->folder().string()));
    if (!_project->isVirtualCell()) {
        // The project's cell, relative to its folder, unless --cell named one.
        const QString cell = QDir(QString::fromStdString(_project->folder().string()))
                                 .absoluteFilePath(QString::fromStdString(_project->cell()));
        if (_options.cell == QLatin1String("virtual")) openCellDescription(cell);
    }
    qCInfo(lcWindow).noquote() << tr("Opened project '%1' (%2)").arg(QString::fromStdString(_project->name()), QString::fromStdString(_project->folder().string()));
    loadDocuments();
    retranslateUi();
    emit projectChanged();
    return true;
}

bool MainWindow::newProject(const QString& folder, const QString& name) {
    // A new folder is made; an existing one must be empty (a project there is named by its file).
    const QDir dir(folder);
    if (dir.exists() && !dir.exists(QString::fromLatin1(Project::kFileName)) &&
        !dir.isEmpty(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden)) {
        reportError(tr("Cannot create the project"),
                    tr("The folder %1 is not empty. Choose an empty folder, or type the name of a new one.")
                        .arg(QDir::toNativeSeparators(dir.absolutePath())));
        return false;
    }
    try {
        Project::create(QDir(folder).absolutePath().toStdString(), name.toStdString());
    } catch (const std::exception& e) {
        reportError(tr("Cannot create the project"), QString::fromStdString(e.what()));
        return false;
    }
    return openProject(folder);
}

void MainWindow::closeProject() {
    _selection.clear();
    _undoStack.clear();
    _project.reset();
    _excluded.setIds({});
    pushDocuments(); // the views drop their copies before the documents go
    _dataset.reset();
    _model.reset();
    pushDocuments();
    _statusBar->setModelVersion({});
    retranslateUi();
}

void MainWindow::openStartupProject() {
    if (!_options.projectFolder.isEmpty()) {
        openProject(_options.projectFolder);
        return;
    }
    const QString last = RecentProjects::last();
    if (!last.isEmpty() && QFileInfo(QDir(last).filePath(QString::fromLatin1(Project::kFileName))).exists())
        openProject(last);
}

bool MainWindow::reloadDataset() {
    if (!_project) return false;
    loadDocuments();
    return _dataset != nullptr;
}

void MainWindow::showDataset(const std::string& name, snapid::Dataset dataset) {
    if (!_project) return;
    const bool another = _project->activeDataset() != name || !_dataset;
    if (_project->activeDataset() != name) {
        _project->setActiveDataset(name);
        saveProject();
    }
    if (!another && continuesShownDataset(dataset)) {
        // A running campaign's next trial: the views add it, O(1) per trial, instead of taking
        // the whole dataset again (the dataset object stays, so pointers the views keep stay valid).
        const std::size_t first = _dataset->trials.size();
        *_dataset = std::move(dataset);
        for (ViewDock* d : _docks) d->appendTrials(*_dataset, first, _model.get());
        emit datasetChanged();
        return;
    }
    // The views take the new dataset before the old one goes (some keep a pointer until then).
    const std::unique_ptr<snapid::Dataset> previous = std::exchange(_dataset, std::make_unique<snapid::Dataset>(std::move(dataset)));
    pushDocuments();
    if (another) { // another dataset: its own excluded trials, and no undo of the last one's edits
        QSet<QString> excluded;
        for (const std::string& id : _project->excludedTrials(name)) excluded.insert(QString::fromStdString(id));
        {
            const QSignalBlocker block(&_excluded);
            _excluded.setIds(excluded);
        }
        _undoStack.clear();
        for (ViewDock* d : _docks) d->setExcludedTrials(excluded);
    }
    emit datasetChanged();
}

bool MainWindow::appendTrial(const std::string& name, snapid::Trial trial) {
    if (!_project || !_dataset || _project->activeDataset() != name || _dataset->findTrial(trial.id)) return false;
    const std::size_t first = _dataset->trials.size();
    _dataset->trials.push_back(std::move(trial));
    for (ViewDock* d : _docks) d->appendTrials(*_dataset, first, _model.get());
    emit datasetChanged();
    return true;
}

bool MainWindow::continuesShownDataset(const snapid::Dataset& dataset) const {
    if (!_dataset || dataset.trials.size() <= _dataset->trials.size()) return false;
    for (std::size_t i = 0; i < _dataset->trials.size(); ++i)
        if (dataset.trials[i].id != _dataset->trials[i].id) return false;
    return true;
}

void MainWindow::loadDocuments() {
    _dataset.reset();
    _model.reset();
    if (!_project->activeDataset().empty()) {
        try {
            _dataset = std::make_unique<snapid::Dataset>(_project->loadActiveDataset());
        } catch (const std::exception& e) {
            reportError(tr("Cannot read the dataset"), QString::fromStdString(e.what()));
        }
    }
    if (!_project->activeModel().empty()) {
        try {
            _model = std::make_unique<snapid::Model>(snapid::loadModel(_project->modelFile(_project->activeModel())));
        } catch (const std::exception& e) {
            reportError(tr("Cannot read the model"), QString::fromStdString(e.what()));
        }
    }
    QSet<QString> excluded;
    if (_dataset)
        for (const std::string& id : _project->excludedTrials(_project->activeDataset()))
            excluded.insert(QString::fromStdString(id));
    {
        const QSignalBlocker block(&_excluded); // loading is not an edit: nothing to save
        _excluded.setIds(excluded);
    }
    _undoStack.clear();
    pushDocuments();
    for (ViewDock* d : _docks) d->setExcludedTrials(excluded);
    _statusBar->setModelVersion(_model ? QString::fromStdString(_project->activeModel()) : QString());
    if (_dataset)
        qCInfo(lcWindow).noquote() << tr("Dataset '%1': %2 trials").arg(QString::fromStdString(_project->activeDataset())).arg(_dataset->trials.size());
    emit datasetChanged();
    emit modelChanged();
}

bool MainWindow::saveProject() {
    if (!_project) return false;
    try {
        _project->save();
        return true;
    } catch (const std::exception& e) {
        reportError(tr("Cannot save the project"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::reloadModel() {
    if (!_project) return false;
    std::unique_ptr<snapid::Model> model;
    if (!_project->activeModel().empty()) {
        try {
            model = std::make_unique<snapid::Model>(snapid::loadModel(_project->modelFile(_project->activeModel())));
        } catch (const std::exception& e) {
            reportError(tr("Cannot read the model"), QString::fromStdString(e.what()));
            return false;
        }
    }
    _model = std::move(model);
    pushDocuments();
    _statusBar->setModelVersion(_model ? QString::fromStdString(_project->activeModel()) : QString());
    emit modelChanged();
    return true;
}

void MainWindow::pushDocuments() {
    for (ViewDock* d : _docks) d->setDocuments(_dataset.get(), _model.get());
}

void MainWindow::excludeTrials(const QStringList& ids) {
    if (!ids.isEmpty()) _undoStack.push(new SetTrialsExcludedCommand(_excluded, ids, true));
}

void MainWindow::includeTrials(const QStringList& ids) {
    if (!ids.isEmpty()) _undoStack.push(new SetTrialsExcludedCommand(_excluded, ids, false));
}

void MainWindow::onExcludedChanged(const QSet<QString>& ids) {
    for (ViewDock* d : _docks) d->setExcludedTrials(ids);
    if (!_project || _project->activeDataset().empty()) return;
    std::set<std::string> set;
    for (const QString& id : ids) set.insert(id.toStdString());
    _project->setExcludedTrials(_project->activeDataset(), set);
    try {
        _project->save();
    } catch (const std::exception& e) {
        reportError(tr("Cannot save the project"), QString::fromStdString(e.what()));
    }
}

void MainWindow::chooseNewProject() {
    // A save dialog: a folder that does not exist yet may be typed (it is created). Its labels say
    // so: "File name", "Save" and "All Files (*)" made a new user look for a file to save.
    QFileDialog dialog(this, tr("New project: an empty or a new folder"));
    dialog.setObjectName(QStringLiteral("newProjectDialog"));
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    dialog.setOption(QFileDialog::ShowDirsOnly);
    dialog.setNameFilter(tr("Folders (*)"));
    dialog.setLabelText(QFileDialog::FileName, tr("New folder:"));
    dialog.setLabelText(QFileDialog::Accept, tr("Create Project"));
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return;
    const QString folder = dialog.selectedFiles().front();
    if (folder.isEmpty()) return;
    newProject(folder, QFileInfo(folder).fileName());
}

void MainWindow::chooseOpenProject() {
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Open a project folder"));
    if (!folder.isEmpty()) openProject(folder);
}

} // namespace snapid::studio
