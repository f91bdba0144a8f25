// SPDX-License-Identifier: Apache-2.0
// The SnapID dataset folder (docs/formats.md, "Dataset folder", version 1): import, export, digest.
#pragma once

#include "method/Phase.h"
#include "method/Profile.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace snapid {

/// The commanded start-pose offset of the male part.
struct Offset {
    double dx_mm = 0.0;
    double dtheta_z_deg = 0.0;
};

struct Trial {
    std::string id;                         ///< unique, [A-Za-z0-9_.-]+
    std::optional<Offset> offset;           ///< absent: unknown offset
    std::optional<int> state;               ///< 1..9; absent: unlabelled
    std::optional<std::string> outcome;     ///< "success" | "failure"
    std::map<Phase, Profile> phases;        ///< assembly is required
    std::map<Phase, std::string> phaseFiles; ///< relative paths as written in dataset.json
    nlohmann::json raw = nlohmann::json::object(); ///< the trial object as read; unknown keys survive

    bool hasPhase(Phase p) const { return phases.count(p) != 0; }
    const Profile& phase(Phase p) const; ///< throws std::out_of_range naming the trial and phase
};

struct Dataset {
    std::string name;
    std::string created;          ///< ISO 8601 UTC
    double sampleRateHz = 100.0;  ///< informational
    std::string frame = "sensor"; ///< "sensor" | "tool"; informational
    std::vector<Trial> trials;
    nlohmann::json raw = nlohmann::json::object(); ///< the root object as read; unknown keys survive

    const Trial* findTrial(const std::string& id) const;
};

/// Reads a dataset folder. Every rule of the format is checked; a violation throws DataError
/// naming the file and the line (CSV) or the field (dataset.json). Nothing is returned half-read.
Dataset loadDataset(const std::filesystem::path& folder);

/// Writes a dataset folder atomically: a crash leaves the old folder or the new one, never a mix.
/// Phase files are named trials/<id>_<phase>.csv unless the trial names its own path.
void saveDataset(const Dataset& dataset, const std::filesystem::path& folder);

/// Reads one phase CSV (header t,fx,fy,fz,tx,ty,tz). Throws DataError "FILE:LINE: what".
Profile readPhaseCsv(const std::filesystem::path& file);

/// The CSV text of a profile; numbers are written in shortest round-trip form (lossless).
std::string phaseCsvText(const Profile& profile);

/// The dataset.json document for `dataset` (known keys from the fields, unknown keys from raw).
nlohmann::json datasetJson(const Dataset& dataset);

/// SHA-256 (hex) over the dataset's canonical content: the trial list and every sample.
/// The same data gives the same digest whatever its file layout or formatting.
std::string datasetDigest(const Dataset& dataset);

/// True when `id` is a valid trial id: one or more of [A-Za-z0-9_.-].
bool isValidTrialId(std::string_view id);

/// The relative path of a trial's phase file: the trial's own entry in phaseFiles when it has one,
/// otherwise trials/<id>_<phase>.csv.
std::string trialPhaseFile(const Trial& trial, Phase phase);

/// The relative path of a trial's optional camera snapshot: trials/<id>.jpg.
std::string trialSnapshotFile(const std::string& trialId);

namespace detail {
/// Test hook: saveDataset calls `hook` with the name of each step it completes ("written":
/// the temporary folder is complete on disk; "swapped": the new folder is in place; "cleaned":
/// the old copy is gone). nullptr (the default) disables it. Crash tests kill the process there.
void setSaveStepHookForTesting(void (*hook)(const char* step));
} // namespace detail

/// Appends trials to a dataset folder one at a time, each append atomic (the phase files first,
/// then dataset.json, which is the commit point). Reopening an existing folder resumes it: trials
/// already listed are kept, files of an interrupted append are overwritten.
/// Throws DataError naming `folder` unless a new dataset may be created there: it does not exist,
/// or it is a folder holding nothing but a campaign being started (campaign.json,
/// campaign-state.json, an empty trials/). Stale temporaries of dead processes are removed first.
/// (DatasetAppender checks this; a campaign calls it before writing its plan into the folder.)
void requireFolderForNewDataset(const std::filesystem::path& folder);

class DatasetAppender {
public:
    /// Opens `folder`, creating it with `header` (name, rate, frame; its trials are ignored)
    /// when it has no dataset.json yet (requireFolderForNewDataset first).
    DatasetAppender(std::filesystem::path folder, const Dataset& header);

    const Dataset& dataset() const { return _dataset; }
    bool contains(const std::string& trialId) const;
    /// Writes one trial. Throws DataError for a duplicate or invalid id.
    void append(const Trial& trial);

private:
    std::filesystem::path _folder;
    Dataset _dataset;
    std::unordered_set<std::string> _trialIds;
    std::set<std::string> _usedFiles; ///< normalised relative paths of every listed phase file
};

} // namespace snapid
