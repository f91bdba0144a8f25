// SPDX-License-Identifier: Apache-2.0
// snapid demo: the paper's experiment end to end on the virtual cell, with the paper's figures
// beside SnapID's (the README's main job).
#include "CommandLine.h"
#include "Commands.h"
#include "PaperFigures.h"
#include "TextReport.h"

#include "cell/BatchSimulation.h"
#include "cell/PaperCampaigns.h"
#include "cell/RecoveryRunner.h"
#include "cell/VirtualCell.h"

#include "method/Channel.h"
#include "method/Dataset.h"
#include "method/Evaluation.h"
#include "method/ModelFormat.h"
#include "method/State.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

namespace snapid::cli {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

void printStateCounts(std::ostream& out, const Dataset& d) {
    std::map<int, int> counts;
    for (const auto& t : d.trials)
        if (t.state) ++counts[*t.state];
    out << "  trials per state:";
    for (const auto& [s, n] : counts) out << " (" << s << ") " << n;
    out << "\n";
}

// Column of the paper's tables for a t_span (they report 1.8, 1.9 and 2.0 s).
size_t paperColumn(double tSpan) {
    for (size_t c = 0; c < paper::kTSpans.size(); ++c)
        if (std::abs(paper::kTSpans[c] - tSpan) < 1e-9) return c;
    return paper::kTSpans.size() - 1;
}

void printComparison(std::ostream& out, const std::vector<SweepPoint>& sweep) {
    char line[256];
    out << "\nTable 1: eq. (1) accuracy of the assembly tree's nodes [%], SnapID (paper)\n  node";
    for (const auto& p : sweep) {
        std::snprintf(line, sizeof line, "   t_span %.1f s          ", p.tSpanSeconds);
        out << line;
    }
    out << "\n";
    for (int k = 0; k < 8; ++k) {
        std::snprintf(line, sizeof line, "  %-4d", k + 1);
        out << line;
        for (size_t c = 0; c < sweep.size(); ++c) {
            const auto internal = sweep[c].model.phase(Phase::Assembly)->tree.internalNodes();
            std::string ours = "    -   ";
            if (k < static_cast<int>(internal.size())) {
                const TreeNode& n = *internal[static_cast<size_t>(k)];
                char b[48];
                std::snprintf(b, sizeof b, "%5.1f %-2s", 100 * n.looAccuracy,
                              std::string(channelInfo(n.component).label).c_str());
                ours = b;
            }
            std::snprintf(line, sizeof line, "   %s (%4.1f)          ", ours.c_str(), paper::kNodeAccuracy[k][paperColumn(sweep[c].tSpanSeconds)]);
            out << line;
        }
        out << "\n";
    }
    out << "\nTable 2: assembly motion only\n  t_span   SnapID            paper\n";
    for (size_t c = 0; c < sweep.size(); ++c) {
        const auto& r = sweep[c].report.rates;
        std::snprintf(line, sizeof line, "  %.1f s    %2d/%-2d  %-8s   %.1f %%\n", sweep[c].tSpanSeconds, r.assemblyCorrect, r.trials,
                      percent(r.assemblyCorrect, r.trials).c_str(), paper::kAssemblyRate[paperColumn(sweep[c].tSpanSeconds)]);
        out << line;
    }
    const auto& last = sweep.back().report;
    std::snprintf(line, sizeof line, "\nTable 3: additional probing only\n  SnapID %d/%d  %s    paper %.1f %%\n",
                  last.rates.probingOnlyCorrect, last.rates.probingTrials,
                  percent(last.rates.probingOnlyCorrect, last.rates.probingTrials).c_str(), paper::kProbingOnlyRate);
    out << line;
    out << "\nTable 4: probing after an uncertain assembly motion\n"
           "  t_span   probed  improved  deteriorated  SnapID            paper (impr./det., rate)\n";
    for (size_t c = 0; c < sweep.size(); ++c) {
        const auto& r = sweep[c].report.rates;
        std::snprintf(line, sizeof line, "  %.1f s    %4d    %4d      %4d          %2d/%-2d  %-8s   %d / %d, %.1f %%\n",
                      sweep[c].tSpanSeconds, r.probed, r.improved, r.deteriorated, r.combinedCorrect, r.trials,
                      percent(r.combinedCorrect, r.trials).c_str(), paper::kImproved[paperColumn(sweep[c].tSpanSeconds)],
                      paper::kDeteriorated[paperColumn(sweep[c].tSpanSeconds)],
                      paper::kCombinedRate[paperColumn(sweep[c].tSpanSeconds)]);
        out << line;
    }
    std::snprintf(line, sizeof line,
                  "\nTable 5: per state and offset at t_span %.1f s [%%], SnapID (paper)\n"
                  "  state   dx mm  dth deg   assembly       probing        after uncertain\n",
                  sweep.back().tSpanSeconds);
    out << line;
    for (const auto& f : paper::kPerOffset) {
        const OffsetRow* row = nullptr;
        for (const auto& r : last.perOffset)
            if (r.offset && std::abs(r.offset->dx_mm - f.dx_mm) < 1e-9 && std::abs(r.offset->dtheta_z_deg - f.dtheta_deg) < 1e-9 &&
                r.state == f.state)
                row = &r;
        auto rate = [](int num, int den) { return den ? 100.0 * num / den : std::nan(""); };
        if (!row) {
            std::snprintf(line, sizeof line, "  (%d)   %5.2f  %5.2f     (labelled otherwise on the virtual cell)\n", f.state,
                          f.dx_mm, f.dtheta_deg);
        } else {
            std::snprintf(line, sizeof line, "  (%d)   %5.2f  %5.2f     %5.1f (%3.0f)    %5.1f (%3.0f)    %5.1f (%3.0f)\n", f.state,
                          f.dx_mm, f.dtheta_deg, rate(row->assemblyCorrect, row->trials), f.assembly,
                          rate(row->probingOnlyCorrect, row->probingTrials), f.probing,
                          rate(row->combinedCorrect, row->trials), f.combined);
        }
        out << line;
    }
    out << "\n";
    printConfusion(out, last.combinedConfusion, "confusion matrix at the last t_span, final decision");
}

// The paper's section 4.6: three cases, each recovered three times, at the paper's offsets
// ((0.5, 0.5), (1.5, -1.5), (-1.5, -1.5)) first. A case is what the first decision of a run was;
// when the paper's offset does not give it on the virtual cell, the next candidates are tried
// (seeds 1..4 each) until three runs of the case are found or the candidates run out.
struct RecoveryCase {
    const char* name;
    std::vector<cell::PoseOffset> candidates;
    bool (*matches)(const Decision&);
};

void runRecoveryCases(std::ostream& out, const Model& model, int runsPerCase) {
    const RecoveryCase cases[] = {
        {"success, insertion continued",
         {{0.5, 0, 0, 0, 0.5}, {0, 0, 0, 0, 0}, {0.25, 0, 0, 0, -0.25}},
         [](const Decision& d) { return d.state == kSuccessState; }},
        {"error identified without probing",
         {{1.5, 0, 0, 0, -1.5}, {2, 0, 0, 0, 0}, {-2, 0, 0, 0, 0}, {0, 0, 0, 0, 2}, {0, 0, 0, 0, -2}, {1.5, 0, 0, 0, 1.5}},
         [](const Decision& d) { return d.state != kSuccessState && !d.probed; }},
        {"error identified after probing",
         {{-1.5, 0, 0, 0, -1.5}, {1.5, 0, 0, 0, -1.5}, {-1.5, 0, 0, 0, 1.5}, {1.0, 0, 0, 0, -0.75}, {1.5, 0, 0, 0, 1.5},
          {2, 0, 0, 0, 0}, {0, 0, 0, 0, 2}},
         [](const Decision& d) { return d.state != kSuccessState && d.probed; }},
    };
    cell::RecoveryRunSettings settings;
    char line[256];
    out << "\n4. recovery on the virtual cell (the paper's section 4.6; paper: 3/3 recovered in each case)\n";
    for (const auto& c : cases) {
        int found = 0, seated = 0, tried = 0;
        std::string detail;
        for (const auto& offset : c.candidates) {
            for (uint64_t seed = 1; seed <= 4 && found < runsPerCase; ++seed) {
                cell::VirtualCell vc;
                const cell::RecoveryRun run = cell::runRecovery(vc.devices(), model, offset, seed, settings);
                ++tried;
                if (run.decisions.empty() || !c.matches(run.decisions.front())) continue;
                ++found;
                seated += run.seated;
                std::snprintf(line, sizeof line, "     offset (%+.2f mm, %+.2f deg), seed %llu: identified %s%s, %d insertion(s), %s\n",
                              offset.dx_mm, offset.dtheta_z_deg, static_cast<unsigned long long>(seed),
                              stateLabel(run.decisions.front().state).c_str(),
                              run.decisions.front().probed ? " after probing" : "", run.attempts,
                              run.seated ? "seated" : "NOT seated");
                detail += line;
            }
            if (found >= runsPerCase) break;
        }
        std::snprintf(line, sizeof line, "  %-34s %d/%d recovered (%d runs tried)\n", c.name, seated, found, tried);
        out << line << detail;
    }
}

} // namespace

