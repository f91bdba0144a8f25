// SPDX-License-Identifier: Apache-2.0
// The model file: exact round trips, one refusal per validation rule, schema and syntax errors.
#include "method/Channel.h"
#include "method/Error.h"
#include "method/ModelFormat.h"
#include "method/TrainingSettingSpecs.h"

#include <QTemporaryDir>
#include <QTest>

#include <bit>
#include <cmath>
#include <cstdint>
#include <deque>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>

using namespace snapid;
using nlohmann::json;

using Mutation = std::function<void(json&)>;
Q_DECLARE_METATYPE(Mutation)

namespace {

// ---- a realistic model, built by hand ----------------------------------------------------------

/// fPCA on the grid of one phase: smooth harmonics, decreasing eigenvalues, quadrature projection.
FpcaFit makeFit(int n, int p, double dtSeconds, double levelN, std::mt19937_64& rng) {
    std::normal_distribution<double> noise(0.0, 0.05);
    const double tEnd = dtSeconds * (n - 1);
    FpcaFit fit;
    fit.dtSeconds = dtSeconds;
    fit.mean.resize(n);
    fit.eigenfunctions.resize(n, p);
    fit.projection.resize(p, n);
    for (int i = 0; i < n; ++i) {
        const double t = i * dtSeconds;
        fit.mean[i] = levelN * (t / tEnd) * (t / tEnd) + noise(rng);
        for (int k = 0; k < p; ++k)
            fit.eigenfunctions(i, k) = std::sqrt(2.0 / tEnd) * std::sin((k + 1) * std::numbers::pi * t / tEnd);
    }
    fit.eigenvalues.resize(p);
    fit.explainedRatio.resize(p);
    double total = 0.0;
    for (int k = 0; k < p; ++k) total += fit.eigenvalues[k] = 4.0 / ((k + 1) * (k + 1)) + noise(rng) * 0.1;
    for (int k = 0; k < p; ++k) fit.explainedRatio[k] = fit.eigenvalues[k] / (total * 1.07);
    fit.projection = fit.eigenfunctions.transpose() * dtSeconds;
    return fit;
}

ProbabilisticSvm makeClassifier(int d, int m, int trainingRows, std::mt19937_64& rng) {
    std::normal_distribution<double> normal(0.0, 1.0);
    ProbabilisticSvm c;
    c.standardiser.mean.resize(d);
    c.standardiser.scale.resize(d);
    for (int k = 0; k < d; ++k) {
        c.standardiser.mean[k] = 3.0 * normal(rng);
        c.standardiser.scale[k] = 0.5 + std::abs(normal(rng));
    }
    c.svm.gamma = 0.5;
    c.svm.C = 10.0;
    c.svm.rho = 0.1 * normal(rng);
    c.svm.supportVectors.resize(m, d);
    c.svm.coefficients.resize(m);
    for (int i = 0; i < m; ++i) {
        for (int k = 0; k < d; ++k) c.svm.supportVectors(i, k) = normal(rng);
        c.svm.coefficients[i] = (i % 2 ? -1.0 : 1.0) * std::min(10.0, std::abs(3.0 * normal(rng)));
        c.svm.supportIndices.push_back((i * 7) % trainingRows);
    }
    c.sigmoid.A = -2.0 - std::abs(normal(rng));
    c.sigmoid.B = 0.05 * normal(rng);
    return c;
}

/// Five trials per state: "s<state>_<k>".
std::vector<std::string> trialsOf(const std::vector<int>& states) {
    std::vector<std::string> ids;
    for (int s : states)
        for (int k = 0; k < 5; ++k)
            ids.push_back(std::string("s").append(std::to_string(s)).append("_").append(std::to_string(k)));
    return ids;
}

/// A tree in Algorithm 1's breadth-first numbering: each node splits its states into the first
/// half (positive) and the rest. Scope node: every internal node has its own fPCA.
Tree makeTree(const std::vector<int>& rootStates, bool ownFpca, int n, int p, double dt,
              std::mt19937_64& rng) {
    Tree tree;
    tree.nodes.push_back({});
    tree.nodes[0].states = rootStates;
    std::deque<int> queue{0};
    while (!queue.empty()) {
        const int id = queue.front();
        queue.pop_front();
        TreeNode& node = tree.nodes[static_cast<size_t>(id)];
        node.id = id;
        node.trialIds = trialsOf(node.states);
        if (node.isLeaf()) continue;
        node.component = (2 + id) % kChannelCount;
        const auto half = node.states.begin() + static_cast<std::ptrdiff_t>(node.states.size() / 2);
        node.positiveStates.assign(node.states.begin(), half);
        node.negativeStates.assign(half, node.states.end());
        if (ownFpca) node.fpca = makeFit(n, p, dt, -5.0 * (id + 1), rng);
        const int rows = node.sampleCount();
        node.classifier = makeClassifier(p, std::min(rows, 3 + id), rows, rng);
        node.looAccuracy = 0.93 - 0.01 * id;
        node.looBalancedAccuracy = 0.95 - 0.02 * id;
        node.selectionAccuracy = 1.0 / 3.0 + 0.5;
        node.candidates.push_back({node.component, node.positiveStates, node.selectionAccuracy, 0.96});
        node.candidates.push_back({(node.component + 1) % kChannelCount, {node.states.back()}, 0.71, 0.5});
        node.locked = id == 0;
        node.positiveChild = static_cast<int>(tree.nodes.size());
        node.negativeChild = node.positiveChild + 1;
        TreeNode positive, negative;
        positive.parent = negative.parent = id;
        positive.states = node.positiveStates;
        negative.states = node.negativeStates;
        queue.push_back(node.positiveChild);
        queue.push_back(node.negativeChild);
        tree.nodes.push_back(std::move(positive)); // invalidates `node`
        tree.nodes.push_back(std::move(negative));
    }
    return tree;
}

PhaseModel makePhase(Phase phase, double tSpan, const std::vector<int>& states, bool globalScope,
                     std::mt19937_64& rng) {
    PhaseModel pm;
    pm.phase = phase;
    pm.tSpanSeconds = tSpan;
    pm.rateHz = 100.0;
    const int n = static_cast<int>(std::lround(tSpan * pm.rateHz)) + 1;
    const double dt = 1.0 / pm.rateHz;
    if (globalScope)
        for (int j = 0; j < kChannelCount; ++j)
            pm.globalFpca[static_cast<size_t>(j)] = makeFit(n, 2, dt, j < 3 ? -8.0 : 0.3, rng);
    pm.tree = makeTree(states, !globalScope, n, 2, dt, rng);
    return pm;
}

Model makeSettingsAndMetadata() {
    Model model;
    model.settings.tSpanSeconds = 1.9;
    model.settings.probeTSpanSeconds = 1.1;
    model.settings.fpca.method = FpcaMethod::Discrete;
    model.settings.fpca.basisSize = 25;
    model.settings.fpca.roughnessPenalty = 3e-7;
    model.settings.scope = FpcaScope::Global;
    model.settings.selection = Selection::LeaveOneOut;
    model.settings.folds = 10;
    model.settings.seed = std::numeric_limits<std::uint64_t>::max();
    model.settings.svm.gridSearch = true;
    model.settings.svm.gridC = {0.1, 1.0, 10.0};
    model.settings.keptCandidates = 12;
    model.metadata.datasetName = "bench-2024-05 (UR3 + FT300)";
    model.metadata.datasetDigest = std::string(64, 'a').replace(10, 4, "0f9e");
    model.metadata.trialCount = 131;
    model.metadata.createdUtc = "2024-05-01T12:34:56Z";
    model.metadata.snapidVersion = SNAPID_VERSION;
    model.metadata.trainingSeconds = 12.625;
    model.metadata.note = "d\u03b8z grid, t_span 1.9 s";
    return model;
}

/// Assembly (node scope, 9 nodes), probe_px (global scope, 7 nodes, node 2 with its own p = 3
/// fPCA and a constant classifier) and probe_nx (global scope, 3 nodes).
Model makeModel() {
    std::mt19937_64 rng(20240501);
    Model model = makeSettingsAndMetadata();
    model.phases.push_back(makePhase(Phase::Assembly, 1.9, {1, 2, 3, 4, 5}, false, rng));
    model.phases.push_back(makePhase(Phase::ProbePx, 1.1, {2, 3, 6, 7}, true, rng));
    model.phases.push_back(makePhase(Phase::ProbeNx, 1.1, {4, 5}, true, rng));

    TreeNode& override = model.phases[1].tree.nodes[2];
    override.fpca = makeFit(111, 3, 0.01, 1.5, rng);
    override.classifier = makeClassifier(3, 0, override.sampleCount(), rng);
    override.classifier.svm.supportVectors.resize(0, 3);
    override.classifier.svm.rho = 1.0; // constant decision value -1

    // Values whose shortest text form is tricky: they must come back bit for bit.
    FpcaFit& fit = *model.phases[0].tree.nodes[0].fpca;
    fit.mean[0] = 0.1 + 0.2;
    fit.mean[1] = 1.0 / 3.0;
    fit.mean[2] = std::numeric_limits<double>::denorm_min();
    fit.mean[3] = -std::numeric_limits<double>::max();
    fit.mean[4] = -0.0;
    fit.mean[5] = 123456789.0;
    fit.mean[6] = 1e-300;
    return model;
}

/// 17 nodes per tree (all nine states), node-scope fPCA everywhere: the online-path budget case.
Model makeLargeModel() {
    std::mt19937_64 rng(7);
    Model model = makeSettingsAndMetadata();
    const std::vector<int> all{1, 2, 3, 4, 5, 6, 7, 8, 9};
    model.phases.push_back(makePhase(Phase::Assembly, 1.9, all, false, rng)); // settings.t_span_s
    model.phases.push_back(makePhase(Phase::ProbePx, 1.1, all, false, rng));
    model.phases.push_back(makePhase(Phase::ProbeNx, 1.1, all, false, rng));
    return model;
}

// ---- exact comparison --------------------------------------------------------------------------

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

bool same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
    for (Eigen::Index i = 0; i < a.size(); ++i)
        if (!same(a.data()[i], b.data()[i])) return false;
    return true;
}

