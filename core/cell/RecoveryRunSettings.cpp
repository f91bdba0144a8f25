// SPDX-License-Identifier: Apache-2.0
#include "cell/RecoveryRunSettings.h"

namespace snapid::cell {

snapid::RecoverySettings cellRecoverySettings(const TrialProcedureSettings& procedure) {
    snapid::RecoverySettings s;
    s.insertionDepth_mm = procedure.assemblyTravel_mm + procedure.completionTravel_mm;
    s.insertionSpeed_mm_s = procedure.assemblySpeed_mm_s;
    return s;
}

} // namespace snapid::cell
