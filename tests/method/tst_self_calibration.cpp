// SPDX-License-Identifier: Apache-2.0
// Self-calibrating identification on real training runs: calibration lowers the Brier score on
// a held-out virtual-cell campaign, the selection is never worse than the assembly alone on its
// out-of-fold decisions, models without calibration decide as before, one and two threads agree.
#include "SyntheticData.h"

#include "cell/BatchSimulation.h"
#include "cell/Campaign.h"
#include "cell/OffsetPlan.h"

#include "method/EditRecalibration.h"
#include "method/Error.h"
#include "method/Evaluation.h"
#include "method/IdentificationSelection.h"
#include "method/ModelFormat.h"
#include "method/SelfCalibration.h"
#include "method/Trainer.h"

#include <QTemporaryDir>

#include <algorithm>
#include <QTest>

using namespace snapid;
using namespace snapid::testing;

namespace {

// `snapid simulate --plan grid|random [--count N] --seed S` in memory.
Dataset virtualCampaign(bool grid, int count, uint64_t seed) {
    cell::CampaignSettings s;
    s.seed = seed;
    s.patterns = grid ? cell::gridOffsets() : cell::randomOffsets(count, 2.0, 2.0, seed);
    const cell::CampaignPlan plan = cell::makeCampaignPlan(s, cell::PartDescription::fourHookBox());
    return cell::simulatePlan(plan.trials, grid ? "grid" : "random", plan.procedure);
}

nlohmann::json withoutTimes(const Model& m) {
    nlohmann::json j = modelToJson(m);
    j.erase("metadata");
    return j;
}

// The paper's rule written out again: uncertain when a visited node has |score| <= 0.2 or
// accuracy <= 0.85; then the probe whose weakest node is more accurate (ties: larger margin, +x).
int paperDecision(const Decision& d) {
    bool uncertain = false;
    for (const auto& v : d.assembly.visits) uncertain = uncertain || std::abs(v.score) <= 0.2 || v.accuracy <= 0.85;
    if (!uncertain || !d.probePx || !d.probeNx) return d.assembly.state;
    return chooseProbe(*d.probePx, *d.probeNx, ProbePolicy::WeakestNodeAccuracy).state;
}

} // namespace

class TestSelfCalibration : public QObject {
    Q_OBJECT
    Dataset _train, _valid;
    Model _model;

private slots:
    void initTestCase() {
        _train = virtualCampaign(true, 0, 11);
        _valid = virtualCampaign(false, 85, 12);
        TrainingControl control;
        control.threads = 2;
        _model = trainModel(_train, TrainingSettings{}, control);
    }

    void everyTreeIsCalibratedAndTheRuleChosen() {
        QCOMPARE(_model.phases.size(), size_t(3));
        for (const PhaseModel& pm : _model.phases) {
            QVERIFY(pm.calibration.has_value());
            QCOMPARE(pm.calibration->after.trials, 81);
            // Fitted by log loss on the same out-of-fold paths: it cannot get worse there.
            QVERIFY(pm.calibration->after.logLoss <= pm.calibration->before.logLoss + 1e-12);
        }
        const auto& choice = _model.phase(Phase::Assembly)->identification;
        QVERIFY(choice.has_value() && choice->applies());
        QCOMPARE(choice->chosen.trials, 81);
        QCOMPARE(choice->foldFinalRates.size(), size_t(5));
    }

    void calibrationLowersTheBrierScoreOnHeldOutData() {
        // Measured 2026-12-24: assembly 0.362 -> 0.354, probe_px 0.354 -> 0.345, probe_nx 0.350 -> 0.341.
        for (const TreeReliability& t : treeReliability(_model, _valid, 2)) {
            QVERIFY(t.calibrated);
            QCOMPARE(t.raw.trials, 85);
            QVERIFY2(t.calibratedFit.brier < t.raw.brier,
                     qPrintable(QString("%1: Brier %2 -> %3").arg(phaseKey(t.phase).data()).arg(t.raw.brier).arg(t.calibratedFit.brier)));
        }
    }

    void theFinalDecisionIsAtLeastTheAssemblyOnHeldOutData() {
        // Measured: assembly 66/85, final 69/85; the paper's rule on the same model 59/85.
        const SuccessRates chosen = evaluateModel(_model, _valid, IdentifySettings{}, 2).rates;
        QVERIFY2(chosen.combinedCorrect >= chosen.assemblyCorrect,
                 qPrintable(QString("%1 < %2").arg(chosen.combinedCorrect).arg(chosen.assemblyCorrect)));
        IdentifySettings paper;
        paper.useModelChoice = false;
        const SuccessRates fixed = evaluateModel(_model, _valid, paper, 2).rates;
        QVERIFY(chosen.combinedCorrect > fixed.combinedCorrect);
    }

    void selectionIsNeverWorseThanAssemblyOutOfFold_data() {
        QTest::addColumn<int>("which");
        QTest::newRow("virtual cell grid seed 11") << 0;
        QTest::newRow("synthetic, informative probes") << 1;
        QTest::newRow("synthetic, probes carry nothing") << 2;
    }

