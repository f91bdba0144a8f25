// SPDX-License-Identifier: Apache-2.0
#include "StartChecklist.h"

#include "FlowLayout.h"
#include "RecentProjects.h"
#include "workflows/WorkflowContext.h"

#include <QAction>
#include <QDockWidget>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QMainWindow>
#include <QTimer>
#include <QToolButton>

#include <algorithm>

namespace snapid::studio {

namespace {

class StartChecklist final : public QWidget {
    Q_OBJECT
public:
    StartChecklist(QWidget& window, WorkflowContext& context) : QWidget(&window), _context(context) {
        setObjectName(QStringLiteral("startChecklistPage"));
        auto* grid = new QGridLayout(this);
        _intro = new QLabel;
        _intro->setWordWrap(true);
        grid->addWidget(_intro, 0, 0, 1, 3);
        const char* actions[][2] = {{"newProjectAction", "openProjectAction"},
                                    {"collectDataAction", nullptr},
                                    {"retrainDeployAction", nullptr},
                                    {"runInsertionAction", nullptr}};
        for (int step = 0; step < kSteps; ++step) {
            _ticks[step] = new QLabel;
            _ticks[step]->setObjectName(QStringLiteral("startStepTick%1").arg(step + 1));
            _texts[step] = new QLabel;
            _texts[step]->setWordWrap(true);
            auto* buttons = new FlowLayout; // wraps where the dock is narrow (Japanese texts)
            for (const char* name : actions[step]) {
                if (!name) continue;
                if (auto* action = window.findChild<QAction*>(QLatin1String(name))) {
                    auto* button = new QToolButton;
                    button->setDefaultAction(action);
                    buttons->addWidget(button);
                }
            }
            grid->addWidget(_ticks[step], 1 + 2 * step, 0, Qt::AlignTop);
            grid->addWidget(_texts[step], 1 + 2 * step, 1);
            grid->addLayout(buttons, 2 + 2 * step, 1);
        }
        grid->setColumnStretch(1, 1);
        grid->setRowStretch(1 + 2 * kSteps, 1);
        retranslateUi();
        connect(&context, &WorkflowContext::projectChanged, this, &StartChecklist::update);
        connect(&context, &WorkflowContext::datasetChanged, this, &StartChecklist::update);
        connect(&context, &WorkflowContext::modelChanged, this, &StartChecklist::update);
        connect(&context, &WorkflowContext::anyRunSeatedChanged, this, &StartChecklist::update);
        update();
    }

    /// Which steps are done: a project, a dataset with trials, a model, a run of the project seated.
    void update() {
        const bool done[kSteps] = {_context.project() != nullptr,
                                   _context.dataset() && !_context.dataset()->trials.empty(), _context.model() != nullptr,
                                   _context.project() && _context.anyRunSeated()};
        for (int step = 0; step < kSteps; ++step) _ticks[step]->setText(done[step] ? QStringLiteral("✔") : QStringLiteral("○"));
    }

protected:
    void changeEvent(QEvent* event) override {
        if (event->type() == QEvent::LanguageChange) retranslateUi();
        QWidget::changeEvent(event);
    }

private:
    static constexpr int kSteps = 4;

    void retranslateUi() {
        _intro->setText(tr("<b>From a first start to a recovery</b>, on the virtual cell or a UR3 cell:"));
        _texts[0]->setText(tr("1. <b>Project</b>: create a project in a new folder, or open one."));
        _texts[1]->setText(tr("2. <b>Collect</b>: a guided campaign inserts at the planned offsets and "
                              "records each trial into a dataset."));
        _texts[2]->setText(tr("3. <b>Train</b>: Retrain & Deploy trains the model on the dataset, validates it "
                              "and deploys it when it passes."));
        _texts[3]->setText(tr("4. <b>Run</b>: insert at an offset; the model identifies the error and the "
                              "recovery follows."));
        if (auto* dock = qobject_cast<QDockWidget*>(parentWidget())) dock->setWindowTitle(tr("Getting started"));
    }

    WorkflowContext& _context;
    QLabel* _intro = nullptr;
    QLabel* _ticks[kSteps] = {};
    QLabel* _texts[kSteps] = {};
};

} // namespace

QDockWidget* installStartChecklist(WorkflowHost& host, WorkflowContext& context) {
    QWidget& window = *host.window();
    auto* dock = new QDockWidget(&window);
    dock->setObjectName(QStringLiteral("startChecklist"));
    auto* page = new StartChecklist(window, context);
    dock->setWidget(page);
    dock->setWindowTitle(StartChecklist::tr("Getting started"));
    host.addDock(dock, Qt::LeftDockWidgetArea);
    dock->hide();
    // A first start (no project ever opened): shown in front, once the layout is restored.
    if (RecentProjects::list().isEmpty())
        QTimer::singleShot(0, dock, [dock, page, &context] {
            if (context.project()) return;
            dock->show();
            dock->raise();
            // As tall as its steps (above the trial browser), so that none of them scrolls away;
            // once the layout has placed it (the next turn of the event loop).
            QTimer::singleShot(0, dock, [dock, page] {
                auto* window = qobject_cast<QMainWindow*>(dock->parentWidget());
                auto* browser = window ? window->findChild<QDockWidget*>(QStringLiteral("trialBrowser")) : nullptr;
                if (!browser || window->dockWidgetArea(browser) != window->dockWidgetArea(dock)) return;
                const int title = 2 * dock->fontMetrics().height(), both = dock->height() + browser->height();
                const int steps = (page->hasHeightForWidth() ? page->heightForWidth(dock->width()) : page->sizeHint().height()) + title;
                window->resizeDocks({dock, browser}, {steps, std::max(both - steps, browser->minimumSizeHint().height())}, Qt::Vertical);
            });
        });
    return dock;
}

} // namespace snapid::studio

#include "StartChecklist.moc"
