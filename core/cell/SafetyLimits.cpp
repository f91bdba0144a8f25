#include "cell/SafetyLimits.h"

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

std::vector<SafetyLimitInfo> safetyLimitsTable(const SafetyLimits& s) {
    return {
        {"workspaceX_mm", s.workspaceX_mm, "mm", "target x within this of the nominal start pose: the part stays over the fixture"},
        {"workspaceY_mm", s.workspaceY_mm, "mm", "target y within this of the nominal start pose: the part stays over the fixture"},
        {"workspaceRotation_deg", s.workspaceRotation_deg, "deg", "tool rotation from the nominal orientation: no levering of the hooks, no cable wrap"},
        {"workspaceAbove_mm", s.workspaceAbove_mm, "mm", "height above the start pose: the arm stays near the cell, clear of people and things above"},
        {"workspaceBelow_mm", s.workspaceBelow_mm, "mm", "depth below the start pose: no pressing through the fixture"},
        {"maxSpeed_mm_s", s.maxSpeed_mm_s, "mm/s", "free moves (at or above the start height): a collision stays gentle"},
        {"maxInsertionSpeed_mm_s", s.maxInsertionSpeed_mm_s, "mm/s", "contact moves (below the start height): the force limit can stop in time"},
        {"maxAccel_mm_s2", s.maxAccel_mm_s2, "mm/s^2", "linear acceleration: no jerk on the part in the gripper"},
        {"maxAngularSpeed_deg_s", s.maxAngularSpeed_deg_s, "deg/s", "angular speed of the tool"},
        {"maxAngularAccel_deg_s2", s.maxAngularAccel_deg_s2, "deg/s^2", "angular acceleration of the tool"},
        {"abortForce_N", s.abortForce_N, "N", "|F| abort: stop, back off, wait for the user (part, fixture, sensor)"},
        {"abortTorque_Nm", s.abortTorque_Nm, "N m", "|T| abort: stop, back off, wait for the user (hooks, gripper)"},
        {"backOff_mm", s.backOff_mm, "mm", "distance of the back-off move up after an abort"},
        {"backOffSpeed_mm_s", s.backOffSpeed_mm_s, "mm/s", "speed of the back-off move"},
        {"maxRecoveryStepX_mm", s.maxRecoveryStepX_mm, "mm", "one recovery shift in x: a wrong identification cannot throw the part far off"},
        {"maxRecoveryStepTheta_deg", s.maxRecoveryStepTheta_deg, "deg", "one recovery shift about z"},
        {"maxRetries", static_cast<double>(s.maxRetries), "", "corrections of one assembly before giving up: no endless pressing"},
        {"watchdogTimeout_ms", s.watchdogTimeout_ms, "ms", "a gap in the sensor stream (or the motion heartbeat) this long stops the arm"},
    };
}

} // namespace snapid::cell
