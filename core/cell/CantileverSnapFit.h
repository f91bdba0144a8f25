// SPDX-License-Identifier: Apache-2.0
// Cantilever snap-fit design equations (Bayer/Covestro): arm stiffness, strain, mating force.
#pragma once

namespace snapid::cell {

/// Stiffness of a uniform rectangular cantilever at its tip, k = E b h^3 / (4 L^3), in N/mm
/// (E in N/mm^2 = MPa, lengths in mm).
double cantileverStiffness_N_per_mm(double modulus_MPa, double width_mm, double thickness_mm,
                                    double length_mm);

/// Outer-fibre strain at the root for a tip deflection y: eps = 1.5 h y / L^2 (dimensionless).
double cantileverRootStrain(double thickness_mm, double deflection_mm, double length_mm);

/// Ratio W/P of axial mating force to transverse deflection force on a face inclined at
/// `angle_deg` from the insertion axis: (mu + tan a) / (1 - mu tan a). Returns +infinity when the
/// face self-locks (mu tan a >= 1).
double matingForceRatio(double friction, double angle_deg);

/// Ratio W'/P for pulling out over the return face (same formula with the return angle).
double separationForceRatio(double friction, double returnAngle_deg);

/// Axial force ratio for a contact face at `angle_rad` from the insertion axis.
/// `facing` is +1 when the face resists insertion (entrance ramp, chamfer) and -1 when it pulls the
/// part in (the return face sliding past the latch lip). `slide` in [-1, 1] is the sign of the
/// part's axial sliding (+1 inserting, -1 withdrawing, 0 at rest); friction opposes it.
/// W/P = (facing sin a + mu slide cos a) / (cos a - mu slide facing sin a).
/// `denominator` receives the denominator (<= 0 means self-locking).
double axialForceRatio(double friction, double angle_rad, int facing, double slide,
                       double* denominator = nullptr);

} // namespace snapid::cell
