// SPDX-License-Identifier: Apache-2.0
// Part description: the cantilever equations of the reference and the loader's validation.
#include "cell/CantileverSnapFit.h"
#include "cell/PartDescription.h"
#include "method/Error.h"

#include <QTest>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <fstream>

using namespace snapid::cell;

namespace {

const std::filesystem::path kDefaultPart = std::filesystem::path(SNAPID_RESOURCES_DIR) / "parts" / "four-hook-box.json";

// Writes `doc` to a temporary file and returns the DataError message of loading it ("" if none).
QString loadError(const nlohmann::json& doc, const std::string& fileName) {
    const auto file = std::filesystem::temp_directory_path() / fileName;
    std::ofstream(file) << doc.dump(2);
    try {
        loadPartDescription(file);
    } catch (const snapid::DataError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

nlohmann::json defaultDocument() { return partDescriptionJson(PartDescription::fourHookBox()); }

} // namespace

class TestCellPart : public QObject {
    Q_OBJECT
private slots:
    // docs/virtual-cell.md, Cantilever equations: ABS 2 GPa, b 5, h 1.5, L 10 mm -> k = 8.4 N/mm, eps 1.8 % at y 0.8.
    void cantileverStiffnessAndStrainMatchTheReference() {
        QCOMPARE(cantileverStiffness_N_per_mm(2000.0, 5.0, 1.5, 10.0), 2000.0 * 5.0 * 3.375 / 4000.0);
        QVERIFY(std::abs(cantileverStiffness_N_per_mm(2000.0, 5.0, 1.5, 10.0) - 8.4375) < 1e-12);
        QVERIFY(std::abs(cantileverRootStrain(1.5, 0.8, 10.0) - 0.018) < 1e-12);
    }
    // §1.4 and §1.7: W/P = (mu + tan a)/(1 - mu tan a): 1.51 at mu 0.5, 1.06 at mu 0.3 (a = 30 deg);
    // the ntelab example P 10 N, mu 0.4, a 30 deg gives W = 12.7 N.
    void matingForceRatioMatchesTheReference() {
        QVERIFY(std::abs(matingForceRatio(0.5, 30.0) - 1.5147) < 1e-3);
        QVERIFY(std::abs(matingForceRatio(0.3, 30.0) - 1.0609) < 1e-3);
        QVERIFY(std::abs(10.0 * matingForceRatio(0.4, 30.0) - 12.7) < 0.05);
        QVERIFY(std::isinf(matingForceRatio(0.6, 60.0))); // mu tan a = 1.04: self-locking
        // the general form reduces to it when inserting against a resisting face
        QVERIFY(std::abs(axialForceRatio(0.5, 30.0 * std::numbers::pi / 180.0, +1, 1.0) - matingForceRatio(0.5, 30.0)) < 1e-12);
        // sliding off the return face pulls the part in: W'/P = -tan(a' - rho) < 0 for a' > rho
        QVERIFY(std::abs(axialForceRatio(0.5, 60.0 * std::numbers::pi / 180.0, -1, 1.0) + std::tan((60.0 - 26.565) * std::numbers::pi / 180.0)) < 1e-3);
    }
    void defaultPartIsTheResourceFile() {
        const PartDescription loaded = loadPartDescription(kDefaultPart);
        QCOMPARE(QString::fromStdString(partDescriptionJson(loaded).dump()),
                 QString::fromStdString(defaultDocument().dump()));
        QCOMPARE(int(loaded.hooks.size()), 4);
        // four hooks x 6.75 N x 1.51 = 40.9 N for the whole part (docs/virtual-cell.md)
        QVERIFY(std::abs(loaded.nominalPeakMatingForce_N() - 40.9) < 0.2);
        QVERIFY(loaded.hookRootStrainAtUndercut() < loaded.material.permissibleStrain);
    }
    void missingFieldIsNamedWithTheFile() {
        nlohmann::json doc = defaultDocument();
        doc["hook"].erase("undercut_mm");
        const QString message = loadError(doc, "snapid_part_missing.json");
        QVERIFY2(message.contains("hook.undercut_mm") && message.contains("hook.undercut_mm: missing") &&
                     message.contains("snapid_part_missing.json"),
                 qPrintable(message));
    }
    void outOfRangeFieldIsNamed() {
        nlohmann::json doc = defaultDocument();
        doc["material"]["modulus_GPa"] = -2.0;
        QVERIFY(loadError(doc, "snapid_part_range.json").contains("material.modulus_GPa: must be > 0"));
        doc = defaultDocument();
        doc["hook"]["entranceAngle_deg"] = 95.0;
        QVERIFY(loadError(doc, "snapid_part_angle.json").contains("hook.entranceAngle_deg"));
        doc = defaultDocument();
        doc["hooks"][2]["x_mm"] = "far";
        QVERIFY(loadError(doc, "snapid_part_type.json").contains("hooks[2].x_mm: expected a number, got \"far\""));
        doc = defaultDocument();
        doc["hooks"][1]["name"] = doc["hooks"][0]["name"];
        QVERIFY(loadError(doc, "snapid_part_dup.json").contains("hooks[1].name: duplicate"));
        doc = defaultDocument();
        doc["version"] = 2;
        QVERIFY(loadError(doc, "snapid_part_version.json").contains("snapid_part_version.json: version: only version 1 is known, got 2"));
    }
    void inconsistentGeometryIsRefused() {
        nlohmann::json doc = defaultDocument();
        doc["body"]["seatDepth_mm"] = 2.0; // seats before the catches pass the lip
        QVERIFY(loadError(doc, "snapid_part_seat.json").contains("body.seatDepth_mm"));
        doc = defaultDocument();
        doc["material"]["friction"] = 1.2; // mu tan 45 >= 1 on the chamfers
        QVERIFY(!loadError(doc, "snapid_part_lock.json").isEmpty());
    }
    void notJsonIsReported() {
        const auto file = std::filesystem::temp_directory_path() / "snapid_part_broken.json";
        std::ofstream(file) << "{ \"format\": ";
        QVERIFY_THROWS_EXCEPTION(snapid::DataError, loadPartDescription(file));
    }

    // The fuzz regression input nesting one level past the limit: refused naming file and position.
    void deepNestingIsRefusedNamingTheFile() {
        const std::string file = SNAPID_FUZZ_REGRESSIONS "/json/deep-65.json";
        try {
            loadPartDescription(file);
            QFAIL("loaded");
        } catch (const snapid::DataError& e) {
            QCOMPARE(std::string(e.what()), file + ":1:82: JSON nesting deeper than 64 levels");
        }
    }
};

QTEST_APPLESS_MAIN(TestCellPart)
#include "tst_cell_part.moc"
