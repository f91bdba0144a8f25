// SPDX-License-Identifier: Apache-2.0
#include "cell/BatchSimulation.h"

#include "cell/CellTrial.h"
#include "cell/VirtualCell.h"

#include "method/Parallel.h"
#include "method/Trainer.h"

namespace snapid::cell {

snapid::Dataset simulatePlan(const std::vector<PlannedTrial>& plan, const std::string& name,
                             const TrialProcedureSettings& procedure, const PartDescription& part,
                             int threads) {
    snapid::Dataset d;
    d.name = name;
    d.created = snapid::utcNowIso8601();
    d.sampleRateHz = 100.0;
    d.frame = "sensor";
    d.trials.resize(plan.size());
    snapid::parallelFor(static_cast<int>(plan.size()), threads, [&](int i) {
        // A fresh cell per trial: building one (two worlds and the envelope) costs far less than
        // the ~11 s of simulated trial, and nothing is shared between workers.
        VirtualCell cell(part);
        const PlannedTrial& p = plan[static_cast<size_t>(i)];
        d.trials[static_cast<size_t>(i)] = runTrial(cell.devices(), p.id, p.offset, p.seed, procedure).trial;
    });
    return d;
}

} // namespace snapid::cell
