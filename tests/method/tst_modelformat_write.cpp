// SPDX-License-Identifier: Apache-2.0
// Writing the model file: a save and load give back the model bit for bit (a large one too) and
// a second save the same bytes, the loaded model keeps what its readers use, and a model with a
// non-finite value is not saved at all.
#include "ModelFormatFixtures.h"

#include <QTemporaryDir>
#include <QTest>

#include <filesystem>

using namespace snapid;
using namespace snapid::modelformat_test;

class TestModelFormatWrite : public QObject {
    Q_OBJECT
private slots:
    void roundTripIsExact() {
        const Model model = makeModel();
        QTemporaryDir dir;
        const std::string first = dir.filePath("first.json").toStdString();
        const std::string second = dir.filePath("second.json").toStdString();
        saveModel(model, first);
        const Model loaded = loadModel(first);
        const std::string diff = difference(model, loaded);
        QVERIFY2(diff.empty(), diff.c_str());
        saveModel(loaded, second);
        QCOMPARE(readAll(second), readAll(first));
        QVERIFY(modelToJson(loaded) == modelToJson(model));
    }

    void loadedModelKeepsTheDetailsReadersUse() {
        QTemporaryDir dir;
        const std::string file = dir.filePath("m.json").toStdString();
        saveModel(makeModel(), file);
        const Model m = loadModel(file);
        QVERIFY(m.hasProbing());
        QCOMPARE(m.settings.seed, std::numeric_limits<std::uint64_t>::max());
        QCOMPARE(m.phases[0].tree.nodes[0].fpca->mean[2], std::numeric_limits<double>::denorm_min());
        QVERIFY(std::signbit(m.phases[0].tree.nodes[0].fpca->mean[4]));
        // Global scope: the node reads the phase's fit of its component; the override its own.
        const PhaseModel& px = *m.phase(Phase::ProbePx);
        QCOMPARE(&px.fpcaOf(px.tree.nodes[0]), &*px.globalFpca[2]);
        QCOMPARE(px.fpcaOf(px.tree.nodes[2]).componentCount(), 3);
        QCOMPARE(px.tree.nodes[2].classifier.svm.supportVectors.rows(), Eigen::Index(0));
        QCOMPARE(px.tree.nodes[2].classifier.svm.supportVectors.cols(), Eigen::Index(3));
        // The file carries the component label for readers and is laid out one key per line.
        const std::string text = readAll(file);
        QVERIFY(text.starts_with("{\n \"format\": \"snapid-model\",\n"));
        QVERIFY(text.find("\"component_label\": \"Fz\"") != std::string::npos);
    }

    // A model of the size the online path loads (its load time is measured by bench_method's
    // BM_LoadModel, not asserted here) round-trips exactly.
    void largeModelRoundTrips() {
        const Model model = makeLargeModel();
        QCOMPARE(model.phases[0].tree.nodes.size(), size_t(17));
        QTemporaryDir dir;
        const std::string file = dir.filePath("large.json").toStdString();
        saveModel(model, file);
        const Model loaded = loadModel(file);
        const std::string diff = difference(model, loaded);
        QVERIFY2(diff.empty(), diff.c_str());
    }

    void nonFiniteValuesAreNotSaved() {
        QTemporaryDir dir;
        const std::string file = dir.filePath("nan.json").toStdString();
        Model model = makeModel();
        model.phases[2].globalFpca[4]->eigenvalues[1] = std::numeric_limits<double>::quiet_NaN();
        const std::string nanMessage = dataErrorOf([&] { saveModel(model, file); });
        QCOMPARE(nanMessage, file + ": not saved: phases[2].global_fpca[4].eigenvalues[1]: expected a "
                                    "finite number, got nan");
        model = makeModel();
        model.phases[1].tree.nodes[0].classifier.svm.rho = -std::numeric_limits<double>::infinity();
        const std::string infMessage = dataErrorOf([&] { saveModel(model, file); });
        QCOMPARE(infMessage, file + ": not saved: phases[1].tree.nodes[0].classifier.svm.rho: "
                                    "expected a finite number, got -inf");
        QVERIFY(!std::filesystem::exists(file));
    }
};

QTEST_APPLESS_MAIN(TestModelFormatWrite)
#include "tst_modelformat_write.moc"
