// SPDX-License-Identifier: Apache-2.0
// Simulating a real cell's plan on a replica: a fast virtual cell of its own brought to the run's
// decision depth, the recovery loop carried out there (the plan, then the insertions identified
// again with the run's model), and the arm's path kept as frames to replay.
#pragma once

#include "cell/RecoveryRunner.h"
#include "cell/TaskFrame.h"
#include "method/RecoveryPlanner.h"

#include <QString>

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

namespace snapid::studio::run {

/// The arm and the part at one instant of a replica's motion.
struct ReplayFrame {
    double t_s = 0.0;
    std::array<double, 6> q{};
    snapid::cell::TaskPose tcp;
};

struct ReplicaResult {
    snapid::cell::RecoveryRun done;
    std::vector<ReplayFrame> frames; ///< the plan's motion (every third sample)
    QString error;                   ///< why the replica failed (done ends as Stopped then)
};

/// The offset the replica starts from: the offset as fixtured when it lies in `state`'s direction
/// (offsetDirectionState), else 1.5 mm / 1.5° in that direction: a plan cannot be judged on a
/// replica in another state.
snapid::cell::PoseOffset replicaStartOffset(const snapid::cell::PoseOffset& fixtured, int state);

/// Brings a new virtual cell from `offset` (seeded) to `insertion`'s planned depth and runs the
/// recovery loop from `insertion`'s decision there with `model`. Blocking; `cancel` ends it.
ReplicaResult simulateOnReplica(const snapid::Model& model, const snapid::cell::IdentifiedInsertion& insertion,
                                const snapid::cell::PoseOffset& offset, std::uint64_t seed,
                                const snapid::cell::RecoveryRunSettings& settings, const std::atomic<bool>& cancel);

} // namespace snapid::studio::run
