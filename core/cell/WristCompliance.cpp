// SPDX-License-Identifier: Apache-2.0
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
    _slideForce_N = 0.0;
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
                                                    const Vector6& velocityGuess, double* slideForce) const {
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
    if (slideForce) *slideForce = 0.0;
    const double friction = _settings.axialFriction_N;
    if (!(friction > 0.0)) return lhs.partialPivLu().solve(rhs);
    // Coulomb friction s on the axial slide: 0 = F - K q - D dq/dt + s e_z, |s| <= friction.
    // Stuck (dq_z = 0): solve the other five rows, and the z row gives the force s the slide must
    // hold. Within the friction it holds; beyond it the slide moves with s at the limit.
    constexpr int z = 2;
    constexpr int others[5] = {0, 1, 3, 4, 5};
    Eigen::Matrix<double, 5, 5> a;
    Eigen::Matrix<double, 5, 1> b;
    for (int i = 0; i < 5; ++i) {
        b[i] = rhs[others[i]];
        for (int j = 0; j < 5; ++j) a(i, j) = lhs(others[i], others[j]);
    }
    const Eigen::Matrix<double, 5, 1> stuck = a.partialPivLu().solve(b);
    double hold = -rhs[z];
    for (int j = 0; j < 5; ++j) hold += lhs(z, others[j]) * stuck[j];
    hold /= dt;
    if (std::abs(hold) <= friction) {
        Vector6 dq = Vector6::Zero();
        for (int i = 0; i < 5; ++i) dq[others[i]] = stuck[i];
        if (slideForce) *slideForce = hold;
        return dq;
    }
    const double s = std::copysign(friction, hold);
    Vector6 sliding = rhs;
    sliding[z] += dt * s;
    if (slideForce) *slideForce = s;
    return lhs.partialPivLu().solve(sliding);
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

void WristCompliance::apply(const Vector6& dq, double dt, const Eigen::Vector3d& toolVelocity, double slideForce) {
    for (int i = 0; i < 6; ++i) {
        _q[i] += dq[i];
        _qdot[i] = dq[i] / dt;
    }
    _slideForce_N = slideForce;
    _partVelocity = toolVelocity + Eigen::Vector3d(_qdot[0], _qdot[1], _qdot[2]);
}

void WristCompliance::step(const ContactResult& contact, double dt, const Eigen::Vector3d& toolVelocity) {
    double slide = 0.0;
    const Vector6 dq = solveStep(contact, dt, toolVelocity, velocity(), &slide);
    apply(dq, dt, toolVelocity, slide);
}

void WristCompliance::relax(double dt, const Eigen::Vector3d& toolVelocity) {
    if (_q[2] == 0.0 && _qdot[2] == 0.0) _slideForce_N = 0.0;
    for (int i = 0; i < 6; ++i) {
        if (_q[i] == 0.0 && _qdot[i] == 0.0) continue;
        if (i == 2 && _settings.axialFriction_N > 0.0) {
            // The slide relaxes only down to the compression its friction holds, then sticks.
            const double held = _settings.axialFriction_N / _k[i];
            if (std::abs(_q[i]) <= held) {
                _qdot[i] = 0.0;
            } else {
                const double rest = std::copysign(held, _q[i]);
                const double qNew = rest + (_q[i] - rest) * std::exp(-dt * _k[i] / _d[i]);
                _qdot[i] = (qNew - _q[i]) / dt;
                _q[i] = qNew;
            }
            // Massless part out of contact: the slide's friction balances spring and damper.
            _slideForce_N = _k[i] * _q[i] + _d[i] * _qdot[i];
            continue;
        }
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
    w[2] -= _slideForce_N;
    return w;
}

} // namespace snapid::cell
