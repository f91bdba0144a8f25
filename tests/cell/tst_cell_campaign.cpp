// SPDX-License-Identifier: Apache-2.0
// Campaigns on the virtual cell: offset plans, CSV errors, the dataset they write, determinism,
// and resuming after SIGKILL with nothing lost or doubled.
#include "cell/Campaign.h"
#include "cell/OffsetPlan.h"
#include "cell/VirtualCell.h"
#include "method/Dataset.h"
#include "method/Error.h"

#include <QTest>
#include <QTemporaryDir>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <set>
#include <thread>

using namespace snapid::cell;
namespace fs = std::filesystem;

namespace {

CampaignPlan smallPlan(std::uint64_t seed = 4, bool probing = true) {
    CampaignSettings s;
    s.name = "small";
    s.patterns = gridOffsets({1.0, 1.0, 1.0, 1.0}); // 9 offsets
    s.repeats = 2;
    s.seed = seed;
    s.procedure.probing = probing;
    return makeCampaignPlan(s, PartDescription::fourHookBox());
}

CampaignResult run(const fs::path& folder, const CampaignPlan& plan, const CampaignControl& control = {},
                   Pacing pacing = Pacing::Fast, double timeScale = 1.0) {
    VirtualCellOptions options;
    options.pacing = pacing;
    options.timeScale = timeScale;
    VirtualCell cell(PartDescription::fourHookBox(), {}, options);
    return runCampaign({cell.arm(), cell.sensor(), cell.fixture()}, folder, plan, control);
}

int listedTrials(const fs::path& folder) {
    try {
        return static_cast<int>(snapid::loadDataset(folder).trials.size());
    } catch (const std::exception&) {
        return 0; // not created yet
    }
}

std::set<std::string> ids(const snapid::Dataset& d) {
    std::set<std::string> s;
    for (const auto& t : d.trials) s.insert(t.id);
    return s;
}

std::string csvError(const QTemporaryDir& dir, const char* name, const char* text) {
    const fs::path file = fs::path(dir.path().toStdString()) / name;
    std::ofstream(file) << text;
    try {
        loadOffsetCsv(file);
    } catch (const snapid::DataError& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

class TestCellCampaign : public QObject {
    Q_OBJECT
private slots:
    void gridIsThePapers() {
        const auto grid = gridOffsets();
        QCOMPARE(int(grid.size()), 81);
        QCOMPARE(grid.front().dx_mm, -2.0);
        QCOMPARE(grid.front().dtheta_z_deg, -2.0);
        QCOMPARE(grid[1].dtheta_z_deg, -1.5);
        QCOMPARE(grid.back().dx_mm, 2.0);
        QCOMPARE(grid[40].dx_mm, 0.0);
        QCOMPARE(grid[40].dtheta_z_deg, 0.0);
        QCOMPARE(int(gridOffsets({1.0, 2.0, 0.5, 1.0}).size()), 5 * 5);
    }

    void paperSizedPlanRepeatsFiftyPatterns() {
        CampaignSettings s;
        s.patterns = gridOffsets();
        s.totalTrials = 131;
        const CampaignPlan plan = makeCampaignPlan(s, PartDescription::fourHookBox());
        QCOMPARE(int(plan.trials.size()), 131);
        std::map<std::pair<double, double>, int> count;
        std::set<std::uint64_t> seeds;
        for (const auto& t : plan.trials) {
            ++count[{t.offset.dx_mm, t.offset.dtheta_z_deg}];
            seeds.insert(t.seed);
        }
        QCOMPARE(int(count.size()), 81);
        int twice = 0;
        for (const auto& [o, n] : count) {
            QVERIFY(n == 1 || n == 2);
            twice += n == 2;
        }
        QCOMPARE(twice, 50);
        QCOMPARE(int(seeds.size()), 131);
        QCOMPARE(QString::fromStdString(plan.trials.front().id), QStringLiteral("t0001"));
        QCOMPARE(QString::fromStdString(plan.trials.back().id), QStringLiteral("t0131"));
    }

    void orderIsShuffledBySeed() {
        const CampaignPlan a = smallPlan(4), b = smallPlan(4), c = smallPlan(5);
        QVERIFY(campaignPlanJson(a) == campaignPlanJson(b));
        bool differs = false;
        for (size_t i = 0; i < a.trials.size(); ++i)
            differs |= a.trials[i].offset.dx_mm != c.trials[i].offset.dx_mm ||
                       a.trials[i].offset.dtheta_z_deg != c.trials[i].offset.dtheta_z_deg;
        QVERIFY(differs);
        CampaignSettings inOrder;
        inOrder.patterns = gridOffsets({1.0, 1.0, 1.0, 1.0});
        inOrder.shuffle = false;
        const CampaignPlan ordered = makeCampaignPlan(inOrder, PartDescription::fourHookBox());
        QCOMPARE(ordered.trials[0].offset.dx_mm, -1.0);
        QCOMPARE(ordered.trials[8].offset.dx_mm, 1.0);
    }

    void randomPlanIsSeededAndInRange() {
        const auto a = randomOffsets(50, 2.0, 1.0, 3), b = randomOffsets(50, 2.0, 1.0, 3), c = randomOffsets(50, 2.0, 1.0, 4);
        QCOMPARE(a[7].dx_mm, b[7].dx_mm);
        QVERIFY(a[7].dx_mm != c[7].dx_mm);
        for (const auto& o : a) QVERIFY(std::abs(o.dx_mm) <= 2.0 && std::abs(o.dtheta_z_deg) <= 1.0);
    }

    void planSurvivesItsJson() {
        const CampaignPlan plan = smallPlan();
        const CampaignPlan back = campaignPlanFromJson(nlohmann::json::parse(campaignPlanJson(plan).dump()), "campaign.json");
        QVERIFY(campaignPlanJson(back) == campaignPlanJson(plan));
        nlohmann::json broken = campaignPlanJson(plan);
        broken["trials"][3].erase("seed");
        try {
            campaignPlanFromJson(broken, "campaign.json");
            QFAIL("accepted a trial without a seed");
        } catch (const snapid::DataError& e) {
            QCOMPARE(QString(e.what()), QStringLiteral("campaign.json: trials[3].seed: missing"));
        }
    }

    void csvPlanReadsOffsets() {
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "plan.csv";
        std::ofstream(file) << "# my offsets\ndtheta_z_deg, dx_mm\n0.5,1.25\n\n-1,-0.5\n";
        const auto offsets = loadOffsetCsv(file);
        QCOMPARE(int(offsets.size()), 2);
        QCOMPARE(offsets[0].dx_mm, 1.25);
        QCOMPARE(offsets[0].dtheta_z_deg, 0.5);
        QCOMPARE(offsets[1].dx_mm, -0.5);
    }

    void csvPlanErrorsNameFileAndLine() {
        QTemporaryDir dir;
        const QString d = dir.path();
        QCOMPARE(QString::fromStdString(csvError(dir, "a.csv", "dx_mm,dtheta_z_deg\n1,2\n1,x\n")),
                 d + "/a.csv:3: dtheta_z_deg: 'x' is not a number");
        QCOMPARE(QString::fromStdString(csvError(dir, "b.csv", "dx_mm,dtheta_z_deg\n1,2\n# c\n1\n")),
                 d + "/b.csv:4: expected 2 values, got 1");
        QCOMPARE(QString::fromStdString(csvError(dir, "c.csv", "dx,dtheta_z_deg\n1,2\n")),
                 d + "/c.csv:1: unknown column 'dx' (the header names dx_mm and dtheta_z_deg, optionally dy_mm, dtheta_x_deg, dtheta_y_deg)");
        QCOMPARE(QString::fromStdString(csvError(dir, "d.csv", "dx_mm\n1\n")),
                 d + "/d.csv:1: the header must name dx_mm and dtheta_z_deg");
        QCOMPARE(QString::fromStdString(csvError(dir, "e.csv", "dx_mm,dtheta_z_deg\n")), d + "/e.csv: lists no offsets");
        QCOMPARE(QString::fromStdString(csvError(dir, "f.csv", "dx_mm,dtheta_z_deg\n1,inf\n")),
                 d + "/f.csv:2: dtheta_z_deg: 'inf' is not a number");
    }

    void campaignWritesADatasetTheCoreImports() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "ds";
        const CampaignPlan plan = smallPlan();
        std::vector<int> done;
        CampaignControl control;
        control.onProgress = [&](const CampaignProgress& p) { done.push_back(p.done); };
        const CampaignResult r = run(folder, plan, control);
        QCOMPARE(r.written, 18);
        QCOMPARE(done.front(), 0);
        QCOMPARE(done.back(), 18);
        const snapid::Dataset d = snapid::loadDataset(folder);
        QCOMPARE(int(d.trials.size()), 18);
        std::map<int, int> states;
        for (size_t i = 0; i < d.trials.size(); ++i) {
            const snapid::Trial& t = d.trials[i];
            QCOMPARE(t.id, plan.trials[i].id);
            QCOMPARE(t.offset->dx_mm, plan.trials[i].offset.dx_mm);
            QCOMPARE(int(t.phases.size()), 3);
            QVERIFY(t.raw["campaign"]["seed"].get<std::uint64_t>() == plan.trials[i].seed);
            ++states[*t.state];
        }
        // The 3x3 grid at 1 mm / 1 deg: the centre succeeds, the eight others jam with their signs.
        QCOMPARE(int(states.size()), 9);
        for (const auto& [state, n] : states) QCOMPARE(n, 2);
        QCOMPARE(d.trials.size(), size_t(18));
        QVERIFY(fs::exists(campaignPlanFile(folder)));
        QVERIFY(campaignPlanJson(loadCampaignPlan(folder)) == campaignPlanJson(plan));
    }

    void sameSeedSameData() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        run(root / "a", smallPlan(4, false));
        run(root / "b", smallPlan(4, false));
        run(root / "c", smallPlan(9, false));
        const auto a = snapid::loadDataset(root / "a"), b = snapid::loadDataset(root / "b"), c = snapid::loadDataset(root / "c");
        QCOMPARE(snapid::datasetDigest(a), snapid::datasetDigest(b));
        QVERIFY(snapid::datasetDigest(a) != snapid::datasetDigest(c));
    }

    void refusesAnotherPlanInTheFolder() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "ds";
        std::atomic<bool> cancel{true};
        CampaignControl control;
        control.cancel = &cancel;
        run(folder, smallPlan(4), control);
        QVERIFY_THROWS_EXCEPTION(snapid::DataError, run(folder, smallPlan(5)));
    }

