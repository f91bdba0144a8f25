// SPDX-License-Identifier: Apache-2.0
// The live F/T plot's dock (widgets/ftplot).
#include "ViewDocks.h"

#include "CellSession.h"

#include "ftplot/FtPlotWidget.h"

#include <QCoreApplication>
#include <QLabel>
#include <QTimer>

namespace snapid::studio {

namespace {
class FtPlotDock final : public ViewDock {
    // tr() in this class's own context (the one lupdate gives it; without this, the base's tr()).
    Q_DECLARE_TR_FUNCTIONS(snapid::studio::FtPlotDock)

public:
    FtPlotDock(const ViewContext& context, QWidget* parent) : ViewDock(QStringLiteral("ftPlot"), parent) {
        _plot = new snapid::widgets::FtPlotWidget(this);
        _plot->setSelection(context.selection);
        setView(_plot);
        retranslateUi();
    }
    void setDocuments(const snapid::Dataset* dataset, const snapid::Model* model) override {
        _plot->setDataset(dataset);
        if (model && !model->phases.empty()) _plot->setTSpan(model->phases.front().tSpanSeconds);
    }
    void setExcludedTrials(const QSet<QString>& ids) override { _plot->setExcludedTrials(ids); }
    void showSnapshot(const CellSnapshot& snapshot) override {
        if (!snapshot.samples.empty()) _plot->appendSamples(snapshot.samples);
    }
    void liveTrialStarted() override {
        _plot->setMode(snapid::widgets::FtPlotWidget::Mode::Live);
        _plot->clearSamples();
    }
    void liveTrialRecorded(const snapid::cell::RecordedTrial& trial) override {
        // After the next snapshot has brought the trial's last samples (with t_span after the
        // assembly marker).
        QTimer::singleShot(250, _plot, [plot = _plot, phases = trial.trial.phases] { plot->markRecordedPhases(phases); });
    }
    bool exportImage(const QString& path) override { return _plot->exportImage(path); }
    void retranslateUi() override { setWindowTitle(tr("F/T plot")); }

private:
    snapid::widgets::FtPlotWidget* _plot = nullptr;
};
} // namespace

ViewDock* createFtPlotDock(const ViewContext& context, QWidget* parent) { return new FtPlotDock(context, parent); }

} // namespace snapid::studio
