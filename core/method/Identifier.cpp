#include "method/Identifier.h"

#include "method/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace snapid {

std::string_view probePolicyKey(ProbePolicy p) {
    return p == ProbePolicy::WeakestNodeAccuracy ? "weakest-node-accuracy" : "weakest-node-score";
}

std::optional<ProbePolicy> probePolicyFromKey(std::string_view key) {
    if (key == "weakest-node-accuracy") return ProbePolicy::WeakestNodeAccuracy;
    if (key == "weakest-node-score") return ProbePolicy::WeakestNodeScore;
    return std::nullopt;
}

double PhasePath::weakestAccuracy() const {
    double w = 1.0;
    for (const auto& v : visits) w = std::min(w, v.accuracy);
    return w;
}

double PhasePath::weakestAbsScore() const {
    double w = std::numeric_limits<double>::infinity();
    for (const auto& v : visits) w = std::min(w, std::abs(v.score));
    return w;
}

bool PhasePath::uncertain(const IdentifySettings& settings) const {
    return std::any_of(visits.begin(), visits.end(), [&](const NodeVisit& v) {
        return std::abs(v.score) <= settings.scoreThreshold || v.accuracy <= settings.accuracyThreshold;
    });
}

PhasePath walkTree(const PhaseModel& pm, const Eigen::Ref<const Eigen::MatrixXd>& curves) {
    PhasePath path;
    path.phase = pm.phase;
    if (pm.tree.nodes.empty()) return path;
    const TreeNode* node = &pm.tree.root();
    while (!node->isLeaf()) {
        const FpcaFit& fit = pm.fpcaOf(*node);
        if (curves.rows() != fit.gridSize())
            throw DataError("phase " + std::string(phaseKey(pm.phase)) + ": profile has " +
                            std::to_string(curves.rows()) + " grid points, the model expects " +
                            std::to_string(fit.gridSize()));
        NodeVisit v;
        v.nodeId = node->id;
        v.component = node->component;
        v.features = fit.scores(curves.col(node->component));
        v.score = node->classifier.decisionValue(v.features);
        const double pPositive = node->classifier.probability(v.features);
        v.positiveSide = v.score > 0;
        v.probability = v.positiveSide ? pPositive : 1.0 - pPositive;
        v.accuracy = node->looAccuracy;
        path.visits.push_back(std::move(v));
        node = &pm.tree.node(path.visits.back().positiveSide ? node->positiveChild : node->negativeChild);
    }
    path.state = node->leafState();
    return path;
}

PhasePath identifyPhase(const PhaseModel& pm, const Profile& profile, const std::string& where) {
    const Eigen::MatrixXd curves = resampleProfile(profile, pm.tSpanSeconds, pm.rateHz, where);
    return walkTree(pm, curves);
}

const PhasePath& chooseProbe(const PhasePath& px, const PhasePath& nx, ProbePolicy policy) {
    if (policy == ProbePolicy::WeakestNodeAccuracy) {
        const double a = px.weakestAccuracy(), b = nx.weakestAccuracy();
        if (a != b) return a > b ? px : nx;
        // Equal weakest accuracies: fall back to the margin so the choice is still informed.
        return nx.weakestAbsScore() > px.weakestAbsScore() ? nx : px;
    }
    return nx.weakestAbsScore() > px.weakestAbsScore() ? nx : px;
}

Decision decide(const PhasePath& assembly, const std::optional<PhasePath>& px,
                const std::optional<PhasePath>& nx, const IdentifySettings& settings) {
    Decision d;
    d.assembly = assembly;
    d.assemblyState = assembly.state;
    d.state = assembly.state;
    d.uncertain = assembly.uncertain(settings);
    d.probePx = px;
    d.probeNx = nx;
    if (px && nx) {
        const PhasePath& chosen = chooseProbe(*px, *nx, settings.policy);
        d.probingState = chosen.state;
        d.chosenProbe = chosen.phase;
        if (d.uncertain) {
            d.probed = true;
            d.state = chosen.state;
        }
    }
    return d;
}

Decision identifyTrial(const Model& model, const std::map<Phase, Profile>& phases,
                       const IdentifySettings& settings, const std::string& trialId) {
    auto where = [&](Phase p) {
        return (trialId.empty() ? std::string("trial") : "trial " + trialId) + ", phase " +
               std::string(phaseKey(p));
    };
    const PhaseModel* assemblyModel = model.phase(Phase::Assembly);
    if (!assemblyModel) throw DataError("the model has no assembly tree");
    auto it = phases.find(Phase::Assembly);
    if (it == phases.end()) throw DataError(where(Phase::Assembly) + ": no assembly profile");
    const PhasePath assembly = identifyPhase(*assemblyModel, it->second, where(Phase::Assembly));

    std::optional<PhasePath> px, nx;
    const auto pxIt = phases.find(Phase::ProbePx);
    const auto nxIt = phases.find(Phase::ProbeNx);
    if (model.hasProbing() && pxIt != phases.end() && nxIt != phases.end()) {
        px = identifyPhase(*model.phase(Phase::ProbePx), pxIt->second, where(Phase::ProbePx));
        nx = identifyPhase(*model.phase(Phase::ProbeNx), nxIt->second, where(Phase::ProbeNx));
    }
    return decide(assembly, px, nx, settings);
}

} // namespace snapid