bool same(const FpcaFit& a, const FpcaFit& b) {
    return same(a.dtSeconds, b.dtSeconds) && same(a.mean, b.mean) &&
           same(a.eigenfunctions, b.eigenfunctions) && same(a.eigenvalues, b.eigenvalues) &&
           same(a.explainedRatio, b.explainedRatio) && same(a.projection, b.projection);
}

bool same(const std::optional<FpcaFit>& a, const std::optional<FpcaFit>& b) {
    return a.has_value() == b.has_value() && (!a || same(*a, *b));
}

/// The first difference between two models, or "" when they are identical field for field.
std::string difference(const Model& a, const Model& b) {
    const auto& s = a.settings;
    const auto& t = b.settings;
    if (a.schemaVersion != b.schemaVersion) return "schemaVersion";
    if (!same(s.tSpanSeconds, t.tSpanSeconds) || s.probeTSpanSeconds != t.probeTSpanSeconds ||
        !same(s.rateHz, t.rateHz))
        return "settings: t_span or rate";
    if (s.fpca.method != t.fpca.method || s.fpca.components != t.fpca.components ||
        s.fpca.basisSize != t.fpca.basisSize || !same(s.fpca.roughnessPenalty, t.fpca.roughnessPenalty))
        return "settings.fpca";
    if (s.scope != t.scope || s.selection != t.selection || s.folds != t.folds || s.seed != t.seed ||
        s.keptCandidates != t.keptCandidates)
        return "settings: scope, selection, folds, seed or kept";
    if (!same(s.svm.C, t.svm.C) || !same(s.svm.gamma, t.svm.gamma) ||
        s.svm.gridSearch != t.svm.gridSearch || s.svm.gridC != t.svm.gridC ||
        s.svm.gridGamma != t.svm.gridGamma || s.svm.gridFolds != t.svm.gridFolds)
        return "settings.svm";
    const auto& m = a.metadata;
    const auto& n = b.metadata;
    if (m.datasetName != n.datasetName || m.datasetDigest != n.datasetDigest ||
        m.trialCount != n.trialCount || m.createdUtc != n.createdUtc ||
        m.snapidVersion != n.snapidVersion || !same(m.trainingSeconds, n.trainingSeconds) ||
        m.note != n.note)
        return "metadata";
    if (a.phases.size() != b.phases.size()) return "phase count";
    for (size_t i = 0; i < a.phases.size(); ++i) {
        const auto& p = a.phases[i];
        const auto& q = b.phases[i];
        const std::string at = "phases[" + std::to_string(i) + "]";
        if (p.phase != q.phase || !same(p.tSpanSeconds, q.tSpanSeconds) || !same(p.rateHz, q.rateHz))
            return at;
        for (size_t j = 0; j < 6; ++j)
            if (!same(p.globalFpca[j], q.globalFpca[j])) return at + ".global_fpca";
        if (p.tree.nodes.size() != q.tree.nodes.size()) return at + ": node count";
        for (size_t k = 0; k < p.tree.nodes.size(); ++k) {
            const TreeNode& x = p.tree.nodes[k];
            const TreeNode& y = q.tree.nodes[k];
            const std::string node = at + ".nodes[" + std::to_string(k) + "]";
            if (x.id != y.id || x.parent != y.parent || x.states != y.states || x.trialIds != y.trialIds)
                return node + ": id, parent, states or trials";
            if (x.component != y.component || x.positiveStates != y.positiveStates ||
                x.negativeStates != y.negativeStates || x.positiveChild != y.positiveChild ||
                x.negativeChild != y.negativeChild || x.locked != y.locked)
                return node + ": split";
            if (!same(x.fpca, y.fpca)) return node + ".fpca";
            const auto& c = x.classifier;
            const auto& d = y.classifier;
            if (!same(c.standardiser.mean, d.standardiser.mean) ||
                !same(c.standardiser.scale, d.standardiser.scale) || !same(c.svm.gamma, d.svm.gamma) ||
                !same(c.svm.C, d.svm.C) || !same(c.svm.rho, d.svm.rho) ||
                !same(c.svm.supportVectors, d.svm.supportVectors) ||
                !same(c.svm.coefficients, d.svm.coefficients) ||
                c.svm.supportIndices != d.svm.supportIndices || !same(c.sigmoid.A, d.sigmoid.A) ||
                !same(c.sigmoid.B, d.sigmoid.B))
                return node + ".classifier";
            if (!same(x.looAccuracy, y.looAccuracy) || !same(x.looBalancedAccuracy, y.looBalancedAccuracy) ||
                !same(x.selectionAccuracy, y.selectionAccuracy))
                return node + ": accuracies";
            if (x.candidates.size() != y.candidates.size()) return node + ".candidates";
            for (size_t c2 = 0; c2 < x.candidates.size(); ++c2) {
                const auto& u = x.candidates[c2];
                const auto& v = y.candidates[c2];
                if (u.component != v.component || u.positiveStates != v.positiveStates ||
                    !same(u.eq1, v.eq1) || !same(u.balanced, v.balanced))
                    return node + ".candidates[" + std::to_string(c2) + "]";
            }
        }
    }
    return {};
}