    void selectionIsNeverWorseThanAssemblyOutOfFold() {
        QFETCH(int, which);
        Dataset data = _train;
        Model model = _model;
        if (which > 0) {
            SyntheticSpec spec;
            spec.trialsPerState = 8;
            spec.seed = 50 + static_cast<uint64_t>(which);
            const Amplitudes nothing = [](int) { return std::array<double, 6>{}; };
            data = which == 1 ? syntheticDataset(spec) : syntheticDataset(spec, paperLikeAmplitudes, nothing);
            model = trainModel(data, TrainingSettings{});
        }
        const OutOfFoldPaths paths = calibratedPaths(
            outOfFoldPaths(model, data, model.settings, {Phase::Assembly, Phase::ProbePx, Phase::ProbeNx}), model);
        const IdentificationChoice choice = selectIdentification(paths);
        QVERIFY2(choice.chosen.finalCorrect >= choice.chosen.assemblyCorrect,
                 qPrintable(QString("%1 < %2").arg(choice.chosen.finalCorrect).arg(choice.chosen.assemblyCorrect)));
        // The best of all candidates, "never probe" among them; and what training stored.
        for (const IdentifySettings& s : identificationCandidates())
            QVERIFY(heldOutCounts(paths, s).finalCorrect <= choice.chosen.finalCorrect);
        QCOMPARE(identificationCandidates().front().probabilityThreshold.value_or(-1), 0.0);
        const auto& stored = *model.phase(Phase::Assembly)->identification;
        QCOMPARE(stored.chosen.finalCorrect, choice.chosen.finalCorrect);
        QCOMPARE(identifySettingsText(stored.settings), identifySettingsText(choice.settings));
    }

    void modelsWithoutCalibrationDecideAsBefore() {
        TrainingSettings fixed;
        fixed.search = false; // today's --no-search: no calibration, no chosen rule in the file
        const Model model = trainModel(_train, fixed);
        const nlohmann::json file = modelToJson(model);
        for (const auto& phase : file["phases"]) {
            QVERIFY(!phase.contains("calibration"));
            QVERIFY(!phase.contains("identification"));
        }
        const Model loaded = modelFromJson(file, "old.json");
        int probed = 0;
        for (const Trial& t : _valid.trials) {
            const Decision d = identifyTrial(loaded, t.phases, IdentifySettings{}, t.id);
            QCOMPARE(d.state, paperDecision(d));
            QVERIFY(!d.assembly.calibrated && !d.assembly.modelChoice);
            // Its probability is the raw product of Platt probabilities along the deciding path.
            double product = 1.0;
            const PhasePath& decided = d.probed ? (*d.chosenProbe == Phase::ProbePx ? *d.probePx : *d.probeNx) : d.assembly;
            for (const auto& v : decided.visits) product *= v.probability;
            QVERIFY(std::abs(d.probability - product) < 1e-12);
            probed += d.probed;
        }
        QVERIFY(probed > 0);
    }

    void theFusionCountsThePriorOnce() {
        // Trees that saw states 1 and 2 at 0.8 / 0.2 and learnt nothing (posterior = prior): the
        // fused posterior is the prior, not its cube (0.985 / 0.015).
        PhasePath a, px, nx;
        for (PhasePath* p : {&a, &px, &nx}) {
            p->prior[0] = 0.8;
            p->prior[1] = 0.2;
            p->probabilities = p->prior;
        }
        StateDistribution fused = fuseEvidence({&a, &px, &nx});
        QVERIFY(std::abs(fused[0] - 0.8) < 1e-12 && std::abs(fused[1] - 0.2) < 1e-12);
        // Evidence: each probe's likelihood ratio 2 : 1 for state 2 (posterior 2 x 0.2 / norm).
        px.probabilities[0] = nx.probabilities[0] = 0.8 / 1.2;
        px.probabilities[1] = nx.probabilities[1] = 0.4 / 1.2;
        fused = fuseEvidence({&a, &px, &nx});
        const double two = 0.2 * 4.0; // prior x 2 x 2
        QVERIFY(std::abs(fused[1] - two / (0.8 + two)) < 1e-12);
        // The trees' priors come from their leaves' training trials.
        const Trial& t = _valid.trials.front();
        const Decision d = identifyTrial(_model, t.phases, IdentifySettings{}, t.id);
        const Tree& tree = _model.phase(Phase::Assembly)->tree;
        for (const TreeNode& leaf : tree.nodes)
            if (leaf.isLeaf())
                QCOMPARE(d.assembly.prior[static_cast<size_t>(leaf.leafState() - 1)],
                         double(leaf.sampleCount()) / tree.root().sampleCount());
    }

