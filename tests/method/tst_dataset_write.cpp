// SPDX-License-Identifier: Apache-2.0
// Writing a dataset folder: lossless round trips (unknown keys, numbers to the bit, shortest CSV
// text), absent optional fields, and the files a save carries over (snapshots, campaign.json).
#include "DatasetFixtures.h"

#include <limits>

using namespace snapid;
using namespace snapid::dataset_test;

class TestDatasetWrite : public QObject {
    Q_OBJECT
private slots:
    void roundTripKeepsUnknownKeysAtEveryLevel() {
        QTemporaryDir dir;
        const Dataset original = loadDataset(kGoodFixture);
        const fs::path out = fs::path(dir.path().toStdString()) / "out";
        saveDataset(original, out);
        const json written = json::parse(readAll(out / "dataset.json"));
        COMPARE_JSON(written["format"], json("snapid-dataset"));
        COMPARE_JSON(written["version"], json(1));
        COMPARE_JSON(written["operator"], json::parse(R"({"name": "R. Tester", "shifts": [1, 2, {"night": true}]})"));
        COMPARE_JSON(written["trials"][0]["notes"], json("first trial"));
        COMPARE_JSON(written["trials"][0]["offset"]["dz_mm"], json(0.0)); // nested unknown key
        COMPARE_JSON(written["trials"][2]["camera"], json::parse(R"({"exposure_ms": 4, "tags": ["blurred"]})"));
        QVERIFY(!written["trials"][2].contains("state"));
        // The trial that names its own path keeps it; the others use the default names.
        COMPARE_JSON(written["trials"][2]["phases"]["assembly"], json("other/u7.csv"));
        QVERIFY(fs::exists(out / "other/u7.csv"));

        const Dataset again = loadDataset(out);
        COMPARE_JSON(datasetJson(again), datasetJson(original));
        QCOMPARE(datasetDigest(again), datasetDigest(original));
        for (size_t i = 0; i < original.trials.size(); ++i)
            for (const auto& [phase, profile] : original.trials[i].phases)
                QVERIFY(sameProfile(again.trials[i].phase(phase), profile));
        // And once more over the existing folder (the exchange path).
        saveDataset(again, out);
        COMPARE_JSON(datasetJson(loadDataset(out)), datasetJson(original));
        QCOMPARE(visibleSiblings(out), std::vector<std::string>{"out"});
        QCOMPARE(entryCount(out.parent_path()), size_t(1)); // no temporary left behind
    }

    void numbersSurviveBitExact() {
        // Random bit patterns cover every exponent, subnormals and long mantissas.
        std::mt19937_64 random(20261214);
        const auto randomFinite = [&random] {
            for (;;) {
                const double v = std::bit_cast<double>(random());
                if (std::isfinite(v)) return v;
            }
        };
        const double special[] = {0.1, 1.0 / 3.0, -0.0, 5e-324, -2.2250738585072014e-308,
                                  std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
                                  9007199254740993.0, 123456789.123456789, 1e21, 1e-7};
        Profile profile;
        double t = -1.0; // negative times (before the motion started) are allowed
        for (int i = 0; i < 3000; ++i) {
            t = std::nextafter(t, 1e300) + std::ldexp(double(random() % 1000), -int(random() % 40));
            profile.t.push_back(t);
            for (int c = 0; c < kChannelCount; ++c)
                profile.channels[size_t(c)].push_back(i < 11 ? special[(size_t(i) + size_t(c)) % 11] : randomFinite());
        }
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "p.csv";
        writeText(file, phaseCsvText(profile));
        QVERIFY(sameProfile(readPhaseCsv(file), profile));

        // Through the whole folder, with offsets of random bits too.
        Dataset dataset;
        Trial trial;
        trial.id = "bits";
        trial.offset = Offset{randomFinite(), randomFinite()};
        trial.phases[Phase::Assembly] = profile;
        dataset.trials.push_back(trial);
        dataset.sampleRateHz = 1.0 / 3.0;
        saveDataset(dataset, fs::path(dir.path().toStdString()) / "ds");
        const Dataset back = loadDataset(fs::path(dir.path().toStdString()) / "ds");
        QVERIFY(sameBits(back.trials[0].offset->dx_mm, trial.offset->dx_mm));
        QVERIFY(sameBits(back.trials[0].offset->dtheta_z_deg, trial.offset->dtheta_z_deg));
        QVERIFY(sameBits(back.sampleRateHz, 1.0 / 3.0));
        QVERIFY(sameProfile(back.trials[0].phase(Phase::Assembly), profile));
    }

