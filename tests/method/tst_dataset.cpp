// SPDX-License-Identifier: Apache-2.0
// The dataset folder format (shared/spec/dataset-format.md): every rule, lossless round trips,
// the digest, crash-safe saves and the resumable appender.
#include "method/AtomicFile.h"
#include "method/Dataset.h"
#include "method/Error.h"

#include <QTemporaryDir>
#include <QTest>

#include <bit>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <thread>

#include <csignal>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace snapid;
namespace fs = std::filesystem;
using json = nlohmann::json;

// QCOMPARE cannot print nlohmann::json (it converts to anything); compare and show both dumps.
#define COMPARE_JSON(actual, expected)                                                            \
    QVERIFY2(json(actual) == json(expected),                                                      \
             qPrintable(QString::fromStdString(json(actual).dump() + "\n   != " + json(expected).dump())))

namespace {

const fs::path kGoodFixture = fs::path(SNAPID_TEST_DATA) / "dataset_good";
// tests/method/data/dataset_digest.py dataset_good: the canonical form computed independently.
// Pinned: model metadata stores digests, so this value must never change.
const char* const kGoodFixtureDigest = "1a4c76d8ea1c350e6af25b220199ebf9c0e2ad66a5ffedf3f3b14a2bc2075b87";

std::string readAll(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void writeText(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

fs::path copyOfFixture(const QTemporaryDir& dir, const std::string& name = "ds") {
    const fs::path copy = fs::path(dir.path().toStdString()) / name;
    fs::copy(kGoodFixture, copy, fs::copy_options::recursive);
    return copy;
}

std::string loadError(const fs::path& folder) {
    try {
        loadDataset(folder);
    } catch (const DataError& error) {
        return error.what();
    }
    return "(no error)";
}

bool sameBits(double a, double b) { return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b); }

bool sameProfile(const Profile& a, const Profile& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
        if (!sameBits(a.t[i], b.t[i])) return false;
        for (int c = 0; c < kChannelCount; ++c)
            if (!sameBits(a.channels[size_t(c)][i], b.channels[size_t(c)][i])) return false;
    }
    return true;
}

/// A smooth made-up profile of n samples at ~100 Hz with jitter; `seed` makes it unique.
Profile makeProfile(size_t n, unsigned seed) {
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> jitter(0.0095, 0.0105);
    std::normal_distribution<double> noise(0.0, 0.05);
    Profile profile;
    double t = 0.0;
    for (size_t i = 0; i < n; ++i) {
        profile.t.push_back(t);
        for (int c = 0; c < kChannelCount; ++c)
            profile.channels[size_t(c)].push_back(std::sin(t * (c + 1) + seed) * (c < 3 ? 10.0 : 0.1) + noise(random));
        t += jitter(random);
    }
    return profile;
}

Trial makeTrial(const std::string& id, unsigned seed, size_t samples, bool probes = true) {
    Trial trial;
    trial.id = id;
    trial.offset = Offset{0.25 * int(seed % 7) - 0.75, 0.5 * int(seed % 5) - 1.0};
    trial.state = int(seed % 9) + 1;
    trial.outcome = seed % 2 ? "success" : "failure";
    trial.phases[Phase::Assembly] = makeProfile(samples, seed);
    if (probes) {
        trial.phases[Phase::ProbePx] = makeProfile(samples / 3 + 2, seed * 31 + 1);
        trial.phases[Phase::ProbeNx] = makeProfile(samples / 3 + 2, seed * 31 + 2);
    }
    return trial;
}

Dataset makeDataset(const std::string& name, int trials, size_t samples, unsigned seed) {
    Dataset dataset;
    dataset.name = name;
    dataset.created = "2026-12-14T10:00:00Z";
    for (int i = 0; i < trials; ++i) {
        char id[16];
        std::snprintf(id, sizeof id, "p%03d", i + 1);
        dataset.trials.push_back(makeTrial(id, seed + unsigned(i), samples));
    }
    return dataset;
}

/// Entries of `folder`'s parent other than hidden temporaries.
std::vector<std::string> visibleSiblings(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder.parent_path()))
        if (!entry.path().filename().string().starts_with(".")) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

size_t entryCount(const fs::path& directory) {
    return size_t(std::distance(fs::directory_iterator(directory), fs::directory_iterator()));
}

// --- The bad-file table: one row per rule of dataset-format.md -------------------------------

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

// --- Crash tests -----------------------------------------------------------------------------

const char* g_killAtStep = nullptr;

void killAtStep(const char* step) {
    if (std::strcmp(step, g_killAtStep) == 0) raise(SIGKILL);
}

