#include "workflows/retrain/RetrainSettings.h"

#include <functional>

namespace snapid::studio {

using nlohmann::json;

namespace {

// Reads one member of `object` into `target` when it is present and acceptable; otherwise the
// default stays and the problem is named by its path, so a hand-edited project.json never stops
// the Studio from opening.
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
    void integer(const char* key, int& target, int atLeast) const {
        const json* v = find(key);
        if (!v) return;
        if (v->is_number_integer() && v->get<long long>() >= atLeast && v->get<long long>() < 1000000)
            target = v->get<int>();
        else problem(key, "expected an integer >= " + std::to_string(atLeast));
    }
    void boolean(const char* key, bool& target) const {
        const json* v = find(key);
        if (!v) return;
        if (v->is_boolean()) target = v->get<bool>();
        else problem(key, "expected true or false");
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

const auto positive = [](double v) { return v > 0.0; };
const auto nonNegative = [](double v) { return v >= 0.0; };
const auto unitInterval = [](double v) { return v >= 0.0 && v <= 1.0; };

} // namespace

RetrainSettings defaultRetrainSettings() {
    return RetrainSettings{};
}

json trainingSettingsToJson(const TrainingSettings& s) {
    return {{"t_span_s", s.tSpanSeconds},
            {"probe_t_span_s", s.probeTSpanSeconds ? json(*s.probeTSpanSeconds) : json(nullptr)},
            {"rate_hz", s.rateHz},
            {"fpca",
             {{"method", std::string(fpcaMethodKey(s.fpca.method))},
              {"components", s.fpca.components},
              {"basis_size", s.fpca.basisSize},
              {"roughness_penalty", s.fpca.roughnessPenalty}}},
            {"scope", std::string(fpcaScopeKey(s.scope))},
            {"selection", std::string(selectionKey(s.selection))},
            {"folds", s.folds},
            {"seed", s.seed},
            {"svm",
             {{"C", s.svm.C},
              {"gamma", s.svm.gamma},
              {"grid_search", s.svm.gridSearch},
              {"grid_C", s.svm.gridC},
              {"grid_gamma", s.svm.gridGamma},
              {"grid_folds", s.svm.gridFolds}}},
            {"kept_candidates", s.keptCandidates}};
}

TrainingSettings trainingSettingsFromJson(const json& j, std::vector<std::string>* problems) {
    TrainingSettings s;
    LenientReader r(j, "training", problems);
    r.number("t_span_s", s.tSpanSeconds, positive, "expected a number > 0");
    if (const json* probe = r.find("probe_t_span_s"); probe && !probe->is_null()) {
        double v = 0.0;
        r.number("probe_t_span_s", v, positive, "expected a number > 0 or null");
        if (v > 0.0) s.probeTSpanSeconds = v;
    }
    r.number("rate_hz", s.rateHz, positive, "expected a number > 0");

    const LenientReader fpca = r.member("fpca");
    std::string method(fpcaMethodKey(s.fpca.method));
    fpca.string("method", method);
    if (const auto m = fpcaMethodFromKey(method)) s.fpca.method = *m;
    else fpca.problem("method", "unknown fPCA method \"" + method + "\" (expected bspline or discrete)");
    fpca.integer("components", s.fpca.components, 1);
    fpca.integer("basis_size", s.fpca.basisSize, 4);
    fpca.number("roughness_penalty", s.fpca.roughnessPenalty, nonNegative, "expected a number >= 0");

    std::string scope(fpcaScopeKey(s.scope));
    r.string("scope", scope);
    if (const auto sc = fpcaScopeFromKey(scope)) s.scope = *sc;
    else r.problem("scope", "unknown fPCA scope \"" + scope + "\" (expected node or global)");
    std::string selection(selectionKey(s.selection));
    r.string("selection", selection);
    if (const auto sel = selectionFromKey(selection)) s.selection = *sel;
    else r.problem("selection", "unknown selection \"" + selection + "\" (expected kfold or loo)");
    r.integer("folds", s.folds, 2);
    if (const json* seed = r.find("seed")) {
        if (seed->is_number_unsigned() || (seed->is_number_integer() && seed->get<long long>() >= 0))
            s.seed = seed->get<uint64_t>();
        else r.problem("seed", "expected an integer >= 0");
    }

    LenientReader svm = r.member("svm");
    svm.number("C", s.svm.C, positive, "expected a number > 0");
    svm.number("gamma", s.svm.gamma, positive, "expected a number > 0");
    svm.boolean("grid_search", s.svm.gridSearch);
    const auto readGrid = [&svm](const char* key, std::vector<double>& target) {
        const json* v = svm.find(key);
        if (!v) return;
        std::vector<double> values;
        bool ok = v->is_array() && !v->empty();
        if (ok)
            for (const json& x : *v) {
                if (!x.is_number() || !(x.get<double>() > 0.0)) ok = false;
                else values.push_back(x.get<double>());
            }
        if (ok) target = std::move(values);
        else svm.problem(key, "expected a non-empty list of numbers > 0");
    };
    readGrid("grid_C", s.svm.gridC);
    readGrid("grid_gamma", s.svm.gridGamma);
    svm.integer("grid_folds", s.svm.gridFolds, 2);
    r.integer("kept_candidates", s.keptCandidates, 1);
    return s;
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
