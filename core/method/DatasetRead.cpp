// SPDX-License-Identifier: Apache-2.0
// Reading a dataset folder (Dataset.h): dataset.json and the phase CSV files, every field and
// sample checked before anything is returned (all-or-nothing).
#include "method/Dataset.h"

#include "method/DatasetFolder.h"
#include "method/Error.h"
#include "method/JsonField.h"

#include <charconv>
#include <cmath>
#include <map>

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace snapid {

using namespace datasetfolder;

namespace {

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

/// Reads one trial object of dataset.json; the phase profiles are read later.
Trial trialFromJson(const JsonField& f) {
    if (!f.value().is_object()) f.fail(formatMessage("dataset.trialObject", {f.describe()}));
    Trial trial;
    trial.raw = f.value();

    const JsonField id = f.member("id", formatMessage("json.aTrialId"));
    trial.id = id.text();
    if (!isValidTrialId(trial.id))
        id.fail(formatMessage("dataset.badTrialId", {inQuotes(trial.id)}));

    if (const auto offset = f.find("offset")) {
        if (!offset->value().is_object())
            offset->fail(formatMessage("dataset.offsetObject", {offset->describe()}));
        Offset value;
        value.dx_mm = offset->member("dx_mm", formatMessage("json.aNumber")).number();
        value.dtheta_z_deg = offset->member("dtheta_z_deg", formatMessage("json.aNumber")).number();
        trial.offset = value;
    }
    if (const auto state = f.find("state")) trial.state = state->integerIn(kMinState, kMaxState);
    if (const auto outcome = f.find("outcome")) {
        const json& v = outcome->value();
        if (!v.is_string() || (v != "success" && v != "failure"))
            outcome->fail(formatMessage("dataset.outcome", {outcome->describe()}));
        trial.outcome = v.get<std::string>();
    }

    const JsonField phases = f.member("phases", formatMessage("json.phaseFiles"));
    if (!phases.value().is_object()) phases.fail(formatMessage("dataset.phasesObject", {phases.describe()}));
    for (const auto& item : phases.value().items()) {
        const JsonField phaseField = phases.member(item.key());
        const auto phase = phaseFromKey(item.key());
        if (!phase) phaseField.fail(formatMessage("dataset.unknownPhase"));
        const std::string path = phaseField.text();
        if (const std::string problem = relativePathProblem(path); !problem.empty()) phaseField.fail(problem);
        trial.phaseFiles[*phase] = path;
    }
    if (!trial.phaseFiles.count(Phase::Assembly))
        phases.child("assembly").fail(formatMessage("dataset.noAssembly"));
    return trial;
}

/// The header fields of dataset.json (format, version, name, created, rate, frame).
void readDatasetHeader(const JsonField& root, Dataset& dataset) {
    const auto format = root.find("format");
    if (!format) root.child("format").fail(formatMessage("dataset.noFormat"));
    if (format->value() != kFormatName)
        format->fail(formatMessage("dataset.format", {format->describe()}));
    const auto version = root.find("version");
    if (!version) root.child("version").fail(formatMessage("json.missingExpected", {"1"}));
    if (!version->value().is_number_integer()) version->fail(formatMessage("dataset.versionInteger", {version->describe()}));
    if (version->value() != kFormatVersion)
        version->fail(formatMessage("dataset.version", {version->value().dump()}));

    if (const auto name = root.find("name")) dataset.name = name->text();
    if (const auto created = root.find("created")) dataset.created = created->text();
    if (const auto rate = root.find("sample_rate_hz")) {
        dataset.sampleRateHz = rate->number();
        if (!(dataset.sampleRateHz > 0)) rate->fail(formatMessage("dataset.rate", {rate->describe()}));
    }
    if (const auto frame = root.find("frame")) {
        const json& v = frame->value();
        if (!v.is_string() || (v != "sensor" && v != "tool"))
            frame->fail(formatMessage("dataset.frame", {frame->describe()}));
        dataset.frame = v.get<std::string>();
    }
}

} // namespace

Profile readPhaseCsv(const fs::path& file) { return parsePhaseCsv(readFileText(file), file.string()); }

Dataset loadDataset(const fs::path& folder) {
    const fs::path jsonPath = folder / kDatasetFile;
    {
        const fs::path normal = fs::absolute(folder).lexically_normal();
        const fs::path previous = previousVersionPath(normal.filename().empty() ? normal.parent_path() : normal);
        if (!fs::exists(normal) && fs::is_directory(previous))
            throw DataError(formatMessage("dataset.interrupted", {folder.string(), previous.string()}));
    }
    const std::string file = jsonPath.string();
    const json root = parseJsonText(readFileText(jsonPath), file);
    if (!root.is_object())
        throw DataError(formatMessage("dataset.topLevel", {file, JsonField(root, file).describe()}));
    const JsonField fields(root, file);

    Dataset dataset;
    dataset.raw = root;
    readDatasetHeader(fields, dataset);

    const JsonField trials = fields.member("trials", formatMessage("json.trialsArray"));
    if (!trials.value().is_array()) trials.fail(formatMessage("dataset.trialsArray", {trials.describe()}));
    std::map<std::string, size_t> indexOfId;
    dataset.trials.reserve(trials.value().size());
    for (size_t i = 0; i < trials.value().size(); ++i) {
        const JsonField trialField = trials.element(i);
        Trial trial = trialFromJson(trialField);
        const auto [it, inserted] = indexOfId.emplace(trial.id, i);
        if (!inserted)
            trialField.member("id").fail(formatMessage("dataset.duplicateId", {inQuotes(trial.id), std::to_string(it->second)}));
        dataset.trials.push_back(std::move(trial));
    }

    // Every field is valid; now the samples (the slow part), still before returning anything.
    for (Trial& trial : dataset.trials)
        for (const auto& [phase, path] : trial.phaseFiles) trial.phases[phase] = readPhaseCsv(folder / path);
    return dataset;
}

} // namespace snapid
