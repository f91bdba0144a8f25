// SPDX-License-Identifier: Apache-2.0
#include "GuiTestBase.h"

#include "project/Project.h"

#include "cell/BatchSimulation.h"
#include "cell/PaperCampaigns.h"

#include <QAbstractButton>
#include <QApplication>
#include <QDialog>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>

namespace snapid::test {

DialogInterceptor::DialogInterceptor(QObject* parent) : QObject(parent) {
    _timer.setInterval(20);
    connect(&_timer, &QTimer::timeout, this, &DialogInterceptor::check);
    _timer.start();
}

void DialogInterceptor::check() {
    QWidget* modal = QApplication::activeModalWidget();
    if (!modal) return;
    SeenDialog seen;
    seen.className = QString::fromLatin1(modal->metaObject()->className());
    seen.title = modal->windowTitle();
    if (auto* box = qobject_cast<QMessageBox*>(modal)) {
        seen.text = box->text();
        if (!box->informativeText().isEmpty()) seen.text += QLatin1Char('\n') + box->informativeText();
        _seen.append(seen);
        QAbstractButton* button = _answer != QMessageBox::NoButton ? box->button(_answer) : nullptr;
        if (!button) button = box->escapeButton();
        if (!button && !box->buttons().isEmpty()) button = box->buttons().front();
        if (button)
            button->click();
        else
            box->reject();
        return;
    }
    if (auto* dialog = qobject_cast<QDialog*>(modal)) {
        _seen.append(seen);
        dialog->reject();
    }
}

bool DialogInterceptor::waitForDialog(int timeout_ms) {
    return QTest::qWaitFor([this] { return !_seen.isEmpty(); }, timeout_ms);
}

GuiTestBase::GuiTestBase() = default;

void GuiTestBase::setUpIsolatedSettings(const QString& testName) {
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, _settingsDir.path());
    QCoreApplication::setOrganizationName(QStringLiteral("SnapIDTest"));
    QCoreApplication::setApplicationName(testName);
    QSettings().clear();
}

const snapid::Dataset& GuiTestBase::simulatedDataset() {
    static const snapid::Dataset dataset = [] {
        std::vector<snapid::cell::PlannedTrial> plan;
        const auto full = snapid::cell::paperTrainingPlan(0);
        for (std::size_t i = 0; i < full.size(); i += 7) plan.push_back(full[i]);
        return snapid::cell::simulatePlan(plan, "studio test grid");
    }();
    return dataset;
}

void GuiTestBase::writeProjectWithDataset(const QString& folder, const QString& name) {
    auto project = snapid::project::Project::create(folder.toStdString(), name.toStdString());
    project.saveDataset(simulatedDataset(), "train");
    project.setActiveDataset("train");
    project.save();
}

} // namespace snapid::test
