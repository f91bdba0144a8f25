// SPDX-License-Identifier: Apache-2.0
// The resumable appender (DatasetAppender, the campaign's store): create, append, resume, refuse a
// folder that is not a dataset, and never rewrite the trials already written.
#include "DatasetFixtures.h"

#include <sys/stat.h>

using namespace snapid;
using namespace snapid::dataset_test;

class TestDatasetAppend : public QObject {
    Q_OBJECT
private slots:
    void appenderCreatesAppendsAndResumes() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "campaign";
        Dataset header;
        header.name = "4-snap box";
        header.frame = "tool";
        header.raw["cell"] = "UR3 #2";
        header.trials.push_back(makeTrial("ignored", 1, 10));
        {
            DatasetAppender appender(folder, header);
            QCOMPARE(appender.dataset().trials.size(), size_t(0));
            QCOMPARE(loadDataset(folder).trials.size(), size_t(0)); // a valid, empty dataset at once
            appender.append(makeTrial("p001", 1, 50));
            appender.append(makeTrial("p002", 2, 60, false));
            QVERIFY(appender.contains("p002"));
            QVERIFY(!appender.contains("ignored"));
        }
        DatasetAppender resumed(folder, Dataset{});
        QCOMPARE(resumed.dataset().name, std::string("4-snap box"));
        QCOMPARE(resumed.dataset().frame, std::string("tool"));
        QCOMPARE(resumed.dataset().trials.size(), size_t(2));
        QVERIFY(resumed.contains("p001"));
        try {
            resumed.append(makeTrial("p001", 5, 10));
            QFAIL("expected a DataError");
        } catch (const DataError& error) {
            QVERIFY2(std::string(error.what()).find("trial \"p001\" is already in the dataset") != std::string::npos, error.what());
        }
        QVERIFY_THROWS_EXCEPTION(DataError, resumed.append(makeTrial("p/3", 5, 10)));
        Trial clash = makeTrial("p003", 3, 10, false);
        clash.phaseFiles[Phase::Assembly] = "trials/p001_assembly.csv";
        QVERIFY_THROWS_EXCEPTION(DataError, resumed.append(clash)); // would overwrite p001's samples
        resumed.append(makeTrial("p003", 3, 70));

        const Dataset loaded = loadDataset(folder);
        QCOMPARE(loaded.trials.size(), size_t(3));
        COMPARE_JSON(loaded.raw["cell"], json("UR3 #2"));
        Dataset expected = header;
        expected.trials = {makeTrial("p001", 1, 50), makeTrial("p002", 2, 60, false), makeTrial("p003", 3, 70)};
        QCOMPARE(datasetDigest(loaded), datasetDigest(expected));
        QCOMPARE(datasetDigest(resumed.dataset()), datasetDigest(expected));
    }

    // A folder that is neither new, empty, a dataset nor a campaign being started is refused
    // before anything is written into it (it would have become a dataset around foreign files).
    void appenderRefusesAFolderThatIsNotADataset() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "photos";
        fs::create_directories(folder);
        { std::ofstream(folder / "holiday.jpg") << "not a trial"; }
        try {
            DatasetAppender appender(folder, Dataset{});
            QFAIL("expected a DataError");
        } catch (const DataError& error) {
            const std::string what = error.what();
            QVERIFY2(what.find(folder.string()) != std::string::npos, error.what());
            QVERIFY2(what.find("not a dataset") != std::string::npos, error.what());
            QVERIFY2(what.find("holiday.jpg") != std::string::npos, error.what());
        }
        QVERIFY(!fs::exists(folder / "dataset.json"));
        QVERIFY(!fs::exists(folder / "trials"));
        // A file where the folder should be is named too.
        const fs::path file = fs::path(dir.path().toStdString()) / "file";
        { std::ofstream(file) << "x"; }
        QVERIFY_THROWS_EXCEPTION(DataError, DatasetAppender(file, Dataset{}));
        QVERIFY_THROWS_EXCEPTION(DataError, requireFolderForNewDataset(folder));
    }

    void appenderAcceptsACampaignBeingStarted() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        // New, empty, and a campaign's plan and state with the empty trials/ of a crash before the
        // first dataset.json: all may become a dataset.
        fs::create_directories(root / "empty");
        fs::create_directories(root / "campaign" / "trials");
        { std::ofstream(root / "campaign" / "campaign.json") << "{}"; }
        { std::ofstream(root / "campaign" / "campaign-state.json") << "{}"; }
        for (const char* name : {"new", "empty", "campaign"}) {
            requireFolderForNewDataset(root / name);
            DatasetAppender appender(root / name, Dataset{});
            appender.append(makeTrial("p001", 1, 50));
            QCOMPARE(loadDataset(root / name).trials.size(), size_t(1));
        }
        QVERIFY(fs::exists(root / "campaign" / "campaign.json"));
        // A trials/ that holds files is not the empty leftover: refused.
        fs::create_directories(root / "stale" / "trials");
        { std::ofstream(root / "stale" / "trials" / "x_assembly.csv") << "t"; }
        QVERIFY_THROWS_EXCEPTION(DataError, DatasetAppender(root / "stale", Dataset{}));
    }

    void appendingDoesNotRewriteExistingTrials() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "campaign";
        DatasetAppender appender(folder, Dataset{});
        appender.append(makeTrial("p001", 1, 50));
        struct stat csvBefore {}, jsonBefore {};
        ::stat((folder / "trials/p001_assembly.csv").c_str(), &csvBefore);
        ::stat((folder / "dataset.json").c_str(), &jsonBefore);
        const std::string csvText = readAll(folder / "trials/p001_assembly.csv");
        appender.append(makeTrial("p002", 2, 50));
        struct stat csvAfter {}, jsonAfter {};
        ::stat((folder / "trials/p001_assembly.csv").c_str(), &csvAfter);
        ::stat((folder / "dataset.json").c_str(), &jsonAfter);
        QCOMPARE(csvAfter.st_ino, csvBefore.st_ino);
        QCOMPARE(csvAfter.st_mtim.tv_nsec, csvBefore.st_mtim.tv_nsec);
        QCOMPARE(readAll(folder / "trials/p001_assembly.csv"), csvText);
        QVERIFY(jsonAfter.st_ino != jsonBefore.st_ino); // dataset.json was replaced, not edited in place
    }
};

QTEST_APPLESS_MAIN(TestDatasetAppend)
#include "tst_dataset_append.moc"
