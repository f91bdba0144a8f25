// SPDX-License-Identifier: Apache-2.0
// Bad dataset folders and bad datasets: every rule of the format (docs/formats.md) refused with the file and
// line or field named, and a save of invalid data or over a foreign folder touches nothing.
#include "DatasetFixtures.h"

#include <functional>

using namespace snapid;
using namespace snapid::dataset_test;

namespace {

// --- The bad-file table: one row per rule of the format -------------------------------------

struct BadCase {
    const char* name;
    std::function<void(const fs::path& folder)> breakIt;
    const char* expected; ///< substring of the DataError, including the file and line or field
};

std::function<void(const fs::path&)> editJson(std::function<void(json&)> edit) {
    return [edit](const fs::path& folder) {
        json doc = json::parse(readAll(folder / "dataset.json"));
        edit(doc);
        writeText(folder / "dataset.json", doc.dump(2));
    };
}

std::function<void(const fs::path&)> replaceFile(std::string relative, std::string text) {
    return [relative, text](const fs::path& folder) { writeText(folder / relative, text); };
}

std::function<void(const fs::path&)> p002Csv(const std::string& text) {
    return replaceFile("trials/p002_assembly.csv", text);
}

const std::string kHeader = "t,fx,fy,fz,tx,ty,tz\n";

const std::vector<BadCase>& badCases() {
    static const std::vector<BadCase> cases = {
        // dataset.json: the file and its syntax
        {"no dataset.json", [](const fs::path& f) { fs::remove(f / "dataset.json"); },
         "ds/dataset.json: cannot open: No such file or directory"},
        {"JSON syntax error", replaceFile("dataset.json", "{\n  \"format\": \"snapid-dataset\",\n  \"version\": 1,\n  \"trials\": [ , ]\n}\n"),
         "ds/dataset.json:4:15: JSON syntax error"},
        {"not valid UTF-8", replaceFile("dataset.json", "{\"format\": \"snapid-dataset\", \"name\": \"\xff\"}"),
         "ds/dataset.json:1:39: JSON syntax error while parsing value - invalid string: ill-formed UTF-8 byte"},
        {"top level is an array", replaceFile("dataset.json", "[1, 2]"),
         "ds/dataset.json: expected a JSON object at the top level, got an array"},
        // format and version
        {"format missing", editJson([](json& d) { d.erase("format"); }), "ds/dataset.json: format: missing"},
        {"format wrong", editJson([](json& d) { d["format"] = "snapid-model"; }),
         "ds/dataset.json: format: expected \"snapid-dataset\", got \"snapid-model\""},
        {"version missing", editJson([](json& d) { d.erase("version"); }), "ds/dataset.json: version: missing"},
        {"version 2", editJson([](json& d) { d["version"] = 2; }),
         "ds/dataset.json: version: unsupported dataset version 2; this SnapID reads version 1 only"},
        {"version as a string", editJson([](json& d) { d["version"] = "1"; }),
         "ds/dataset.json: version: expected the integer 1, got \"1\""},
        {"version 1.0", editJson([](json& d) { d["version"] = 1.0; }),
         "ds/dataset.json: version: expected the integer 1, got 1.0"},
        // informational header fields keep their types
        {"name not a string", editJson([](json& d) { d["name"] = 5; }), "ds/dataset.json: name: expected a string, got 5"},
        {"created not a string", editJson([](json& d) { d["created"] = json::array(); }),
         "ds/dataset.json: created: expected a string, got an array"},
        {"rate not a number", editJson([](json& d) { d["sample_rate_hz"] = "100"; }),
         "ds/dataset.json: sample_rate_hz: expected a number, got \"100\""},
        {"rate zero", editJson([](json& d) { d["sample_rate_hz"] = 0; }),
         "ds/dataset.json: sample_rate_hz: expected a positive number, got 0"},
        {"frame unknown", editJson([](json& d) { d["frame"] = "world"; }),
         "ds/dataset.json: frame: expected \"sensor\" or \"tool\", got \"world\""},
        // trials
        {"trials missing", editJson([](json& d) { d.erase("trials"); }),
         "ds/dataset.json: trials: missing (expected an array of trials)"},
        {"trials an object", editJson([](json& d) { d["trials"] = json::object(); }),
         "ds/dataset.json: trials: expected an array of trials, got an object"},
        {"trial not an object", editJson([](json& d) { d["trials"][1] = 5; }),
         "ds/dataset.json: trials[1]: expected a trial object, got 5"},
        // trials[].id
        {"id missing", editJson([](json& d) { d["trials"][0].erase("id"); }), "ds/dataset.json: trials[0].id: missing"},
        {"id a number", editJson([](json& d) { d["trials"][0]["id"] = 17; }),
         "ds/dataset.json: trials[0].id: expected a string, got 17"},
        {"id empty", editJson([](json& d) { d["trials"][0]["id"] = ""; }),
         "ds/dataset.json: trials[0].id: \"\" is not a valid trial id"},
        {"id with a space", editJson([](json& d) { d["trials"][2]["id"] = "p 3"; }),
         "ds/dataset.json: trials[2].id: \"p 3\" is not a valid trial id"},
        {"id with a slash", editJson([](json& d) { d["trials"][1]["id"] = "../p2"; }),
         "ds/dataset.json: trials[1].id: \"../p2\" is not a valid trial id"},
        {"id not ASCII", editJson([](json& d) { d["trials"][1]["id"] = "p\xc3\xa9"; }),
         "ds/dataset.json: trials[1].id: \"p\xc3\xa9\" is not a valid trial id"},
        {"id duplicate", editJson([](json& d) { d["trials"][2]["id"] = "p001"; }),
         "ds/dataset.json: trials[2].id: duplicate id \"p001\" (also trials[0])"},
        // trials[].offset
        {"offset not an object", editJson([](json& d) { d["trials"][0]["offset"] = 0.5; }),
         "ds/dataset.json: trials[0].offset: expected an object {dx_mm, dtheta_z_deg}, got 0.5"},
        {"dx_mm missing", editJson([](json& d) { d["trials"][0]["offset"].erase("dx_mm"); }),
         "ds/dataset.json: trials[0].offset.dx_mm: missing"},
        {"dx_mm a string", editJson([](json& d) { d["trials"][0]["offset"]["dx_mm"] = "0.5"; }),
         "ds/dataset.json: trials[0].offset.dx_mm: expected a number, got \"0.5\""},
        {"dtheta_z_deg missing", editJson([](json& d) { d["trials"][1]["offset"].erase("dtheta_z_deg"); }),
         "ds/dataset.json: trials[1].offset.dtheta_z_deg: missing"},
        {"dtheta_z_deg null", editJson([](json& d) { d["trials"][1]["offset"]["dtheta_z_deg"] = nullptr; }),
         "ds/dataset.json: trials[1].offset.dtheta_z_deg: expected a number, got null"},
        // trials[].state
        {"state 12", editJson([](json& d) { d["trials"][1]["state"] = 12; }),
         "ds/dataset.json: trials[1].state: expected an integer in 1..9, got 12"},
        {"state 0", editJson([](json& d) { d["trials"][1]["state"] = 0; }),
         "ds/dataset.json: trials[1].state: expected an integer in 1..9, got 0"},
        {"state -1", editJson([](json& d) { d["trials"][1]["state"] = -1; }),
         "ds/dataset.json: trials[1].state: expected an integer in 1..9, got -1"},
        {"state 1.5", editJson([](json& d) { d["trials"][0]["state"] = 1.5; }),
         "ds/dataset.json: trials[0].state: expected an integer in 1..9, got 1.5"},
        {"state 2.0", editJson([](json& d) { d["trials"][0]["state"] = 2.0; }),
         "ds/dataset.json: trials[0].state: expected an integer in 1..9, got 2.0"},
        {"state a string", editJson([](json& d) { d["trials"][0]["state"] = "1"; }),
         "ds/dataset.json: trials[0].state: expected an integer in 1..9, got \"1\""},
        {"state null", editJson([](json& d) { d["trials"][0]["state"] = nullptr; }),
         "ds/dataset.json: trials[0].state: expected an integer in 1..9, got null"},
        {"state huge", editJson([](json& d) { d["trials"][0]["state"] = 18446744073709551615ull; }),
         "ds/dataset.json: trials[0].state: expected an integer in 1..9, got 18446744073709551615"},
        // trials[].outcome
        {"outcome unknown", editJson([](json& d) { d["trials"][0]["outcome"] = "ok"; }),
         "ds/dataset.json: trials[0].outcome: expected \"success\" or \"failure\", got \"ok\""},
        {"outcome a boolean", editJson([](json& d) { d["trials"][1]["outcome"] = true; }),
         "ds/dataset.json: trials[1].outcome: expected \"success\" or \"failure\", got true"},
        // trials[].phases
        {"phases missing", editJson([](json& d) { d["trials"][0].erase("phases"); }),
         "ds/dataset.json: trials[0].phases: missing"},
        {"phases an array", editJson([](json& d) { d["trials"][0]["phases"] = json::array(); }),
         "ds/dataset.json: trials[0].phases: expected an object of phase files, got an array"},
        {"assembly missing", editJson([](json& d) { d["trials"][0]["phases"].erase("assembly"); }),
         "ds/dataset.json: trials[0].phases.assembly: missing"},
        {"unknown phase key", editJson([](json& d) { d["trials"][1]["phases"]["probe_pz"] = "trials/p002_assembly.csv"; }),
         "ds/dataset.json: trials[1].phases.probe_pz: unknown phase"},
        {"phase path a number", editJson([](json& d) { d["trials"][0]["phases"]["probe_nx"] = 3; }),
         "ds/dataset.json: trials[0].phases.probe_nx: expected a string, got 3"},
        {"absolute path", editJson([](json& d) { d["trials"][1]["phases"]["assembly"] = "/etc/passwd"; }),
         "ds/dataset.json: trials[1].phases.assembly: absolute path \"/etc/passwd\""},
        {".. escape", editJson([](json& d) { d["trials"][1]["phases"]["assembly"] = "../outside.csv"; }),
         "ds/dataset.json: trials[1].phases.assembly: path \"../outside.csv\" leaves the dataset folder"},
        {"nested .. escape", editJson([](json& d) { d["trials"][1]["phases"]["assembly"] = "trials/../../ds/trials/p002_assembly.csv"; }),
         "ds/dataset.json: trials[1].phases.assembly: path \"trials/../../ds/trials/p002_assembly.csv\" leaves the dataset folder"},
        {"empty path", editJson([](json& d) { d["trials"][1]["phases"]["assembly"] = ""; }),
         "ds/dataset.json: trials[1].phases.assembly: empty path"},
        {"path of a folder", editJson([](json& d) { d["trials"][1]["phases"]["assembly"] = "trials/"; }),
         "ds/dataset.json: trials[1].phases.assembly: path \"trials/\" does not name a file"},
        {"path of dataset.json", editJson([](json& d) { d["trials"][1]["phases"]["assembly"] = "./dataset.json"; }),
         "ds/dataset.json: trials[1].phases.assembly: path \"./dataset.json\" is the dataset.json file itself"},
        {"phase file missing", [](const fs::path& f) { fs::remove(f / "trials/p002_assembly.csv"); },
         "ds/trials/p002_assembly.csv: cannot open: No such file or directory"},
        // phase CSV: the header
        {"CSV empty", p002Csv(""), "ds/trials/p002_assembly.csv:1: no header line \"t,fx,fy,fz,tx,ty,tz\""},
        {"CSV only comments", p002Csv("# nothing\n# here\n"), "ds/trials/p002_assembly.csv:2: no header line"},
        {"CSV header renamed", p002Csv("time,fx,fy,fz,tx,ty,tz\n0,1,2,3,4,5,6\n"),
         "ds/trials/p002_assembly.csv:1: expected the header line \"t,fx,fy,fz,tx,ty,tz\", got \"time,fx,fy,fz,tx,ty,tz\""},
        {"CSV header short", p002Csv("t,fx,fy,fz,tx,ty\n0,1,2,3,4,5\n"), "ds/trials/p002_assembly.csv:1: expected the header line"},
        {"CSV header long", p002Csv("t,fx,fy,fz,tx,ty,tz,tw\n"), "ds/trials/p002_assembly.csv:1: expected the header line"},
        {"CSV header reordered", p002Csv("t,fy,fx,fz,tx,ty,tz\n0,1,2,3,4,5,6\n"), "ds/trials/p002_assembly.csv:1: expected the header line"},
        {"CSV header upper case", p002Csv("T,FX,FY,FZ,TX,TY,TZ\n0,1,2,3,4,5,6\n"), "ds/trials/p002_assembly.csv:1: expected the header line"},
        {"CSV header after a comment", p002Csv("# exported\n0,1,2,3,4,5,6\n"), "ds/trials/p002_assembly.csv:2: expected the header line"},
        {"CSV UTF-16", p002Csv(std::string("\xFF\xFEt\0,\0", 6)), "ds/trials/p002_assembly.csv:1: the file is UTF-16; save it as UTF-8"},
        {"CSV no samples", p002Csv(kHeader + "# no data\n"), "ds/trials/p002_assembly.csv:2: no samples after the header line"},
        // phase CSV: the samples
        {"6 columns", p002Csv(kHeader + "0,1,2,3,4,5,6\n0.01,1,2,3,4,5\n"), "ds/trials/p002_assembly.csv:3: expected 7 columns, got 6"},
        {"8 columns", p002Csv(kHeader + "0,1,2,3,4,5,6,7\n"), "ds/trials/p002_assembly.csv:2: expected 7 columns, got 8"},
        {"trailing comma", p002Csv(kHeader + "0,1,2,3,4,5,6,\n"), "ds/trials/p002_assembly.csv:2: expected 7 columns, got 8"},
        {"semicolons", p002Csv(kHeader + "0;1;2;3;4;5;6\n"), "ds/trials/p002_assembly.csv:2: expected 7 columns, got 1"},
        {"non-numeric", p002Csv(kHeader + "0,1,2,3,4,5,6\n0.01,1,abc,3,4,5,6\n"),
         "ds/trials/p002_assembly.csv:3: column fy: \"abc\" is not a number"},
        {"number with junk", p002Csv(kHeader + "0,0.5x,2,3,4,5,6\n"), "ds/trials/p002_assembly.csv:2: column fx: \"0.5x\" is not a number"},
        {"decimal comma", p002Csv(kHeader + "0,\"0,5\",2,3,4,5,6\n"), "ds/trials/p002_assembly.csv:2: expected 7 columns, got 8"},
        {"quoted number", p002Csv(kHeader + "0,\"0.5\",2,3,4,5,6\n"), "ds/trials/p002_assembly.csv:2: column fx: \"\"0.5\"\" is not a number"},
        {"empty value", p002Csv(kHeader + "0,1,2,,4,5,6\n"), "ds/trials/p002_assembly.csv:2: column fz: empty value"},
        {"NaN", p002Csv(kHeader + "0,NaN,2,3,4,5,6\n"), "ds/trials/p002_assembly.csv:2: column fx: \"NaN\": NaN and infinity are not allowed"},
        {"nan", p002Csv(kHeader + "0,1,2,3,4,5,6\n0.01,1,2,3,nan,5,6\n"), "ds/trials/p002_assembly.csv:3: column tx: \"nan\": NaN"},
        {"inf", p002Csv(kHeader + "0,1,2,3,4,5,inf\n"), "ds/trials/p002_assembly.csv:2: column tz: \"inf\": NaN and infinity are not allowed"},
        {"-infinity", p002Csv(kHeader + "-infinity,1,2,3,4,5,6\n"), "ds/trials/p002_assembly.csv:2: column t: \"-infinity\": NaN and infinity"},
        {"overflow", p002Csv(kHeader + "0,1e999,2,3,4,5,6\n"), "ds/trials/p002_assembly.csv:2: column fx: \"1e999\" is out of the range of a double"},
        {"t repeated", p002Csv(kHeader + "0,1,2,3,4,5,6\n0.01,1,2,3,4,5,6\n0.01,1,2,3,4,5,6\n"),
         "ds/trials/p002_assembly.csv:4: t = 0.01 is not greater than t = 0.01 on line 3 (t must be strictly increasing)"},
        {"t decreasing", p002Csv(kHeader + "0.02,1,2,3,4,5,6\n# jump back\n0.015,1,2,3,4,5,6\n"),
         "ds/trials/p002_assembly.csv:4: t = 0.015 is not greater than t = 0.02 on line 2"},
        {"blank line then data", p002Csv(kHeader + "0,1,2,3,4,5,6\n\n0.01,1,2,3,4,5,6\n"),
         "ds/trials/p002_assembly.csv:3: blank line followed by more data on line 4 (only trailing blank lines are allowed)"},
        {"blank, comment, data", p002Csv(kHeader + "0,1,2,3,4,5,6\n \r\n# more\n0.01,1,2,3,4,5,6\n"),
         "ds/trials/p002_assembly.csv:3: blank line followed by more data on line 5"},
        // Every trial's files are read, not only the first ones (nothing is half-imported).
        {"error in the last trial's file", replaceFile("other/u7.csv", kHeader + "0.5,1,2,3\n"),
         "ds/other/u7.csv:2: expected 7 columns, got 4"},
    };
    return cases;
}

} // namespace

