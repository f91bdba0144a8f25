// SPDX-License-Identifier: Apache-2.0
// snapid identify: the decision for every trial of a dataset, with the paper's rates when labelled.
#include "Commands.h"
#include "Options.h"
#include "TextReport.h"

#include "method/Dataset.h"
#include "method/Evaluation.h"
#include "method/ModelFormat.h"
#include "method/ReportJson.h"
#include "method/State.h"

#include <cstdio>
#include <iostream>

namespace snapid::cli {

int identifyCommand(int argc, char** argv) {
    CommandLine cl("identify", "MODEL DATASET [options]",
                   "Identifies every trial: walks the assembly tree and, where the trial has probing\n"
                   "phases, both probing trees; the probing result decides only when the assembly is\n"
                   "uncertain, under the rule the model chose at training (or the paper's, changed by\n"
                   "the options below). Column 'p' is the decided state's (calibrated) probability,\n"
                   "'chosen' the probing choice either way ('fused': both probes and the assembly\n"
                   "combined), for the probing-only rate. Labelled datasets also get the paper's\n"
                   "three success rates and a confusion matrix.",
                   {"MODEL", "DATASET"},
                   std::vector<OptionSpec>{{"json", "", "print one JSON document instead of text"},
                                           {"threads", "N", "worker threads (default: all cores)"}} +
                       identifyOptions());
    if (!cl.parse(argc, argv, 2)) {
        std::cout << cl.help();
        return kExitOk;
    }
    const IdentifySettings settings = identifySettingsFrom(cl);
    const Model model = loadModel(cl.positional(0));
    const Dataset dataset = loadDataset(cl.positional(1));
    const EvaluationReport report = evaluateModel(model, dataset, settings, threadsFrom(cl));

    if (cl.has("json")) {
        nlohmann::json out = evaluationJson(report);
        out["model"] = cl.positional(0);
        out["dataset"] = cl.positional(1);
        out["policy"] = report.trials.empty() ? std::string(probePolicyKey(settings.policy))
                                              : std::string(probePolicyKey(report.trials.front().decision.policy));
        std::cout << out.dump(2) << "\n";
        return kExitOk;
    }
    char line[200];
    if (!report.trials.empty()) {
        const PhasePath& a = report.trials.front().decision.assembly;
        std::cout << "rule: " << identifySettingsText(effectiveSettings(a, settings))
                  << (settings.useModelChoice && a.modelChoice ? " (chosen at training)\n" : "\n");
    }
    std::snprintf(line, sizeof line, "%-16s %-6s %-5s %-9s %-7s %-10s %-6s %s\n", "trial", "state", "p", "assembly",
                  "probed", "chosen", "true", "identified");
    std::cout << line;
    for (const auto& t : report.trials) {
        const Decision& d = t.decision;
        const std::string chosen = d.chosenProbe ? std::string(phaseKey(*d.chosenProbe))
                                                 : (d.policy == ProbePolicy::Fused && d.probingState ? "fused" : "-");
        std::snprintf(line, sizeof line, "%-16s %-6d %-5.2f %-9d %-7s %-10s %-6s %s\n", t.id.c_str(), d.state,
                      d.probability, d.assemblyState, d.probed ? "yes" : (d.uncertain ? "n/a" : "no"), chosen.c_str(),
                      t.trueState ? std::to_string(*t.trueState).c_str() : "-", stateLabel(d.state).c_str());
        std::cout << line;
    }
    if (report.rates.trials > 0) {
        std::cout << "\n";
        printRates(std::cout, report.rates);
        std::cout << "\n";
        printConfusion(std::cout, report.combinedConfusion, "confusion matrix, final decision");
    }
    return kExitOk;
}

} // namespace snapid::cli
