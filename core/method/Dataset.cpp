// SPDX-License-Identifier: Apache-2.0
// Writing a dataset folder (Dataset.h): the same rules as reading checked first, so a saved
// folder always loads again; saveDataset (whole folder, atomic), DatasetAppender (one trial at a
// time), the digest. DatasetRead.cpp reads.
#include "method/Dataset.h"

#include "method/DatasetFolder.h"

#include "method/AtomicFile.h"
#include "method/Error.h"
#include "method/JsonField.h"
#include "method/Sha256.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace snapid {

// The folder layout and every rule below come from formats.md ("Dataset folder", version 1).

using namespace datasetfolder;

namespace {

void (*saveStepHook)(const char*) = nullptr;

void reportSaveStep(const char* step) {
    if (saveStepHook) saveStepHook(step);
}

// ---------------------------------------------------------------------------------------------
// Checks before writing: the same rules as reading, phrased for data in memory.

// Each reason is a catalogue message (dataset.write*), so the Studio shows it translated.
[[noreturn]] void failTrial(const std::string& where, const Trial& trial, size_t index,
                            const std::string& what) {
    throw DataError(where + ": " + formatMessage("dataset.trialAt", {std::to_string(index), inQuotes(trial.id), what}));
}

void checkProfileForWriting(const Profile& profile, const std::string& phase,
                            const std::function<void(const std::string&)>& fail) {
    if (profile.empty()) fail(formatMessage("dataset.writeNoSamples", {phase}));
    for (int c = 0; c < kChannelCount; ++c)
        if (profile.channels[size_t(c)].size() != profile.t.size())
            fail(formatMessage("dataset.writeChannelSize", {phase, std::string(kCsvColumns[size_t(c) + 1]),
                                                            std::to_string(profile.channels[size_t(c)].size()),
                                                            std::to_string(profile.t.size())}));
    for (size_t i = 0; i < profile.size(); ++i) {
        const std::string sample = std::to_string(i);
        if (!std::isfinite(profile.t[i])) fail(formatMessage("dataset.writeTimeNotFinite", {phase, sample}));
        if (i > 0 && !(profile.t[i] > profile.t[i - 1]))
            fail(formatMessage("dataset.writeTimeOrder", {phase, sample, numberText(profile.t[i]), numberText(profile.t[i - 1])}));
        for (int c = 0; c < kChannelCount; ++c)
            if (!std::isfinite(profile.channels[size_t(c)][i]))
                fail(formatMessage("dataset.writeNotFinite", {phase, sample, std::string(kCsvColumns[size_t(c) + 1])}));
    }
}

/// Checks one trial against the format; returns the normalised relative paths of its phase files.
std::vector<std::string> checkTrialForWriting(const Trial& trial, size_t index, const std::string& where) {
    const auto fail = [&](const std::string& what) { failTrial(where, trial, index, what); };
    if (!isValidTrialId(trial.id)) fail(formatMessage("dataset.writeBadId"));
    if (trial.offset && (!std::isfinite(trial.offset->dx_mm) || !std::isfinite(trial.offset->dtheta_z_deg)))
        fail(formatMessage("dataset.writeOffset"));
    if (trial.state && (*trial.state < kMinState || *trial.state > kMaxState))
        fail(formatMessage("dataset.writeState", {std::to_string(*trial.state)}));
    if (trial.outcome && *trial.outcome != "success" && *trial.outcome != "failure")
        fail(formatMessage("dataset.writeOutcome", {inQuotes(*trial.outcome)}));
    if (!trial.hasPhase(Phase::Assembly)) fail(formatMessage("dataset.writeNoAssembly"));
    std::vector<std::string> files;
    for (const auto& [phase, profile] : trial.phases) {
        const std::string key(phaseKey(phase));
        checkProfileForWriting(profile, key, fail);
        const std::string file = trialPhaseFile(trial, phase);
        if (const std::string problem = relativePathProblem(file); !problem.empty())
            fail(formatMessage("dataset.writePath", {key, problem}));
        files.push_back(normalisedRelativePath(file));
    }
    return files;
}

void checkHeaderForWriting(const Dataset& dataset, const std::string& where) {
    if (!std::isfinite(dataset.sampleRateHz) || dataset.sampleRateHz <= 0)
        throw DataError(where + ": " + formatMessage("dataset.writeRate", {numberText(dataset.sampleRateHz)}));
    if (dataset.frame != "sensor" && dataset.frame != "tool")
        throw DataError(where + ": " + formatMessage("dataset.writeFrame", {inQuotes(dataset.frame)}));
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
            failTrial(where, trial, i, formatMessage("dataset.writeDuplicateId", {std::to_string(it->second)}));
        const std::vector<std::string> trialFiles = checkTrialForWriting(trial, i, where);
        size_t k = 0;
        for (const auto& [phase, profile] : trial.phases) {
            const std::string owner = trial.id + " " + std::string(phaseKey(phase));
            const auto [fileIt, fresh] = ownerOfFile.emplace(trialFiles[k], owner);
            if (!fresh)
                failTrial(where, trial, i, formatMessage("dataset.writeFileShared", {std::string(phaseKey(phase)),
                                                                                   inQuotes(trialFiles[k]), fileIt->second}));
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
        throw DataError(where + ": " + formatMessage("dataset.writeJson", {error.what()}));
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

namespace {

/// The folder a save replaces: absolute, without a trailing slash, a symbolic link's target.
fs::path saveTarget(const fs::path& requestedFolder) {
    fs::path folder = fs::absolute(requestedFolder).lexically_normal();
    if (folder.filename().empty()) folder = folder.parent_path(); // "out/" -> "out"
    if (fs::is_symlink(folder)) folder = fs::canonical(folder);   // replace the target, keep the link
    return folder;
}

/// Puts back a version an interrupted save left beside `folder` and refuses a target that is not
/// a dataset; true when there is a folder to replace.
bool prepareSaveTarget(const fs::path& folder, const fs::path& previous, const std::string& where) {
    // A save interrupted between the two renames of the fallback in swapIntoPlace left the
    // previous version beside the folder: put it back before anything else.
    if (!fs::exists(fs::symlink_status(folder)) && fs::is_directory(previous)) fs::rename(previous, folder);
    const bool targetExists = fs::exists(fs::symlink_status(folder));
    if (targetExists) {
        if (!fs::is_directory(folder)) throw std::runtime_error(where + ": " + formatMessage("dataset.notAFolder"));
        // Never swap away (and then delete) a folder that is not a dataset, e.g. a home folder.
        if (!fs::is_empty(folder) && !fs::exists(folder / kDatasetFile))
            throw std::runtime_error(where + ": " + formatMessage("dataset.refuseReplace"));
    }
    return targetExists;
}

void writePhaseFiles(const fs::path& temporary, const std::vector<std::pair<std::string, const Profile*>>& files) {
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
}

/// Carries the camera snapshots over, and the other files of the folder's top level (a
/// campaign's plan, run logs): a hard link costs nothing; copy across devices.
void carryOverFiles(const Dataset& dataset, const fs::path& folder, const fs::path& temporary) {
    const auto carryOver = [](const fs::path& from, const fs::path& to) {
        std::error_code linkError;
        fs::create_hard_link(from, to, linkError);
        if (linkError) fs::copy_file(from, to);
    };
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

/// Makes the written `temporary` folder the dataset at `folder` and removes the old version.
void swapIntoPlace(const fs::path& temporary, const fs::path& folder, const fs::path& previous, bool targetExists) {
    const fs::path parent = folder.parent_path();
    std::error_code error;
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
}

/// fs::create_directories, its failure as "WHERE: cannot create DIR: WHY" (catalogue messages).
void createDirectories(const fs::path& directory, const std::string& where) {
    std::error_code error;
    fs::create_directories(directory, error);
    if (error)
        throw std::runtime_error(where + ": " + formatMessage("file.cannotCreate", {directory.string(), systemErrorText(error)}));
}

} // namespace

void saveDataset(const Dataset& dataset, const fs::path& requestedFolder) {
    const fs::path folder = saveTarget(requestedFolder);
    // "cannot save the dataset to F: WHY" (the catalogue's dataset.cannotSave), WHY added below.
    const std::string where = "cannot save the dataset to " + folder.string();

    // Everything that can be wrong with the data is found before the disk is touched.
    const auto files = planFolder(dataset, where);
    const std::string jsonText = datasetJsonText(dataset, where);

    const fs::path previous = previousVersionPath(folder);
    const bool targetExists = prepareSaveTarget(folder, previous, where);
    const fs::path parent = folder.parent_path();
    createDirectories(parent, where);
    removeStaleTemporaries(parent);

    std::error_code error;
    const fs::path temporary = temporarySiblingPath(folder);
    if (!fs::create_directory(temporary, error) || error)
        throw std::runtime_error(where + ": " + formatMessage("file.cannotCreate", {temporary.string(), systemErrorText(error)}));
    try {
        writePhaseFiles(temporary, files);
        if (targetExists) carryOverFiles(dataset, folder, temporary);
        writeFileUnsynced(temporary / kDatasetFile, jsonText);
        // One syncfs flushes every file and directory entry written above (a campaign has ~1000
        // files; fsync-ing each costs a journal commit apiece, seconds in all).
        syncFileSystemOf(temporary);
        reportSaveStep("written");
        swapIntoPlace(temporary, folder, previous, targetExists);
        reportSaveStep("cleaned");
    } catch (const fs::filesystem_error& failure) {
        fs::remove_all(temporary, error);
        throw std::runtime_error(where + ": " + filesystemErrorText(failure));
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
    const std::string where = "cannot create the dataset " + folder.string(); // dataset.cannotCreate
    std::error_code error;
    if (!fs::is_directory(folder, error)) {
        if (fs::exists(folder, error)) throw DataError(where + ": " + formatMessage("dataset.isAFile"));
        return;
    }
    removeStaleTemporaries(folder);
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (name == "campaign.json" || name == "campaign-state.json") continue;
        if (name == kTrialsFolder && entry.is_directory() && fs::is_empty(entry.path())) continue;
        throw DataError(where + ": " + formatMessage("dataset.notEmpty", {inQuotes(name)}));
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
        createDirectories(_folder / kTrialsFolder, where);
        writeFileAtomically(jsonPath, datasetJsonText(_dataset, where));
        if (!folderExisted) syncDirectory(fs::absolute(_folder).parent_path());
    }
    createDirectories(_folder / kTrialsFolder, "cannot append to " + (_folder / kDatasetFile).string()); // dataset.cannotAppend
    removeStaleTemporaries(_folder);
    for (const Trial& trial : _dataset.trials) {
        _trialIds.insert(trial.id);
        for (const auto& entry : trial.phases) _usedFiles.insert(normalisedRelativePath(trialPhaseFile(trial, entry.first)));
    }
}

bool DatasetAppender::contains(const std::string& trialId) const { return _trialIds.count(trialId) != 0; }

void DatasetAppender::append(const Trial& trial) {
    const std::string where = "cannot append to " + (_folder / kDatasetFile).string(); // dataset.cannotAppend
    if (!isValidTrialId(trial.id))
        throw DataError(where + ": " + formatMessage("dataset.badTrialId", {inQuotes(trial.id)}));
    if (contains(trial.id))
        throw DataError(where + ": " + formatMessage("dataset.alreadyIn", {inQuotes(trial.id)}));
    const std::vector<std::string> files = checkTrialForWriting(trial, _dataset.trials.size(), where);
    for (size_t k = 0; k < files.size(); ++k)
        if (_usedFiles.count(files[k]) || std::count(files.begin(), files.end(), files[k]) > 1)
            throw DataError(where + ": " + formatMessage("dataset.fileUsed", {inQuotes(trial.id), inQuotes(files[k])}));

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
