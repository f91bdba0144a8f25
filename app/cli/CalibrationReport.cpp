// SPDX-License-Identifier: Apache-2.0
#include "CalibrationReport.h"

#include "TextReport.h"

#include "method/ModelFormat.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace snapid::cli {

namespace {

std::string countsText(const HeldOutCounts& c) {
    char line[160];
    std::snprintf(line, sizeof line, "final %d/%d %s (probed %d, improved %d, deteriorated %d)", c.finalCorrect,
                  c.trials, percent(c.finalCorrect, c.trials).c_str(), c.probed, c.improved, c.deteriorated);
    return line;
}

void printBins(std::ostream& out, const Reliability& r) {
    char cell[32];
    out << "    P(decided state)";
    for (const auto& b : r.bins) {
        std::snprintf(cell, sizeof cell, "  %4.2f-%4.2f", b.from, b.to);
        out << cell;
    }
    out << "\n    trials          ";
    for (const auto& b : r.bins) {
        std::snprintf(cell, sizeof cell, "  %9d", b.count);
        out << cell;
    }
    out << "\n    mean predicted  ";
    for (const auto& b : r.bins) {
        if (b.count) std::snprintf(cell, sizeof cell, "  %9.2f", b.meanPredicted);
        else std::snprintf(cell, sizeof cell, "  %9s", "-");
        out << cell;
    }
    out << "\n    observed right  ";
    for (const auto& b : r.bins) {
        if (b.count) std::snprintf(cell, sizeof cell, "  %9.2f", b.observed);
        else std::snprintf(cell, sizeof cell, "  %9s", "-");
        out << cell;
    }
    out << "\n";
}

} // namespace

void printSelfCalibration(std::ostream& out, const Model& model) {
    const PhaseModel* assembly = model.phase(Phase::Assembly);
    if (!assembly || !assembly->identification) {
        out << "identification: the paper's fixed rule (the model is not self-calibrated)\n";
        return;
    }
    const IdentificationChoice& c = *assembly->identification;
    if (!c.applies()) {
        out << "identification: " << c.note << "\n";
        return;
    }
    char line[200];
    std::snprintf(line, sizeof line, "identification, chosen on %d out-of-fold decisions (%d folds, %d rules compared):\n",
                  c.chosen.trials, c.folds, c.candidates);
    out << line << "  chosen: " << identifySettingsText(c.settings) << "\n";
    std::snprintf(line, sizeof line, "  out-of-fold: assembly only %d/%d %s, ", c.chosen.assemblyCorrect, c.chosen.trials,
                  percent(c.chosen.assemblyCorrect, c.chosen.trials).c_str());
    out << line << countsText(c.chosen) << "\n";
    if (!c.foldFinalRates.empty()) {
        const double n = static_cast<double>(c.foldFinalRates.size());
        const double mean = std::accumulate(c.foldFinalRates.begin(), c.foldFinalRates.end(), 0.0) / n;
        double var = 0.0;
        for (double r : c.foldFinalRates) var += (r - mean) * (r - mean);
        const auto [lo, hi] = std::minmax_element(c.foldFinalRates.begin(), c.foldFinalRates.end());
        std::snprintf(line, sizeof line, "  final per fold: mean %.1f %%, sd %.1f, range %.1f-%.1f %%\n", 100 * mean,
                      100 * std::sqrt(n > 1 ? var / (n - 1) : 0.0), 100 * *lo, 100 * *hi);
        out << line;
    }
    IdentifySettings paper;
    out << "  the paper's rule (" << identifySettingsText(paper) << "): " << countsText(c.paper) << "\n";
    out << "calibration of the trees' state probabilities (out-of-fold):\n";
    for (const PhaseModel& pm : model.phases) {
        if (!pm.calibration) continue;
        const auto& k = *pm.calibration;
        std::snprintf(line, sizeof line,
                      "  %-9s temperature %.2f, floor %.3f: Brier %.3f -> %.3f, log loss %.3f -> %.3f (%d trials)\n",
                      std::string(phaseKey(pm.phase)).c_str(), k.parameters.temperature, k.parameters.floor,
                      k.before.brier, k.after.brier, k.before.logLoss, k.after.logLoss, k.after.trials);
        out << line;
    }
}

nlohmann::json selfCalibrationJson(const Model& model) {
    nlohmann::json out = {{"identification", nullptr}, {"calibration", nlohmann::json::array()}};
    const PhaseModel* assembly = model.phase(Phase::Assembly);
    if (assembly && assembly->identification) {
        const IdentificationChoice& c = *assembly->identification;
        out["identification"] = {
            {"chosen", identifySettingsText(c.settings)},
            {"policy", std::string(probePolicyKey(c.settings.policy))},
            {"probability_threshold", c.settings.probabilityThreshold ? nlohmann::json(*c.settings.probabilityThreshold)
                                                                     : nlohmann::json(nullptr)},
            {"score_threshold", c.settings.scoreThreshold},
            {"accuracy_threshold", c.settings.accuracyThreshold},
            {"folds", c.folds},
            {"out_of_fold", heldOutCountsJson(c.chosen)},
            {"paper_rule_out_of_fold", heldOutCountsJson(c.paper)},
            {"fold_final_rates", c.foldFinalRates},
            {"note", c.note}};
    }
    for (const PhaseModel& pm : model.phases)
        if (pm.calibration)
            out["calibration"].push_back({{"phase", std::string(phaseKey(pm.phase))},
                                          {"temperature", pm.calibration->parameters.temperature},
                                          {"floor", pm.calibration->parameters.floor},
                                          {"before", reliabilityJson(pm.calibration->before)},
                                          {"after", reliabilityJson(pm.calibration->after)}});
    return out;
}

void printTreeReliability(std::ostream& out, const std::vector<TreeReliability>& trees, const char* title) {
    char line[200];
    out << title << "\n";
    std::snprintf(line, sizeof line, "  %-9s %6s  %-21s %-21s\n", "tree", "trials", "Brier raw -> calibrated",
                  "log loss raw -> calib.");
    out << line;
    for (const auto& t : trees) {
        std::snprintf(line, sizeof line, "  %-9s %6d  %.3f -> %.3f%-8s %.3f -> %.3f%s\n",
                      std::string(phaseKey(t.phase)).c_str(), t.raw.trials, t.raw.brier, t.calibratedFit.brier, "",
                      t.raw.logLoss, t.calibratedFit.logLoss, t.calibrated ? "" : "  (not calibrated)");
        out << line;
    }
    for (const auto& t : trees) {
        out << "  reliability of " << phaseKey(t.phase) << (t.calibrated ? " (calibrated):\n" : " (raw):\n");
        printBins(out, t.calibratedFit);
    }
}

nlohmann::json treeReliabilityJson(const std::vector<TreeReliability>& trees) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& t : trees)
        out.push_back({{"phase", std::string(phaseKey(t.phase))}, {"calibrated", t.calibrated},
                       {"raw", reliabilityJson(t.raw)}, {"calibrated_fit", reliabilityJson(t.calibratedFit)}});
    return out;
}

} // namespace snapid::cli
