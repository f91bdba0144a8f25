// SPDX-License-Identifier: Apache-2.0
// What the collection wizard's GUI suites share (tst_studio_collection, tst_studio_start_pose,
// tst_studio_crash_resume, tst_studio_collection_append, tst_studio_first_hour): a window on a project with a fast virtual
// cell, the wizard opened from its menu action, a three-trial plan, the cell check passed, and small finders.
#pragma once

#include "CellSession.h"
#include "MainWindow.h"
#include "ViewDock.h"
#include "workflows/collection/CollectionRunPage.h"
#include "workflows/collection/CollectionWizard.h"

#include "cell/VirtualCell.h"
#include "cell/VirtualCellWorld.h"
#include "project/Project.h"

#include <QAbstractButton>
#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QLineEdit>
#include <QScreen>
#include <QTemporaryDir>
#include <QTest>

#include <Eigen/Core>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

namespace snapid::test {

template <class T>
T* child(QObject* parent, const char* name) {
    return parent->findChild<T*>(QLatin1String(name));
}

/// Clicks an enabled button (the test fails where it stands otherwise).
inline void click(QAbstractButton* button) {
    QVERIFY2(button, "button not found");
    QVERIFY2(button->isEnabled(), qPrintable(button->objectName() + QStringLiteral(" is disabled")));
    QTest::mouseClick(button, Qt::LeftButton);
}

/// Types `value` into a spin box as a user does: select all, type, Tab.
inline void typeInto(QAbstractSpinBox* box, const QString& value) {
    box->setFocus();
    QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(box, value);
    QTest::keyClick(box, Qt::Key_Tab);
}

inline std::string readAll(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A window on `project` (as --project), its virtual cell as fast as it computes (the session's
/// cell is paced to the wall clock otherwise); null when the project does not open.
inline std::unique_ptr<snapid::studio::MainWindow> openCollectionWindow(const QString& project) {
    snapid::studio::StudioOptions options;
    options.projectFolder = project;
    auto window = std::make_unique<snapid::studio::MainWindow>(options);
    window->setInteractive(false);
    window->cellSession().virtualCell().setPacing(snapid::cell::Pacing::Fast);
    window->show();
    if (!window->openProject(project)) return nullptr; // projectChanged follows, as on start-up
    return window;
}

/// The wizard once it is open (from Cell ▸ Collect Data…, or a resume), null after `timeout_ms`.
inline snapid::studio::CollectionWizard* findCollectionWizard(snapid::studio::MainWindow& window, int timeout_ms = 5000) {
    snapid::studio::CollectionWizard* wizard = nullptr;
    (void)QTest::qWaitFor([&] {
        return (wizard = window.findChild<snapid::studio::CollectionWizard*>(QStringLiteral("collectionWizard"))) != nullptr;
    }, timeout_ms);
    return wizard;
}

/// Cell ▸ Collect Data…
inline snapid::studio::CollectionWizard* openCollectionWizard(snapid::studio::MainWindow& window) {
    QAction* action = window.findChild<QAction*>(QStringLiteral("collectDataAction"));
    if (!action) return nullptr;
    action->trigger();
    return findCollectionWizard(window);
}

/// On the Plan page: dx in {-range, ..., +range} mm at 1 mm (dθz 0) in plan order, no probing.
inline void setLinePlan(snapid::studio::CollectionWizard& wizard, const char* dataset, double range_mm, bool manualReset = false) {
    child<QLineEdit>(&wizard, "collectionDatasetName")->setText(QLatin1String(dataset));
    child<QDoubleSpinBox>(&wizard, "gridRangeX")->setValue(range_mm);
    child<QDoubleSpinBox>(&wizard, "gridStepX")->setValue(1.0);
    child<QDoubleSpinBox>(&wizard, "gridRangeTheta")->setValue(0.0);
    child<QCheckBox>(&wizard, "collectionShuffle")->setChecked(false);
    child<QCheckBox>(&wizard, "collectionProbing")->setChecked(false);
    child<QCheckBox>(&wizard, "collectionAutoReset")->setChecked(!manualReset);
}

/// From the Plan page: Next, the cell check (zero, the pose confirmed), Start campaign: the Run
/// page, or null where a step did not come.
inline snapid::studio::CollectionRunPage* passCellCheck(snapid::studio::CollectionWizard& wizard) {
    wizard.next();
    if (wizard.currentId() != snapid::studio::CollectionWizard::CellCheckPageId) return nullptr;
    QTest::mouseClick(child<QPushButton>(&wizard, "zeroSensorButton"), Qt::LeftButton);
    if (!QTest::qWaitFor([&] { return child<QLabel>(&wizard, "checkZero")->text().contains(QStringLiteral("zeroed")); }))
        return nullptr;
    child<QCheckBox>(&wizard, "startPoseConfirmed")->setChecked(true);
    if (!QTest::qWaitFor([&] { return wizard.button(QWizard::CommitButton)->isEnabled(); })) return nullptr;
    wizard.next();
    return child<snapid::studio::CollectionRunPage>(&wizard, "collectionRunPage");
}

/// A new project folder `name` in `dir` (for a window to open).
inline QString makeCollectionProject(const QTemporaryDir& dir, const QString& name) {
    const QString folder = dir.filePath(name);
    snapid::project::Project::create(folder.toStdString(), name.toStdString());
    return folder;
}

inline QString rectText(const QRect& r) {
    return QStringLiteral("%1,%2 %3x%4").arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height());
}

/// Empty when the wizard's frame meets neither live view, is within the screen and has the size
/// its contents need; else what is wrong.
inline QString placementProblems(snapid::studio::MainWindow& window, snapid::studio::CollectionWizard& wizard) {
    QStringList problems;
    const QRect frame = wizard.frameGeometry();
    for (const char* name : {"partViewer", "ftPlot"}) {
        const snapid::studio::ViewDock* view = window.dock(QLatin1String(name));
        if (!view || !view->isVisible() || view->visibleRegion().isEmpty()) {
            problems << QLatin1String(name) + QStringLiteral(" is not shown");
            continue;
        }
        const QRect live(view->mapToGlobal(QPoint(0, 0)), view->size());
        if (frame.intersects(live))
            problems << QStringLiteral("the wizard (%1) covers %2 (%3)").arg(rectText(frame), QLatin1String(name), rectText(live));
    }
    const QRect screen = window.screen()->availableGeometry();
    if (!screen.contains(frame)) problems << QStringLiteral("the wizard (%1) leaves the screen (%2)").arg(rectText(frame), rectText(screen));
    const QSize needed = wizard.minimumSizeHint();
    if (wizard.width() < needed.width() || wizard.height() < needed.height())
        problems << QStringLiteral("the wizard (%1) is smaller than its contents' minimum %2x%3")
                        .arg(rectText(frame))
                        .arg(needed.width())
                        .arg(needed.height());
    return problems.join(QStringLiteral("; "));
}

/// The virtual cell's TCP (task frame, mm).
inline Eigen::Vector3d virtualTcp_mm(snapid::studio::MainWindow& window) {
    return window.cellSession().virtualCell().inspect(
        [](const snapid::cell::VirtualCellWorld& world) { return Eigen::Vector3d(world.tcpPose().position_mm); });
}

} // namespace snapid::test
