// SPDX-License-Identifier: Apache-2.0
// The recovery runner on the virtual cell with a model trained here on a small simulated campaign:
// the paper's three cases of section 4.6 end seated, and every executed step keeps to the bounds.
#include "cell/BatchSimulation.h"
#include "cell/RecoveryRunner.h"
#include "cell/VirtualCell.h"
#include "method/Trainer.h"

#include <QTest>

#include <cmath>

using namespace snapid::cell;

namespace {

PoseOffset offset(double dx, double dth) {
    PoseOffset o;
    o.dx_mm = dx;
    o.dtheta_z_deg = dth;
    return o;
}

enum class Case { SuccessContinued, ErrorWithoutProbing, ErrorAfterProbing, Other };

Case caseOf(const RecoveryRun& run) {
    const snapid::Decision& first = run.decisions.front();
    if (first.state == 1 && !first.uncertain) return Case::SuccessContinued;
    if (first.state != 1 && !first.probed) return Case::ErrorWithoutProbing;
    if (first.state != 1 && first.probed) return Case::ErrorAfterProbing;
    return Case::Other;
}

} // namespace

class TestCellRecovery : public QObject {
    Q_OBJECT
    snapid::Model _model;

    RecoveryRun recover(const PoseOffset& o, std::uint64_t seed, int retries = 3) {
        VirtualCell cell;
        RecoveryRunSettings s;
        s.recovery.maxRetries = retries;
        return runRecovery({cell.arm(), cell.sensor(), cell.fixture()}, _model, o, seed, s);
    }

private slots:
    void initTestCase() {
        // The paper's campaign (131 trials), not one trial per pattern: its error nodes reach 0.67-0.94,
        // so the default 0.85 of method.md leaves some errors certain and all three cases occur.
        _model = snapid::trainModel(simulatePlan(paperTrainingPlan(50, 21), "train"), snapid::TrainingSettings{});
        QVERIFY(_model.hasProbing());
    }

    void thePapersThreeCasesEndSeated() {
        // Offsets off the training grid; the seed differs from every training trial's.
        const double candidates[][2] = {{0.0, 0.0},  {0.25, -0.25}, {1.5, 0.0},   {-1.5, 0.0},  {0.0, 1.5},
                                        {0.0, -1.5}, {1.25, 1.25},  {-1.25, 1.25}, {1.25, -1.25}, {-1.25, -1.25},
                                        {1.0, 0.25}, {-1.0, -0.25}, {0.25, 1.0},  {-0.25, -1.0}, {0.75, 0.75},
                                        {-0.75, 0.75}, {1.0, -0.75}, {-1.0, 0.75}, {0.75, 1.0}, {-0.75, -1.0}};
        bool found[3] = {false, false, false};
        for (const auto& c : candidates) {
            for (std::uint64_t seed : {101u, 102u}) {
                const RecoveryRun run = recover(offset(c[0], c[1]), seed);
                const Case k = caseOf(run);
                const int state = run.decisions.front().state;
                const bool errorOffset = std::abs(c[0]) >= 0.75 || std::abs(c[1]) >= 0.75;
                const bool right = state == (errorOffset ? *labelState({c[0], c[1]}, false) : 1);
                qInfo("offset (%+.2f, %+.2f) seed %d: acc %.3f score %.3f first state %d%s%s, %d insertion(s), %s", c[0], c[1], int(seed),
                      run.decisions.front().assembly.weakestAccuracy(), run.decisions.front().assembly.weakestAbsScore(), state, run.decisions.front().uncertain ? " uncertain" : "",
                      run.decisions.front().probed ? " probed" : "", run.attempts, run.seated ? "seated" : "NOT seated");
                if (!right || k == Case::Other) continue;
                // Identified right (the offset's own state): the recovery must seat the part.
                QVERIFY2(run.seated, qPrintable(QString("offset (%1, %2)").arg(c[0]).arg(c[1])));
                found[static_cast<int>(k)] = true;
            }
        }
        QVERIFY2(found[0], "no success continued");
        QVERIFY2(found[1], "no error identified without probing");
        QVERIFY2(found[2], "no error identified after probing");
    }

    void anErrorIsCorrectedAgainstItsSign() {
        const RecoveryRun run = recover(offset(1.5, 0.0), 7);
        QCOMPARE(run.decisions.front().state, 2);
        QVERIFY(run.seated);
        QCOMPARE(run.attempts, 2);
        QCOMPARE(run.finalOffset.dx_mm, 0.5); // one 1 mm step against dx > 0
        QCOMPARE(run.finalOffset.dtheta_z_deg, 0.0);
        const snapid::RecoverySettings bounds = cellRecoverySettings();
        int motions = 0;
        for (const RecoveryStep& s : run.steps) {
            if (!s.motion) continue;
            ++motions;
            QVERIFY(std::abs(s.motion->dx_mm) <= bounds.maxStepX_mm);
            QVERIFY(std::abs(s.motion->dthetaZ_deg) <= bounds.maxStepThetaZ_deg);
            QVERIFY(std::abs(s.motion->dz_mm) <= bounds.insertionDepth_mm);
        }
        QCOMPARE(motions, 3); // retreat, shift, and the final continue
        QCOMPARE(run.steps.back().kind, RecoveryStepKind::Outcome);
    }

    void withoutRetriesAnErrorStaysOut() {
        const RecoveryRun run = recover(offset(1.5, 0.0), 7, 0);
        QCOMPARE(run.attempts, 1);
        QVERIFY(!run.seated);
        QCOMPARE(QString::fromStdString(run.steps.back().description), QStringLiteral("not seated: no retries left"));
    }

    void outOfBoundsSettingsAreRefused() {
        VirtualCell cell;
        RecoveryRunSettings s;
        s.recovery.stepX_mm = 3.0; // above maxStepX_mm 2
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 runRecovery({cell.arm(), cell.sensor(), cell.fixture()}, _model, offset(1.5, 0.0), 7, s));
    }

    void reportIsOneJsonDocument() {
        const RecoveryRun run = recover(offset(0.0, 0.0), 3);
        const nlohmann::json j = recoveryRunJson(run);
        QCOMPARE(j["seated"].get<bool>(), run.seated);
        QCOMPARE(int(j["steps"].size()), int(run.steps.size()));
        QCOMPARE(QString::fromStdString(j["steps"][0]["kind"].get<std::string>()), QStringLiteral("reset"));
        QCOMPARE(QString::fromStdString(j["outcome"].get<std::string>()), QStringLiteral("seated"));
    }
};

QTEST_APPLESS_MAIN(TestCellRecovery)
#include "tst_cell_recovery.moc"
