// SPDX-License-Identifier: Apache-2.0
#include "project/Project.h"

#include "project/ModelRegistry.h"

#include "method/AtomicFile.h"
#include "method/Error.h"
#include "method/JsonFields.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace snapid::project {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

[[noreturn]] void fieldError(const fs::path& file, const std::string& field, const std::string& what) {
    throw snapid::DataError(file.string() + ": field '" + field + "': " + what);
}

const char* typeName(const json& value) { return value.type_name(); }

std::string requireString(const json& doc, const fs::path& file, const std::string& key, bool required,
                          const std::string& fallback = {}) {
    const auto it = doc.find(key);
    if (it == doc.end()) {
        if (required) fieldError(file, key, "missing");
        return fallback;
    }
    if (!it->is_string())
        fieldError(file, key, std::string("expected a string, found ") + typeName(*it));
    return it->get<std::string>();
}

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
    if (ec) throw snapid::DataError(folder.string() + ": cannot create the project folder: " + ec.message());
    Project project;
    project._folder = folder;
    project._name = name;
    project.save();
    return project;
}

Project Project::open(const fs::path& folder) {
    const fs::path file = folder / kFileName;
    std::ifstream in(file, std::ios::binary);
    if (!in) throw snapid::DataError(file.string() + ": cannot be read (not a SnapID project folder?)");
    std::stringstream text;
    text << in.rdbuf();
    return fromJson(snapid::parseJsonText(text.str(), file.string()), folder); // syntax and depth checked
}

Project Project::fromJson(const json& doc, const fs::path& folder) {
    const fs::path file = folder / kFileName;
    if (!doc.is_object()) throw snapid::DataError(file.string() + ": expected a JSON object at the top");

    if (requireString(doc, file, "format", true) != kFormat)
        fieldError(file, "format", std::string("expected \"") + kFormat + "\"");
    const auto version = doc.find("version");
    if (version == doc.end()) fieldError(file, "version", "missing");
    if (!version->is_number_integer())
        fieldError(file, "version", std::string("expected an integer, found ") + typeName(*version));
    if (version->get<int>() != kFormatVersion)
        fieldError(file, "version", "version " + std::to_string(version->get<int>()) +
                                        " is not supported (this Studio reads version " +
                                        std::to_string(kFormatVersion) + ")");

    Project p;
    p._folder = folder;
    p._raw = doc;
    p._name = requireString(doc, file, "name", true);
    if (p._name.empty()) fieldError(file, "name", "must not be empty");
    p._cell = requireString(doc, file, "cell", false, "virtual");
    if (p._cell.empty()) fieldError(file, "cell", "must be \"virtual\" or a cell description path");
    p._activeDataset = requireString(doc, file, "active_dataset", false);
    if (!p._activeDataset.empty() && !isPlainName(p._activeDataset))
        fieldError(file, "active_dataset", "must be a folder name under datasets/, not a path");
    p._modelsFolder = requireString(doc, file, "models", false, "models");
    if (!isPlainName(p._modelsFolder)) fieldError(file, "models", "must be a folder name inside the project");
    p._activeModel = requireString(doc, file, "active_model", false);
    if (!p._activeModel.empty() && !isPlainName(p._activeModel))
        fieldError(file, "active_model", "must be a model version (a file name under models/ without .json)");

    if (const auto ex = doc.find("excluded_trials"); ex != doc.end()) {
        if (!ex->is_object())
            fieldError(file, "excluded_trials", std::string("expected an object, found ") + typeName(*ex));
        for (const auto& [dataset, ids] : ex->items()) {
            const std::string field = "excluded_trials." + dataset;
            if (!ids.is_array()) fieldError(file, field, std::string("expected an array, found ") + typeName(ids));
            std::set<std::string> set;
            for (const auto& id : ids) {
                if (!id.is_string() || !snapid::isValidTrialId(id.get<std::string>()))
                    fieldError(file, field, "expected trial ids ([A-Za-z0-9_.-]+)");
                set.insert(id.get<std::string>());
            }
            p._excluded[dataset] = std::move(set);
        }
    }
    if (const auto s = doc.find("settings"); s != doc.end()) {
        if (!s->is_object()) fieldError(file, "settings", std::string("expected an object, found ") + typeName(*s));
        p._settings = *s;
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
    if (_activeDataset.empty()) throw snapid::DataError(file().string() + ": field 'active_dataset': none set");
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
