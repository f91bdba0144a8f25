// Simulates a whole plan on the virtual cell in memory, in parallel, for batch work (demo, tests).
#pragma once

#include "cell/PaperCampaigns.h"
#include "cell/TrialProcedure.h"

#include "method/Dataset.h"

namespace snapid::cell {

/// One virtual cell per worker thread; every trial follows from its own seed, so the dataset is
/// the same for any thread count. Trials are in plan order.
snapid::Dataset simulatePlan(const std::vector<PlannedTrial>& plan, const std::string& name,
                             const TrialProcedureSettings& procedure = {},
                             const PartDescription& part = PartDescription::fourHookBox(),
                             int threads = 0);

} // namespace snapid::cell
