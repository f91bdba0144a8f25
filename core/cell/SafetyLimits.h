// SPDX-License-Identifier: Apache-2.0
// The limits of the safety envelope (issue 4 "Safety envelope"): settings with safe defaults, one
// line each on what it protects, shown to the user.
#pragma once

#include <string>
#include <vector>

namespace snapid::cell {

/// Every bound the safety envelope enforces. All distances are in the task frame relative to the
/// nominal start pose (offset zero); z points down, the insertion direction. The defaults are the
/// issue's values for a real cell; virtualCellSafetyLimits() are the virtual cell's.
struct SafetyLimits {
    // Workspace box around the nominal start pose (the target of every move must lie inside).
    double workspaceX_mm = 10.0;        ///< |x - x_start|: the part stays over the fixture's opening area
    double workspaceY_mm = 10.0;        ///< |y - y_start|: likewise across the opening
    double workspaceRotation_deg = 10.0; ///< angle of the tool rotation from the nominal orientation
    double workspaceAbove_mm = 20.0;    ///< how far above the start pose (the reset pose is 10 mm up)
    double workspaceBelow_mm = 10.0;    ///< how far below the start pose (the full insertion is 9.5 mm)

    // Speed and acceleration: refused above these, never capped silently.
    double maxSpeed_mm_s = 50.0;          ///< linear speed of a move that stays at or above the start height
    double maxInsertionSpeed_mm_s = 10.0; ///< linear speed of a move with an end below the start height (contact)
    double maxAccel_mm_s2 = 500.0;        ///< linear acceleration of any move
    double maxAngularSpeed_deg_s = 30.0;  ///< angular speed of any move
    double maxAngularAccel_deg_s2 = 200.0; ///< angular acceleration of any move

    // Force/torque abort: any zeroed reading at or over a limit during a motion stops the arm,
    // backs off and latches "stopped, needs the user".
    double abortForce_N = 60.0;     ///< |F| abort: protects the part, the fixture and the sensor
    double abortTorque_Nm = 3.0;    ///< |T| abort: protects the hooks and the gripper from levering
    double backOff_mm = 2.0;        ///< after an abort the tool moves this far up (-z)
    double backOffSpeed_mm_s = 5.0; ///< speed of that back-off move

    // Recovery.
    double maxRecoveryStepX_mm = 2.0;      ///< |dx| of one recovery shift
    double maxRecoveryStepTheta_deg = 2.0; ///< |dtheta_z| of one recovery shift
    int maxRetries = 3;                    ///< corrections of one assembly before giving up

    // Liveness.
    double watchdogTimeout_ms = 100.0; ///< sensor stream gap (and the motion program's heartbeat) that stops the arm
};

/// The virtual cell's limits: the defaults but the force/torque abort at 200 N / 8 N m. The virtual
/// part's contact is stiffer than a real one: every trial of the paper campaigns presses to the
/// procedure's 150 N force limit (the completion on the seated part, every jam) and reaches up to
/// 5.6 N m, so a 60 N / 3 N m abort would stop every trial. The procedure's own 150 N stop ends
/// those moves first; the abort catches what it does not (an overshoot, a hold while pressed).
SafetyLimits virtualCellSafetyLimits();

/// One limit described once: its field, unit, the range tied to the hardware and what it
/// protects. The default is the SafetyLimits initializer. Readers (cell descriptions, campaign
/// files), the settings views and docs/safety.md use this table.
struct SafetyLimitSpec {
    const char* key;  ///< the SafetyLimits field name, e.g. "abortForce_N"
    const char* unit; ///< "mm", "deg", "mm/s", "N", "N m", "ms", "" (a count)
    double min, max;  ///< the allowed range
    bool minOpen, maxOpen; ///< the bound itself is outside (e.g. abortForce_N < 300)
    const char* rangeReason; ///< why the range, e.g. "below the FT300's range, 300 N"
    const char* protects;    ///< one line: what the limit protects
    double SafetyLimits::*number = nullptr; ///< the field (nullptr: intCount)
    int SafetyLimits::*count = nullptr;
};

/// Every limit, in declaration order.
const std::vector<SafetyLimitSpec>& safetyLimitSpecs();
double safetyLimitValue(const SafetyLimits& limits, const SafetyLimitSpec& spec);
void setSafetyLimitValue(SafetyLimits& limits, const SafetyLimitSpec& spec, double value);
/// "(0, 300) N", "[20, 1000] ms".
std::string safetyLimitRange(const SafetyLimitSpec& spec);
/// Empty when `value` lies in the range, else "must be in (0, 300) N (below the FT300's range,
/// 300 N), got 400".
std::string safetyLimitProblem(const SafetyLimitSpec& spec, double value);
/// Throws std::invalid_argument "abortForce_N: must be in ..." for the first limit out of range.
void checkSafetyLimits(const SafetyLimits& limits);

/// One limit as the user sees it.
struct SafetyLimitInfo {
    std::string key;      ///< the SafetyLimits field name, e.g. "abortForce_N"
    double value = 0.0;
    std::string unit;     ///< "mm", "deg", "mm/s", "N", "N m", "ms", "" (a count)
    std::string protects; ///< one line: what the limit protects
    std::string range;    ///< the allowed range, e.g. "(0, 300) N"
};

/// Every limit of `limits`, in declaration order, for a settings view or `--help`.
std::vector<SafetyLimitInfo> safetyLimitsTable(const SafetyLimits& limits);

} // namespace snapid::cell
