// SPDX-License-Identifier: Apache-2.0
// snapid run: one assembly on a cell with online identification and recovery, step by step.
#include "Commands.h"
#include "CommandLine.h"
#include "OperatorPrompts.h"
#include "Options.h"

#include "cell/RecoveryRunner.h"
#include "cell/VirtualCell.h"
#include "cellconfig/CellConnection.h"
#include "method/ModelFormat.h"

#include <QCoreApplication>

#include <cstdio>
#include <string>
#include <iostream>

namespace snapid::cli {

using namespace snapid::cell;

namespace {

PoseOffset parseOffset(const std::string& text) {
    const auto comma = text.find(',');
    if (comma == std::string::npos) throw UsageError("option --offset: expected DX,DTHETA (mm,deg), got '" + text + "'");
    PoseOffset o;
    o.dx_mm = parseNumber(text.substr(0, comma), "offset");
    o.dtheta_z_deg = parseNumber(text.substr(comma + 1), "offset");
    return o;
}

void printStep(const RecoveryStep& s) {
    std::printf("[%d] %-8s %6.2f s  %s\n", s.attempt, std::string(recoveryStepKey(s.kind)).c_str(), s.time_s,
                s.description.c_str());
    std::fflush(stdout);
}

} // namespace

int runCommand(int argc, char** argv) {
    CommandLine cl("run", "--model MODEL --offset DX,DTHETA [options]",
                   "One assembly at the start-pose offset DX (mm), DTHETA (deg about z) on a cell (virtual by\n"
                   "default, or a real or emulated one from its description) with online\n"
                   "identification and recovery: the insertion stops at the model's t_span, the assembly tree\n"
                   "identifies, both probing phases run when it is uncertain, and the recovery plan is executed\n"
                   "(state 1: continue; an error: back off, shift 1 mm / 1 deg against it, insert again), up to\n"
                   "--retries times. Prints each step, then the outcome. Exit status 0 whether or not the part\n"
                   "seated (see the outcome); 1 for bad data, and for a safety stop (a sensor or robot fault,\n"
                   "an abort: the last line names the cause and the device).",
                   {},
                   std::vector<OptionSpec>{
                       {"model", "MODEL", "the model file (required)"},
                       {"offset", "DX,DTHETA", "start-pose offset, mm and deg (required), e.g. --offset 1.5,-0.5"},
                       {"cell", "FILE", "the cell description to run on, or virtual (default)"},
                       {"power-on", "", "power the arm on and release its brakes first (an explicit user action)"},
                       {"retries", "N", "recovery attempts after the first insertion (default 3)"},
                       {"seed", "S", "seed of the virtual part (variation, sensor noise) (default 1)"},
                       {"no-probing", "", "decide from the assembly alone, never probe"},
                       {"json", "", "print one JSON document instead of the steps"}} +
                       identifyOptions());
    if (!cl.parse(argc, argv, 2)) {
        std::cout << cl.help();
        return kExitOk;
    }
    if (!cl.has("model")) throw UsageError("--model MODEL is required");
    if (!cl.has("offset")) throw UsageError("--offset DX,DTHETA is required");
    const std::string cellKind = cl.value("cell", "virtual");
    const PoseOffset offset = parseOffset(cl.value("offset"));
    RecoveryRunSettings settings;
    settings.identify = identifySettingsFrom(cl);
    settings.recovery.maxRetries = cl.integer("retries", settings.recovery.maxRetries);
    if (settings.recovery.maxRetries < 0) throw UsageError("option --retries: must not be negative");
    settings.probeWhenUncertain = !cl.has("no-probing");
    const std::uint64_t seed = cl.unsignedInteger("seed", 1);
    const bool json = cl.has("json");

    const snapid::Model model = snapid::loadModel(cl.value("model"));
    int qtArgc = 1;
    QCoreApplication app(qtArgc, argv);
    keepCNumericLocale();
    CellConnectOptions connect;
    connect.powerOn = cl.has("power-on");
    useTerminalPartSupply(connect, "run");
    const auto connection = connectCell(cellDescriptionFromArgument(cellKind), connect);
    const RecoveryRun run = runRecovery(connection->devices(), model, offset, seed, settings,
                                        json ? std::function<void(const RecoveryStep&)>{} : printStep);
    if (json) {
        nlohmann::json out = recoveryRunJson(run);
        out["model"] = cl.value("model");
        out["cell"] = cellKind;
        std::cout << out.dump(2) << "\n";
    } else {
        std::printf("outcome: %s after %d insertion%s (final offset dx %+.2f mm, dθz %+.2f°)\n",
                    run.seated ? "seated" : "NOT seated", run.attempts, run.attempts == 1 ? "" : "s",
                    run.finalOffset.dx_mm, run.finalOffset.dtheta_z_deg);
    }
    return kExitOk;
}

} // namespace snapid::cli
