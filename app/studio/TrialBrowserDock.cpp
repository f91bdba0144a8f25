// SPDX-License-Identifier: Apache-2.0
// The trial browser's dock.
#include "ViewDocks.h"
#include "MainWindow.h"

#include "trialbrowser/TrialBrowserWidget.h"

#include <QCoreApplication>
#include <QKeyEvent>
#include <QLineEdit>

namespace snapid::studio {

namespace {
// The filter field would take Ctrl+N and Ctrl+O as editing keys (a line edit's emacs bindings on
// X11): they stay the window's New and Open Project.
class WindowShortcutsPassThrough final : public QObject {
public:
    using QObject::QObject;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::ShortcutOverride) {
            const QKeySequence key(static_cast<QKeyEvent*>(event)->keyCombination());
            if (key == QKeySequence(QKeySequence::New) || key == QKeySequence(QKeySequence::Open)) {
                event->ignore();
                return true;
            }
        }
        return QObject::eventFilter(watched, event);
    }
};

class TrialBrowserDock final : public ViewDock {
    // tr() in this class's own context (the one lupdate gives it; without this, the base's tr()).
    Q_DECLARE_TR_FUNCTIONS(snapid::studio::TrialBrowserDock)

public:
    TrialBrowserDock(const ViewContext& context, QWidget* parent) : ViewDock(QStringLiteral("trialBrowser"), parent) {
        _browser = new snapid::widgets::TrialBrowserWidget(this);
        _browser->setSelection(context.selection);
        connect(_browser, &snapid::widgets::TrialBrowserWidget::excludeRequested, this, &ViewDock::excludeRequested);
        connect(_browser, &snapid::widgets::TrialBrowserWidget::includeRequested, this, &ViewDock::includeRequested);
        _browser->filterEdit()->installEventFilter(new WindowShortcutsPassThrough(_browser));
        setView(_browser);
        retranslateUi();
    }
    void setDocuments(const snapid::Dataset* dataset, const snapid::Model*) override {
        _browser->setDataset(dataset);
        // The dataset's folder, where its trials' snapshots (trials/<id>.jpg) are.
        const auto* window = qobject_cast<const MainWindow*>(parentWidget());
        const Project* project = window ? window->project() : nullptr;
        _browser->setDatasetFolder(dataset && project && !project->activeDataset().empty()
                                       ? QString::fromStdString(project->datasetFolder(project->activeDataset()).string())
                                       : QString());
    }
    void appendTrials(const snapid::Dataset& dataset, std::size_t first, const snapid::Model*) override {
        _browser->appendTrials(dataset, first); // the same dataset: its folder stays
    }
    void setExcludedTrials(const QSet<QString>& ids) override { _browser->setExcludedTrials(ids); }
    void retranslateUi() override { setWindowTitle(tr("Trials")); }

private:
    snapid::widgets::TrialBrowserWidget* _browser = nullptr;
};
} // namespace

ViewDock* createTrialBrowserDock(const ViewContext& context, QWidget* parent) {
    return new TrialBrowserDock(context, parent);
}

} // namespace snapid::studio
