// SPDX-License-Identifier: Apache-2.0
// Writing the model file (ModelFormat.h); ModelFormatRead.cpp reads and validates it.
#include "method/ModelFormat.h"

#include "method/AtomicFile.h"
#include "method/Channel.h"
#include "method/Error.h"
#include "method/MessageCatalogue.h"
#include "method/ModelFormatTSpan.h"
#include "method/Phase.h"

#include <algorithm>
#include <string>

// The layout is written down in docs/formats.md ("Model file"). Two goals shape the model format:
//  - Lossless: every double is written in nlohmann's shortest round-trip form, so a model that is
//    saved and loaded again predicts bit for bit the same (save -> load -> save is byte-identical).
//  - Trustworthy on the online path: modelFromJson checks every field, type, range, dimension and
//    tree link before a Model exists, so the Identifier never meets a half-valid model. Each
//    message names the JSON path of the offending value.

namespace snapid {

using nlohmann::json;

namespace {

// ------------------------------------------------------------------------------------------------
// Writing

json numbersJson(const Eigen::VectorXd& v) {
    json a = json::array();
    auto& items = a.get_ref<json::array_t&>();
    items.reserve(static_cast<size_t>(v.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i) items.emplace_back(v[i]);
    return a;
}

json integersJson(const std::vector<int>& v) {
    json a = json::array();
    for (int x : v) a.push_back(x);
    return a;
}

/// One array per column (eigenfunctions: p arrays of n grid values).
json columnsJson(const Eigen::MatrixXd& m) {
    json a = json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) a.push_back(numbersJson(m.col(c)));
    return a;
}

/// One array per row (projection: p arrays of n; support vectors: m arrays of d).
json rowsJson(const Eigen::MatrixXd& m) {
    json a = json::array();
    for (Eigen::Index r = 0; r < m.rows(); ++r) a.push_back(numbersJson(m.row(r).transpose()));
    return a;
}

json fpcaJson(const FpcaFit& fit) {
    return {{"dt_s", fit.dtSeconds},
            {"mean", numbersJson(fit.mean)},
            {"eigenfunctions", columnsJson(fit.eigenfunctions)},
            {"eigenvalues", numbersJson(fit.eigenvalues)},
            {"explained_ratio", numbersJson(fit.explainedRatio)},
            {"projection", rowsJson(fit.projection)}};
}

json classifierJson(const ProbabilisticSvm& c) {
    return {{"standardiser",
             {{"mean", numbersJson(c.standardiser.mean)},
              {"scale", numbersJson(c.standardiser.scale)}}},
            {"svm",
             {{"gamma", c.svm.gamma},
              {"C", c.svm.C},
              {"rho", c.svm.rho},
              {"support_vectors", rowsJson(c.svm.supportVectors)},
              {"coefficients", numbersJson(c.svm.coefficients)},
              {"support_indices", integersJson(c.svm.supportIndices)}}},
            {"sigmoid", {{"A", c.sigmoid.A}, {"B", c.sigmoid.B}}}};
}

json nodeJson(const TreeNode& node) {
    json j = {{"id", node.id},
              {"parent", node.parent},
              {"states", integersJson(node.states)},
              {"trial_ids", node.trialIds}};
    if (node.isLeaf()) return j;
    j["component"] = node.component;
    j["component_label"] = (node.component >= 0 && node.component < kChannelCount)
                               ? std::string(channelInfo(node.component).label)
                               : std::string("?");
    j["positive_states"] = integersJson(node.positiveStates);
    j["negative_states"] = integersJson(node.negativeStates);
    j["positive_child"] = node.positiveChild;
    j["negative_child"] = node.negativeChild;
    j["fpca"] = node.fpca ? fpcaJson(*node.fpca) : json(nullptr);
    j["classifier"] = classifierJson(node.classifier);
    j["loo_accuracy"] = node.looAccuracy;
    j["loo_balanced_accuracy"] = node.looBalancedAccuracy;
    j["selection_accuracy"] = node.selectionAccuracy;
    json candidates = json::array();
    for (const auto& c : node.candidates)
        candidates.push_back({{"component", c.component},
                              {"positive_states", integersJson(c.positiveStates)},
                              {"eq1", c.eq1},
                              {"balanced", c.balanced}});
    j["candidates"] = std::move(candidates);
    j["locked"] = node.locked;
    return j;
}

// ---- Self-calibrating training (ident-search): optional keys, absent in --no-search models, so
// those stay byte-identical to the files written before the search existed.

json classifierSettingJson(const ClassifierSetting& c) {
    return {{"components", c.components}, {"C", c.C}, {"gamma", c.gamma}};
}

void addSearchJson(const PhaseModel& pm, json& j) {
    if (pm.search) {
        json s = {{"scope", std::string(searchScopeKey(pm.search->scope))},
                  {"tree_setting", pm.search->treeSetting ? classifierSettingJson(*pm.search->treeSetting)
                                                          : json(nullptr)},
                  {"guard", std::string(searchGuardKey(pm.search->guard))},
                  {"walk", std::string(nodeWalkKey(pm.search->walk))},
                  {"best_setting", pm.search->bestSetting ? classifierSettingJson(*pm.search->bestSetting)
                                                          : json(nullptr)},
                  {"held_out",
                   {{"fold_success", pm.search->foldSuccess},
                    {"success", pm.search->success},
                    {"spread", pm.search->spread}}}};
        j["search"] = std::move(s);
    }
    if (!pm.trainingWarnings.empty()) j["training_warnings"] = pm.trainingWarnings;
}

// ---- end of the search's block

json calibrationJson(const TreeCalibrationRecord& c) {
    return {{"temperature", c.parameters.temperature}, {"floor", c.parameters.floor}, {"folds", c.folds},
            {"before", reliabilityJson(c.before)}, {"after", reliabilityJson(c.after)}};
}

json identificationJson(const IdentificationChoice& c) {
    const IdentifySettings& s = c.settings;
    return {{"policy", std::string(probePolicyKey(s.policy))},
            {"score_threshold", s.scoreThreshold},
            {"accuracy_threshold", s.accuracyThreshold},
            {"probability_threshold", s.probabilityThreshold ? json(*s.probabilityThreshold) : json(nullptr)},
            {"folds", c.folds},
            {"candidates", c.candidates},
            {"chosen", heldOutCountsJson(c.chosen)},
            {"paper", heldOutCountsJson(c.paper)},
            {"fold_final_rates", c.foldFinalRates},
            {"note", c.note}};
}

json phaseJson(const PhaseModel& pm) {
    json global = nullptr;
    if (std::any_of(pm.globalFpca.begin(), pm.globalFpca.end(),
                    [](const auto& fit) { return fit.has_value(); })) {
        global = json::array();
        for (const auto& fit : pm.globalFpca) global.push_back(fit ? fpcaJson(*fit) : json(nullptr));
    }
    json nodes = json::array();
    for (const auto& node : pm.tree.nodes) nodes.push_back(nodeJson(node));
    json j = {{"phase", std::string(phaseKey(pm.phase))},
              {"rate_hz", pm.rateHz},
              {"global_fpca", std::move(global)},
              {"tree", {{"nodes", std::move(nodes)}}}};
    addSearchJson(pm, j);
    // Absent in models without self-calibration (older files, --no-search): they load unchanged.
    if (pm.calibration) j["calibration"] = calibrationJson(*pm.calibration);
    if (pm.identification) j["identification"] = identificationJson(*pm.identification);
    return j;
}

json metadataJson(const ModelMetadata& m) {
    return {{"dataset_name", m.datasetName},       {"dataset_digest", m.datasetDigest},
            {"trial_count", m.trialCount},         {"created_utc", m.createdUtc},
            {"snapid_version", m.snapidVersion},   {"training_s", m.trainingSeconds},
            {"note", m.note}};
}

bool isScalar(const json& j) { return !j.is_object() && !j.is_array(); }

/// Pretty print with one space per level, but arrays of scalars on one line: the file stays
/// readable (one node key per line) and small (a 200-point curve is one line, not 200).
void appendPretty(const json& j, int depth, std::string& out) {
    const auto indent = [&out](int d) { out.append(static_cast<size_t>(d), ' '); };
    if (j.is_object()) {
        if (j.empty()) {
            out += "{}";
            return;
        }
        out += "{\n";
        bool first = true;
        for (auto it = j.begin(); it != j.end(); ++it) {
            if (!first) out += ",\n";
            first = false;
            indent(depth + 1);
            out += json(it.key()).dump();
            out += ": ";
            appendPretty(it.value(), depth + 1, out);
        }
        out += '\n';
        indent(depth);
        out += '}';
    } else if (j.is_array()) {
        if (j.empty()) {
            out += "[]";
            return;
        }
        if (std::all_of(j.begin(), j.end(), isScalar)) {
            out += '[';
            bool first = true;
            for (const auto& item : j) {
                if (!first) out += ", ";
                first = false;
                out += item.dump();
            }
            out += ']';
            return;
        }
        out += "[\n";
        bool first = true;
        for (const auto& item : j) {
            if (!first) out += ",\n";
            first = false;
            indent(depth + 1);
            appendPretty(item, depth + 1, out);
        }
        out += '\n';
        indent(depth);
        out += ']';
    } else {
        out += j.dump();
    }
}

} // namespace

json reliabilityJson(const Reliability& r) {
    json bins = json::array();
    for (const auto& b : r.bins)
        bins.push_back({{"from", b.from}, {"to", b.to}, {"count", b.count},
                        {"mean_predicted", b.meanPredicted}, {"observed", b.observed}});
    return {{"trials", r.trials}, {"brier", r.brier}, {"log_loss", r.logLoss}, {"bins", std::move(bins)}};
}

json heldOutCountsJson(const HeldOutCounts& c) {
    return {{"trials", c.trials},   {"assembly_correct", c.assemblyCorrect}, {"final_correct", c.finalCorrect},
            {"probed", c.probed},   {"improved", c.improved},                {"deteriorated", c.deteriorated}};
}

json trainingSettingsJson(const TrainingSettings& s) {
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
            {"kept_candidates", s.keptCandidates},
            {"search", s.search ? json{{"scope", std::string(searchScopeKey(s.searchScope))},
                                       {"components", s.searchComponents},
                                       {"candidates", s.searchCandidates},
                                       {"guard", std::string(searchGuardKey(s.searchGuard))},
                                       {"fold_repeats", s.searchFoldRepeats},
                                       {"walk", std::string(nodeWalkKey(s.walk))}}
                                : json(false)}};
}

