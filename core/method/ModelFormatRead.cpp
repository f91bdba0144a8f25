// SPDX-License-Identifier: Apache-2.0
// Reading and validating the model file (ModelFormat.h): every field, type, range, dimension
// and tree link is checked before a Model exists; messages name the JSON path.
#include "method/ModelFormat.h"

#include "method/Channel.h"
#include "method/Error.h"
#include "method/JsonField.h"
#include "method/ModelFormatTSpan.h"
#include "method/Phase.h"
#include "method/State.h"
#include "method/TrainingSettingSpecs.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>
#include <string_view>
#include <unordered_set>

namespace snapid {

using nlohmann::json;

namespace {

/// The keys that only internal nodes carry; a leaf (one state) has none of them.
constexpr std::array<std::string_view, 13> kInternalNodeKeys{
    "component",      "component_label",       "positive_states",    "negative_states",
    "positive_child", "negative_child",        "fpca",               "classifier",
    "loo_accuracy",   "loo_balanced_accuracy", "selection_accuracy", "candidates",
    "locked"};

std::string statesText(const std::vector<int>& states) { return json(states).dump(); }


/// The field `key` of a settings object ("fpca.components": member fpca, then components).
JsonField settingField(const JsonField& settings, std::string_view key) {
    const size_t dot = key.find('.');
    if (dot == std::string_view::npos) return settings.member(key);
    return settings.member(key.substr(0, dot)).member(key.substr(dot + 1));
}

/// Reads one numeric setting and checks it against its description (TrainingSettingSpecs).
void readSetting(const JsonField& field, const TrainingSettingSpec& spec, TrainingSettings& s) {
    const double v = spec.info.integer ? field.integer() : field.number();
    const std::string problem = settingProblem(spec.info, v);
    if (!problem.empty()) field.fail(problem);
    spec.set(s, v);
}

void readSetting(const JsonField& settings, std::string_view key, TrainingSettings& s) {
    readSetting(settingField(settings, key), trainingSettingSpec(key), s);
}

/// A choice setting (TrainingSettingSpecs' trainingChoiceSpec(key)): one of its keys.
template <typename Key>
Key readChoice(const JsonField& field, std::string_view key, std::optional<Key> (*fromKey)(std::string_view)) {
    const std::string value = field.text();
    if (const std::string problem = choiceProblem(trainingChoiceSpec(key), value); !problem.empty()) field.fail(problem);
    return fromKey(value).value();
}

/// A list of states: integers 1..9, ascending, no repeats, at least one.
std::vector<int> readStates(const JsonField& f) {
    const size_t n = f.arraySize();
    if (n == 0) f.fail(formatMessage("model.noState"));
    std::vector<int> states;
    states.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        const int s = f.element(i).integer();
        if (!isValidState(s))
            f.failAt(i, formatMessage("model.notAState", {std::to_string(s), std::to_string(kStateCount)}));
        if (!states.empty() && s <= states.back())
            f.failAt(i, formatMessage("model.statesOrder", {std::to_string(s), std::to_string(states.back())}));
        states.push_back(s);
    }
    return states;
}

/// Checks that `subset` (read from f) holds only states of the node's states `of`.
void requireSubset(const JsonField& f, const std::vector<int>& subset, const std::vector<int>& of) {
    for (size_t i = 0; i < subset.size(); ++i)
        if (!std::binary_search(of.begin(), of.end(), subset[i]))
            f.failAt(i, formatMessage("model.notNodeState", {std::to_string(subset[i]), statesText(of)}));
}

/// The resampling grid of a phase: gridPointCount(tSpan, rate) = round(tSpan * rate) + 1 points
/// spaced 1 / rate (Profile.h). Every fPCA of the phase lives on it.
struct Grid {
    size_t points = 0;
    double dtSeconds = 0.0;
};

FpcaFit readFpca(const JsonField& f, const Grid& grid) {
    f.requireObject();
    FpcaFit fit;
    const JsonField dt = f.member("dt_s");
    fit.dtSeconds = dt.numberAbove(0.0);
    // The builder may compute dt as 1 / rate or tSpan / (n - 1): allow a few ulps of difference.
    if (std::abs(fit.dtSeconds - grid.dtSeconds) > 1e-9 * grid.dtSeconds)
        dt.fail(formatMessage("model.gridSpacing", {jsonNumberText(grid.dtSeconds), jsonNumberText(fit.dtSeconds)}));
    const std::string gridWhy = formatMessage("model.gridPoints", {std::to_string(grid.points)});
    fit.mean = f.member("mean").numbers(grid.points, gridWhy);
    const JsonField eigenvalues = f.member("eigenvalues");
    fit.eigenvalues = eigenvalues.numbers();
    const size_t p = static_cast<size_t>(fit.eigenvalues.size());
    if (p == 0) eigenvalues.fail(formatMessage("model.noEigenvalue"));
    for (size_t k = 0; k < p; ++k)
        if (fit.eigenvalues[static_cast<Eigen::Index>(k)] < 0.0)
            eigenvalues.failAt(k, formatMessage("model.negativeEigenvalue",
                                                   {jsonNumberText(fit.eigenvalues[static_cast<Eigen::Index>(k)])}));
    const std::string pWhy = formatMessage("model.eigenvalueCount", {std::to_string(p)});
    // Stored as p columns of n grid values; Eigen's n x p is the transpose of that list.
    fit.eigenfunctions = f.member("eigenfunctions").rowsOf(p, pWhy, grid.points, gridWhy).transpose();
    const JsonField explained = f.member("explained_ratio");
    fit.explainedRatio = explained.numbers(p, pWhy);
    for (size_t k = 0; k < p; ++k) {
        const double r = fit.explainedRatio[static_cast<Eigen::Index>(k)];
        if (!(r >= 0.0 && r <= 1.0))
            explained.failAt(k, formatMessage("json.fraction", {jsonNumberText(r)}));
    }
    fit.projection = f.member("projection").rowsOf(p, pWhy, grid.points, gridWhy);
    return fit;
}

ProbabilisticSvm readClassifier(const JsonField& f, size_t featureCount) {
    f.requireObject();
    ProbabilisticSvm c;
    const std::string dWhy = formatMessage("model.scoreCount", {std::to_string(featureCount)});
    const JsonField standardiser = f.member("standardiser");
    c.standardiser.mean = standardiser.member("mean").numbers(featureCount, dWhy);
    const JsonField scale = standardiser.member("scale");
    c.standardiser.scale = scale.numbers(featureCount, dWhy);
    for (size_t k = 0; k < featureCount; ++k)
        if (!(c.standardiser.scale[static_cast<Eigen::Index>(k)] > 0.0))
            scale.failAt(k, formatMessage("model.scale", {jsonNumberText(c.standardiser.scale[static_cast<Eigen::Index>(k)])}));

    const JsonField svm = f.member("svm");
    c.svm.gamma = svm.member("gamma").numberAbove(0.0);
    c.svm.C = svm.member("C").numberAbove(0.0);
    c.svm.rho = svm.member("rho").number();
    const JsonField vectors = svm.member("support_vectors");
    const size_t m = vectors.arraySize();
    const std::string mWhy = formatMessage("model.supportVectors", {std::to_string(m)});
    // A one-class training set gives a constant model with no support vectors: keep its width.
    c.svm.supportVectors = vectors.rowsOf(m, mWhy, featureCount, dWhy);
    c.svm.coefficients = svm.member("coefficients").numbers(m, mWhy);
    const JsonField indices = svm.member("support_indices");
    indices.requireSize(m, "json.integers", mWhy);
    std::unordered_set<int> seen;
    c.svm.supportIndices.reserve(m);
    for (size_t i = 0; i < m; ++i) {
        const int index = indices.element(i).integerAtLeast(0);
        if (!seen.insert(index).second)
            indices.failAt(i, formatMessage("model.rowTwice", {std::to_string(index)}));
        c.svm.supportIndices.push_back(index);
    }

    const JsonField sigmoid = f.member("sigmoid");
    c.sigmoid.A = sigmoid.member("A").number();
    c.sigmoid.B = sigmoid.member("B").number();
    return c;
}

/// A node's trial ids: non-empty, each once.
std::vector<std::string> readTrialIds(const JsonField& trials) {
    const size_t trialCount = trials.arraySize();
    std::vector<std::string> ids;
    ids.reserve(trialCount);
    std::unordered_set<std::string> seenTrials;
    for (size_t i = 0; i < trialCount; ++i) {
        const JsonField t = trials.element(i);
        std::string trialId = t.text();
        if (trialId.empty()) t.fail(formatMessage("model.emptyTrialId"));
        if (!seenTrials.insert(trialId).second) t.fail(formatMessage("model.trialTwice", {trialId}));
        ids.push_back(std::move(trialId));
    }
    return ids;
}

/// A node's ranked split candidates; each splits `nodeStates` into two non-empty sides.
std::vector<SplitCandidate> readCandidates(const JsonField& candidates, const std::vector<int>& nodeStates) {
    const size_t candidateCount = candidates.arraySize();
    std::vector<SplitCandidate> out;
    out.reserve(candidateCount);
    for (size_t i = 0; i < candidateCount; ++i) {
        const JsonField c = candidates.element(i);
        c.requireObject();
        SplitCandidate candidate;
        candidate.component = c.member("component").integerIn(0, kChannelCount - 1);
        const JsonField states = c.member("positive_states");
        candidate.positiveStates = readStates(states);
        requireSubset(states, candidate.positiveStates, nodeStates);
        if (candidate.positiveStates.size() == nodeStates.size())
            states.fail(formatMessage("model.splitSides", {statesText(nodeStates)}));
        candidate.eq1 = c.member("eq1").fraction();
        candidate.balanced = c.member("balanced").fraction();
        out.push_back(std::move(candidate));
    }
    return out;
}

/// Reads one node on its own; links between nodes are checked by checkTreeLinks.
TreeNode readNode(const JsonField& f, size_t index, const PhaseModel& phase, const Grid& grid) {
    f.requireObject();
    TreeNode node;
    const JsonField id = f.member("id");
    node.id = id.integer();
    if (node.id != static_cast<int>(index))
        id.fail(formatMessage("model.nodeId", {std::to_string(index), std::to_string(node.id)}));
    node.parent = f.member("parent").integer();
    node.states = readStates(f.member("states"));

    node.trialIds = readTrialIds(f.member("trial_ids"));

    if (node.isLeaf()) {
        for (const auto key : kInternalNodeKeys)
            if (f.has(key))
                f.member(key).fail(formatMessage("model.leafHas", {std::string(key)}));
        return node;
    }

    node.component = f.member("component").integerIn(0, kChannelCount - 1);
    const JsonField label = f.member("component_label");
    const std::string expectedLabel(channelInfo(node.component).label);
    if (label.text() != expectedLabel)
        label.fail(formatMessage("model.componentLabel", {expectedLabel, std::to_string(node.component), label.text()}));

    // positive_states (C) and negative_states partition the node's states, both non-empty.
    const JsonField positive = f.member("positive_states");
    const JsonField negative = f.member("negative_states");
    node.positiveStates = readStates(positive);
    node.negativeStates = readStates(negative);
    requireSubset(positive, node.positiveStates, node.states);
    requireSubset(negative, node.negativeStates, node.states);
    for (size_t i = 0; i < node.negativeStates.size(); ++i)
        if (std::binary_search(node.positiveStates.begin(), node.positiveStates.end(),
                               node.negativeStates[i]))
            negative.failAt(i, formatMessage("model.alsoPositive", {std::to_string(node.negativeStates[i])}));
    if (node.positiveStates.size() + node.negativeStates.size() != node.states.size())
        negative.fail(formatMessage("model.notCovered", {statesText(node.positiveStates),
                                                           statesText(node.negativeStates), statesText(node.states)}));

    node.positiveChild = f.member("positive_child").integer();
    node.negativeChild = f.member("negative_child").integer();

    const JsonField fpca = f.member("fpca");
    const FpcaFit* fit = nullptr;
    if (!fpca.isNull()) {
        node.fpca = readFpca(fpca, grid);
        fit = &*node.fpca;
    } else {
        const auto& global = phase.globalFpca[static_cast<size_t>(node.component)];
        if (!global)
            fpca.fail(formatMessage("model.noGlobalFpca", {std::to_string(node.component), expectedLabel}));
        fit = &*global;
    }
    node.classifier =
        readClassifier(f.member("classifier"), static_cast<size_t>(fit->componentCount()));
    node.looAccuracy = f.member("loo_accuracy").fraction();
    node.looBalancedAccuracy = f.member("loo_balanced_accuracy").fraction();
    node.selectionAccuracy = f.member("selection_accuracy").fraction();

    node.candidates = readCandidates(f.member("candidates"), node.states);
    node.locked = f.member("locked").boolean();
    return node;
}

/// Tree links (Algorithm 1, breadth-first ids): the root is node 0 with parent -1; each other
/// node names an earlier parent that has it as a child; each internal node's children are later
/// nodes whose states are exactly its positive and negative states and which name it as parent.
void checkTreeLinks(const std::vector<JsonField>& fields, const std::vector<TreeNode>& nodes) {
    const int count = static_cast<int>(nodes.size());
    for (int i = 0; i < count; ++i) {
        const TreeNode& node = nodes[static_cast<size_t>(i)];
        const JsonField& f = fields[static_cast<size_t>(i)];
        if (i == 0) {
            if (node.parent != -1)
                f.member("parent").fail(formatMessage("model.rootParent", {std::to_string(node.parent)}));
        } else {
            if (node.parent < 0 || node.parent >= i)
                f.member("parent").fail(
                    formatMessage("model.earlierParent", {std::to_string(i - 1), std::to_string(node.parent)}));
            const TreeNode& parent = nodes[static_cast<size_t>(node.parent)];
            if (parent.isLeaf() || (parent.positiveChild != i && parent.negativeChild != i))
                f.member("parent").fail(formatMessage("model.notAChild", {std::to_string(node.parent), std::to_string(i)}));
        }
        if (node.isLeaf()) continue;
        const auto checkChild = [&](std::string_view key, int child,
                                    const std::vector<int>& states, std::string_view side) {
            const JsonField c = f.member(key);
            if (child <= i || child >= count)
                c.fail(formatMessage("model.laterChild",
                                     {std::to_string(i + 1), std::to_string(count - 1), std::to_string(child)}));
            const TreeNode& target = nodes[static_cast<size_t>(child)];
            if (target.states != states)
                c.fail(formatMessage("model.childStates",
                                     {std::to_string(child), statesText(target.states), std::string(side), statesText(states)}));
            if (target.parent != i)
                c.fail(formatMessage("model.childParent",
                                     {std::to_string(child), std::to_string(target.parent), std::to_string(i)}));
        };
        checkChild("positive_child", node.positiveChild, node.positiveStates, "positive_states");
        checkChild("negative_child", node.negativeChild, node.negativeStates, "negative_states");
    }
}

// The search's optional phase keys (see addSearchJson).
void readSearch(const JsonField& f, PhaseModel& pm) {
    if (f.has("search")) {
        const JsonField s = f.member("search");
        PhaseSearch search;
        search.scope = readChoice(s.member("scope"), "search.scope", searchScopeFromKey);
        const auto setting = [](const JsonField& c) {
            return ClassifierSetting{c.member("components").integerAtLeast(1), c.member("C").numberAbove(0.0),
                                     c.member("gamma").numberAbove(0.0)};
        };
        if (const JsonField tree = s.member("tree_setting"); !tree.isNull()) search.treeSetting = setting(tree);
        // Models written before the guard existed have neither key: the best point, unguarded.
        if (s.has("guard")) search.guard = readChoice(s.member("guard"), "search.guard", searchGuardFromKey);
        // Models written before the walk was a setting walk by the decision value's sign.
        if (s.has("walk")) search.walk = readChoice(s.member("walk"), "search.walk", nodeWalkFromKey);
        if (s.has("best_setting"))
            if (const JsonField best = s.member("best_setting"); !best.isNull()) search.bestSetting = setting(best);
        const JsonField heldOut = s.member("held_out");
        const JsonField folds = heldOut.member("fold_success");
        const size_t n = folds.arraySize();
        for (size_t i = 0; i < n; ++i) search.foldSuccess.push_back(folds.element(i).fraction());
        search.success = heldOut.member("success").fraction();
        search.spread = heldOut.member("spread").numberAtLeast(0.0);
        pm.search = std::move(search);
    }
    if (f.has("training_warnings")) {
        const JsonField w = f.member("training_warnings");
        const size_t n = w.arraySize();
        for (size_t i = 0; i < n; ++i) pm.trainingWarnings.push_back(w.element(i).text());
    }
}

Reliability readReliability(const JsonField& f) {
    f.requireObject();
    Reliability r;
    r.trials = f.member("trials").integerAtLeast(0);
    r.brier = f.member("brier").numberAtLeast(0.0);
    r.logLoss = f.member("log_loss").numberAtLeast(0.0);
    const JsonField bins = f.member("bins");
    for (size_t i = 0; i < bins.arraySize(); ++i) {
        const JsonField b = bins.element(i);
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

TreeCalibrationRecord readCalibration(const JsonField& f) {
    f.requireObject();
    TreeCalibrationRecord c;
    c.parameters.temperature = f.member("temperature").numberAbove(0.0);
    const JsonField floor = f.member("floor");
    c.parameters.floor = floor.fraction();
    if (c.parameters.floor >= 1.0) floor.fail(formatMessage("model.floorBelowOne"));
    c.folds = f.member("folds").integerAtLeast(2);
    c.before = readReliability(f.member("before"));
    c.after = readReliability(f.member("after"));
    return c;
}

HeldOutCounts readCounts(const JsonField& f) {
    f.requireObject();
    HeldOutCounts c;
    c.trials = f.member("trials").integerAtLeast(0);
    const auto count = [&](std::string_view key) {
        const JsonField k = f.member(key);
        const int v = k.integerAtLeast(0);
        if (v > c.trials) k.fail(formatMessage("model.atMostTrials", {std::to_string(c.trials), std::to_string(v)}));
        return v;
    };
    c.assemblyCorrect = count("assembly_correct");
    c.finalCorrect = count("final_correct");
    c.probed = count("probed");
    c.improved = count("improved");
    c.deteriorated = count("deteriorated");
    return c;
}

IdentificationChoice readIdentification(const JsonField& f) {
    f.requireObject();
    IdentificationChoice c;
    IdentifySettings& s = c.settings;
    s.useModelChoice = false;
    const JsonField policy = f.member("policy");
    const auto p = probePolicyFromKey(policy.text());
    if (!p)
        policy.fail(formatMessage("model.unknownPolicy", {policy.text()}));
    s.policy = *p;
    s.scoreThreshold = f.member("score_threshold").numberAtLeast(0.0);
    s.accuracyThreshold = f.member("accuracy_threshold").fraction();
    const JsonField probability = f.member("probability_threshold");
    if (!probability.isNull()) s.probabilityThreshold = probability.numberAtLeast(0.0);
    c.folds = f.member("folds").integerAtLeast(0);
    c.candidates = f.member("candidates").integerAtLeast(0);
    c.chosen = readCounts(f.member("chosen"));
    c.paper = readCounts(f.member("paper"));
    const JsonField rates = f.member("fold_final_rates");
    const Eigen::VectorXd r = rates.numbers();
    for (Eigen::Index i = 0; i < r.size(); ++i) {
        if (!(r[i] >= 0.0 && r[i] <= 1.0))
            rates.failAt(static_cast<size_t>(i), formatMessage("json.fraction", {jsonNumberText(r[i])}));
        c.foldFinalRates.push_back(r[i]);
    }
    c.note = f.member("note").text();
    return c;
}

PhaseModel readPhase(const JsonField& f, int schema, TrainingSettings& settings) {
    f.requireObject();
    PhaseModel pm;
    const JsonField key = f.member("phase");
    const std::string keyText = key.text();
    const auto phase = phaseFromKey(keyText);
    if (!phase) key.fail(formatMessage("model.unknownPhase", {keyText}));
    pm.phase = *phase;
    pm.tSpanSeconds = readPhaseTSpan(f, pm.phase, schema, settings);
    // The phase's grid follows the settings' descriptions of t_span and the rate.
    TrainingSettings phaseSettings;
    const JsonField rate = f.member("rate_hz");
    readSetting(f, "rate_hz", phaseSettings);
    pm.rateHz = phaseSettings.rateHz;
    constexpr double kMaxGridPoints = 1e7;
    if (pm.tSpanSeconds * pm.rateHz > kMaxGridPoints)
        rate.fail(formatMessage("model.gridTooLarge", {jsonNumberText(pm.tSpanSeconds * pm.rateHz)}));
    const Grid grid{static_cast<size_t>(std::llround(pm.tSpanSeconds * pm.rateHz)) + 1,
                    1.0 / pm.rateHz};

    const JsonField global = f.member("global_fpca");
    if (!global.isNull()) {
        global.requireSize(static_cast<size_t>(kChannelCount), "json.entries", formatMessage("model.globalFpcaEntries"));
        for (size_t j = 0; j < static_cast<size_t>(kChannelCount); ++j) {
            const JsonField entry = global.element(j);
            if (!entry.isNull()) pm.globalFpca[j] = readFpca(entry, grid);
        }
    }

    const JsonField nodes = f.member("tree").member("nodes");
    const size_t count = nodes.arraySize();
    if (count == 0) nodes.fail(formatMessage("model.noNode"));
    std::vector<JsonField> fields;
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
        const JsonField identification = f.member("identification");
        if (pm.phase != Phase::Assembly) identification.fail(formatMessage("model.identificationPhase"));
        pm.identification = readIdentification(identification);
    }
    return pm;
}

// "search": false or {"scope", "components", "candidates"[, "guard", "fold_repeats", "walk"]}; a model file
// without the key was trained with fixed settings (before the search, or with --no-search).
void readSearchSettings(const JsonField& f, TrainingSettings& s) {
    s.search = false;
    if (!f.has("search")) return;
    const JsonField search = f.member("search");
    if (search.value().is_boolean()) {
        if (search.boolean()) search.fail(formatMessage("model.searchFalse"));
        return;
    }
    s.search = true;
    s.searchScope = readChoice(search.member("scope"), "search.scope", searchScopeFromKey);
    const JsonField components = search.member("components");
    const size_t n = components.arraySize();
    if (n == 0) components.fail(formatMessage("json.atLeastOneValue"));
    s.searchComponents.clear();
    for (size_t i = 0; i < n; ++i) s.searchComponents.push_back(components.element(i).integerAtLeast(1));
    readSetting(f, "search.candidates", s);
    // Models written before the guard existed chose the best point on one fold split.
    if (search.has("guard")) s.searchGuard = readChoice(search.member("guard"), "search.guard", searchGuardFromKey);
    else s.searchGuard = SearchGuard::None;
    if (search.has("fold_repeats")) readSetting(f, "search.fold_repeats", s);
    else s.searchFoldRepeats = 1;
    if (search.has("walk")) s.walk = readChoice(search.member("walk"), "search.walk", nodeWalkFromKey);
    else s.walk = NodeWalk::Sign;
}

TrainingSettings readSettings(const JsonField& f) {
    f.requireObject();
    TrainingSettings s;
    readSetting(f, "t_span_s", s);
    if (!f.member("probe_t_span_s").isNull()) readSetting(f, "probe_t_span_s", s);
    readSetting(f, "rate_hz", s);

    const JsonField fpca = f.member("fpca");
    s.fpca.method = readChoice(fpca.member("method"), "fpca.method", fpcaMethodFromKey);
    for (const char* key : {"fpca.components", "fpca.basis_size", "fpca.roughness_penalty"}) readSetting(f, key, s);

    s.scope = readChoice(f.member("scope"), "scope", fpcaScopeFromKey);
    s.selection = readChoice(f.member("selection"), "selection", selectionFromKey);
    readSetting(f, "folds", s);
    s.seed = f.member("seed").unsignedInteger();

    const JsonField svm = f.member("svm");
    readSetting(f, "svm.C", s);
    readSetting(f, "svm.gamma", s);
    s.svm.gridSearch = svm.member("grid_search").boolean();
    const auto readGrid = [](const JsonField& g) {
        const Eigen::VectorXd v = g.numbers();
        if (v.size() == 0) g.fail(formatMessage("json.atLeastOneValue"));
        for (Eigen::Index i = 0; i < v.size(); ++i)
            if (!(v[i] > 0.0))
                g.failAt(static_cast<size_t>(i), formatMessage("json.above", {"0", jsonNumberText(v[i])}));
        return std::vector<double>(v.data(), v.data() + v.size());
    };
    s.svm.gridC = readGrid(svm.member("grid_C"));
    s.svm.gridGamma = readGrid(svm.member("grid_gamma"));
    readSetting(f, "svm.grid_folds", s);
    readSetting(f, "kept_candidates", s);
    readSearchSettings(f, s);
    return s;
}

ModelMetadata readMetadata(const JsonField& f) {
    f.requireObject();
    ModelMetadata m;
    m.datasetName = f.member("dataset_name").text();
    const JsonField digest = f.member("dataset_digest");
    m.datasetDigest = digest.text();
    const bool hex = std::all_of(m.datasetDigest.begin(), m.datasetDigest.end(), [](char c) {
        return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
    });
    if (!m.datasetDigest.empty() && (m.datasetDigest.size() != 64 || !hex))
        digest.fail(formatMessage("model.digest", {m.datasetDigest}));
    m.trialCount = f.member("trial_count").integerAtLeast(0);
    m.createdUtc = f.member("created_utc").text();
    m.snapidVersion = f.member("snapid_version").text();
    m.trainingSeconds = f.member("training_s").numberAtLeast(0.0);
    m.note = f.member("note").text();
    return m;
}

std::string readFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw DataError(formatMessage("json.cannotOpen", {file.string(), formatMessage("file.modelFile")}));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw DataError(formatMessage("json.cannotRead", {file.string(), formatMessage("file.modelFile")}));
    return text;
}

} // namespace

