// SPDX-License-Identifier: Apache-2.0
// Simulates the paper's training (131) and validation (85) campaigns on the virtual cell, trains
// at t_span 1.8 / 1.9 / 2.0 s and prints the success rates and node accuracies: the quick check
// that the virtual cell looks like the paper's.
// Usage: paper_identification_report [--part FILE] [C gamma] (FILE: a part description, e.g. a
// variant of resources/parts/four-hook-box.json; default the four-hook box).
#include "cell/BatchSimulation.h"
#include "cell/PartDescription.h"
#include "method/Evaluation.h"
#include <chrono>
#include <iostream>
#include <string>
using namespace snapid; using namespace snapid::cell;
int main(int argc, char** argv) {
    PartDescription part = PartDescription::fourHookBox();
    if (argc > 2 && std::string(argv[1]) == "--part") {
        part = loadPartDescription(argv[2]);
        argc -= 2;
        argv += 2;
    }
    auto t0 = std::chrono::steady_clock::now();
    Dataset train = simulatePlan(paperTrainingPlan(), "train", {}, part);
    Dataset valid = simulatePlan(paperValidationPlan(), "valid", {}, part);
    std::cout << "simulated in " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
    int labelled = 0; for (auto& t : train.trials) labelled += t.state.has_value();
    std::cout << "train labelled " << labelled << "/" << train.trials.size() << "\n";
    TrainingSettings s; if (argc > 1) s.svm.C = atof(argv[1]); if (argc > 2) s.svm.gamma = atof(argv[2]);
    auto sweep = sweepTSpan(train, valid, {1.8, 1.9, 2.0}, s, IdentifySettings{});
    for (auto& p : sweep) {
        auto& r = p.report.rates;
        std::cout << p.tSpanSeconds << ": assembly " << r.assemblyRate() << " probing " << r.probingOnlyRate() << " combined " << r.combinedRate() << " probed " << r.probed << " impr " << r.improved << " det " << r.deteriorated << "\n";
        for (auto& n : p.model.phases[0].tree.nodes) if (!n.isLeaf()) std::cout << "   node " << n.id << " comp " << n.component << " acc " << n.looAccuracy << "\n";
    }
}