std::string readText(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeText(const std::string& file, const std::string& text) {
    std::ofstream(file, std::ios::binary) << text;
}

/// The message of the DataError that `f` throws, or "" when it throws nothing (any other
/// exception type fails the test by escaping).
std::string dataErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const DataError& e) {
        return e.what();
    }
    return {};
}

/// `d` (a schema 2 document) as schema 1 wrote it: each phase holds its t_span beside the settings.
json& toSchema1(json& d) {
    d["schema_version"] = 1;
    for (json& phase : d["phases"])
        phase["t_span_s"] = phase["phase"] == "assembly" ? d["settings"]["t_span_s"] : d["settings"]["probe_t_span_s"];
    return d;
}

json& node(json& d, int phase, int id) { return d["phases"][phase]["tree"]["nodes"][id]; }
json& fpcaOf(json& d, int id) { return node(d, 0, id)["fpca"]; }
json& classifierOf(json& d, int id) { return node(d, 0, id)["classifier"]; }

} // namespace

class TestModelFormat : public QObject {
    Q_OBJECT
private slots:
    void roundTripIsExact() {
        const Model model = makeModel();
        QTemporaryDir dir;
        const std::string first = dir.filePath("first.json").toStdString();
        const std::string second = dir.filePath("second.json").toStdString();
        saveModel(model, first);
        const Model loaded = loadModel(first);
        const std::string diff = difference(model, loaded);
        QVERIFY2(diff.empty(), diff.c_str());
        saveModel(loaded, second);
        QCOMPARE(readText(second), readText(first));
        QVERIFY(modelToJson(loaded) == modelToJson(model));
    }

    // One writer and one reader of the "settings" keys, for model files and project settings.
    void trainingSettingsRoundTripAndNameTheirPath() {
        TrainingSettings s;
        s.tSpanSeconds = 1.85;
        s.probeTSpanSeconds = 1.05;
        s.fpca.method = FpcaMethod::Discrete;
        s.fpca.components = 3;
        s.scope = FpcaScope::Global;
        s.selection = Selection::LeaveOneOut;
        s.folds = 7;
        s.seed = std::numeric_limits<std::uint64_t>::max();
        s.svm.C = 4.0;
        s.svm.gridGamma = {0.1, 0.2};
        const json j = trainingSettingsJson(s);
        Model model;
        model.settings = s;
        QVERIFY(j == modelToJson(model).at("settings"));
        const TrainingSettings back = trainingSettingsFromJson(j, "project.json", "training");
        QVERIFY(trainingSettingsJson(back) == j);
        QCOMPARE(back.seed, s.seed);
        json bad = j;
        bad["folds"] = 1;
        try {
            trainingSettingsFromJson(bad, "project.json", "training");
            QFAIL("expected a DataError");
        } catch (const DataError& e) {
            QCOMPARE(QString::fromUtf8(e.what()), QStringLiteral("project.json: training.folds: expected an integer >= 2, got 1"));
        }
    }