class TestDatasetErrors : public QObject {
    Q_OBJECT
private slots:
    void refusesEveryRuleViolation_data() {
        QTest::addColumn<int>("row");
        for (size_t i = 0; i < badCases().size(); ++i) QTest::newRow(badCases()[i].name) << int(i);
    }

    void refusesEveryRuleViolation() {
        QFETCH(int, row);
        const BadCase& bad = badCases()[size_t(row)];
        QTemporaryDir dir;
        const fs::path folder = copyOfFixture(dir);
        bad.breakIt(folder);
        const std::string message = loadError(folder);
        QVERIFY2(message.find(bad.expected) != std::string::npos,
                 qPrintable(QString("expected \"%1\"\n   got \"%2\"").arg(bad.expected, QString::fromStdString(message))));
    }

    // issue 17: an unknown key nested 1,000,000 levels deep (2 MB, generated here, not committed)
    // crashed loadDataset in nlohmann's recursive copy; the committed fuzz regression input nests
    // just past the limit. Both are refused before a value is built, naming the file and position.
    void deepNestingIsRefusedNamingTheFile() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "deep";
        fs::create_directories(folder);
        const std::string head = R"({"format":"snapid-dataset","version":1,"x":)";
        writeText(folder / "dataset.json",
                  head + std::string(1000000, '[') + std::string(1000000, ']') + R"(,"trials":[]})");
        const std::string error = loadError(folder);
        QCOMPARE(error, (folder / "dataset.json").string() + ":1:" + std::to_string(head.size() + 64) +
                            ": JSON nesting deeper than 64 levels");
        fs::copy_file(SNAPID_FUZZ_REGRESSIONS "/json/deep-65.json", folder / "dataset.json",
                      fs::copy_options::overwrite_existing);
        QCOMPARE(loadError(folder), (folder / "dataset.json").string() + ":1:82: JSON nesting deeper than 64 levels");
    }

    void saveRefusesInvalidDataAndTouchesNothing_data() {
        QTest::addColumn<int>("breakage");
        QTest::addColumn<QString>("expected");
        QTest::newRow("duplicate id") << 0 << "trials[1] (\"p001\"): duplicate id (also trials[0])";
        QTest::newRow("bad id") << 1 << "trials[0] (\"p 1\"): the id is not valid";
        QTest::newRow("state 12") << 2 << "trials[0] (\"p001\"): state 12 is outside 1..9";
        QTest::newRow("bad outcome") << 3 << "outcome \"maybe\" is neither";
        QTest::newRow("no assembly") << 4 << "trials[1] (\"p002\"): no assembly phase";
        QTest::newRow("NaN sample") << 5 << "phase assembly: sample 2: fz is NaN or infinite";
        QTest::newRow("t not increasing") << 6 << "phase assembly: sample 1: t = 0 is not greater than the previous t = 0";
        QTest::newRow("channel length") << 7 << "phase probe_px: channel ty has 2 samples but t has 3";
        QTest::newRow("empty profile") << 8 << "phase probe_nx: no samples";
        QTest::newRow("absolute file") << 9 << "phase assembly: absolute path \"/tmp/x.csv\"";
        QTest::newRow("shared file") << 10 << "file \"trials/p001_assembly.csv\" is also used by p001 assembly";
        QTest::newRow("frame") << 11 << "frame must be \"sensor\" or \"tool\", got \"base\"";
        QTest::newRow("rate") << 12 << "sample_rate_hz must be a positive number, got -100";
        QTest::newRow("NaN offset") << 13 << "trials[2] (\"u.7-x_1\"): the offset is not finite";
    }

    void saveRefusesInvalidDataAndTouchesNothing() {
        QFETCH(int, breakage);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        const fs::path folder = copyOfFixture(dir);
        Dataset d = loadDataset(folder);
        const std::string before = datasetDigest(d);
        switch (breakage) {
        case 0: d.trials[1].id = "p001"; break;
        case 1: d.trials[0].id = "p 1"; break;
        case 2: d.trials[0].state = 12; break;
        case 3: d.trials[1].outcome = "maybe"; break;
        case 4: d.trials[1].phases.erase(Phase::Assembly); break;
        case 5: d.trials[0].phases[Phase::Assembly].channels[2][2] = std::nan(""); break;
        case 6: d.trials[2].phases[Phase::Assembly].t = {0.0, 0.0}; break;
        case 7: d.trials[0].phases[Phase::ProbePx].channels[4].pop_back(); break;
        case 8: d.trials[0].phases[Phase::ProbeNx] = Profile{}; break;
        case 9: d.trials[1].phaseFiles[Phase::Assembly] = "/tmp/x.csv"; break;
        case 10: d.trials[1].phaseFiles[Phase::Assembly] = "trials/./p001_assembly.csv"; break;
        case 11: d.frame = "base"; break;
        case 12: d.sampleRateHz = -100; break;
        case 13: d.trials[2].offset = Offset{std::nan(""), 0.0}; break;
        }
        try {
            saveDataset(d, folder);
            QFAIL("expected a DataError");
        } catch (const DataError& error) {
            QVERIFY2(std::string(error.what()).find(expected.toStdString()) != std::string::npos, error.what());
            QVERIFY2(std::string(error.what()).find("ds") != std::string::npos, error.what());
        }
        QCOMPARE(datasetDigest(loadDataset(folder)), before);
        QCOMPARE(entryCount(folder.parent_path()), size_t(1));
    }

    void saveRefusesToReplaceAFolderThatIsNotADataset() {
        QTemporaryDir dir;
        const fs::path precious = fs::path(dir.path().toStdString()) / "home";
        writeText(precious / "thesis.tex", "years of work");
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, saveDataset(loadDataset(kGoodFixture), precious));
        QCOMPARE(readAll(precious / "thesis.tex"), std::string("years of work"));
        // An empty folder is fine to fill, and a trailing slash names the folder itself.
        fs::create_directories(fs::path(dir.path().toStdString()) / "empty");
        saveDataset(loadDataset(kGoodFixture), dir.path().toStdString() + "/empty/");
        QCOMPARE(datasetDigest(loadDataset(fs::path(dir.path().toStdString()) / "empty")), std::string(kGoodFixtureDigest));
    }
};

QTEST_APPLESS_MAIN(TestDatasetErrors)
#include "tst_dataset_errors.moc"
