// SPDX-License-Identifier: Apache-2.0
// Quasi-static contact of the four-hook male part with the female fixture: hooks, plug walls, seat.
#pragma once

#include "cell/PartDescription.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace snapid::cell {

/// What one hook is doing.
enum class HookPhase {
    Free,      ///< no contact
    Entering,  ///< riding up its lead face or the latch chamfer (force rising)
    Sliding,   ///< crest or arm sliding on the vertical latch wall (plateau)
    Releasing, ///< return face sliding off the latch lip (the snap-through)
    Latched,   ///< catch below the lip, holding
    OnRim,     ///< landed on the rim beside the latch or notch: jammed
};

/// Where a hook is relative to its latch. A hook below the rim cannot pass through the ridge, so
/// the mode only changes above the rim, or when a landed hook is pushed back over the crest.
enum class HookMode { Above, Entered, Landed };

/// Name of a phase for logs and the viewer: "free", "entering", ...
const char* hookPhaseName(HookPhase phase);

/// The state of one hook, for the 3-D viewer and diagnostics.
struct HookContactState {
    Eigen::Vector3d tip_mm = Eigen::Vector3d::Zero(); ///< hook tip in the female frame
    double normalOffset_mm = 0.0;     ///< tip displacement along the catch normal (outward +)
    double tangentialOffset_mm = 0.0; ///< tip displacement along the latch wall
    double tipDepth_mm = 0.0;         ///< tip depth below the rim (negative: above)
    double deflection_mm = 0.0;       ///< arm deflection, inward +
    double lateralForce_N = 0.0;      ///< P, the arm's transverse force
    double axialForce_N = 0.0;        ///< force on the part along -z (resisting insertion +)
    double tangentialForce_N = 0.0;   ///< notch side force on the hook (magnitude)
    HookPhase phase = HookPhase::Free;
    bool snapped = false;             ///< the crest has passed the latch lip
    HookMode mode = HookMode::Above;  ///< the mode after this evaluation (see SnapFitContact::commit)
    /// Landed: the outward direction of the ridge face it rests on (female xy, unit), kept while
    /// the hook is pushed back inside the crest below the rim (see SnapFitContact::commit).
    Eigen::Vector3d landedOutward = Eigen::Vector3d::Zero();
};

/// Rigid placement of the part in the female frame: x_female = rotation * x_part + translation.
/// (The rotation may carry the compliance's small-angle displacement and need not be exactly
/// orthonormal.)
struct PartPlacement {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation_mm = Eigen::Vector3d::Zero();
};

/// Sum of all contacts, in the part frame, about a reference point, plus the local stiffness and
/// friction-damping estimates the compliance solver needs for a stable implicit step.
struct ContactResult {
    Eigen::Vector3d force_N = Eigen::Vector3d::Zero();     ///< on the part, part frame
    Eigen::Vector3d moment_Nmm = Eigen::Vector3d::Zero();  ///< about the reference point
    /// -dF/dq for the compliance coordinates q = (u in mm, r in rad) about the reference point:
    /// N/mm, N/rad, N mm/mm, N mm/rad blocks (not symmetric: inclined faces couple push and feed).
    Eigen::Matrix<double, 6, 6> stiffness = Eigen::Matrix<double, 6, 6>::Zero();
    /// -dF/d(dq/dt) of the regularised friction, same layout (N s/mm ...).
    Eigen::Matrix<double, 6, 6> frictionDamping = Eigen::Matrix<double, 6, 6>::Zero();
    std::vector<HookContactState> hooks;
    bool anyOnRim = false;      ///< a hook or plug corner rests on the rim
    bool seatContact = false;   ///< all four seat corners on the rim (within 0.1 mm): seated
    bool allSnapped = false;
    bool anyContact = false;
};

/// Per-trial values that vary around the part description (friction, modulus).
struct ContactVariation {
    double frictionScale = 1.0;
    double modulusScale = 1.0;
    double contactStiffnessScale = 1.0; ///< scales the rim, wall and seat stiffnesses
};

/// The contact model. Geometry (per hook, in its normal plane): the catch profile -- leading edge
/// `leadInset` inside the latch wall, lead face at alpha up to the crest `undercut` outside it, crest,
/// return face at alpha' back to the arm -- against the latch wall profile -- chamfer, vertical wall
/// down to the lip, window below. The arm deflection is the least inward shift that removes all
/// overlap (closed form over the profile vertices); P = k delta and W follows from the wedge
/// relation of the active face. See docs/virtual-cell.md.
class SnapFitContact {
public:
    explicit SnapFitContact(const PartDescription& part, ContactVariation variation = {});

