// SPDX-License-Identifier: Apache-2.0
// The retrain workflow's "Recommend t_span": the sweep on the thread pool and its result in the
// settings panel (the rest of RetrainWorkflow is in RetrainWorkflow.cpp).
#include "workflows/retrain/RetrainWorkflow.h"

#include "workflows/WorkflowContext.h"
#include "workflows/retrain/BackgroundJob.h"
#include "workflows/retrain/RetrainLog.h"
#include "workflows/retrain/TrainingSettingsPanel.h"

#include "method/Dataset.h"
#include "method/Evaluation.h"
#include "method/Trainer.h"

#include <QCoreApplication>

namespace snapid::studio {

/// One "Recommend t_span": the sweep's points and the recommendation.
struct RetrainWorkflow::Sweep {
    std::vector<std::pair<double, double>> points; ///< t_span, assembly-only success
    std::optional<double> recommended;
    QString where;
};

bool RetrainWorkflow::recommendTSpan() {
    if (_job->isRunning()) return false;
    QString why;
    std::optional<snapid::Dataset> data = _trainingData(&why);
    if (!data) {
        _settingsPanel->showSweepMessage(why);
        return false;
    }
    const snapid::project::ProjectSettings settings = _settingsPanel->settings();
    auto training = std::make_shared<const snapid::Dataset>(std::move(*data));
    std::string validationFolder;
    if (!settings.validationDataset.empty())
        validationFolder = _context.project()->datasetFolder(settings.validationDataset).string();
    auto sweep = std::make_shared<Sweep>();
    const bool started = _job->start(kSweepJob, [training, validationFolder, settings, sweep](BackgroundJob::Context& context) {
        snapid::Dataset train, valid;
        if (!validationFolder.empty()) {
            train = *training;
            valid = snapid::loadDataset(validationFolder);
            sweep->where = QCoreApplication::translate("snapid::studio::RetrainWorkflow", "validated on '%1'")
                               .arg(QString::fromStdString(valid.name));
        } else {
            // No validation dataset: half of the labelled trials, stratified by state, is held out.
            snapid::HalfSplit halves = snapid::splitLabelledInHalves(*training, settings.training.seed);
            train = std::move(halves.train);
            valid = std::move(halves.valid);
            sweep->where = QCoreApplication::translate("snapid::studio::RetrainWorkflow",
                                                       "trained on half of the data, validated on the other half");
        }
        const std::vector<double> tSpans = snapid::recommendationTSpanGrid(train);
        snapid::TrainingControl control;
        control.cancel = &context.cancel();
        const auto reportStep = [&](size_t i) {
            context.report(QCoreApplication::translate("snapid::studio::RetrainWorkflow", "t_span %1 s (%2 of %3)")
                               .arg(tSpans[i], 0, 'f', 2)
                               .arg(i + 1)
                               .arg(tSpans.size()),
                           static_cast<int>(i), static_cast<int>(tSpans.size()));
        };
        const std::vector<snapid::SweepPoint> points =
            snapid::sweepAssemblyTSpan(train, valid, tSpans, settings.training, control, reportStep);
        for (const snapid::SweepPoint& p : points) sweep->points.emplace_back(p.tSpanSeconds, p.report.rates.assemblyRate());
        sweep->recommended = snapid::recommendTSpan(points, settings.recommendTarget);
    });
    if (!started) return false;
    _sweep = sweep;
    _updateActions();
    _settingsPanel->setSweepProgress(tr("Sweeping t_span…"), 0, 0);
    return true;
}

void RetrainWorkflow::_finishSweep(bool cancelled, const QString& error) {
    std::shared_ptr<Sweep> sweep = std::move(_sweep);
    _settingsPanel->setSweepRunning(false);
    if (cancelled) {
        _settingsPanel->showSweepMessage(tr("Sweep cancelled."));
        emit sweepFinished(false, 0.0);
        return;
    }
    if (!error.isEmpty() || !sweep) {
        _settingsPanel->showSweepMessage(tr("The sweep failed: %1").arg(error));
        qCWarning(lcRetrain).noquote() << tr("t_span sweep failed: %1").arg(error);
        emit sweepFinished(false, 0.0);
        return;
    }
    _settingsPanel->showSweep(sweep->points, sweep->recommended, sweep->where);
    if (sweep->recommended) qCInfo(lcRetrain).noquote() << tr("Recommended t_span: %1 s").arg(*sweep->recommended, 0, 'f', 2);
    emit sweepFinished(sweep->recommended.has_value(), sweep->recommended.value_or(0.0));
}

} // namespace snapid::studio