    void csvTextUsesShortestForm() {
        Profile p;
        p.t = {0.0, 0.01};
        for (int c = 0; c < kChannelCount; ++c) p.channels[size_t(c)] = {0.1 * (c + 1), -1e-20};
        QCOMPARE(phaseCsvText(p), std::string("t,fx,fy,fz,tx,ty,tz\n"
                                              "0,0.1,0.2,0.30000000000000004,0.4,0.5,0.6000000000000001\n"
                                              "0.01,-1e-20,-1e-20,-1e-20,-1e-20,-1e-20,-1e-20\n"));
        p.channels[3].pop_back();
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, phaseCsvText(p));
    }

    void optionalFieldsStayAbsent() {
        QTemporaryDir dir;
        Dataset dataset; // nothing but the required parts, raw empty
        Trial trial;
        trial.id = "only-assembly";
        trial.phases[Phase::Assembly] = makeProfile(5, 1);
        dataset.trials.push_back(trial);
        const fs::path out = fs::path(dir.path().toStdString()) / "minimal";
        saveDataset(dataset, out);
        const json written = json::parse(readAll(out / "dataset.json"));
        const json& t = written["trials"][0];
        QVERIFY(!t.contains("offset") && !t.contains("state") && !t.contains("outcome"));
        COMPARE_JSON(t["phases"], json::parse(R"({"assembly": "trials/only-assembly_assembly.csv"})"));
        QVERIFY(!written.contains("created"));
        COMPARE_JSON(written["sample_rate_hz"], json(100.0));
        COMPARE_JSON(written["frame"], json("sensor"));
        const Dataset back = loadDataset(out);
        QVERIFY(!back.trials[0].offset && !back.trials[0].state && !back.trials[0].outcome);
        QCOMPARE(back.trials[0].phases.size(), size_t(1));

        // A field removed in memory is removed from the file, even though raw still has it.
        Dataset fixture = loadDataset(kGoodFixture);
        fixture.trials[0].state.reset();
        fixture.trials[0].offset.reset();
        fixture.trials[0].phases.erase(Phase::ProbeNx);
        saveDataset(fixture, out);
        const json edited = json::parse(readAll(out / "dataset.json"));
        QVERIFY(!edited["trials"][0].contains("state"));
        QVERIFY(!edited["trials"][0].contains("offset"));
        QVERIFY(!edited["trials"][0]["phases"].contains("probe_nx"));
        QVERIFY(!fs::exists(out / "trials/p001_probe_nx.csv"));
        COMPARE_JSON(edited["trials"][0]["notes"], json("first trial"));
    }

    void snapshotsAreCarriedOver() {
        QTemporaryDir dir;
        const fs::path folder = copyOfFixture(dir);
        writeText(folder / "trials/p001.jpg", "\xFF\xD8 jpeg of p001");
        writeText(folder / "trials/p002.jpg", "\xFF\xD8 jpeg of p002");
        Dataset d = loadDataset(folder);
        d.trials.erase(d.trials.begin() + 1); // p002 goes, its snapshot with it
        d.trials[0].phases[Phase::Assembly].channels[0][0] = 99.0;
        saveDataset(d, folder);
        QCOMPARE(readAll(folder / "trials/p001.jpg"), std::string("\xFF\xD8 jpeg of p001"));
        QVERIFY(!fs::exists(folder / "trials/p002.jpg"));
        QVERIFY(!fs::exists(folder / "trials/p002_assembly.csv"));
        QCOMPARE(loadDataset(folder).trials[0].phase(Phase::Assembly).channels[0][0], 99.0);
        QCOMPARE(trialSnapshotFile("p001"), std::string("trials/p001.jpg"));
    }

    // A campaign keeps its plan (campaign.json) beside dataset.json: a save must not drop it.
    void topLevelFilesAreCarriedOver() {
        QTemporaryDir dir;
        const fs::path folder = copyOfFixture(dir);
        writeText(folder / "campaign.json", "{\"plan\": []}");
        Dataset d = loadDataset(folder);
        saveDataset(d, folder);
        QCOMPARE(readAll(folder / "campaign.json"), std::string("{\"plan\": []}"));
    }
};

QTEST_APPLESS_MAIN(TestDatasetWrite)
#include "tst_dataset_write.moc"