/// Runs `work` in a child process and SIGKILLs it after `delay` (or at its own request);
/// returns true when the child finished on its own.
bool runChildAndKill(const std::function<void()>& work, std::chrono::microseconds delay) {
    const pid_t child = fork();
    if (child == 0) {
        try {
            work();
        } catch (...) {
            _exit(3);
        }
        _exit(0);
    }
    // Wait for the child to end on its own until `delay` has passed, then kill it.
    const auto deadline = std::chrono::steady_clock::now() + delay;
    int status = 0;
    for (;;) {
        if (waitpid(child, &status, WNOHANG) == child) return WIFEXITED(status) && WEXITSTATUS(status) == 0;
        const auto left = deadline - std::chrono::steady_clock::now();
        if (left <= std::chrono::steady_clock::duration::zero()) break;
        std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(left, std::chrono::microseconds(200)));
    }
    kill(child, SIGKILL);
    waitpid(child, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

} // namespace

class TestDataset : public QObject {
    Q_OBJECT
private slots:
    // --- Reading ------------------------------------------------------------------------------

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

    // --- Writing ------------------------------------------------------------------------------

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

    // A save interrupted between the two renames of the no-exchange fallback leaves the old
    // version at <folder>.snapid-previous: a load names it, the next save restores it first.
    void interruptedFallbackSaveIsRecovered() {
        QTemporaryDir dir;
        const fs::path folder = copyOfFixture(dir);
        const fs::path previous = folder.parent_path() / (folder.filename().string() + ".snapid-previous");
        fs::rename(folder, previous);
        try {
            loadDataset(folder);
            QFAIL("expected a DataError");
        } catch (const DataError& e) {
            QVERIFY2(QString(e.what()).contains(".snapid-previous"), e.what());
        }
        const Dataset old = loadDataset(previous);
        Dataset edited = old;
        edited.name = "edited";
        saveDataset(edited, folder);
        QVERIFY(!fs::exists(previous));
        QCOMPARE(loadDataset(folder).name, std::string("edited"));
        QCOMPARE(loadDataset(folder).trials.size(), old.trials.size());
    }

    // --- Digest -------------------------------------------------------------------------------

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

    // --- Crash safety -------------------------------------------------------------------------

