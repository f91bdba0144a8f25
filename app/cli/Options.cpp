// SPDX-License-Identifier: Apache-2.0
#include "Options.h"

namespace snapid::cli {

std::vector<OptionSpec> operator+(std::vector<OptionSpec> a, const std::vector<OptionSpec>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

std::vector<OptionSpec> trainingOptions() {
    return {
        {"t-span", "S", "assembly profile cut-off in seconds (default 2.0)"},
        {"probe-t-span", "S", "probing profile length in seconds (default: the shortest probing phase)"},
        {"components", "P", "fPCA scores kept per component (default 2)"},
        {"fpca", "bspline|discrete", "fPCA form (default bspline)"},
        {"fpca-scope", "node|global", "fit fPCA per node or once per phase (default node)"},
        {"selection", "kfold|loo", "split selection scheme (default kfold)"},
        {"folds", "K", "folds of the k-fold selection (default 5)"},
        {"C", "c", "SVM cost C (default 1)"},
        {"gamma", "g", "RBF gamma on standardised scores (default 0.5)"},
        {"grid-search", "", "with --no-search: choose C and gamma per classifier by libsvm's grid search (slow)"},
        {"no-search", "", "train with the fixed settings above (no self-calibration): today's models exactly"},
        {"search-scope", "node|tree", "the search chooses p, C and gamma per node or once per tree (default tree)"},
        {"basis-size", "K", "B-spline basis functions (default 20)"},
        {"roughness", "L", "B-spline roughness penalty lambda (default 1e-4)"},
        {"seed", "S", "seed of the folds and Platt's sigmoid, 0..2^64-1 (default 1)"},
        {"threads", "N", "worker threads (default: all cores; results do not depend on it)"},
    };
}

TrainingSettings trainingSettingsFrom(const CommandLine& cl, bool readTSpan) {
    TrainingSettings s;
    if (readTSpan) s.tSpanSeconds = cl.number("t-span", s.tSpanSeconds);
    if (s.tSpanSeconds <= 0) throw UsageError("option --t-span: must be positive");
    if (auto v = cl.optionalNumber("probe-t-span")) {
        if (*v <= 0) throw UsageError("option --probe-t-span: must be positive");
        s.probeTSpanSeconds = *v;
    }
    s.fpca.components = cl.integer("components", s.fpca.components);
    if (s.fpca.components < 1) throw UsageError("option --components: must be at least 1");
    if (auto v = cl.optionalValue("fpca")) {
        auto m = fpcaMethodFromKey(*v);
        if (!m) throw UsageError("option --fpca: '" + *v + "' is not bspline or discrete");
        s.fpca.method = *m;
    }
    if (auto v = cl.optionalValue("fpca-scope")) {
        auto m = fpcaScopeFromKey(*v);
        if (!m) throw UsageError("option --fpca-scope: '" + *v + "' is not node or global");
        s.scope = *m;
    }
    if (auto v = cl.optionalValue("selection")) {
        auto m = selectionFromKey(*v);
        if (!m) throw UsageError("option --selection: '" + *v + "' is not kfold or loo");
        s.selection = *m;
    }
    s.folds = cl.integer("folds", s.folds);
    if (s.folds < 2) throw UsageError("option --folds: must be at least 2");
    s.svm.C = cl.number("C", s.svm.C);
    s.svm.gamma = cl.number("gamma", s.svm.gamma);
    if (s.svm.C <= 0 || s.svm.gamma <= 0) throw UsageError("options --C and --gamma must be positive");
    s.svm.gridSearch = cl.has("grid-search");
    s.fpca.basisSize = cl.integer("basis-size", s.fpca.basisSize);
    if (s.fpca.basisSize < 4) throw UsageError("option --basis-size: must be at least 4");
    s.fpca.roughnessPenalty = cl.number("roughness", s.fpca.roughnessPenalty);
    if (s.fpca.roughnessPenalty < 0) throw UsageError("option --roughness: must not be negative");
    s.seed = cl.unsignedInteger("seed", s.seed);
    s.search = !cl.has("no-search");
    if (auto v = cl.optionalValue("search-scope")) {
        auto m = searchScopeFromKey(*v);
        if (!m) throw UsageError("option --search-scope: '" + *v + "' is not node or tree");
        s.searchScope = *m;
    }
    return s;
}

int threadsFrom(const CommandLine& cl) {
    const int t = cl.integer("threads", 0);
    if (t < 0) throw UsageError("option --threads: must not be negative");
    return t;
}

std::vector<OptionSpec> identifyOptions() {
    return {
        {"policy", "weakest-node-accuracy|weakest-node-score|fused",
         "how to use the probing results (default: the model's chosen policy, else weakest-node-accuracy)"},
        {"score-threshold", "X", "|SVM score| at or below which a node is uncertain (paper's rule: 0.2)"},
        {"accuracy-threshold", "X", "node accuracy at or below which it is uncertain (paper's rule: 0.85)"},
        {"probability-threshold", "P", "probe when the assembly leaf's calibrated probability is below P (0: never)"},
    };
}

IdentifySettings identifySettingsFrom(const CommandLine& cl) {
    IdentifySettings s;
    // Any of these options replaces the model's chosen rules by the paper's, as modified here.
    for (const char* name : {"policy", "score-threshold", "accuracy-threshold", "probability-threshold"})
        if (cl.has(name)) s.useModelChoice = false;
    if (auto v = cl.optionalValue("policy")) {
        auto p = probePolicyFromKey(*v);
        if (!p)
            throw UsageError("option --policy: '" + *v +
                             "' is not weakest-node-accuracy, weakest-node-score or fused");
        s.policy = *p;
    }
    if (auto v = cl.optionalNumber("probability-threshold")) {
        if (*v < 0) throw UsageError("option --probability-threshold: must not be negative");
        s.probabilityThreshold = *v;
    }
    s.scoreThreshold = cl.number("score-threshold", s.scoreThreshold);
    s.accuracyThreshold = cl.number("accuracy-threshold", s.accuracyThreshold);
    if (s.scoreThreshold < 0) throw UsageError("option --score-threshold: must not be negative");
    if (s.accuracyThreshold < 0 || s.accuracyThreshold > 1)
        throw UsageError("option --accuracy-threshold: must lie in [0, 1]");
    return s;
}

} // namespace snapid::cli
