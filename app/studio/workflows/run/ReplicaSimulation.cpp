// SPDX-License-Identifier: Apache-2.0
#include "workflows/run/ReplicaSimulation.h"
#include "CoreMessageText.h"

#include "cell/StateRule.h"
#include "cell/VirtualCell.h"
#include "method/State.h"

namespace snapid::studio::run {

snapid::cell::PoseOffset replicaStartOffset(const snapid::cell::PoseOffset& fixtured, int state) {
    if (snapid::cell::offsetDirectionState({fixtured.dx_mm, fixtured.dtheta_z_deg}) == state) return fixtured;
    snapid::cell::PoseOffset offset = fixtured;
    offset.dx_mm = 1.5 * snapid::stateDxSign(state);
    offset.dtheta_z_deg = 1.5 * snapid::stateDthetaSign(state);
    return offset;
}

ReplicaResult simulateOnReplica(const snapid::Model& model, const snapid::cell::IdentifiedInsertion& insertion,
                                const snapid::cell::PoseOffset& offset, std::uint64_t seed,
                                const snapid::cell::RecoveryRunSettings& settings, const std::atomic<bool>& cancel) {
    snapid::cell::VirtualCell replica;
    ReplicaResult result;
    int count = 0;
    const auto subscription = replica.sensor().subscribe([&](const snapid::protocol::SensorSample& s) {
        if (count++ % 3 != 0) return;
        ReplayFrame f;
        f.t_s = s.t_s;
        replica.inspect([&](const snapid::cell::VirtualCellWorld& w) {
            f.q = w.jointAngles();
            f.tcp = w.tcpPose();
            return 0;
        });
        result.frames.push_back(f);
    });
    try {
        const double depth_mm = snapid::cell::plannedInsertedDepth_mm(insertion, settings.recovery);
        snapid::cell::IdentifiedInsertion reached = insertion;
        reached.offset = offset;
        reached.origin = snapid::cell::reachInsertionDepth(replica.devices(), offset, seed, depth_mm, settings, &cancel);
        result.frames.clear();
        result.done = snapid::cell::recoverFrom(replica.devices(), model, reached, settings, {}, &cancel);
    } catch (const std::exception& e) {
        result.error = coreMessageText(e);
        result.done.end = snapid::cell::PlanExecution::End::Stopped;
        result.done.offset = result.done.finalOffset = offset;
    }
    replica.sensor().unsubscribe(subscription);
    return result;
}

} // namespace snapid::studio::run
