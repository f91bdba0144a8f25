// SPDX-License-Identifier: Apache-2.0
#include "cell/LinearMove.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace snapid::cell {

TrapezoidalProfile::TrapezoidalProfile(double distance, double vmax, double amax) {
    if (!(distance >= 0.0) || !(vmax > 0.0) || !(amax > 0.0))
        throw std::invalid_argument("trapezoidal profile: distance >= 0, speed > 0 and acceleration > 0 required");
    if (distance == 0.0) return;
    const double tAccel = vmax / amax;
    const double dAccel = 0.5 * amax * tAccel * tAccel;
    if (2.0 * dAccel >= distance) { // triangular: never reaches vmax
        const double t = std::sqrt(distance / amax);
        _segments = {{t, amax}, {t, -amax}};
    } else {
        _segments = {{tAccel, amax}, {(distance - 2.0 * dAccel) / vmax, 0.0}, {tAccel, -amax}};
    }
}

double TrapezoidalProfile::duration() const {
    double d = 0.0;
    for (const auto& s : _segments) d += s.duration;
    return d;
}

double TrapezoidalProfile::position(double t) const {
    double p = 0.0, v = 0.0;
    for (const auto& s : _segments) {
        const double dt = std::min(t, s.duration);
        if (dt <= 0.0) break;
        p += v * dt + 0.5 * s.acceleration * dt * dt;
        v += s.acceleration * dt;
        t -= dt;
    }
    return p;
}

double TrapezoidalProfile::velocity(double t) const {
    double v = 0.0;
    for (const auto& s : _segments) {
        const double dt = std::min(t, s.duration);
        if (dt <= 0.0) break;
        v += s.acceleration * dt;
        t -= dt;
    }
    return std::max(0.0, v);
}

void TrapezoidalProfile::stopAt(double t, double deceleration) {
    if (t >= duration()) return;
    const double v = velocity(t);
    std::vector<Segment> kept;
    double remaining = std::max(0.0, t);
    for (const auto& s : _segments) {
        if (remaining <= 0.0) break;
        const double dt = std::min(remaining, s.duration);
        kept.push_back({dt, s.acceleration});
        remaining -= dt;
    }
    if (v > 0.0) kept.push_back({v / deceleration, -deceleration});
    _segments = std::move(kept);
}

LinearToolMove::LinearToolMove(const TaskPose& from, const TaskPose& to, double speed, double accel,
                               double angularSpeed, double angularAccel)
    : _from(from), _to(to), _delta(to.position_mm - from.position_mm) {
    const Eigen::AngleAxisd turn(Eigen::Matrix3d(from.rotation.transpose() * to.rotation));
    _angle = turn.angle();
    if (_angle > 1e-12) _axis = turn.axis();
    const double length = _delta.norm();
    // Profile on the parameter s in [0, 1]; the bounds of both translation and rotation apply.
    double vs = 1e9, as = 1e9;
    if (length > 1e-12) { vs = std::min(vs, speed / length); as = std::min(as, accel / length); }
    if (_angle > 1e-12) { vs = std::min(vs, angularSpeed / _angle); as = std::min(as, angularAccel / _angle); }
    _pathScale_mm = length;
    _profile = (length > 1e-12 || _angle > 1e-12) ? TrapezoidalProfile(1.0, vs, as) : TrapezoidalProfile();
}

TaskPose LinearToolMove::pose(double t) const {
    const double s = _profile.position(t);
    TaskPose p;
    p.position_mm = _from.position_mm + s * _delta;
    p.rotation = _angle > 1e-12 ? Eigen::Matrix3d(_from.rotation * Eigen::AngleAxisd(s * _angle, _axis).toRotationMatrix())
                                : _from.rotation;
    return p;
}

Eigen::Vector3d LinearToolMove::velocity_mm_s(double t) const { return _profile.velocity(t) * _delta; }

void LinearToolMove::stopAt(double t, double deceleration_mm_s2) {
    // Deceleration on the parameter: tool deceleration per mm of path (rotation-only moves stop at once).
    const double scale = _pathScale_mm > 1e-12 ? _pathScale_mm : 1.0;
    _profile.stopAt(t, deceleration_mm_s2 / scale);
}

} // namespace snapid::cell