    void anEditedTreeIsMarkedStale() {
        Model edited = _model;
        markCalibrationStale(edited, Phase::ProbePx);
        markCalibrationStale(edited, Phase::ProbePx);
        const auto& warnings = edited.phase(Phase::ProbePx)->trainingWarnings;
        QCOMPARE(std::count_if(warnings.begin(), warnings.end(),
                               [](const std::string& w) { return w.find("edited after the self-calibration") != std::string::npos; }),
                 std::ptrdiff_t(1));
        QCOMPARE(edited.phase(Phase::Assembly)->trainingWarnings, _model.phase(Phase::Assembly)->trainingWarnings);
        TrainingSettings fixed;
        fixed.search = false;
        Model uncalibrated = trainModel(_train, fixed);
        const auto before = uncalibrated.phase(Phase::ProbePx)->trainingWarnings;
        markCalibrationStale(uncalibrated, Phase::ProbePx);
        QCOMPARE(uncalibrated.phase(Phase::ProbePx)->trainingWarnings, before);
    }

    void oneAndTwoThreadsTrainTheSameModel() {
        SyntheticSpec spec;
        spec.trialsPerState = 6;
        spec.states = {1, 2, 3, 4};
        spec.seed = 77;
        const Dataset data = syntheticDataset(spec);
        TrainingControl one, two;
        one.threads = 1;
        two.threads = 2;
        const Model a = trainModel(data, TrainingSettings{}, one);
        const Model b = trainModel(data, TrainingSettings{}, two);
        QVERIFY(a.phase(Phase::Assembly)->identification.has_value());
        QCOMPARE(withoutTimes(a).dump(), withoutTimes(b).dump());
    }

    void calibrationAndChoiceSurviveTheModelFile() {
        QTemporaryDir dir;
        const std::string file = dir.filePath("m.json").toStdString();
        saveModel(_model, file);
        const Model loaded = loadModel(file);
        QCOMPARE(modelToJson(loaded).dump(), modelToJson(_model).dump());
        for (const Trial& t : _valid.trials) {
            const Decision a = identifyTrial(_model, t.phases, IdentifySettings{}, t.id);
            const Decision b = identifyTrial(loaded, t.phases, IdentifySettings{}, t.id);
            QCOMPARE(a.state, b.state);
            QCOMPARE(a.probability, b.probability);
        }
        nlohmann::json bad = modelToJson(_model);
        bad["phases"][1]["calibration"]["temperature"] = -1.0;
        try {
            modelFromJson(bad, "m.json");
            QFAIL("expected a DataError");
        } catch (const DataError& e) {
            QVERIFY2(QString(e.what()).contains("m.json: phases[1].calibration.temperature: expected a number > 0"), e.what());
        }
        bad = modelToJson(_model);
        bad["phases"][0]["identification"]["policy"] = "best";
        QVERIFY_THROWS_EXCEPTION(DataError, modelFromJson(bad, "m.json"));
    }

    void aTrainingSetTooSmallForTheFoldsStillTrains() {
        SyntheticSpec spec;
        // Three trials: too few for out-of-fold paths (4), while the tree itself trains (its
        // small-data fallbacks, method.md 7.6, make 4 trials enough for folds since the search).
        spec.trialsPerState = 1;
        spec.states = {1, 2, 3};
        spec.probing = false;
        const Model model = trainModel(syntheticDataset(spec), TrainingSettings{});
        const auto& choice = model.phase(Phase::Assembly)->identification;
        QVERIFY(choice.has_value());
        QVERIFY(!choice->applies());
        QVERIFY2(QString::fromStdString(choice->note).contains("not self-calibrated"), choice->note.c_str());
        QVERIFY(!model.phase(Phase::Assembly)->calibration.has_value());
    }

    // The out-of-fold trainings run side by side (phase x fold tasks); a fold that cannot train
    // (here in every phase) is reported as if they ran in order, the same for any thread count.
    void aFailingFoldIsReportedTheSameForAnyThreadCount() {
        SyntheticSpec spec;
        spec.trialsPerState = 6;
        spec.states = {1, 2};
        Dataset data = syntheticDataset(spec);
        // One trial of state 1: its fold leaves only state 2 to train on, in every phase.
        int kept = 0;
        std::erase_if(data.trials, [&](const Trial& t) { return t.state == 1 && kept++ > 0; });
        QCOMPARE(data.trials.size(), size_t(7));
        std::vector<std::string> notes;
        for (int threads : {1, 2, 3}) {
            TrainingControl control;
            control.threads = threads;
            const Model model = trainModel(data, TrainingSettings{}, control);
            QCOMPARE(model.phases.size(), size_t(3));
            notes.push_back(model.phase(Phase::Assembly)->identification->note);
        }
        QVERIFY2(notes[0].find("phase assembly, fold ") != std::string::npos &&
                     notes[0].find("fewer than two states left to train on") != std::string::npos,
                 notes[0].c_str());
        QCOMPARE(notes[1], notes[0]);
        QCOMPARE(notes[2], notes[0]);
    }
};

QTEST_APPLESS_MAIN(TestSelfCalibration)
#include "tst_self_calibration.moc"
