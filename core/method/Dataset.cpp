// SPDX-License-Identifier: Apache-2.0
#include "method/Dataset.h"

#include "method/JsonFields.h"

#include "method/AtomicFile.h"
#include "method/Error.h"
#include "method/Sha256.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace snapid {

// The folder layout and every rule below come from shared/spec/dataset-format.md (version 1).
// Reading checks everything before returning anything (all-or-nothing); writing checks the same
// rules first, so a saved folder always loads again.

namespace {

constexpr std::string_view kFormatName = "snapid-dataset";
constexpr int kFormatVersion = 1;
constexpr const char* kDatasetFile = "dataset.json";
constexpr const char* kTrialsFolder = "trials";
constexpr int kCsvColumnCount = 1 + kChannelCount;
constexpr std::array<std::string_view, kCsvColumnCount> kCsvColumns{"t",  "fx", "fy", "fz",
                                                                    "tx", "ty", "tz"};
constexpr std::string_view kCsvHeader = "t,fx,fy,fz,tx,ty,tz";
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
constexpr int kMinState = 1;
constexpr int kMaxState = 9;

void (*saveStepHook)(const char*) = nullptr;

void reportSaveStep(const char* step) {
    if (saveStepHook) saveStepHook(step);
}

// ---------------------------------------------------------------------------------------------
// Text helpers

std::string_view trimmed(std::string_view text) {
    const auto isSpace = [](char c) { return c == ' ' || c == '\t'; };
    while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
    while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
    return text;
}

std::string inQuotes(std::string_view text) {
    constexpr size_t kMaxShown = 60;
    if (text.size() > kMaxShown) return "\"" + std::string(text.substr(0, kMaxShown)) + "...\"";
    return "\"" + std::string(text) + "\"";
}

/// Shortest text that reads back as exactly `value` (std::to_chars without a format).
std::string numberText(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string errnoText(int error) { return std::error_code(error, std::generic_category()).message(); }

std::string readFileText(const fs::path& file) {
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw DataError(file.string() + ": cannot open: " + errnoText(errno));
    std::string text;
    struct stat info {};
    if (::fstat(fd, &info) == 0 && info.st_size > 0) text.reserve(size_t(info.st_size));
    char chunk[1 << 16];
    for (;;) {
        const ssize_t got = ::read(fd, chunk, sizeof chunk);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) {
            const int error = errno;
            ::close(fd);
            throw DataError(file.string() + ": cannot read: " + errnoText(error));
        }
        if (got == 0) break;
        text.append(chunk, size_t(got));
    }
    ::close(fd);
    return text;
}

// ---------------------------------------------------------------------------------------------
// Phase CSV

enum class NumberProblem { None, Empty, NotANumber, OutOfRange, NotFinite };

NumberProblem parseNumber(std::string_view field, double& value) {
    if (field.empty()) return NumberProblem::Empty;
    const char* first = field.data();
    const char* last = first + field.size();
    // from_chars refuses a leading '+', which spreadsheets sometimes write.
    if (*first == '+' && field.size() > 1 && first[1] != '+' && first[1] != '-') ++first;
    const auto [end, error] = std::from_chars(first, last, value);
    if (error == std::errc::result_out_of_range) return NumberProblem::OutOfRange;
    if (error != std::errc() || end != last) return NumberProblem::NotANumber;
    if (!std::isfinite(value)) return NumberProblem::NotFinite;
    return NumberProblem::None;
}

std::string describeNumberProblem(NumberProblem problem, int column, std::string_view field) {
    const std::string where = "column " + std::string(kCsvColumns[size_t(column)]) + ": ";
    switch (problem) {
    case NumberProblem::Empty: return where + "empty value";
    case NumberProblem::NotANumber: return where + inQuotes(field) + " is not a number";
    case NumberProblem::OutOfRange: return where + inQuotes(field) + " is out of the range of a double";
    case NumberProblem::NotFinite: return where + inQuotes(field) + ": NaN and infinity are not allowed";
    case NumberProblem::None: break;
    }
    return where + "bad value";
}

bool isCsvHeader(std::string_view line) {
    size_t start = 0;
    for (int column = 0; column < kCsvColumnCount; ++column) {
        size_t comma = line.find(',', start);
        if (comma == std::string_view::npos) {
            if (column != kCsvColumnCount - 1) return false;
            comma = line.size();
        }
        if (trimmed(line.substr(start, comma - start)) != kCsvColumns[size_t(column)]) return false;
        start = comma + 1;
    }
    return start == line.size() + 1;
}

/// Parses the text of a phase CSV; `file` names it in errors ("FILE:LINE: what").
Profile parsePhaseCsv(std::string_view text, const std::string& file) {
    const auto failure = [&file](size_t line, const std::string& what) {
        return DataError(file + ":" + std::to_string(line) + ": " + what);
    };
    if (text.starts_with("\xFF\xFE") || text.starts_with("\xFE\xFF"))
        throw failure(1, "the file is UTF-16; save it as UTF-8");
    if (text.starts_with(kUtf8Bom)) text.remove_prefix(kUtf8Bom.size());

    Profile profile;
    const size_t lineEstimate = size_t(std::count(text.begin(), text.end(), '\n')) + 1;
    profile.t.reserve(lineEstimate);
    for (auto& channel : profile.channels) channel.reserve(lineEstimate);

    bool headerSeen = false;
    size_t firstBlankLine = 0; // a blank line after the header; only more blanks or comments may follow
    size_t lineNumber = 0;
    size_t previousLine = 0;
    double previousT = 0.0;
    for (size_t position = 0; position < text.size();) {
        size_t end = text.find('\n', position);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(position, end - position);
        position = end + 1;
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        const std::string_view content = trimmed(line);

        if (content.empty()) {
            if (headerSeen && firstBlankLine == 0) firstBlankLine = lineNumber;
            continue;
        }
        if (content.front() == '#') continue;
        if (firstBlankLine != 0)
            throw failure(firstBlankLine, "blank line followed by more data on line " +
                                              std::to_string(lineNumber) +
                                              " (only trailing blank lines are allowed)");
        if (!headerSeen) {
            if (!isCsvHeader(content))
                throw failure(lineNumber, "expected the header line \"" + std::string(kCsvHeader) +
                                              "\", got " + inQuotes(content));
            headerSeen = true;
            continue;
        }

        const size_t columns = size_t(std::count(content.begin(), content.end(), ',')) + 1;
        if (columns != size_t(kCsvColumnCount))
            throw failure(lineNumber, "expected " + std::to_string(kCsvColumnCount) +
                                          " columns, got " + std::to_string(columns));
        std::array<double, kCsvColumnCount> values{};
        size_t fieldStart = 0;
        for (int column = 0; column < kCsvColumnCount; ++column) {
            size_t comma = content.find(',', fieldStart);
            if (comma == std::string_view::npos) comma = content.size();
            const std::string_view field = trimmed(content.substr(fieldStart, comma - fieldStart));
            fieldStart = comma + 1;
            const NumberProblem problem = parseNumber(field, values[size_t(column)]);
            if (problem != NumberProblem::None)
                throw failure(lineNumber, describeNumberProblem(problem, column, field));
        }
        if (previousLine != 0 && !(values[0] > previousT))
            throw failure(lineNumber, "t = " + numberText(values[0]) +
                                          " is not greater than t = " + numberText(previousT) +
                                          " on line " + std::to_string(previousLine) +
                                          " (t must be strictly increasing)");
        previousT = values[0];
        previousLine = lineNumber;
        profile.t.push_back(values[0]);
        for (int c = 0; c < kChannelCount; ++c) profile.channels[size_t(c)].push_back(values[size_t(c) + 1]);
    }
    if (!headerSeen)
        throw failure(std::max<size_t>(lineNumber, 1),
                      "no header line \"" + std::string(kCsvHeader) + "\" (the file has no data)");
    if (profile.empty()) throw failure(lineNumber, "no samples after the header line");
    return profile;
}

// ---------------------------------------------------------------------------------------------
// dataset.json reading

std::string describeJson(const json& value) {
    switch (value.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return inQuotes(value.get_ref<const std::string&>());
    case json::value_t::discarded: return "nothing";
    default: return value.dump();
    }
}

/// Throws DataError "FILE: FIELD: what" for a field of dataset.json.
class DatasetFields {
public:
    explicit DatasetFields(std::string file) : _file(std::move(file)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& what) const {
        throw DataError(_file + ": " + (field.empty() ? std::string() : field + ": ") + what);
    }