json modelToJson(const Model& model) {
    json phases = json::array();
    for (const auto& pm : model.phases) phases.push_back(phaseJson(pm));
    json settings = trainingSettingsJson(settingsToStore(model)); // the phases' t_span are stored here
    if (!model.settings.search) settings.erase("search"); // as model files were before the search
    return {{"format", std::string(kModelFormatName)},
            {"schema_version", kModelSchemaVersion},
            {"settings", std::move(settings)},
            {"metadata", metadataJson(model.metadata)},
            {"phases", std::move(phases)}};
}

namespace {

/// "FILE: not saved: " and nlohmann's English; its invalid UTF-8 (the one text it refuses to
/// write) as a catalogue message, its detail (which byte) kept as a technical tail.
std::string notSavedText(const std::filesystem::path& file, std::string_view what) {
    constexpr std::string_view kNotUtf8 = "[json.exception.type_error.316] ";
    if (what.starts_with(kNotUtf8) && what.size() > kNotUtf8.size())
        return formatMessage("model.notSavedNotUtf8", {file.string(), std::string(what.substr(kNotUtf8.size()))});
    return file.string() + ": not saved: " + std::string(what);
}

} // namespace

void saveModel(const Model& model, const std::filesystem::path& file) {
    const json document = modelToJson(model);
    // Never write a file that loadModel would refuse (NaN would even be written as null).
    modelFromJson(document, formatMessage("model.notSaved", {file.string()}));
    std::string text;
    try {
        appendPretty(document, 0, text);
    } catch (const json::exception& e) {
        throw DataError(notSavedText(file, e.what())); // e.g. a note that is not UTF-8
    }
    text += '\n';
    writeFileAtomically(file, text);
}

} // namespace snapid
