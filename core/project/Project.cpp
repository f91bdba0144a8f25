// SPDX-License-Identifier: Apache-2.0
#include "project/Project.h"

#include "project/ModelRegistry.h"

#include "method/AtomicFile.h"
#include "method/Error.h"
#include "method/JsonField.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace snapid::project {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A name that stays inside its folder: no separators, not "." or "..".
bool isPlainName(const std::string& name) {
    return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
           name.find('\\') == std::string::npos;
}

} // namespace

Project Project::create(const fs::path& folder, const std::string& name) {
    if (fs::exists(folder / kFileName))
        throw snapid::DataError((folder / kFileName).string() + ": a project already exists here");
    if (name.empty()) throw snapid::DataError(folder.string() + ": a project needs a name");
    std::error_code ec;
    fs::create_directories(folder / "datasets", ec);
    if (!ec) fs::create_directories(folder / "models", ec);
    if (ec) throw snapid::DataError(snapid::formatMessage("project.cannotCreateFolder", {folder.string(), snapid::systemErrorText(ec)}));
    Project project;
    project._folder = folder;
    project._name = name;
    project.save();
    return project;
}

Project Project::open(const fs::path& folder) {
    const fs::path file = folder / kFileName;
    std::ifstream in(file, std::ios::binary);
    if (!in) throw snapid::DataError(snapid::formatMessage("project.cannotRead", {file.string()}));
    std::stringstream text;
    text << in.rdbuf();
    return fromJson(snapid::parseJsonText(text.str(), file.string()), folder); // syntax and depth checked
}

Project Project::fromJson(const json& doc, const fs::path& folder) {
    const snapid::JsonField f(doc, (folder / kFileName).string());
    if (f.text("format") != kFormat) f.fail("format", snapid::formatMessage("json.expectedQuoted", {kFormat}));
    if (const int version = f.integer("version"); version != kFormatVersion)
        f.fail("version", snapid::formatMessage("project.versionNotSupported",
                                                {std::to_string(version), std::to_string(kFormatVersion)}));

    Project p;
    p._folder = folder;
    p._raw = doc;
    p._name = f.text("name");
    if (p._name.empty()) f.fail("name", snapid::formatMessage("json.notEmpty"));
    p._cell = f.text("cell", "virtual");
    if (p._cell.empty()) f.fail("cell", snapid::formatMessage("project.cell"));
    p._activeDataset = f.text("active_dataset", "");
    if (!p._activeDataset.empty() && !isPlainName(p._activeDataset))
        f.fail("active_dataset", snapid::formatMessage("project.activeDataset"));
    p._modelsFolder = f.text("models", "models");
    if (!isPlainName(p._modelsFolder)) f.fail("models", snapid::formatMessage("project.models"));
    p._activeModel = f.text("active_model", "");
    if (!p._activeModel.empty() && !isPlainName(p._activeModel))
        f.fail("active_model", snapid::formatMessage("project.activeModel"));

    if (const auto excluded = f.find("excluded_trials")) {
        excluded->requireObject();
        for (const auto& [dataset, unused] : excluded->value().items()) {
            std::set<std::string> set;
            for (const snapid::JsonField& entry : excluded->member(dataset).elements()) {
                const std::string id = entry.text();
                if (!snapid::isValidTrialId(id)) entry.fail(snapid::formatMessage("json.expectedTrialId"));
                set.insert(id);
            }
            p._excluded[dataset] = std::move(set);
        }
    }
    if (const auto settings = f.find("settings")) {
        settings->requireObject();
        p._settings = settings->value();
    }
    return p;
}

json Project::toJson() const {
    json doc = _raw.is_object() ? _raw : json::object();
    doc["format"] = kFormat;
    doc["version"] = kFormatVersion;
    doc["name"] = _name;
    doc["cell"] = _cell;
    doc["active_dataset"] = _activeDataset;
    doc["models"] = _modelsFolder;
    doc["active_model"] = activeModel(); // the registry's, as a copy for readers of project.json
    json excluded = json::object();
    for (const auto& [dataset, ids] : _excluded)
        if (!ids.empty()) excluded[dataset] = json(std::vector<std::string>(ids.begin(), ids.end()));
    doc["excluded_trials"] = excluded;
    doc["settings"] = _settings;
    return doc;
}

void Project::save() const { snapid::writeFileAtomically(file(), toJson().dump(2) + "\n"); }

std::vector<std::string> Project::datasetNames() const {
    std::vector<std::string> names;
    std::error_code ec;
    for (fs::directory_iterator it(datasetsFolder(), ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (it->is_directory() && name.front() != '.' && fs::exists(it->path() / "dataset.json"))
            names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
}

snapid::Dataset Project::loadActiveDataset() const {
    if (_activeDataset.empty()) throw snapid::DataError(file().string() + ": active_dataset: none set");
    return snapid::loadDataset(datasetFolder(_activeDataset));
}

void Project::saveDataset(const snapid::Dataset& dataset, const std::string& name) const {
    if (!isPlainName(name)) throw snapid::DataError("dataset name '" + name + "' must be a plain folder name");
    std::error_code ec;
    fs::create_directories(datasetsFolder(), ec);
    snapid::saveDataset(dataset, datasetFolder(name));
}

std::vector<std::string> Project::modelVersions() const {
    std::vector<std::string> versions;
    for (int version : ModelRegistry(modelsFolder()).versions()) versions.push_back(ModelRegistry::versionName(version));
    std::vector<std::string> legacy;
    std::error_code ec;
    for (fs::directory_iterator it(modelsFolder(), ec), end; !ec && it != end; it.increment(ec)) {
        const fs::path& path = it->path();
        if (it->is_regular_file() && path.extension() == ".json" && path.filename().string().front() != '.' &&
            path.filename() != ModelRegistry::kRegistryFile)
            legacy.push_back(path.stem().string());
    }
    std::sort(legacy.begin(), legacy.end());
    versions.insert(versions.end(), legacy.begin(), legacy.end());
    return versions;
}

std::string Project::activeModel() const {
    try {
        if (const auto version = ModelRegistry(modelsFolder()).activeVersion())
            return ModelRegistry::versionName(*version);
    } catch (const std::exception&) {
        // A bad registry.json: fall back to the copy in project.json; ModelRegistry names the error.
    }
    return _activeModel;
}

fs::path Project::modelFile(const std::string& version) const {
    const fs::path folder = modelsFolder() / version;
    std::error_code ec;
    if (fs::is_directory(folder, ec)) return folder / "model.json";
    return modelsFolder() / (version + ".json");
}

std::set<std::string> Project::excludedTrials(const std::string& dataset) const {
    const auto it = _excluded.find(dataset);
    return it == _excluded.end() ? std::set<std::string>{} : it->second;
}

void Project::setExcludedTrials(const std::string& dataset, const std::set<std::string>& ids) {
    if (ids.empty())
        _excluded.erase(dataset);
    else
        _excluded[dataset] = ids;
}

} // namespace snapid::project
