// SPDX-License-Identifier: Apache-2.0
// snapid inspect: what a model file holds, or its trees as Graphviz DOT.
#include "CalibrationReport.h"
#include "CommandLine.h"
#include "Commands.h"
#include "SearchReport.h"
#include "TextReport.h"

#include "method/ModelFormat.h"
#include "method/TreeDot.h"

#include <cstdio>
#include <iostream>

namespace snapid::cli {

int inspectCommand(int argc, char** argv) {
    CommandLine cl("inspect", "MODEL [--dot]",
                   "Summarises a model: version, training data, settings and each phase's tree.\n"
                   "With --dot, writes the trees as one Graphviz digraph to stdout instead.",
                   {"MODEL"}, {{"dot", "", "write Graphviz DOT to stdout (e.g. | dot -Tsvg > tree.svg)"}});
    if (!cl.parse(argc, argv, 2)) {
        std::cout << cl.help();
        return kExitOk;
    }
    const Model model = loadModel(cl.positional(0));
    if (cl.has("dot")) {
        std::cout << modelToDot(model);
        return kExitOk;
    }
    const auto& m = model.metadata;
    const auto& s = model.settings;
    char line[256];
    std::string probeTSpan = "-";
    if (s.probeTSpanSeconds) {
        std::snprintf(line, sizeof line, "%.2f s", *s.probeTSpanSeconds);
        probeTSpan = line;
    }
    std::cout << "model " << cl.positional(0) << " (schema " << model.schemaVersion << ")\n"
              << "  trained by SnapID " << m.snapidVersion << " on " << m.createdUtc << " in ";
    std::snprintf(line, sizeof line, "%.2f s\n", m.trainingSeconds);
    std::cout << line << "  dataset '" << m.datasetName << "', " << m.trialCount << " labelled trials, sha256 "
              << m.datasetDigest << "\n";
    std::snprintf(line, sizeof line,
                  "  settings: t_span %.2f s, probe t_span %s, rate %.0f Hz, p %d, fPCA %s (basis %d, lambda %g), "
                  "scope %s, selection %s (%d folds), C %g, gamma %g%s, seed %llu\n",
                  s.tSpanSeconds, probeTSpan.c_str(),
                  s.rateHz, s.fpca.components, std::string(fpcaMethodKey(s.fpca.method)).c_str(), s.fpca.basisSize,
                  s.fpca.roughnessPenalty, std::string(fpcaScopeKey(s.scope)).c_str(),
                  std::string(selectionKey(s.selection)).c_str(), s.folds, s.svm.C, s.svm.gamma,
                  s.svm.gridSearch ? " (grid search)" : "", static_cast<unsigned long long>(s.seed));
    std::cout << line;
    if (!m.note.empty()) std::cout << "  note: " << m.note << "\n";
    printSelfCalibration(std::cout, model);
    for (const auto& pm : model.phases) {
        std::cout << "\n";
        printTree(std::cout, pm);
    }
    if (s.search) std::cout << "\n";
    printSearch(std::cout, model);
    return kExitOk;
}

} // namespace snapid::cli