    static const json* member(const json& object, const char* key) {
        const auto it = object.find(key);
        return it == object.end() ? nullptr : &*it;
    }

    const json& required(const json& object, const std::string& parent, const char* key,
                         const std::string& expected) const {
        const json* value = member(object, key);
        if (!value) fail(join(parent, key), "missing (expected " + expected + ")");
        return *value;
    }

    std::string string(const json& value, const std::string& field) const {
        if (!value.is_string()) fail(field, "expected a string, got " + describeJson(value));
        return value.get<std::string>();
    }

    double finiteNumber(const json& value, const std::string& field) const {
        if (!value.is_number()) fail(field, "expected a number, got " + describeJson(value));
        return value.get<double>(); // JSON has no NaN or infinity; huge integers convert finitely
    }

    /// An integer in [low, high]; 12.0 or "3" are refused.
    int integerIn(const json& value, const std::string& field, int low, int high) const {
        const std::string expected = "expected an integer " + std::to_string(low) + ".." +
                                     std::to_string(high) + ", got " + describeJson(value);
        if (value.is_number_unsigned()) {
            const auto v = value.get<uint64_t>();
            if (v < uint64_t(std::max(low, 0)) || v > uint64_t(high)) fail(field, expected);
            return int(v);
        }
        if (value.is_number_integer()) {
            const auto v = value.get<int64_t>();
            if (v < low || v > high) fail(field, expected);
            return int(v);
        }
        fail(field, expected);
    }