    void cancelStopsBetweenTrialsAndResumeCompletes() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "ds";
        std::atomic<bool> cancel{false};
        CampaignControl control;
        control.cancel = &cancel;
        control.onProgress = [&](const CampaignProgress& p) {
            if (p.done >= 3) cancel = true;
        };
        const CampaignResult first = run(folder, smallPlan(4, false), control);
        QVERIFY(first.cancelled);
        QVERIFY(first.written >= 3 && first.written <= 5); // the trials in flight are still committed
        QCOMPARE(listedTrials(folder), first.written);
        VirtualCell cell;
        const CampaignResult second = resumeCampaign({cell.arm(), cell.sensor(), cell.fixture()}, folder);
        QCOMPARE(second.resumed, first.written);
        QCOMPARE(second.written, 18 - first.written);
        QCOMPARE(listedTrials(folder), 18);
    }

    void sigkilledCampaignResumesWithNothingLostOrDoubled() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        CampaignSettings s;
        s.patterns = gridOffsets({1.0, 1.0, 0.5, 0.5}); // 25 offsets
        s.seed = 11;
        const CampaignPlan plan = makeCampaignPlan(s, PartDescription::fourHookBox());
        run(root / "whole", plan);
        const snapid::Dataset whole = snapid::loadDataset(root / "whole");

        // Killed twice at an arbitrary moment (mid-trial or mid-append), paced so that the kill
        // lands inside the campaign, then resumed twice.
        const fs::path folder = root / "killed";
        int before = 0;
        for (int round = 0; round < 2; ++round) {
            const int target = before + 4;
            const pid_t child = fork();
            QVERIFY(child >= 0);
            if (child == 0) {
                try {
                    VirtualCellOptions options;
                    options.pacing = Pacing::RealTime;
                    options.timeScale = 150.0; // a probing trial (~11 s) in ~75 ms
                    VirtualCell cell(PartDescription::fourHookBox(), {}, options);
                    if (fs::exists(campaignPlanFile(folder))) resumeCampaign({cell.arm(), cell.sensor(), cell.fixture()}, folder);
                    else runCampaign({cell.arm(), cell.sensor(), cell.fixture()}, folder, plan);
                } catch (...) {
                    _exit(3);
                }
                _exit(0);
            }
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
            while (listedTrials(folder) < target && std::chrono::steady_clock::now() < deadline)
                std::this_thread::sleep_for(std::chrono::milliseconds(7 + 13 * round));
            kill(child, SIGKILL);
            int status = 0;
            waitpid(child, &status, 0);
            QVERIFY2(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL, "the child finished before it was killed");
            const int listed = listedTrials(folder);
            QVERIFY(listed >= target && listed < 25);
            before = listed;
        }
        VirtualCell cell;
        const CampaignResult r = resumeCampaign({cell.arm(), cell.sensor(), cell.fixture()}, folder);
        QCOMPARE(r.resumed, before);
        QCOMPARE(r.resumed + r.written, 25);
        const snapid::Dataset resumed = snapid::loadDataset(folder);
        QCOMPARE(int(resumed.trials.size()), 25);
        QCOMPARE(ids(resumed), ids(whole));
        // Nothing doubled (loadDataset refuses duplicate ids) and the data is the same, bit for bit.
        QCOMPARE(snapid::datasetDigest(resumed), snapid::datasetDigest(whole));
        const snapid::Trial& late = resumed.trials.back();
        QVERIFY(late.phase(snapid::Phase::ProbeNx).t == whole.findTrial(late.id)->phase(snapid::Phase::ProbeNx).t);
        // No files of interrupted appends are left listed twice or orphaned in the dataset.
        int csvFiles = 0;
        for (const auto& e : fs::directory_iterator(folder / "trials")) csvFiles += e.path().extension() == ".csv";
        QCOMPARE(csvFiles, 25 * 3);
    }
};

QTEST_APPLESS_MAIN(TestCellCampaign)
#include "tst_cell_campaign.moc"
