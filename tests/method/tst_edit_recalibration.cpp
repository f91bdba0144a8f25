// SPDX-License-Identifier: Apache-2.0
// A tree edited by hand is recalibrated (recalibrateAfterEdit, method.md section 15 item 6): with
// nothing decided by hand, or with every split kept where each fold grows those anyway, it comes
// out exactly as training calibrated it; an edited tree gets the calibration of out-of-fold trees
// that keep its splits chosen by hand, which identification then uses, the other trees keep
// theirs; the identification rule is kept unless it is worse than the assembly alone out of fold;
// without the training data the calibration is marked stale with the reason.
#include "SyntheticData.h"

#include "method/EditRecalibration.h"
#include "method/Error.h"
#include "method/IdentificationSelection.h"
#include "method/Identifier.h"
#include "method/ModelFormat.h"
#include "method/OutOfFold.h"
#include "method/SelfCalibration.h"
#include "method/Trainer.h"
#include "method/TreeCalibration.h"

#include <QTest>

#include <algorithm>
#include <atomic>
#include <map>
#include <set>

using namespace snapid;
using namespace snapid::testing;

namespace {

TrainingControl twoThreads() {
    TrainingControl control;
    control.threads = 2;
    return control;
}

// The model as JSON without what an edit or the clock changes: metadata and the phases' warnings.
nlohmann::json withoutWarnings(const Model& m) {
    Model copy = m;
    for (PhaseModel& pm : copy.phases) pm.trainingWarnings.clear();
    nlohmann::json j = modelToJson(copy);
    j.erase("metadata");
    return j;
}

// The splits of a tree by the state set of each internal node.
std::map<std::vector<int>, std::pair<int, std::vector<int>>> splitsOf(const Tree& tree) {
    std::map<std::vector<int>, std::pair<int, std::vector<int>>> out;
    for (const TreeNode& n : tree.nodes)
        if (!n.isLeaf()) out[n.states] = {n.component, n.positiveStates};
    return out;
}

nlohmann::json calibrationOf(const Model& m, Phase phase) {
    nlohmann::json j = modelToJson(m);
    for (const auto& p : j.at("phases"))
        if (p.at("phase") == phaseKey(phase)) return p.contains("calibration") ? p.at("calibration") : nlohmann::json();
    return {};
}

int editLines(const PhaseModel& pm) {
    return static_cast<int>(std::count_if(pm.trainingWarnings.begin(), pm.trainingWarnings.end(), [](const std::string& w) {
        return w.find("edited after the self-calibration") != std::string::npos;
    }));
}

// The tree editor's edit: the subtree under `nodeId` regrown with `forced` (SubtreeRetrainer).
TreeEdit edit(Model& model, const Dataset& data, Phase phase, int nodeId, const ForcedSplit& forced = {}) {
    PhaseModel& pm = *model.phase(phase);
    const PhaseTrainingData d = phaseTrainingData(data, phase, pm.tSpanSeconds, pm.rateHz);
    TreeBuilder builder(d, model.settings, twoThreads());
    TreeEdit e{pm.tree.node(nodeId).states, forced.component || forced.positiveStates};
    pm.tree = builder.rebuildSubtree(pm.tree, nodeId, forced);
    return e;
}

std::set<std::vector<int>> statesOf(const std::vector<TreeNode>& nodes) {
    std::set<std::vector<int>> out;
    for (const TreeNode& n : nodes) out.insert(n.states);
    return out;
}

// The root's split moved to its last-ranked candidate (a worse split).
ForcedSplit lastCandidate(const Tree& tree) {
    const SplitCandidate& c = tree.root().candidates.back();
    ForcedSplit forced;
    forced.component = c.component;
    forced.positiveStates = c.positiveStates;
    return forced;
}

} // namespace

class TestEditRecalibration : public QObject {
    Q_OBJECT
    Dataset _data;
    Model _model;

