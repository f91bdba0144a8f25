// SPDX-License-Identifier: Apache-2.0
// Campaigns through the safety envelope: they write the same loadable dataset as on the bare
// arm, and a safety stop pauses one keeping what was collected, resumed only after the user's
// acknowledgement.
#include "SafetyFixtures.h"

#include "cell/Campaign.h"
#include "cell/OffsetPlan.h"
#include "cell/SafeRobotArm.h"
#include "cell/SafetyEnvelope.h"
#include "cell/VirtualCell.h"
#include "method/Dataset.h"

#include <QTemporaryDir>
#include <QTest>

#include <filesystem>
#include <memory>

using namespace snapid::cell;
using namespace snapid::cell::safety_test;
namespace fs = std::filesystem;

namespace {

CampaignPlan smallPlan() {
    CampaignSettings s;
    s.patterns = {offset(0.0, 0.0), offset(2.0, 0.0), offset(0.0, -2.0), offset(-1.5, 1.5)}; // success and jams
    s.seed = 5;
    return makeCampaignPlan(s, PartDescription::fourHookBox());
}

void compareDatasets(const snapid::Dataset& a, const snapid::Dataset& b) {
    QCOMPARE(a.trials.size(), b.trials.size());
    for (size_t i = 0; i < a.trials.size(); ++i) {
        QCOMPARE(a.trials[i].id, b.trials[i].id);
        QCOMPARE(a.trials[i].state, b.trials[i].state);
        QCOMPARE(a.trials[i].outcome, b.trials[i].outcome);
        QCOMPARE(a.trials[i].phases.size(), b.trials[i].phases.size());
        for (const auto& [phase, profile] : a.trials[i].phases) {
            const snapid::Profile& other = b.trials[i].phases.at(phase);
            QCOMPARE(profile.t, other.t);
            for (int c = 0; c < 6; ++c) QCOMPARE(profile.channels[c], other.channels[c]);
        }
    }
}

} // namespace

class TestCellSafetyCampaign : public QObject {
    Q_OBJECT

private slots:
    void aCampaignThroughTheEnvelopeGivesTheSameLoadableDataset() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        const CampaignPlan plan = smallPlan();
        {
            auto bare = std::make_unique<VirtualCell>();
            runCampaign({bare->arm(), bare->sensor(), bare->fixture()}, root / "bare", plan);
        }
        auto cell = std::make_unique<VirtualCell>();
        const CampaignResult r = runCampaign(cell->devices(), root / "safe", plan);
        QCOMPARE(r.written, 4);
        QVERIFY(!cell->safeArm().needsUser());
        const snapid::Dataset safe = snapid::loadDataset(root / "safe");
        QCOMPARE(safe.trials.size(), size_t(4));
        QVERIFY(safe.trials[0].hasPhase(snapid::Phase::ProbePx));
        compareDatasets(safe, snapid::loadDataset(root / "bare"));
    }

    void aSafetyStopPausesTheCampaignKeepingWhatWasCollected() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        const CampaignPlan plan = smallPlan();
        {
            auto reference = std::make_unique<VirtualCell>();
            runCampaign(reference->devices(), root / "reference", plan);
        }
        auto cell = std::make_unique<VirtualCell>();
        // A trial with probing makes 8 relative moves: the 20th is in the third trial.
        FaultyArm faulty(cell->arm(), 20, FaultyArm::Fault::Throw);
        SafeRobotArm arm(faulty, cell->sensor(), SafetyEnvelope(virtualCellSafetyLimits(), start()));
        const CellDevices devices{arm, cell->sensor(), cell->fixture()};
        QVERIFY_THROWS_EXCEPTION(SafetyStop, runCampaign(devices, root / "paused", plan));
        QCOMPARE(snapid::loadDataset(root / "paused").trials.size(), size_t(2));
        // Resuming without the user's acknowledgement moves nothing and adds nothing.
        QVERIFY_THROWS_EXCEPTION(SafetyStop, resumeCampaign(devices, root / "paused"));
        QCOMPARE(faulty.calls(), 20);
        QCOMPARE(snapid::loadDataset(root / "paused").trials.size(), size_t(2));
        arm.acknowledge();
        const CampaignResult r = resumeCampaign(devices, root / "paused");
        QCOMPARE(r.resumed, 2);
        QCOMPARE(r.written, 2);
        compareDatasets(snapid::loadDataset(root / "paused"), snapid::loadDataset(root / "reference"));
    }
};

QTEST_APPLESS_MAIN(TestCellSafetyCampaign)
#include "tst_cell_safety_campaign.moc"
