// SPDX-License-Identifier: Apache-2.0
// The project's model registry: every deployed model versioned (models/vNNNN/) with its settings,
// dataset digest, validation report and note; one active (models/registry.json); atomic deploy
// and rollback, safe against crashes and against two deploys at once.
#pragma once

#include "project/RegistryEntry.h"

#include "method/Model.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace snapid::project {

class Project;

/// One line of registry.json's history: a deploy or an activation (rollback).
struct RegistryEvent {
    int version = 0;
    std::string at;      ///< ISO 8601 UTC
    std::string action;  ///< "deploy" | "activate"
};

/// Layout (docs/formats.md, "Model registry"):
///   models/v0001/model.json   the model file (ModelFormat)
///   models/v0001/entry.json   RegistryEntry (settings, digest, report, note, source, deployed_at)
///   models/registry.json      the active version and the history of deploys and activations
///   models/.registry.lock     taken (flock) by every writer
/// A version folder is written under a temporary name and renamed into place, and registry.json
/// is replaced atomically, so a crash leaves the registry at the previous version or the new one.
/// Readers need no lock. Errors are snapid::DataError naming the file and the field.
class ModelRegistry {
public:
    static constexpr const char* kRegistryFile = "registry.json";
    static constexpr const char* kLockFile = ".registry.lock";
    static constexpr const char* kFormat = "snapid-model-registry";
    static constexpr int kFormatVersion = 1;

    /// The registry in the project's models/ folder.
    explicit ModelRegistry(const Project& project);
    explicit ModelRegistry(std::filesystem::path modelsFolder);

    const std::filesystem::path& folder() const { return _folder; }
    std::filesystem::path registryFile() const { return _folder / kRegistryFile; }
    std::filesystem::path versionFolder(int version) const { return _folder / versionName(version); }
    std::filesystem::path modelFile(int version) const { return versionFolder(version) / "model.json"; }

    /// The versions with a folder, ascending (complete by construction: folders appear by rename).
    std::vector<int> versions() const;
    /// Every version's entry, oldest first. Throws DataError naming a bad entry.json and field.
    std::vector<RegistryEntry> entries() const;
    /// One version's entry; throws DataError when there is no such version or its entry is bad.
    RegistryEntry entry(int version) const;
    /// The active version; none before the first deploy. Throws DataError for a bad registry.json
    /// or an active version whose folder is missing.
    std::optional<int> activeVersion() const;
    /// Deploys and activations, oldest first (empty before the first deploy).
    std::vector<RegistryEvent> history() const;
    /// Loads and validates a version's model.json; throws DataError naming the file.
    snapid::Model load(int version) const;

    /// Validates `model` (a save/load round trip of its JSON) before anything is written, then
    /// writes models/vNNNN/ (model.json, entry.json from `info`) atomically and makes it active.
    /// `info.version` and `info.deployedAt` are assigned here; an empty source becomes "trained",
    /// empty settings and digest are taken from the model. Returns the new version. Concurrent
    /// deploys (threads or processes) get distinct versions.
    int deploy(const snapid::Model& model, const RegistryEntry& info);
    /// Makes an existing version active (rollback), atomically. Throws DataError for a version
    /// that does not exist or whose model does not load.
    void activate(int version);
    /// Replaces a version's note (the only field that changes after a deploy): entry.json is
    /// rewritten atomically under the lock, the rest of it as read. Throws DataError for a version
    /// that does not exist or a note that is not UTF-8.
    void setNote(int version, const std::string& note);

    /// "v0002".
    static std::string versionName(int version);
    /// 2 from "v0002", "v2" or "2"; nothing for anything else.
    static std::optional<int> parseVersion(std::string_view text);

private:
    struct State {
        std::optional<int> active;
        std::vector<RegistryEvent> history;
    };
    State readState() const;
    void writeState(const State& state) const;

    std::filesystem::path _folder;
};

namespace detail {
/// Test hook: deploy calls `hook` after each step ("written": the temporary version folder is
/// complete; "renamed": the version folder is in place, registry.json not yet updated). A hook
/// that throws simulates a crash at that point. nullptr (the default) disables it.
void setDeployStepHookForTesting(void (*hook)(const char* step));
} // namespace detail

} // namespace snapid::project