    // Each numeric setting's description is the reader's rule: the default lies in its range, the
    // first value outside it is refused with the description's wording at the setting's path.
    void everySettingDescriptionIsTheReadersRule() {
        const TrainingSettings defaults;
        for (const TrainingSettingSpec& spec : trainingSettingSpecs()) {
            const SettingInfo& info = spec.info;
            if (const auto fallback = spec.fallback())
                QVERIFY2(settingProblem(info, *fallback).empty(), info.key);
            QVERIFY2(std::isfinite(info.range.min), info.key); // every setting here has a lower bound
            const double outside = info.range.minOpen ? info.range.min : info.range.min - 1.0;
            json j = trainingSettingsJson(defaults);
            const std::string key = info.key;
            const size_t dot = key.find('.');
            json& target = dot == std::string::npos ? j[key] : j[key.substr(0, dot)][key.substr(dot + 1)];
            if (info.integer) target = static_cast<int>(outside);
            else target = outside;
            const std::string expected = "m.json: settings." + key + ": expected " +
                                         rangeRequirement(info.range, info.integer) + ", got " +
                                         shortNumberText(outside);
            try {
                trainingSettingsFromJson(j, "m.json");
                QFAIL(("accepted " + key).c_str());
            } catch (const DataError& e) {
                QCOMPARE(QString::fromUtf8(e.what()), QString::fromStdString(expected));
            }
            QVERIFY2(!settingProblem(info, outside).empty(), info.key);
        }
        const std::string help = settingHelp(trainingSettingSpec("t_span_s").info, 2.0);
        QVERIFY2(help.ends_with("after contact (> 0 s, default 2 s)"), help.c_str());
    }

    void loadedModelKeepsTheDetailsReadersUse() {
        QTemporaryDir dir;
        const std::string file = dir.filePath("m.json").toStdString();
        saveModel(makeModel(), file);
        const Model m = loadModel(file);
        QVERIFY(m.hasProbing());
        QCOMPARE(m.settings.seed, std::numeric_limits<std::uint64_t>::max());
        QCOMPARE(m.phases[0].tree.nodes[0].fpca->mean[2], std::numeric_limits<double>::denorm_min());
        QVERIFY(std::signbit(m.phases[0].tree.nodes[0].fpca->mean[4]));
        // Global scope: the node reads the phase's fit of its component; the override its own.
        const PhaseModel& px = *m.phase(Phase::ProbePx);
        QCOMPARE(&px.fpcaOf(px.tree.nodes[0]), &*px.globalFpca[2]);
        QCOMPARE(px.fpcaOf(px.tree.nodes[2]).componentCount(), 3);
        QCOMPARE(px.tree.nodes[2].classifier.svm.supportVectors.rows(), Eigen::Index(0));
        QCOMPARE(px.tree.nodes[2].classifier.svm.supportVectors.cols(), Eigen::Index(3));
        // The file carries the component label for readers and is laid out one key per line.
        const std::string text = readText(file);
        QVERIFY(text.starts_with("{\n \"format\": \"snapid-model\",\n"));
        QVERIFY(text.find("\"component_label\": \"Fz\"") != std::string::npos);
    }

