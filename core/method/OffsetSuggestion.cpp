// SPDX-License-Identifier: Apache-2.0
#include "method/OffsetSuggestion.h"

#include "method/Error.h"
#include "method/MessageCatalogue.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace snapid {

namespace {

constexpr int kSuccessState = 1;
constexpr double kNeighbourRadius = 3.0;  // units: beyond it a trial's weight is negligible
constexpr double kBoundaryRadius = 1.5;   // units: trials this close decide "near the boundary"

double distanceUnits(const Offset& a, const Offset& b, const OffsetSuggestionSettings& s) {
    const double x = (a.dx_mm - b.dx_mm) / s.unitX_mm;
    const double t = (a.dtheta_z_deg - b.dtheta_z_deg) / s.unitTheta_deg;
    return std::sqrt(x * x + t * t);
}

constexpr double kMaxCandidatesPerAxis = 2001;  // 1000 steps each side: the ranking is O(axis^2 trials)

double halfAxis(double range, double step) { return std::floor(range / step + 1e-9); }

std::vector<double> gridAxis(double range, double step) {
    std::vector<double> values;
    const int n = static_cast<int>(halfAxis(range, step)); // bounded by checkSuggestionSettings
    for (int k = -n; k <= n; ++k) values.push_back(k * step);
    return values;
}

std::string decimal(double value, int digits) { // locale-independent: the Studio sets the user's
    char buffer[64];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, digits).ptr;
    return std::string(buffer, end);
}

/// "ID (margin M[, wrong][, phases disagree])", followed by ", " and `rest` when there is one.
std::string trialReason(const TrialUncertainty& t, const std::string& rest) {
    static constexpr const char* kIds[2][4] = {
        {"suggest.trial", "suggest.trialWrong", "suggest.trialDisagree", "suggest.trialWrongDisagree"},
        {"suggest.trialAnd", "suggest.trialWrongAnd", "suggest.trialDisagreeAnd", "suggest.trialWrongDisagreeAnd"}};
    const char* id = kIds[rest.empty() ? 0 : 1][(t.wrong ? 1 : 0) + (t.disagree ? 2 : 0)];
    std::vector<std::string> args{t.id, decimal(t.margin, 2)};
    if (!rest.empty()) args.push_back(rest);
    return formatMessage(id, args);
}

std::string formatReason(const std::vector<std::pair<double, const TrialUncertainty*>>& contributors,
                         double boundary, double nearest_units) {
    std::vector<const TrialUncertainty*> unsure;
    for (std::size_t i = 0; i < contributors.size() && i < 2; ++i) {
        if (contributors[i].second->value() <= 0.05) break;
        unsure.push_back(contributors[i].second);
    }
    std::string trials;
    for (auto t = unsure.rbegin(); t != unsure.rend(); ++t) trials = trialReason(**t, trials);
    const std::string steps = decimal(nearest_units, 1);
    if (boundary > 0.0)
        return trials.empty() ? formatMessage("suggest.boundary", {steps})
                              : formatMessage("suggest.unsureNearBoundary", {trials, steps});
    return trials.empty() ? formatMessage("suggest.sparse") : formatMessage("suggest.unsureNear", {trials});
}

} // namespace

std::vector<TrialUncertainty> trialUncertainties(const Model& model, const Dataset& dataset,
                                                 const IdentifySettings& settings) {
    std::vector<TrialUncertainty> result;
    for (const Trial& trial : dataset.trials) {
        if (!trial.state || !trial.offset || !trial.phases.count(Phase::Assembly)) continue;
        const Decision d = identifyTrial(model, trial.phases, settings, trial.id);
        TrialUncertainty u;
        u.id = trial.id;
        u.offset = *trial.offset;
        double leastSure = 1.0;
        for (const NodeVisit& v : d.assembly.visits) leastSure = std::min(leastSure, v.probability);
        u.margin = std::clamp(2.0 * (1.0 - leastSure), 0.0, 1.0);
        u.wrong = d.state != *trial.state;
        u.disagree = d.probed && d.probingState && *d.probingState != d.assemblyState;
        result.push_back(u);
    }
    return result;
}