int demoCommand(int argc, char** argv) {
    CommandLine cl("demo", "[options]",
                   "The paper's experiment on the built-in virtual cell: simulates a training campaign\n"
                   "like the paper's (the 9 x 9 grid of +-2 mm / +-2 deg in 0.5 steps plus 50 repeats,\n"
                   "131 trials, with both probing phases) and a validation campaign like the paper's\n"
                   "(45 successes at nine small offsets, 5 trials per error state), trains at t_span\n"
                   "1.8, 1.9 and 2.0 s, prints the paper's Tables 1-5 beside SnapID's figures, and runs\n"
                   "the paper's three recovery cases (section 4.6) three times each with the 2.0 s model.",
                   {},
                   {{"quick", "", "a small variant (81 + 17 trials, t_span 2.0 s only) for smoke tests"},
                    {"output", "DIR", "also write the two datasets and the three models into DIR"},
                    {"seed", "S", "seed of the campaigns (default 1)"},
                    {"threads", "N", "worker threads (default: all cores)"}});
    if (!cl.parse(argc, argv, 2)) {
        std::cout << cl.help();
        return kExitOk;
    }
    const bool quick = cl.has("quick");
    const std::uint64_t seed = cl.unsignedInteger("seed", 1);
    const int threads = cl.integer("threads", 0);
    if (threads < 0) throw UsageError("option --threads: must not be negative");
    const auto started = Clock::now();
    std::ostream& out = std::cout;
    char line[256];

    out << "SnapID demo on the virtual cell (four-hook ABS box, UR3 + FT300 model)\n\n";
    auto t0 = Clock::now();
    const auto trainPlan = cell::paperTrainingPlan(quick ? 0 : 50, seed);
    const Dataset train = cell::simulatePlan(trainPlan, "virtual cell: training grid", {}, cell::PartDescription::fourHookBox(), threads);
    std::snprintf(line, sizeof line, "1. training campaign: %zu trials simulated in %.2f s\n", train.trials.size(), secondsSince(t0));
    out << line;
    printStateCounts(out, train);
    t0 = Clock::now();
    const auto validPlan = cell::paperValidationPlan(quick ? 1 : 5, seed + 1);
    const Dataset valid = cell::simulatePlan(validPlan, "virtual cell: validation", {}, cell::PartDescription::fourHookBox(), threads);
    std::snprintf(line, sizeof line, "2. validation campaign: %zu trials simulated in %.2f s\n", valid.trials.size(), secondsSince(t0));
    out << line;
    printStateCounts(out, valid);

    t0 = Clock::now();
    const std::vector<double> tSpans = quick ? std::vector<double>{2.0} : std::vector<double>{1.8, 1.9, 2.0};
    TrainingControl control;
    control.threads = threads;
    const std::vector<SweepPoint> sweep = sweepTSpan(train, valid, tSpans, TrainingSettings{}, IdentifySettings{}, control);
    std::snprintf(line, sizeof line, "3. trained and evaluated at %zu t_span value(s) in %.2f s\n", tSpans.size(), secondsSince(t0));
    out << line;
    printComparison(out, sweep);

    runRecoveryCases(out, sweep.back().model, quick ? 1 : 3);

    if (auto dir = cl.optionalValue("output")) {
        std::filesystem::create_directories(*dir);
        saveDataset(train, std::filesystem::path(*dir) / "train");
        saveDataset(valid, std::filesystem::path(*dir) / "valid");
        for (const auto& p : sweep) {
            std::snprintf(line, sizeof line, "model-tspan-%.1f.json", p.tSpanSeconds);
            saveModel(p.model, std::filesystem::path(*dir) / line);
        }
        out << "\nwrote the datasets and models to " << *dir << "\n";
    }
    std::snprintf(line, sizeof line, "\ndemo finished in %.1f s\n", secondsSince(started));
    out << line;
    return kExitOk;
}

} // namespace snapid::cli
