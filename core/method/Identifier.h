// SPDX-License-Identifier: Apache-2.0
// Online identification (method.md): walk the assembly tree, probe when unsure, choose a result.
#pragma once

#include "method/IdentifySettings.h"
#include "method/Model.h"
#include "method/Profile.h"
#include "method/TreeCalibration.h"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string_view>
#include <vector>

namespace snapid {

/// One visited internal node.
struct NodeVisit {
    int nodeId = 0;
    int component = 0;
    /// Signed SVM decision value, > 0 goes to the positive child; walked by probability
    /// (NodeWalk), measured from the node's P = 1/2 boundary (decision value + B / A).
    double score = 0.0;
    double probability = 0.0;  ///< Platt P(the side taken | x)
    double accuracy = 0.0;     ///< the node's LOO eq. (1)
    bool positiveSide = false;
    Eigen::VectorXd features;  ///< the fPCA scores the node classified
    /// The thresholds' rule at this node: |score| <= the score threshold or accuracy <= the
    /// accuracy threshold (`settings` as given: PhasePath::uncertain applies the model's choice).
    bool underThresholds(const IdentifySettings& settings) const;
};

/// The walk of one phase's tree from the root to a leaf.
struct PhasePath {
    Phase phase = Phase::Assembly;
    std::vector<NodeVisit> visits;
    int state = 0;             ///< the leaf's state
    /// P(state) for each of the tree's states: the product of the Platt probabilities along the
    /// state's root-to-leaf path, calibrated when the tree is (`calibrated`).
    StateDistribution probabilities{};
    /// The tree's training share of each of its states (its leaves' trials over the root's; even
    /// over its states when the tree records no trials): the prior its probabilities carry.
    StateDistribution prior{};
    bool calibrated = false;
    /// The identification settings the model chose (assembly path of a self-calibrated model).
    std::optional<IdentifySettings> modelChoice;

    double weakestAccuracy() const;  ///< lowest node accuracy along the path (1 without nodes)
    double weakestAbsScore() const;  ///< smallest |score| along the path
    double leafProbability() const;  ///< probabilities of the leaf's state
    /// The thresholds' rule (some visited node has |score| <= the score threshold or accuracy <=
    /// the accuracy threshold) or, when the settings give one, leafProbability() below the
    /// probability threshold. Applies the model's choice (effectiveSettings).
    bool uncertain(const IdentifySettings& settings) const;
};

/// The settings that decide after `assembly`: the model's choice when the settings ask for it
/// and the assembly tree carries one, else `requested` as given.
IdentifySettings effectiveSettings(const PhasePath& assembly, const IdentifySettings& requested);

struct Decision {
    int state = 0;                   ///< the final identified state
    int assemblyState = 0;           ///< what the assembly tree alone said
    bool uncertain = false;          ///< the assembly path was uncertain
    bool probed = false;             ///< probing results were used
    std::optional<Phase> chosenProbe; ///< the policy's probing path (none for `fused`)
    std::optional<int> probingState; ///< the probing-only result (when probing ran)
    double probability = 0.0;        ///< (calibrated) probability of `state` under the rule that chose it
    StateDistribution distribution{}; ///< P(every state) under that rule (`probability` is one of them)
    ProbePolicy policy = ProbePolicy::WeakestNodeAccuracy; ///< the policy that applied
    PhasePath assembly;
    std::optional<PhasePath> probePx;
    std::optional<PhasePath> probeNx;
};

/// How the tree of `phaseModel` is walked: its search's walk, the sign without a search.
NodeWalk treeWalk(const PhaseModel& phaseModel);
/// Whether `walk` sends a trial at `node` by the side of P = 1/2 of its Platt sigmoid (else by
/// the sign of its decision value): by probability everywhere, or where the node's held-out
/// decisions do not separate its trials (sign-else-probability); never on a sigmoid without slope.
bool walksByProbability(const TreeNode& node, NodeWalk walk);
/// The decision value `decision` measured from the walk's boundary at `node`: > 0 sends the trial
/// to the positive child (NodeVisit::score).
double walkScore(const TreeNode& node, double decision, NodeWalk walk);

/// Walks the tree of `phaseModel` with `curves` (grid points x 6, on the phase's grid).
PhasePath walkTree(const PhaseModel& phaseModel, const Eigen::Ref<const Eigen::MatrixXd>& curves);

/// Resamples `profile` onto the phase's grid (t_span, rate) and walks its tree.
PhasePath identifyPhase(const PhaseModel& phaseModel, const Profile& profile,
                        const std::string& where);

/// Chooses between the two probing paths by the policy (ties: +x). `fused` is not a choice of
/// one path: it is treated as weakest-node-accuracy here.
const PhasePath& chooseProbe(const PhasePath& px, const PhasePath& nx, ProbePolicy policy);

/// The evidence of independent trees combined, counting the class prior once: P(s) proportional
/// to prior(s) x prod_i P_i(s) / prior_i(s) (the first path's prior; each P_i and prior_i clamped
/// at 1e-12, so a state a tree does not hold is neutral for it), normalised over the states any
/// of them holds.
StateDistribution fuseEvidence(const std::vector<const PhasePath*>& paths);

/// The online rules: assembly path; when uncertain and both probing paths are given, the
/// policy's choice replaces it (`fused`: the state best supported by all three paths).
Decision decide(const PhasePath& assembly, const std::optional<PhasePath>& px,
                const std::optional<PhasePath>& nx, const IdentifySettings& settings);

/// Identification of a recorded trial: the assembly phase, and the probing phases when the
/// assembly is uncertain and both the model and the profiles have them.
Decision identifyTrial(const Model& model, const std::map<Phase, Profile>& phases,
                       const IdentifySettings& settings, const std::string& trialId = "");

} // namespace snapid
