// SPDX-License-Identifier: Apache-2.0
#include "project/ProjectSettings.h"

#include "method/Error.h"
#include "method/JsonField.h"
#include "method/ModelFormat.h"

#include <stdexcept>

namespace snapid::project {

using nlohmann::json;

namespace {

constexpr NumberRange kFraction{0.0, 1.0, false, false};
using P = ProjectSettings;

const std::vector<ProjectSettingSpec> kSpecs = {
    {{"acceptance_gate.min_validation_success", "min-success", "", kFraction, false, 1.0,
      "minimum combined validation success (assembly, probing when uncertain)"},
     [](const P& s) { return std::optional<double>(s.gate.minValidationSuccess); },
     [](P& s, double v) { s.gate.minValidationSuccess = v; }},
    {{"acceptance_gate.node_floor", "node-floor", "", kFraction, false, 1.0,
      "minimum eq. (1) accuracy of every tree node"},
     [](const P& s) { return std::optional<double>(s.gate.nodeFloor); }, [](P& s, double v) { s.gate.nodeFloor = v; }},
    {{"retrain.recommend_target", "target", "", kFraction, false, 1.0,
      "assembly-only success rate the t_span recommendation must reach"},
     [](const P& s) { return std::optional<double>(s.recommendTarget); }, [](P& s, double v) { s.recommendTarget = v; }},
};

const std::string kWhere = "project settings";

/// Runs `read`; a DataError becomes a problem instead (the default stays).
template <typename Read>
void leniently(std::vector<std::string>* problems, Read read) {
    try {
        read();
    } catch (const DataError& e) {
        if (problems) problems->push_back(e.what());
    }
}

/// One described setting "group.key" of the settings object, when present.
void readSetting(const json& projectSettings, const ProjectSettingSpec& spec, ProjectSettings& settings) {
    const std::string key = spec.info.key;
    const size_t dot = key.find('.');
    const std::string group = key.substr(0, dot), member = key.substr(dot + 1);
    if (!projectSettings.contains(group)) return;
    JsonField fields = JsonField(projectSettings, kWhere, "settings").object(group);
    if (!fields.has(member)) return;
    const double value = fields.number(member);
    const std::string problem = settingProblem(spec.info, value);
    if (!problem.empty()) fields.fail(member, problem);
    spec.set(settings, value);
}

} // namespace

const std::vector<ProjectSettingSpec>& projectSettingSpecs() { return kSpecs; }

const ProjectSettingSpec& projectSettingSpec(std::string_view key) {
    if (const ProjectSettingSpec* spec = findSetting(kSpecs, key)) return *spec;
    throw std::out_of_range("no project setting " + std::string(key));
}

TrainingSettings trainingSettingsFromProject(const json& j, std::vector<std::string>* problems) {
    // One validation, the model file's: each key the project holds is laid over the defaults and
    // kept only when the model reader accepts the result; a rejected key keeps its default and its
    // message (without the "where: " prefix) becomes the problem.
    const auto accepts = [&](const json& candidate, const std::string& key) {
        try {
            snapid::trainingSettingsFromJson(candidate, kWhere, "training");
            return true;
        } catch (const std::exception& e) {
            std::string message = e.what();
            if (message.rfind(kWhere + ": ", 0) == 0) message.erase(0, kWhere.size() + 2);
            if (problems) problems->push_back(message.empty() ? "training." + key + ": rejected" : message);
            return false;
        }
    };
    json merged = snapid::trainingSettingsJson(TrainingSettings{});
    if (!j.is_object()) {
        if (problems && !j.is_null()) problems->push_back("training: expected an object");
        return snapid::trainingSettingsFromJson(merged, kWhere, "training");
    }
    for (const auto& [key, value] : j.items()) {
        if (!merged.contains(key)) continue; // keys of a newer SnapID, or notes: left alone
        if (merged[key].is_object() && value.is_object()) {
            for (const auto& [member, memberValue] : value.items()) {
                if (!merged[key].contains(member)) continue;
                json candidate = merged;
                candidate[key][member] = memberValue;
                if (accepts(candidate, key + "." + member)) merged = std::move(candidate);
            }
            continue;
        }
        json candidate = merged;
        candidate[key] = value;
        if (accepts(candidate, key)) merged = std::move(candidate);
    }
    return snapid::trainingSettingsFromJson(merged, kWhere, "training");
}

void storeProjectSettings(json& projectSettings, const ProjectSettings& settings) {
    if (!projectSettings.is_object()) projectSettings = json::object();
    projectSettings["training"] = snapid::trainingSettingsJson(settings.training);
    for (const ProjectSettingSpec& spec : kSpecs) {
        const std::string key = spec.info.key;
        const size_t dot = key.find('.');
        json& group = projectSettings[key.substr(0, dot)];
        if (!group.is_object()) group = json::object();
        group[key.substr(dot + 1)] = *spec.get(settings);
    }
    projectSettings["validation_dataset"] =
        settings.validationDataset.empty() ? json(nullptr) : json(settings.validationDataset);
}

ProjectSettings loadProjectSettings(const json& projectSettings, std::vector<std::string>* problems) {
    ProjectSettings settings;
    if (!projectSettings.is_object()) return settings;
    if (const auto it = projectSettings.find("training"); it != projectSettings.end())
        settings.training = trainingSettingsFromProject(*it, problems);
    for (const ProjectSettingSpec& spec : kSpecs)
        leniently(problems, [&] { readSetting(projectSettings, spec, settings); });
    leniently(problems, [&] {
        const auto it = projectSettings.find("validation_dataset");
        if (it != projectSettings.end() && !it->is_null())
            settings.validationDataset = JsonField(projectSettings, kWhere, "settings").text("validation_dataset");
    });
    return settings;
}

} // namespace snapid::project
