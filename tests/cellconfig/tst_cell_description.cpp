// SPDX-License-Identifier: Apache-2.0
// Cell description files: defaults, the shipped examples, round trip, and an error naming the
// file and field for each kind of mistake.
#include "cellconfig/CellDescription.h"
#include "method/Error.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

using namespace snapid::cell;

namespace {

std::filesystem::path writeFile(const QTemporaryDir& dir, const std::string& name, const std::string& text) {
    const std::filesystem::path file = std::filesystem::path(dir.path().toStdString()) / name;
    std::ofstream(file) << text;
    return file;
}

QString loadError(const std::string& text) {
    QTemporaryDir dir;
    const auto file = writeFile(dir, "cell.json", text);
    try {
        loadCellDescription(file);
    } catch (const snapid::DataError& e) {
        const QString message = QString::fromStdString(e.what());
        return message.mid(message.indexOf("cell.json"));
    }
    return {};
}

const std::string kHead = R"({"format": "snapid-cell", "version": 1, )";

} // namespace

class TestCellDescription : public QObject {
    Q_OBJECT
private slots:
    void virtualIsTheDefault() {
        const CellDescription cell = cellDescriptionFromArgument("virtual");
        QCOMPARE(cell.kind, CellKind::Virtual);
        QCOMPARE(cell.safety.abortForce_N, virtualCellSafetyLimits().abortForce_N);
        QVERIFY(cell.file.empty());
    }

    void shippedExamplesLoad() {
        const std::filesystem::path dir = SNAPID_RESOURCES_DIR "/cells";
        QCOMPARE(loadCellDescription(dir / "virtual.json").kind, CellKind::Virtual);

        const CellDescription emulated = loadCellDescription(dir / "emulated.json");
        QCOMPARE(emulated.kind, CellKind::Ur3);
        QCOMPARE(emulated.robot.host, std::string("127.0.0.1"));
        QCOMPARE(emulated.sensor.link, SensorLink::Urcap);
        QCOMPARE(emulated.safety.abortForce_N, 200.0); // the virtual cell's physics: its abort limits
        QCOMPARE(emulated.safety.maxInsertionSpeed_mm_s, SafetyLimits{}.maxInsertionSpeed_mm_s); // else real-cell ones

        const CellDescription lab = loadCellDescription(dir / "ur3-ft300-serial.json");
        QCOMPARE(lab.sensor.link, SensorLink::Serial);
        QCOMPARE(lab.sensor.serialPort, std::string("/dev/ttyUSB0"));
        QCOMPARE(lab.procedure.forceLimit_N, 50.0);
        QCOMPARE(lab.procedure.probeSpeed_mm_s, TrialProcedureSettings{}.probeSpeed_mm_s); // default kept
        QCOMPARE(lab.geometry.toolOffset_mm.z(), 200.0);
    }

    void roundTripKeepsEveryField() {
        CellDescription cell;
        cell.kind = CellKind::Ur3;
        cell.name = "bench";
        cell.robot.host = "10.0.0.2";
        cell.robot.rtdeFrequency_Hz = 500.0;
        cell.sensor.link = SensorLink::Urcap;
        cell.sensor.host = "10.0.0.2";
        cell.geometry.startTcpInBase_mm = {250.0, -120.0, 80.0};
        cell.procedure.probeTravel_mm = 1.5;
        cell.safety = SafetyLimits{};
        cell.safety.maxRetries = 5;
        const auto json = cellDescriptionJson(cell);
        const CellDescription back = cellDescriptionFromJson(json, "memory", ".");
        QCOMPARE(cellDescriptionJson(back).dump(), json.dump());
        QCOMPARE(back.safety.maxRetries, 5);
        QCOMPARE(back.geometry.startTcpInBase_mm.y(), -120.0);
    }

    void relativePartFileIsTakenBesideTheDescription() {
        QTemporaryDir dir;
        std::filesystem::copy_file(SNAPID_RESOURCES_DIR "/parts/four-hook-box.json",
                                   std::filesystem::path(dir.path().toStdString()) / "box.json");
        const auto file = writeFile(dir, "cell.json", kHead + R"("kind": "virtual", "part": "box.json"})");
        const CellDescription cell = loadCellDescription(file);
        QCOMPARE(cell.partFile.filename().string(), std::string("box.json"));
        QCOMPARE(cell.part.hooks.size(), std::size_t(4));
    }

