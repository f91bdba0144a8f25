// SPDX-License-Identifier: Apache-2.0
#include "method/Identifier.h"

#include "method/Error.h"
#include "method/State.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace snapid {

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

double PhasePath::leafProbability() const {
    return state >= 1 && state <= kStateCount ? probabilities[static_cast<size_t>(state - 1)] : 0.0;
}

IdentifySettings effectiveSettings(const PhasePath& assembly, const IdentifySettings& requested) {
    return requested.useModelChoice && assembly.modelChoice ? *assembly.modelChoice : requested;
}

bool NodeVisit::underThresholds(const IdentifySettings& s) const {
    return std::abs(score) <= s.scoreThreshold || accuracy <= s.accuracyThreshold;
}

bool PhasePath::uncertain(const IdentifySettings& requested) const {
    const IdentifySettings s = effectiveSettings(*this, requested);
    if (s.probabilityThreshold) return leafProbability() < *s.probabilityThreshold;
    return std::any_of(visits.begin(), visits.end(), [&](const NodeVisit& v) { return v.underThresholds(s); });
}

NodeWalk treeWalk(const PhaseModel& pm) { return pm.search ? pm.search->walk : NodeWalk::Sign; }

// A sigmoid without slope (the increasing-sigmoid guard's constant prior, method.md 5) says
// nothing about a trial's side: there the sign decides. sign-else-probability keeps the sign
// where the node's held-out decisions separate its trials.
bool walksByProbability(const TreeNode& node, NodeWalk walk) {
    const bool signSeparates = node.looBalancedAccuracy > 0.5;
    if (walk == NodeWalk::Sign || (walk == NodeWalk::SignElseProbability && signSeparates)) return false;
    return node.classifier.sigmoid.A < 0.0;
}

// By probability the boundary is P = 1/2, A f + B = 0: the score is f + B / A, so that > 0 is the
// positive side either way and |score| is the distance the paper's score threshold tests.
double walkScore(const TreeNode& node, double decision, NodeWalk walk) {
    const Sigmoid& s = node.classifier.sigmoid;
    return walksByProbability(node, walk) ? decision + s.B / s.A : decision;
}

namespace {

NodeVisit visitNode(const PhaseModel& pm, const TreeNode& node, const Eigen::Ref<const Eigen::MatrixXd>& curves) {
    const FpcaFit& fit = pm.fpcaOf(node);
    if (curves.rows() != fit.gridSize())
        throw DataError("phase " + std::string(phaseKey(pm.phase)) + ": profile has " +
                        std::to_string(curves.rows()) + " grid points, the model expects " +
                        std::to_string(fit.gridSize()));
    NodeVisit v;
    v.nodeId = node.id;
    v.component = node.component;
    v.features = fit.scores(curves.col(node.component));
    v.score = walkScore(node, node.classifier.decisionValue(v.features), treeWalk(pm));
    const double pPositive = node.classifier.probability(v.features);
    v.positiveSide = v.score > 0;
    v.probability = v.positiveSide ? pPositive : 1.0 - pPositive;
    v.accuracy = node.looAccuracy;
    return v;
}

// P(state) of every leaf: the product of the probabilities of the sides leading to it. Every
// internal node is evaluated (the visited ones are reused); children have larger ids than their
// parent (Algorithm 1's numbering), so one pass in id order carries the products down.
StateDistribution treeDistribution(const PhaseModel& pm, const Eigen::Ref<const Eigen::MatrixXd>& curves,
                                   const std::vector<NodeVisit>& visits) {
    const auto& nodes = pm.tree.nodes;
    std::vector<double> positive(nodes.size(), 0.0);
    std::vector<bool> known(nodes.size(), false);
    for (const auto& v : visits) {
        positive[static_cast<size_t>(v.nodeId)] = v.positiveSide ? v.probability : 1.0 - v.probability;
        known[static_cast<size_t>(v.nodeId)] = true;
    }
    std::vector<double> reach(nodes.size(), 0.0);
    reach[0] = 1.0;
    StateDistribution out{};
    for (const auto& node : nodes) {
        const size_t i = static_cast<size_t>(node.id);
        if (node.isLeaf()) {
            out[static_cast<size_t>(node.leafState() - 1)] += reach[i];
            continue;
        }
        if (!known[i]) positive[i] = node.classifier.probability(pm.fpcaOf(node).scores(curves.col(node.component)));
        reach[static_cast<size_t>(node.positiveChild)] = reach[i] * positive[i];
        reach[static_cast<size_t>(node.negativeChild)] = reach[i] * (1.0 - positive[i]);
    }
    return out;
}

// The leaves' shares of the root's training trials; even over the tree's states when a leaf
// records none (a tree edited by hand, a model written without trial ids).
StateDistribution treePrior(const Tree& tree) {
    StateDistribution prior{};
    double total = 0.0;
    bool everyLeafCounted = true;
    for (const TreeNode& node : tree.nodes) {
        if (!node.isLeaf()) continue;
        everyLeafCounted = everyLeafCounted && node.sampleCount() > 0;
        total += prior[static_cast<size_t>(node.leafState() - 1)] += node.sampleCount();
    }
    if (everyLeafCounted && total > 0.0) {
        for (double& p : prior) p /= total;
        return prior;
    }
    prior = {};
    const std::vector<int>& states = tree.root().states;
    for (int s : states) prior[static_cast<size_t>(s - 1)] = 1.0 / static_cast<double>(states.size());
    return prior;
}

} // namespace

