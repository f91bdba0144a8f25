// SPDX-License-Identifier: Apache-2.0
#include "workflows/collection/TaughtStartArm.h"

#include <algorithm>

namespace snapid::studio {

snapid::cell::MoveReport TaughtStartArm::moveToStartPose(const snapid::cell::PoseOffset& offset,
                                                         const snapid::cell::MotionSpeed& speed) {
    snapid::cell::PoseOffset shifted = offset;
    shifted.dx_mm += _shift.dx_mm;
    shifted.dy_mm += _shift.dy_mm;
    snapid::cell::MoveReport report = _arm.moveToStartPose(shifted, speed);
    if (report.end != snapid::cell::MoveEnd::Completed || _shift.dz_mm == 0.0) return report;
    snapid::cell::RelativeMove height;
    height.dz_mm = _shift.dz_mm;
    snapid::cell::MotionSpeed slow = speed;
    slow.speed_mm_s = std::min(speed.speed_mm_s, kHeightSpeed_mm_s);
    const snapid::cell::MoveReport lowered = _arm.moveRelative(height, slow);
    return {lowered.end, report.duration_s + lowered.duration_s};
}

} // namespace snapid::studio