    void brokenDocumentsAreRefused_data() {
        QTest::addColumn<Mutation>("mutate");
        QTest::addColumn<QString>("path");
        QTest::addColumn<QString>("what");
        const auto row = [](const char* name, Mutation m, const char* path, const char* what) {
            QTest::newRow(name) << m << QString(path) << QString::fromUtf8(what);
        };
        const double inf = std::numeric_limits<double>::infinity();
        const double nan = std::numeric_limits<double>::quiet_NaN();

        // Document, format and schema.
        row("not an object", [](json& d) { d = json::array(); }, "document", "expected an object");
        row("format missing", [](json& d) { d.erase("format"); }, "format", "missing");
        row("format wrong", [](json& d) { d["format"] = "snapid-dataset"; }, "format", "expected \"snapid-model\"");
        row("schema not integer", [](json& d) { d["schema_version"] = "1"; }, "schema_version", "expected an integer");
        row("schema too old", [](json& d) { d["schema_version"] = 0; }, "schema_version", "expected an integer in 1..2, got 0");

        // Settings.
        row("settings missing", [](json& d) { d.erase("settings"); }, "settings", "missing");
        row("t_span 0", [](json& d) { d["settings"]["t_span_s"] = 0.0; }, "settings.t_span_s", "expected a number > 0");
        row("t_span text", [](json& d) { d["settings"]["t_span_s"] = "2"; }, "settings.t_span_s", "expected a number, got \"2\"");
        row("probe t_span negative", [](json& d) { d["settings"]["probe_t_span_s"] = -1.1; }, "settings.probe_t_span_s", "> 0");
        row("rate 0", [](json& d) { d["settings"]["rate_hz"] = 0; }, "settings.rate_hz", "> 0");
        row("fpca method", [](json& d) { d["settings"]["fpca"]["method"] = "spline"; }, "settings.fpca.method", "expected one of bspline, discrete, got \"spline\"");
        row("p 0", [](json& d) { d["settings"]["fpca"]["components"] = 0; }, "settings.fpca.components", ">= 1");
        row("basis 3", [](json& d) { d["settings"]["fpca"]["basis_size"] = 3; }, "settings.fpca.basis_size", ">= 4");
        row("penalty negative", [](json& d) { d["settings"]["fpca"]["roughness_penalty"] = -1e-6; }, "settings.fpca.roughness_penalty", ">= 0");
        row("scope", [](json& d) { d["settings"]["scope"] = "tree"; }, "settings.scope", "expected one of node, global, got \"tree\"");
        row("selection", [](json& d) { d["settings"]["selection"] = "bootstrap"; }, "settings.selection", "expected one of kfold, loo, got \"bootstrap\"");
        row("folds 1", [](json& d) { d["settings"]["folds"] = 1; }, "settings.folds", ">= 2, got 1");
        row("folds fractional", [](json& d) { d["settings"]["folds"] = 2.5; }, "settings.folds", "expected an integer, got 2.5");
        row("seed negative", [](json& d) { d["settings"]["seed"] = -1; }, "settings.seed", "expected an integer in 0..");
        row("C 0", [](json& d) { d["settings"]["svm"]["C"] = 0.0; }, "settings.svm.C", "> 0");
        row("gamma negative", [](json& d) { d["settings"]["svm"]["gamma"] = -0.5; }, "settings.svm.gamma", "> 0");
        row("grid_search text", [](json& d) { d["settings"]["svm"]["grid_search"] = "yes"; }, "settings.svm.grid_search", "expected true or false");
        row("grid_C empty", [](json& d) { d["settings"]["svm"]["grid_C"] = json::array(); }, "settings.svm.grid_C", "at least one value");
        row("grid_gamma 0", [](json& d) { d["settings"]["svm"]["grid_gamma"] = {0.5, 0.0}; }, "settings.svm.grid_gamma[1]", "> 0");
        row("grid_folds 1", [](json& d) { d["settings"]["svm"]["grid_folds"] = 1; }, "settings.svm.grid_folds", ">= 2");
        row("kept 0", [](json& d) { d["settings"]["kept_candidates"] = 0; }, "settings.kept_candidates", ">= 1");

        // Metadata.
        row("dataset name number", [](json& d) { d["metadata"]["dataset_name"] = 5; }, "metadata.dataset_name", "expected a string, got 5");
        row("digest short", [](json& d) { d["metadata"]["dataset_digest"] = "abc"; }, "metadata.dataset_digest", "SHA-256");
        row("trial count negative", [](json& d) { d["metadata"]["trial_count"] = -1; }, "metadata.trial_count", ">= 0");
        row("training time negative", [](json& d) { d["metadata"]["training_s"] = -0.5; }, "metadata.training_s", ">= 0");
        row("note missing", [](json& d) { d["metadata"].erase("note"); }, "metadata.note", "missing");

        // Phases.
        row("phases object", [](json& d) { d["phases"] = json::object(); }, "phases", "expected an array, got object");
        row("phases empty", [](json& d) { d["phases"] = json::array(); }, "phases", "expected at least the assembly phase");
        row("phase unknown", [](json& d) { d["phases"][1]["phase"] = "probe_zz"; }, "phases[1].phase", "unknown phase \"probe_zz\"");
        row("assembly not first", [](json& d) { std::swap(d["phases"][0], d["phases"][1]); }, "phases[0].phase", "the first phase must be assembly");
        row("phase twice", [](json& d) { d["phases"][2]["phase"] = "probe_px"; }, "phases[2].phase", "probe_px appears twice");
        row("phase t_span in schema 2", [](json& d) { d["phases"][0]["t_span_s"] = 1.9; }, "phases[0].t_span_s",
            "not a field of schema 2 (a phase's t_span is settings.t_span_s)");
        row("probe t_span null with probing phases", [](json& d) { d["settings"]["probe_t_span_s"] = nullptr; },
            "settings.probe_t_span_s", "null, but the model has a probe_px phase");
        // Schema 1 files held t_span in every phase as well: the copies must agree.
        row("schema 1 phase t_span 0", [](json& d) { toSchema1(d)["phases"][0]["t_span_s"] = 0.0; }, "phases[0].t_span_s", "> 0");
        row("schema 1 assembly t_span differs", [](json& d) { toSchema1(d)["phases"][0]["t_span_s"] = 2.5; }, "phases[0].t_span_s",
            "2.5 s disagrees with settings.t_span_s 1.9 s");
        row("schema 1 probe t_span differs", [](json& d) { toSchema1(d)["phases"][2]["t_span_s"] = 1.0; }, "phases[2].t_span_s",
            "1 s disagrees with settings.probe_t_span_s 1.1 s");
        row("schema 1 probing phases differ", [](json& d) {
                toSchema1(d)["settings"]["probe_t_span_s"] = nullptr;
                d["phases"][2]["t_span_s"] = 1.2;
            }, "phases[2].t_span_s", "1.2 s disagrees with settings.probe_t_span_s 1.1 s");
        row("phase rate negative", [](json& d) { d["phases"][0]["rate_hz"] = -100.0; }, "phases[0].rate_hz", "> 0");
        row("global fpca 5 entries", [](json& d) { d["phases"][1]["global_fpca"].erase(5); }, "phases[1].global_fpca", "expected 6 entries");
        row("global fpca entry text", [](json& d) { d["phases"][1]["global_fpca"][3] = "fit"; }, "phases[1].global_fpca[3]", "expected an object");
        row("global fpca grid", [](json& d) { d["phases"][1]["global_fpca"][0]["mean"].erase(0); }, "phases[1].global_fpca[0].mean", "expected 111 numbers");
        row("tree missing", [](json& d) { d["phases"][0].erase("tree"); }, "phases[0].tree", "missing");
        row("nodes empty", [](json& d) { d["phases"][0]["tree"]["nodes"] = json::array(); }, "phases[0].tree.nodes", "at least one node");

        // fPCA of a node.
        row("dt 0", [](json& d) { fpcaOf(d, 0)["dt_s"] = 0.0; }, "phases[0].tree.nodes[0].fpca.dt_s", "expected a number > 0, got 0");
        row("dt off grid", [](json& d) { fpcaOf(d, 0)["dt_s"] = 0.02; }, "phases[0].tree.nodes[0].fpca.dt_s", "grid spacing");
        row("mean short", [](json& d) { fpcaOf(d, 0)["mean"].erase(0); }, "phases[0].tree.nodes[0].fpca.mean", "expected 191 numbers");
        row("mean inf", [inf](json& d) { fpcaOf(d, 0)["mean"][5] = inf; }, "phases[0].tree.nodes[0].fpca.mean[5]", "expected a finite number, got inf");
        row("eigenvalues empty", [](json& d) { fpcaOf(d, 0)["eigenvalues"] = json::array(); }, "phases[0].tree.nodes[0].fpca.eigenvalues", "p >= 1");
        row("eigenvalue negative", [](json& d) { fpcaOf(d, 0)["eigenvalues"][1] = -1.0; }, "phases[0].tree.nodes[0].fpca.eigenvalues[1]", ">= 0");
        row("eigenfunctions 3", [](json& d) { auto& e = fpcaOf(d, 0)["eigenfunctions"]; e.push_back(e[0]); }, "phases[0].tree.nodes[0].fpca.eigenfunctions", "expected 2 arrays");
        row("eigenfunction short", [](json& d) { fpcaOf(d, 0)["eigenfunctions"][1].erase(0); }, "phases[0].tree.nodes[0].fpca.eigenfunctions[1]", "expected 191 numbers");
        row("eigenfunction null", [](json& d) { fpcaOf(d, 0)["eigenfunctions"][0][3] = nullptr; }, "phases[0].tree.nodes[0].fpca.eigenfunctions[0][3]", "expected a number, got null");
        row("explained size", [](json& d) { fpcaOf(d, 0)["explained_ratio"].erase(1); }, "phases[0].tree.nodes[0].fpca.explained_ratio", "expected 2 numbers");
        row("explained > 1", [](json& d) { fpcaOf(d, 0)["explained_ratio"][0] = 1.2; }, "phases[0].tree.nodes[0].fpca.explained_ratio[0]", "[0, 1]");
        row("projection 1", [](json& d) { fpcaOf(d, 0)["projection"].erase(1); }, "phases[0].tree.nodes[0].fpca.projection", "expected 2 arrays");
        row("projection short", [](json& d) { fpcaOf(d, 0)["projection"][1].erase(0); }, "phases[0].tree.nodes[0].fpca.projection[1]", "expected 191 numbers");
        row("no fpca anywhere", [](json& d) { fpcaOf(d, 0) = nullptr; }, "phases[0].tree.nodes[0].fpca", "no global fPCA for component 2 (Fz)");

        // Classifier.
        row("classifier missing", [](json& d) { node(d, 0, 1).erase("classifier"); }, "phases[0].tree.nodes[1].classifier", "missing");
        row("standardiser size", [](json& d) { classifierOf(d, 0)["standardiser"]["mean"].push_back(0.5); }, "phases[0].tree.nodes[0].classifier.standardiser.mean", "expected 2 numbers (the node's fPCA keeps p = 2 scores), got 3");
        row("scale size", [](json& d) { classifierOf(d, 0)["standardiser"]["scale"].erase(0); }, "phases[0].tree.nodes[0].classifier.standardiser.scale", "expected 2 numbers");
        row("scale 0", [](json& d) { classifierOf(d, 0)["standardiser"]["scale"][0] = 0.0; }, "phases[0].tree.nodes[0].classifier.standardiser.scale[0]", "> 0");
        row("svm gamma 0", [](json& d) { classifierOf(d, 0)["svm"]["gamma"] = 0.0; }, "phases[0].tree.nodes[0].classifier.svm.gamma", "> 0");
        row("svm C negative", [](json& d) { classifierOf(d, 0)["svm"]["C"] = -1.0; }, "phases[0].tree.nodes[0].classifier.svm.C", "> 0");
        row("rho text", [](json& d) { classifierOf(d, 0)["svm"]["rho"] = "x"; }, "phases[0].tree.nodes[0].classifier.svm.rho", "expected a number");
        row("support vector width", [](json& d) { classifierOf(d, 0)["svm"]["support_vectors"][0].push_back(1.0); }, "phases[0].tree.nodes[0].classifier.svm.support_vectors[0]", "expected 2 numbers");
        row("coefficients short", [](json& d) { classifierOf(d, 0)["svm"]["coefficients"].erase(0); }, "phases[0].tree.nodes[0].classifier.svm.coefficients", "expected 3 numbers (3 support vectors), got 2");
        row("indices short", [](json& d) { classifierOf(d, 0)["svm"]["support_indices"].erase(0); }, "phases[0].tree.nodes[0].classifier.svm.support_indices", "expected 3 integers");
        row("index negative", [](json& d) { classifierOf(d, 0)["svm"]["support_indices"][1] = -1; }, "phases[0].tree.nodes[0].classifier.svm.support_indices[1]", ">= 0");
        row("index repeated", [](json& d) { auto& i = classifierOf(d, 0)["svm"]["support_indices"]; i[1] = i[0]; }, "phases[0].tree.nodes[0].classifier.svm.support_indices[1]", "appears twice");
        row("sigmoid A missing", [](json& d) { classifierOf(d, 0)["sigmoid"].erase("A"); }, "phases[0].tree.nodes[0].classifier.sigmoid.A", "missing");
        row("sigmoid B nan", [nan](json& d) { classifierOf(d, 0)["sigmoid"]["B"] = nan; }, "phases[0].tree.nodes[0].classifier.sigmoid.B", "expected a finite number, got nan");
        row("width follows global p", [](json& d) { node(d, 1, 2)["fpca"] = nullptr; }, "phases[1].tree.nodes[2].classifier.standardiser.mean", "expected 2 numbers (the node's fPCA keeps p = 2 scores), got 3");

        // Nodes and their links.
        row("id not index", [](json& d) { node(d, 0, 2)["id"] = 5; }, "phases[0].tree.nodes[2].id", "expected 2 (ids equal the node's index), got 5");
        row("root parent", [](json& d) { node(d, 0, 0)["parent"] = 0; }, "phases[0].tree.nodes[0].parent", "expected -1 for the root");
        // An orphan appended at the end: no node names it as a child, so only its parent link
        // can be wrong (a listed child with a wrong parent is caught at its parent, see below).
        const auto orphan = [](json& d, int parent) {
            json extra = node(d, 0, 3);
            extra["id"] = 9;
            extra["parent"] = parent;
            d["phases"][0]["tree"]["nodes"].push_back(extra);
        };
        row("parent later", [orphan](json& d) { orphan(d, 12); }, "phases[0].tree.nodes[9].parent", "expected an earlier node id (0..8), got 12");
        row("parent not parent", [orphan](json& d) { orphan(d, 0); }, "phases[0].tree.nodes[9].parent", "node 0 does not have this node (9) as a child");
        row("states empty", [](json& d) { node(d, 0, 3)["states"] = json::array(); }, "phases[0].tree.nodes[3].states", "at least one state");
        row("state 10", [](json& d) { node(d, 0, 3)["states"] = {10}; }, "phases[0].tree.nodes[3].states[0]", "10 is not a state (1..9)");
        row("states unsorted", [](json& d) { node(d, 0, 2)["states"] = {4, 3, 5}; }, "phases[0].tree.nodes[2].states[1]", "ascending without repeats");
        row("trial twice", [](json& d) { auto& t = node(d, 0, 3)["trial_ids"]; t[1] = t[0]; }, "phases[0].tree.nodes[3].trial_ids[1]", "appears twice");
        row("trial number", [](json& d) { node(d, 0, 3)["trial_ids"][0] = 7; }, "phases[0].tree.nodes[3].trial_ids[0]", "expected a string");
        row("component 6", [](json& d) { node(d, 0, 0)["component"] = 6; }, "phases[0].tree.nodes[0].component", "expected an integer in 0..5, got 6");
        row("component label", [](json& d) { node(d, 0, 0)["component_label"] = "Fx"; }, "phases[0].tree.nodes[0].component_label", "expected \"Fz\" for component 2");
        row("positive foreign", [](json& d) { node(d, 0, 0)["positive_states"] = {1, 7}; }, "phases[0].tree.nodes[0].positive_states[1]", "state 7 is not one of the node's states");
        row("positive empty", [](json& d) { node(d, 0, 0)["positive_states"] = json::array(); }, "phases[0].tree.nodes[0].positive_states", "at least one state");
        row("sides overlap", [](json& d) { node(d, 0, 0)["negative_states"] = {2, 3, 4, 5}; }, "phases[0].tree.nodes[0].negative_states[0]", "state 2 is also in positive_states");
        row("sides incomplete", [](json& d) { node(d, 0, 0)["negative_states"] = {3, 4}; }, "phases[0].tree.nodes[0].negative_states", "do not cover the node's states [1,2,3,4,5]");
        row("child missing", [](json& d) { node(d, 0, 0)["positive_child"] = 42; }, "phases[0].tree.nodes[0].positive_child", "expected a later node id (1..8), got 42");
        row("child earlier", [](json& d) { node(d, 0, 1)["negative_child"] = 0; }, "phases[0].tree.nodes[1].negative_child", "expected a later node id (2..8), got 0");
        row("child states", [](json& d) { std::swap(node(d, 0, 0)["positive_child"], node(d, 0, 0)["negative_child"]); }, "phases[0].tree.nodes[0].positive_child", "node 2 holds states [3,4,5], not positive_states [1,2]");
        row("child's parent", [](json& d) { node(d, 0, 5)["parent"] = 1; }, "phases[0].tree.nodes[2].positive_child", "node 5 names parent 1, not this node (2)");
        row("leaf classifier", [](json& d) { node(d, 0, 3)["classifier"] = classifierOf(d, 0); }, "phases[0].tree.nodes[3].classifier", "a leaf (one state) has no classifier");
        row("loo > 1", [](json& d) { node(d, 0, 0)["loo_accuracy"] = 1.5; }, "phases[0].tree.nodes[0].loo_accuracy", "[0, 1], got 1.5");
        row("balanced < 0", [](json& d) { node(d, 0, 0)["loo_balanced_accuracy"] = -0.1; }, "phases[0].tree.nodes[0].loo_balanced_accuracy", "[0, 1]");
        row("selection text", [](json& d) { node(d, 0, 0)["selection_accuracy"] = "high"; }, "phases[0].tree.nodes[0].selection_accuracy", "expected a number");
        row("selection missing", [](json& d) { node(d, 0, 6).erase("selection_accuracy"); }, "phases[0].tree.nodes[6].selection_accuracy", "missing");
        row("candidates text", [](json& d) { node(d, 0, 0)["candidates"] = "none"; }, "phases[0].tree.nodes[0].candidates", "expected an array");
        row("candidate component", [](json& d) { node(d, 0, 0)["candidates"][0]["component"] = 7; }, "phases[0].tree.nodes[0].candidates[0].component", "0..5");
        row("candidate foreign", [](json& d) { node(d, 0, 0)["candidates"][1]["positive_states"] = {8}; }, "phases[0].tree.nodes[0].candidates[1].positive_states[0]", "state 8 is not one of");
        row("candidate one side", [](json& d) { node(d, 0, 0)["candidates"][1]["positive_states"] = {1, 2, 3, 4, 5}; }, "phases[0].tree.nodes[0].candidates[1].positive_states", "both sides");
        row("candidate eq1", [](json& d) { node(d, 0, 0)["candidates"][0]["eq1"] = 2.0; }, "phases[0].tree.nodes[0].candidates[0].eq1", "[0, 1]");
        row("candidate balanced", [](json& d) { node(d, 0, 0)["candidates"][0]["balanced"] = -1.0; }, "phases[0].tree.nodes[0].candidates[0].balanced", "[0, 1]");
        row("locked text", [](json& d) { node(d, 0, 0)["locked"] = "no"; }, "phases[0].tree.nodes[0].locked", "expected true or false, got \"no\"");
    }

