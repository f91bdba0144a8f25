// SPDX-License-Identifier: Apache-2.0
#include "cell/CantileverSnapFit.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace snapid::cell {

// Bayer's design guide (Snap-Fit Joints for Plastics), deflection force: P = E b (h/L)^3 y / 4, so the arm is a spring of k = E b h^3/(4 L^3).
double cantileverStiffness_N_per_mm(double modulus_MPa, double width_mm, double thickness_mm,
                                    double length_mm) {
    return modulus_MPa * width_mm * thickness_mm * thickness_mm * thickness_mm /
           (4.0 * length_mm * length_mm * length_mm);
}

// §1.2: y = 0.67 eps L^2 / h, i.e. eps = 1.5 h y / L^2 for a constant section.
double cantileverRootStrain(double thickness_mm, double deflection_mm, double length_mm) {
    return 1.5 * thickness_mm * deflection_mm / (length_mm * length_mm);
}

// §1.4: W = P (mu + tan a)/(1 - mu tan a) = P tan(a + rho); self-locking when mu tan a >= 1.
double matingForceRatio(double friction, double angle_deg) {
    const double t = std::tan(angle_deg * std::numbers::pi / 180.0);
    const double den = 1.0 - friction * t;
    if (den <= 0.0) return std::numeric_limits<double>::infinity();
    return (friction + t) / den;
}

double separationForceRatio(double friction, double returnAngle_deg) {
    return matingForceRatio(friction, returnAngle_deg);
}

// The same quasi-static wedge balance as §1.4, written for any face and sliding direction: the
// contact normal N pushes the hook inward (and up for a resisting face, down for the return face);
// friction mu N acts along the face against the sliding. Eliminating N between the lateral
// component (the arm force P) and the axial one gives the ratio below; facing = slide = +1 is
// exactly (mu + tan a)/(1 - mu tan a).
double axialForceRatio(double friction, double angle_rad, int facing, double slide,
                       double* denominator) {
    const double s = std::sin(angle_rad);
    const double c = std::cos(angle_rad);
    const double den = c - friction * slide * facing * s;
    if (denominator) *denominator = den;
    return (facing * s + friction * slide * c) / den;
}

} // namespace snapid::cell
