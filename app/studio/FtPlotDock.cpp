// SPDX-License-Identifier: Apache-2.0
// The live F/T plot's dock (widgets/ftplot).
#include "ViewDocks.h"

#include "CellSession.h"

#include "ftplot/FtPlotWidget.h"

#include <QCoreApplication>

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
        // The active model's assembly cut-off, drawn t_span after each assembly start.
        const snapid::PhaseModel* assembly = model ? model->phase(snapid::Phase::Assembly) : nullptr;
        _plot->setTSpan(assembly ? assembly->tSpanSeconds : 0.0);
    }
    void appendTrials(const snapid::Dataset& dataset, std::size_t first, const snapid::Model*) override {
        _plot->appendTrials(dataset, first);
    }
    void setExcludedTrials(const QSet<QString>& ids) override { _plot->setExcludedTrials(ids); }
    void showSnapshot(const CellSnapshot& snapshot) override {
        if (!snapshot.samples.empty()) _plot->appendSamples(snapshot.samples);
        // After the samples, so that a restarted sensor clock is already joined on the plot's axis.
        for (const LivePhaseStart& start : snapshot.phaseStarts) _plot->markPhaseStart(start.phase, start.sensorTime_s);
    }
    void liveTrialStarted() override {
        _plot->setMode(snapid::widgets::FtPlotWidget::Mode::Live);
        _plot->clearSamples();
    }
    bool exportImage(const QString& path) override { return _plot->exportImage(path); }
    void retranslateUi() override { setWindowTitle(tr("F/T plot")); }

private:
    snapid::widgets::FtPlotWidget* _plot = nullptr;
};
} // namespace

ViewDock* createFtPlotDock(const ViewContext& context, QWidget* parent) { return new FtPlotDock(context, parent); }

} // namespace snapid::studio