    void brokenDocumentsAreRefused() {
        QFETCH(Mutation, mutate);
        QFETCH(QString, path);
        QFETCH(QString, what);
        json document = modelToJson(makeModel());
        QVERIFY(dataErrorOf([&] { modelFromJson(document, "model.json"); }).empty()); // valid before
        mutate(document);
        const QString message =
            QString::fromStdString(dataErrorOf([&] { modelFromJson(document, "model.json"); }));
        QVERIFY2(message.startsWith("model.json: " + path + ": "), qPrintable(message));
        QVERIFY2(message.contains(what), qPrintable(message));
    }

    void schema1FilesLoadAndAreSavedWithOneTSpan() {
        // A model file an earlier SnapID wrote (schema 1; the fuzz corpus' seed): t_span in the
        // settings and in every phase.
        const std::string old = std::string(SNAPID_TEST_DATA) + "/model_schema1.json";
        const json oldDocument = json::parse(readText(old));
        QCOMPARE(oldDocument["schema_version"].get<int>(), 1);
        const Model model = loadModel(old);
        QCOMPARE(model.schemaVersion, 1);
        QCOMPARE(model.phases.size(), size_t(3));
        for (size_t i = 0; i < 3; ++i)
            QCOMPARE(model.phases[i].tSpanSeconds, oldDocument["phases"][i]["t_span_s"].get<double>());
        // Saved again, it is schema 2 with t_span once, in the settings, and reads back the same.
        const json saved = modelToJson(model);
        QCOMPARE(saved["schema_version"].get<int>(), 2);
        QCOMPARE(saved["settings"]["t_span_s"].get<double>(), oldDocument["settings"]["t_span_s"].get<double>());
        QCOMPARE(saved["settings"]["probe_t_span_s"].get<double>(), oldDocument["settings"]["probe_t_span_s"].get<double>());
        for (const json& phase : saved["phases"]) QVERIFY(!phase.contains("t_span_s"));
        const Model reread = modelFromJson(saved, "saved");
        for (size_t i = 0; i < 3; ++i) QCOMPARE(reread.phases[i].tSpanSeconds, model.phases[i].tSpanSeconds);
        QCOMPARE(modelToJson(reread).dump(), saved.dump());

        // A schema 1 file that left probe_t_span_s to the data takes it from its probing phases.
        json leftToData = oldDocument;
        leftToData["settings"]["probe_t_span_s"] = nullptr;
        const Model filled = modelFromJson(leftToData, "old.json");
        QCOMPARE(filled.settings.probeTSpanSeconds, std::optional<double>(oldDocument["phases"][1]["t_span_s"].get<double>()));
        QCOMPARE(modelToJson(filled).dump(), saved.dump());
    }

