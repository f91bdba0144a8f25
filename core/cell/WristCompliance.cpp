#include "cell/WristCompliance.h"

#include <cmath>

namespace snapid::cell {

WristCompliance::WristCompliance(const ComplianceSettings& s) : _settings(s) {
    // Rotational values are given per N m; the contact model works in N mm.
    _k = {s.lateralStiffness_N_per_mm, s.lateralStiffness_N_per_mm, s.axialStiffness_N_per_mm,
          s.tiltStiffness_Nm_per_rad * 1000.0, s.tiltStiffness_Nm_per_rad * 1000.0,
          s.yawStiffness_Nm_per_rad * 1000.0};
    _d = {s.lateralDamping_Ns_per_mm, s.lateralDamping_Ns_per_mm, s.axialDamping_Ns_per_mm,
          s.tiltDamping_Nms_per_rad * 1000.0, s.tiltDamping_Nms_per_rad * 1000.0,
          s.yawDamping_Nms_per_rad * 1000.0};
    reset();
}

void WristCompliance::reset() {
    _q.fill(0.0);
    _qdot.fill(0.0);
    _partVelocity.setZero();
}

PartPlacement WristCompliance::placement(const Eigen::Matrix3d& toolRotation,
                                         const Eigen::Vector3d& toolPosition_mm) const {
    // x_tool = X + u + r x (X - c): small rotation r about the centre c, then the tool pose.
    const Eigen::Vector3d u(_q[0], _q[1], _q[2]);
    const Eigen::Vector3d r(_q[3], _q[4], _q[5]);
    Eigen::Matrix3d smallRotation;
    smallRotation << 1.0, -r.z(), r.y(),
                     r.z(), 1.0, -r.x(),
                     -r.y(), r.x(), 1.0;
    PartPlacement p;
    p.rotation = toolRotation * smallRotation;
    p.translation_mm = toolPosition_mm + toolRotation * (u - r.cross(centre_mm()));
    return p;
}

void WristCompliance::step(const ContactResult& contact, double dt, const Eigen::Vector3d& toolVelocity) {
    const double f[6] = {contact.force_N.x(), contact.force_N.y(), contact.force_N.z(),
                         contact.moment_Nmm.x(), contact.moment_Nmm.y(), contact.moment_Nmm.z()};
    // Friction is linearised about the last part velocity: F(v_new) ~ F(v_old) - Cf (v_new - v_old),
    // with v_new = tool velocity + dq/dt. Solving 0 = F - Kc dq - Cf(...) - K(q + dq) - D dq/dt per
    // DOF gives the update below (the diagonal of a Newton step when D -> 0).
    for (int i = 0; i < 6; ++i) {
        const double cf = contact.frictionDamping[i];
        const double vTool = i < 3 ? toolVelocity[i] : 0.0;
        const double vOld = i < 3 ? _partVelocity[i] : _qdot[i];
        const double rhs = dt * (f[i] - _k[i] * _q[i] - cf * (vTool - vOld));
        const double lhs = _d[i] + cf + dt * (_k[i] + contact.stiffness[i]);
        const double dq = rhs / lhs;
        _q[i] += dq;
        _qdot[i] = dq / dt;
    }
    _partVelocity = toolVelocity + Eigen::Vector3d(_qdot[0], _qdot[1], _qdot[2]);
}

void WristCompliance::relax(double dt, const Eigen::Vector3d& toolVelocity) {
    for (int i = 0; i < 6; ++i) {
        if (_q[i] == 0.0 && _qdot[i] == 0.0) continue;
        // D dq/dt = -K q: q decays with time constant D/K.
        const double decay = std::exp(-dt * _k[i] / _d[i]);
        const double qNew = _q[i] * decay;
        _qdot[i] = (qNew - _q[i]) / dt;
        _q[i] = std::abs(qNew) < 1e-12 ? 0.0 : qNew;
        if (_q[i] == 0.0) _qdot[i] = 0.0;
    }
    _partVelocity = toolVelocity + Eigen::Vector3d(_qdot[0], _qdot[1], _qdot[2]);
}

std::array<double, 6> WristCompliance::transmittedWrench() const {
    std::array<double, 6> w{};
    for (int i = 0; i < 6; ++i) w[i] = _k[i] * _q[i] + _d[i] * _qdot[i];
    return w;
}

} // namespace snapid::cell
