// SPDX-License-Identifier: Apache-2.0
// The dataset digest: the pinned value of an independent reference, blind to layout and formatting,
// sensitive to every change of content.
#include "DatasetFixtures.h"

#include <functional>

using namespace snapid;
using namespace snapid::dataset_test;

class TestDatasetDigest : public QObject {
    Q_OBJECT
private slots:
    void digestMatchesTheIndependentReference() {
        QCOMPARE(QString::fromStdString(datasetDigest(loadDataset(kGoodFixture))), QString(kGoodFixtureDigest));
    }

    void digestIgnoresLayoutAndFormatting() {
        // The fixture rewritten by hand: other file names, number spellings, key order, comments.
        QTemporaryDir dir;
        const fs::path folder = copyOfFixture(dir, "reformatted");
        json doc = json::parse(readAll(folder / "dataset.json"));
        doc["name"] = "another name";
        doc["created"] = "2030-01-01T00:00:00Z";
        doc["trials"][1]["phases"]["assembly"] = "elsewhere/second.csv";
        doc["trials"][1]["comment"] = "unknown keys do not count";
        writeText(folder / "dataset.json", doc.dump(7));
        fs::remove(folder / "trials/p002_assembly.csv");
        writeText(folder / "elsewhere/second.csv",
                  "\xEF\xBB\xBF# same numbers, other spelling\r\nt , fx,fy,fz,tx,ty,tz\r\n"
                  "0.000,1e-1,0.20,3e-1,4e-3,0.0050,6E-3\r\n1.0e-2,0.2,0.3,0.4,0.005,0.006,0.007\r\n"
                  "0.020,.3,.4,.5,.006,.007,.008\r\n\r\n");
        QCOMPARE(QString::fromStdString(datasetDigest(loadDataset(folder))), QString(kGoodFixtureDigest));

        // The same data saved by us (shortest numbers, default names) digests the same too.
        const fs::path saved = fs::path(dir.path().toStdString()) / "saved";
        saveDataset(loadDataset(folder), saved);
        QCOMPARE(QString::fromStdString(datasetDigest(loadDataset(saved))), QString(kGoodFixtureDigest));
    }

    void digestSeesEveryChange() {
        const Dataset base = loadDataset(kGoodFixture);
        const std::string digest = datasetDigest(base);
        const std::vector<std::function<void(Dataset&)>> changes = {
            [](Dataset& d) { auto& v = d.trials[2].phases[Phase::Assembly].channels[5][1]; v = std::nextafter(v, 10.0); },
            [](Dataset& d) { auto& v = d.trials[0].phases[Phase::ProbeNx].t[1]; v = std::nextafter(v, 1.0); },
            [](Dataset& d) { d.trials[1].state = 2; },
            [](Dataset& d) { d.trials[1].state.reset(); },
            [](Dataset& d) { d.trials[0].outcome = "failure"; },
            [](Dataset& d) { d.trials[0].offset->dx_mm = 0.5000000000000001; },
            [](Dataset& d) { d.trials[2].offset = Offset{0.0, 0.0}; },
            [](Dataset& d) { d.trials[2].id = "u.7-x_2"; },
            [](Dataset& d) { d.trials[0].phases.erase(Phase::ProbePx); },
            [](Dataset& d) { std::swap(d.trials[0], d.trials[1]); },
            [](Dataset& d) { d.trials.pop_back(); },
            [](Dataset& d) { d.trials[1].phases[Phase::ProbePx] = d.trials[1].phases[Phase::Assembly]; },
        };
        for (size_t i = 0; i < changes.size(); ++i) {
            Dataset changed = base;
            changes[i](changed);
            QVERIFY2(datasetDigest(changed) != digest, qPrintable(QString("change %1").arg(i)));
        }
        // Names, dates, raw keys and file names are not content.
        Dataset same = base;
        same.name = "x";
        same.raw["extra"] = 1;
        same.trials[0].phaseFiles[Phase::Assembly] = "x.csv";
        same.trials[0].phases[Phase::ProbeNx].channels[5][0] = 0.0; // was -0
        QCOMPARE(datasetDigest(same), digest);
    }
};

QTEST_APPLESS_MAIN(TestDatasetDigest)
#include "tst_dataset_digest.moc"
