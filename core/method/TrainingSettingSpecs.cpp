// SPDX-License-Identifier: Apache-2.0
#include "method/TrainingSettingSpecs.h"

#include <limits>
#include <stdexcept>

namespace snapid {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr NumberRange kPositive{0.0, kInf, true, false};
constexpr NumberRange kNotNegative{0.0, kInf, false, false};
constexpr NumberRange atLeast(double low) { return {low, kInf, false, false}; }

using T = TrainingSettings;
std::optional<double> value(double v) { return v; }

// The ranges are what the trainer can work with; spinMax only bounds the Studio's spin boxes.
const std::vector<TrainingSettingSpec> kSpecs = {
    {{"t_span_s", "t-span", "s", kPositive, false, 10.0,
     "assembly profile cut-off: the decision is made this long after contact"},
     [](const T& s) { return value(s.tSpanSeconds); }, [](T& s, double v) { s.tSpanSeconds = v; }},
    {{"probe_t_span_s", "probe-t-span", "s", kPositive, false, 10.0,
     "probing profile length, by default the shortest probing phase"},
     [](const T& s) { return s.probeTSpanSeconds; }, [](T& s, double v) { s.probeTSpanSeconds = v; }},
    {{"rate_hz", nullptr, "Hz", kPositive, false, 1000.0, "resampling grid of every profile"},
     [](const T& s) { return value(s.rateHz); }, [](T& s, double v) { s.rateHz = v; }},
    {{"fpca.components", "components", "", atLeast(1), true, 10.0, "fPCA scores p kept per component"},
     [](const T& s) { return value(s.fpca.components); }, [](T& s, double v) { s.fpca.components = int(v); }},
    {{"fpca.basis_size", "basis-size", "", atLeast(4), true, 200.0, "B-spline basis functions"},
     [](const T& s) { return value(s.fpca.basisSize); }, [](T& s, double v) { s.fpca.basisSize = int(v); }},
    {{"fpca.roughness_penalty", "roughness", "", kNotNegative, false, 1.0, "B-spline roughness penalty lambda"},
     [](const T& s) { return value(s.fpca.roughnessPenalty); }, [](T& s, double v) { s.fpca.roughnessPenalty = v; }},
    {{"folds", "folds", "", atLeast(2), true, 50.0, "folds of the k-fold selection"},
     [](const T& s) { return value(s.folds); }, [](T& s, double v) { s.folds = int(v); }},
    {{"svm.C", "C", "", kPositive, false, 10000.0, "SVM cost C"},
     [](const T& s) { return value(s.svm.C); }, [](T& s, double v) { s.svm.C = v; }},
    {{"svm.gamma", "gamma", "", kPositive, false, 1000.0, "RBF gamma on standardised scores"},
     [](const T& s) { return value(s.svm.gamma); }, [](T& s, double v) { s.svm.gamma = v; }},
    {{"svm.grid_folds", nullptr, "", atLeast(2), true, 50.0, "inner folds of libsvm's grid search"},
     [](const T& s) { return value(s.svm.gridFolds); }, [](T& s, double v) { s.svm.gridFolds = int(v); }},
    {{"kept_candidates", nullptr, "", atLeast(1), true, 100.0, "ranked candidate splits stored per node"},
     [](const T& s) { return value(s.keptCandidates); }, [](T& s, double v) { s.keptCandidates = int(v); }},
    {{"search.candidates", nullptr, "", atLeast(1), true, 20.0, "best-ranked splits a node searches over"},
     [](const T& s) { return value(s.searchCandidates); }, [](T& s, double v) { s.searchCandidates = int(v); }},
    {{"search.fold_repeats", "search-fold-repeats", "", atLeast(1), true, 10.0,
     "fold splits (derived seeds) the search's scores average over"},
     [](const T& s) { return value(s.searchFoldRepeats); }, [](T& s, double v) { s.searchFoldRepeats = int(v); }},
};

const TrainingSettings kDefaults;

// The keys come from the enums' own key functions, so a new enum value needs its entry here.
const std::vector<ChoiceSettingInfo> kChoices = {
    {"fpca.method", "fpca", {fpcaMethodKey(FpcaMethod::BSpline), fpcaMethodKey(FpcaMethod::Discrete)},
     fpcaMethodKey(kDefaults.fpca.method), "fPCA form"},
    {"scope", "fpca-scope", {fpcaScopeKey(FpcaScope::Node), fpcaScopeKey(FpcaScope::Global)},
     fpcaScopeKey(kDefaults.scope), "fit fPCA per node or once per phase"},
    {"selection", "selection", {selectionKey(Selection::KFold), selectionKey(Selection::LeaveOneOut)},
     selectionKey(kDefaults.selection), "split selection scheme"},
    {"search.scope", "search-scope", {searchScopeKey(SearchScope::Node), searchScopeKey(SearchScope::Tree)},
     searchScopeKey(kDefaults.searchScope), "the search chooses p, C and gamma per node or once per tree"},
    {"search.guard", "search-guard",
     {searchGuardKey(SearchGuard::None), searchGuardKey(SearchGuard::OneSe), searchGuardKey(SearchGuard::OneSeScores),
      searchGuardKey(SearchGuard::Separating)},
     searchGuardKey(kDefaults.searchGuard),
     "per tree: the best point, the simplest within one standard error of it, the fewest scores within it, "
     "or the best whose decisions separate every node they can"},
    {"search.walk", "walk",
     {nodeWalkKey(NodeWalk::Sign), nodeWalkKey(NodeWalk::Probability), nodeWalkKey(NodeWalk::SignElseProbability)},
     nodeWalkKey(kDefaults.walk),
     "with the search: walk each node by the sign of its decision value, by its calibrated probability, "
     "or by the sign where its held-out decisions separate the node and else the probability"},
};

} // namespace

const std::vector<ChoiceSettingInfo>& trainingChoiceSpecs() { return kChoices; }

const ChoiceSettingInfo& trainingChoiceSpec(std::string_view key) {
    for (const ChoiceSettingInfo& info : kChoices)
        if (key == info.key) return info;
    throw std::out_of_range("no training choice setting " + std::string(key));
}

const std::vector<TrainingSettingSpec>& trainingSettingSpecs() { return kSpecs; }

const TrainingSettingSpec& trainingSettingSpec(std::string_view key) {
    if (const TrainingSettingSpec* spec = findSetting(kSpecs, key)) return *spec;
    throw std::out_of_range("no training setting " + std::string(key));
}

} // namespace snapid