    void errorsNameFileAndField_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected");
        QTest::newRow("format") << R"({"format": "x", "version": 1, "kind": "virtual"})"
                                << "cell.json: format: must be \"snapid-cell\"";
        QTest::newRow("kind") << QString::fromStdString(kHead + R"("kind": "ur5"})")
                              << "cell.json: kind: must be \"virtual\" or \"ur3\" (got \"ur5\")";
        QTest::newRow("typo") << QString::fromStdString(kHead + R"("kind": "virtual", "saftey": {}})")
                              << "cell.json: saftey: not a known field (misspelt?)";
        QTest::newRow("port") << QString::fromStdString(kHead + R"("kind": "ur3", "robot": {"rtdePort": 70000},
                                 "sensor": {"link": "urcap"}})")
                              << "cell.json: robot.rtdePort: must be in 1..65535 (got 70000)";
        QTest::newRow("no sensor") << QString::fromStdString(kHead + R"("kind": "ur3", "robot": {}})")
                                   << "cell.json: sensor: missing";
        QTest::newRow("link") << QString::fromStdString(kHead + R"("kind": "ur3", "robot": {}, "sensor": {"link": "usb"}})")
                              << "cell.json: sensor.link: must be \"serial\" or \"urcap\" (got \"usb\")";
        QTest::newRow("virtual robot") << QString::fromStdString(kHead + R"("kind": "virtual", "robot": {}})")
                                       << "cell.json: robot: a virtual cell has no robot connection (kind \"ur3\"?)";
        QTest::newRow("limit off") << QString::fromStdString(kHead + R"("kind": "virtual", "safety": {"abortForce_N": 0}})")
                                   << "cell.json: safety.abortForce_N: must be in (0, 300) N (below the FT300's range";
        // Each limit's range is tied to the hardware: an abort the sensor can never read, a
        // watchdog of hours, a workspace of metres, a speed the UR3 cannot reach are refused.
        QTest::newRow("abort above the FT300") << QString::fromStdString(kHead + R"("kind": "virtual", "safety": {"abortForce_N": 400}})")
                                               << "cell.json: safety.abortForce_N: must be in (0, 300) N (below the FT300's range, 300 N: a saturated reading cannot reach it), got 400";
        QTest::newRow("torque abort above the FT300") << QString::fromStdString(kHead + R"("kind": "virtual", "safety": {"abortTorque_Nm": 30}})")
                                                      << "cell.json: safety.abortTorque_Nm: must be in (0, 30) N m";
        QTest::newRow("watchdog of hours") << QString::fromStdString(kHead + R"("kind": "virtual", "safety": {"watchdogTimeout_ms": 3600000}})")
                                           << "cell.json: safety.watchdogTimeout_ms: must be in [20, 1000] ms";
        QTest::newRow("watchdog below two frames") << QString::fromStdString(kHead + R"("kind": "virtual", "safety": {"watchdogTimeout_ms": 10}})")
                                                   << "cell.json: safety.watchdogTimeout_ms: must be in [20, 1000] ms";
        QTest::newRow("workspace of metres") << QString::fromStdString(kHead + R"("kind": "virtual", "safety": {"workspaceX_mm": 2000}})")
                                             << "cell.json: safety.workspaceX_mm: must be in (0, 100] mm (a box well inside the UR3's 500 mm reach), got 2000";
        QTest::newRow("speed above the UR3's") << QString::fromStdString(kHead + R"("kind": "virtual", "safety": {"maxSpeed_mm_s": 1500}})")
                                               << "cell.json: safety.maxSpeed_mm_s: must be in (0, 1000] mm/s (the UR3's tool speed, 1 m/s)";
        QTest::newRow("retries") << QString::fromStdString(kHead + R"("kind": "virtual", "safety": {"maxRetries": 500}})")
                                 << "cell.json: safety.maxRetries: must be in [0, 20]";
        QTest::newRow("procedure typo") << QString::fromStdString(kHead + R"("kind": "virtual", "procedure": {"probeSped_mm_s": 1}})")
                                        << "cell.json: procedure.probeSped_mm_s: not a known field (misspelt?)";
        QTest::newRow("vector") << QString::fromStdString(kHead + R"("kind": "virtual", "geometry": {"toolOffset_mm": [0, 0]}})")
                                << "cell.json: geometry.toolOffset_mm: must be an array of three numbers [x, y, z]";
        QTest::newRow("syntax") << QString::fromStdString("{\n  \"format\": \"snapid-cell\",\n  \"version\" 1\n}")
                                << "cell.json:3:13: JSON syntax error";
    }
    void errorsNameFileAndField() {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        const QString error = loadError(text.toStdString());
        QVERIFY2(error.startsWith(expected), qPrintable(error));
    }

    // The workspace box around the start pose must stay inside the UR3's reach (its inverse
    // kinematics): a start pose near the edge of the reach refuses a wide box, naming the field and
    // the largest value that fits; that value loads, a bit more does not.
    void workspaceMustStayInsideTheReach() {
        const auto cell = [](const std::string& start, const std::string& safety) {
            return kHead + R"("kind": "virtual", "geometry": {"startTcpInBase_mm": )" + start + R"(}, "safety": {)" + safety + "}}";
        };
        const std::string nearTheEdge = "[400, -100, 100]";
        const QString error = loadError(cell(nearTheEdge, R"("workspaceX_mm": 100)"));
        const auto m = QRegularExpression(R"(^cell\.json: safety\.workspaceX_mm: must be in \(0, ([0-9.]+)\] mm for this start )"
                                          R"(pose \(the workspace box around it must stay inside the UR3's reach\), got 100\.0$)")
                           .match(error);
        QVERIFY2(m.hasMatch(), qPrintable(error));
        qInfo("%s", qPrintable(error));
        const double fits_mm = m.captured(1).toDouble();
        QVERIFY2(fits_mm > 10.0 && fits_mm < 100.0, qPrintable(error));
        QVERIFY(loadError(cell(nearTheEdge, R"("workspaceX_mm": )" + m.captured(1).toStdString())).isEmpty());
        QVERIFY(loadError(cell(nearTheEdge, R"("workspaceX_mm": )" + std::to_string(fits_mm + 1.0))).contains("safety.workspaceX_mm"));
        // Tilting is part of the box: a wide rotation there is refused as well.
        QVERIFY2(loadError(cell(nearTheEdge, R"("workspaceX_mm": 10, "workspaceRotation_deg": 45, "workspaceBelow_mm": 100)"))
                     .contains("cell.json: safety.workspace"),
                 "a tilted box beyond the reach");
        // The shipped defaults fit, and a start pose out of reach is named as such.
        QVERIFY(loadError(cell("[300, -100, 100]", R"("workspaceX_mm": 10)")).isEmpty());
        QCOMPARE(loadError(cell("[900, 0, 100]", R"("workspaceX_mm": 10)")),
                 QString("cell.json: geometry.startTcpInBase_mm: the start pose is outside the UR3's reach"));
    }

    void missingFileIsNamed() {
        try {
            loadCellDescription("/nonexistent/cell.json");
            QFAIL("no error");
        } catch (const snapid::DataError& e) {
            QCOMPARE(QString(e.what()), QString("/nonexistent/cell.json: cannot open the cell description"));
        }
    }

    // The fuzz regression input nesting one level past the limit: refused naming file and position.
    void deepNestingIsRefusedNamingTheFile() {
        const std::string file = SNAPID_FUZZ_REGRESSIONS "/json/deep-65.json";
        try {
            loadCellDescription(file);
            QFAIL("loaded");
        } catch (const snapid::DataError& e) {
            QCOMPARE(std::string(e.what()), file + ":1:82: JSON nesting deeper than 64 levels");
        }
    }
};

QTEST_GUILESS_MAIN(TestCellDescription)
#include "tst_cell_description.moc"