    static std::string join(const std::string& parent, const char* key) {
        return parent.empty() ? std::string(key) : parent + "." + key;
    }

private:
    std::string _file;
};

/// Why `path` may not be a phase file path inside the dataset folder, or empty when it may.
std::string relativePathProblem(const std::string& path) {
    if (path.empty()) return "empty path";
    if (path.find('\0') != std::string::npos) return "the path contains a NUL character";
    const fs::path p(path);
    if (p.has_root_directory() || p.has_root_name())
        return "absolute path " + inQuotes(path) + " (paths are relative to the dataset folder)";
    const fs::path normal = p.lexically_normal();
    if (!normal.empty() && *normal.begin() == "..")
        return "path " + inQuotes(path) + " leaves the dataset folder";
    if (!normal.has_filename() || normal == "." || normal.filename() == "..")
        return "path " + inQuotes(path) + " does not name a file";
    if (normal == kDatasetFile) return "path " + inQuotes(path) + " is the dataset.json file itself";
    return {};
}

std::string normalisedRelativePath(const std::string& path) {
    return fs::path(path).lexically_normal().generic_string();
}

/// Reads one trial object of dataset.json; the phase profiles are read later.
Trial trialFromJson(const json& object, const std::string& field, const DatasetFields& fields) {
    if (!object.is_object()) fields.fail(field, "expected a trial object, got " + describeJson(object));
    Trial trial;
    trial.raw = object;

    const std::string idField = field + ".id";
    trial.id = fields.string(fields.required(object, field, "id", "a trial id"), idField);
    if (!isValidTrialId(trial.id))
        fields.fail(idField, inQuotes(trial.id) + " is not a valid trial id (one or more of A-Z a-z 0-9 _ . -)");

    if (const json* offset = DatasetFields::member(object, "offset")) {
        const std::string offsetField = field + ".offset";
        if (!offset->is_object())
            fields.fail(offsetField, "expected an object {dx_mm, dtheta_z_deg}, got " + describeJson(*offset));
        Offset value;
        value.dx_mm = fields.finiteNumber(fields.required(*offset, offsetField, "dx_mm", "a number"),
                                          offsetField + ".dx_mm");
        value.dtheta_z_deg = fields.finiteNumber(
            fields.required(*offset, offsetField, "dtheta_z_deg", "a number"), offsetField + ".dtheta_z_deg");
        trial.offset = value;
    }
    if (const json* state = DatasetFields::member(object, "state"))
        trial.state = fields.integerIn(*state, field + ".state", kMinState, kMaxState);
    if (const json* outcome = DatasetFields::member(object, "outcome")) {
        const std::string outcomeField = field + ".outcome";
        if (!outcome->is_string() || (*outcome != "success" && *outcome != "failure"))
            fields.fail(outcomeField, "expected \"success\" or \"failure\", got " + describeJson(*outcome));
        trial.outcome = outcome->get<std::string>();
    }

    const std::string phasesField = field + ".phases";
    const json& phases = fields.required(object, field, "phases", "an object of phase files");
    if (!phases.is_object())
        fields.fail(phasesField, "expected an object of phase files, got " + describeJson(phases));
    for (const auto& [key, value] : phases.items()) {
        const std::string phaseField = phasesField + "." + key;
        const auto phase = phaseFromKey(key);
        if (!phase) fields.fail(phaseField, "unknown phase (expected assembly, probe_px or probe_nx)");
        const std::string path = fields.string(value, phaseField);
        if (const std::string problem = relativePathProblem(path); !problem.empty())
            fields.fail(phaseField, problem);
        trial.phaseFiles[*phase] = path;
    }
    if (!trial.phaseFiles.count(Phase::Assembly))
        fields.fail(phasesField + ".assembly", "missing (every trial needs its assembly phase file)");
    return trial;
}

// ---------------------------------------------------------------------------------------------
// Checks before writing: the same rules as reading, phrased for data in memory.

[[noreturn]] void failTrial(const std::string& where, const Trial& trial, size_t index,
                            const std::string& what) {
    throw DataError(where + ": trials[" + std::to_string(index) + "] (" + inQuotes(trial.id) + "): " + what);
}

void checkProfileForWriting(const Profile& profile, const std::string& what,
                            const std::function<void(const std::string&)>& fail) {
    if (profile.empty()) fail(what + ": no samples");
    for (int c = 0; c < kChannelCount; ++c)
        if (profile.channels[size_t(c)].size() != profile.t.size())
            fail(what + ": channel " + std::string(kCsvColumns[size_t(c) + 1]) + " has " +
                 std::to_string(profile.channels[size_t(c)].size()) + " samples but t has " +
                 std::to_string(profile.t.size()));
    for (size_t i = 0; i < profile.size(); ++i) {
        if (!std::isfinite(profile.t[i])) fail(what + ": sample " + std::to_string(i) + ": t is not finite");
        if (i > 0 && !(profile.t[i] > profile.t[i - 1]))
            fail(what + ": sample " + std::to_string(i) + ": t = " + numberText(profile.t[i]) +
                 " is not greater than the previous t = " + numberText(profile.t[i - 1]));
        for (int c = 0; c < kChannelCount; ++c)
            if (!std::isfinite(profile.channels[size_t(c)][i]))
                fail(what + ": sample " + std::to_string(i) + ": " +
                     std::string(kCsvColumns[size_t(c) + 1]) + " is NaN or infinite");
    }
}

/// Checks one trial against the format; returns the normalised relative paths of its phase files.
std::vector<std::string> checkTrialForWriting(const Trial& trial, size_t index, const std::string& where) {
    const auto fail = [&](const std::string& what) { failTrial(where, trial, index, what); };
    if (!isValidTrialId(trial.id)) fail("the id is not valid (one or more of A-Z a-z 0-9 _ . -)");
    if (trial.offset && (!std::isfinite(trial.offset->dx_mm) || !std::isfinite(trial.offset->dtheta_z_deg)))
        fail("the offset is not finite");
    if (trial.state && (*trial.state < kMinState || *trial.state > kMaxState))
        fail("state " + std::to_string(*trial.state) + " is outside 1..9");
    if (trial.outcome && *trial.outcome != "success" && *trial.outcome != "failure")
        fail("outcome " + inQuotes(*trial.outcome) + " is neither \"success\" nor \"failure\"");
    if (!trial.hasPhase(Phase::Assembly)) fail("no assembly phase");
    std::vector<std::string> files;
    for (const auto& [phase, profile] : trial.phases) {
        const std::string phaseName = "phase " + std::string(phaseKey(phase));
        checkProfileForWriting(profile, phaseName, fail);
        const std::string file = trialPhaseFile(trial, phase);
        if (const std::string problem = relativePathProblem(file); !problem.empty())
            fail(phaseName + ": " + problem);
        files.push_back(normalisedRelativePath(file));
    }
    return files;
}

void checkHeaderForWriting(const Dataset& dataset, const std::string& where) {
    if (!std::isfinite(dataset.sampleRateHz) || dataset.sampleRateHz <= 0)
        throw DataError(where + ": sample_rate_hz must be a positive number, got " +
                        numberText(dataset.sampleRateHz));
    if (dataset.frame != "sensor" && dataset.frame != "tool")
        throw DataError(where + ": frame must be \"sensor\" or \"tool\", got " + inQuotes(dataset.frame));
}

/// Checks a whole dataset; returns every phase file (relative path, profile) to write.
std::vector<std::pair<std::string, const Profile*>> planFolder(const Dataset& dataset,
                                                               const std::string& where) {
    checkHeaderForWriting(dataset, where);
    std::vector<std::pair<std::string, const Profile*>> files;
    std::map<std::string, size_t> firstIndexOfId;
    std::map<std::string, std::string> ownerOfFile;
    for (size_t i = 0; i < dataset.trials.size(); ++i) {
        const Trial& trial = dataset.trials[i];
        const auto [it, inserted] = firstIndexOfId.emplace(trial.id, i);
        if (!inserted)
            failTrial(where, trial, i, "duplicate id (also trials[" + std::to_string(it->second) + "])");
        const std::vector<std::string> trialFiles = checkTrialForWriting(trial, i, where);
        size_t k = 0;
        for (const auto& [phase, profile] : trial.phases) {
            const std::string owner = trial.id + " " + std::string(phaseKey(phase));
            const auto [fileIt, fresh] = ownerOfFile.emplace(trialFiles[k], owner);
            if (!fresh)
                failTrial(where, trial, i, "phase " + std::string(phaseKey(phase)) + ": file " +
                                               inQuotes(trialFiles[k]) + " is also used by " + fileIt->second);
            files.emplace_back(trialFiles[k], &profile);
            ++k;
        }
    }
    return files;
}

std::string datasetJsonText(const Dataset& dataset, const std::string& where) {
    try {
        return datasetJson(dataset).dump(2) + "\n";
    } catch (const json::type_error& error) { // e.g. a name that is not valid UTF-8
        throw DataError(where + ": cannot write dataset.json: " + error.what());
    }
}

// ---------------------------------------------------------------------------------------------
// Canonical serialisation for the digest

/// Feeds fixed-width little-endian fields into a Sha256, buffered.
class CanonicalStream {
public:
    void bytes(const void* data, size_t size) {
        const auto* p = static_cast<const uint8_t*>(data);
        _buffer.insert(_buffer.end(), p, p + size);
        if (_buffer.size() >= kFlushBytes) flush();
    }
    void u8(uint8_t v) { bytes(&v, 1); }
    void u64(uint64_t v) {
        uint8_t le[8];
        for (int i = 0; i < 8; ++i) le[i] = uint8_t(v >> (8 * i));
        bytes(le, 8);
    }
    void f64(double v) {
        if (v == 0.0) v = 0.0; // -0 and +0 are the same sample value
        u64(std::bit_cast<uint64_t>(v));
    }
    void text(std::string_view s) {
        u64(s.size());
        bytes(s.data(), s.size());
    }
    std::string hexDigest() {
        flush();
        return _sha.hexDigest();
    }

private:
    static constexpr size_t kFlushBytes = 1 << 16;
    void flush() {
        _sha.update(_buffer.data(), _buffer.size());
        _buffer.clear();
    }
    std::vector<uint8_t> _buffer;
    Sha256 _sha;
};

} // namespace

