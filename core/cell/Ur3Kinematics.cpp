// SPDX-License-Identifier: Apache-2.0
#include "cell/Ur3Kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace snapid::cell {

namespace {
constexpr double kPi = std::numbers::pi;

double wrapToPi(double a) {
    a = std::fmod(a + kPi, 2.0 * kPi);
    if (a < 0.0) a += 2.0 * kPi;
    return a - kPi;
}
} // namespace

bool JointLimits::contains(const JointAngles& q) const {
    for (int i = 0; i < 6; ++i)
        if (q[i] < lower[i] - 1e-12 || q[i] > upper[i] + 1e-12) return false;
    return true;
}

Ur3Kinematics::Ur3Kinematics(const Ur3DhParameters& dh, const JointLimits& limits) : _dh(dh), _limits(limits) {}

// Standard DH: A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha).
Eigen::Matrix4d Ur3Kinematics::link(int i, double theta) const {
    const double ct = std::cos(theta), st = std::sin(theta);
    const double ca = std::cos(_dh.alpha_rad[i]), sa = std::sin(_dh.alpha_rad[i]);
    Eigen::Matrix4d a;
    a << ct, -st * ca, st * sa, _dh.a_m[i] * ct,
         st, ct * ca, -ct * sa, _dh.a_m[i] * st,
         0.0, sa, ca, _dh.d_m[i],
         0.0, 0.0, 0.0, 1.0;
    return a;
}

Eigen::Isometry3d Ur3Kinematics::forward(const JointAngles& q) const {
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    for (int i = 0; i < 6; ++i) t = t * link(i, q[i]);
    Eigen::Isometry3d out;
    out.matrix() = t;
    return out;
}

// Closed form for the UR geometry (joints 2-4 parallel). With the flange axes X, Y, Z and
// position p in the base frame, the z axis of frame 1, (s1, -c1, 0), sees only joints 1, 5, 6:
//   s1 px5 - c1 py5 = d4          (p5 = p - d6 Z, the wrist-2 origin)     -> q1 (2 branches)
//   s1 Zx - c1 Zy = cos q5                                                -> q5 (2 branches)
//   s1 Xx - c1 Xy = sin q5 cos q6,  s1 Yx - c1 Yy = -sin q5 sin q6        -> q6
// Then T14 = A1^-1 T A6^-1 A5^-1 is a planar 2-link chain (a2, a3) plus the sum q2+q3+q4
// -> q3 (2 branches), q2, q4. (Derived from the DH table; the tests check FK(IK(T)) = T.)
std::vector<JointAngles> Ur3Kinematics::inverseAll(const Eigen::Isometry3d& flange, double q6Hint) const {
    std::vector<JointAngles> out;
    const Eigen::Matrix4d t = flange.matrix();
    const Eigen::Vector3d X = t.block<3, 1>(0, 0), Y = t.block<3, 1>(0, 1), Z = t.block<3, 1>(0, 2);
    const Eigen::Vector3d p = t.block<3, 1>(0, 3);
    const double d4 = _dh.d_m[3], d6 = _dh.d_m[5];
    const double a2 = _dh.a_m[1], a3 = _dh.a_m[2];

    const Eigen::Vector3d p5 = p - d6 * Z;
    const double r = std::hypot(p5.x(), p5.y());
    if (r < std::abs(d4)) return out;
    const double psi = std::atan2(p5.y(), p5.x());
    const double phi = std::asin(d4 / r);
    const double q1s[2] = {psi + phi, psi + kPi - phi};

    for (double q1 : q1s) {
        const double s1 = std::sin(q1), c1 = std::cos(q1);
        const double c5 = std::clamp((s1 * p.x() - c1 * p.y() - d4) / d6, -1.0, 1.0);
        const double q5base = std::acos(c5);
        for (double q5 : {q5base, -q5base}) {
            const double s5 = std::sin(q5);
            double q6 = q6Hint;
            if (std::abs(s5) > 1e-9)
                q6 = std::atan2(-(s1 * Y.x() - c1 * Y.y()) / s5, (s1 * X.x() - c1 * X.y()) / s5);
            const Eigen::Matrix4d t14 = link(0, q1).inverse() * t * link(5, q6).inverse() * link(4, q5).inverse();
            // A2 A3 A4 = [Rz(q234) Rx(pi/2), (a2 c2 + a3 c23, a2 s2 + a3 s23, d4)]
            const double px = t14(0, 3), py = t14(1, 3);
            const double c3 = (px * px + py * py - a2 * a2 - a3 * a3) / (2.0 * a2 * a3);
            if (c3 < -1.0 - 1e-9 || c3 > 1.0 + 1e-9) continue;
            const double q3base = std::acos(std::clamp(c3, -1.0, 1.0));
            for (double q3 : {q3base, -q3base}) {
                const double q2 = std::atan2(py, px) - std::atan2(a3 * std::sin(q3), a2 + a3 * std::cos(q3));
                const double q234 = std::atan2(t14(1, 0), t14(0, 0));
                const double q4 = q234 - q2 - q3;
                out.push_back({wrapToPi(q1), wrapToPi(q2), wrapToPi(q3), wrapToPi(q4), wrapToPi(q5), wrapToPi(q6)});
            }
        }
    }
    return out;
}

std::optional<JointAngles> Ur3Kinematics::inverseNearest(const Eigen::Isometry3d& flange,
                                                         const JointAngles& current) const {
    std::optional<JointAngles> best;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (JointAngles q : inverseAll(flange, current[5])) {
        for (int i = 0; i < 6; ++i) {
            // Whole turns towards the current value, then back inside the limits if needed.
            q[i] += 2.0 * kPi * std::round((current[i] - q[i]) / (2.0 * kPi));
            while (q[i] > _limits.upper[i]) q[i] -= 2.0 * kPi;
            while (q[i] < _limits.lower[i]) q[i] += 2.0 * kPi;
        }
        if (!_limits.contains(q)) continue;
        double distance = 0.0;
        for (int i = 0; i < 6; ++i) distance += (q[i] - current[i]) * (q[i] - current[i]);
        if (distance < bestDistance) {
            bestDistance = distance;
            best = q;
        }
    }
    return best;
}

} // namespace snapid::cell
