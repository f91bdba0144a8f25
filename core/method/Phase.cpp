// SPDX-License-Identifier: Apache-2.0
#include "method/Phase.h"

namespace snapid {

std::string_view phaseKey(Phase phase) {
    switch (phase) {
    case Phase::Assembly: return "assembly";
    case Phase::ProbePx: return "probe_px";
    case Phase::ProbeNx: return "probe_nx";
    }
    return "assembly";
}

std::optional<Phase> phaseFromKey(std::string_view key) {
    for (Phase p : kAllPhases)
        if (phaseKey(p) == key) return p;
    return std::nullopt;
}

} // namespace snapid
