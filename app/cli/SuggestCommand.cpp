// SPDX-License-Identifier: Apache-2.0
// snapid suggest: after a first campaign and model, the offsets worth collecting next, as a plan
// (a CSV that `snapid simulate --plan FILE`, `snapid collect` and the Studio's wizard read).
#include "CommandLine.h"
#include "Commands.h"
#include "Options.h"

#include "method/AtomicFile.h"
#include "method/Dataset.h"
#include "method/ModelFormat.h"
#include "method/OffsetSuggestion.h"

#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace snapid::cli {

int suggestCommand(int argc, char** argv) {
    CommandLine cl("suggest", "MODEL DATASET [options]",
                   "Proposes start offsets where MODEL is least sure about DATASET: trials decided with\n"
                   "small margins, wrongly, or with the assembly and probing trees disagreeing, and\n"
                   "stretches of the success boundary with few trials. Candidates lie on a grid half\n"
                   "the paper's step; proposals keep apart. With --output, writes them as an offset CSV\n"
                   "plan (dx_mm,dtheta_z_deg) for 'snapid simulate --plan FILE' or 'snapid collect'.",
                   {"MODEL", "DATASET"},
                   std::vector<OptionSpec>{
                       {"count", "N", "offsets to propose (default 12)"},
                       {"range-x", "MM", "candidates within +-MM of dx (default 2)"},
                       {"range-theta", "DEG", "candidates within +-DEG of dtheta_z (default 2)"},
                       {"output", "FILE", "write the proposals as an offset CSV plan"}} +
                       identifyOptions());
    if (!cl.parse(argc, argv, 2)) {
        std::cout << cl.help();
        return kExitOk;
    }
    OffsetSuggestionSettings settings;
    settings.count = cl.integer("count", settings.count);
    settings.rangeX_mm = cl.number("range-x", settings.rangeX_mm);
    settings.rangeTheta_deg = cl.number("range-theta", settings.rangeTheta_deg);
    settings.identify = identifySettingsFrom(cl);
    if (settings.count < 1) throw UsageError("--count must be at least 1");
    if (settings.rangeX_mm < 0 || settings.rangeTheta_deg < 0) throw UsageError("--range-x and --range-theta must not be negative");
    try {
        checkSuggestionSettings(settings); // before the model and dataset load
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    const Model model = loadModel(cl.positional(0));
    const Dataset dataset = loadDataset(cl.positional(1));

    const std::vector<SuggestedOffset> suggestions = suggestOffsets(model, dataset, settings);
    char line[96];
    std::cout << "   dx_mm  dtheta_z_deg  score  why\n";
    for (const SuggestedOffset& s : suggestions) {
        std::snprintf(line, sizeof line, "%8.2f  %12.2f  %5.2f  ", s.offset.dx_mm, s.offset.dtheta_z_deg, s.score);
        std::cout << line << s.reason << "\n";
    }
    if (suggestions.empty()) std::cout << "(the model is sure of every trial and the boundary is covered)\n";
    if (const auto output = cl.optionalValue("output")) {
        std::ostringstream csv;
        csv << "# snapid suggest " << cl.positional(0) << " " << cl.positional(1) << "\ndx_mm,dtheta_z_deg\n";
        for (const SuggestedOffset& s : suggestions) {
            std::snprintf(line, sizeof line, "%.3f,%.3f\n", s.offset.dx_mm, s.offset.dtheta_z_deg);
            csv << line;
        }
        writeFileAtomically(*output, csv.str());
        std::cout << suggestions.size() << " offsets written to " << *output << "\n";
    }
    return kExitOk;
}

} // namespace snapid::cli