TrainingSettings trainingSettingsFromJson(const json& settings, const std::string& where, const std::string& path) {
    return readSettings(JsonField(settings, where, path));
}

Model modelFromJson(const json& document, const std::string& where) {
    const JsonField root(document, where);
    root.requireObject();
    const JsonField format = root.member("format");
    if (format.text() != kModelFormatName)
        format.fail(formatMessage("json.format", {std::string(kModelFormatName), "\"" + format.text() + "\""}));
    const JsonField version = root.member("schema_version");
    const int schema = version.integer();
    if (schema > kModelSchemaVersion)
        version.fail(formatMessage("model.schemaNewer", {std::to_string(schema), std::to_string(kModelSchemaVersion)}));
    if (schema < 1)
        version.fail(formatMessage("json.expectedIntegerIn",
                                   {"1.." + std::to_string(kModelSchemaVersion), std::to_string(schema)}));

    Model model;
    model.schemaVersion = schema;
    model.settings = readSettings(root.member("settings"));
    model.metadata = readMetadata(root.member("metadata"));

    const JsonField phases = root.member("phases");
    const size_t count = phases.arraySize();
    if (count == 0) phases.fail(formatMessage("model.noPhase"));
    model.phases.reserve(count);
    for (size_t i = 0; i < count; ++i) {
        const JsonField f = phases.element(i);
        PhaseModel pm = readPhase(f, schema, model.settings);
        if (i == 0 && pm.phase != Phase::Assembly)
            f.member("phase").fail(formatMessage("model.firstPhase", {std::string(phaseKey(pm.phase))}));
        if (model.phase(pm.phase))
            f.member("phase").fail(formatMessage("model.phaseTwice", {std::string(phaseKey(pm.phase))}));
        model.phases.push_back(std::move(pm));
    }
    return model;
}

Model loadModel(const std::filesystem::path& file) {
    const std::string text = readFile(file);
    return modelFromJson(parseJsonText(text, file.string()), file.string());
}

} // namespace snapid
