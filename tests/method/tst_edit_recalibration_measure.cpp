// SPDX-License-Identifier: Apache-2.0
// Not a test: the measurement behind method.md section 15, "Edits recalibrated" (run by hand,
// commands there). Each tree's root of a trained model forced to its 2nd and 3rd ranked
// candidate (the tree editor's "Use this split", the subtree grown again below), then the edited
// model validated stale and recalibrated with each RuleAfterEdit; one line per edit.
#include "method/Dataset.h"
#include "method/EditRecalibration.h"
#include "method/Evaluation.h"
#include "method/ModelFormat.h"
#include "method/Trainer.h"

#include <cstdio>
#include <exception>

using namespace snapid;

namespace {

struct Outcome {
    int right = 0;       // final decisions right on the validation set
    int outOfFold = 0;   // the rule's own out-of-fold figure
    std::string rule;
};

Outcome validate(const Model& m, const Dataset& valid) {
    const EvaluationReport r = evaluateModel(m, valid, IdentifySettings{}, 2);
    const IdentificationChoice& c = *m.phase(Phase::Assembly)->identification;
    return {r.rates.combinedCorrect, c.chosen.finalCorrect, identifySettingsText(c.settings)};
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s TRAIN_DIR VALID_DIR MODEL.json\n", argv[0]);
        return 2;
    }
    try {
        const Dataset train = loadDataset(argv[1]), valid = loadDataset(argv[2]);
        const Model model = loadModel(argv[3]);
        TrainingControl control;
        control.threads = 2;
        const Outcome trained = validate(model, valid);
        std::printf("model %s: %d of %zu right, rule %s\n", argv[3], trained.right, valid.trials.size(), trained.rule.c_str());
        std::printf("phase candidate | stale | keep | keep-unless-better | reselect  (right of the validation set; [out-of-fold of 81] rule)\n");
        for (Phase phase : {Phase::Assembly, Phase::ProbePx, Phase::ProbeNx})
            for (size_t k : {size_t(1), size_t(2)}) {
                const PhaseModel& pm = *model.phase(phase);
                if (pm.tree.root().candidates.size() <= k) continue;
                Model stale = model;
                PhaseModel& edited = *stale.phase(phase);
                const PhaseTrainingData d = phaseTrainingData(train, phase, edited.tSpanSeconds, edited.rateHz);
                ForcedSplit forced;
                forced.component = pm.tree.root().candidates[k].component;
                forced.positiveStates = pm.tree.root().candidates[k].positiveStates;
                edited.tree = TreeBuilder(d, stale.settings, control).rebuildSubtree(edited.tree, 0, forced);
                const TreeEdit e{pm.tree.root().states, true};
                std::printf("%s %zu | %d", std::string(phaseKey(phase)).c_str(), k + 1, validate(stale, valid).right);
                for (RuleAfterEdit rule : {RuleAfterEdit::Keep, RuleAfterEdit::KeepUnlessClearlyBetter, RuleAfterEdit::Reselect}) {
                    Model m = stale;
                    if (!recalibrateAfterEdit(m, &train, phase, &e, control, rule).recalibrated) {
                        std::printf(" | not recalibrated");
                        continue;
                    }
                    const Outcome o = validate(m, valid);
                    std::printf(" | %d [%d] %s", o.right, o.outOfFold, o.rule.c_str());
                }
                std::printf("\n");
                std::fflush(stdout);
            }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
