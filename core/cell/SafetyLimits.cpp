// SPDX-License-Identifier: Apache-2.0
#include "cell/SafetyLimits.h"

#include "method/MessageCatalogue.h"
#include "method/SettingSpec.h"

#include <stdexcept>

namespace snapid::cell {

SafetyLimits virtualCellSafetyLimits() {
    // Measured on the virtual cell (paper training plan, 131 trials, and validation plan, 85
    // trials, default seeds): peak zeroed |F| 151.3 N (every trial reaches the procedure's 150 N
    // stop), peak |T| 5.58 N m. 200 N and 8 N m leave a margin above both and stay well inside
    // the FT300's range (300 N, 30 N m), so the abort never fires in a normal campaign.
    SafetyLimits s;
    s.abortForce_N = 200.0;
    s.abortTorque_Nm = 8.0;
    return s;
}

namespace {

// The hardware the ranges come from: the FT300's range (300 N, 30 N m, Robotiq datasheet), the
// UR3's reach (500 mm) and tool speed (1 m/s), its slowest joints (180 deg/s; UR3 datasheet).
// Accelerations have no datasheet figure: the bounds are SnapID's.
using S = SafetyLimits;
const std::vector<SafetyLimitSpec> kSpecs = {
    {"workspaceX_mm", "mm", 0, 100, true, false, "a box well inside the UR3's 500 mm reach",
     "target x within this of the nominal start pose: the part stays over the fixture", &S::workspaceX_mm},
    {"workspaceY_mm", "mm", 0, 100, true, false, "a box well inside the UR3's 500 mm reach",
     "target y within this of the nominal start pose: the part stays over the fixture", &S::workspaceY_mm},
    {"workspaceRotation_deg", "deg", 0, 45, true, false, "a tool turn that keeps the part in the gripper's hold",
     "tool rotation from the nominal orientation: no levering of the hooks, no cable wrap", &S::workspaceRotation_deg},
    {"workspaceAbove_mm", "mm", 0, 100, true, false, "a box well inside the UR3's 500 mm reach",
     "height above the start pose: the arm stays near the cell, clear of people and things above", &S::workspaceAbove_mm},
    {"workspaceBelow_mm", "mm", 0, 100, true, false, "a box well inside the UR3's 500 mm reach",
     "depth below the start pose: no pressing through the fixture", &S::workspaceBelow_mm},
    {"maxSpeed_mm_s", "mm/s", 0, 1000, true, false, "the UR3's tool speed, 1 m/s",
     "free moves (at or above the start height): a collision stays gentle", &S::maxSpeed_mm_s},
    {"maxInsertionSpeed_mm_s", "mm/s", 0, 1000, true, false, "the UR3's tool speed, 1 m/s",
     "contact moves (below the start height): the force limit can stop in time", &S::maxInsertionSpeed_mm_s},
    {"maxAccel_mm_s2", "mm/s^2", 0, 2500, true, false, "SnapID's bound for a tool holding a part",
     "linear acceleration: no jerk on the part in the gripper", &S::maxAccel_mm_s2},
    {"maxAngularSpeed_deg_s", "deg/s", 0, 180, true, false, "the UR3's slowest joints, 180 deg/s",
     "angular speed of the tool", &S::maxAngularSpeed_deg_s},
    {"maxAngularAccel_deg_s2", "deg/s^2", 0, 1000, true, false, "SnapID's bound for a tool holding a part",
     "angular acceleration of the tool", &S::maxAngularAccel_deg_s2},
    {"abortForce_N", "N", 0, 300, true, true, "below the FT300's range, 300 N: a saturated reading cannot reach it",
     "|F| abort: stop, back off, wait for the user (part, fixture, sensor)", &S::abortForce_N},
    {"abortTorque_Nm", "N m", 0, 30, true, true, "below the FT300's range, 30 N m: a saturated reading cannot reach it",
     "|T| abort: stop, back off, wait for the user (hooks, gripper)", &S::abortTorque_Nm},
    {"backOff_mm", "mm", 0, 50, true, false, "a short move inside the workspace box",
     "distance of the back-off move up after an abort", &S::backOff_mm},
    {"backOffSpeed_mm_s", "mm/s", 0, 1000, true, false, "the UR3's tool speed, 1 m/s", "speed of the back-off move",
     &S::backOffSpeed_mm_s},
    {"maxRecoveryStepX_mm", "mm", 0, 100, true, false, "a shift inside the workspace box",
     "one recovery shift in x: a wrong identification cannot throw the part far off", &S::maxRecoveryStepX_mm},
    {"maxRecoveryStepTheta_deg", "deg", 0, 45, true, false, "a turn inside the workspace rotation",
     "one recovery shift about z", &S::maxRecoveryStepTheta_deg},
    {"maxRetries", "", 0, 20, false, false, "a bounded number of presses on one part",
     "corrections of one assembly before giving up: no endless pressing", nullptr, &S::maxRetries},
    {"watchdogTimeout_ms", "ms", 20, 1000, false, false,
     "two FT300 frames (10 ms each) at least, one second at most",
     "the newest sensor sample older than this (or the motion heartbeat) stops the arm", &S::watchdogTimeout_ms},
};

NumberRange rangeOf(const SafetyLimitSpec& spec) { return {spec.min, spec.max, spec.minOpen, spec.maxOpen}; }

} // namespace

const std::vector<SafetyLimitSpec>& safetyLimitSpecs() { return kSpecs; }

double safetyLimitValue(const SafetyLimits& limits, const SafetyLimitSpec& spec) {
    return spec.number ? limits.*spec.number : static_cast<double>(limits.*spec.count);
}

void setSafetyLimitValue(SafetyLimits& limits, const SafetyLimitSpec& spec, double value) {
    if (spec.number) limits.*spec.number = value;
    else limits.*spec.count = static_cast<int>(value);
}

std::string safetyLimitRange(const SafetyLimitSpec& spec) { return rangeText(rangeOf(spec), spec.unit); }

std::string safetyLimitProblem(const SafetyLimitSpec& spec, double value) {
    if (rangeOf(spec).contains(value)) return {};
    return formatMessage("json.limitRange", {safetyLimitRange(spec), spec.rangeReason, shortNumberText(value)});
}

void checkSafetyLimits(const SafetyLimits& limits) {
    for (const SafetyLimitSpec& spec : kSpecs) {
        const std::string problem = safetyLimitProblem(spec, safetyLimitValue(limits, spec));
        if (!problem.empty()) throw std::invalid_argument(std::string(spec.key) + ": " + problem);
    }
}

std::vector<SafetyLimitInfo> safetyLimitsTable(const SafetyLimits& s) {
    std::vector<SafetyLimitInfo> table;
    for (const SafetyLimitSpec& spec : kSpecs)
        table.push_back({spec.key, safetyLimitValue(s, spec), spec.unit, spec.protects, safetyLimitRange(spec)});
    return table;
}

} // namespace snapid::cell