    // probe_px's root moved to its last candidate (`stale`: the tree edited, nothing refitted)
    // and the edit recalibrated (`edited`, `result`).
    struct ProbePxEdit {
        Model stale, edited;
        TreeEdit edit;
        EditRecalibration result;
    };
    ProbePxEdit editProbePxRoot() {
        ProbePxEdit out;
        out.stale = _model;
        out.edit = edit(out.stale, _data, Phase::ProbePx, 0, lastCandidate(_model.phase(Phase::ProbePx)->tree));
        out.edited = out.stale;
        out.result = recalibrateAfterEdit(out.edited, &_data, Phase::ProbePx, &out.edit, twoThreads());
        return out;
    }

private slots:
    void initTestCase() {
        SyntheticSpec spec;
        spec.states = {1, 2, 3, 4};
        spec.trialsPerState = 10;
        spec.seed = 31;
        _data = syntheticDataset(spec);
        _model = trainModel(_data, TrainingSettings{}, twoThreads());
        QVERIFY(_model.hasProbing());
        for (const PhaseModel& pm : _model.phases) QVERIFY(pm.calibration.has_value());
        QVERIFY(_model.phase(Phase::ProbePx)->tree.root().candidates.size() > 1);
    }

    void aSubtreeGrownAgainRecalibratesToTheTrainingCalibration() {
        // Retrain subtree at the root, nothing locked: the tree grows again as training grew it,
        // nothing is decided by hand, so the folds grow as training's did and every fit (the
        // calibrations, the rule with its out-of-fold counts, the held-out estimates) comes out
        // as training's, on data whose folds' trees differ from the full tree.
        for (Phase phase : {Phase::Assembly, Phase::ProbePx}) {
            Model edited = _model;
            const TreeEdit e = edit(edited, _data, phase, 0);
            QVERIFY(splitsOf(edited.phase(phase)->tree) == splitsOf(_model.phase(phase)->tree));
            QVERIFY(splitsDecidedByHand(edited.phase(phase)->tree, &e, false).empty());
            const EditRecalibration r = recalibrateAfterEdit(edited, &_data, phase, &e, twoThreads());
            QVERIFY2(r.recalibrated, r.why.c_str());
            QCOMPARE(editLines(*edited.phase(phase)), 1);
            QVERIFY(withoutWarnings(edited) == withoutWarnings(_model));
            // Keeping every split (an edit not known) is another procedure: here it differs.
            Model allKept = _model;
            QVERIFY(recalibrateAfterEdit(allKept, &_data, phase, nullptr, twoThreads()).recalibrated);
            QVERIFY(withoutWarnings(allKept) != withoutWarnings(_model));
        }
    }

    void everySplitKeptRecalibratesToTheTrainingCalibrationWhereFoldsGrowThemAnyway() {
        // Two states told apart by Fz alone (the other channels carry noise only): every fold's
        // tree of every phase splits on Fz as the full tree does, so the out-of-fold trees that
        // keep the tree's splits are the training's own out-of-fold trees, and so are all the fits.
        SyntheticSpec spec;
        spec.states = {2, 5};
        spec.trialsPerState = 16;
        spec.seed = 5;
        const Amplitudes fzOnly = [](int state) { return std::array<double, 6>{0, 0, state == 2 ? 0.0 : 3.0, 0, 0, 0}; };
        const Dataset data = syntheticDataset(spec, fzOnly, fzOnly);
        const Model trained = trainModel(data, TrainingSettings{}, twoThreads());
        QVERIFY(trained.hasProbing());
        for (const PhaseModel& pm : trained.phases) {
            QCOMPARE(pm.tree.root().component, 2);
            // Not a trivial fit: the calibration moved the out-of-fold log loss.
            QVERIFY(pm.calibration && pm.calibration->before.logLoss > 0.05);
        }
        for (Phase phase : {Phase::Assembly, Phase::ProbePx}) {
            Model edited = trained;
            const EditRecalibration r = recalibrateAfterEdit(edited, &data, phase, nullptr, twoThreads());
            QVERIFY2(r.recalibrated, r.why.c_str());
            QVERIFY(r.line.find("recalibrated on 5 out-of-fold trees") != std::string::npos);
            QCOMPARE(editLines(*edited.phase(phase)), 1);
            // Calibrations, the chosen rule with its out-of-fold counts, the held-out estimates:
            // all as training fitted them.
            QVERIFY(withoutWarnings(edited) == withoutWarnings(trained));
        }
    }

