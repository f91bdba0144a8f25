// SPDX-License-Identifier: Apache-2.0
// The step-by-step campaign of the Studio's collection wizard: commit with the operator's outcome,
// note and snapshot; skip; redo the last trial; resume (also by runCampaign) with nothing lost or
// doubled; and the real cell's outcome suggestion from the force profile.
#include "cell/CampaignState.h"
#include "cell/CampaignAppend.h"
#include "cell/GuidedCampaign.h"
#include "cell/InsertionOutcome.h"
#include "cell/OffsetPlan.h"
#include "cell/VirtualCell.h"
#include "method/Dataset.h"
#include "method/Error.h"

#include <QTemporaryDir>
#include <QTest>

#include <fstream>
#include <set>

using namespace snapid::cell;
namespace fs = std::filesystem;

namespace {

CampaignPlan gridPlan(bool probing = false) {
    CampaignSettings s;
    s.name = "guided";
    s.patterns = gridOffsets({1.0, 1.0, 1.0, 1.0}); // 3 x 3
    s.seed = 7;
    s.procedure.probing = probing;
    return makeCampaignPlan(s, PartDescription::fourHookBox());
}

struct FastCell {
    FastCell() : cell(PartDescription::fourHookBox(), {}, fastOptions()) {}
    static VirtualCellOptions fastOptions() {
        VirtualCellOptions o;
        o.pacing = Pacing::Fast;
        return o;
    }
    CellDevices devices() { return {cell.arm(), cell.sensor(), cell.fixture()}; }
    VirtualCell cell;
};

std::string readAll(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> ids(const snapid::Dataset& d) {
    std::vector<std::string> v;
    for (const auto& t : d.trials) v.push_back(t.id);
    return v;
}

/// A profile of |Fz| samples at 100 Hz.
snapid::Profile fzProfile(const std::vector<double>& fz) {
    snapid::Profile p;
    for (size_t i = 0; i < fz.size(); ++i) p.append(0.01 * static_cast<double>(i), {0.0, 0.0, fz[i], 0.0, 0.0, 0.0});
    return p;
}

} // namespace

class TestGuidedCampaign : public QObject {
    Q_OBJECT
private slots:
    // A folder of someone else's files is refused before the plan is written into it.
    void refusesAForeignFolderAndLeavesNoPlan() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "notes";
        fs::create_directories(folder);
        std::ofstream(folder / "todo.txt") << "buy ABS parts\n";
        try {
            GuidedCampaign campaign(folder, gridPlan());
            QFAIL("a folder holding todo.txt was accepted");
        } catch (const snapid::DataError& error) {
            QVERIFY2(std::string(error.what()).find("todo.txt") != std::string::npos, error.what());
        }
        QVERIFY(!fs::exists(campaignPlanFile(folder)));
        QVERIFY(!fs::exists(folder / "dataset.json"));
    }

    void commitsWithTheOperatorsOutcomeNoteAndSnapshot() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "campaign";
        GuidedCampaign campaign(folder, gridPlan());
        QVERIFY(fs::exists(campaignPlanFile(folder)));
        QCOMPARE(campaign.status().total, 9);
        FastCell cell;
        const auto first = campaign.nextTrial();
        QVERIFY(first);
        QCOMPARE(first->id, std::string("t0001"));
        const RecordedTrial recorded = campaign.run(cell.devices(), *first);
        const InsertionOutcome suggested = campaign.suggestOutcome(recorded, true);
        QVERIFY(suggested.seated.has_value());
        QCOMPARE(*suggested.seated, recorded.seated);
        // The operator overrules the suggestion: the state follows the confirmed outcome.
        const bool confirmed = !recorded.seated;
        campaign.commit(recorded, confirmed, "hook 3 looked bent", "JPEGDATA", suggested.seated);
        QCOMPARE(campaign.status().committed, 1);

        const snapid::Dataset d = snapid::loadDataset(folder);
        QCOMPARE(d.trials.size(), size_t(1));
        const snapid::Trial& t = d.trials[0];
        QCOMPARE(*t.outcome, std::string(confirmed ? "success" : "failure"));
        QCOMPARE(t.raw.at("note").get<std::string>(), std::string("hook 3 looked bent"));
        QCOMPARE(t.raw.at("campaign").at("suggested_outcome").get<std::string>(), std::string(recorded.seated ? "success" : "failure"));
        QCOMPARE(readAll(folder / "trials" / "t0001.jpg"), std::string("JPEGDATA"));
        if (confirmed) QCOMPARE(*t.state, 1);
        else if (t.offset->dx_mm != 0.0 || t.offset->dtheta_z_deg != 0.0) QVERIFY(*t.state > 1);

