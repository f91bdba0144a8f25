// SPDX-License-Identifier: Apache-2.0
// snapid train: Algorithm 1 on a dataset folder, the model written atomically.
#include "CalibrationReport.h"
#include "Commands.h"
#include "Options.h"
#include "SearchReport.h"
#include "TextReport.h"

#include "method/Dataset.h"
#include "method/ModelFormat.h"
#include "method/ReportJson.h"
#include "method/Trainer.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <mutex>

namespace snapid::cli {

int trainCommand(int argc, char** argv) {
    CommandLine cl("train", "DATASET -o MODEL [options]",
                   "Trains one decision tree per phase (assembly; probe_px and probe_nx where the\n"
                   "data has them) with Algorithm 1 of the paper and writes the model JSON.\n"
                   "Progress goes to stderr; the trees and the time taken to stdout.",
                   {"DATASET"},
                   std::vector<OptionSpec>{{"output", "MODEL", "the model file to write (required)"},
                                           {"json", "", "print one JSON document instead of text"}} +
                       trainingOptions());
    if (!cl.parse(argc, argv, 2)) {
        std::cout << cl.help();
        return kExitOk;
    }
    if (!cl.has("output")) throw UsageError("-o MODEL is required");
    const TrainingSettings settings = trainingSettingsFrom(cl);
    TrainingControl control;
    control.threads = threadsFrom(cl);
    const bool json = cl.has("json");
    control.onProgress = [](const TrainingProgress& p) {
        if (p.candidatesDone == p.candidatesTotal)
            std::fprintf(stderr, "training %s: node %d done (%d candidate splits)\n",
                         std::string(phaseKey(p.phase)).c_str(), p.nodeId, p.candidatesTotal);
    };

    const auto started = std::chrono::steady_clock::now();
    const Dataset dataset = loadDataset(cl.positional(0));
    Model model = trainModel(dataset, settings, control);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    saveModel(model, cl.value("output"));

    if (json) {
        nlohmann::json out = {{"model", cl.value("output")},
                              {"dataset", dataset.name},
                              {"trials", model.metadata.trialCount},
                              {"seconds", seconds},
                              {"training_seconds", model.metadata.trainingSeconds},
                              {"phases", treeSummaryJson(model)},
                              {"search", searchSummaryJson(model)},
                              {"self_calibration", selfCalibrationJson(model)}};
        std::cout << out.dump(2) << "\n";
    } else {
        for (const auto& pm : model.phases) printTree(std::cout, pm);
        printSearch(std::cout, model);
        printSelfCalibration(std::cout, model);
        char line[160];
        std::snprintf(line, sizeof line, "trained on %d trials in %.2f s (training %.2f s); wrote %s\n",
                      model.metadata.trialCount, seconds, model.metadata.trainingSeconds,
                      cl.value("output").c_str());
        std::cout << line;
    }
    return kExitOk;
}

} // namespace snapid::cli
