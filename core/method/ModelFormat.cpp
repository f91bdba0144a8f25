// SPDX-License-Identifier: Apache-2.0
#include "method/ModelFormat.h"

#include "method/JsonFields.h"
#include "method/TrainingSettingSpecs.h"

#include "method/AtomicFile.h"
#include "method/Channel.h"
#include "method/Error.h"
#include "method/Phase.h"
#include "method/State.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_set>

// The layout is written down in docs/formats.md ("Model file"). Two goals shape this file:
//  - Lossless: every double is written in nlohmann's shortest round-trip form, so a model that is
//    saved and loaded again predicts bit for bit the same (save -> load -> save is byte-identical).
//  - Trustworthy on the online path: modelFromJson checks every field, type, range, dimension and
//    tree link before a Model exists, so the Identifier never meets a half-valid model. Each
//    message names the JSON path of the offending value.

namespace snapid {

using nlohmann::json;

namespace {

constexpr std::string_view kFormatName = "snapid-model";

/// The keys that only internal nodes carry; a leaf (one state) has none of them.
constexpr std::array<std::string_view, 13> kInternalNodeKeys{
    "component",      "component_label",       "positive_states",    "negative_states",
    "positive_child", "negative_child",        "fpca",               "classifier",
    "loo_accuracy",   "loo_balanced_accuracy", "selection_accuracy", "candidates",
    "locked"};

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
              {"t_span_s", pm.tSpanSeconds},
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

// ------------------------------------------------------------------------------------------------
// Reading

/// A number for a message: integral values without ".0", others in shortest round-trip form.
std::string numberText(double d) {
    if (std::isnan(d)) return "nan";
    if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
    if (d == std::trunc(d) && std::abs(d) < 1e15) return std::to_string(static_cast<long long>(d));
    return json(d).dump();
}

std::string statesText(const std::vector<int>& states) { return integersJson(states).dump(); }

/// A JSON value and its path in the document, with typed accessors that fail with
/// "<where>: <path>: <what>".
class Field {
public:
    Field(const json& value, std::string path, const std::string& where)
        : _value(value), _path(std::move(path)), _where(where) {}

    const json& value() const { return _value; }
    const std::string& path() const { return _path; }
    bool isNull() const { return _value.is_null(); }

    [[noreturn]] void fail(const std::string& what) const {
        throw DataError(_where + ": " + (_path.empty() ? std::string("document") : _path) + ": " +
                        what);
    }
    [[noreturn]] void failAt(size_t index, const std::string& what) const {
        element(index).fail(what);
    }

    void requireObject() const {
        if (!_value.is_object()) fail("expected an object, got " + typeName());
    }
    bool has(std::string_view key) const {
        return _value.is_object() && _value.find(key) != _value.end();
    }
    Field member(std::string_view key) const {
        requireObject();
        const auto it = _value.find(key);
        const std::string path = _path.empty() ? std::string(key) : _path + "." + std::string(key);
        if (it == _value.end()) Field(_value, path, _where).fail("missing");
        return Field(*it, path, _where);
    }
    Field element(size_t index) const {
        return Field(_value[index], _path + "[" + std::to_string(index) + "]", _where);
    }

    size_t arraySize() const {
        if (!_value.is_array()) fail("expected an array, got " + typeName());
        return _value.size();
    }
    void requireSize(size_t expected, std::string_view items, std::string_view why) const {
        const size_t n = arraySize();
        if (n != expected)
            fail("expected " + std::to_string(expected) + " " + std::string(items) +
                 (why.empty() ? "" : " (" + std::string(why) + ")") + ", got " + std::to_string(n));
    }

    double number() const { return numberOf(_value, *this); }
    double numberAbove(double low) const {
        const double d = number();
        if (!(d > low)) fail("expected a number > " + numberText(low) + ", got " + numberText(d));
        return d;
    }
    double numberAtLeast(double low) const {
        const double d = number();
        if (!(d >= low)) fail("expected a number >= " + numberText(low) + ", got " + numberText(d));
        return d;
    }
    double fraction() const {
        const double d = number();
        if (!(d >= 0.0 && d <= 1.0)) fail("expected a number in [0, 1], got " + numberText(d));
        return d;
    }

