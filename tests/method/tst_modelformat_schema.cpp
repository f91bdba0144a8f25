// SPDX-License-Identifier: Apache-2.0
// The model file's schemas: a schema 1 file (t_span in every phase) loads and is saved as schema 2
// with t_span once, in the settings; a model whose phase disagrees with its settings is not saved;
// a newer schema is refused saying to update SnapID.
#include "ModelFormatFixtures.h"

#include <QTest>

#include <optional>

using namespace snapid;
using namespace snapid::modelformat_test;
using nlohmann::json;

class TestModelFormatSchema : public QObject {
    Q_OBJECT
private slots:
    void schema1FilesLoadAndAreSavedWithOneTSpan() {
        // A model file an earlier SnapID wrote (schema 1; the fuzz corpus' seed): t_span in the
        // settings and in every phase.
        const std::string old = std::string(SNAPID_TEST_DATA) + "/model_schema1.json";
        const json oldDocument = json::parse(readAll(old));
        QCOMPARE(oldDocument["schema_version"].get<int>(), 1);
        const Model model = loadModel(old);
        QCOMPARE(model.schemaVersion, 1);
        QCOMPARE(model.phases.size(), size_t(3));
        for (size_t i = 0; i < 3; ++i)
            QCOMPARE(model.phases[i].tSpanSeconds, oldDocument["phases"][i]["t_span_s"].get<double>());
        // Saved again, it is schema 2 with t_span once, in the settings, and reads back the same.
        const json saved = modelToJson(model);
        QCOMPARE(saved["schema_version"].get<int>(), 2);
        QCOMPARE(saved["settings"]["t_span_s"].get<double>(), oldDocument["settings"]["t_span_s"].get<double>());
        QCOMPARE(saved["settings"]["probe_t_span_s"].get<double>(), oldDocument["settings"]["probe_t_span_s"].get<double>());
        for (const json& phase : saved["phases"]) QVERIFY(!phase.contains("t_span_s"));
        const Model reread = modelFromJson(saved, "saved");
        for (size_t i = 0; i < 3; ++i) QCOMPARE(reread.phases[i].tSpanSeconds, model.phases[i].tSpanSeconds);
        QCOMPARE(modelToJson(reread).dump(), saved.dump());

        // A schema 1 file that left probe_t_span_s to the data takes it from its probing phases.
        json leftToData = oldDocument;
        leftToData["settings"]["probe_t_span_s"] = nullptr;
        const Model filled = modelFromJson(leftToData, "old.json");
        QCOMPARE(filled.settings.probeTSpanSeconds, std::optional<double>(oldDocument["phases"][1]["t_span_s"].get<double>()));
        QCOMPARE(modelToJson(filled).dump(), saved.dump());
    }

    void aPhaseWhoseTSpanDiffersFromItsSettingsIsNotSaved() {
        Model model = makeModel();
        model.phases[1].tSpanSeconds = 1.25;
        const std::string message = dataErrorOf([&] { modelToJson(model); });
        QCOMPARE(QString::fromStdString(message),
                 QStringLiteral("model: phases[1] (probe_px): t_span 1.25 s differs from settings.probe_t_span_s "
                                "1.1 s; a model stores t_span once, in its settings"));
        // Left to the data, the probing t_span is the phases' own.
        model = makeModel();
        model.settings.probeTSpanSeconds.reset();
        QCOMPARE(modelToJson(model)["settings"]["probe_t_span_s"].get<double>(), 1.1);
    }

    void newerSchemaIsRefused() {
        json document = modelToJson(makeModel());
        document["schema_version"] = kModelSchemaVersion + 1;
        const std::string message = dataErrorOf([&] { modelFromJson(document, "model.json"); });
        QCOMPARE(QString::fromStdString(message),
                 QStringLiteral("model.json: schema_version: schema 3 is newer than schema 2, the "
                                "newest this SnapID reads: update SnapID to load this model"));
    }
};

QTEST_APPLESS_MAIN(TestModelFormatSchema)
#include "tst_modelformat_schema.moc"
