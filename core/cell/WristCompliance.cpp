#include "cell/WristCompliance.h"

#include <Eigen/LU>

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

WristCompliance::Vector6 WristCompliance::solveStep(const ContactResult& contact, double dt,
                                                    const Eigen::Vector3d& toolVelocity,
                                                    const Vector6& velocityGuess) const {
    using Matrix6 = Eigen::Matrix<double, 6, 6>;
    Vector6 f, k, d, q, vTool;
    f << contact.force_N, contact.moment_Nmm;
    for (int i = 0; i < 6; ++i) {
        k[i] = _k[i];
        d[i] = _d[i];
        q[i] = _q[i];
        vTool[i] = i < 3 ? toolVelocity[i] : 0.0;
    }
    // Massless part: 0 = F(q, v) - K q - D dq/dt. Linearly implicit Euler with the contact's
    // Jacobians: F(q + dq, v_new) ~ F(q, v_g) - Kc dq - Cf (v_new - v_g), v_new = v_tool + dq/dt
    // (rotation: dq/dt alone), so
    //   (D + Cf + dt (K + Kc)) dq = dt (F - K q - Cf (v_tool - v_g)).
    // Stiff rim contacts and inclined faces (which couple the push and the feed) stay stable at a
    // millisecond step; with D -> 0 this is a Newton step towards the quasi-static equilibrium.
    // Re-linearising the friction at the new velocity (v_g) and solving again is Newton's method
    // on the implicit friction; the world does that a few times per step.
    const Matrix6& cf = contact.frictionDamping;
    Matrix6 lhs = cf + dt * contact.stiffness;
    lhs.diagonal() += d + dt * k;
    const Vector6 rhs = dt * (f - k.cwiseProduct(q) - cf * (vTool - velocityGuess));
    return lhs.partialPivLu().solve(rhs);
}

WristCompliance::Vector6 WristCompliance::velocityAfter(const Vector6& dq, double dt,
                                                        const Eigen::Vector3d& toolVelocity) const {
    Vector6 v = dq / dt;
    v.head<3>() += toolVelocity;
    return v;
}

WristCompliance::Vector6 WristCompliance::velocity() const {
    Vector6 v;
    v << _partVelocity, _qdot[3], _qdot[4], _qdot[5];
    return v;
}

void WristCompliance::apply(const Vector6& dq, double dt, const Eigen::Vector3d& toolVelocity) {
    for (int i = 0; i < 6; ++i) {
        _q[i] += dq[i];
        _qdot[i] = dq[i] / dt;
    }
    _partVelocity = toolVelocity + Eigen::Vector3d(_qdot[0], _qdot[1], _qdot[2]);
}

void WristCompliance::step(const ContactResult& contact, double dt, const Eigen::Vector3d& toolVelocity) {
    apply(solveStep(contact, dt, toolVelocity, velocity()), dt, toolVelocity);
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
