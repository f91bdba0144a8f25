// SPDX-License-Identifier: Apache-2.0
#include "Options.h"

#include "method/TrainingSettingSpecs.h"

#include <optional>
#include <string_view>

namespace snapid::cli {

std::vector<OptionSpec> operator+(std::vector<OptionSpec> a, const std::vector<OptionSpec>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

double settingOptionValue(const CommandLine& cl, const SettingInfo& info) {
    const double value = info.integer ? cl.integer(info.option, 0) : cl.number(info.option, 0.0);
    const std::string problem = settingProblem(info, value);
    if (!problem.empty()) throw UsageError("option --" + std::string(info.option) + ": " + problem);
    return value;
}

namespace {

/// The option of a numeric training setting, its help line from the setting's description.
OptionSpec settingOption(const char* key, const char* argument) {
    const TrainingSettingSpec& spec = trainingSettingSpec(key);
    return {spec.info.option, argument, settingHelp(spec.info, spec.fallback())};
}

/// Every numeric setting that has an option, checked against its range.
void readSettingOptions(const CommandLine& cl, bool readTSpan, TrainingSettings& s) {
    for (const TrainingSettingSpec& spec : trainingSettingSpecs()) {
        const SettingInfo& info = spec.info;
        if (!info.option || !cl.has(info.option) || (!readTSpan && info.key == std::string_view("t_span_s"))) continue;
        spec.set(s, settingOptionValue(cl, info));
    }
}

/// The option of a choice setting: its argument lists the choices, its help line from the description.
OptionSpec choiceOption(const char* key) {
    const ChoiceSettingInfo& info = trainingChoiceSpec(key);
    return {info.option, choicesText(info, "|"), choiceHelp(info)};
}

/// The value of a choice setting's option, `fallback` when absent; UsageError
/// "option --fpca: expected one of bspline, discrete, got "wavelet"" for another value.
template <typename Key>
Key choiceOptionValue(const CommandLine& cl, const char* key, Key fallback, std::optional<Key> (*fromKey)(std::string_view)) {
    const ChoiceSettingInfo& info = trainingChoiceSpec(key);
    const auto v = cl.optionalValue(info.option);
    if (!v) return fallback;
    const std::string problem = choiceProblem(info, *v);
    if (!problem.empty()) throw UsageError("option --" + std::string(info.option) + ": " + problem);
    return fromKey(*v).value(); // the description lists the enum's own keys
}

} // namespace

std::vector<OptionSpec> trainingOptions() {
    return {
        settingOption("t_span_s", "S"),
        settingOption("probe_t_span_s", "S"),
        settingOption("fpca.components", "P"),
        choiceOption("fpca.method"),
        choiceOption("scope"),
        choiceOption("selection"),
        settingOption("folds", "K"),
        settingOption("svm.C", "c"),
        settingOption("svm.gamma", "g"),
        {"grid-search", "", "with --no-search: choose C and gamma per classifier by libsvm's grid search (slow)"},
        {"no-search", "", "train with the fixed settings above (no self-calibration): today's models exactly"},
        choiceOption("search.scope"),
        choiceOption("search.guard"),
        choiceOption("search.walk"),
        settingOption("search.fold_repeats", "R"),
        settingOption("fpca.basis_size", "K"),
        settingOption("fpca.roughness_penalty", "L"),
        {"seed", "S", "seed of the folds and Platt's sigmoid, 0..2^64-1 (default 1)"},
        {"threads", "N", "worker threads (default: all cores; results do not depend on it)"},
    };
}

TrainingSettings trainingSettingsFrom(const CommandLine& cl, bool readTSpan) {
    TrainingSettings s;
    readSettingOptions(cl, readTSpan, s);
    s.fpca.method = choiceOptionValue(cl, "fpca.method", s.fpca.method, fpcaMethodFromKey);
    s.scope = choiceOptionValue(cl, "scope", s.scope, fpcaScopeFromKey);
    s.selection = choiceOptionValue(cl, "selection", s.selection, selectionFromKey);
    s.svm.gridSearch = cl.has("grid-search");
    s.seed = cl.unsignedInteger("seed", s.seed);
    s.search = !cl.has("no-search");
    s.searchScope = choiceOptionValue(cl, "search.scope", s.searchScope, searchScopeFromKey);
    s.searchGuard = choiceOptionValue(cl, "search.guard", s.searchGuard, searchGuardFromKey);
    s.walk = choiceOptionValue(cl, "search.walk", s.walk, nodeWalkFromKey);
    return s;
}

int threadsFrom(const CommandLine& cl) {
    const int t = cl.integer("threads", 0);
    if (t < 0) throw UsageError("option --threads: must not be negative");
    return t;
}

std::vector<OptionSpec> identifyOptions() {
    return {
        {"policy", "weakest-node-accuracy|weakest-node-score|fused",
         "how to use the probing results (default: the model's chosen policy, else weakest-node-accuracy)"},
        {"score-threshold", "X", "|SVM score| at or below which a node is uncertain (paper's rule: 0.2)"},
        {"accuracy-threshold", "X", "node accuracy at or below which it is uncertain (paper's rule: 0.85)"},
        {"probability-threshold", "P", "probe when the assembly leaf's calibrated probability is below P (0: never)"},
    };
}

IdentifySettings identifySettingsFrom(const CommandLine& cl) {
    IdentifySettings s;
    // Any of these options replaces the model's chosen rules by the paper's, as modified here.
    for (const char* name : {"policy", "score-threshold", "accuracy-threshold", "probability-threshold"})
        if (cl.has(name)) s.useModelChoice = false;
    if (auto v = cl.optionalValue("policy")) {
        auto p = probePolicyFromKey(*v);
        if (!p)
            throw UsageError("option --policy: '" + *v +
                             "' is not weakest-node-accuracy, weakest-node-score or fused");
        s.policy = *p;
    }
    if (auto v = cl.optionalNumber("probability-threshold")) {
        if (*v < 0) throw UsageError("option --probability-threshold: must not be negative");
        s.probabilityThreshold = *v;
    }
    s.scoreThreshold = cl.number("score-threshold", s.scoreThreshold);
    s.accuracyThreshold = cl.number("accuracy-threshold", s.accuracyThreshold);
    if (s.scoreThreshold < 0) throw UsageError("option --score-threshold: must not be negative");
    if (s.accuracyThreshold < 0 || s.accuracyThreshold > 1)
        throw UsageError("option --accuracy-threshold: must lie in [0, 1]");
    return s;
}

} // namespace snapid::cli
