// SPDX-License-Identifier: Apache-2.0
// Simulates a whole plan on the virtual cell in memory, in parallel, for batch work (demo, tests).
#pragma once

#include "cell/PaperCampaigns.h"
#include "cell/PartDescription.h"
#include "cell/TrialProcedure.h"

#include "method/Dataset.h"

#include <string>
#include <vector>

namespace snapid::cell {

/// One VirtualCell per worker thread, each trial run by runTrial (CellTrial.h) on the cell's
/// devices (behind the safety envelope, as a campaign). Every trial follows from its own seed
/// (resetPart restarts the cell's clock), so the dataset is the same for any thread count and
/// equals what runCampaign writes for the same plan. Trials are in plan order.
snapid::Dataset simulatePlan(const std::vector<PlannedTrial>& plan, const std::string& name,
                             const TrialProcedureSettings& procedure = {},
                             const PartDescription& part = PartDescription::fourHookBox(),
                             int threads = 0);

} // namespace snapid::cell
