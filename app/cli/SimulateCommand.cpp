// SPDX-License-Identifier: Apache-2.0
// snapid simulate / collect: a data-collection campaign (virtual cell, or a described cell) written
// as a dataset folder, resumable.
#include "Commands.h"
#include "CommandLine.h"
#include "OperatorPrompts.h"

#include "cell/Campaign.h"
#include "cell/CampaignAppend.h"
#include "cell/ExpectedPlanStates.h"
#include "cell/OffsetPlan.h"
#include "cell/VirtualCell.h"
#include "cellconfig/CellConnection.h"
#include "method/AtomicFile.h"
#include "method/Error.h"
#include "method/PlanSizeCheck.h"
#include "method/TrainingSettings.h"

#include <QCoreApplication>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace snapid::cli {

namespace fs = std::filesystem;
using namespace snapid::cell;

namespace {

bool holdsSomething(const fs::path& folder) {
    return fs::exists(folder) && (!fs::is_directory(folder) || !fs::is_empty(folder));
}

const char* const kPlanOptions[] = {"plan", "range-x", "range-theta", "step-x", "step-theta", "count",
                                    "repeats", "no-probing", "seed", "part", "name", "in-order"};

// A grid or random plan the options make too large (or not finite) is bad usage: refused, exit 2,
// before the folder or a device is touched.
std::vector<PoseOffset> usageChecked(const std::function<std::vector<PoseOffset>()>& make) {
    try {
        return make();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
}

CampaignPlan planFrom(const CommandLine& cl, const PartDescription& part, const TrialProcedureSettings& procedure) {
    CampaignSettings s;
    s.procedure = procedure;
    const std::string kind = cl.value("plan", "grid");
    const double rangeX = cl.number("range-x", 2.0);
    const double rangeTheta = cl.number("range-theta", 2.0);
    if (rangeX < 0 || rangeTheta < 0) throw UsageError("options --range-x and --range-theta must not be negative");
    const int count = cl.integer("count", 0);
    if (count < 0) throw UsageError("option --count: must not be negative");
    s.repeats = cl.integer("repeats", 1);
    if (s.repeats < 1) throw UsageError("option --repeats: must be at least 1");
    s.seed = cl.unsignedInteger("seed", 1);
    if (kind == "grid") {
        GridPlanSettings g{rangeX, rangeTheta, cl.number("step-x", 0.5), cl.number("step-theta", 0.5)};
        if (g.stepX_mm <= 0 || g.stepTheta_deg <= 0) throw UsageError("options --step-x and --step-theta must be positive");
        s.patterns = usageChecked([&] { return gridOffsets(g); });
        s.totalTrials = count;
        char d[160];
        std::snprintf(d, sizeof d, "grid dx +-%g mm step %g, dtheta_z +-%g deg step %g", rangeX, g.stepX_mm, rangeTheta,
                      g.stepTheta_deg);
        s.planDescription = d;
    } else if (kind == "random") {
        if (cl.has("step-x") || cl.has("step-theta")) throw UsageError("--step-x and --step-theta apply to --plan grid");
        const int n = count > 0 ? count : 81;
        s.patterns = usageChecked([&] { return randomOffsets(n, rangeX, rangeTheta, s.seed); });
        char d[160];
        std::snprintf(d, sizeof d, "random %d offsets in dx +-%g mm, dtheta_z +-%g deg", n, rangeX, rangeTheta);
        s.planDescription = d;
    } else {
        for (const char* o : {"range-x", "range-theta", "step-x", "step-theta"})
            if (cl.has(o)) throw UsageError(std::string("--") + o + " applies to --plan grid or random, not to a CSV plan");
        s.patterns = loadOffsetCsv(kind);
        s.totalTrials = count;
        s.planDescription = "offsets from " + fs::path(kind).filename().string();
    }
    if (s.totalTrials > 0 && cl.has("repeats")) throw UsageError("--count (total trials) and --repeats exclude each other for this plan");
    const double trials = s.totalTrials > 0 ? double(s.totalTrials) : double(s.patterns.size()) * s.repeats;
    if (trials > double(kMaxPlanOffsets))
        throw UsageError("the plan has " + std::to_string(std::llround(trials)) + " trials, more than " +
                         std::to_string(kMaxPlanOffsets) + " (see --count, --repeats and the grid options)");
    s.shuffle = !cl.has("in-order");
    s.procedure.probing = !cl.has("no-probing");
    s.name = cl.value("name", cl.has("cell") ? "campaign" : "virtual campaign");
    return makeCampaignPlan(s, part);
}

// Before any trial runs: a plan too small to train with the default settings is worth a warning,
// not a refusal (the data may be joined with other campaigns).
void warnIfTooSmallToTrain(const CampaignPlan& plan, const char* name) {
    std::vector<PoseOffset> offsets;
    for (const PlannedTrial& t : plan.trials) offsets.push_back(t.offset);
    const TrainingSettings defaults;
    PlanSize size;
    size.trialsPerState = expectedStateCounts(offsets, 1, plan.procedure.deadZone);
    size.folds = defaults.folds;
    size.components = defaults.fpca.components;
    const PlanSizeVerdict verdict = checkPlanSize(size);
    if (verdict.fullSettings) return;
    if (!verdict.trainable)
        std::fprintf(stderr, "%s: warning: this plan is too small to train a model: %s\n", name, verdict.reason.c_str());
    else
        std::fprintf(stderr, "%s: warning: this plan is too small for the default settings (%d folds, p %d) at every "
                     "tree node: %s\n", name, size.folds, size.components, verdict.reason.c_str());
}

/// --append: the plan the options make, added to the campaign stored in `folder` (campaign.json
/// rewritten atomically; the ids continue after its trials), with the campaign's part unless --part.
CampaignPlan appendedPlan(const CommandLine& cl, const fs::path& folder, const TrialProcedureSettings& procedure) {
    const CampaignPlan stored = loadCampaignToAppend(folder);
    const PartDescription part = cl.has("part") ? loadPartDescription(cl.value("part"))
                                                : partDescriptionFromJson(stored.part, campaignPlanFile(folder).string());
    return appendToCampaign(folder, planFrom(cl, part, procedure));
}

std::vector<OptionSpec> campaignOptions(bool collect) {
    std::vector<OptionSpec> options = {
         {"output", "DIR", "the dataset folder to write (required; refused if it holds anything, unless --resume)"},
         {"plan", "grid|random|FILE", "offset plan: the grid, seeded random offsets, or a CSV file with the header dx_mm,dtheta_z_deg (default grid)"},
         {"range-x", "MM", "grid/random: dx in [-MM, MM] (default 2)"},
         {"range-theta", "DEG", "grid/random: dtheta_z in [-DEG, DEG] (default 2)"},
         {"step-x", "MM", "grid: dx step (default 0.5)"},
         {"step-theta", "DEG", "grid: dtheta_z step (default 0.5)"},
         {"count", "N", "random: number of offsets (default 81); grid/CSV: total trials (default: each once)"},
         {"repeats", "R", "every offset R times (default 1)"},
         {"no-probing", "", "record the assembly phase only (the insertion runs to the end)"},
         {"in-order", "", "run the trials in plan order instead of a seeded shuffle"},
         {"seed", "S", "seed of the random plan, the order, the repeats and every trial (default 1)"},
         {"name", "NAME", "dataset name (default \"virtual campaign\")"},
         {"resume", "", "continue the campaign stored in DIR (its plan; plan options must match it)"},
         {"append", "", "add this plan's trials to the campaign stored in DIR (ids continue after its trials, nothing recorded changes; same procedure and part), then run them"}};
    if (collect) {
        options.insert(options.begin() + 1, {"cell", "FILE", "the cell description (required; virtual for the virtual cell)"});
        options.push_back({"power-on", "", "power the arm on and release its brakes first (an explicit user action)"});
    } else {
        options.insert(options.end() - 3, {"part", "FILE", "part description JSON (default: the four-hook box)"});
    }
    return options;
}

const char* campaignSummary(bool collect) {
    return collect ? "Runs the data-collection campaign of `snapid simulate` on the described cell (a UR3 with\n"
                     "an FT300, real or emulated by `snapid emulate ur3`, or virtual) and writes it as a dataset\n"
                     "folder, trial by trial and atomically, with its plan in DIR/campaign.json. The procedure\n"
                     "and the safety limits are the cell description's. A safety stop, a protective stop or a\n"
                     "lost device pauses the campaign with what was collected kept: fix the cause and continue\n"
                     "with --resume. On a real cell the operator places each part and confirms the outcome.\n"
                     "Progress goes to stderr."
                   : "Runs a data-collection campaign on the virtual cell (fast mode) and writes it as a dataset\n"
                     "folder, trial by trial and atomically, with its plan in DIR/campaign.json. An interrupted\n"
                     "campaign (crash, kill, power loss) continues with --resume: no trial lost or duplicated,\n"
                     "and the data is the same as an uninterrupted run's. Progress and ETA go to stderr.\n"
                     "--count: for the random plan the number of offsets (default 81); for a grid or CSV plan the\n"
                     "total number of trials (every offset once, the rest seeded repeats; the paper: 131).";
}

/// The plan this run works on: appended to the stored campaign (--append), the stored one
/// (--resume; plan options must match it), or a new one in an empty folder.
CampaignPlan campaignPlanToRun(const CommandLine& cl, const fs::path& folder, const CellDescription& description) {
    const bool resume = cl.has("resume");
    if (cl.has("append")) {
        if (resume) throw UsageError("--append and --resume exclude each other (--append runs the campaign's remaining trials too)");
        return appendedPlan(cl, folder, description.procedure);
    }
    if (resume && fs::exists(campaignPlanFile(folder))) {
        CampaignPlan plan = loadCampaignPlan(folder);
        bool planOptions = false;
        for (const char* o : kPlanOptions) planOptions |= cl.has(o);
        if (planOptions) {
            const PartDescription part = cl.has("part") ? loadPartDescription(cl.value("part"))
                                                        : partDescriptionFromJson(plan.part, campaignPlanFile(folder).string());
            if (campaignPlanJson(planFrom(cl, part, plan.procedure)) != campaignPlanJson(plan))
                throw UsageError("the plan options differ from the campaign stored in " + campaignPlanFile(folder).string() +
                                 " (resume with the same options, or none)");
        }
        return plan;
    }
    // A start killed before its first commit leaves only a temporary: not the user's data.
    if (fs::is_directory(folder)) removeStaleTemporaries(folder);
    if (holdsSomething(folder))
        throw snapid::DataError(folder.string() + (resume ? ": holds no campaign.json to resume"
                                                          : ": already exists and is not empty (use --resume to continue a campaign, or choose another folder)"));
    const PartDescription part = cl.has("part") ? loadPartDescription(cl.value("part")) : description.part;
    return planFrom(cl, part, description.procedure);
}

/// Progress on stderr: one line rewritten on a terminal, else at most a line a second.
std::function<void(const CampaignProgress&)> progressPrinter(const char* name, bool tty) {
    return [name, tty, lastPrinted = -1.0](const CampaignProgress& p) mutable {
        const bool finished = p.done == p.total;
        if (!tty && !finished && p.done != p.resumed && p.elapsed_s - lastPrinted < 1.0) return;
        lastPrinted = p.elapsed_s;
        char line[200];
        if (p.eta_s)
            std::snprintf(line, sizeof line, "%s: %d/%d trials (%d%%), %.1f s elapsed, ETA %.1f s", name, p.done, p.total,
                          p.total ? 100 * p.done / p.total : 100, p.elapsed_s, *p.eta_s);
        else
            std::snprintf(line, sizeof line, "%s: %d/%d trials%s", name, p.done, p.total,
                          p.resumed ? " (resuming)" : "");
        std::fprintf(stderr, tty ? "\r%s\033[K%s" : "%s%s\n", line, tty && finished ? "\n" : "");
    };
}

} // namespace

// simulate (the virtual cell, fast) and collect (a described cell: real, emulated or virtual) share
// one campaign command: same plan options, same dataset, same resume.
int campaignCommand(int argc, char** argv, bool collect) {
    const char* name = collect ? "collect" : "simulate";
    CommandLine cl(name, collect ? "--cell FILE -o DIR [options]" : "-o DIR [options]", campaignSummary(collect), {},
                   campaignOptions(collect));
    if (!cl.parse(argc, argv, 2)) {
        std::cout << cl.help();
        return kExitOk;
    }
    if (!cl.has("output")) throw UsageError("-o DIR is required");
    if (collect && !cl.has("cell")) throw UsageError("--cell FILE is required (or --cell virtual)");
    std::optional<QCoreApplication> app;
    int qtArgc = 1;
    if (collect) {
        app.emplace(qtArgc, argv);
        keepCNumericLocale();
    }
    const CellDescription description = collect ? cellDescriptionFromArgument(cl.value("cell")) : virtualCellDescription();
    const fs::path folder = cl.value("output");
    const CampaignPlan plan = campaignPlanToRun(cl, folder, description);

    warnIfTooSmallToTrain(plan, name);
    std::optional<VirtualCell> virtualCell;
    std::unique_ptr<CellConnection> connection;
    if (collect) {
        CellConnectOptions connect;
        connect.powerOn = cl.has("power-on");
        useTerminalPartSupply(connect, "collect");
        connection = connectCell(description, connect);
    } else {
        virtualCell.emplace(partDescriptionFromJson(plan.part, campaignPlanFile(folder).string() + ": part"));
    }
    const CellDevices devices = collect ? connection->devices() : virtualCell->devices();
    const bool tty = isatty(STDERR_FILENO) != 0;
    CampaignControl control;
    control.onProgress = progressPrinter(name, tty);
    const CampaignResult r = runCampaign(devices, folder, plan, control);
    if (tty && r.resumed + r.written < r.total) std::fputc('\n', stderr);
    std::printf("wrote %d trials to %s in %.2f s (%d already there, %d in the plan; %s, %s)\n", r.written,
                folder.string().c_str(), r.seconds, r.resumed, r.total, plan.planDescription.c_str(),
                plan.procedure.probing ? "with probing" : "assembly only");
    return kExitOk;
}

int simulateCommand(int argc, char** argv) { return campaignCommand(argc, argv, false); }

int collectCommand(int argc, char** argv) { return campaignCommand(argc, argv, true); }

} // namespace snapid::cli