// ---------------------------------------------------------------------------------------------
// Public API

const Profile& Trial::phase(Phase p) const {
    const auto it = phases.find(p);
    if (it == phases.end())
        throw std::out_of_range("trial " + id + " has no " + std::string(phaseKey(p)) + " phase");
    return it->second;
}

const Trial* Dataset::findTrial(const std::string& id) const {
    for (const Trial& trial : trials)
        if (trial.id == id) return &trial;
    return nullptr;
}

bool isValidTrialId(std::string_view id) {
    if (id.empty()) return false;
    return std::all_of(id.begin(), id.end(), [](char c) {
        return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
               c == '_' || c == '.' || c == '-';
    });
}

std::string trialPhaseFile(const Trial& trial, Phase phase) {
    const auto it = trial.phaseFiles.find(phase);
    if (it != trial.phaseFiles.end() && !it->second.empty()) return it->second;
    return std::string(kTrialsFolder) + "/" + trial.id + "_" + std::string(phaseKey(phase)) + ".csv";
}

std::string trialSnapshotFile(const std::string& trialId) {
    return std::string(kTrialsFolder) + "/" + trialId + ".jpg";
}

namespace detail {
void setSaveStepHookForTesting(void (*hook)(const char* step)) { saveStepHook = hook; }
} // namespace detail

