#include "cell/BatchSimulation.h"

#include "method/Parallel.h"
#include "method/Trainer.h"

#include <memory>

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
        thread_local std::unique_ptr<VirtualCellWorld> world;
        thread_local const PartDescription* worldPart = nullptr;
        if (!world || worldPart != &part) {
            world = std::make_unique<VirtualCellWorld>(part);
            worldPart = &part;
        }
        const PlannedTrial& p = plan[static_cast<size_t>(i)];
        d.trials[static_cast<size_t>(i)] = runSnapTrial(*world, p.id, p.offset, p.seed, procedure).trial;
    });
    return d;
}

} // namespace snapid::cell
