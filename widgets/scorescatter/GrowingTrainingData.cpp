// SPDX-License-Identifier: Apache-2.0
#include "scorescatter/GrowingTrainingData.h"

#include "method/Trainer.h"

namespace snapid::widgets {

namespace {

/// `a`'s rows followed by `b`'s (the same phase and grid).
PhaseTrainingData joined(const PhaseTrainingData& a, const PhaseTrainingData& b) {
    PhaseTrainingData out;
    out.phase = a.phase;
    out.dtSeconds = a.dtSeconds;
    out.trialIds = a.trialIds;
    out.trialIds.insert(out.trialIds.end(), b.trialIds.begin(), b.trialIds.end());
    out.states = a.states;
    out.states.insert(out.states.end(), b.states.begin(), b.states.end());
    for (std::size_t j = 0; j < out.curves.size(); ++j) {
        const Eigen::MatrixXd& top = a.curves[j];
        const Eigen::MatrixXd& bottom = b.curves[j];
        Eigen::MatrixXd& m = out.curves[j];
        m.resize(top.rows() + bottom.rows(), std::max(top.cols(), bottom.cols()));
        m.topRows(top.rows()) = top;
        m.bottomRows(bottom.rows()) = bottom;
    }
    return out;
}

} // namespace

PhaseCurves grownPhaseCurves(PhaseCurves previous, const ScatterTrials& trials, std::size_t total, Phase phase,
                             double tSpanSeconds, double rateHz) {
    if (!previous.data) {
        previous.data = std::make_shared<const PhaseTrainingData>(
            phaseTrainingData(*trials.given, phase, tSpanSeconds, rateHz));
        previous.trialsRead = trials.given->trials.size();
    }
    if (previous.trialsRead >= total) return previous;
    // Only the trials not read yet: copies of those few, resampled as the whole dataset would be.
    Dataset added;
    for (std::size_t i = previous.trialsRead; i < total; ++i)
        added.trials.push_back(*trials.appended[i - trials.firstAppended]);
    const PhaseTrainingData more = phaseTrainingData(added, phase, tSpanSeconds, rateHz);
    if (more.trialCount() > 0)
        previous.data = std::make_shared<const PhaseTrainingData>(joined(*previous.data, more));
    previous.trialsRead = total;
    return previous;
}

} // namespace snapid::widgets