Profile readPhaseCsv(const fs::path& file) { return parsePhaseCsv(readFileText(file), file.string()); }

std::string phaseCsvText(const Profile& profile) {
    for (int c = 0; c < kChannelCount; ++c)
        if (profile.channels[size_t(c)].size() != profile.t.size())
            throw std::invalid_argument("phaseCsvText: channel " + std::string(kCsvColumns[size_t(c) + 1]) +
                                        " has " + std::to_string(profile.channels[size_t(c)].size()) +
                                        " samples, t has " + std::to_string(profile.t.size()));
    constexpr size_t kTypicalBytesPerValue = 12;
    std::string text;
    text.reserve(kCsvHeader.size() + 1 + profile.size() * kCsvColumnCount * kTypicalBytesPerValue);
    text += kCsvHeader;
    text += '\n';
    char buffer[32];
    for (size_t i = 0; i < profile.size(); ++i) {
        for (int column = 0; column < kCsvColumnCount; ++column) {
            const double value = column == 0 ? profile.t[i] : profile.channels[size_t(column) - 1][i];
            const auto result = std::to_chars(buffer, buffer + sizeof buffer, value); // shortest round trip
            text.append(buffer, result.ptr);
            text += column + 1 < kCsvColumnCount ? ',' : '\n';
        }
    }
    return text;
}

json datasetJson(const Dataset& dataset) {
    json root = dataset.raw.is_object() ? dataset.raw : json::object();
    root["format"] = kFormatName;
    root["version"] = kFormatVersion;
    root["name"] = dataset.name;
    if (dataset.created.empty())
        root.erase("created");
    else
        root["created"] = dataset.created;
    root["sample_rate_hz"] = dataset.sampleRateHz;
    root["frame"] = dataset.frame;

    json trials = json::array();
    for (const Trial& trial : dataset.trials) {
        json object = trial.raw.is_object() ? trial.raw : json::object();
        object["id"] = trial.id;
        if (trial.offset) {
            // Merge into the offset object as read, so keys other tools put there survive.
            json offset = object.contains("offset") && object["offset"].is_object() ? object["offset"]
                                                                                     : json::object();
            offset["dx_mm"] = trial.offset->dx_mm;
            offset["dtheta_z_deg"] = trial.offset->dtheta_z_deg;
            object["offset"] = std::move(offset);
        } else {
            object.erase("offset");
        }
        if (trial.state)
            object["state"] = *trial.state;
        else
            object.erase("state");
        if (trial.outcome)
            object["outcome"] = *trial.outcome;
        else
            object.erase("outcome");
        json phases = json::object();
        for (const auto& entry : trial.phases)
            phases[std::string(phaseKey(entry.first))] = trialPhaseFile(trial, entry.first);
        object["phases"] = std::move(phases);
        trials.push_back(std::move(object));
    }
    root["trials"] = std::move(trials);
    return root;
}

fs::path previousVersionPath(const fs::path& folder);

