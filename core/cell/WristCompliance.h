// The passive compliance unit between the robot flange and the sensor/gripper/part: a 6-DOF
// spring-damper about a compliance centre, solved quasi-statically against the contact forces.
#pragma once

#include "cell/SnapFitContact.h"

#include <Eigen/Core>

#include <array>

namespace snapid::cell {

struct ComplianceSettings {
    double lateralStiffness_N_per_mm = 15.0;
    double axialStiffness_N_per_mm = 40.0;
    double tiltStiffness_Nm_per_rad = 100.0;   ///< about x and y
    double yawStiffness_Nm_per_rad = 15.0;     ///< about z
    double lateralDamping_Ns_per_mm = 0.1;
    double axialDamping_Ns_per_mm = 0.5;
    double tiltDamping_Nms_per_rad = 0.5;
    double yawDamping_Nms_per_rad = 0.1;
    double centreAbovePart_mm = 50.0;          ///< compliance centre above the part's bottom face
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

    /// Advances by dt against `contact` (evaluated at the current displacement). `toolVelocity`
    /// is the commanded tool velocity at the end of the step, in the tool frame (mm/s).
    void step(const ContactResult& contact, double dt_s, const Eigen::Vector3d& toolVelocity_mm_s);

    /// Relaxes with no contact (exact for a linear spring-damper).
    void relax(double dt_s, const Eigen::Vector3d& toolVelocity_mm_s);

    /// The wrench carried through the unit, K q + D dq/dt: force (N, tool frame) and moment
    /// (N mm) about the compliance centre. Quasi-statically this is the contact wrench on the part.
    std::array<double, 6> transmittedWrench() const;

    /// Part translational velocity in the tool frame at the last step (tool + du/dt), mm/s.
    Eigen::Vector3d partVelocity_mm_s() const { return _partVelocity; }

private:
    ComplianceSettings _settings;
    std::array<double, 6> _k{};
    std::array<double, 6> _d{};
    std::array<double, 6> _q{};
    std::array<double, 6> _qdot{};
    Eigen::Vector3d _partVelocity = Eigen::Vector3d::Zero();
};

} // namespace snapid::cell
