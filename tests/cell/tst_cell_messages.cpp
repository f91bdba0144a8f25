// SPDX-License-Identifier: Apache-2.0
// The core's message catalogue (method/MessageCatalogue): every format parses back to its id and
// arguments, and the texts the core really writes where a Studio user reads them (a safety
// envelope refusal, a run's steps, training warnings, a dataset read error) are found
// in it with their arguments, so the Studio can translate them (app/studio/CoreMessageText).
#include "cell/BatchSimulation.h"
#include "cell/PaperCampaigns.h"
#include "cell/RecoveryRunner.h"
#include "cell/SafetyEnvelope.h"
#include "cell/VirtualCell.h"
#include "method/Dataset.h"
#include "method/Error.h"
#include "method/IdentifySettings.h"
#include "method/MessageCatalogue.h"
#include "method/RecoveryPlanner.h"
#include "method/Trainer.h"

#include <QTemporaryDir>
#include <QTest>

#include <fstream>
#include <map>
#include <set>

using namespace snapid::cell;

namespace {

/// The id `text` parses to, "" when it is not in the catalogue.
std::string idOf(const std::string& text) {
    const auto m = snapid::parseMessage(text);
    return m ? std::string(m->id) : std::string();
}

/// The dataset with at most `keep[state]` trials of each state.
snapid::Dataset fewTrials(const snapid::Dataset& all, std::map<int, int> keep) {
    snapid::Dataset few = all;
    few.trials.clear();
    for (const snapid::Trial& t : all.trials)
        if (t.state && keep[*t.state]-- > 0) few.trials.push_back(t);
    return few;
}

} // namespace

class TestCellMessages : public QObject {
    Q_OBJECT
    snapid::Dataset _campaign;

private slots:
    void initTestCase() { _campaign = simulatePlan(paperTrainingPlan(50, 21), "train"); }

    void everyFormatParsesBackToItsIdAndArguments() {
        std::set<std::string_view> ids;
        for (const snapid::MessageFormat& m : snapid::messageCatalogue()) {
            QVERIFY2(ids.insert(m.id).second, m.id.data());
            std::vector<std::string> args;
            for (int i = 1; i <= snapid::messageArgumentCount(m.english); ++i) args.push_back("arg" + std::to_string(i) + "x");
            const std::string text = snapid::formatMessage(m.id, args);
            const auto parsed = snapid::parseMessage(text);
            QVERIFY2(parsed, text.c_str());
            QCOMPARE(std::string(parsed->id), std::string(m.id));
            QCOMPARE(parsed->args, args);
        }
        QVERIFY(!snapid::parseMessage("an English line the core never writes"));
        QVERIFY_THROWS_EXCEPTION(std::logic_error, snapid::formatMessage("no.such.id"));
        QVERIFY_THROWS_EXCEPTION(std::logic_error, snapid::formatMessage("envelope.refused", {"one"}));
        // Arguments holding the next piece's text: the shortest that lets the rest match.
        const auto nested = snapid::parseMessage("safety envelope: maxRetries: a: b");
        QVERIFY(nested);
        QCOMPARE(nested->args, (std::vector<std::string>{"maxRetries", "a: b"}));
        // A nested text yields its outermost format.
        const auto outer = snapid::parseMessage("safety envelope: maxRetries: the recovery asks for 5 retries, the limit is "
                                                "3 (recovery refused)");
        QVERIFY(outer);
        QCOMPARE(std::string(outer->id), std::string("run.refused"));
        QCOMPARE(idOf(outer->args[0]), std::string("envelope.refused"));
    }

    void anEnvelopeRefusalParsesToTheLimitAndItsQuantity() {
        const SafetyEnvelope envelope;
        const SafetyVerdict retries = envelope.checkRetries(envelope.limits().maxRetries + 2);
        QVERIFY(!retries.allowed);
        const auto refused = snapid::parseMessage(retries.reason);
        QVERIFY2(refused, retries.reason.c_str());
        QCOMPARE(std::string(refused->id), std::string("envelope.refused"));
        QCOMPARE(refused->args[0], std::string("maxRetries"));
        QCOMPARE(idOf(refused->args[1]), std::string("envelope.retries"));

        MoveRequest far;
        far.from = envelope.nominalStart();
        far.to = envelope.nominalStart();
        far.to.position_mm.x() += envelope.limits().workspaceX_mm + 5.0;
        far.speed.speed_mm_s = 10.0;
        far.speed.accel_mm_s2 = 100.0;
        far.speed.angularSpeed_deg_s = 10.0;
        far.speed.angularAccel_deg_s2 = 100.0;
        const SafetyVerdict v = envelope.check(far);
        QVERIFY(!v.allowed);
        const auto m = snapid::parseMessage(v.reason);
        QVERIFY2(m && m->id == "envelope.refused", v.reason.c_str());
        QCOMPARE(m->args[0], std::string("workspaceX_mm"));
        const auto over = snapid::parseMessage(m->args[1]);
        QVERIFY2(over && over->id == "envelope.over", m->args[1].c_str());
        QCOMPARE(idOf(over->args[0]), std::string("envelope.targetX"));
        QCOMPARE(over->args[2], std::string("mm"));
    }

