// SPDX-License-Identifier: Apache-2.0
// The model file's validation: one broken document per rule (document, settings, metadata,
// phases, fPCA, classifier, nodes and their links), each refused naming the field's path and why.
#include "ModelFormatFixtures.h"

#include <QTest>

#include <functional>
#include <limits>
#include <utility>

using namespace snapid;
using namespace snapid::modelformat_test;
using nlohmann::json;

using Mutation = std::function<void(json&)>;
Q_DECLARE_METATYPE(Mutation)

namespace {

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

class TestModelFormatValidation : public QObject {
    Q_OBJECT
private slots:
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
};

QTEST_APPLESS_MAIN(TestModelFormatValidation)
#include "tst_modelformat_validation.moc"
