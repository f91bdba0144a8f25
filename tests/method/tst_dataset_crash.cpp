// SPDX-License-Identifier: Apache-2.0
// Crash safety of the dataset folder: a save or an appending campaign killed (SIGKILL, in a child
// process) at every step or at random times leaves the old or the new dataset, never a mix, and
// the next save or resume cleans up.
#include "DatasetFixtures.h"

#include <chrono>
#include <cstring>
#include <functional>
#include <thread>

#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

using namespace snapid;
using namespace snapid::dataset_test;

namespace {

const char* g_killAtStep = nullptr;

void killAtStep(const char* step) {
    if (std::strcmp(step, g_killAtStep) == 0) raise(SIGKILL);
}

/// Runs `work` in a child process and SIGKILLs it after `delay` (or at its own request);
/// returns true when the child finished on its own.
bool runChildAndKill(const std::function<void()>& work, std::chrono::microseconds delay) {
    const pid_t child = fork();
    if (child == 0) {
        try {
            work();
        } catch (...) {
            _exit(3);
        }
        _exit(0);
    }
    // Wait for the child to end on its own until `delay` has passed, then kill it.
    const auto deadline = std::chrono::steady_clock::now() + delay;
    int status = 0;
    for (;;) {
        if (waitpid(child, &status, WNOHANG) == child) return WIFEXITED(status) && WEXITSTATUS(status) == 0;
        const auto left = deadline - std::chrono::steady_clock::now();
        if (left <= std::chrono::steady_clock::duration::zero()) break;
        std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(left, std::chrono::microseconds(200)));
    }
    kill(child, SIGKILL);
    waitpid(child, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

} // namespace

class TestDatasetCrash : public QObject {
    Q_OBJECT
private slots:
    void saveKilledAtEveryStepLeavesOldOrNew() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "campaign";
        const Dataset oldData = makeDataset("old", 5, 200, 1);
        const Dataset newData = makeDataset("new", 7, 150, 100);
        const std::string oldDigest = datasetDigest(oldData), newDigest = datasetDigest(newData);
        const struct {
            const char* step;
            bool expectNew;
        } steps[] = {{"written", false}, {"swapped", true}, {"cleaned", true}};
        for (const auto& [step, expectNew] : steps) {
            saveDataset(oldData, folder);
            g_killAtStep = step;
            const bool finished = runChildAndKill([&] {
                detail::setSaveStepHookForTesting(killAtStep);
                saveDataset(newData, folder);
            }, std::chrono::seconds(30));
            QVERIFY2(!finished, step); // it killed itself at the step
            const Dataset seen = loadDataset(folder);
            QCOMPARE(datasetDigest(seen), expectNew ? newDigest : oldDigest);
            QCOMPARE(seen.name, std::string(expectNew ? "new" : "old"));
            QCOMPARE(visibleSiblings(folder), std::vector<std::string>{"campaign"});
            if (std::strcmp(step, "cleaned") != 0) QVERIFY(entryCount(folder.parent_path()) > 1); // a leftover
        }
        // The next save removes the dead process's leftovers.
        saveDataset(oldData, folder);
        QCOMPARE(entryCount(folder.parent_path()), size_t(1));
        QCOMPARE(datasetDigest(loadDataset(folder)), oldDigest);
    }

