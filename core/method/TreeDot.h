// SPDX-License-Identifier: Apache-2.0
// Graphviz DOT text of a model's trees (snapid inspect --dot, the tree editor's export).
#pragma once

#include "method/Model.h"

#include <string>

namespace snapid {

/// One digraph with a cluster per phase; nodes show id, component, both state sets, the LOO
/// eq. (1) accuracy and the sample count; leaves name their state in words.
std::string modelToDot(const Model& model);

} // namespace snapid