PhasePath walkTree(const PhaseModel& pm, const Eigen::Ref<const Eigen::MatrixXd>& curves) {
    PhasePath path;
    path.phase = pm.phase;
    if (pm.tree.nodes.empty()) return path;
    const TreeNode* node = &pm.tree.root();
    while (!node->isLeaf()) {
        path.visits.push_back(visitNode(pm, *node, curves));
        node = &pm.tree.node(path.visits.back().positiveSide ? node->positiveChild : node->negativeChild);
    }
    path.state = node->leafState();
    path.probabilities = treeDistribution(pm, curves, path.visits);
    path.prior = treePrior(pm.tree);
    if (pm.calibration) {
        path.probabilities = calibrated(path.probabilities, pm.tree.root().states, pm.calibration->parameters);
        path.calibrated = true;
    }
    if (pm.identification && pm.identification->applies()) path.modelChoice = pm.identification->settings;
    return path;
}

PhasePath identifyPhase(const PhaseModel& pm, const Profile& profile, const std::string& where) {
    const Eigen::MatrixXd curves = resampleProfile(profile, pm.tSpanSeconds, pm.rateHz, where);
    return walkTree(pm, curves);
}

const PhasePath& chooseProbe(const PhasePath& px, const PhasePath& nx, ProbePolicy policy) {
    if (policy != ProbePolicy::WeakestNodeScore) {
        const double a = px.weakestAccuracy(), b = nx.weakestAccuracy();
        if (a != b) return a > b ? px : nx;
        // Equal weakest accuracies: fall back to the margin so the choice is still informed.
        return nx.weakestAbsScore() > px.weakestAbsScore() ? nx : px;
    }
    return nx.weakestAbsScore() > px.weakestAbsScore() ? nx : px;
}

StateDistribution fuseEvidence(const std::vector<const PhasePath*>& paths) {
    // Sums of log-probabilities, relative to the best, so that the normalisation cannot underflow.
    // Each tree's posterior over its prior is its likelihood ratio; the prior enters once.
    StateDistribution logSum{};
    std::array<bool, kStateCount> held{};
    const auto clampedLog = [](double p) { return std::log(std::max(1e-12, p)); };
    for (const PhasePath* p : paths)
        for (size_t s = 0; s < held.size(); ++s) {
            held[s] = held[s] || p->probabilities[s] > 0.0;
            logSum[s] += clampedLog(p->probabilities[s]) - clampedLog(p->prior[s]);
        }
    if (!paths.empty())
        for (size_t s = 0; s < held.size(); ++s) logSum[s] += clampedLog(paths.front()->prior[s]);
    double best = -std::numeric_limits<double>::infinity();
    for (size_t s = 0; s < held.size(); ++s)
        if (held[s]) best = std::max(best, logSum[s]);
    StateDistribution out{};
    double total = 0.0;
    for (size_t s = 0; s < held.size(); ++s)
        if (held[s]) total += out[s] = std::exp(logSum[s] - best);
    for (double& p : out) p = total > 0.0 ? p / total : 0.0;
    return out;
}

namespace {

// The most probable state; ties go to `preferred` (the assembly's), then to the lower state.
int mostProbable(const StateDistribution& p, int preferred) {
    int best = preferred;
    double bestP = preferred >= 1 && preferred <= kStateCount ? p[static_cast<size_t>(preferred - 1)] : -1.0;
    for (int s = 1; s <= kStateCount; ++s)
        if (p[static_cast<size_t>(s - 1)] > bestP) {
            best = s;
            bestP = p[static_cast<size_t>(s - 1)];
        }
    return best;
}

} // namespace

Decision decide(const PhasePath& assembly, const std::optional<PhasePath>& px,
                const std::optional<PhasePath>& nx, const IdentifySettings& requested) {
    const IdentifySettings settings = effectiveSettings(assembly, requested);
    Decision d;
    d.policy = settings.policy;
    d.assembly = assembly;
    d.assemblyState = assembly.state;
    d.state = assembly.state;
    d.probability = assembly.leafProbability();
    d.distribution = assembly.probabilities;
    d.uncertain = assembly.uncertain(settings);
    d.probePx = px;
    d.probeNx = nx;
    if (!px || !nx) return d;
    if (settings.policy == ProbePolicy::Fused) {
        const StateDistribution probing = fuseEvidence({&*px, &*nx});
        d.probingState = mostProbable(probing, 0);
        if (d.uncertain) {
            const StateDistribution all = fuseEvidence({&assembly, &*px, &*nx});
            d.probed = true;
            d.state = mostProbable(all, assembly.state);
            d.probability = all[static_cast<size_t>(d.state - 1)];
            d.distribution = all;
        }
        return d;
    }
    const PhasePath& chosen = chooseProbe(*px, *nx, settings.policy);
    d.probingState = chosen.state;
    d.chosenProbe = chosen.phase;
    if (d.uncertain) {
        d.probed = true;
        d.state = chosen.state;
        d.probability = chosen.leafProbability();
        d.distribution = chosen.probabilities;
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