    const PartDescription& part() const { return _part; }
    double friction() const { return _mu; }
    double hookStiffness_N_per_mm() const { return _kArm; }

    /// Depth of the lowest point of the part (hook tips) below the rim for a placement; used to
    /// skip contact evaluation while the part is clearly above the fixture.
    double lowestDepth_mm(const PartPlacement& placement) const;

    /// Evaluates every contact. `velocity_mm_s` (at the reference point) and `angularVelocity_rad_s`
    /// are the part's motion in the female frame: friction opposes each contact point's own
    /// sliding velocity. Moments are taken about `reference_part_mm`.
    void evaluate(const PartPlacement& placement, const Eigen::Vector3d& velocity_mm_s,
                  const Eigen::Vector3d& angularVelocity_rad_s, const Eigen::Vector3d& reference_part_mm,
                  double frictionSpeed_mm_s, ContactResult& out) const;

    /// Adopts the hook modes of an evaluation as the state for the next one (the world calls this
    /// once per physics step; evaluations for display do not).
    void commit(const ContactResult& result);
    void resetModes();

    /// Depth of the tip at which the crest passes the latch lip (hook snapped), and at which the
    /// catch has fully cleared it.
    double snapTipDepth_mm() const { return _zLip + _zetaCrestEnd; }
    double releasedTipDepth_mm() const { return _zLip + _zetaReturnEnd; }
    /// Depth of the tip at first contact with the latch (centred part) and at the end of the lead face.
    double firstContactTipDepth_mm() const;
    double peakTipDepth_mm() const { return _latchChamferHeight + _zetaRampEnd; }

private:
    struct HookFrame {
        Eigen::Vector3d tip_part;
        Eigen::Vector3d normal;  // outward, part and nominal female frame
        Eigen::Vector3d tangent;
        Eigen::Vector2d latch;   // latch point in the female xy plane
    };
    struct Accumulator;

    /// The deepest overlap of catch and latch profiles, and the face it touches.
    struct LatchTouch {
        double best = 0.0, angle = 0.0, slope = 0.0;
        int facing = +1;
        bool touching = false;
    };

    void evaluateHook(const HookFrame& hook, HookMode mode, const Eigen::Vector3d& landedOutward,
                      const PartPlacement& placement, double vRef, Accumulator& acc, HookContactState& state) const;
    Eigen::Vector3d landedDirection(const HookFrame& hook, const Eigen::Vector3d& landedOutward, double overNormal,
                                    double overSide, double dt, double& over) const;
    void evaluateLandedHook(const HookFrame& hook, const Eigen::Vector3d& outward, double over, double z, double vRef,
                            Accumulator& acc, HookContactState& state) const;
    LatchTouch latchOverlap(double dn, double z) const;
    double applyLatchForce(const HookFrame& hook, const LatchTouch& touch, double slide, double vRef, Accumulator& acc,
                           HookContactState& state) const;
    double applyNotchForce(const HookFrame& hook, double dt, double z, double slide, double vRef, Accumulator& acc,
                           double& axial, double& over) const;
    static HookPhase hookPhase(bool snapped, const LatchTouch& touch, double over, HookPhase unchanged);
    void evaluatePlugPoint(const Eigen::Vector3d& x_female, const Eigen::Vector3d& x_part, double vRef,
                           Accumulator& acc) const;
    double hookProfile(double zeta, double* angle, int* facing, double* slope) const;

    PartDescription _part;
    std::vector<HookFrame> _hooks;
    std::vector<HookMode> _modes;
    std::vector<Eigen::Vector3d> _landedOutward; // per hook, see HookContactState::landedOutward
    double _mu;
    double _kArm;
    double _kTangential;
    // hook profile (normal plane): zeta = height above the tip
    double _leadInset, _undercut, _tanEntrance, _tanReturn, _entrance, _return;
    double _zetaRampEnd, _zetaCrestEnd, _zetaReturnEnd, _zetaArmEnd;
    // female latch profile: z = depth below the rim
    double _latchChamfer, _latchChamferHeight, _zLip, _chamfer, _tanChamfer;
    double _notchClearance, _notchChamfer, _notchChamferHeight;
    // plug opening
    double _openHalfX, _openHalfY, _bodyChamfer, _bodyChamferHeight;
    double _ridgeSlope, _tanRidgeSlope, _ridgeHeight;
    double _rimCaptureDepth;
};

} // namespace snapid::cell