    void saveKilledAtRandomTimesLeavesOldOrNew() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "big";
        const Dataset a = makeDataset("a", 25, 1000, 7);
        const Dataset b = makeDataset("b", 28, 900, 900);
        const std::string digestA = datasetDigest(a), digestB = datasetDigest(b);
        saveDataset(a, folder);
        // Time one save in a child process (fork, copy-on-write, exit), run to the end: b over a.
        const auto start = std::chrono::steady_clock::now();
        QVERIFY(runChildAndKill([&] { saveDataset(b, folder); }, std::chrono::seconds(60)));
        const auto saveTime = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start);
        QCOMPARE(datasetDigest(loadDataset(folder)), digestB);
        std::string current = digestB;
        int sawOld = 0, sawNew = 0;
        constexpr int kKills = 12;
        for (int i = 0; i < kKills; ++i) {
            // Spread the kills evenly over 0 .. 1.2 x the time a save takes.
            const auto delay = saveTime * (12 * i) / (10 * (kKills - 1));
            const bool toB = current == digestA;
            const std::string target = toB ? digestB : digestA;
            runChildAndKill([&] { saveDataset(toB ? b : a, folder); }, delay);
            const std::string seen = datasetDigest(loadDataset(folder));
            QVERIFY2(seen == current || seen == target,
                     qPrintable(QString("kill %1 after %2 us: neither the old nor the new dataset").arg(i).arg(delay.count())));
            (seen == current ? sawOld : sawNew) += 1;
            current = seen;
            QCOMPARE(visibleSiblings(folder), std::vector<std::string>{"big"});
        }
        qInfo("a save of %d trials took %lld ms; kills left the old dataset %d times, the new one %d times",
              int(b.trials.size()), static_cast<long long>(saveTime.count() / 1000), sawOld, sawNew);
        // One more save, to the end, also removes the killed saves' leftovers.
        const bool toB = current == digestA;
        saveDataset(toB ? b : a, folder);
        QCOMPARE(datasetDigest(loadDataset(folder)), toB ? digestB : digestA);
        QCOMPARE(entryCount(folder.parent_path()), size_t(1));
    }

    // A save interrupted between the two renames of the no-exchange fallback leaves the old
    // version at <folder>.snapid-previous: a load names it, the next save restores it first.
    void interruptedFallbackSaveIsRecovered() {
        QTemporaryDir dir;
        const fs::path folder = copyOfFixture(dir);
        const fs::path previous = folder.parent_path() / (folder.filename().string() + ".snapid-previous");
        fs::rename(folder, previous);
        try {
            loadDataset(folder);
            QFAIL("expected a DataError");
        } catch (const DataError& e) {
            QVERIFY2(QString(e.what()).contains(".snapid-previous"), e.what());
        }
        const Dataset old = loadDataset(previous);
        Dataset edited = old;
        edited.name = "edited";
        saveDataset(edited, folder);
        QVERIFY(!fs::exists(previous));
        QCOMPARE(loadDataset(folder).name, std::string("edited"));
        QCOMPARE(loadDataset(folder).trials.size(), old.trials.size());
    }

    void appenderKilledAndResumedLosesAndDuplicatesNothing() {
        QTemporaryDir dir;
        constexpr int kTrials = 40;
        std::vector<Trial> plan;
        for (int i = 0; i < kTrials; ++i) plan.push_back(makeTrial("t" + std::to_string(i), unsigned(i) + 40, 300 + size_t(i) * 7));
        Dataset expected;
        expected.trials = plan;
        const std::string expectedDigest = datasetDigest(expected);

        // The campaign: append every planned trial not yet listed (what CampaignRunner does).
        const auto campaign = [&plan](const fs::path& folder) {
            DatasetAppender appender(folder, Dataset{});
            for (const Trial& trial : plan)
                if (!appender.contains(trial.id)) appender.append(trial);
        };
        const int delaysMs[][4] = {{0, 0, 0, 0}, {3, 10, 25, 50}, {15, 40, 5, 80}, {60, 2, 30, 120}};
        int run = 0;
        for (const auto& delays : delaysMs) {
            const fs::path folder = fs::path(dir.path().toStdString()) / ("run" + std::to_string(run++));
            for (int delayMs : delays) {
                runChildAndKill([&] { campaign(folder); }, std::chrono::milliseconds(delayMs));
                if (!fs::exists(folder / "dataset.json")) continue; // killed before it was created
                // What is listed is exactly a prefix of the plan, sample for sample.
                const Dataset seen = loadDataset(folder);
                QVERIFY(seen.trials.size() <= plan.size());
                for (size_t i = 0; i < seen.trials.size(); ++i) {
                    QCOMPARE(seen.trials[i].id, plan[i].id);
                    Dataset one, planned;
                    one.trials = {seen.trials[i]};
                    planned.trials = {plan[i]};
                    QCOMPARE(datasetDigest(one), datasetDigest(planned));
                }
            }
            campaign(folder); // resume to the end in this process
            const Dataset done = loadDataset(folder);
            QCOMPARE(done.trials.size(), size_t(kTrials));
            QCOMPARE(datasetDigest(done), expectedDigest);
            for (const auto& entry : fs::directory_iterator(folder))
                QVERIFY2(!entry.path().filename().string().starts_with("."), entry.path().c_str()); // cleaned
        }
    }
};

QTEST_APPLESS_MAIN(TestDatasetCrash)
#include "tst_dataset_crash.moc"
