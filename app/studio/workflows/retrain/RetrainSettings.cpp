// SPDX-License-Identifier: Apache-2.0
#include "workflows/retrain/RetrainSettings.h"

#include "method/ModelFormat.h"

#include <functional>

namespace snapid::studio {

using nlohmann::json;

namespace {

// Reads one member of `object` into `target` when it is present and acceptable; otherwise the
// default stays and the problem is named by its path, so a hand-edited project.json never stops
// the Studio from opening. (The training settings are read by the model file's reader instead.)
class LenientReader {
public:
    LenientReader(const json& object, std::string path, std::vector<std::string>* problems)
        : _object(object), _path(std::move(path)), _problems(problems) {}

    void number(const char* key, double& target, const std::function<bool(double)>& ok, const char* what) const {
        const json* v = find(key);
        if (!v) return;
        if (v->is_number() && ok(v->get<double>())) target = v->get<double>();
        else problem(key, what);
    }
    void string(const char* key, std::string& target) const {
        const json* v = find(key);
        if (!v) return;
        if (v->is_string()) target = v->get<std::string>();
        else problem(key, "expected a string");
    }
    const json* find(const char* key) const {
        if (!_object.is_object()) return nullptr;
        const auto it = _object.find(key);
        return it == _object.end() ? nullptr : &*it;
    }
    LenientReader member(const char* key) const {
        static const json kEmpty = json::object();
        const json* v = find(key);
        if (v && !v->is_object()) problem(key, "expected an object");
        return LenientReader(v && v->is_object() ? *v : kEmpty, _path + "." + key, _problems);
    }
    void problem(const char* key, const std::string& what) const {
        if (_problems) _problems->push_back(_path + "." + key + ": " + what);
    }

private:
    const json& _object;
    std::string _path;
    std::vector<std::string>* _problems;
};

const auto unitInterval = [](double v) { return v >= 0.0 && v <= 1.0; };

} // namespace

RetrainSettings defaultRetrainSettings() {
    return RetrainSettings{};
}

json trainingSettingsToJson(const TrainingSettings& s) { return snapid::trainingSettingsJson(s); }

TrainingSettings trainingSettingsFromJson(const json& j, std::vector<std::string>* problems) {
    // One validation, the model file's: each key the project holds is laid over the defaults and
    // kept only when the model reader accepts the result; a rejected key keeps its default and its
    // message (without the "where: " prefix) becomes the problem.
    const std::string where = "project settings";
    const auto accepts = [&](const json& candidate, const std::string& key) {
        try {
            snapid::trainingSettingsFromJson(candidate, where, "training");
            return true;
        } catch (const std::exception& e) {
            std::string message = e.what();
            if (message.rfind(where + ": ", 0) == 0) message.erase(0, where.size() + 2);
            if (problems) problems->push_back(message.empty() ? "training." + key + ": rejected" : message);
            return false;
        }
    };
    json merged = snapid::trainingSettingsJson(TrainingSettings{});
    if (!j.is_object()) {
        if (problems && !j.is_null()) problems->push_back("training: expected an object");
        return snapid::trainingSettingsFromJson(merged, where, "training");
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
    return snapid::trainingSettingsFromJson(merged, where, "training");
}

void storeRetrainSettings(json& projectSettings, const RetrainSettings& settings) {
    if (!projectSettings.is_object()) projectSettings = json::object();
    projectSettings["training"] = trainingSettingsToJson(settings.training);
    projectSettings["acceptance_gate"] = {{"min_validation_success", settings.gate.minValidationSuccess},
                                          {"node_floor", settings.gate.nodeFloor}};
    projectSettings["validation_dataset"] =
        settings.validationDataset.empty() ? json(nullptr) : json(settings.validationDataset);
    projectSettings["retrain"] = {{"recommend_target", settings.recommendTarget}};
}

RetrainSettings loadRetrainSettings(const json& projectSettings, std::vector<std::string>* problems) {
    RetrainSettings settings = defaultRetrainSettings();
    if (!projectSettings.is_object()) return settings;
    if (const auto it = projectSettings.find("training"); it != projectSettings.end())
        settings.training = trainingSettingsFromJson(*it, problems);
    LenientReader root(projectSettings, "settings", problems);
    // The gate may be set above 1 on purpose (nothing passes, every deploy asks).
    const auto atLeastZero = [](double v) { return v >= 0.0 && v <= 2.0; };
    LenientReader gate = root.member("acceptance_gate");
    gate.number("min_validation_success", settings.gate.minValidationSuccess, atLeastZero, "expected a number in [0, 2]");
    gate.number("node_floor", settings.gate.nodeFloor, atLeastZero, "expected a number in [0, 2]");
    if (const json* v = root.find("validation_dataset"); v && !v->is_null()) root.string("validation_dataset", settings.validationDataset);
    root.member("retrain").number("recommend_target", settings.recommendTarget, unitInterval, "expected a number in [0, 1]");
    return settings;
}

} // namespace snapid::studio
