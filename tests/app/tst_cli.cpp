// SPDX-License-Identifier: Apache-2.0
// snapid train / identify / evaluate / inspect as a user runs them: files, output, exit codes.
#include "CliRun.h"
#include "SyntheticData.h"

#include "method/Dataset.h"
#include "method/ModelFormat.h"
#include "method/State.h"
#include "method/StatePalette.h"

#include <QFile>
#include <QImage>
#include <QRegularExpression>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <cstdint>
#include <map>
#include <limits>

using namespace snapid;
using namespace snapid::testing;

namespace {

using Run = snapid::testing::CliRun;
using snapid::testing::runSnapid;

} // namespace

class TestCli : public QObject {
    Q_OBJECT
    QTemporaryDir _dir;
    QString _train, _valid, _model;

private slots:
    void initTestCase() {
        QVERIFY(_dir.isValid());
        SyntheticSpec spec;
        spec.trialsPerState = 6;
        spec.amplitudeJitter = {0.4, 0.4, 1.0, 0.01, 0.015, 0.015};
        _train = _dir.filePath("train");
        saveDataset(syntheticDataset(spec), _train.toStdString());
        spec.trialsPerState = 2;
        spec.seed = 99;
        _valid = _dir.filePath("valid");
        Dataset valid = syntheticDataset(spec);
        valid.trials.back().state.reset(); // one unlabelled trial
        saveDataset(valid, _valid.toStdString());
        _model = _dir.filePath("model.json");
    }

