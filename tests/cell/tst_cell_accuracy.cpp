// SPDX-License-Identifier: Apache-2.0
// Accuracy held by tests (issue 13, item 7): fixed-seed virtual-cell campaigns, trained on the
// 81-offset grid and validated on 85 random offsets, exactly as
//   snapid simulate --plan grid --seed S1 -o train
//   snapid simulate --plan random --count 85 --seed S2 -o valid
//   snapid train train -o model.json && snapid evaluate model.json valid
// would (same plans, same trials, default settings: the search and the self-calibrated rule).
// Each figure of each campaign has a floor: the figure measured on 2026-12-24 less 2 points
// (docs/method.md, "Held-out measurements"), with the fused decision counting the class prior once:
//
//   seeds 11/12: assembly only 77.6 %, probing only 83.5 %, final 85.9 % (85 trials; probed 58,
//                improved 8, made worse 1). With the paper's fixed rule and settings (the figures
//                of issue 13): 77.6 / 69.4 / 69.4 %.
//   seeds 21/22: assembly only 75.3 %, probing only 87.1 %, final 88.2 % (85 trials; probed 37,
//                improved 11, made worse 0). Fixed rule: 75.3 / 80.0 / 80.0 %.
//   another part (resources/parts/four-hook-pp-box.json: PP, longer and thicker hooks), seeds
//                61/62: assembly only 78.8 %, probing only 81.2 %, final 83.5 % (probed 64,
//                improved 10, made worse 6). Fixed rule: 78.8 / 77.6 / 77.6 %.
//
// The floors are raised as identification improves. A known-answer test, not a timing.
#include "cell/BatchSimulation.h"
#include "cell/Campaign.h"
#include "cell/OffsetPlan.h"
#include "cell/PartDescription.h"
#include "method/Evaluation.h"
#include "method/Trainer.h"

#include <QTest>

#include <filesystem>
#include <map>

using namespace snapid;
using namespace snapid::cell;

namespace {

Dataset campaign(std::vector<PoseOffset> offsets, std::uint64_t seed, const char* name, const PartDescription& part) {
    CampaignSettings s;
    s.name = name;
    s.patterns = std::move(offsets);
    s.seed = seed;
    const CampaignPlan plan = makeCampaignPlan(s, part);
    return simulatePlan(plan.trials, name, plan.procedure, part, 2);
}

struct CampaignPair {
    std::uint64_t trainSeed;
    std::uint64_t validSeed;
    const char* partFile; ///< in resources/parts/; null: the built-in part
};

const std::map<QString, CampaignPair> kPairs = {
    {"seeds 11/12", {11, 12, nullptr}},
    {"seeds 21/22", {21, 22, nullptr}},
    {"PP part, seeds 61/62", {61, 62, "four-hook-pp-box.json"}},
};

// Train on the grid campaign of the pair's training seed, evaluate on the random one of the other.
SuccessRates measure(const CampaignPair& pair) {
    const PartDescription part =
        pair.partFile ? loadPartDescription(std::filesystem::path(SNAPID_RESOURCES_DIR) / "parts" / pair.partFile)
                      : PartDescription::fourHookBox();
    const Dataset train = campaign(gridOffsets(), pair.trainSeed, "train", part);
    const Dataset valid = campaign(randomOffsets(85, 2.0, 2.0, pair.validSeed), pair.validSeed, "valid", part);
    TrainingControl control;
    control.threads = 2;
    const Model model = trainModel(train, TrainingSettings{}, control);
    return evaluateModel(model, valid, IdentifySettings{}, 2).rates;
}

} // namespace

class TestCellAccuracy : public QObject {
    Q_OBJECT
    std::map<QString, SuccessRates> _measured; // one campaign pair per row, reused by every test

    const SuccessRates& rates(const QString& row) {
        auto it = _measured.find(row);
        if (it == _measured.end()) {
            it = _measured.emplace(row, measure(kPairs.at(row))).first;
            const SuccessRates& r = it->second;
            qInfo("%s: assembly only %.1f %%, probing only %.1f %%, final %.1f %% (%d trials; probed %d, improved %d, "
                  "made worse %d)",
                  qPrintable(row), 100 * r.assemblyRate(), 100 * r.probingOnlyRate(), 100 * r.combinedRate(), r.trials,
                  r.probed, r.improved, r.deteriorated);
        }
        return it->second;
    }

    static void addCampaignRows() {
        QTest::addColumn<double>("assemblyFloor");
        QTest::addColumn<double>("probingOnlyFloor");
        QTest::addColumn<double>("finalFloor");
        QTest::newRow("seeds 11/12") << 0.756 << 0.815 << 0.839;
        QTest::newRow("seeds 21/22") << 0.733 << 0.851 << 0.862;
        QTest::newRow("PP part, seeds 61/62") << 0.768 << 0.792 << 0.815;
    }

private slots:
    void floorsHold_data() { addCampaignRows(); }
    void floorsHold() {
        QFETCH(double, assemblyFloor);
        QFETCH(double, probingOnlyFloor);
        QFETCH(double, finalFloor);
        const SuccessRates& r = rates(QTest::currentDataTag());
        QCOMPARE(r.trials, 85);
        QCOMPARE(r.probingTrials, 85);
        QVERIFY2(r.assemblyRate() >= assemblyFloor, qPrintable(QString::number(r.assemblyRate())));
        QVERIFY2(r.probingOnlyRate() >= probingOnlyFloor, qPrintable(QString::number(r.probingOnlyRate())));
        QVERIFY2(r.combinedRate() >= finalFloor, qPrintable(QString::number(r.combinedRate())));
    }

    // The decision handed to the robot must never be worse than the assembly alone on held-out
    // data (issue 13, item 3).
    void finalAtLeastAssemblyOnly_data() { addCampaignRows(); }
    void finalAtLeastAssemblyOnly() {
        const SuccessRates& r = rates(QTest::currentDataTag());
        QVERIFY2(r.combinedCorrect >= r.assemblyCorrect,
                 qPrintable(QString("final %1 < assembly only %2 of %3").arg(r.combinedCorrect).arg(r.assemblyCorrect).arg(r.trials)));
    }
};

QTEST_GUILESS_MAIN(TestCellAccuracy)
#include "tst_cell_accuracy.moc"
