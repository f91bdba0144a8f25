// SPDX-License-Identifier: Apache-2.0
#include "method/ModelFormatTSpan.h"

#include "method/SettingSpec.h"
#include "method/TrainingSettingSpecs.h"

namespace snapid {

namespace {

/// The settings' copy of a phase's t_span; none for a probing phase left to the data.
std::optional<double> settingsTSpan(const TrainingSettings& s, Phase phase) {
    if (phase == Phase::Assembly) return s.tSpanSeconds;
    return s.probeTSpanSeconds;
}

std::string seconds(double s) { return jsonNumberText(s) + " s"; }

} // namespace

const char* tSpanSettingKey(Phase phase) { return phase == Phase::Assembly ? "t_span_s" : "probe_t_span_s"; }

TrainingSettings settingsToStore(const Model& model) {
    TrainingSettings s = model.settings;
    for (size_t i = 0; i < model.phases.size(); ++i) {
        const PhaseModel& pm = model.phases[i];
        if (pm.phase != Phase::Assembly && !s.probeTSpanSeconds) s.probeTSpanSeconds = pm.tSpanSeconds;
        const double stored = *settingsTSpan(s, pm.phase);
        if (pm.tSpanSeconds != stored)
            throw DataError(formatMessage("model.tSpanDiffers", {std::to_string(i), std::string(phaseKey(pm.phase)),
                                                                 seconds(pm.tSpanSeconds), tSpanSettingKey(pm.phase),
                                                                 seconds(stored)}));
    }
    return s;
}

double readPhaseTSpan(const JsonField& phaseField, Phase phase, int schema, TrainingSettings& settings) {
    const std::string key = tSpanSettingKey(phase);
    if (schema >= 2) {
        if (phaseField.has("t_span_s"))
            phaseField.fail("t_span_s", formatMessage("model.tSpanNotField", {std::to_string(schema), key}));
        if (const auto stored = settingsTSpan(settings, phase)) return *stored;
        throw DataError(formatMessage("json.field", {phaseField.where(), "settings." + key,
                                                     formatMessage("model.tSpanNull", {std::string(phaseKey(phase))})}));
    }
    // Schema 1: the phase's copy, checked against the settings' one.
    const JsonField copy = phaseField.member("t_span_s");
    const double value = copy.number();
    if (const std::string problem = settingProblem(trainingSettingSpec(key).info, value); !problem.empty())
        copy.fail(problem);
    if (phase != Phase::Assembly && !settings.probeTSpanSeconds) {
        settings.probeTSpanSeconds = value; // schema 1 left it to the data: the first probing phase has it
        return value;
    }
    const double stored = *settingsTSpan(settings, phase);
    if (value != stored)
        copy.fail(formatMessage("model.tSpanDisagrees", {seconds(value), key, seconds(stored)}));
    return value;
}

} // namespace snapid