    void trainWritesAModelAndPrintsTheTrees() {
        const Run r = runSnapid({"train", _train, "-o", _model, "--threads", "2"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("phase assembly: t_span 2.00 s, 54 trials"));
        QVERIFY(r.out.contains("phase probe_px"));
        QVERIFY(r.out.contains("LOO eq.1"));
        QVERIFY(r.out.contains("trained on 54 trials in"));
        QVERIFY(r.err.contains("training assembly: node 0 done"));
        const Model m = loadModel(_model.toStdString());
        QCOMPARE(int(m.phases.size()), 3);
        QCOMPARE(m.metadata.trialCount, 54);
        QCOMPARE(m.metadata.datasetDigest.size(), size_t(64));
        QVERIFY(m.settings.probeTSpanSeconds.has_value()); // defaulted from the data
        QCOMPARE(*m.settings.probeTSpanSeconds, 1.09); // the 1.10 s probes less one sample period
    }

    void trainJsonIsOneDocument() {
        const Run r = runSnapid({"train", _train, "-o", _dir.filePath("m2.json"), "--json", "--fpca", "discrete",
                              "--fpca-scope", "global", "--components", "3"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QJsonParseError e;
        const QJsonDocument doc = QJsonDocument::fromJson(r.out.toUtf8(), &e);
        QCOMPARE(e.error, QJsonParseError::NoError);
        QCOMPARE(doc.object()["trials"].toInt(), 54);
        QCOMPARE(doc.object()["phases"].toArray().size(), 3);
        const Model m = loadModel(_dir.filePath("m2.json").toStdString());
        QCOMPARE(m.settings.fpca.components, 3);
        QVERIFY(m.settings.scope == FpcaScope::Global);
    }

    void identifyPrintsDecisionsRatesAndConfusion() {
        const Run r = runSnapid({"identify", _model, _valid});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("success rates over 17 labelled trials"));
        QVERIFY(r.out.contains("assembly only:"));
        QVERIFY(r.out.contains("probing after an uncertain assembly:"));
        QVERIFY(r.out.contains("confusion matrix"));
        const Run j = runSnapid({"identify", _model, _valid, "--json", "--policy", "weakest-node-score"});
        QVERIFY2(j.exitCode == 0, qPrintable(j.err));
        const QJsonObject doc = QJsonDocument::fromJson(j.out.toUtf8()).object();
        const QJsonArray trials = doc["trials"].toArray();
        QCOMPARE(trials.size(), 18);
        for (const auto& t : trials) {
            const QJsonObject o = t.toObject();
            QVERIFY(o.contains("id") && o.contains("state") && o.contains("assembly_state") && o.contains("probed"));
            QVERIFY(o["assembly"].toObject()["visits"].toArray().size() >= 1);
        }
        QVERIFY(trials.last().toObject()["true_state"].isNull());
        QCOMPARE(doc["rates"].toObject()["trials"].toInt(), 17);
        QCOMPARE(doc["policy"].toString(), QStringLiteral("weakest-node-score"));
    }

    void evaluatePrintsThePapersTables() {
        const Run r = runSnapid({"evaluate", _train, _valid, "--t-span", "1.9,2.0"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        for (const char* table : {"Table 1", "Table 2", "Table 3", "Table 4", "Table 5"})
            QVERIFY2(r.out.contains(table), table);
        QVERIFY(r.out.contains("t_span 1.90 s"));
        const Run s = runSnapid({"evaluate", _train, _valid, "--sweep", "1.6:2.0:0.2", "--target", "0.5", "--json"});
        QVERIFY2(s.exitCode == 0, qPrintable(s.err));
        const QJsonObject doc = QJsonDocument::fromJson(s.out.toUtf8()).object();
        QCOMPARE(doc["t_spans"].toArray().size(), 3);
        QVERIFY(doc["recommended_t_span_s"].isDouble());
    }

    void inspectSummarisesAndWritesDot() {
        const Run r = runSnapid({"inspect", _model});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("54 labelled trials, sha256"));
        QVERIFY(r.out.contains("phase probe_nx"));
        // The model's walk (settings.search.walk, method.md 10) read back.
        QVERIFY(r.out.contains("walk: by sign where a node's held-out decisions separate it, else by probability"));
        const Run d = runSnapid({"inspect", _model, "--dot"});
        QCOMPARE(d.exitCode, 0);
        QVERIFY(d.out.startsWith("digraph snapid_model {"));
        QVERIFY(d.out.contains("cluster_assembly"));
        QVERIFY(d.out.contains("assembly_0 -> assembly_1"));
    }

    void badUsageExitsTwoWithOneLine() {
        for (const QStringList& args : {QStringList{"train", _train}, QStringList{"train", _train, "-o", "x", "--folds", "one"},
                                        QStringList{"identify", _model}, QStringList{"frobnicate"},
                                        QStringList{"train", _train, "-o", "x", "--fpca", "wavelet"},
                                        QStringList{"identify", _model, _valid, "--bogus"}}) {
            const Run r = runSnapid(args);
            QCOMPARE(r.exitCode, 2);
            QCOMPARE(r.err.trimmed().count('\n'), 0);
            QVERIFY(!r.err.trimmed().isEmpty());
        }
    }

    // Models store 64-bit seeds; --seed once stopped at 1e9 and took -1 as a huge seed.
    void seedAcceptsTheFullUnsigned64BitRange() {
        const QString file = _dir.filePath("m-seed.json");
        const Run r = runSnapid({"train", _train, "-o", file, "--seed", "18446744073709551615"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(loadModel(file.toStdString()).settings.seed, std::numeric_limits<std::uint64_t>::max());
        for (const char* bad : {"-1", "18446744073709551616", "1.5", "1e3", "", "seven"}) {
            const Run b = runSnapid({"train", _train, "-o", _dir.filePath("m-bad.json"), "--seed", bad});
            QCOMPARE(b.exitCode, 2);
            QVERIFY2(b.err.contains(QStringLiteral("option --seed: '%1' is not a whole number in 0..18446744073709551615")
                                        .arg(QString::fromLatin1(bad))),
                     qPrintable(b.err));
        }
        const Run run = runSnapid({"run", "--model", _model, "--offset", "0,0", "--seed", "-3"});
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains("option --seed"), qPrintable(run.err));
    }

    void badDataExitsOneNamingTheFile() {
        const Run r = runSnapid({"identify", _dir.filePath("nope.json"), _valid});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("nope.json"), qPrintable(r.err));
        QFile f(_dir.filePath("broken.json"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"format\": \"snapid-model\", \"schema_version\": 1,\n \"settings\": }");
        f.close();
        const Run b = runSnapid({"inspect", _dir.filePath("broken.json")});
        QCOMPARE(b.exitCode, 1);
        QVERIFY2(b.err.contains("broken.json:2:"), qPrintable(b.err));
        QCOMPARE(b.err.trimmed().count('\n'), 0);
    }

    void demoRunsThePapersExperimentOnTheVirtualCell() {
        const QString out = _dir.filePath("demo");
        const Run r = runSnapid({"demo", "--quick", "--output", out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        for (const char* table : {"Table 1", "Table 2", "Table 3", "Table 4", "Table 5"})
            QVERIFY2(r.out.contains(table), table);
        QVERIFY(r.out.contains("training campaign: 81 trials"));
        QVERIFY(r.out.contains("validation campaign: 17 trials"));
        // The paper's figures stand beside SnapID's.
        QVERIFY(r.out.contains("97.6 %"));
        // What it wrote is real data and a real model.
        const Dataset valid = loadDataset((out + "/valid").toStdString());
        QCOMPARE(int(valid.trials.size()), 17);
        const Model m = loadModel((out + "/model-tspan-2.0.json").toStdString());
        QVERIFY(m.hasProbing());
        // `snapid run` on it: the offsets as the Studio and the docs write them (dθz, °).
        const Run run = runSnapid({"run", "--model", out + "/model-tspan-2.0.json", "--offset", "1.5,-1.5", "--seed", "3"});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QVERIFY2(run.out.contains(QStringLiteral("start pose with offset dx +1.50 mm, dθz -1.50°")), qPrintable(run.out));
        QVERIFY2(QRegularExpression(QStringLiteral("\\noutcome: .* \\(final offset dx [-+]\\d\\.\\d\\d mm, dθz [-+]\\d\\.\\d\\d°\\)\\n"))
                     .match(run.out).hasMatch(), qPrintable(run.out));
        QVERIFY2(!run.out.contains(QLatin1String("dtheta_z")) && !run.out.contains(QLatin1String(" deg")), qPrintable(run.out));
    }

    void plotWritesFiguresWithDecisionRegions() {
        const QString profiles = _dir.filePath("profiles.png");
        const Run p = runSnapid({"plot", "profiles", _train, "-o", profiles, "--channels", "fz,tz", "--t-span", "2"});
        QVERIFY2(p.exitCode == 0, qPrintable(p.err));
        const QImage pi(profiles);
        QCOMPARE(pi.width(), 2 * 520);
        // The states in the palette the Studio uses (snapid::stateRgb): each state's colour is
        // drawn (curves, legend discs) and nothing is pure black (no state is).
        std::map<int, int> pixelsOfState;
        int black = 0;
        for (int y = 0; y < pi.height(); ++y)
            for (int x = 0; x < pi.width(); ++x) {
                const QColor c = pi.pixelColor(x, y);
                black += c.red() == 0 && c.green() == 0 && c.blue() == 0;
                for (int st = 1; st <= kStateCount; ++st) {
                    const Rgb rgb = stateRgb(st);
                    pixelsOfState[st] += c.red() == rgb.r && c.green() == rgb.g && c.blue() == rgb.b;
                }
            }
        for (int st = 1; st <= kStateCount; ++st)
            QVERIFY2(pixelsOfState[st] > 20, qPrintable(QString("state %1: %2 pixels").arg(st).arg(pixelsOfState[st])));
        QCOMPARE(black, 0);
        const QString scores = _dir.filePath("scores.png");
        const Run s = runSnapid({"plot", "scores", _model, _train, "-o", scores, "--node", "0"});
        QVERIFY2(s.exitCode == 0, qPrintable(s.err));
        const QImage si(scores);
        QVERIFY(!si.isNull());
        // The panel of the split component is shaded on both sides of the boundary: count
        // blue-ish (positive side) and orange-ish (negative side) pixels over the whole figure.
        int blue = 0, orange = 0;
        for (int y = 0; y < si.height(); y += 2)
            for (int x = 0; x < si.width(); x += 2) {
                const QColor c = si.pixelColor(x, y);
                if (c.blue() > c.red() + 25 && c.blue() > 200) ++blue;
                if (c.red() > c.blue() + 25 && c.red() > 230 && c.green() > 180) ++orange;
            }
        QVERIFY2(blue > 500 && orange > 500, qPrintable(QString("blue %1, orange %2").arg(blue).arg(orange)));
        QCOMPARE(runSnapid({"plot", "scores", _model, _train, "-o", scores, "--node", "99"}).exitCode, 2);
    }

    void suggestProposesOffsetsAsAPlan() {
        // The training data with offsets that follow each state's signs.
        Dataset withOffsets = loadDataset(_train.toStdString());
        int k = 0;
        for (Trial& t : withOffsets.trials) {
            const double step = 0.5 * (1 + k++ % 3);
            t.offset = Offset{stateDxSign(*t.state) * step, stateDthetaSign(*t.state) * step};
        }
        const QString folder = _dir.filePath("train-offsets");
        saveDataset(withOffsets, folder.toStdString());
        const QString plan = _dir.filePath("more.csv");
        const Run r = runSnapid({"suggest", _model, folder, "--count", "5", "--output", plan});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("dx_mm  dtheta_z_deg  score  why"));
        QFile csv(plan);
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(csv.readAll()).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.value(1), QStringLiteral("dx_mm,dtheta_z_deg"));
        QVERIFY(lines.size() >= 3 && lines.size() <= 7); // comment, header, 1..5 offsets
        QVERIFY(r.out.contains(QString("%1 offsets written to").arg(lines.size() - 2)));
        // Without offsets there is nothing to place: exit 1, saying why.
        for (Trial& t : withOffsets.trials) t.offset.reset();
        const QString noOffsets = _dir.filePath("train-no-offsets");
        saveDataset(withOffsets, noOffsets.toStdString());
        const Run none = runSnapid({"suggest", _model, noOffsets});
        QVERIFY2(none.exitCode == 1, qPrintable(none.out + none.err));
        QVERIFY2(none.err.contains("no labelled trial with an offset"), qPrintable(none.err));
    }

    void helpAndVersion() {
        QCOMPARE(runSnapid({"--version"}).out.left(7), QStringLiteral("snapid "));
        for (const char* cmd : {"train", "identify", "evaluate", "inspect", "demo", "plot"}) {
            const Run r = runSnapid({cmd, "--help"});
            QCOMPARE(r.exitCode, 0);
            QVERIFY(r.out.startsWith(QStringLiteral("Usage: snapid ") + cmd));
        }
        QCOMPARE(runSnapid({"--help"}).exitCode, 0);
    }

    // issue 17: --range-x 1e12 --step-x 0.5 cast the grid size to int (undefined; it planned 9
    // trials at x = 1,073,741,824 mm). Oversized grids, random plans and campaigns are bad usage,
    // refused before the folder is created or a trial runs; so is an oversized suggestion grid.
    void oversizedPlansAreBadUsageBeforeAnythingRuns() {
        const QString folder = _dir.filePath("huge");
        for (const QStringList& plan : {QStringList{"--range-x", "1e12", "--step-x", "0.5"},
                                        QStringList{"--range-theta", "1e308", "--step-theta", "1e-300"},
                                        QStringList{"--step-x", "1e-9"},
                                        QStringList{"--plan", "random", "--count", "2000000"},
                                        QStringList{"--repeats", "100000"}}) {
            const Run r = runSnapid(QStringList{"simulate", "-o", folder} + plan);
            QVERIFY2(r.exitCode == 2, qPrintable(plan.join(' ') + ": " + r.err));
            QVERIFY2(r.err.contains("more than 100000") || r.err.contains("must be"), qPrintable(r.err));
            QVERIFY(!QFileInfo::exists(folder));
        }
        const Run s = runSnapid({"suggest", _model, _train, "--range-x", "1e12"});
        QVERIFY2(s.exitCode == 2 && s.err.contains("more than 2001 candidates"), qPrintable(s.err));
    }

    // issue 17: a dataset.json with a key nested 1,000,000 levels deep made 'snapid train' die with
    // SIGSEGV (exit 139); now a data error (exit 1) names the file and the position.
    void deeplyNestedDatasetIsADataError() {
        const QString folder = _dir.filePath("deep");
        QVERIFY(QDir().mkpath(folder));
        QFile file(folder + "/dataset.json");
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(R"({"format":"snapid-dataset","version":1,"x":)" + QByteArray(1000000, '[') +
                   QByteArray(1000000, ']') + R"(,"trials":[]})");
        file.close();
        const Run r = runSnapid({"train", folder, "-o", _dir.filePath("deep-model.json")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("dataset.json:1:107: JSON nesting deeper than 64 levels"), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
