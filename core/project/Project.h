// SPDX-License-Identifier: Apache-2.0
// A SnapID project: a folder with project.json, datasets/<name>/ and the model registry models/.
// Plain C++ (no Qt): the Studio's window, the workflows and tests use it alike.
#pragma once

#include "method/Dataset.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace snapid::project {

/// The project folder's layout and project.json (format "snapid-project", version 1):
/// name, cell ("virtual" or a cell description path, relative to the folder), active dataset,
/// models folder, active model version (a copy: the model registry's registry.json is the truth),
/// excluded trials per dataset and free-form settings.
/// Loading checks every field; a bad one throws snapid::DataError "FILE: KEY: what".
/// Saving writes project.json atomically.
class Project {
public:
    static constexpr const char* kFileName = "project.json";
    static constexpr const char* kFormat = "snapid-project";
    static constexpr int kFormatVersion = 1;

    /// Creates the folder (if needed), datasets/ and models/, and writes a fresh project.json.
    /// Throws DataError when `folder` already holds a project.json.
    static Project create(const std::filesystem::path& folder, const std::string& name);
    /// Reads `folder`/project.json. Throws DataError naming the file and the field.
    static Project open(const std::filesystem::path& folder);

    const std::filesystem::path& folder() const { return _folder; }
    std::filesystem::path file() const { return _folder / kFileName; }

    const std::string& name() const { return _name; }
    /// "virtual" or the path of a cell description as written (relative paths against folder()).
    const std::string& cell() const { return _cell; }
    void setCell(const std::string& cell) { _cell = cell; }
    bool isVirtualCell() const { return _cell == "virtual"; }

    // ---- datasets ----
    std::filesystem::path datasetsFolder() const { return _folder / "datasets"; }
    std::filesystem::path datasetFolder(const std::string& name) const { return datasetsFolder() / name; }
    /// The names of the subfolders of datasets/ that hold a dataset.json, sorted.
    std::vector<std::string> datasetNames() const;
    const std::string& activeDataset() const { return _activeDataset; }
    void setActiveDataset(const std::string& name) { _activeDataset = name; }
    /// Loads the active dataset (loadDataset); throws DataError when none is set or it fails.
    snapid::Dataset loadActiveDataset() const;
    /// Writes `dataset` as datasets/<name>/ (saveDataset, atomic).
    void saveDataset(const snapid::Dataset& dataset, const std::string& name) const;

    // ---- model registry ----
    std::filesystem::path modelsFolder() const { return _folder / _modelsFolder; }
    /// The registry's versions ("v0001", ...; ModelRegistry) followed by the model files of
    /// projects from before the registry (models/<name>.json), each list sorted.
    std::vector<std::string> modelVersions() const;
    /// The active model: the registry's active version ("v0002", read from models/registry.json on
    /// every call, so a deploy by another process shows up) or, before the first deploy, the
    /// project's own "active_model" (an old project's models/<name>.json). "" when there is none.
    /// Never throws: an unreadable registry.json falls back to project.json's copy (ModelRegistry
    /// reports the error).
    std::string activeModel() const;
    /// Sets project.json's "active_model": the model of a project without a registry. Once the
    /// registry has an active version that one wins; switch it with ModelRegistry::activate.
    void setActiveModel(const std::string& version) { _activeModel = version; }
    /// The model file of a version: models/<version>/model.json for a registry version,
    /// models/<version>.json otherwise.
    std::filesystem::path modelFile(const std::string& version) const;

    // ---- excluded trials (per dataset) ----
    std::set<std::string> excludedTrials(const std::string& dataset) const;
    void setExcludedTrials(const std::string& dataset, const std::set<std::string>& ids);

    /// Free-form settings object ("settings" in project.json), kept as read.
    nlohmann::json& settings() { return _settings; }
    const nlohmann::json& settings() const { return _settings; }

    /// Writes project.json atomically (writeFileAtomically). Throws std::runtime_error naming the file.
    void save() const;
    /// The project.json document.
    nlohmann::json toJson() const;

private:
    Project() = default;
    static Project fromJson(const nlohmann::json& document, const std::filesystem::path& folder);

    std::filesystem::path _folder;
    std::string _name;
    std::string _cell = "virtual";
    std::string _activeDataset;
    std::string _modelsFolder = "models";
    std::string _activeModel;
    std::map<std::string, std::set<std::string>> _excluded;
    nlohmann::json _settings = nlohmann::json::object();
    nlohmann::json _raw = nlohmann::json::object(); // unknown keys survive a save
};

} // namespace snapid::project
