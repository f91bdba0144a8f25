// SPDX-License-Identifier: Apache-2.0
// The passive compliance unit between the robot flange and the sensor/gripper/part: a 6-DOF
// spring-damper about a compliance centre, solved quasi-statically against the contact forces.
#pragma once

#include "cell/SnapFitContact.h"

#include <Eigen/Core>

#include <array>

namespace snapid::cell {

struct ComplianceSettings {
    double lateralStiffness_N_per_mm = 15.0;
    double axialStiffness_N_per_mm = 27.0;
    double tiltStiffness_Nm_per_rad = 100.0;   ///< about x and y
    double yawStiffness_Nm_per_rad = 15.0;     ///< about z
    double lateralDamping_Ns_per_mm = 0.1;
    double axialDamping_Ns_per_mm = 0.5;
    double tiltDamping_Nms_per_rad = 0.5;
    double yawDamping_Nms_per_rad = 0.1;
    double centreAbovePart_mm = 50.0;          ///< compliance centre above the part's bottom face
    /// Coulomb friction of the axial slide (its guide and seal): the slide sticks while the
    /// contact and the spring differ by less than this, so the unit keeps its compression when
    /// the load drops. With it (12 N at 27 N/mm) a good part stops pressing on the latch walls
    /// when the insertion stops, and probing tells what the assembly could not at every t_span
    /// (docs/virtual-cell.md, "Probing"). 0 makes the slide frictionless.
    double axialFriction_N = 12.0;
};

/// Displacement q = (u_x, u_y, u_z in mm; r_x, r_y, r_z in rad) of the part relative to the
/// flange-held tool frame, about the compliance centre. The part is massless: the spring-damper
/// balances the contact, K q + D dq/dt = F_contact(q). Each step is linearly implicit with the
/// contact's diagonal stiffness and friction damping, so stiff rim contacts stay stable at 1 ms.
class WristCompliance {
public:
    explicit WristCompliance(const ComplianceSettings& settings = {});

    const ComplianceSettings& settings() const { return _settings; }
    void reset();

    const std::array<double, 6>& displacement() const { return _q; }
    const std::array<double, 6>& rate() const { return _qdot; }
    /// Compliance centre in the part frame (mm).
    Eigen::Vector3d centre_mm() const { return {0.0, 0.0, -_settings.centreAbovePart_mm}; }

    /// Where the part is for a tool pose (female frame, mm) and the current displacement.
    PartPlacement placement(const Eigen::Matrix3d& toolRotation, const Eigen::Vector3d& toolPosition_mm) const;

    using Vector6 = Eigen::Matrix<double, 6, 1>;

    /// The displacement increment of one step against `contact` (evaluated at the current
    /// displacement, its friction at the velocity `velocityGuess`: part translation in the tool
    /// frame, mm/s, and rotation rate, rad/s). `toolVelocity` is the commanded tool velocity at the
    /// end of the step (tool frame). Does not change the state.
    /// With axial friction the slide's force on the part (N, tool z) of that step goes to
    /// `slideForce_N` (pass it on to apply()).
    Vector6 solveStep(const ContactResult& contact, double dt_s, const Eigen::Vector3d& toolVelocity_mm_s,
                      const Vector6& velocityGuess, double* slideForce_N = nullptr) const;
    /// The part velocity (tool frame translation + rotation rate) an increment implies.
    Vector6 velocityAfter(const Vector6& increment, double dt_s, const Eigen::Vector3d& toolVelocity_mm_s) const;
    /// The current part velocity in the same layout.
    Vector6 velocity() const;
    /// Commits an increment.
    void apply(const Vector6& increment, double dt_s, const Eigen::Vector3d& toolVelocity_mm_s,
               double slideForce_N = 0.0);
    /// solveStep at the current velocity, then apply.
    void step(const ContactResult& contact, double dt_s, const Eigen::Vector3d& toolVelocity_mm_s);

    /// Relaxes with no contact (exact for a linear spring-damper; the axial slide stops where its
    /// friction holds the spring).
    void relax(double dt_s, const Eigen::Vector3d& toolVelocity_mm_s);

    /// The wrench carried through the unit, K q + D dq/dt less the slide's friction: force (N, tool
    /// frame) and moment (N mm) about the compliance centre. Quasi-statically this is the contact wrench on the part.
    std::array<double, 6> transmittedWrench() const;

    /// Part translational velocity in the tool frame at the last step (tool + du/dt), mm/s.
    Eigen::Vector3d partVelocity_mm_s() const { return _partVelocity; }
    /// Part angular velocity relative to the tool (tool frame), rad/s.
    Eigen::Vector3d angularRate_rad_s() const { return {_qdot[3], _qdot[4], _qdot[5]}; }

private:
    ComplianceSettings _settings;
    std::array<double, 6> _k{};
    std::array<double, 6> _d{};
    std::array<double, 6> _q{};
    std::array<double, 6> _qdot{};
    double _slideForce_N = 0.0; ///< the axial slide's friction on the part at the last step
    Eigen::Vector3d _partVelocity = Eigen::Vector3d::Zero();
};

} // namespace snapid::cell