    void saveKilledAtEveryStepLeavesOldOrNew() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "campaign";
        const Dataset oldData = makeDataset("old", 5, 200, 1);
        const Dataset newData = makeDataset("new", 7, 150, 100);
        const std::string oldDigest = datasetDigest(oldData), newDigest = datasetDigest(newData);
        const struct {
            const char* step;
            bool expectNew;
        } steps[] = {{"written", false}, {"swapped", true}, {"cleaned", true}};
        for (const auto& [step, expectNew] : steps) {
            saveDataset(oldData, folder);
            g_killAtStep = step;
            const bool finished = runChildAndKill([&] {
                detail::setSaveStepHookForTesting(killAtStep);
                saveDataset(newData, folder);
            }, std::chrono::seconds(30));
            QVERIFY2(!finished, step); // it killed itself at the step
            const Dataset seen = loadDataset(folder);
            QCOMPARE(datasetDigest(seen), expectNew ? newDigest : oldDigest);
            QCOMPARE(seen.name, std::string(expectNew ? "new" : "old"));
            QCOMPARE(visibleSiblings(folder), std::vector<std::string>{"campaign"});
            if (std::strcmp(step, "cleaned") != 0) QVERIFY(entryCount(folder.parent_path()) > 1); // a leftover
        }
        // The next save removes the dead process's leftovers.
        saveDataset(oldData, folder);
        QCOMPARE(entryCount(folder.parent_path()), size_t(1));
        QCOMPARE(datasetDigest(loadDataset(folder)), oldDigest);
    }

    void saveKilledAtRandomTimesLeavesOldOrNew() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "big";
        const Dataset a = makeDataset("a", 25, 1000, 7);
        const Dataset b = makeDataset("b", 28, 900, 900);
        const std::string digestA = datasetDigest(a), digestB = datasetDigest(b);
        saveDataset(a, folder);
        // Time one save in a child process (fork, copy-on-write, exit), run to the end: b over a.
        const auto start = std::chrono::steady_clock::now();
        QVERIFY(runChildAndKill([&] { saveDataset(b, folder); }, std::chrono::seconds(60)));
        const auto saveTime = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start);
        QCOMPARE(datasetDigest(loadDataset(folder)), digestB);
        std::string current = digestB;
        int sawOld = 0, sawNew = 0;
        constexpr int kKills = 12;
        for (int i = 0; i < kKills; ++i) {
            // Spread the kills evenly over 0 .. 1.2 x the time a save takes.
            const auto delay = saveTime * (12 * i) / (10 * (kKills - 1));
            const bool toB = current == digestA;
            const std::string target = toB ? digestB : digestA;
            runChildAndKill([&] { saveDataset(toB ? b : a, folder); }, delay);
            const std::string seen = datasetDigest(loadDataset(folder));
            QVERIFY2(seen == current || seen == target,
                     qPrintable(QString("kill %1 after %2 us: neither the old nor the new dataset").arg(i).arg(delay.count())));
            (seen == current ? sawOld : sawNew) += 1;
            current = seen;
            QCOMPARE(visibleSiblings(folder), std::vector<std::string>{"big"});
        }
        qInfo("a save of %d trials took %lld ms; kills left the old dataset %d times, the new one %d times",
              int(b.trials.size()), static_cast<long long>(saveTime.count() / 1000), sawOld, sawNew);
        // One more save, to the end, also removes the killed saves' leftovers.
        const bool toB = current == digestA;
        saveDataset(toB ? b : a, folder);
        QCOMPARE(datasetDigest(loadDataset(folder)), toB ? digestB : digestA);
        QCOMPARE(entryCount(folder.parent_path()), size_t(1));
    }

    // --- Appender -----------------------------------------------------------------------------

    void appenderCreatesAppendsAndResumes() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "campaign";
        Dataset header;
        header.name = "4-snap box";
        header.frame = "tool";
        header.raw["cell"] = "UR3 #2";
        header.trials.push_back(makeTrial("ignored", 1, 10));
        {
            DatasetAppender appender(folder, header);
            QCOMPARE(appender.dataset().trials.size(), size_t(0));
            QCOMPARE(loadDataset(folder).trials.size(), size_t(0)); // a valid, empty dataset at once
            appender.append(makeTrial("p001", 1, 50));
            appender.append(makeTrial("p002", 2, 60, false));
            QVERIFY(appender.contains("p002"));
            QVERIFY(!appender.contains("ignored"));
        }
        DatasetAppender resumed(folder, Dataset{});
        QCOMPARE(resumed.dataset().name, std::string("4-snap box"));
        QCOMPARE(resumed.dataset().frame, std::string("tool"));
        QCOMPARE(resumed.dataset().trials.size(), size_t(2));
        QVERIFY(resumed.contains("p001"));
        try {
            resumed.append(makeTrial("p001", 5, 10));
            QFAIL("expected a DataError");
        } catch (const DataError& error) {
            QVERIFY2(std::string(error.what()).find("trial \"p001\" is already in the dataset") != std::string::npos, error.what());
        }
        QVERIFY_THROWS_EXCEPTION(DataError, resumed.append(makeTrial("p/3", 5, 10)));
        Trial clash = makeTrial("p003", 3, 10, false);
        clash.phaseFiles[Phase::Assembly] = "trials/p001_assembly.csv";
        QVERIFY_THROWS_EXCEPTION(DataError, resumed.append(clash)); // would overwrite p001's samples
        resumed.append(makeTrial("p003", 3, 70));

        const Dataset loaded = loadDataset(folder);
        QCOMPARE(loaded.trials.size(), size_t(3));
        COMPARE_JSON(loaded.raw["cell"], json("UR3 #2"));
        Dataset expected = header;
        expected.trials = {makeTrial("p001", 1, 50), makeTrial("p002", 2, 60, false), makeTrial("p003", 3, 70)};
        QCOMPARE(datasetDigest(loaded), datasetDigest(expected));
        QCOMPARE(datasetDigest(resumed.dataset()), datasetDigest(expected));
    }

    // A folder that is neither new, empty, a dataset nor a campaign being started is refused
    // before anything is written into it (it would have become a dataset around foreign files).
    void appenderRefusesAFolderThatIsNotADataset() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "photos";
        fs::create_directories(folder);
        { std::ofstream(folder / "holiday.jpg") << "not a trial"; }
        try {
            DatasetAppender appender(folder, Dataset{});
            QFAIL("expected a DataError");
        } catch (const DataError& error) {
            const std::string what = error.what();
            QVERIFY2(what.find(folder.string()) != std::string::npos, error.what());
            QVERIFY2(what.find("not a dataset") != std::string::npos, error.what());
            QVERIFY2(what.find("holiday.jpg") != std::string::npos, error.what());
        }
        QVERIFY(!fs::exists(folder / "dataset.json"));
        QVERIFY(!fs::exists(folder / "trials"));
        // A file where the folder should be is named too.
        const fs::path file = fs::path(dir.path().toStdString()) / "file";
        { std::ofstream(file) << "x"; }
        QVERIFY_THROWS_EXCEPTION(DataError, DatasetAppender(file, Dataset{}));
        QVERIFY_THROWS_EXCEPTION(DataError, requireFolderForNewDataset(folder));
    }

    void appenderAcceptsACampaignBeingStarted() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        // New, empty, and a campaign's plan and state with the empty trials/ of a crash before the
        // first dataset.json: all may become a dataset.
        fs::create_directories(root / "empty");
        fs::create_directories(root / "campaign" / "trials");
        { std::ofstream(root / "campaign" / "campaign.json") << "{}"; }
        { std::ofstream(root / "campaign" / "campaign-state.json") << "{}"; }
        for (const char* name : {"new", "empty", "campaign"}) {
            requireFolderForNewDataset(root / name);
            DatasetAppender appender(root / name, Dataset{});
            appender.append(makeTrial("p001", 1, 50));
            QCOMPARE(loadDataset(root / name).trials.size(), size_t(1));
        }
        QVERIFY(fs::exists(root / "campaign" / "campaign.json"));
        // A trials/ that holds files is not the empty leftover: refused.
        fs::create_directories(root / "stale" / "trials");
        { std::ofstream(root / "stale" / "trials" / "x_assembly.csv") << "t"; }
        QVERIFY_THROWS_EXCEPTION(DataError, DatasetAppender(root / "stale", Dataset{}));
    }

    void appendingDoesNotRewriteExistingTrials() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "campaign";
        DatasetAppender appender(folder, Dataset{});
        appender.append(makeTrial("p001", 1, 50));
        struct stat csvBefore {}, jsonBefore {};
        ::stat((folder / "trials/p001_assembly.csv").c_str(), &csvBefore);
        ::stat((folder / "dataset.json").c_str(), &jsonBefore);
        const std::string csvText = readAll(folder / "trials/p001_assembly.csv");
        appender.append(makeTrial("p002", 2, 50));
        struct stat csvAfter {}, jsonAfter {};
        ::stat((folder / "trials/p001_assembly.csv").c_str(), &csvAfter);
        ::stat((folder / "dataset.json").c_str(), &jsonAfter);
        QCOMPARE(csvAfter.st_ino, csvBefore.st_ino);
        QCOMPARE(csvAfter.st_mtim.tv_nsec, csvBefore.st_mtim.tv_nsec);
        QCOMPARE(readAll(folder / "trials/p001_assembly.csv"), csvText);
        QVERIFY(jsonAfter.st_ino != jsonBefore.st_ino); // dataset.json was replaced, not edited in place
    }

    void appenderKilledAndResumedLosesAndDuplicatesNothing() {
        QTemporaryDir dir;
        constexpr int kTrials = 40;
        std::vector<Trial> plan;
        for (int i = 0; i < kTrials; ++i) plan.push_back(makeTrial("t" + std::to_string(i), unsigned(i) + 40, 300 + size_t(i) * 7));
        Dataset expected;
        expected.trials = plan;
        const std::string expectedDigest = datasetDigest(expected);

        // The campaign: append every planned trial not yet listed (what CampaignRunner does).
        const auto campaign = [&plan](const fs::path& folder) {
            DatasetAppender appender(folder, Dataset{});
            for (const Trial& trial : plan)
                if (!appender.contains(trial.id)) appender.append(trial);
        };
        const int delaysMs[][4] = {{0, 0, 0, 0}, {3, 10, 25, 50}, {15, 40, 5, 80}, {60, 2, 30, 120}};
        int run = 0;
        for (const auto& delays : delaysMs) {
            const fs::path folder = fs::path(dir.path().toStdString()) / ("run" + std::to_string(run++));
            for (int delayMs : delays) {
                runChildAndKill([&] { campaign(folder); }, std::chrono::milliseconds(delayMs));
                if (!fs::exists(folder / "dataset.json")) continue; // killed before it was created
                // What is listed is exactly a prefix of the plan, sample for sample.
                const Dataset seen = loadDataset(folder);
                QVERIFY(seen.trials.size() <= plan.size());
                for (size_t i = 0; i < seen.trials.size(); ++i) {
                    QCOMPARE(seen.trials[i].id, plan[i].id);
                    Dataset one, planned;
                    one.trials = {seen.trials[i]};
                    planned.trials = {plan[i]};
                    QCOMPARE(datasetDigest(one), datasetDigest(planned));
                }
            }
            campaign(folder); // resume to the end in this process
            const Dataset done = loadDataset(folder);
            QCOMPARE(done.trials.size(), size_t(kTrials));
            QCOMPARE(datasetDigest(done), expectedDigest);
            for (const auto& entry : fs::directory_iterator(folder))
                QVERIFY2(!entry.path().filename().string().starts_with("."), entry.path().c_str()); // cleaned
        }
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
};

QTEST_APPLESS_MAIN(TestDataset)
#include "tst_dataset.moc"
