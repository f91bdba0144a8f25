// SPDX-License-Identifier: Apache-2.0
#include "method/EditRecalibration.h"

#include "method/Error.h"
#include "method/HeldOutEstimate.h"
#include "method/IdentificationSelection.h"
#include "method/MessageCatalogue.h"
#include "method/OutOfFold.h"
#include "method/SelfCalibration.h"

#include <algorithm>
#include <map>

namespace snapid {

namespace {

std::string editPrefix(Phase phase) {
    return "phase " + std::string(phaseKey(phase)) + ": edited after the self-calibration: ";
}

// `line` in place of the phase's earlier edit line, if any (one per phase).
void setEditLine(PhaseModel& pm, const std::string& line) {
    const std::string prefix = editPrefix(pm.phase);
    auto& warnings = pm.trainingWarnings;
    warnings.erase(std::remove_if(warnings.begin(), warnings.end(),
                                  [&](const std::string& w) { return w.rfind(prefix, 0) == 0; }),
                   warnings.end());
    warnings.push_back(line);
}

std::string recalibratedLine(const PhaseModel& pm, bool ruleKept) {
    return formatMessage(ruleKept ? "training.recalibrated" : "training.recalibratedRuleChosenAgain",
                         {std::string(phaseKey(pm.phase)), std::to_string(pm.calibration ? pm.calibration->folds : 0)});
}

bool sameRule(const IdentifySettings& a, const IdentifySettings& b) {
    return a.probabilityThreshold == b.probabilityThreshold && a.scoreThreshold == b.scoreThreshold &&
           a.accuracyThreshold == b.accuracyThreshold && a.policy == b.policy && a.useModelChoice == b.useModelChoice;
}

// Why `dataset` is not what `model`'s trees were trained on (empty when it is): every tree's
// trials must be the dataset's labelled trials of its phase, in order, as the folds deal them.
std::string trainingDataMismatch(const Model& model, const Dataset& dataset) {
    for (const PhaseModel& pm : model.phases) {
        std::vector<std::string> ids;
        for (const Trial& t : dataset.trials)
            if (t.state && t.hasPhase(pm.phase)) ids.push_back(t.id);
        const size_t trained = pm.tree.nodes.empty() ? 0 : pm.tree.root().trialIds.size();
        if (pm.tree.nodes.empty() || ids != pm.tree.root().trialIds)
            return formatMessage("recalibration.otherData", {dataset.name, std::to_string(ids.size()),
                                                              std::string(phaseKey(pm.phase)), std::to_string(trained),
                                                              std::string(phaseKey(pm.phase))});
    }
    return {};
}

// Whether each trial of `paths` is decided right under `settings` (1 or 0).
std::vector<int> rightByTrial(const OutOfFoldPaths& paths, const IdentifySettings& settings) {
    OutOfFoldPaths one = paths;
    one.trials.resize(1);
    std::vector<int> right;
    for (const OutOfFoldTrial& t : paths.trials) {
        one.trials.front() = t;
        right.push_back(heldOutCounts(one, settings).finalCorrect);
    }
    return right;
}

// Whether `challenger` decides more trials of `paths` right than `incumbent` by more than the
// standard error of that difference, the trials paired (both rules decide the same trials). With
// w trials only the challenger gets right and l only the incumbent, the difference w - l against
// its standard error sqrt(n s^2) (s^2 the sample variance of the per-trial differences) reduces
// to (w - l)^2 > w + l, counted exactly.
bool clearlyBetter(const OutOfFoldPaths& paths, const IdentifySettings& challenger, const IdentifySettings& incumbent) {
    const std::vector<int> a = rightByTrial(paths, challenger), b = rightByTrial(paths, incumbent);
    long wins = 0, losses = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        wins += a[i] > b[i];
        losses += a[i] < b[i];
    }
    return wins > losses && (wins - losses) * (wins - losses) > wins + losses;
}

// The self-calibration of `model` fitted again on out-of-fold paths in which the phases of
// `imposed` keep those splits, the rule set by `rule`; whether the rule is the one the model had.
// Throws DataError when a fold cannot be trained or calibrated.
bool refit(Model& model, const Dataset& dataset, const std::map<Phase, std::vector<TreeNode>>& imposed,
           const TrainingControl& control, RuleAfterEdit rule) {
    std::vector<Phase> phases;
    for (const PhaseModel& pm : model.phases) phases.push_back(pm.phase);
    const PhaseModel* assembly = model.phase(Phase::Assembly);
    const std::optional<IdentificationChoice> before = assembly ? assembly->identification : std::nullopt;
    OutOfFoldPaths paths = outOfFoldPaths(model, dataset, model.settings, phases, control, imposed);
    selfCalibrate(model, dataset, control, &paths); // every phase in `paths`: nothing retrained here
    PhaseModel* refitted = model.phase(Phase::Assembly);
    if (refitted && refitted->identification && !refitted->identification->applies())
        throw DataError(refitted->identification->note);
    if (refitted && refitted->identification && before && before->applies())
        refitted->identification = ruleAfterEdit(*before, *refitted->identification, calibratedPaths(paths, model), rule);
    addHeldOutEstimates(model, paths);
    return before && refitted && refitted->identification &&
           sameRule(before->settings, refitted->identification->settings);
}

} // namespace