        // A second commit of the same trial is refused and changes nothing.
        QVERIFY_THROWS_EXCEPTION(snapid::DataError, campaign.commit(recorded, true));
        QCOMPARE(snapid::loadDataset(folder).trials.size(), size_t(1));
    }

    void skipIsRememberedAcrossResumeAndByRunCampaign() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "campaign";
        FastCell cell;
        {
            GuidedCampaign campaign(folder, gridPlan());
            const auto t1 = campaign.nextTrial();
            campaign.commit(campaign.run(cell.devices(), *t1), true);
            const auto t2 = campaign.nextTrial();
            QCOMPARE(t2->id, std::string("t0002"));
            campaign.skip(t2->id);
            QCOMPARE(campaign.nextTrial()->id, std::string("t0003"));
            QCOMPARE(campaign.status().skipped, 1);
            QCOMPARE(campaign.status().remaining(), 7);
        }
        QVERIFY(GuidedCampaign::hasTrialsToRun(folder));
        auto resumed = GuidedCampaign::resume(folder);
        QCOMPARE(resumed->nextTrial()->id, std::string("t0003"));
        QCOMPARE(resumed->status().committed, 1);
        QCOMPARE(loadSkippedTrials(folder), std::set<std::string>{"t0002"});
        resumed.reset();

        // `snapid collect --resume` (runCampaign) finishes it without the skipped trial.
        const CampaignResult result = resumeCampaign(cell.devices(), folder);
        QCOMPARE(result.resumed, 1);
        QCOMPARE(result.written, 7);
        const snapid::Dataset d = snapid::loadDataset(folder);
        QCOMPARE(d.trials.size(), size_t(8));
        QVERIFY(!d.findTrial("t0002"));
        QVERIFY(!GuidedCampaign::hasTrialsToRun(folder));

        // Taking the skip back offers it again.
        auto again = GuidedCampaign::resume(folder);
        again->unskip("t0002");
        QCOMPARE(again->nextTrial()->id, std::string("t0002"));
    }

    void redoReplacesOnlyTheLastTrialUnderItsId() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "campaign";
        FastCell cell;
        GuidedCampaign campaign(folder, gridPlan());
        for (int k = 0; k < 3; ++k) {
            const auto next = campaign.nextTrial();
            campaign.commit(campaign.run(cell.devices(), *next), true, "first", "IMG" + next->id);
        }
        const std::string firstTwo = readAll(folder / "trials" / "t0001_assembly.csv") + readAll(folder / "trials" / "t0002_assembly.csv");
        QCOMPARE(*campaign.lastCommittedId(), std::string("t0003"));
        const auto redo = campaign.redoLast();
        QVERIFY(redo);
        QCOMPARE(redo->id, std::string("t0003"));
        // Removed atomically: the dataset is valid and lists the two others.
        snapid::Dataset d = snapid::loadDataset(folder);
        QCOMPARE(ids(d), (std::vector<std::string>{"t0001", "t0002"}));
        QVERIFY(!fs::exists(folder / "trials" / "t0003.jpg"));
        QCOMPARE(campaign.nextTrial()->id, std::string("t0003"));

        campaign.commit(campaign.run(cell.devices(), *redo), false, "redone", "IMG2");
        d = snapid::loadDataset(folder);
        QCOMPARE(ids(d), (std::vector<std::string>{"t0001", "t0002", "t0003"}));
        QCOMPARE(d.findTrial("t0003")->raw.at("note").get<std::string>(), std::string("redone"));
        QCOMPARE(*d.findTrial("t0003")->outcome, std::string("failure"));
        QCOMPARE(readAll(folder / "trials" / "t0003.jpg"), std::string("IMG2"));
        QCOMPARE(readAll(folder / "trials" / "t0001_assembly.csv") + readAll(folder / "trials" / "t0002_assembly.csv"), firstTwo);
        QCOMPARE(readAll(folder / "trials" / "t0001.jpg"), std::string("IMGt0001"));
    }

    void resumesARunCampaignsFolderAndRefusesAnotherPlan() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "campaign";
        FastCell cell;
        std::atomic<bool> cancel{false};
        CampaignControl control;
        control.cancel = &cancel;
        control.onTrial = [&](const RecordedTrial&) { cancel = true; }; // stop after the first
        runCampaign(cell.devices(), folder, gridPlan(), control);
        const int before = static_cast<int>(snapid::loadDataset(folder).trials.size());
        QVERIFY(before >= 1 && before < 9);

        auto campaign = GuidedCampaign::resume(folder);
        QCOMPARE(campaign->status().committed, before);
        while (const auto next = campaign->nextTrial()) campaign->commit(campaign->run(cell.devices(), *next), true);
        const snapid::Dataset d = snapid::loadDataset(folder);
        QCOMPARE(d.trials.size(), size_t(9));
        std::set<std::string> unique;
        for (const auto& t : d.trials) unique.insert(t.id);
        QCOMPARE(unique.size(), size_t(9));

        CampaignPlan other = gridPlan();
        other.seed = 99;
        QVERIFY_THROWS_EXCEPTION(snapid::DataError, GuidedCampaign(folder, other));
    }

    // A dataset continued with another plan (snapid simulate --append): the guided campaign (the
    // Studio's wizard) resumes it, runs the new trials under the continuing ids, keeps the old ones.
    void resumesACampaignExtendedWithAnotherPlan() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "extended";
        FastCell cell;
        runCampaign(cell.devices(), folder, gridPlan(), {});
        QVERIFY(!GuidedCampaign::hasTrialsToRun(folder));
        const std::string first = readAll(folder / "trials" / "t0001_assembly.csv");

        CampaignSettings more;
        more.patterns = {PoseOffset{.dx_mm = 0.5, .dtheta_z_deg = 0.5}, PoseOffset{.dx_mm = -0.5, .dtheta_z_deg = -0.5}};
        more.shuffle = false;
        more.procedure.probing = false;
        const CampaignPlan joined = appendToCampaign(folder, makeCampaignPlan(more, PartDescription::fourHookBox()));
        QCOMPARE(joined.trials.size(), size_t(11));
        QVERIFY(GuidedCampaign::hasTrialsToRun(folder));
        auto campaign = GuidedCampaign::resume(folder);
        QCOMPARE(campaign->status().committed, 9);
        QCOMPARE(campaign->nextTrial()->id, std::string("t0010"));
        while (const auto next = campaign->nextTrial()) campaign->commit(campaign->run(cell.devices(), *next), true);
        const snapid::Dataset d = snapid::loadDataset(folder);
        QCOMPARE(d.trials.size(), size_t(11));
        QCOMPARE(d.trials[9].offset->dx_mm, 0.5);
        QCOMPARE(d.trials[10].id, std::string("t0011"));
        QCOMPARE(readAll(folder / "trials" / "t0001_assembly.csv"), first);

        more.procedure.probing = true; // trials that would not train with the others
        QVERIFY_THROWS_EXCEPTION(snapid::DataError,
                                 appendToCampaign(folder, makeCampaignPlan(more, PartDescription::fourHookBox())));
        QCOMPARE(loadCampaignPlan(folder).trials.size(), size_t(11));
    }

    void classifiesASnapThroughAndAJam() {
        InsertionOutcomeSettings s;
        s.forceLimit_N = 150.0;
        // Rises to 40 N while the hooks deflect, falls to 5 N as they latch, then presses on the floor.
        std::vector<double> snap;
        for (int i = 0; i <= 40; ++i) snap.push_back(i * 1.0);
        for (int i = 0; i < 5; ++i) snap.push_back(40.0 - 7.0 * (i + 1));
        for (int i = 0; i < 40; ++i) snap.push_back(5.0 + 4.0 * i);
        const InsertionOutcome a = classifyInsertion(fzProfile(snap), s);
        QVERIFY(a.seated.has_value());
        QVERIFY(*a.seated);
        QVERIFY(a.drop_N > 30.0);

        std::vector<double> jam;
        for (int i = 0; i <= 80; ++i) jam.push_back(i * 2.0);
        const InsertionOutcome b = classifyInsertion(fzProfile(jam), s);
        QVERIFY(b.seated.has_value());
        QVERIFY(!*b.seated);

        const InsertionOutcome c = classifyInsertion(fzProfile({0.1, 0.2, 0.1, 0.3}), s);
        QVERIFY(!c.seated.has_value());
        QVERIFY(!c.reason.empty());
        QVERIFY(!classifyInsertion(snapid::Profile{}, s).seated.has_value());
    }

    void classifierAgreesWithTheVirtualCell() {
        // The virtual cell's own profiles: the centre seats, a far corner jams.
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "campaign";
        FastCell cell;
        CampaignSettings settings;
        settings.name = "classifier";
        PoseOffset corner;
        corner.dx_mm = 2.0;
        corner.dtheta_z_deg = -2.0;
        settings.patterns = {PoseOffset{}, corner};
        settings.shuffle = false;
        settings.procedure.probing = false;
        GuidedCampaign campaign(folder, makeCampaignPlan(settings, PartDescription::fourHookBox()));
        int agreed = 0;
        while (const auto next = campaign.nextTrial()) {
            const RecordedTrial r = campaign.run(cell.devices(), *next);
            const InsertionOutcome fromForces = campaign.suggestOutcome(r, false);
            QVERIFY2(fromForces.seated.has_value(), fromForces.reason.c_str());
            if (*fromForces.seated == r.seated) ++agreed;
            else qWarning("%s: %s (seated %d)", next->id.c_str(), fromForces.reason.c_str(), int(r.seated));
            campaign.commit(r, r.seated);
        }
        QCOMPARE(agreed, 2);
    }
};

QTEST_APPLESS_MAIN(TestGuidedCampaign)
#include "tst_guided_campaign.moc"
