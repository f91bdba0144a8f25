// SPDX-License-Identifier: Apache-2.0
// snapid evaluate: the paper's Tables 1-5 for a training and a validation dataset, and t_span sweeps.
#include "CalibrationReport.h"
#include "Commands.h"
#include "Options.h"
#include "TextReport.h"

#include "method/Channel.h"
#include "method/Dataset.h"
#include "method/Evaluation.h"
#include "method/ReportJson.h"
#include "method/TrainingSettingSpecs.h"

#include "project/ProjectSettings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

namespace snapid::cli {

namespace {

std::vector<double> parseList(const std::string& text, const std::string& option) {
    std::vector<double> values;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) values.push_back(parseNumber(item, option));
    if (values.empty()) throw UsageError("option --" + option + ": give at least one value");
    const SettingInfo& tSpan = trainingSettingSpec("t_span_s").info;
    for (double v : values)
        if (const std::string problem = settingProblem(tSpan, v); !problem.empty())
            throw UsageError("option --" + option + ": " + problem);
    return values;
}

std::vector<double> parseSweep(const std::string& text) {
    std::vector<std::string> parts;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ':')) parts.push_back(item);
    if (parts.size() != 3) throw UsageError("option --sweep: expected FROM:TO:STEP, got '" + text + "'");
    const double from = parseNumber(parts[0], "sweep"), to = parseNumber(parts[1], "sweep"),
                 step = parseNumber(parts[2], "sweep");
    if (from <= 0 || to < from || step <= 0) throw UsageError("option --sweep: need 0 < FROM <= TO and STEP > 0");
    std::vector<double> values;
    const int count = static_cast<int>(std::floor((to - from) / step + 1e-9)) + 1;
    if (count > 200) throw UsageError("option --sweep: more than 200 t_span values");
    for (int i = 0; i < count; ++i) values.push_back(std::round((from + i * step) * 1e6) / 1e6);
    return values;
}

OptionSpec targetOption() {
    const project::ProjectSettingSpec& spec = project::projectSettingSpec("retrain.recommend_target");
    return {spec.info.option, "RATE", settingHelp(spec.info, spec.fallback())};
}

void printTables(std::ostream& out, const std::vector<SweepPoint>& sweep) {
    char line[256];
    out << "Table 1: eq. (1) accuracy (leave-one-out) of each node of the assembly tree [%]\n";
    size_t maxNodes = 0;
    for (const auto& p : sweep) maxNodes = std::max<size_t>(maxNodes, p.model.phase(Phase::Assembly)->tree.internalNodeCount());
    out << "  node ";
    for (const auto& p : sweep) {
        std::snprintf(line, sizeof line, "  t_span %.2f s       ", p.tSpanSeconds);
        out << line;
    }
    out << "\n";
    for (size_t k = 0; k < maxNodes; ++k) {
        std::snprintf(line, sizeof line, "  %-4zu ", k + 1);
        out << line;
        for (const auto& p : sweep) {
            const auto internal = p.model.phase(Phase::Assembly)->tree.internalNodes();
            if (k < internal.size()) {
                const TreeNode& n = *internal[k];
                std::snprintf(line, sizeof line, "  %5.1f %-2s %-11s ", 100 * n.looAccuracy,
                              std::string(channelInfo(n.component).label).c_str(), statesText(n.positiveStates).c_str());
            } else {
                std::snprintf(line, sizeof line, "  %-20s ", "-");
            }
            out << line;
        }
        out << "\n";
    }
    out << "\nTable 2: assembly motion only\n  t_span  correct  success rate\n";
    for (const auto& p : sweep) {
        const auto& r = p.report.rates;
        std::snprintf(line, sizeof line, "  %.2f    %3d/%-3d  %s\n", p.tSpanSeconds, r.assemblyCorrect, r.trials,
                      percent(r.assemblyCorrect, r.trials).c_str());
        out << line;
    }
    const auto& last = sweep.back().report;
    out << "\nTable 3: additional probing only\n";
    std::snprintf(line, sizeof line, "  correct %d/%d  success rate %s\n", last.rates.probingOnlyCorrect,
                  last.rates.probingTrials, percent(last.rates.probingOnlyCorrect, last.rates.probingTrials).c_str());
    out << line;
    out << "\nTable 4: probing after an uncertain assembly motion\n"
           "  t_span  probed  improved  deteriorated  correct  success rate\n";
    for (const auto& p : sweep) {
        const auto& r = p.report.rates;
        std::snprintf(line, sizeof line, "  %.2f    %4d    %6d    %10d  %3d/%-3d  %s\n", p.tSpanSeconds, r.probed,
                      r.improved, r.deteriorated, r.combinedCorrect, r.trials,
                      percent(r.combinedCorrect, r.trials).c_str());
        out << line;
    }
    std::snprintf(line, sizeof line, "\nTable 5: per state and offset at t_span %.2f s\n", sweep.back().tSpanSeconds);
    out << line;
    printPerOffset(out, last.perOffset);
    out << "\n";
    printConfusion(out, last.combinedConfusion, "confusion matrix, final decision");
}