    void aStructureImposedGrowsItsSplits() {
        // What the folds of an edited tree train: its splits, here on all of its trials.
        Model edited = _model;
        edit(edited, _data, Phase::ProbePx, 0, lastCandidate(_model.phase(Phase::ProbePx)->tree));
        const PhaseModel& pm = *edited.phase(Phase::ProbePx);
        QVERIFY(splitsOf(pm.tree) != splitsOf(_model.phase(Phase::ProbePx)->tree));
        const PhaseTrainingData d = phaseTrainingData(_data, Phase::ProbePx, pm.tSpanSeconds, pm.rateHz);
        TreeBuilder builder(d, edited.settings, twoThreads());
        std::vector<TreeNode> all;
        for (const TreeNode& n : pm.tree.nodes)
            if (!n.isLeaf()) all.push_back(n);
        QVERIFY(splitsOf(builder.buildWithSplits(all)) == splitsOf(pm.tree));
        QVERIFY(splitsOf(builder.buildWithSplits({})) == splitsOf(_model.phase(Phase::ProbePx)->tree));
        // The root's alone: the rest grows as rebuildSubtree grew it below the forced root.
        QVERIFY(splitsOf(builder.buildWithSplits({pm.tree.root()})) == splitsOf(pm.tree));
    }

    void theSplitsDecidedByHandAreTheEditsAndTheLocks() {
        Model m = _model;
        const Tree& trained = _model.phase(Phase::Assembly)->tree;
        const TreeNode* child = nullptr;
        for (const TreeNode* n : trained.internalNodes())
            if (n->id != 0 && n->candidates.size() > 1) child = n;
        QVERIFY(child);
        ForcedSplit forced;
        forced.component = child->candidates[1].component;
        forced.positiveStates = child->candidates[1].positiveStates;
        const TreeEdit e = edit(m, _data, Phase::Assembly, child->id, forced);
        Tree& tree = m.phase(Phase::Assembly)->tree;
        std::set<std::vector<int>> ancestors;
        for (const TreeNode& n : tree.nodes)
            if (n.states == child->states)
                for (int p = n.parent; p >= 0; p = tree.node(p).parent) ancestors.insert(tree.node(p).states);
        QVERIFY(ancestors.count(tree.root().states));
        // The ancestors (they make the node's states) and the node's chosen split.
        std::set<std::vector<int>> expected = ancestors;
        expected.insert(child->states);
        QVERIFY(statesOf(splitsDecidedByHand(tree, &e, false)) == expected);
        // Grown, not chosen: the ancestors only; a locked node counts wherever it is.
        const TreeEdit grown{child->states, false};
        QVERIFY(statesOf(splitsDecidedByHand(tree, &grown, false)) == ancestors);
        const TreeNode* other = nullptr;
        for (const TreeNode& n : tree.nodes)
            if (!n.isLeaf() && n.id != 0 && n.states != child->states) other = &n;
        QVERIFY(other);
        tree.nodes[static_cast<size_t>(other->id)].locked = true;
        QVERIFY(statesOf(splitsDecidedByHand(tree, &grown, false)).count(other->states));
        // Edited before (those edits unknown): every split but those the edit grew.
        tree.nodes[static_cast<size_t>(other->id)].locked = false;
        std::set<std::vector<int>> outside;
        for (const TreeNode& n : tree.nodes) {
            bool below = false;
            for (int p = n.parent; p >= 0; p = tree.node(p).parent) below = below || tree.node(p).states == child->states;
            if (!n.isLeaf() && !below && n.states != child->states) outside.insert(n.states);
        }
        QVERIFY(statesOf(splitsDecidedByHand(tree, &grown, true)) == outside);
        QCOMPARE(splitsDecidedByHand(tree, nullptr, false).size(), size_t(tree.internalNodeCount()));
    }