    void everyStepOfARunIsInTheCatalogue() {
        const snapid::Model model = snapid::trainModel(_campaign, snapid::TrainingSettings{});
        std::set<std::string> seen;
        for (const auto& [dx, dth] : {std::pair{0.0, 0.0}, {1.5, 0.0}, {-1.5, 0.0}, {0.0, 1.5}, {1.25, -1.25}}) {
            VirtualCell cell;
            PoseOffset o;
            o.dx_mm = dx;
            o.dtheta_z_deg = dth;
            const RecoveryRun run = runRecovery({cell.arm(), cell.sensor(), cell.fixture()}, model, o, 7, {});
            for (const RecoveryStep& step : run.steps) {
                if (step.kind == RecoveryStepKind::Motion) continue; // worded from step.motion
                const std::string id = idOf(step.description);
                QVERIFY2(id.starts_with("run."), step.description.c_str());
                seen.insert(id);
            }
        }
        for (const char* id : {"run.reset", "run.approach", "run.assembly", "run.identified", "run.seated"})
            QVERIFY2(seen.count(id), id);
    }

    void trainingWarningsAreInTheCatalogue() {
        // Few trials per state: the nodes fall back to fewer folds and scores.
        const snapid::Model model = snapid::trainModel(fewTrials(_campaign, {{1, 2}, {2, 1}}), {});
        int warnings = 0;
        for (const snapid::PhaseModel& pm : model.phases)
            for (const std::string& w : pm.trainingWarnings) {
                ++warnings;
                const auto m = snapid::parseMessage(w);
                QVERIFY2(m && std::string(m->id).starts_with("training."), w.c_str());
                if (m->id != "training.noHeldOutEstimate")
                    QVERIFY2(idOf(m->args[0]) == "training.where", (w + " / " + m->args[0]).c_str());
            }
        QVERIFY(warnings > 0);
    }

    void everyPlanStepIsInTheCatalogue() {
        for (int state = 1; state <= 5; ++state)
            for (const snapid::MotionStep& step : snapid::planRecovery(state, 4.85, snapid::RecoverySettings{}).steps) {
                const std::string id = idOf(step.description);
                QVERIFY2(id.starts_with("plan."), step.description.c_str());
                if (id == "plan.correct") QVERIFY2(idOf(snapid::parseMessage(step.description)->args[0]).starts_with("plan.d"),
                                                   step.description.c_str());
            }
    }

    void identificationRulesAreInTheCatalogue() {
        snapid::IdentifySettings s;
        QCOMPARE(idOf(snapid::identifySettingsText(s)), std::string("rule.scores"));
        s.probabilityThreshold = 0.6;
        QCOMPARE(idOf(snapid::identifySettingsText(s)), std::string("rule.probability"));
        s.probabilityThreshold = 0.0;
        QCOMPARE(idOf(snapid::identifySettingsText(s)), std::string("rule.never"));
    }

    void aDatasetReadErrorParsesToTheFileLineAndWhat() {
        QTemporaryDir dir;
        const std::filesystem::path file = dir.filePath("assembly.csv").toStdString();
        std::ofstream(file) << "t,fx,fy,fz,tx,ty,tz\n0,1,2,3,4,5,6\n0.01,1,2\n";
        try {
            snapid::readPhaseCsv(file);
            QFAIL("read a row of three columns");
        } catch (const snapid::DataError& e) {
            const auto m = snapid::parseMessage(e.what());
            QVERIFY2(m && m->id == "data.fileLine", e.what());
            QCOMPARE(m->args[0], file.string());
            QCOMPARE(m->args[1], std::string("3"));
            QCOMPARE(idOf(m->args[2]), std::string("data.columns"));
        }
    }
};

QTEST_GUILESS_MAIN(TestCellMessages)
#include "tst_cell_messages.moc"
