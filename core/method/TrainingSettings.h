// SPDX-License-Identifier: Apache-2.0
// Every setting of model training (method.md): t_span, fPCA form and scope, selection, SVM.
#pragma once

#include "method/Fpca.h"
#include "method/Svm.h"

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace snapid {

enum class FpcaScope {
    Node,   ///< fPCA fitted on the curves of the node's own states (Algorithm 1 as written)
    Global, ///< one fit per phase and component
};

enum class Selection {
    KFold,       ///< split selection by stratified k-fold (fast)
    LeaveOneOut, ///< split selection by leave-one-out (the paper's, slow)
};

enum class SearchScope {
    Node, ///< each node chooses its own p, C and gamma
    Tree, ///< one p, C and gamma for the whole tree of a phase
};

/// How the per-tree search guards against its own selection noise (method.md, "Self-calibrating
/// training"): the best of 48 points on one fold split can win by fold noise alone.
enum class SearchGuard {
    None,        ///< the point with the best per-tree score
    OneSe,       ///< the simplest point within one standard error of the best (Breiman's rule)
    OneSeScores, ///< the fewest scores p whose best point is within one standard error of the best
    Separating,  ///< the best point among those whose held-out decisions separate at most nodes
};

/// Which child a walk takes at a node (method.md, "Online identification"). The search scores a
/// split by its Platt probabilities (eq. (1)); a sigmoid fitted to held-out decisions of one sign
/// can still rank the trials well, and a walk by that sign then sends every trial to one side.
enum class NodeWalk {
    Sign,        ///< decision value > 0: the positive child (the paper's; every --no-search model)
    Probability, ///< P(positive) > 0.5 through the node's Platt sigmoid (libsvm's svm_predict with -b 1)
    /// The sign where the node's leave-one-out decisions separate its trials (hard balanced
    /// accuracy above 1/2), the probability where they do not.
    SignElseProbability,
};

/// The settings of one node classifier that the search chooses.
struct ClassifierSetting {
    int components = 2; ///< p: fPCA scores
    double C = 1.0;
    double gamma = 0.5;
};

struct TrainingSettings {
    double tSpanSeconds = 2.0;                    ///< assembly profile cut-off
    std::optional<double> probeTSpanSeconds;      ///< default: the shortest probing phase
    double rateHz = 100.0;                        ///< resampling grid
    FpcaSettings fpca;
    FpcaScope scope = FpcaScope::Node;
    Selection selection = Selection::KFold;
    int folds = 5;
    uint64_t seed = 1;                            ///< folds and Platt's sigmoid
    SvmSettings svm;
    int keptCandidates = 24;                      ///< ranked candidate splits stored per node
    /// Self-calibration (method.md, "Self-calibrating training"): choose SVM C/gamma, the
    /// number of fPCA scores and the identification thresholds/policy by cross-validation
    /// inside the training set. false (`--no-search`) keeps the fixed settings above exactly.
    bool search = true;
    SearchScope searchScope = SearchScope::Tree; ///< per tree: measured better (method.md)
    /// The search's grid of p (fPCA scores); C and gamma come from svm.gridC and svm.gridGamma.
    std::vector<int> searchComponents{1, 2, 3};
    int searchCandidates = 3;                     ///< best-ranked splits a node searches over
    SearchGuard searchGuard = SearchGuard::None;  ///< per tree: how the tree's point is chosen
    int searchFoldRepeats = 1;                    ///< fold splits the search's scores average over
    NodeWalk walk = NodeWalk::SignElseProbability; ///< with the search: how its trees are walked (measured: method.md 14.4)
};

std::string_view fpcaMethodKey(FpcaMethod m);   ///< "bspline" | "discrete"
std::string_view fpcaScopeKey(FpcaScope s);     ///< "node" | "global"
std::string_view selectionKey(Selection s);     ///< "kfold" | "loo"
std::string_view searchScopeKey(SearchScope s); ///< "node" | "tree"
std::optional<SearchScope> searchScopeFromKey(std::string_view key);
std::string_view searchGuardKey(SearchGuard g); ///< "none" | "one-se" | "one-se-scores" | "separating"
std::optional<SearchGuard> searchGuardFromKey(std::string_view key);
std::string_view nodeWalkKey(NodeWalk w);       ///< "sign" | "probability" | "sign-else-probability"
std::optional<NodeWalk> nodeWalkFromKey(std::string_view key);
std::optional<FpcaMethod> fpcaMethodFromKey(std::string_view key);
std::optional<FpcaScope> fpcaScopeFromKey(std::string_view key);
std::optional<Selection> selectionFromKey(std::string_view key);

} // namespace snapid