    void anEditedTreeGetsItsOwnStructuresCalibration() {
        const auto [stale, edited, e, r] = editProbePxRoot();
        QVERIFY2(r.recalibrated, r.why.c_str());
        const PhaseModel& px = *edited.phase(Phase::ProbePx);
        QCOMPARE(editLines(px), 1);
        QCOMPARE(px.trainingWarnings.back(), r.line);
        // The trees not edited keep their calibration exactly (the same out-of-fold trees).
        for (Phase other : {Phase::Assembly, Phase::ProbeNx})
            QVERIFY(calibrationOf(edited, other) == calibrationOf(_model, other));
        // The edited tree's is fitted on out-of-fold trees with its root's split chosen by hand:
        // the same folds, each fold's tree grown with that split imposed.
        std::map<Phase, std::vector<TreeNode>> imposed{{Phase::ProbePx, {px.tree.root()}}};
        const OutOfFoldPaths paths =
            outOfFoldPaths(stale, _data, stale.settings, {Phase::ProbePx}, twoThreads(), imposed);
        std::vector<StateDistribution> raw;
        std::vector<int> truth;
        for (const OutOfFoldTrial& t : paths.trials) {
            raw.push_back(t.paths.at(Phase::ProbePx).probabilities);
            truth.push_back(t.state);
        }
        const TreeCalibrationRecord expected = calibrateTree(raw, truth, px.tree.root().states, paths.folds);
        QCOMPARE(px.calibration->parameters.temperature, expected.parameters.temperature);
        QCOMPARE(px.calibration->parameters.floor, expected.parameters.floor);
        QCOMPARE(px.calibration->before.brier, expected.before.brier);
        QCOMPARE(px.calibration->after.logLoss, expected.after.logLoss);
        // The worse split is seen held out: the raw out-of-fold log loss is not the one the
        // training's tree had, nor is its held-out estimate.
        const PhaseModel& trainedPx = *_model.phase(Phase::ProbePx);
        QVERIFY(px.calibration->before.logLoss != trainedPx.calibration->before.logLoss);
        QVERIFY(px.search && trainedPx.search);
        qInfo("probe_px out-of-fold: log loss %.4f -> %.4f, held-out success %.3f -> %.3f",
              trainedPx.calibration->before.logLoss, px.calibration->before.logLoss, trainedPx.search->success,
              px.search->success);
        QVERIFY(px.search->success != trainedPx.search->success ||
                px.search->foldSuccess != trainedPx.search->foldSuccess);
    }

    void identificationUsesTheRecalibratedTree() {
        const auto [stale, edited, e, r] = editProbePxRoot();
        QVERIFY(r.recalibrated);
        const TreeCalibration& cal = edited.phase(Phase::ProbePx)->calibration->parameters;
        Model raw = edited;
        raw.phase(Phase::ProbePx)->calibration.reset();
        IdentifySettings always;
        always.useModelChoice = false;
        always.probabilityThreshold = 1.01; // probe every trial, so that probe_px is walked
        int differ = 0;
        for (const Trial& t : _data.trials) {
            const Decision d = identifyTrial(edited, t.phases, always, t.id);
            const Decision r = identifyTrial(raw, t.phases, always, t.id);
            const Decision s = identifyTrial(stale, t.phases, always, t.id);
            QVERIFY(d.probePx && r.probePx && s.probePx && d.probePx->calibrated);
            const StateDistribution expected =
                calibrated(r.probePx->probabilities, edited.phase(Phase::ProbePx)->tree.root().states, cal);
            for (size_t k = 0; k < expected.size(); ++k)
                QVERIFY(std::abs(d.probePx->probabilities[k] - expected[k]) < 1e-12);
            differ += d.probePx->probabilities != s.probePx->probabilities;
        }
        QVERIFY(differ > 0);
        // The rule the model decides with is the one the recalibration set.
        const Decision d = identifyTrial(edited, _data.trials.front().phases, IdentifySettings{}, "t");
        QVERIFY(d.assembly.modelChoice.has_value());
        const IdentifySettings& chosen = edited.phase(Phase::Assembly)->identification->settings;
        QVERIFY(d.assembly.modelChoice->probabilityThreshold == chosen.probabilityThreshold);
        QCOMPARE(int(d.assembly.modelChoice->policy), int(chosen.policy));
    }

