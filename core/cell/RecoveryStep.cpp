// SPDX-License-Identifier: Apache-2.0
#include "cell/RecoveryStep.h"

namespace snapid::cell {

std::string_view recoveryStepKey(RecoveryStepKind kind) {
    switch (kind) {
    case RecoveryStepKind::Reset: return "reset";
    case RecoveryStepKind::Approach: return "approach";
    case RecoveryStepKind::Assembly: return "assembly";
    case RecoveryStepKind::Identify: return "identify";
    case RecoveryStepKind::Probe: return "probe";
    case RecoveryStepKind::Decide: return "decide";
    case RecoveryStepKind::Motion: return "motion";
    case RecoveryStepKind::Outcome: return "outcome";
    }
    return "reset";
}

} // namespace snapid::cell
