// SPDX-License-Identifier: Apache-2.0
// Reading the dataset folder format (docs/formats.md, "Dataset folder"): the fixture's every value and
// what the format allows in a phase CSV.
#include "DatasetFixtures.h"

using namespace snapid;
using namespace snapid::dataset_test;

class TestDatasetRead : public QObject {
    Q_OBJECT
private slots:
    void readsTheFixture() {
        const Dataset d = loadDataset(kGoodFixture);
        QCOMPARE(d.name, std::string("4-snap box, fixture A"));
        QCOMPARE(d.created, std::string("2026-12-14T10:00:00Z"));
        QCOMPARE(d.sampleRateHz, 100.0);
        QCOMPARE(d.frame, std::string("sensor"));
        QCOMPARE(d.trials.size(), size_t(3));

        const Trial& p001 = *d.findTrial("p001");
        QVERIFY(p001.offset.has_value());
        QCOMPARE(p001.offset->dx_mm, 0.5);
        QCOMPARE(p001.offset->dtheta_z_deg, -0.25);
        QCOMPARE(p001.state, std::optional<int>(1));
        QCOMPARE(p001.outcome, std::optional<std::string>("success"));
        QCOMPARE(p001.phases.size(), size_t(3));
        const Profile& assembly = p001.phase(Phase::Assembly); // comments before and inside, blank end
        QCOMPARE(assembly.size(), size_t(4));
        QCOMPARE(assembly.t[2], 0.021);
        QCOMPARE(assembly.channels[2][1], 0.95);
        QCOMPARE(assembly.channels[0][3], 0.2);
        QCOMPARE(assembly.channels[5][3], 0.0002);
        const Profile& px = p001.phase(Phase::ProbePx); // BOM, spaced header, CRLF
        QCOMPARE(px.size(), size_t(3));
        QCOMPARE(px.t[1], 0.0125);
        QCOMPARE(px.channels[5][2], -0.001);
        const Profile& nx = p001.phase(Phase::ProbeNx); // exponents, '+', tabs, -0
        QCOMPARE(nx.t[1], 0.005);
        QCOMPARE(nx.channels[0][0], -1.5);
        QCOMPARE(nx.channels[1][0], 0.5);
        QCOMPARE(nx.channels[2][0], 0.001);
        QCOMPARE(nx.channels[3][0], -25.0);
        QVERIFY(std::signbit(nx.channels[5][0]));
        QCOMPARE(nx.channels[4][1], 1e-300);

        const Trial& p002 = d.trials[1];
        QCOMPARE(p002.state, std::optional<int>(3));
        QCOMPARE(p002.offset->dtheta_z_deg, 0.0);
        QVERIFY(!p002.hasPhase(Phase::ProbePx));
        QVERIFY_THROWS_EXCEPTION(std::out_of_range, p002.phase(Phase::ProbeNx));

        const Trial& u7 = d.trials[2]; // unlabelled: no offset, state or outcome
        QCOMPARE(u7.id, std::string("u.7-x_1"));
        QVERIFY(!u7.offset && !u7.state && !u7.outcome);
        QCOMPARE(u7.phaseFiles.at(Phase::Assembly), std::string("other/u7.csv"));
        QCOMPARE(u7.phase(Phase::Assembly).channels[2][1], 31.0);
        COMPARE_JSON(u7.raw["camera"]["exposure_ms"], json(4));
        COMPARE_JSON(d.raw["operator"]["name"], json("R. Tester"));
        QVERIFY(d.findTrial("p999") == nullptr);
    }

    void toleratesWhatTheFormatAllows_data() {
        QTest::addColumn<QByteArray>("csv");
        QTest::newRow("plain") << QByteArray("t,fx,fy,fz,tx,ty,tz\n0,1,2,3,4,5,6\n0.5,7,8,9,10,11,12\n");
        QTest::newRow("no final newline") << QByteArray("t,fx,fy,fz,tx,ty,tz\n0,1,2,3,4,5,6\n0.5,7,8,9,10,11,12");
        QTest::newRow("UTF-8 BOM") << QByteArray("\xEF\xBB\xBFt,fx,fy,fz,tx,ty,tz\n0,1,2,3,4,5,6\n0.5,7,8,9,10,11,12\n");
        QTest::newRow("spaces around the header") << QByteArray("  t , fx , fy , fz , tx , ty , tz  \n0,1,2,3,4,5,6\n0.5,7,8,9,10,11,12\n");
        QTest::newRow("CRLF") << QByteArray("t,fx,fy,fz,tx,ty,tz\r\n0,1,2,3,4,5,6\r\n0.5,7,8,9,10,11,12\r\n");
        QTest::newRow("comments everywhere")
            << QByteArray("# a\n#b\nt,fx,fy,fz,tx,ty,tz\n# c\n0,1,2,3,4,5,6\n  # d\n0.5,7,8,9,10,11,12\n# e\n");
        QTest::newRow("blank lines before the header") << QByteArray("\n# exported\n\nt,fx,fy,fz,tx,ty,tz\n0,1,2,3,4,5,6\n0.5,7,8,9,10,11,12\n");
        QTest::newRow("trailing blank lines") << QByteArray("t,fx,fy,fz,tx,ty,tz\n0,1,2,3,4,5,6\n0.5,7,8,9,10,11,12\n\n \n\t\r\n\n");
        QTest::newRow("trailing blank then comment") << QByteArray("t,fx,fy,fz,tx,ty,tz\n0,1,2,3,4,5,6\n0.5,7,8,9,10,11,12\n\n# end\n");
        QTest::newRow("other number spellings")
            << QByteArray("t,fx,fy,fz,tx,ty,tz\n0.0e0,1.000,+2,3E0,4.,.5e1,6\n5e-1, 7 ,\t8\t,0.9e1,1e1,11.0,+12.e0\n");
    }

    void toleratesWhatTheFormatAllows() {
        QFETCH(QByteArray, csv);
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "x.csv";
        writeText(file, csv.toStdString());
        const Profile p = readPhaseCsv(file);
        QCOMPARE(p.size(), size_t(2));
        QCOMPARE(p.t[0], 0.0);
        QCOMPARE(p.t[1], 0.5);
        for (int c = 0; c < kChannelCount; ++c) {
            QCOMPARE(p.channels[size_t(c)][0], double(c + 1));
            QCOMPARE(p.channels[size_t(c)][1], double(c + 7));
        }
    }
};

QTEST_APPLESS_MAIN(TestDatasetRead)
#include "tst_dataset_read.moc"
