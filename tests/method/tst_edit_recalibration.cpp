// SPDX-License-Identifier: Apache-2.0
// A tree edited by hand is recalibrated (recalibrateAfterEdit, method.md section 15 item 6): a
// tree whose every fold grows as training grows it recalibrates to exactly the training's
// calibration; an edited tree gets the calibration of its own structure's out-of-fold trees,
// which identification then uses, the other trees keep theirs; without the training data the
// calibration is marked stale with the reason.
#include "SyntheticData.h"

#include "method/EditRecalibration.h"
#include "method/Error.h"
#include "method/Identifier.h"
#include "method/ModelFormat.h"
#include "method/OutOfFold.h"
#include "method/Trainer.h"
#include "method/TreeCalibration.h"

#include <QTest>

#include <algorithm>
#include <atomic>
#include <map>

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
void edit(Model& model, const Dataset& data, Phase phase, int nodeId, const ForcedSplit& forced) {
    PhaseModel& pm = *model.phase(phase);
    const PhaseTrainingData d = phaseTrainingData(data, phase, pm.tSpanSeconds, pm.rateHz);
    TreeBuilder builder(d, model.settings, twoThreads());
    pm.tree = builder.rebuildSubtree(pm.tree, nodeId, forced);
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

    void aTreeGrownAsTrainingGrowsItRecalibratesToTheTrainingCalibration() {
        // Two states told apart by Fz alone (the other channels carry noise only): every fold's
        // tree of every phase splits on Fz as the full tree does, so the out-of-fold trees of the
        // tree's structure are the training's own out-of-fold trees, and so are all the fits.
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
            const EditRecalibration r = recalibrateAfterEdit(edited, &data, phase, twoThreads());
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
        QVERIFY(splitsOf(builder.buildWithSplitsOf(pm.tree)) == splitsOf(pm.tree));
        QVERIFY(splitsOf(builder.build()) == splitsOf(_model.phase(Phase::ProbePx)->tree));
    }

    void anEditedTreeGetsItsOwnStructuresCalibration() {
        Model stale = _model;
        edit(stale, _data, Phase::ProbePx, 0, lastCandidate(_model.phase(Phase::ProbePx)->tree));
        Model edited = stale;
        const EditRecalibration r = recalibrateAfterEdit(edited, &_data, Phase::ProbePx, twoThreads());
        QVERIFY2(r.recalibrated, r.why.c_str());
        const PhaseModel& px = *edited.phase(Phase::ProbePx);
        QCOMPARE(editLines(px), 1);
        QCOMPARE(px.trainingWarnings.back(), r.line);
        // The trees not edited keep their calibration exactly (the same out-of-fold trees).
        for (Phase other : {Phase::Assembly, Phase::ProbeNx})
            QVERIFY(calibrationOf(edited, other) == calibrationOf(_model, other));
        // The edited tree's is fitted on out-of-fold trees with its splits: the same folds, each
        // fold's tree grown with the edited tree's structure imposed.
        std::map<Phase, Tree> imposed{{Phase::ProbePx, px.tree}};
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
        Model stale = _model;
        edit(stale, _data, Phase::ProbePx, 0, lastCandidate(_model.phase(Phase::ProbePx)->tree));
        Model edited = stale;
        QVERIFY(recalibrateAfterEdit(edited, &_data, Phase::ProbePx, twoThreads()).recalibrated);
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
        // The rule the model decides with is the one chosen again.
        const Decision d = identifyTrial(edited, _data.trials.front().phases, IdentifySettings{}, "t");
        QVERIFY(d.assembly.modelChoice.has_value());
        const IdentifySettings& chosen = edited.phase(Phase::Assembly)->identification->settings;
        QVERIFY(d.assembly.modelChoice->probabilityThreshold == chosen.probabilityThreshold);
        QCOMPARE(int(d.assembly.modelChoice->policy), int(chosen.policy));
    }

    void aTreeEditedBeforeKeepsItsSplitsInTheFolds() {
        Model once = _model;
        edit(once, _data, Phase::ProbePx, 0, lastCandidate(_model.phase(Phase::ProbePx)->tree));
        QVERIFY(recalibrateAfterEdit(once, &_data, Phase::ProbePx, twoThreads()).recalibrated);
        Model twice = once;
        edit(twice, _data, Phase::ProbeNx, 0, lastCandidate(_model.phase(Phase::ProbeNx)->tree));
        QVERIFY(recalibrateAfterEdit(twice, &_data, Phase::ProbeNx, twoThreads()).recalibrated);
        QVERIFY(editedAfterCalibration(*twice.phase(Phase::ProbePx)));
        QVERIFY(editedAfterCalibration(*twice.phase(Phase::ProbeNx)));
        QVERIFY(!editedAfterCalibration(*twice.phase(Phase::Assembly)));
        QVERIFY(calibrationOf(twice, Phase::ProbePx) == calibrationOf(once, Phase::ProbePx));
        QVERIFY(calibrationOf(twice, Phase::Assembly) == calibrationOf(_model, Phase::Assembly));
        QVERIFY(calibrationOf(twice, Phase::ProbeNx) != calibrationOf(_model, Phase::ProbeNx));
        QCOMPARE(editLines(*twice.phase(Phase::ProbePx)), 1);
    }

    void withoutItsTrainingDataTheCalibrationIsMarkedStaleWithTheReason() {
        Model edited = _model;
        edit(edited, _data, Phase::ProbePx, 0, lastCandidate(_model.phase(Phase::ProbePx)->tree));
        const nlohmann::json before = calibrationOf(edited, Phase::ProbePx);
        EditRecalibration r = recalibrateAfterEdit(edited, nullptr, Phase::ProbePx);
        QVERIFY(!r.recalibrated);
        QVERIFY(r.line.find("kept, not refitted: the model's training data are not loaded") != std::string::npos);
        QVERIFY(calibrationOf(edited, Phase::ProbePx) == before);
        // Other data than the trees were trained on: refused, and said why (one line still).
        SyntheticSpec other;
        other.states = {1, 2, 3, 4};
        other.trialsPerState = 6;
        const Dataset wrong = syntheticDataset(other);
        r = recalibrateAfterEdit(edited, &wrong, Phase::ProbePx);
        QVERIFY(!r.recalibrated);
        QVERIFY2(r.why.find("is not the 40 trials the assembly tree was trained on") != std::string::npos, r.why.c_str());
        QCOMPARE(editLines(*edited.phase(Phase::ProbePx)), 1);
        QVERIFY(editedAfterCalibration(*edited.phase(Phase::ProbePx)));
        // With the data the stale line gives way to the recalibration's.
        QVERIFY(recalibrateAfterEdit(edited, &_data, Phase::ProbePx, twoThreads()).recalibrated);
        QCOMPARE(editLines(*edited.phase(Phase::ProbePx)), 1);
        QVERIFY(calibrationOf(edited, Phase::ProbePx) != before);
        // A model that was not self-calibrated (--no-search) is left alone.
        TrainingSettings fixed;
        fixed.search = false;
        Model uncalibrated = trainModel(_data, fixed, twoThreads());
        const std::string json = modelToJson(uncalibrated).dump();
        r = recalibrateAfterEdit(uncalibrated, &_data, Phase::ProbePx);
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
        QVERIFY_THROWS_EXCEPTION(Cancelled, recalibrateAfterEdit(edited, &_data, Phase::ProbePx, control));
        QCOMPARE(modelToJson(edited).dump(), json);
    }

    void oneAndTwoThreadsRecalibrateAlike() {
        Model a = _model, b = _model;
        edit(a, _data, Phase::Assembly, 0, lastCandidate(_model.phase(Phase::Assembly)->tree));
        b = a;
        TrainingControl one;
        one.threads = 1;
        QVERIFY(recalibrateAfterEdit(a, &_data, Phase::Assembly, one).recalibrated);
        QVERIFY(recalibrateAfterEdit(b, &_data, Phase::Assembly, twoThreads()).recalibrated);
        QCOMPARE(modelToJson(a).dump(), modelToJson(b).dump());
    }
};

QTEST_GUILESS_MAIN(TestEditRecalibration)
#include "tst_edit_recalibration.moc"