    void aPhaseWhoseTSpanDiffersFromItsSettingsIsNotSaved() {
        Model model = makeModel();
        model.phases[1].tSpanSeconds = 1.25;
        const std::string message = dataErrorOf([&] { modelToJson(model); });
        QCOMPARE(QString::fromStdString(message),
                 QStringLiteral("model: phases[1] (probe_px): t_span 1.25 s differs from settings.probe_t_span_s "
                                "1.1 s; a model stores t_span once, in its settings"));
        // Left to the data, the probing t_span is the phases' own.
        model = makeModel();
        model.settings.probeTSpanSeconds.reset();
        QCOMPARE(modelToJson(model)["settings"]["probe_t_span_s"].get<double>(), 1.1);
    }

    void newerSchemaIsRefused() {
        json document = modelToJson(makeModel());
        document["schema_version"] = kModelSchemaVersion + 1;
        const std::string message = dataErrorOf([&] { modelFromJson(document, "model.json"); });
        QCOMPARE(QString::fromStdString(message),
                 QStringLiteral("model.json: schema_version: schema 3 is newer than schema 2, the "
                                "newest this SnapID reads: update SnapID to load this model"));
    }

    void syntaxErrorNamesFileAndLine() {
        QTemporaryDir dir;
        const std::string file = dir.filePath("broken.json").toStdString();
        saveModel(makeModel(), file);
        std::string text = readText(file);
        // Line 3 (1-based) becomes ` "metadata": {,`: a stray comma after the brace.
        const size_t line3 = text.find('\n', text.find('\n') + 1) + 1;
        QVERIFY(text.compare(line3, 13, " \"metadata\": ") == 0);
        text.insert(text.find('{', line3) + 1, ",");
        writeText(file, text);
        const std::string message = dataErrorOf([&] { loadModel(file); });
        QVERIFY2(message.starts_with(file + ":3:15: JSON syntax error"),
                 message.c_str());
    }