    int integer() const {
        if (!_value.is_number_integer()) fail("expected an integer, got " + valueText());
        if (_value.is_number_unsigned()) {
            const auto u = _value.get<std::uint64_t>();
            if (u > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
                fail("integer " + _value.dump() + " is out of range");
            return static_cast<int>(u);
        }
        const auto i = _value.get<std::int64_t>();
        if (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max())
            fail("integer " + _value.dump() + " is out of range");
        return static_cast<int>(i);
    }
    int integerIn(int low, int high) const {
        const int i = integer();
        if (i < low || i > high)
            fail("expected an integer in " + std::to_string(low) + ".." + std::to_string(high) +
                 ", got " + std::to_string(i));
        return i;
    }
    int integerAtLeast(int low) const {
        const int i = integer();
        if (i < low)
            fail("expected an integer >= " + std::to_string(low) + ", got " + std::to_string(i));
        return i;
    }
    std::uint64_t unsignedInteger() const {
        if (!_value.is_number_unsigned())
            fail("expected an integer in 0.." +
                 std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got " + valueText());
        return _value.get<std::uint64_t>();
    }
    bool boolean() const {
        if (!_value.is_boolean()) fail("expected true or false, got " + valueText());
        return _value.get<bool>();
    }
    std::string string() const {
        if (!_value.is_string()) fail("expected a string, got " + valueText());
        return _value.get<std::string>();
    }

    /// An array of finite numbers, optionally of a given length.
    Eigen::VectorXd numbers(std::optional<size_t> expected = std::nullopt,
                            std::string_view why = {}) const {
        if (expected)
            requireSize(*expected, "numbers", why);
        const auto& items = arrayItems();
        Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
        for (size_t i = 0; i < items.size(); ++i) {
            const json& item = items[i];
            // Fast path: element paths are only built for a failing element.
            if (item.is_number_float()) {
                const double d = item.get<double>();
                if (std::isfinite(d)) {
                    v[static_cast<Eigen::Index>(i)] = d;
                    continue;
                }
            }
            v[static_cast<Eigen::Index>(i)] = element(i).number();
        }
        return v;
    }

    /// `rows` arrays of `cols` numbers each, as a rows x cols matrix.
    Eigen::MatrixXd rowsOf(size_t rows, std::string_view rowsWhy, size_t cols,
                           std::string_view colsWhy) const {
        requireSize(rows, "arrays", rowsWhy);
        Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
        for (size_t r = 0; r < rows; ++r)
            m.row(static_cast<Eigen::Index>(r)) = element(r).numbers(cols, colsWhy).transpose();
        return m;
    }

private:
    const json::array_t& arrayItems() const {
        arraySize();
        return _value.get_ref<const json::array_t&>();
    }
    std::string typeName() const { return _value.type_name(); }
    std::string valueText() const {
        if (_value.is_object() || _value.is_array()) return std::string("an ") + _value.type_name();
        if (_value.is_number_float()) return numberText(_value.get<double>());
        return _value.dump();
    }
    static double numberOf(const json& value, const Field& field) {
        if (!value.is_number()) field.fail("expected a number, got " + field.valueText());
        const double d = value.get<double>();
        if (!std::isfinite(d)) field.fail("expected a finite number, got " + numberText(d));
        return d;
    }

    const json& _value;
    std::string _path;
    const std::string& _where;
};

/// The field `key` of a settings object ("fpca.components": member fpca, then components).
Field settingField(const Field& settings, std::string_view key) {
    const size_t dot = key.find('.');
    if (dot == std::string_view::npos) return settings.member(key);
    return settings.member(key.substr(0, dot)).member(key.substr(dot + 1));
}

/// Reads one numeric setting and checks it against its description (TrainingSettingSpecs).
void readSetting(const Field& field, const TrainingSettingSpec& spec, TrainingSettings& s) {
    const double v = spec.info.integer ? field.integer() : field.number();
    const std::string problem = settingProblem(spec.info, v);
    if (!problem.empty()) field.fail(problem);
    spec.set(s, v);
}

void readSetting(const Field& settings, std::string_view key, TrainingSettings& s) {
    readSetting(settingField(settings, key), trainingSettingSpec(key), s);
}

/// A list of states: integers 1..9, ascending, no repeats, at least one.
std::vector<int> readStates(const Field& f) {
    const size_t n = f.arraySize();
    if (n == 0) f.fail("expected at least one state");
    std::vector<int> states;
    states.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        const int s = f.element(i).integer();
        if (!isValidState(s))
            f.failAt(i, std::to_string(s) + " is not a state (1.." + std::to_string(kStateCount) + ")");
        if (!states.empty() && s <= states.back())
            f.failAt(i, "states must be ascending without repeats, got " + std::to_string(s) +
                            " after " + std::to_string(states.back()));
        states.push_back(s);
    }
    return states;
}

/// Checks that `subset` (read from f) holds only states of `of`.
void requireSubset(const Field& f, const std::vector<int>& subset, const std::vector<int>& of,
                   std::string_view ofName) {
    for (size_t i = 0; i < subset.size(); ++i)
        if (!std::binary_search(of.begin(), of.end(), subset[i]))
            f.failAt(i, "state " + std::to_string(subset[i]) + " is not one of " +
                            std::string(ofName) + " " + statesText(of));
}

/// The resampling grid of a phase: gridPointCount(tSpan, rate) = round(tSpan * rate) + 1 points
/// spaced 1 / rate (Profile.h). Every fPCA of the phase lives on it.
struct Grid {
    size_t points = 0;
    double dtSeconds = 0.0;
};

FpcaFit readFpca(const Field& f, const Grid& grid) {
    f.requireObject();
    FpcaFit fit;
    const Field dt = f.member("dt_s");
    fit.dtSeconds = dt.numberAbove(0.0);
    // The builder may compute dt as 1 / rate or tSpan / (n - 1): allow a few ulps of difference.
    if (std::abs(fit.dtSeconds - grid.dtSeconds) > 1e-9 * grid.dtSeconds)
        dt.fail("expected the phase's grid spacing 1 / rate_hz = " + numberText(grid.dtSeconds) +
                ", got " + numberText(fit.dtSeconds));
    const std::string gridWhy = "the phase grid has " + std::to_string(grid.points) + " points";
    fit.mean = f.member("mean").numbers(grid.points, gridWhy);
    const Field eigenvalues = f.member("eigenvalues");
    fit.eigenvalues = eigenvalues.numbers();
    const size_t p = static_cast<size_t>(fit.eigenvalues.size());
    if (p == 0) eigenvalues.fail("expected at least one eigenvalue (p >= 1)");
    for (size_t k = 0; k < p; ++k)
        if (fit.eigenvalues[static_cast<Eigen::Index>(k)] < 0.0)
            eigenvalues.failAt(k, "an eigenvalue (a variance) must be >= 0, got " +
                                      numberText(fit.eigenvalues[static_cast<Eigen::Index>(k)]));
    const std::string pWhy = "p = " + std::to_string(p) + " eigenvalues";
    // Stored as p columns of n grid values; Eigen's n x p is the transpose of that list.
    fit.eigenfunctions = f.member("eigenfunctions").rowsOf(p, pWhy, grid.points, gridWhy).transpose();
    const Field explained = f.member("explained_ratio");
    fit.explainedRatio = explained.numbers(p, pWhy);
    for (size_t k = 0; k < p; ++k) {
        const double r = fit.explainedRatio[static_cast<Eigen::Index>(k)];
        if (!(r >= 0.0 && r <= 1.0))
            explained.failAt(k, "expected a number in [0, 1], got " + numberText(r));
    }
    fit.projection = f.member("projection").rowsOf(p, pWhy, grid.points, gridWhy);
    return fit;
}

ProbabilisticSvm readClassifier(const Field& f, size_t featureCount) {
    f.requireObject();
    ProbabilisticSvm c;
    const std::string dWhy = "the node's fPCA keeps p = " + std::to_string(featureCount) + " scores";
    const Field standardiser = f.member("standardiser");
    c.standardiser.mean = standardiser.member("mean").numbers(featureCount, dWhy);
    const Field scale = standardiser.member("scale");
    c.standardiser.scale = scale.numbers(featureCount, dWhy);
    for (size_t k = 0; k < featureCount; ++k)
        if (!(c.standardiser.scale[static_cast<Eigen::Index>(k)] > 0.0))
            scale.failAt(k, "a scale must be > 0, got " +
                                numberText(c.standardiser.scale[static_cast<Eigen::Index>(k)]));

    const Field svm = f.member("svm");
    c.svm.gamma = svm.member("gamma").numberAbove(0.0);
    c.svm.C = svm.member("C").numberAbove(0.0);
    c.svm.rho = svm.member("rho").number();
    const Field vectors = svm.member("support_vectors");
    const size_t m = vectors.arraySize();
    const std::string mWhy = std::to_string(m) + " support vectors";
    // A one-class training set gives a constant model with no support vectors: keep its width.
    c.svm.supportVectors = vectors.rowsOf(m, mWhy, featureCount, dWhy);
    c.svm.coefficients = svm.member("coefficients").numbers(m, mWhy);
    const Field indices = svm.member("support_indices");
    indices.requireSize(m, "integers", mWhy);
    std::unordered_set<int> seen;
    c.svm.supportIndices.reserve(m);
    for (size_t i = 0; i < m; ++i) {
        const int index = indices.element(i).integerAtLeast(0);
        if (!seen.insert(index).second)
            indices.failAt(i, "training row " + std::to_string(index) + " appears twice");
        c.svm.supportIndices.push_back(index);
    }

    const Field sigmoid = f.member("sigmoid");
    c.sigmoid.A = sigmoid.member("A").number();
    c.sigmoid.B = sigmoid.member("B").number();
    return c;
}

/// Reads one node on its own; links between nodes are checked by checkTreeLinks.
TreeNode readNode(const Field& f, size_t index, const PhaseModel& phase, const Grid& grid) {
    f.requireObject();
    TreeNode node;
    const Field id = f.member("id");
    node.id = id.integer();
    if (node.id != static_cast<int>(index))
        id.fail("expected " + std::to_string(index) + " (ids equal the node's index), got " +
                std::to_string(node.id));
    node.parent = f.member("parent").integer();
    node.states = readStates(f.member("states"));

    const Field trials = f.member("trial_ids");
    const size_t trialCount = trials.arraySize();
    node.trialIds.reserve(trialCount);
    std::unordered_set<std::string> seenTrials;
    for (size_t i = 0; i < trialCount; ++i) {
        const Field t = trials.element(i);
        std::string trialId = t.string();
        if (trialId.empty()) t.fail("expected a trial id, got an empty string");
        if (!seenTrials.insert(trialId).second) t.fail("trial \"" + trialId + "\" appears twice");
        node.trialIds.push_back(std::move(trialId));
    }

    if (node.isLeaf()) {
        for (const auto key : kInternalNodeKeys)
            if (f.has(key))
                f.member(key).fail("a leaf (one state) has no " + std::string(key));
        return node;
    }

    node.component = f.member("component").integerIn(0, kChannelCount - 1);
    const Field label = f.member("component_label");
    const std::string expectedLabel(channelInfo(node.component).label);
    if (label.string() != expectedLabel)
        label.fail("expected \"" + expectedLabel + "\" for component " +
                   std::to_string(node.component) + ", got \"" + label.string() + "\"");

    // positive_states (C) and negative_states partition the node's states, both non-empty.
    const Field positive = f.member("positive_states");
    const Field negative = f.member("negative_states");
    node.positiveStates = readStates(positive);
    node.negativeStates = readStates(negative);
    requireSubset(positive, node.positiveStates, node.states, "the node's states");
    requireSubset(negative, node.negativeStates, node.states, "the node's states");
    for (size_t i = 0; i < node.negativeStates.size(); ++i)
        if (std::binary_search(node.positiveStates.begin(), node.positiveStates.end(),
                               node.negativeStates[i]))
            negative.failAt(i, "state " + std::to_string(node.negativeStates[i]) +
                                   " is also in positive_states");
    if (node.positiveStates.size() + node.negativeStates.size() != node.states.size())
        negative.fail("positive_states " + statesText(node.positiveStates) + " and negative_states " +
                      statesText(node.negativeStates) + " do not cover the node's states " +
                      statesText(node.states));

    node.positiveChild = f.member("positive_child").integer();
    node.negativeChild = f.member("negative_child").integer();

    const Field fpca = f.member("fpca");
    const FpcaFit* fit = nullptr;
    if (!fpca.isNull()) {
        node.fpca = readFpca(fpca, grid);
        fit = &*node.fpca;
    } else {
        const auto& global = phase.globalFpca[static_cast<size_t>(node.component)];
        if (!global)
            fpca.fail("null, but the phase has no global fPCA for component " +
                      std::to_string(node.component) + " (" + expectedLabel + ")");
        fit = &*global;
    }
    node.classifier =
        readClassifier(f.member("classifier"), static_cast<size_t>(fit->componentCount()));
    node.looAccuracy = f.member("loo_accuracy").fraction();
    node.looBalancedAccuracy = f.member("loo_balanced_accuracy").fraction();
    node.selectionAccuracy = f.member("selection_accuracy").fraction();

    const Field candidates = f.member("candidates");
    const size_t candidateCount = candidates.arraySize();
    node.candidates.reserve(candidateCount);
    for (size_t i = 0; i < candidateCount; ++i) {
        const Field c = candidates.element(i);
        c.requireObject();
        SplitCandidate candidate;
        candidate.component = c.member("component").integerIn(0, kChannelCount - 1);
        const Field states = c.member("positive_states");
        candidate.positiveStates = readStates(states);
        requireSubset(states, candidate.positiveStates, node.states, "the node's states");
        if (candidate.positiveStates.size() == node.states.size())
            states.fail("a split needs states on both sides, got all of " + statesText(node.states));
        candidate.eq1 = c.member("eq1").fraction();
        candidate.balanced = c.member("balanced").fraction();
        node.candidates.push_back(std::move(candidate));
    }
    node.locked = f.member("locked").boolean();
    return node;
}

/// Tree links (Algorithm 1, breadth-first ids): the root is node 0 with parent -1; each other
/// node names an earlier parent that has it as a child; each internal node's children are later
/// nodes whose states are exactly its positive and negative states and which name it as parent.
void checkTreeLinks(const std::vector<Field>& fields, const std::vector<TreeNode>& nodes) {
    const int count = static_cast<int>(nodes.size());
    for (int i = 0; i < count; ++i) {
        const TreeNode& node = nodes[static_cast<size_t>(i)];
        const Field& f = fields[static_cast<size_t>(i)];
        if (i == 0) {
            if (node.parent != -1)
                f.member("parent").fail("expected -1 for the root (node 0), got " +
                                        std::to_string(node.parent));
        } else {
            if (node.parent < 0 || node.parent >= i)
                f.member("parent").fail("expected an earlier node id (0.." + std::to_string(i - 1) +
                                        "), got " + std::to_string(node.parent));
            const TreeNode& parent = nodes[static_cast<size_t>(node.parent)];
            if (parent.isLeaf() || (parent.positiveChild != i && parent.negativeChild != i))
                f.member("parent").fail("node " + std::to_string(node.parent) +
                                        " does not have this node (" + std::to_string(i) +
                                        ") as a child");
        }
        if (node.isLeaf()) continue;
        const auto checkChild = [&](std::string_view key, int child,
                                    const std::vector<int>& states, std::string_view side) {
            const Field c = f.member(key);
            if (child <= i || child >= count)
                c.fail("expected a later node id (" + std::to_string(i + 1) + ".." +
                       std::to_string(count - 1) + "), got " + std::to_string(child));
            const TreeNode& target = nodes[static_cast<size_t>(child)];
            if (target.states != states)
                c.fail("node " + std::to_string(child) + " holds states " + statesText(target.states) +
                       ", not " + std::string(side) + " " + statesText(states));
            if (target.parent != i)
                c.fail("node " + std::to_string(child) + " names parent " +
                       std::to_string(target.parent) + ", not this node (" + std::to_string(i) + ")");
        };
        checkChild("positive_child", node.positiveChild, node.positiveStates, "positive_states");
        checkChild("negative_child", node.negativeChild, node.negativeStates, "negative_states");
    }
}

// The search's optional phase keys (see addSearchJson).
void readSearch(const Field& f, PhaseModel& pm) {
    if (f.has("search")) {
        const Field s = f.member("search");
        PhaseSearch search;
        const Field scope = s.member("scope");
        const auto sc = searchScopeFromKey(scope.string());
        if (!sc) scope.fail("unknown search scope \"" + scope.string() + "\" (expected node or tree)");
        search.scope = *sc;
        const Field tree = s.member("tree_setting");
        if (!tree.isNull())
            search.treeSetting = ClassifierSetting{tree.member("components").integerAtLeast(1),
                                                   tree.member("C").numberAbove(0.0),
                                                   tree.member("gamma").numberAbove(0.0)};
        const Field heldOut = s.member("held_out");
        const Field folds = heldOut.member("fold_success");
        const size_t n = folds.arraySize();
        for (size_t i = 0; i < n; ++i) search.foldSuccess.push_back(folds.element(i).fraction());
        search.success = heldOut.member("success").fraction();
        search.spread = heldOut.member("spread").numberAtLeast(0.0);
        pm.search = std::move(search);
    }
    if (f.has("training_warnings")) {
        const Field w = f.member("training_warnings");
        const size_t n = w.arraySize();
        for (size_t i = 0; i < n; ++i) pm.trainingWarnings.push_back(w.element(i).string());
    }
}

Reliability readReliability(const Field& f) {
    f.requireObject();
    Reliability r;
    r.trials = f.member("trials").integerAtLeast(0);
    r.brier = f.member("brier").numberAtLeast(0.0);
    r.logLoss = f.member("log_loss").numberAtLeast(0.0);
    const Field bins = f.member("bins");
    for (size_t i = 0; i < bins.arraySize(); ++i) {
        const Field b = bins.element(i);
        b.requireObject();
        ReliabilityBin bin;
        bin.from = b.member("from").fraction();
        bin.to = b.member("to").fraction();
        bin.count = b.member("count").integerAtLeast(0);
        bin.meanPredicted = b.member("mean_predicted").fraction();
        bin.observed = b.member("observed").fraction();
        r.bins.push_back(bin);
    }
    return r;
}

TreeCalibrationRecord readCalibration(const Field& f) {
    f.requireObject();
    TreeCalibrationRecord c;
    c.parameters.temperature = f.member("temperature").numberAbove(0.0);
    const Field floor = f.member("floor");
    c.parameters.floor = floor.fraction();
    if (c.parameters.floor >= 1.0) floor.fail("expected a number in [0, 1), got 1");
    c.folds = f.member("folds").integerAtLeast(2);
    c.before = readReliability(f.member("before"));
    c.after = readReliability(f.member("after"));
    return c;
}

HeldOutCounts readCounts(const Field& f) {
    f.requireObject();
    HeldOutCounts c;
    c.trials = f.member("trials").integerAtLeast(0);
    const auto count = [&](std::string_view key) {
        const Field k = f.member(key);
        const int v = k.integerAtLeast(0);
        if (v > c.trials) k.fail("expected at most trials = " + std::to_string(c.trials) + ", got " + std::to_string(v));
        return v;
    };
    c.assemblyCorrect = count("assembly_correct");
    c.finalCorrect = count("final_correct");
    c.probed = count("probed");
    c.improved = count("improved");
    c.deteriorated = count("deteriorated");
    return c;
}

IdentificationChoice readIdentification(const Field& f) {
    f.requireObject();
    IdentificationChoice c;
    IdentifySettings& s = c.settings;
    s.useModelChoice = false;
    const Field policy = f.member("policy");
    const auto p = probePolicyFromKey(policy.string());
    if (!p)
        policy.fail("unknown policy \"" + policy.string() +
                    "\" (expected weakest-node-accuracy, weakest-node-score or fused)");
    s.policy = *p;
    s.scoreThreshold = f.member("score_threshold").numberAtLeast(0.0);
    s.accuracyThreshold = f.member("accuracy_threshold").fraction();
    const Field probability = f.member("probability_threshold");
    if (!probability.isNull()) s.probabilityThreshold = probability.numberAtLeast(0.0);
    c.folds = f.member("folds").integerAtLeast(0);
    c.candidates = f.member("candidates").integerAtLeast(0);
    c.chosen = readCounts(f.member("chosen"));
    c.paper = readCounts(f.member("paper"));
    const Field rates = f.member("fold_final_rates");
    const Eigen::VectorXd r = rates.numbers();
    for (Eigen::Index i = 0; i < r.size(); ++i) {
        if (!(r[i] >= 0.0 && r[i] <= 1.0))
            rates.failAt(static_cast<size_t>(i), "expected a number in [0, 1], got " + numberText(r[i]));
        c.foldFinalRates.push_back(r[i]);
    }
    c.note = f.member("note").string();
    return c;
}

PhaseModel readPhase(const Field& f) {
    f.requireObject();
    PhaseModel pm;
    const Field key = f.member("phase");
    const std::string keyText = key.string();
    const auto phase = phaseFromKey(keyText);
    if (!phase) key.fail("unknown phase \"" + keyText + "\" (expected assembly, probe_px or probe_nx)");
    pm.phase = *phase;
    // The phase's grid follows the settings' descriptions of t_span and the rate.
    TrainingSettings phaseSettings;
    readSetting(f, "t_span_s", phaseSettings);
    pm.tSpanSeconds = phaseSettings.tSpanSeconds;
    const Field rate = f.member("rate_hz");
    readSetting(f, "rate_hz", phaseSettings);
    pm.rateHz = phaseSettings.rateHz;
    constexpr double kMaxGridPoints = 1e7;
    if (pm.tSpanSeconds * pm.rateHz > kMaxGridPoints)
        rate.fail("t_span_s * rate_hz = " + numberText(pm.tSpanSeconds * pm.rateHz) +
                  " grid intervals is implausibly many");
    const Grid grid{static_cast<size_t>(std::llround(pm.tSpanSeconds * pm.rateHz)) + 1,
                    1.0 / pm.rateHz};

    const Field global = f.member("global_fpca");
    if (!global.isNull()) {
        global.requireSize(static_cast<size_t>(kChannelCount), "entries",
                           "one per component Fx Fy Fz Tx Ty Tz, each an fPCA or null");
        for (size_t j = 0; j < static_cast<size_t>(kChannelCount); ++j) {
            const Field entry = global.element(j);
            if (!entry.isNull()) pm.globalFpca[j] = readFpca(entry, grid);
        }
    }

    const Field nodes = f.member("tree").member("nodes");
    const size_t count = nodes.arraySize();
    if (count == 0) nodes.fail("expected at least one node (the root)");
    std::vector<Field> fields;
    fields.reserve(count);
    pm.tree.nodes.reserve(count);
    for (size_t i = 0; i < count; ++i) {
        fields.push_back(nodes.element(i));
        pm.tree.nodes.push_back(readNode(fields.back(), i, pm, grid));
    }
    checkTreeLinks(fields, pm.tree.nodes);
    readSearch(f, pm);
    if (f.has("calibration") && !f.member("calibration").isNull())
        pm.calibration = readCalibration(f.member("calibration"));
    if (f.has("identification") && !f.member("identification").isNull()) {
        const Field identification = f.member("identification");
        if (pm.phase != Phase::Assembly) identification.fail("only the assembly phase carries the identification rules");
        pm.identification = readIdentification(identification);
    }
    return pm;
}

// "search": false or {"scope", "components", "candidates"}; a model file
// without the key was trained with fixed settings (before the search, or with --no-search).
void readSearchSettings(const Field& f, TrainingSettings& s) {
    s.search = false;
    if (!f.has("search")) return;
    const Field search = f.member("search");
    if (search.value().is_boolean()) {
        if (search.boolean()) search.fail("expected false or an object");
        return;
    }
    s.search = true;
    const Field scope = search.member("scope");
    const auto sc = searchScopeFromKey(scope.string());
    if (!sc) scope.fail("unknown search scope \"" + scope.string() + "\" (expected node or tree)");
    s.searchScope = *sc;
    const Field components = search.member("components");
    const size_t n = components.arraySize();
    if (n == 0) components.fail("expected at least one value");
    s.searchComponents.clear();
    for (size_t i = 0; i < n; ++i) s.searchComponents.push_back(components.element(i).integerAtLeast(1));
    readSetting(f, "search.candidates", s);
}

TrainingSettings readSettings(const Field& f) {
    f.requireObject();
    TrainingSettings s;
    readSetting(f, "t_span_s", s);
    if (!f.member("probe_t_span_s").isNull()) readSetting(f, "probe_t_span_s", s);
    readSetting(f, "rate_hz", s);

    const Field fpca = f.member("fpca");
    const Field method = fpca.member("method");
    const auto m = fpcaMethodFromKey(method.string());
    if (!m) method.fail("unknown fPCA method \"" + method.string() + "\" (expected bspline or discrete)");
    s.fpca.method = *m;
    for (const char* key : {"fpca.components", "fpca.basis_size", "fpca.roughness_penalty"}) readSetting(f, key, s);

    const Field scope = f.member("scope");
    const auto sc = fpcaScopeFromKey(scope.string());
    if (!sc) scope.fail("unknown fPCA scope \"" + scope.string() + "\" (expected node or global)");
    s.scope = *sc;
    const Field selection = f.member("selection");
    const auto sel = selectionFromKey(selection.string());
    if (!sel) selection.fail("unknown selection \"" + selection.string() + "\" (expected kfold or loo)");
    s.selection = *sel;
    readSetting(f, "folds", s);
    s.seed = f.member("seed").unsignedInteger();

    const Field svm = f.member("svm");
    readSetting(f, "svm.C", s);
    readSetting(f, "svm.gamma", s);
    s.svm.gridSearch = svm.member("grid_search").boolean();
    const auto readGrid = [](const Field& g) {
        const Eigen::VectorXd v = g.numbers();
        if (v.size() == 0) g.fail("expected at least one value");
        for (Eigen::Index i = 0; i < v.size(); ++i)
            if (!(v[i] > 0.0))
                g.failAt(static_cast<size_t>(i), "expected a number > 0, got " + numberText(v[i]));
        return std::vector<double>(v.data(), v.data() + v.size());
    };
    s.svm.gridC = readGrid(svm.member("grid_C"));
    s.svm.gridGamma = readGrid(svm.member("grid_gamma"));
    readSetting(f, "svm.grid_folds", s);
    readSetting(f, "kept_candidates", s);
    readSearchSettings(f, s);
    return s;
}

ModelMetadata readMetadata(const Field& f) {
    f.requireObject();
    ModelMetadata m;
    m.datasetName = f.member("dataset_name").string();
    const Field digest = f.member("dataset_digest");
    m.datasetDigest = digest.string();
    const bool hex = std::all_of(m.datasetDigest.begin(), m.datasetDigest.end(), [](char c) {
        return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
    });
    if (!m.datasetDigest.empty() && (m.datasetDigest.size() != 64 || !hex))
        digest.fail("expected a SHA-256 digest (64 lower-case hex digits) or \"\", got \"" +
                    m.datasetDigest + "\"");
    m.trialCount = f.member("trial_count").integerAtLeast(0);
    m.createdUtc = f.member("created_utc").string();
    m.snapidVersion = f.member("snapid_version").string();
    m.trainingSeconds = f.member("training_s").numberAtLeast(0.0);
    m.note = f.member("note").string();
    return m;
}

std::string readFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw DataError(file.string() + ": cannot open the model file");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw DataError(file.string() + ": cannot read the model file");
    return text;
}

} // namespace

// ------------------------------------------------------------------------------------------------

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
                                       {"candidates", s.searchCandidates}}
                                : json(false)}};
}