Dataset loadDataset(const fs::path& folder) {
    const fs::path jsonPath = folder / kDatasetFile;
    {
        const fs::path normal = fs::absolute(folder).lexically_normal();
        const fs::path previous = previousVersionPath(normal.filename().empty() ? normal.parent_path() : normal);
        if (!fs::exists(normal) && fs::is_directory(previous))
            throw DataError(folder.string() + ": missing, but an interrupted save left the previous version at " +
                            previous.string() + "; saving again restores it, or rename it back");
    }
    const std::string file = jsonPath.string();
    const json root = parseJsonText(readFileText(jsonPath), file);
    const DatasetFields fields(file);
    if (!root.is_object()) fields.fail("", "expected a JSON object at the top level, got " + describeJson(root));

    const json* format = DatasetFields::member(root, "format");
    if (!format) fields.fail("format", "missing; this is not a SnapID dataset (expected \"snapid-dataset\")");
    if (*format != kFormatName)
        fields.fail("format", "expected \"snapid-dataset\", got " + describeJson(*format) +
                                  "; this is not a SnapID dataset");
    const json* version = DatasetFields::member(root, "version");
    if (!version) fields.fail("version", "missing (expected 1)");
    if (!version->is_number_integer())
        fields.fail("version", "expected the integer 1, got " + describeJson(*version));
    if (*version != kFormatVersion)
        fields.fail("version", "unsupported dataset version " + version->dump() +
                                   "; this SnapID reads version 1 only");

    Dataset dataset;
    dataset.raw = root;
    if (const json* name = DatasetFields::member(root, "name")) dataset.name = fields.string(*name, "name");
    if (const json* created = DatasetFields::member(root, "created"))
        dataset.created = fields.string(*created, "created");
    if (const json* rate = DatasetFields::member(root, "sample_rate_hz")) {
        dataset.sampleRateHz = fields.finiteNumber(*rate, "sample_rate_hz");
        if (!(dataset.sampleRateHz > 0))
            fields.fail("sample_rate_hz", "expected a positive number, got " + describeJson(*rate));
    }
    if (const json* frame = DatasetFields::member(root, "frame")) {
        if (!frame->is_string() || (*frame != "sensor" && *frame != "tool"))
            fields.fail("frame", "expected \"sensor\" or \"tool\", got " + describeJson(*frame));
        dataset.frame = frame->get<std::string>();
    }

    const json& trials = fields.required(root, "", "trials", "an array of trials");
    if (!trials.is_array()) fields.fail("trials", "expected an array of trials, got " + describeJson(trials));
    std::map<std::string, size_t> indexOfId;
    dataset.trials.reserve(trials.size());
    for (size_t i = 0; i < trials.size(); ++i) {
        const std::string field = "trials[" + std::to_string(i) + "]";
        Trial trial = trialFromJson(trials[i], field, fields);
        const auto [it, inserted] = indexOfId.emplace(trial.id, i);
        if (!inserted)
            fields.fail(field + ".id", "duplicate id " + inQuotes(trial.id) + " (also trials[" +
                                           std::to_string(it->second) + "])");
        dataset.trials.push_back(std::move(trial));
    }

    // Every field is valid; now the samples (the slow part), still before returning anything.
    for (Trial& trial : dataset.trials)
        for (const auto& [phase, path] : trial.phaseFiles) trial.phases[phase] = readPhaseCsv(folder / path);
    return dataset;
}

// Where the fallback swap keeps the previous version of `folder` for a moment.
fs::path previousVersionPath(const fs::path& folder) {
    return folder.parent_path() / (folder.filename().string() + ".snapid-previous");
}

