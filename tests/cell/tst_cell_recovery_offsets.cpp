// SPDX-License-Identifier: Apache-2.0
// Recovery from random offsets held by a floor (issue 13's "done when"; docs/method.md 14.3): the
// model of the seed-11 grid campaign recovers from the 30 seeded random offsets in +-2 mm / +-2 deg
// of tests/support/recovery_runs.py, each run as
//   snapid simulate --plan grid --seed 11 -o grid11 && snapid train grid11 -o grid11.json
//   snapid run --model grid11.json --offset DX,DTHETA --seed I --json
// runs it (the same plan, trials, model, offsets and seeds; default settings and retries).
// Measured on 2026-12-24, by the script and by this test alike: 29 of 30 seated, 66 attempts
// (2.20 a run), 5 seated at the first attempt. The floor is 28 of 30 (the goal), the
// ceiling on the mean attempts the measured 2.20 + 0.20. A known-answer test, not a timing.
#include "cell/BatchSimulation.h"
#include "cell/Campaign.h"
#include "cell/OffsetPlan.h"
#include "cell/RecoveryRunner.h"
#include "cell/VirtualCell.h"
#include "method/Trainer.h"

#include <QTest>

using namespace snapid;
using namespace snapid::cell;

namespace {

// The offsets recovery_runs.py runs: Python's random.Random(2026), dx then dtheta_z uniform in
// [-2, 2] per run, as the script passes them to --offset (3 decimals). Printed by
//   python3 -c "import random; r = random.Random(2026)
//   for i in range(30): print(f'{r.uniform(-2, 2):.3f},{r.uniform(-2, 2):.3f}')"
constexpr double kOffsets[30][2] = {
    {-1.524, 0.010},  {0.047, 1.440},   {-1.589, -1.107}, {0.404, 0.226},   {1.133, 0.191},
    {0.922, 1.072},   {1.004, 0.346},   {-1.040, 0.457},  {-1.557, 1.267},  {-0.201, 1.259},
    {0.741, 0.718},   {-1.159, -0.994}, {1.920, 1.717},   {1.221, 1.999},   {0.054, -1.695},
    {-0.638, 0.230},  {-0.832, -0.170}, {1.506, 0.816},   {0.310, -1.901},  {0.843, -0.546},
    {-0.311, -0.405}, {0.343, -0.006},  {-1.534, 0.025},  {1.001, 0.401},   {-0.036, 1.667},
    {-0.965, -0.320}, {1.705, -0.083},  {0.072, -1.898},  {-1.102, -1.484}, {-1.804, 0.819},
};

constexpr int kSeatedFloor = 28;
constexpr double kMeasuredMeanAttempts = 2.20;
constexpr double kAttemptsMargin = 0.20;

// `snapid simulate --plan grid --seed 11` in memory (tst_cell_accuracy: the same trials).
Dataset gridCampaign(std::uint64_t seed) {
    CampaignSettings s;
    s.name = "grid";
    s.patterns = gridOffsets();
    s.seed = seed;
    const CampaignPlan plan = makeCampaignPlan(s, PartDescription::fourHookBox());
    return simulatePlan(plan.trials, "grid", plan.procedure, PartDescription::fourHookBox(), 2);
}

QString statesText(const std::vector<int>& states) {
    QStringList parts;
    for (int s : states) parts << QString::number(s);
    return QStringLiteral("[%1]").arg(parts.join(QStringLiteral(", ")));
}

} // namespace

class TestCellRecoveryOffsets : public QObject {
    Q_OBJECT

private slots:
    void theSeed11ModelSeatsAtLeast28Of30() {
        TrainingControl control;
        control.threads = 2;
        const TrainingSettings defaults; // snapid train's
        const Model model = trainModel(gridCampaign(11), defaults, control);
        QVERIFY(model.hasProbing());
        int seated = 0, attempts = 0, first = 0;
        for (int i = 0; i < 30; ++i) {
            PoseOffset offset;
            offset.dx_mm = kOffsets[i][0];
            offset.dtheta_z_deg = kOffsets[i][1];
            VirtualCell cell;
            const RecoveryRun run = runRecovery({cell.arm(), cell.sensor(), cell.fixture()}, model, offset,
                                                static_cast<std::uint64_t>(i + 1), RecoveryRunSettings{});
            seated += run.seated;
            attempts += run.attempts;
            first += run.seated && run.attempts == 1;
            std::vector<int> decided;
            for (const Decision& d : run.decisions) decided.push_back(d.state);
            // The script's line, so that the two can be compared run by run.
            qInfo("%2d  dx %+.3f mm  dtheta_z %+.3f deg  %-10s attempts %d  decided %s%s", i + 1, offset.dx_mm,
                  offset.dtheta_z_deg, run.seated ? "seated" : "not seated", run.attempts, qPrintable(statesText(decided)),
                  run.plannedStates != decided ? qPrintable(" planned " + statesText(run.plannedStates)) : "");
        }
        const double mean = attempts / 30.0;
        qInfo("seated %d of 30; mean attempts %.2f (%d seated at the first attempt)", seated, mean, first);
        QVERIFY2(seated >= kSeatedFloor, qPrintable(QStringLiteral("seated %1 of 30").arg(seated)));
        QVERIFY2(mean <= kMeasuredMeanAttempts + kAttemptsMargin, qPrintable(QStringLiteral("mean attempts %1").arg(mean)));
    }
};

QTEST_GUILESS_MAIN(TestCellRecoveryOffsets)
#include "tst_cell_recovery_offsets.moc"