TrainingSettings trainingSettingsFromJson(const json& settings, const std::string& where, const std::string& path) {
    return readSettings(Field(settings, path, where));
}

json modelToJson(const Model& model) {
    json phases = json::array();
    for (const auto& pm : model.phases) phases.push_back(phaseJson(pm));
    json settings = trainingSettingsJson(model.settings);
    if (!model.settings.search) settings.erase("search"); // as model files were before the search
    return {{"format", std::string(kFormatName)},
            {"schema_version", kModelSchemaVersion},
            {"settings", std::move(settings)},
            {"metadata", metadataJson(model.metadata)},
            {"phases", std::move(phases)}};
}

Model modelFromJson(const json& document, const std::string& where) {
    const Field root(document, "", where);
    root.requireObject();
    const Field format = root.member("format");
    if (format.string() != kFormatName)
        format.fail("expected \"" + std::string(kFormatName) + "\", got \"" + format.string() + "\"");
    const Field version = root.member("schema_version");
    const int schema = version.integer();
    if (schema > kModelSchemaVersion)
        version.fail("schema " + std::to_string(schema) + " is newer than schema " +
                     std::to_string(kModelSchemaVersion) +
                     ", the newest this SnapID reads: update SnapID to load this model");
    if (schema < 1) version.fail("expected 1, got " + std::to_string(schema));

    Model model;
    model.schemaVersion = schema;
    model.settings = readSettings(root.member("settings"));
    model.metadata = readMetadata(root.member("metadata"));

    const Field phases = root.member("phases");
    const size_t count = phases.arraySize();
    if (count == 0) phases.fail("expected at least the assembly phase");
    model.phases.reserve(count);
    for (size_t i = 0; i < count; ++i) {
        const Field f = phases.element(i);
        PhaseModel pm = readPhase(f);
        if (i == 0 && pm.phase != Phase::Assembly)
            f.member("phase").fail("the first phase must be assembly, got " +
                                   std::string(phaseKey(pm.phase)));
        if (model.phase(pm.phase))
            f.member("phase").fail(std::string(phaseKey(pm.phase)) + " appears twice");
        model.phases.push_back(std::move(pm));
    }
    return model;
}

void saveModel(const Model& model, const std::filesystem::path& file) {
    const json document = modelToJson(model);
    // Never write a file that loadModel would refuse (NaN would even be written as null).
    modelFromJson(document, file.string() + ": not saved");
    std::string text;
    try {
        appendPretty(document, 0, text);
    } catch (const json::exception& e) {
        throw DataError(file.string() + ": not saved: " + e.what()); // e.g. a note that is not UTF-8
    }
    text += '\n';
    writeFileAtomically(file, text);
}

Model loadModel(const std::filesystem::path& file) {
    const std::string text = readFile(file);
    return modelFromJson(parseJsonText(text, file.string()), file.string());
}

} // namespace snapid