void saveDataset(const Dataset& dataset, const fs::path& requestedFolder) {
    fs::path folder = fs::absolute(requestedFolder).lexically_normal();
    if (folder.filename().empty()) folder = folder.parent_path(); // "out/" -> "out"
    if (fs::is_symlink(folder)) folder = fs::canonical(folder);   // replace the target, keep the link
    const std::string where = "cannot save the dataset to " + folder.string();

    // Everything that can be wrong with the data is found before the disk is touched.
    const auto files = planFolder(dataset, where);
    const std::string jsonText = datasetJsonText(dataset, where);

    std::error_code error;
    // A save interrupted between the two renames of the fallback below left the previous
    // version beside the folder: put it back before anything else.
    const fs::path previous = previousVersionPath(folder);
    if (!fs::exists(fs::symlink_status(folder)) && fs::is_directory(previous)) fs::rename(previous, folder);
    const bool targetExists = fs::exists(fs::symlink_status(folder));
    if (targetExists) {
        if (!fs::is_directory(folder)) throw std::runtime_error(where + ": it exists and is not a folder");
        // Never swap away (and then delete) a folder that is not a dataset, e.g. a home folder.
        if (!fs::is_empty(folder) && !fs::exists(folder / kDatasetFile))
            throw std::runtime_error(where + ": the folder exists, is not empty and has no dataset.json; "
                                             "refusing to replace it");
    }
    const fs::path parent = folder.parent_path();
    fs::create_directories(parent);
    removeStaleTemporaries(parent);

    const fs::path temporary = temporarySiblingPath(folder);
    if (!fs::create_directory(temporary, error) || error)
        throw std::runtime_error(where + ": cannot create " + temporary.string() + ": " + error.message());
    try {
        std::set<fs::path> directories{temporary}; // created so far
        const auto ensureDirectory = [&](const fs::path& directory) {
            if (directories.insert(directory).second) fs::create_directories(directory);
        };
        ensureDirectory(temporary / kTrialsFolder);
        for (const auto& [relative, profile] : files) {
            const fs::path path = temporary / relative;
            ensureDirectory(path.parent_path());
            writeFileUnsynced(path, phaseCsvText(*profile));
        }
        // Carry the camera snapshots over, and the other files of the folder's top level (a
        // campaign's plan, run logs): a hard link costs nothing; copy across devices.
        const auto carryOver = [](const fs::path& from, const fs::path& to) {
            std::error_code linkError;
            fs::create_hard_link(from, to, linkError);
            if (linkError) fs::copy_file(from, to);
        };
        if (targetExists) {
            for (const auto& entry : fs::directory_iterator(folder)) {
                if (!entry.is_regular_file() || entry.path().filename() == kDatasetFile) continue;
                const fs::path to = temporary / entry.path().filename();
                if (!fs::exists(to)) carryOver(entry.path(), to);
            }
            for (const Trial& trial : dataset.trials) {
                const fs::path from = folder / trialSnapshotFile(trial.id);
                const fs::path to = temporary / trialSnapshotFile(trial.id);
                if (!fs::is_regular_file(from) || fs::exists(to)) continue;
                carryOver(from, to);
            }
        }
        writeFileUnsynced(temporary / kDatasetFile, jsonText);
        // One syncfs flushes every file and directory entry written above (a campaign has ~1000
        // files; fsync-ing each costs a journal commit apiece, seconds in all).
        syncFileSystemOf(temporary);
        reportSaveStep("written");

        if (!targetExists) {
            fs::rename(temporary, folder);
            syncDirectory(parent);
            reportSaveStep("swapped");
        } else if (exchangePaths(temporary, folder)) {
            // `temporary` now holds the old folder.
            syncDirectory(parent);
            reportSaveStep("swapped");
            fs::remove_all(temporary, error); // best effort; a leftover is removed by the next save
        } else {
            // No RENAME_EXCHANGE on this file system: two renames, with a short window in which
            // the folder is missing. The old copy waits under a name that stale-temporary cleanup
            // never touches, and the next save (or the error of a load) points back to it.
            fs::rename(folder, previous);
            syncDirectory(parent);
            fs::rename(temporary, folder);
            syncDirectory(parent);
            reportSaveStep("swapped");
            fs::remove_all(previous, error);
        }
        reportSaveStep("cleaned");
    } catch (const fs::filesystem_error& failure) {
        fs::remove_all(temporary, error);
        throw std::runtime_error(where + ": " + failure.what());
    } catch (...) {
        fs::remove_all(temporary, error);
        throw;
    }
}

std::string datasetDigest(const Dataset& dataset) {
    // Canonical form, version 1 (changing it changes every digest stored in model metadata):
    //   "snapid-dataset-digest-1", u64 trial count, then per trial in dataset order:
    //   text id; u8 has-offset [f64 dx_mm, f64 dtheta_z_deg]; u8 has-state [u64 state];
    //   u8 has-outcome [text outcome]; u64 phase count; per phase in the order assembly,
    //   probe_px, probe_nx: text key, u64 sample count, then per sample f64 t fx fy fz tx ty tz.
    // text = u64 byte length + bytes; u64 little-endian; f64 = IEEE 754 binary64 bits as u64,
    // with -0 written as +0. File names, JSON formatting and unknown keys do not enter.
    CanonicalStream stream;
    constexpr std::string_view kMagic = "snapid-dataset-digest-1";
    stream.bytes(kMagic.data(), kMagic.size());
    stream.u64(dataset.trials.size());
    for (const Trial& trial : dataset.trials) {
        stream.text(trial.id);
        stream.u8(trial.offset ? 1 : 0);
        if (trial.offset) {
            stream.f64(trial.offset->dx_mm);
            stream.f64(trial.offset->dtheta_z_deg);
        }
        stream.u8(trial.state ? 1 : 0);
        if (trial.state) stream.u64(uint64_t(int64_t(*trial.state)));
        stream.u8(trial.outcome ? 1 : 0);
        if (trial.outcome) stream.text(*trial.outcome);
        stream.u64(trial.phases.size());
        for (Phase phase : kAllPhases) {
            const auto it = trial.phases.find(phase);
            if (it == trial.phases.end()) continue;
            const Profile& profile = it->second;
            stream.text(phaseKey(phase));
            stream.u64(profile.size());
            for (size_t i = 0; i < profile.size(); ++i) {
                stream.f64(profile.t[i]);
                for (const auto& channel : profile.channels) stream.f64(i < channel.size() ? channel[i] : 0.0);
            }
        }
    }
    return stream.hexDigest();
}