    void overflowingNumberIsRefusedOnLoad() {
        QTemporaryDir dir;
        const std::string file = dir.filePath("inf.json").toStdString();
        json document = modelToJson(makeModel());
        document["settings"]["rate_hz"] = 12345.5; // a unique token to replace
        std::string text = document.dump(1);
        const size_t at = text.find("12345.5");
        const size_t line = 1 + static_cast<size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
        text.replace(at, 7, "1e999");
        writeText(file, text);
        const std::string message = dataErrorOf([&] { loadModel(file); });
        QVERIFY2(message.starts_with(file + ":" + std::to_string(line) + ":"), message.c_str());
        QVERIFY2(message.find("number overflow parsing '1e999'") != std::string::npos, message.c_str());
    }

    void nonFiniteValuesAreNotSaved() {
        QTemporaryDir dir;
        const std::string file = dir.filePath("nan.json").toStdString();
        Model model = makeModel();
        model.phases[2].globalFpca[4]->eigenvalues[1] = std::numeric_limits<double>::quiet_NaN();
        const std::string nanMessage = dataErrorOf([&] { saveModel(model, file); });
        QCOMPARE(nanMessage, file + ": not saved: phases[2].global_fpca[4].eigenvalues[1]: expected a "
                                    "finite number, got nan");
        model = makeModel();
        model.phases[1].tree.nodes[0].classifier.svm.rho = -std::numeric_limits<double>::infinity();
        const std::string infMessage = dataErrorOf([&] { saveModel(model, file); });
        QCOMPARE(infMessage, file + ": not saved: phases[1].tree.nodes[0].classifier.svm.rho: "
                                    "expected a finite number, got -inf");
        QVERIFY(!std::filesystem::exists(file));
    }

    void missingFileIsNamed() {
        const std::string message = dataErrorOf([] { loadModel("/nonexistent/model.json"); });
        QCOMPARE(QString::fromStdString(message),
                 QStringLiteral("/nonexistent/model.json: cannot open the model file"));
    }

    // A model of the size the online path loads (its load time is measured by bench_method's
    // BM_LoadModel, not asserted here) round-trips exactly.
    void largeModelRoundTrips() {
        const Model model = makeLargeModel();
        QCOMPARE(model.phases[0].tree.nodes.size(), size_t(17));
        QTemporaryDir dir;
        const std::string file = dir.filePath("large.json").toStdString();
        saveModel(model, file);
        const Model loaded = loadModel(file);
        const std::string diff = difference(model, loaded);
        QVERIFY2(diff.empty(), diff.c_str());
    }

    // The fuzz regression input nesting one level past the limit: refused naming file and position.
    void deepNestingIsRefusedNamingTheFile() {
        const std::string file = SNAPID_FUZZ_REGRESSIONS "/json/deep-65.json";
        QCOMPARE(dataErrorOf([&] { loadModel(file); }), file + ":1:82: JSON nesting deeper than 64 levels");
    }
};

QTEST_APPLESS_MAIN(TestModelFormat)
#include "tst_modelformat.moc"