std::vector<TreeNode> splitsDecidedByHand(const Tree& tree, const TreeEdit* edit, bool editedBefore) {
    const auto edited = !edit ? tree.nodes.end()
                              : std::find_if(tree.nodes.begin(), tree.nodes.end(),
                                             [&](const TreeNode& n) { return n.states == edit->nodeStates; });
    const bool known = edited != tree.nodes.end();
    // Under the edited node (itself excluded): grown by the algorithm just now.
    const auto grownNow = [&](const TreeNode& n) {
        for (int p = n.parent; known && p >= 0; p = tree.node(p).parent)
            if (p == edited->id) return true;
        return false;
    };
    std::vector<TreeNode> splits;
    for (const TreeNode& n : tree.nodes) {
        if (n.isLeaf()) continue;
        const bool ancestor = known && n.id != edited->id && !grownNow(n) &&
                              std::includes(n.states.begin(), n.states.end(), edited->states.begin(), edited->states.end());
        const bool chosen = known && n.id == edited->id && edit->splitChosen;
        const bool before = editedBefore && (!known || (n.id != edited->id && !grownNow(n)));
        if (!known || n.locked || ancestor || chosen || before) splits.push_back(n);
    }
    return splits;
}

IdentificationChoice ruleAfterEdit(const IdentificationChoice& before, const IdentificationChoice& reselected,
                                   const OutOfFoldPaths& paths, RuleAfterEdit rule) {
    if (rule == RuleAfterEdit::Reselect) return reselected;
    IdentificationChoice kept = reselected; // its folds, candidates and the paper's counts on `paths`
    kept.settings = before.settings;
    kept.chosen = heldOutCounts(paths, kept.settings, &kept.foldFinalRates);
    const HeldOutCounts never = heldOutCounts(paths, identificationCandidates().front());
    if (kept.chosen.finalCorrect < never.finalCorrect) return reselected; // item 5's guarantee
    if (rule == RuleAfterEdit::Keep) return kept;
    return clearlyBetter(paths, reselected.settings, kept.settings) ? reselected : kept;
}

bool editedAfterCalibration(const PhaseModel& pm) {
    const std::string prefix = editPrefix(pm.phase);
    return std::any_of(pm.trainingWarnings.begin(), pm.trainingWarnings.end(),
                       [&](const std::string& w) { return w.rfind(prefix, 0) == 0; });
}

void markCalibrationStale(Model& model, Phase phase, const std::string& reason) {
    PhaseModel* pm = model.phase(phase);
    if (!pm || !pm->calibration) return;
    const std::string key(phaseKey(phase));
    setEditLine(*pm, reason.empty() ? formatMessage("training.calibrationStale", {key})
                                    : formatMessage("training.calibrationStaleBecause", {key, reason}));
}

EditRecalibration recalibrateAfterEdit(Model& model, const Dataset* dataset, Phase phase, const TreeEdit* edit,
                                       const TrainingControl& control, RuleAfterEdit rule) {
    const PhaseModel* edited = model.phase(phase);
    if (!edited || !edited->calibration) return {};
    std::string why = dataset ? trainingDataMismatch(model, *dataset) : formatMessage("recalibration.noTrainingData");
    if (why.empty()) {
        Model refitted = model; // `model` stays as it was if this fails or is cancelled
        std::map<Phase, std::vector<TreeNode>> imposed;
        for (const PhaseModel& pm : refitted.phases)
            if (pm.phase == phase) imposed[pm.phase] = splitsDecidedByHand(pm.tree, edit, editedAfterCalibration(pm));
            else if (editedAfterCalibration(pm)) imposed[pm.phase] = splitsDecidedByHand(pm.tree, nullptr, true);
        try {
            const bool ruleKept = refit(refitted, *dataset, imposed, control, rule);
            for (PhaseModel& pm : refitted.phases)
                if (imposed.count(pm.phase)) setEditLine(pm, recalibratedLine(pm, ruleKept));
            model = std::move(refitted);
            return {true, model.phase(phase)->trainingWarnings.back(), {}};
        } catch (const DataError& e) {
            why = e.what();
        }
    }
    markCalibrationStale(model, phase, why);
    return {false, model.phase(phase)->trainingWarnings.back(), why};
}

} // namespace snapid