// ---------------------------------------------------------------------------------------------
// DatasetAppender

// A folder without dataset.json may become a dataset only when it holds nothing that could be
// lost or mixed in: the files of a campaign being started (the plan is written before the first
// trial, and the operator's skips beside it), an empty trials/ left by a crash just before the
// first dataset.json, and our own stale temporaries (removed first).
void requireFolderForNewDataset(const fs::path& folder) {
    const std::string where = "cannot create the dataset " + folder.string();
    std::error_code error;
    if (!fs::is_directory(folder, error)) {
        if (fs::exists(folder, error)) throw DataError(where + ": it is a file, not a folder");
        return;
    }
    removeStaleTemporaries(folder);
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (name == "campaign.json" || name == "campaign-state.json") continue;
        if (name == kTrialsFolder && entry.is_directory() && fs::is_empty(entry.path())) continue;
        throw DataError(where + ": the folder is not empty and is not a dataset (no " + std::string(kDatasetFile) +
                        "; it holds " + inQuotes(name) + "): choose a new or empty folder, or an existing dataset");
    }
}

DatasetAppender::DatasetAppender(fs::path folder, const Dataset& header) : _folder(std::move(folder)) {
    const fs::path jsonPath = _folder / kDatasetFile;
    if (fs::exists(jsonPath)) {
        _dataset = loadDataset(_folder); // resume: the listed trials are the committed ones
    } else {
        const std::string where = "cannot create the dataset " + _folder.string();
        requireFolderForNewDataset(_folder);
        checkHeaderForWriting(header, where);
        _dataset.name = header.name;
        _dataset.created = header.created;
        _dataset.sampleRateHz = header.sampleRateHz;
        _dataset.frame = header.frame;
        _dataset.raw = header.raw.is_object() ? header.raw : json::object();
        _dataset.raw.erase("trials");
        const bool folderExisted = fs::exists(_folder);
        fs::create_directories(_folder / kTrialsFolder);
        writeFileAtomically(jsonPath, datasetJsonText(_dataset, where));
        if (!folderExisted) syncDirectory(fs::absolute(_folder).parent_path());
    }
    fs::create_directories(_folder / kTrialsFolder);
    removeStaleTemporaries(_folder);
    for (const Trial& trial : _dataset.trials) {
        _trialIds.insert(trial.id);
        for (const auto& entry : trial.phases) _usedFiles.insert(normalisedRelativePath(trialPhaseFile(trial, entry.first)));
    }
}

bool DatasetAppender::contains(const std::string& trialId) const { return _trialIds.count(trialId) != 0; }

void DatasetAppender::append(const Trial& trial) {
    const std::string where = "cannot append to " + (_folder / kDatasetFile).string();
    if (!isValidTrialId(trial.id))
        throw DataError(where + ": " + inQuotes(trial.id) + " is not a valid trial id (one or more of A-Z a-z 0-9 _ . -)");
    if (contains(trial.id))
        throw DataError(where + ": trial " + inQuotes(trial.id) + " is already in the dataset");
    const std::vector<std::string> files = checkTrialForWriting(trial, _dataset.trials.size(), where);
    for (size_t k = 0; k < files.size(); ++k)
        if (_usedFiles.count(files[k]) || std::count(files.begin(), files.end(), files[k]) > 1)
            throw DataError(where + ": trial " + inQuotes(trial.id) + ": file " + inQuotes(files[k]) +
                            " is already used by another phase file");

    // The phase files of a trial that is not listed yet are invisible to readers, so they are
    // written in place (an interrupted append leaves files that the next attempt overwrites);
    // only dataset.json, the commit point, needs the atomic replace. Existing trials' files are
    // never touched: each append costs its own CSVs plus one dataset.json.
    std::set<fs::path> directories;
    for (const auto& [phase, profile] : trial.phases) {
        const fs::path path = _folder / trialPhaseFile(trial, phase);
        if (directories.insert(path.parent_path()).second) fs::create_directories(path.parent_path());
        writeFileUnsynced(path, phaseCsvText(profile));
    }
    syncFileSystemOf(_folder); // the samples are on disk before dataset.json names them

    Trial stored = trial;
    for (const auto& entry : stored.phases) stored.phaseFiles[entry.first] = trialPhaseFile(trial, entry.first);
    _dataset.trials.push_back(std::move(stored));
    try {
        writeFileAtomically(_folder / kDatasetFile, datasetJsonText(_dataset, where));
    } catch (...) {
        _dataset.trials.pop_back();
        throw;
    }
    _trialIds.insert(trial.id);
    _usedFiles.insert(files.begin(), files.end());
}

} // namespace snapid