void checkSuggestionSettings(const OffsetSuggestionSettings& s) {
    if (!(s.count > 0 && s.candidateStepX_mm > 0 && s.candidateStepTheta_deg > 0 && s.unitX_mm > 0 &&
          s.unitTheta_deg > 0 && s.rangeX_mm >= 0 && s.rangeTheta_deg >= 0 && std::isfinite(s.rangeX_mm) &&
          std::isfinite(s.rangeTheta_deg)))
        throw std::invalid_argument("offset suggestion: count, steps and units must be positive, ranges finite and not negative");
    for (const auto& [range, step, what] : {std::tuple{s.rangeX_mm, s.candidateStepX_mm, "dx"},
                                            std::tuple{s.rangeTheta_deg, s.candidateStepTheta_deg, "dtheta_z"}})
        if (2.0 * halfAxis(range, step) + 1.0 > kMaxCandidatesPerAxis)
            throw std::invalid_argument(std::string("offset suggestion: the ") + what + " range gives more than " +
                                        std::to_string(int(kMaxCandidatesPerAxis)) + " candidates (range / step)");
}

std::vector<SuggestedOffset> rankOffsets(const std::vector<TrialUncertainty>& trials,
                                         const std::vector<std::pair<Offset, int>>& labelledOffsets,
                                         const OffsetSuggestionSettings& s) {
    checkSuggestionSettings(s);
    if (labelledOffsets.empty()) throw DataError(formatMessage("suggest.noLabelledOffset"));

    std::vector<SuggestedOffset> candidates;
    for (double dx : gridAxis(s.rangeX_mm, s.candidateStepX_mm)) {
        for (double dth : gridAxis(s.rangeTheta_deg, s.candidateStepTheta_deg)) {
            const Offset c{dx, dth};
            double weight = 0.0, weighted = 0.0;
            std::vector<std::pair<double, const TrialUncertainty*>> contributors;
            for (const TrialUncertainty& t : trials) {
                const double d = distanceUnits(c, t.offset, s);
                if (d > kNeighbourRadius) continue;
                const double w = std::exp(-0.5 * d * d);
                weight += w;
                weighted += w * t.value();
                contributors.emplace_back(w * t.value(), &t);
            }
            double nearest = kNeighbourRadius * 10.0;
            bool successNear = false, errorNear = false;
            for (const auto& [offset, state] : labelledOffsets) {
                const double d = distanceUnits(c, offset, s);
                nearest = std::min(nearest, d);
                if (d <= kBoundaryRadius) (state == kSuccessState ? successNear : errorNear) = true;
            }
            SuggestedOffset suggestion;
            suggestion.offset = c;
            suggestion.uncertainty = weight > 0.0 ? weighted / weight : 0.0;
            suggestion.boundary = successNear && errorNear ? std::min(1.0, nearest) : 0.0;
            suggestion.score = suggestion.uncertainty + s.boundaryWeight * suggestion.boundary;
            std::sort(contributors.begin(), contributors.end(),
                      [](const auto& a, const auto& b) { return a.first > b.first; });
            suggestion.reason = formatReason(contributors, suggestion.boundary, nearest);
            candidates.push_back(std::move(suggestion));
        }
    }
    // Best first; ties (equal scores) in grid order, so the result is the same on every run.
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const SuggestedOffset& a, const SuggestedOffset& b) { return a.score > b.score; });
    std::vector<SuggestedOffset> chosen;
    for (const SuggestedOffset& c : candidates) {
        if (static_cast<int>(chosen.size()) >= s.count || c.score <= 0.0) break;
        const bool spread = std::all_of(chosen.begin(), chosen.end(), [&](const SuggestedOffset& p) {
            return distanceUnits(p.offset, c.offset, s) >= s.minSeparation;
        });
        if (spread) chosen.push_back(c);
    }
    return chosen;
}

std::vector<SuggestedOffset> suggestOffsets(const Model& model, const Dataset& dataset,
                                            const OffsetSuggestionSettings& settings) {
    std::vector<std::pair<Offset, int>> labelled;
    for (const Trial& trial : dataset.trials)
        if (trial.state && trial.offset) labelled.emplace_back(*trial.offset, *trial.state);
    return rankOffsets(trialUncertainties(model, dataset, settings.identify), labelled, settings);
}

} // namespace snapid
