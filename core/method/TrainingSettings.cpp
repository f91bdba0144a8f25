// SPDX-License-Identifier: Apache-2.0
#include "method/TrainingSettings.h"

#include <initializer_list>

namespace snapid {

std::string_view fpcaMethodKey(FpcaMethod m) {
    return m == FpcaMethod::BSpline ? "bspline" : "discrete";
}
std::string_view fpcaScopeKey(FpcaScope s) { return s == FpcaScope::Node ? "node" : "global"; }
std::string_view selectionKey(Selection s) { return s == Selection::KFold ? "kfold" : "loo"; }

std::string_view searchScopeKey(SearchScope s) { return s == SearchScope::Node ? "node" : "tree"; }
std::string_view searchGuardKey(SearchGuard g) {
    switch (g) {
    case SearchGuard::None: return "none";
    case SearchGuard::OneSe: return "one-se";
    case SearchGuard::OneSeScores: return "one-se-scores";
    case SearchGuard::Separating: break;
    }
    return "separating";
}

std::string_view nodeWalkKey(NodeWalk w) {
    switch (w) {
    case NodeWalk::Sign: return "sign";
    case NodeWalk::Probability: return "probability";
    case NodeWalk::SignElseProbability: break;
    }
    return "sign-else-probability";
}

namespace {

/// The value of `values` whose key is `key`: each key is spelt once, in its Key function.
template <typename E>
std::optional<E> fromKey(std::string_view key, std::initializer_list<E> values, std::string_view (*keyOf)(E)) {
    for (E v : values)
        if (keyOf(v) == key) return v;
    return std::nullopt;
}

} // namespace

std::optional<SearchScope> searchScopeFromKey(std::string_view key) {
    return fromKey(key, {SearchScope::Node, SearchScope::Tree}, searchScopeKey);
}
std::optional<SearchGuard> searchGuardFromKey(std::string_view key) {
    return fromKey(key, {SearchGuard::None, SearchGuard::OneSe, SearchGuard::OneSeScores, SearchGuard::Separating},
                   searchGuardKey);
}
std::optional<NodeWalk> nodeWalkFromKey(std::string_view key) {
    return fromKey(key, {NodeWalk::Sign, NodeWalk::Probability, NodeWalk::SignElseProbability}, nodeWalkKey);
}
std::optional<FpcaMethod> fpcaMethodFromKey(std::string_view key) {
    return fromKey(key, {FpcaMethod::BSpline, FpcaMethod::Discrete}, fpcaMethodKey);
}
std::optional<FpcaScope> fpcaScopeFromKey(std::string_view key) {
    return fromKey(key, {FpcaScope::Node, FpcaScope::Global}, fpcaScopeKey);
}
std::optional<Selection> selectionFromKey(std::string_view key) {
    return fromKey(key, {Selection::KFold, Selection::LeaveOneOut}, selectionKey);
}

} // namespace snapid
