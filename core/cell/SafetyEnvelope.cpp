// SPDX-License-Identifier: Apache-2.0
#include "cell/SafetyEnvelope.h"
#include "method/MessageCatalogue.h"
#include "method/NumberText.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace snapid::cell {

namespace {

// A move counts as a contact move when an end is more than this below the start height: above
// the tolerance of a TCP read back after a move to the start height (UR3 repeatability 0.1 mm).
constexpr double kStartHeightTolerance_mm = 0.05;

double rad(double deg) { return deg * std::numbers::pi / 180.0; }
double deg(double rad) { return rad * 180.0 / std::numbers::pi; }

Eigen::Matrix3d rotationZyx(double x_deg, double y_deg, double z_deg) {
    return (Eigen::AngleAxisd(rad(z_deg), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rad(y_deg), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(rad(x_deg), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

// Refusals are shown, logged and stored: '.' whatever the locale.
std::string number(double v) { return snapid::fixedNumberText(v, 3); }

SafetyVerdict refuse(const std::string& limit, const std::string& what) {
    return {false, snapid::formatMessage("envelope.refused", {limit, what})};
}

// "the <quantity> is V unit, the limit is L unit"
std::string over(const char* quantity, double value, double limit, const char* unit) {
    return snapid::formatMessage("envelope.over", {quantity, number(value), unit, number(limit), unit});
}

void requirePositive(double v, const char* field) {
    if (!(v > 0.0) || !std::isfinite(v))
        throw std::invalid_argument(std::string("safety limits: ") + field + " must be positive and finite (got " + number(v) + ")");
}

bool finitePose(const TaskPose& p) { return p.position_mm.allFinite() && p.rotation.allFinite(); }

} // namespace

SafetyEnvelope::SafetyEnvelope(const SafetyLimits& l, const TaskPose& nominalStart)
    : _limits(l), _nominalStart(nominalStart) {
#define SNAPID_REQUIRE(f) requirePositive(l.f, #f);
    SNAPID_REQUIRE(workspaceX_mm) SNAPID_REQUIRE(workspaceY_mm) SNAPID_REQUIRE(workspaceRotation_deg)
    SNAPID_REQUIRE(workspaceAbove_mm) SNAPID_REQUIRE(workspaceBelow_mm) SNAPID_REQUIRE(maxSpeed_mm_s)
    SNAPID_REQUIRE(maxInsertionSpeed_mm_s) SNAPID_REQUIRE(maxAccel_mm_s2) SNAPID_REQUIRE(maxAngularSpeed_deg_s)
    SNAPID_REQUIRE(maxAngularAccel_deg_s2) SNAPID_REQUIRE(abortForce_N) SNAPID_REQUIRE(abortTorque_Nm)
    SNAPID_REQUIRE(backOff_mm) SNAPID_REQUIRE(backOffSpeed_mm_s) SNAPID_REQUIRE(maxRecoveryStepX_mm)
    SNAPID_REQUIRE(maxRecoveryStepTheta_deg) SNAPID_REQUIRE(watchdogTimeout_ms)
#undef SNAPID_REQUIRE
    if (l.maxRetries < 0)
        throw std::invalid_argument("safety limits: maxRetries must not be negative (got " + std::to_string(l.maxRetries) + ")");
    if (!finitePose(nominalStart)) throw std::invalid_argument("safety envelope: the nominal start pose is not finite");
}

TaskPose SafetyEnvelope::startPoseTarget(const PoseOffset& o) const {
    TaskPose p;
    p.rotation = rotationZyx(o.dtheta_x_deg, o.dtheta_y_deg, o.dtheta_z_deg) * _nominalStart.rotation;
    p.position_mm = _nominalStart.position_mm + _nominalStart.rotation * Eigen::Vector3d(o.dx_mm, o.dy_mm, 0.0);
    return p;
}

TaskPose SafetyEnvelope::relativeTarget(const TaskPose& from, const RelativeMove& d) {
    TaskPose p = from;
    p.position_mm += Eigen::Vector3d(d.dx_mm, d.dy_mm, d.dz_mm);
    if (d.dtheta_x_deg != 0.0 || d.dtheta_y_deg != 0.0 || d.dtheta_z_deg != 0.0)
        p.rotation = rotationZyx(d.dtheta_x_deg, d.dtheta_y_deg, d.dtheta_z_deg) * from.rotation;
    return p;
}

SafetyVerdict SafetyEnvelope::check(const MoveRequest& m) const {
    const SafetyLimits& l = _limits;
    if (!finitePose(m.to) || !finitePose(m.from)) return refuse("workspace", "the move's pose is not finite");

    // The workspace box, in the task frame relative to the nominal start pose (z down).
    const Eigen::Vector3d d = m.to.position_mm - _nominalStart.position_mm;
    if (std::abs(d.x()) > l.workspaceX_mm)
        return refuse("workspaceX_mm", over("target x from the nominal start pose", std::abs(d.x()), l.workspaceX_mm, "mm"));
    if (std::abs(d.y()) > l.workspaceY_mm)
        return refuse("workspaceY_mm", over("target y from the nominal start pose", std::abs(d.y()), l.workspaceY_mm, "mm"));
    if (-d.z() > l.workspaceAbove_mm)
        return refuse("workspaceAbove_mm", over("target height above the start pose", -d.z(), l.workspaceAbove_mm, "mm"));
    if (d.z() > l.workspaceBelow_mm)
        return refuse("workspaceBelow_mm", over("target depth below the start pose", d.z(), l.workspaceBelow_mm, "mm"));
    const double rotation_deg = deg(Eigen::AngleAxisd(_nominalStart.rotation.transpose() * m.to.rotation).angle());
    if (rotation_deg > l.workspaceRotation_deg)
        return refuse("workspaceRotation_deg",
                      over("target rotation from the nominal orientation", rotation_deg, l.workspaceRotation_deg, "deg"));

    // Speeds: refused, never capped. A contact move is one with an end below the start height.
    const MotionSpeed& s = m.speed;
    if (!(s.speed_mm_s > 0.0) || !(s.accel_mm_s2 > 0.0) || !(s.angularSpeed_deg_s > 0.0) || !(s.angularAccel_deg_s2 > 0.0) ||
        !std::isfinite(s.speed_mm_s) || !std::isfinite(s.accel_mm_s2) || !std::isfinite(s.angularSpeed_deg_s) ||
        !std::isfinite(s.angularAccel_deg_s2))
        return refuse("speed", "speeds and accelerations must be positive and finite (got " + number(s.speed_mm_s) + " mm/s, " +
                                   number(s.accel_mm_s2) + " mm/s^2, " + number(s.angularSpeed_deg_s) + " deg/s, " +
                                   number(s.angularAccel_deg_s2) + " deg/s^2)");
    // A contact move ends below the start height, or starts below it and does more than retreat
    // straight up. A pure -z retreat out of the fixture is a free move.
    const bool contact = belowStartHeight(m.to) || movesSidewaysBelowTheStartHeight(m.from, m.to);
    if (contact && s.speed_mm_s > l.maxInsertionSpeed_mm_s)
        return refuse("maxInsertionSpeed_mm_s",
                      over("linear speed of a move below the start height", s.speed_mm_s, l.maxInsertionSpeed_mm_s, "mm/s"));
    if (!contact && s.speed_mm_s > l.maxSpeed_mm_s)
        return refuse("maxSpeed_mm_s", over("linear speed", s.speed_mm_s, l.maxSpeed_mm_s, "mm/s"));
    if (s.accel_mm_s2 > l.maxAccel_mm_s2)
        return refuse("maxAccel_mm_s2", over("linear acceleration", s.accel_mm_s2, l.maxAccel_mm_s2, "mm/s^2"));
    if (s.angularSpeed_deg_s > l.maxAngularSpeed_deg_s)
        return refuse("maxAngularSpeed_deg_s", over("angular speed", s.angularSpeed_deg_s, l.maxAngularSpeed_deg_s, "deg/s"));
    if (s.angularAccel_deg_s2 > l.maxAngularAccel_deg_s2)
        return refuse("maxAngularAccel_deg_s2",
                      over("angular acceleration", s.angularAccel_deg_s2, l.maxAngularAccel_deg_s2, "deg/s^2"));
    return {};
}

bool SafetyEnvelope::belowStartHeight(const TaskPose& p) const {
    return p.position_mm.z() - _nominalStart.position_mm.z() > kStartHeightTolerance_mm;
}

bool SafetyEnvelope::movesSidewaysBelowTheStartHeight(const TaskPose& from, const TaskPose& to) const {
    const Eigen::Vector3d step = to.position_mm - from.position_mm;
    const bool straightUp = std::hypot(step.x(), step.y()) <= kStartHeightTolerance_mm && step.z() <= 0.0 &&
                            Eigen::AngleAxisd(from.rotation.transpose() * to.rotation).angle() <= rad(0.01);
    return belowStartHeight(from) && !straightUp;
}

SafetyVerdict SafetyEnvelope::checkRecoveryStep(const snapid::MotionStep& step) const {
    if (!(std::abs(step.dx_mm) <= _limits.maxRecoveryStepX_mm))
        return refuse("maxRecoveryStepX_mm", "the recovery step '" + step.description + "': " +
                                                 over("|dx|", std::abs(step.dx_mm), _limits.maxRecoveryStepX_mm, "mm"));
    if (!(std::abs(step.dthetaZ_deg) <= _limits.maxRecoveryStepTheta_deg))
        return refuse("maxRecoveryStepTheta_deg",
                      "the recovery step '" + step.description + "': " +
                          over("|dtheta_z|", std::abs(step.dthetaZ_deg), _limits.maxRecoveryStepTheta_deg, "deg"));
    return {};
}

SafetyVerdict SafetyEnvelope::checkRetries(int retries) const {
    if (retries > _limits.maxRetries)
        return refuse("maxRetries", "the recovery asks for " + std::to_string(retries) + " retries, the limit is " +
                                        std::to_string(_limits.maxRetries));
    return {};
}

} // namespace snapid::cell
