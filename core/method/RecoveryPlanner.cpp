// SPDX-License-Identifier: Apache-2.0
#include "method/RecoveryPlanner.h"
#include "method/NumberText.h"

#include "method/State.h"

#include <cstdio>
#include <stdexcept>

namespace snapid {

std::string_view motionKindKey(MotionKind k) {
    switch (k) {
    case MotionKind::Continue: return "continue";
    case MotionKind::Retreat: return "retreat";
    case MotionKind::Shift: return "shift";
    case MotionKind::Insert: return "insert";
    }
    return "continue";
}

namespace {

// Plan steps are shown, logged and stored in run records: '.' whatever the locale.
std::string format(const char* fmt, double a, double b = 0.0) { return formatNumbers(fmt, a, b); }

void check(bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("recovery settings: " + what);
}

} // namespace

MotionPlan planRecovery(int state, double insertedDepth_mm, const RecoverySettings& s) {
    if (!isValidState(state)) throw std::invalid_argument("recovery: state " + std::to_string(state) + " is not 1..9");
    check(s.insertionDepth_mm > 0, "insertion depth must be positive");
    check(insertedDepth_mm >= 0 && insertedDepth_mm <= s.insertionDepth_mm,
          "inserted depth must lie in [0, insertion depth]");
    check(s.stepX_mm >= 0 && s.stepX_mm <= s.maxStepX_mm, "x step exceeds its bound");
    check(s.stepThetaZ_deg >= 0 && s.stepThetaZ_deg <= s.maxStepThetaZ_deg, "rotation step exceeds its bound");
    check(s.approachSpeed_mm_s > 0 && s.insertionSpeed_mm_s > 0, "speeds must be positive");

    MotionPlan plan;
    plan.state = state;
    if (state == kSuccessState) {
        const double rest = s.insertionDepth_mm - insertedDepth_mm;
        plan.steps.push_back({MotionKind::Continue, 0, 0, rest, 0, s.insertionSpeed_mm_s,
                              format("continue the insertion %.2f mm in +z", rest)});
        return plan;
    }
    // The paper: back off to the start height, move a fixed small step opposite to the
    // identified offset, insert again (section 3.5).
    plan.steps.push_back({MotionKind::Retreat, 0, 0, -insertedDepth_mm, 0, s.approachSpeed_mm_s,
                          format("back off %.2f mm in -z to the start height", insertedDepth_mm)});
    const double dx = -stateDxSign(state) * s.stepX_mm;
    const double dth = -stateDthetaSign(state) * s.stepThetaZ_deg;
    std::string what;
    if (dx != 0) what += format("%+.2f mm in x", dx);
    if (dth != 0) what += (what.empty() ? "" : ", ") + format("%+.2f° about z", dth);
    plan.steps.push_back({MotionKind::Shift, dx, 0, 0, dth, s.approachSpeed_mm_s, "correct the offset: " + what});
    plan.steps.push_back({MotionKind::Insert, 0, 0, s.insertionDepth_mm, 0, s.insertionSpeed_mm_s,
                          format("insert again %.2f mm in +z", s.insertionDepth_mm)});
    return plan;
}

} // namespace snapid
