// Online identification (method.md): walk the assembly tree, probe when unsure, choose a result.
#pragma once

#include "method/Model.h"
#include "method/Profile.h"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string_view>
#include <vector>

namespace snapid {

enum class ProbePolicy {
    WeakestNodeAccuracy, ///< the English text: the result whose weakest visited node is most accurate
    WeakestNodeScore,    ///< the Japanese draft: the direction whose smallest |score| is largest
};

std::string_view probePolicyKey(ProbePolicy p); ///< "weakest-node-accuracy" | "weakest-node-score"
std::optional<ProbePolicy> probePolicyFromKey(std::string_view key);

struct IdentifySettings {
    double scoreThreshold = 0.2;     ///< |decision value| at or below it is uncertain
    double accuracyThreshold = 0.85; ///< a visited node's LOO eq. (1) at or below it is uncertain
    ProbePolicy policy = ProbePolicy::WeakestNodeAccuracy;
};

/// One visited internal node.
struct NodeVisit {
    int nodeId = 0;
    int component = 0;
    double score = 0.0;        ///< signed SVM decision value; > 0 goes to the positive child
    double probability = 0.0;  ///< Platt P(the side taken | x)
    double accuracy = 0.0;     ///< the node's LOO eq. (1)
    bool positiveSide = false;
    Eigen::VectorXd features;  ///< the fPCA scores the node classified
};

/// The walk of one phase's tree from the root to a leaf.
struct PhasePath {
    Phase phase = Phase::Assembly;
    std::vector<NodeVisit> visits;
    int state = 0;             ///< the leaf's state

    double weakestAccuracy() const;  ///< lowest node accuracy along the path (1 without nodes)
    double weakestAbsScore() const;  ///< smallest |score| along the path
    /// True when some visited node has |score| <= the threshold or accuracy <= the threshold.
    bool uncertain(const IdentifySettings& settings) const;
};

struct Decision {
    int state = 0;                   ///< the final identified state
    int assemblyState = 0;           ///< what the assembly tree alone said
    bool uncertain = false;          ///< the assembly path was uncertain
    bool probed = false;             ///< probing results were used
    std::optional<Phase> chosenProbe;
    std::optional<int> probingState; ///< the chosen probing result (when probing ran)
    PhasePath assembly;
    std::optional<PhasePath> probePx;
    std::optional<PhasePath> probeNx;
};

/// Walks the tree of `phaseModel` with `curves` (grid points x 6, on the phase's grid).
PhasePath walkTree(const PhaseModel& phaseModel, const Eigen::Ref<const Eigen::MatrixXd>& curves);

/// Resamples `profile` onto the phase's grid (t_span, rate) and walks its tree.
PhasePath identifyPhase(const PhaseModel& phaseModel, const Profile& profile,
                        const std::string& where);

/// Chooses between the two probing paths by the policy (ties: +x).
const PhasePath& chooseProbe(const PhasePath& px, const PhasePath& nx, ProbePolicy policy);

/// The online rules: assembly path; when uncertain and both probing paths are given, the
/// policy's choice replaces it.
Decision decide(const PhasePath& assembly, const std::optional<PhasePath>& px,
                const std::optional<PhasePath>& nx, const IdentifySettings& settings);

/// Identification of a recorded trial: the assembly phase, and the probing phases when the
/// assembly is uncertain and both the model and the profiles have them.
Decision identifyTrial(const Model& model, const std::map<Phase, Profile>& phases,
                       const IdentifySettings& settings, const std::string& trialId = "");

} // namespace snapid