    void theRuleIsKeptUnlessWorseThanTheAssemblyAloneOutOfFold() {
        // method.md section 15, item 6: after an edit the rule the model had is kept (measured
        // best on edits of models it was not tuned on), with its counts on the new out-of-fold
        // decisions, as long as it is not worse there than the assembly alone.
        const auto [stale, edited, e, r] = editProbePxRoot();
        QVERIFY2(r.recalibrated, r.why.c_str());
        QVERIFY2(r.line.find("the identification rule kept (not worse than the assembly alone") != std::string::npos,
                 r.line.c_str());
        const IdentificationChoice& before = *_model.phase(Phase::Assembly)->identification;
        const IdentificationChoice& after = *edited.phase(Phase::Assembly)->identification;
        QCOMPARE(identifySettingsText(after.settings), identifySettingsText(before.settings));
        QCOMPARE(int(after.settings.policy), int(before.settings.policy));
        // Its counts are the rule's on the edited model's calibrated out-of-fold paths.
        std::map<Phase, std::vector<TreeNode>> imposed{{Phase::ProbePx, {edited.phase(Phase::ProbePx)->tree.root()}}};
        const OutOfFoldPaths paths = calibratedPaths(
            outOfFoldPaths(stale, _data, stale.settings, {Phase::Assembly, Phase::ProbePx, Phase::ProbeNx}, twoThreads(),
                           imposed),
            edited);
        const HeldOutCounts kept = heldOutCounts(paths, before.settings);
        QCOMPARE(after.chosen.finalCorrect, kept.finalCorrect);
        QCOMPARE(after.chosen.probed, kept.probed);
        QVERIFY(after.chosen.finalCorrect >= after.chosen.assemblyCorrect); // the guarantee
        // A rule worse than the assembly alone there is not kept, by either keeping variant.
        const IdentificationChoice reselected = selectIdentification(paths);
        IdentificationChoice worse = before;
        int worseFound = 0, behindByOne = 0;
        for (const IdentifySettings& c : identificationCandidates()) {
            const HeldOutCounts counts = heldOutCounts(paths, c);
            worse.settings = c;
            if (counts.finalCorrect < counts.assemblyCorrect) {
                ++worseFound;
                for (RuleAfterEdit rule : {RuleAfterEdit::Keep, RuleAfterEdit::KeepUnlessClearlyBetter})
                    QCOMPARE(identifySettingsText(ruleAfterEdit(worse, reselected, paths, rule).settings),
                             identifySettingsText(reselected.settings));
            } else if (counts.finalCorrect == reselected.chosen.finalCorrect - 1) {
                // One trial behind is within a standard error: kept unless clearly better, too.
                ++behindByOne;
                const IdentificationChoice k = ruleAfterEdit(worse, reselected, paths, RuleAfterEdit::KeepUnlessClearlyBetter);
                QCOMPARE(identifySettingsText(k.settings), identifySettingsText(c));
                QCOMPARE(k.chosen.finalCorrect, counts.finalCorrect);
            }
        }
        QVERIFY(worseFound > 0 && behindByOne > 0);
        QCOMPARE(identifySettingsText(ruleAfterEdit(before, reselected, paths, RuleAfterEdit::Reselect).settings),
                 identifySettingsText(reselected.settings));
        // Chosen again, the line says so.
        Model again = stale;
        const EditRecalibration c = recalibrateAfterEdit(again, &_data, Phase::ProbePx, &e, twoThreads(), RuleAfterEdit::Reselect);
        QCOMPARE(identifySettingsText(again.phase(Phase::Assembly)->identification->settings),
                 identifySettingsText(reselected.settings));
        if (identifySettingsText(reselected.settings) != identifySettingsText(before.settings))
            QVERIFY2(c.line.find("the identification rule chosen again on them") != std::string::npos, c.line.c_str());
    }

    void aTreeEditedBeforeKeepsItsSplitsInTheFolds() {
        // probe_px edited (its root chosen), then probe_nx: probe_px's earlier edit is not known
        // any more, so its folds keep all its splits, as recalibrating it without the edit does.
        Model once = _model;
        const TreeEdit first = edit(once, _data, Phase::ProbePx, 0, lastCandidate(_model.phase(Phase::ProbePx)->tree));
        QVERIFY(recalibrateAfterEdit(once, &_data, Phase::ProbePx, &first, twoThreads()).recalibrated);
        Model allKept = once;
        QVERIFY(recalibrateAfterEdit(allKept, &_data, Phase::ProbePx, nullptr, twoThreads()).recalibrated);
        Model twice = once;
        const TreeEdit second = edit(twice, _data, Phase::ProbeNx, 0, lastCandidate(_model.phase(Phase::ProbeNx)->tree));
        QVERIFY(recalibrateAfterEdit(twice, &_data, Phase::ProbeNx, &second, twoThreads()).recalibrated);
        QVERIFY(editedAfterCalibration(*twice.phase(Phase::ProbePx)));
        QVERIFY(editedAfterCalibration(*twice.phase(Phase::ProbeNx)));
        QVERIFY(!editedAfterCalibration(*twice.phase(Phase::Assembly)));
        QVERIFY(calibrationOf(twice, Phase::ProbePx) == calibrationOf(allKept, Phase::ProbePx));
        QVERIFY(calibrationOf(twice, Phase::Assembly) == calibrationOf(_model, Phase::Assembly));
        QVERIFY(calibrationOf(twice, Phase::ProbeNx) != calibrationOf(_model, Phase::ProbeNx));
        QCOMPARE(editLines(*twice.phase(Phase::ProbePx)), 1);
    }

