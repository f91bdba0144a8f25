// SPDX-License-Identifier: Apache-2.0
#include "method/TrainingSettings.h"

namespace snapid {

std::string_view fpcaMethodKey(FpcaMethod m) {
    return m == FpcaMethod::BSpline ? "bspline" : "discrete";
}
std::string_view fpcaScopeKey(FpcaScope s) { return s == FpcaScope::Node ? "node" : "global"; }
std::string_view selectionKey(Selection s) { return s == Selection::KFold ? "kfold" : "loo"; }

std::string_view searchScopeKey(SearchScope s) { return s == SearchScope::Node ? "node" : "tree"; }

std::optional<SearchScope> searchScopeFromKey(std::string_view key) {
    if (key == "node") return SearchScope::Node;
    if (key == "tree") return SearchScope::Tree;
    return std::nullopt;
}

std::optional<FpcaMethod> fpcaMethodFromKey(std::string_view key) {
    if (key == "bspline") return FpcaMethod::BSpline;
    if (key == "discrete") return FpcaMethod::Discrete;
    return std::nullopt;
}
std::optional<FpcaScope> fpcaScopeFromKey(std::string_view key) {
    if (key == "node") return FpcaScope::Node;
    if (key == "global") return FpcaScope::Global;
    return std::nullopt;
}
std::optional<Selection> selectionFromKey(std::string_view key) {
    if (key == "kfold") return Selection::KFold;
    if (key == "loo") return Selection::LeaveOneOut;
    return std::nullopt;
}

} // namespace snapid