/// `evaluate --json`: every t_span's nodes, rates, per-offset table and confusion matrix, the
/// recommendation, the trees' reliability and the self-calibration.
nlohmann::json evaluationDocument(const CommandLine& cl, const std::vector<SweepPoint>& sweep, double target,
                                  const std::optional<double>& recommended,
                                  const std::vector<TreeReliability>& reliability) {
    nlohmann::json points = nlohmann::json::array();
    for (const auto& p : sweep) {
        nlohmann::json nodes = nlohmann::json::array();
        for (const auto& n : p.model.phase(Phase::Assembly)->tree.nodes)
            if (!n.isLeaf())
                nodes.push_back({{"id", n.id}, {"component", std::string(channelInfo(n.component).label)},
                                 {"positive_states", n.positiveStates}, {"loo_accuracy", n.looAccuracy}});
        nlohmann::json r = evaluationJson(p.report);
        points.push_back({{"t_span_s", p.tSpanSeconds}, {"nodes", nodes}, {"rates", r["rates"]},
                          {"per_offset", r["per_offset"]}, {"confusion_final", r["confusion_final"]}});
    }
    nlohmann::json out = {{"train", cl.positional(0)}, {"valid", cl.positional(1)}, {"t_spans", points},
                          {"target", target}, {"reliability", treeReliabilityJson(reliability)},
                          {"self_calibration", selfCalibrationJson(sweep.back().model)}};
    out["recommended_t_span_s"] = recommended ? nlohmann::json(*recommended) : nlohmann::json(nullptr);
    return out;
}

} // namespace

int evaluateCommand(int argc, char** argv) {
    auto options = std::vector<OptionSpec>{
        {"t-span", "LIST", "comma-separated t_span values in seconds (default 1.8,1.9,2.0)"},
        {"sweep", "FROM:TO:STEP", "evaluate every t_span in the range and recommend the earliest good one"},
        targetOption(),
        {"json", "", "print one JSON document instead of text"}};
    for (const auto& o : trainingOptions())
        if (o.name != "t-span") options.push_back(o);
    options = options + identifyOptions();
    CommandLine cl("evaluate", "TRAIN VALID [options]",
                   "Trains on TRAIN at each t_span and identifies VALID: the paper's Tables 1-5\n"
                   "(node accuracies, the three success rates, improved/deteriorated counts, per\n"
                   "state and offset), the chosen identification rule and, per tree, the Brier score\n"
                   "and reliability of its state probabilities on VALID. With --sweep, recommends the\n"
                   "earliest t_span that reaches --target with the assembly motion alone.",
                   {"TRAIN", "VALID"}, options);
    if (!cl.parse(argc, argv, 2)) {
        std::cout << cl.help();
        return kExitOk;
    }
    if (cl.has("sweep") && cl.has("t-span")) throw UsageError("give either --t-span or --sweep, not both");
    const std::vector<double> tSpans = cl.has("sweep") ? parseSweep(cl.value("sweep"))
                                                       : parseList(cl.value("t-span", "1.8,1.9,2.0"), "t-span");
    const project::ProjectSettingSpec& targetSpec = project::projectSettingSpec("retrain.recommend_target");
    const double target = cl.has("target") ? settingOptionValue(cl, targetSpec.info) : *targetSpec.fallback();
    const TrainingSettings settings = trainingSettingsFrom(cl, false);
    const IdentifySettings identify = identifySettingsFrom(cl);
    TrainingControl control;
    control.threads = threadsFrom(cl);
    control.onProgress = [](const TrainingProgress& p) {
        if (p.candidatesDone == p.candidatesTotal)
            std::fprintf(stderr, "training %s: node %d done\n", std::string(phaseKey(p.phase)).c_str(), p.nodeId);
    };

    const Dataset train = loadDataset(cl.positional(0));
    const Dataset valid = loadDataset(cl.positional(1));
    std::vector<SweepPoint> sweep;
    sweep = sweepTSpan(train, valid, tSpans, settings, identify, control);
    const auto recommended = recommendTSpan(sweep, target);
    const std::vector<TreeReliability> reliability = treeReliability(sweep.back().model, valid, control.threads);

    if (cl.has("json")) {
        std::cout << evaluationDocument(cl, sweep, target, recommended, reliability).dump(2) << "\n";
        return kExitOk;
    }
    printTables(std::cout, sweep);
    std::cout << "\n";
    printSelfCalibration(std::cout, sweep.back().model);
    char title[96];
    std::snprintf(title, sizeof title, "\nstate probabilities on VALID (held out) at t_span %.2f s:", sweep.back().tSpanSeconds);
    printTreeReliability(std::cout, reliability, title);
    if (cl.has("sweep")) {
        std::cout << "\nt_span sweep (assembly only / after an uncertain assembly):\n";
        char line[128];
        for (const auto& p : sweep) {
            std::snprintf(line, sizeof line, "  %.2f s  %s  %s\n", p.tSpanSeconds,
                          percent(p.report.rates.assemblyCorrect, p.report.rates.trials).c_str(),
                          percent(p.report.rates.combinedCorrect, p.report.rates.trials).c_str());
            std::cout << line;
        }
        if (recommended) {
            std::snprintf(line, sizeof line, "recommended t_span: %.2f s (the earliest reaching %.1f %% assembly-only)\n",
                          *recommended, 100 * target);
        } else {
            std::snprintf(line, sizeof line, "no t_span in the range reaches %.1f %% assembly-only\n", 100 * target);
        }
        std::cout << line;
    }
    return kExitOk;
}

} // namespace snapid::cli
