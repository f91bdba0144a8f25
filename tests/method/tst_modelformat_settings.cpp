// SPDX-License-Identifier: Apache-2.0
// The "settings" of a model file (and of a project's settings): one writer and one reader, each
// refusal at the setting's path in the words of its description.
#include "method/Error.h"
#include "method/ModelFormat.h"
#include "method/TrainingSettingSpecs.h"

#include <QTest>

#include <cmath>
#include <cstdint>
#include <limits>

using namespace snapid;
using nlohmann::json;

class TestModelFormatSettings : public QObject {
    Q_OBJECT
private slots:
    // One writer and one reader of the "settings" keys, for model files and project settings.
    void trainingSettingsRoundTripAndNameTheirPath() {
        TrainingSettings s;
        s.tSpanSeconds = 1.85;
        s.probeTSpanSeconds = 1.05;
        s.fpca.method = FpcaMethod::Discrete;
        s.fpca.components = 3;
        s.scope = FpcaScope::Global;
        s.selection = Selection::LeaveOneOut;
        s.folds = 7;
        s.seed = std::numeric_limits<std::uint64_t>::max();
        s.svm.C = 4.0;
        s.svm.gridGamma = {0.1, 0.2};
        const json j = trainingSettingsJson(s);
        Model model;
        model.settings = s;
        QVERIFY(j == modelToJson(model).at("settings"));
        const TrainingSettings back = trainingSettingsFromJson(j, "project.json", "training");
        QVERIFY(trainingSettingsJson(back) == j);
        QCOMPARE(back.seed, s.seed);
        json bad = j;
        bad["folds"] = 1;
        try {
            trainingSettingsFromJson(bad, "project.json", "training");
            QFAIL("expected a DataError");
        } catch (const DataError& e) {
            QCOMPARE(QString::fromUtf8(e.what()), QStringLiteral("project.json: training.folds: expected an integer >= 2, got 1"));
        }
    }

    // Each numeric setting's description is the reader's rule: the default lies in its range, the
    // first value outside it is refused with the description's wording at the setting's path.
    void everySettingDescriptionIsTheReadersRule() {
        const TrainingSettings defaults;
        for (const TrainingSettingSpec& spec : trainingSettingSpecs()) {
            const SettingInfo& info = spec.info;
            if (const auto fallback = spec.fallback())
                QVERIFY2(settingProblem(info, *fallback).empty(), info.key);
            QVERIFY2(std::isfinite(info.range.min), info.key); // every setting here has a lower bound
            const double outside = info.range.minOpen ? info.range.min : info.range.min - 1.0;
            json j = trainingSettingsJson(defaults);
            const std::string key = info.key;
            const size_t dot = key.find('.');
            json& target = dot == std::string::npos ? j[key] : j[key.substr(0, dot)][key.substr(dot + 1)];
            if (info.integer) target = static_cast<int>(outside);
            else target = outside;
            const std::string expected = "m.json: settings." + key + ": expected " +
                                         rangeRequirement(info.range, info.integer) + ", got " +
                                         shortNumberText(outside);
            try {
                trainingSettingsFromJson(j, "m.json");
                QFAIL(("accepted " + key).c_str());
            } catch (const DataError& e) {
                QCOMPARE(QString::fromUtf8(e.what()), QString::fromStdString(expected));
            }
            QVERIFY2(!settingProblem(info, outside).empty(), info.key);
        }
        const std::string help = settingHelp(trainingSettingSpec("t_span_s").info, 2.0);
        QVERIFY2(help.ends_with("after contact (> 0 s, default 2 s)"), help.c_str());
    }
};

QTEST_APPLESS_MAIN(TestModelFormatSettings)
#include "tst_modelformat_settings.moc"