    void withoutItsTrainingDataTheCalibrationIsMarkedStaleWithTheReason() {
        Model edited = _model;
        edit(edited, _data, Phase::ProbePx, 0, lastCandidate(_model.phase(Phase::ProbePx)->tree));
        const nlohmann::json before = calibrationOf(edited, Phase::ProbePx);
        const TreeEdit e{edited.phase(Phase::ProbePx)->tree.root().states, true};
        EditRecalibration r = recalibrateAfterEdit(edited, nullptr, Phase::ProbePx, &e);
        QVERIFY(!r.recalibrated);
        QVERIFY(r.line.find("kept, not refitted: the model's training data are not loaded") != std::string::npos);
        QVERIFY(calibrationOf(edited, Phase::ProbePx) == before);
        // Other data than the trees were trained on: refused, and said why (one line still).
        SyntheticSpec other;
        other.states = {1, 2, 3, 4};
        other.trialsPerState = 6;
        const Dataset wrong = syntheticDataset(other);
        r = recalibrateAfterEdit(edited, &wrong, Phase::ProbePx, &e);
        QVERIFY(!r.recalibrated);
        QVERIFY2(r.why.find("is not the 40 trials the assembly tree was trained on") != std::string::npos, r.why.c_str());
        QCOMPARE(editLines(*edited.phase(Phase::ProbePx)), 1);
        QVERIFY(editedAfterCalibration(*edited.phase(Phase::ProbePx)));
        // With the data the stale line gives way to the recalibration's.
        QVERIFY(recalibrateAfterEdit(edited, &_data, Phase::ProbePx, &e, twoThreads()).recalibrated);
        QCOMPARE(editLines(*edited.phase(Phase::ProbePx)), 1);
        QVERIFY(calibrationOf(edited, Phase::ProbePx) != before);
        // A model that was not self-calibrated (--no-search) is left alone.
        TrainingSettings fixed;
        fixed.search = false;
        Model uncalibrated = trainModel(_data, fixed, twoThreads());
        const std::string json = modelToJson(uncalibrated).dump();
        r = recalibrateAfterEdit(uncalibrated, &_data, Phase::ProbePx, &e);
        QVERIFY(!r.recalibrated && r.line.empty());
        QCOMPARE(modelToJson(uncalibrated).dump(), json);
    }

    void aCancelledRecalibrationLeavesTheModel() {
        Model edited = _model;
        edit(edited, _data, Phase::ProbePx, 0, lastCandidate(_model.phase(Phase::ProbePx)->tree));
        const std::string json = modelToJson(edited).dump();
        std::atomic<bool> cancel{true};
        TrainingControl control;
        control.cancel = &cancel;
        QVERIFY_THROWS_EXCEPTION(Cancelled, recalibrateAfterEdit(edited, &_data, Phase::ProbePx, nullptr, control));
        QCOMPARE(modelToJson(edited).dump(), json);
    }

    void oneAndTwoThreadsRecalibrateAlike() {
        Model a = _model;
        const TreeEdit e = edit(a, _data, Phase::Assembly, 0, lastCandidate(_model.phase(Phase::Assembly)->tree));
        Model b = a;
        TrainingControl one;
        one.threads = 1;
        QVERIFY(recalibrateAfterEdit(a, &_data, Phase::Assembly, &e, one).recalibrated);
        QVERIFY(recalibrateAfterEdit(b, &_data, Phase::Assembly, &e, twoThreads()).recalibrated);
        QCOMPARE(modelToJson(a).dump(), modelToJson(b).dump());
    }
};

QTEST_GUILESS_MAIN(TestEditRecalibration)
#include "tst_edit_recalibration.moc"
