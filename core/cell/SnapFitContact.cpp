// SPDX-License-Identifier: Apache-2.0
#include "cell/SnapFitContact.h"

#include "cell/CantileverSnapFit.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace snapid::cell {

namespace {

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

// Smooth sign of a sliding speed: friction fades to zero through +-vRef instead of switching,
// which keeps the implicit compliance step smooth (a regularised Coulomb law).
double slideSign(double v, double vRef) { return std::tanh(v / vRef); }

// Self-locking faces (mu tan a -> 1) would need an infinite axial force; cap the ratio so that
// such a contact behaves like a rigid stop instead of diverging.
constexpr double kMaxAxialRatio = 20.0;
constexpr double kMinDenominator = 1.0 / kMaxAxialRatio;

// A landed hook counts as pushed back over its crest only beyond this.
constexpr double kCrestHysteresis_mm = 0.02;

// The part counts as seated when all four seat corners are within this of the rim.
constexpr double kSeatTolerance_mm = 0.1;

} // namespace

const char* hookPhaseName(HookPhase phase) {
    switch (phase) {
    case HookPhase::Free: return "free";
    case HookPhase::Entering: return "entering";
    case HookPhase::Sliding: return "sliding";
    case HookPhase::Releasing: return "releasing";
    case HookPhase::Latched: return "latched";
    case HookPhase::OnRim: return "on-rim";
    }
    return "?";
}

struct SnapFitContact::Accumulator {
    Eigen::Matrix3d toPart; // female -> part frame (transpose of the placement rotation)
    Eigen::Vector3d reference;
    ContactResult* out;
    const PartPlacement* placement;
    Eigen::Vector3d velocity;        // of the reference point, female frame
    Eigen::Vector3d angularVelocity; // female frame

    // Sliding velocity of a part point (female frame): v_ref + w x R (x - ref).
    Eigen::Vector3d pointVelocity(const Eigen::Vector3d& xPart) const {
        return velocity + angularVelocity.cross(placement->rotation * (xPart - reference));
    }

    void addForce(const Eigen::Vector3d& fFemale, const Eigen::Vector3d& xPart) {
        const Eigen::Vector3d f = toPart * fFemale;
        out->force_N += f;
        out->moment_Nmm += (xPart - reference).cross(f);
        out->anyContact = true;
    }
    // Linearisation of one contact: its force changes as df = -forceDir (gradient . dx) when its
    // point moves by dx (female frame). With dx = u + r x l = J q (l = point - reference) and
    // J^T v = (v, l x v), that adds (J^T forceDir)(J^T gradient)^T to -dF/dq.
    void addCoupling(const Eigen::Vector3d& forceDirFemale, const Eigen::Vector3d& gradientFemale,
                     const Eigen::Vector3d& xPart, Eigen::Matrix<double, 6, 6>& matrix) {
        const Eigen::Vector3d l = xPart - reference;
        const Eigen::Vector3d a = toPart * forceDirFemale;
        const Eigen::Vector3d b = toPart * gradientFemale;
        Eigen::Matrix<double, 6, 1> ja, jb;
        ja << a, l.cross(a);
        jb << b, l.cross(b);
        matrix.noalias() += ja * jb.transpose();
    }
    // Regularised Coulomb friction of a flat contact carrying `normal` N against lateral sliding:
    // f = -mu N tanh(|v|/vRef) v/|v| in the xy plane. Its exact velocity Jacobian goes into the
    // damping matrix (along v: mu N sech^2/vRef; across: mu N tanh/|v|), so the implicit step
    // neither chatters at rest nor over-brakes while sliding.
    Eigen::Vector3d lateralFriction(double mu, double normal, double vRef, const Eigen::Vector3d& xPart) {
        const Eigen::Vector3d pv = pointVelocity(xPart);
        const Eigen::Vector2d v(pv.x(), pv.y());
        const double speed = v.norm();
        const double c0 = mu * normal / vRef;
        if (speed < 1e-6 * vRef) {
            addStiffness(Eigen::Vector3d::UnitX(), c0, xPart, out->frictionDamping);
            addStiffness(Eigen::Vector3d::UnitY(), c0, xPart, out->frictionDamping);
            return Eigen::Vector3d::Zero();
        }
        const double th = std::tanh(speed / vRef);
        const Eigen::Vector3d along(v.x() / speed, v.y() / speed, 0.0);
        const Eigen::Vector3d across(-along.y(), along.x(), 0.0);
        addStiffness(along, c0 * (1.0 - th * th), xPart, out->frictionDamping);
        addStiffness(across, mu * normal * th / speed, xPart, out->frictionDamping);
        return -mu * normal * th * along;
    }
    // A contact that pushes back by k per mm along `dirFemale` (force opposite to the motion).
    void addStiffness(const Eigen::Vector3d& dirFemale, double k, const Eigen::Vector3d& xPart,
                      Eigen::Matrix<double, 6, 6>& matrix) {
        if (!(k > 0.0)) return;
        addCoupling(dirFemale, k * dirFemale, xPart, matrix);
    }
};

SnapFitContact::SnapFitContact(const PartDescription& part, ContactVariation variation)
    : _part(part) {
    _part.female.rimStiffness_N_per_mm *= variation.contactStiffnessScale;
    _part.female.wallStiffness_N_per_mm *= variation.contactStiffnessScale;
    _part.female.seatStiffness_N_per_mm *= variation.contactStiffnessScale;
    _mu = part.material.friction * variation.frictionScale;
    _kArm = part.hookStiffness_N_per_mm() * variation.modulusScale;
    // Side bending of the same arm: k_t = E h b^3 / (4 L^3) (width and thickness swap roles).
    const double b = part.hook.width_mm, h = part.hook.thickness_mm;
    _kTangential = _kArm * (b / h) * (b / h);

    const HookGeometry& g = part.hook;
    _leadInset = g.leadInset_mm;
    _undercut = g.undercut_mm;
    _entrance = rad(g.entranceAngle_deg);
    _return = rad(g.returnAngle_deg);
    _tanEntrance = std::tan(_entrance);
    _tanReturn = std::tan(_return);
    _zetaRampEnd = (_leadInset + _undercut) / _tanEntrance;
    _zetaCrestEnd = _zetaRampEnd + g.crestLength_mm;
    _zetaReturnEnd = _zetaCrestEnd + (_leadInset + _undercut) / _tanReturn;
    _zetaArmEnd = g.beamLength_mm;

    const FemaleFixture& f = part.female;
    _chamfer = rad(f.chamferAngle_deg);
    _tanChamfer = std::tan(_chamfer);
    _latchChamfer = f.latchChamfer_mm;
    _latchChamferHeight = f.latchChamfer_mm / _tanChamfer;
    _zLip = _latchChamferHeight + f.latchWallHeight_mm;
    _notchClearance = f.notchClearance_mm;
    _notchChamfer = f.notchChamfer_mm;
    _notchChamferHeight = f.notchChamfer_mm / _tanChamfer;
    _openHalfX = 0.5 * part.body.length_x_mm + f.bodyClearance_mm;
    _openHalfY = 0.5 * part.body.width_y_mm + f.bodyClearance_mm;
    _bodyChamfer = f.bodyChamfer_mm;
    _bodyChamferHeight = f.bodyChamfer_mm / _tanChamfer;
    _ridgeSlope = rad(f.ridgeSlope_deg);
    _tanRidgeSlope = std::tan(_ridgeSlope);
    _ridgeHeight = f.ridgeHeight_mm;
    // A point counts as resting on the rim only near the rim's level (or the floor beside the
    // ridges): contact forces keep real penetrations far below this margin.
    _rimCaptureDepth = _ridgeHeight + 3.0;

    for (const auto& hp : part.hooks) {
        HookFrame hf;
        const double a = rad(hp.normal_deg);
        hf.normal = Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
        hf.tangent = Eigen::Vector3d(-std::sin(a), std::cos(a), 0.0);
        hf.tip_part = Eigen::Vector3d(hp.x_mm, hp.y_mm, g.tipBelowBody_mm);
        hf.latch = Eigen::Vector2d(hp.x_mm, hp.y_mm);
        _hooks.push_back(hf);
    }
    _modes.assign(_hooks.size(), HookMode::Above);
    _landedOutward.assign(_hooks.size(), Eigen::Vector3d::Zero());
}

double SnapFitContact::firstContactTipDepth_mm() const {
    // Centred: the lead face reaches the chamfer's lower edge when it has risen leadInset.
    return _latchChamferHeight + _leadInset / _tanEntrance;
}

double SnapFitContact::lowestDepth_mm(const PartPlacement& placement) const {
    double lowest = -1e9;
    for (const auto& h : _hooks)
        lowest = std::max(lowest, placement.rotation.row(2).dot(h.tip_part) + placement.translation_mm.z());
    const double hx = 0.5 * _part.body.length_x_mm, hy = 0.5 * _part.body.width_y_mm;
    for (int sx = -1; sx <= 1; sx += 2)
        for (int sy = -1; sy <= 1; sy += 2)
            lowest = std::max(lowest, placement.rotation.row(2).dot(Eigen::Vector3d(sx * hx, sy * hy, 0.0)) +
                                          placement.translation_mm.z());
    return lowest;
}

// Outer profile of the catch, n(zeta), in the hook's normal plane (n outward from the latch wall
// of a centred part, zeta = height above the tip). Also returns the face there: its angle from the
// insertion axis, whether it resists (+1) or pulls in (-1) when pressed, and dn/dzeta.
double SnapFitContact::hookProfile(double zeta, double* angle, int* facing, double* slope) const {
    if (zeta <= _zetaRampEnd) {
        *angle = _entrance; *facing = +1; *slope = _tanEntrance;
        return -_leadInset + zeta * _tanEntrance;
    }
    if (zeta <= _zetaCrestEnd) {
        *angle = 0.0; *facing = +1; *slope = 0.0;
        return _undercut;
    }
    if (zeta <= _zetaReturnEnd) {
        *angle = _return; *facing = -1; *slope = -_tanReturn;
        return _undercut - (zeta - _zetaCrestEnd) * _tanReturn;
    }
    *angle = 0.0; *facing = +1; *slope = 0.0;
    return -_leadInset;
}

void SnapFitContact::commit(const ContactResult& result) {
    for (size_t i = 0; i < _modes.size() && i < result.hooks.size(); ++i) {
        _modes[i] = result.hooks[i].mode;
        _landedOutward[i] = result.hooks[i].landedOutward;
    }
}

void SnapFitContact::resetModes() {
    std::fill(_modes.begin(), _modes.end(), HookMode::Above);
    std::fill(_landedOutward.begin(), _landedOutward.end(), Eigen::Vector3d::Zero());
}

void SnapFitContact::evaluateHook(const HookFrame& hook, HookMode mode, const Eigen::Vector3d& landedOutward,
                                  const PartPlacement& placement, double vRef, Accumulator& acc,
                                  HookContactState& st) const {
    const Eigen::Vector3d tip = placement.rotation * hook.tip_part + placement.translation_mm;
    const Eigen::Vector2d rel(tip.x() - hook.latch.x(), tip.y() - hook.latch.y());
    const double dn = rel.x() * hook.normal.x() + rel.y() * hook.normal.y();
    const double dt = rel.x() * hook.tangent.x() + rel.y() * hook.tangent.y();
    const double z = tip.z();

    st = HookContactState{};
    st.tip_mm = tip;
    st.normalOffset_mm = dn;
    st.tangentialOffset_mm = dt;
    st.tipDepth_mm = z;
    st.snapped = z - _zetaCrestEnd >= _zLip;
    if (z < 0.0) {
        st.mode = HookMode::Above;
        return;
    }

    const double slide = slideSign(acc.pointVelocity(hook.tip_part).z(), vRef);

    // Landing on a ridge: the leading edge is beyond the crest of the latch chamfer (too far out
    // along the normal), or the hook's side is beyond the crest of the notch chamfer (too far along
    // the wall). Nothing then steers the hook in: it lands on the ridge's outer slope, slides
    // outward and down it to the floor, and the force climbs against the rim's stiffness -- the jam
    // of docs/virtual-cell.md (Contact). While it slides, the slope pushes the part further away from
    // alignment, which is why a jam shows the offset's sign in the lateral forces and torques.
    const double overNormal = dn - _leadInset - _latchChamfer;
    const double overSide = std::abs(dt) - _notchClearance - _notchChamfer;
    const bool beyondCrest = overNormal > 0.0 || overSide > 0.0;
    // Coming down from above the rim decides between latch and ridge; a landed hook re-enters only
    // once pushed clearly back over the crest (hysteresis against chatter on the knife edge).
    // (Below the rim the ridge's slope itself keeps a landed hook outside: it can only climb back
    // over the crest, i.e. re-enter at the rim's level.)
    if (mode == HookMode::Above) mode = beyondCrest ? HookMode::Landed : HookMode::Entered;
    else if (mode == HookMode::Landed && z < kCrestHysteresis_mm && overNormal < -kCrestHysteresis_mm &&
             overSide < -kCrestHysteresis_mm)
        mode = HookMode::Entered;
    if (mode == HookMode::Landed && z > _rimCaptureDepth) mode = HookMode::Entered;
    st.mode = mode;
    if (mode == HookMode::Landed) {
        double over = 0.0;
        const Eigen::Vector3d outward = landedDirection(hook, landedOutward, overNormal, overSide, dt, over);
        evaluateLandedHook(hook, outward, over, z, vRef, acc, st);
        return;
    }

    const LatchTouch touch = latchOverlap(dn, z);
    double axial = touch.touching ? applyLatchForce(hook, touch, slide, vRef, acc, st) : 0.0;
    double notchOver = 0.0;
    const double sideForce = applyNotchForce(hook, dt, z, slide, vRef, acc, axial, notchOver);
    st.axialForce_N = axial;
    st.tangentialForce_N = sideForce;
    st.phase = hookPhase(st.snapped, touch, notchOver, st.phase);
}

// The outward direction of a landed hook's slope contact and its overlap beyond the crest.
Eigen::Vector3d SnapFitContact::landedDirection(const HookFrame& hook, const Eigen::Vector3d& landedOutward,
                                                double overNormal, double overSide, double dt, double& over) const {
    // One contact whose outward direction blends both overlaps, so that it turns continuously
    // when the hook is beyond both crests (at the corner where latch and notch ridges meet).
    const Eigen::Vector3d overVector = std::max(0.0, overNormal) * hook.normal +
                                       std::max(0.0, overSide) * (dt > 0.0 ? 1.0 : -1.0) * hook.tangent;
    over = overVector.norm();
    Eigen::Vector3d outward;
    if (over > 0.0) {
        outward = overVector / over;
    } else {
        // Pushed back inside the crest while below the rim (an entered sibling hook or a probing
        // move drags the part towards alignment): the catch cannot pass through the ridge, it
        // still rests on the same outer slope, now higher up it. So the slope plane continues
        // through the crest, along the direction the hook landed on, and the offset beyond the
        // crest becomes negative (linear in the tip's position). The former flat "on the crest"
        // contact here pressed with the rim stiffness times the whole tip depth, a jump from
        // ~0 to >100 N at the knife edge over = 0 that made the implicit step chatter.
        outward = landedOutward.squaredNorm() > 0.5 ? landedOutward
                  : overNormal >= overSide          ? hook.normal
                                                    : (dt > 0.0 ? 1.0 : -1.0) * hook.tangent;
        const double on = outward.dot(hook.normal), ot = outward.dot(hook.tangent);
        over = on * overNormal + ot * dt - std::abs(ot) * (_notchClearance + _notchChamfer);
    }
    return outward;
}

// A landed hook on the ridge's outer slope and the floor below it (the jam).
void SnapFitContact::evaluateLandedHook(const HookFrame& hook, const Eigen::Vector3d& outward, double over, double z,
                                        double vRef, Accumulator& acc, HookContactState& st) const {
    const Eigen::Vector3d up(0.0, 0.0, -1.0);
    st.landedOutward = outward;
    st.phase = HookPhase::OnRim;
    acc.out->anyOnRim = true;
    const double kRim = _part.female.rimStiffness_N_per_mm;
    // The outer slope is a plane through the crest, descending outward at ridgeSlope from the
    // insertion axis; the floor lies ridgeHeight below the rim. A penalty spring normal to each
    // face plus regularised Coulomb friction along it (against the contact point's sliding):
    // unlike a fixed wedge ratio this stays well-posed when the hook comes to rest on the slope.
    // Near the foot both faces may press (a concave corner): no switching between them.
    const double sinS = std::sin(_ridgeSlope), cosS = std::cos(_ridgeSlope);
    const Eigen::Vector3d slopeNormal = cosS * outward - sinS * Eigen::Vector3d::UnitZ(); // out of the ridge
    const Eigen::Vector3d slopeDown = sinS * outward + cosS * Eigen::Vector3d::UnitZ();
    const double slopeDepth = z * sinS - over * cosS;
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    double axial = 0.0, push = 0.0;
    if (slopeDepth > 0.0) {
        // The catch rides the outer slope on its own arm: the slope's push has a horizontal
        // part that bends the arm away from the latch (normal bending k, side bending k_t), in
        // series with the ridge's contact stiffness. So a misaligned hook first rides down the
        // slope much like a good hook rides the latch chamfer (force rising at the arm's rate,
        // not the rim's) and only jams hard when the tip reaches the floor or the arm bottoms
        // out (maxDeflection_mm; beyond it the arm is rigid).
        const double on = outward.dot(hook.normal), ot = outward.dot(hook.tangent);
        const double armCompliance = on * on / _kArm + ot * ot / _kTangential; // mm/N along outward
        const double kSeries = 1.0 / (1.0 / kRim + cosS * cosS * armCompliance);
        double n = kSeries * slopeDepth;
        double kNormal = kSeries;
        const double deltaMax = _part.hook.maxDeflection_mm;
        if (n * cosS * armCompliance > deltaMax) {
            n = kRim * (slopeDepth - cosS * deltaMax);
            kNormal = kRim;
        }
        st.deflection_mm = -std::min(deltaMax, n * cosS * armCompliance);
        const double vSlide = acc.pointVelocity(hook.tip_part).dot(slopeDown);
        const double th = std::tanh(vSlide / vRef);
        const Eigen::Vector3d fs = n * slopeNormal - _mu * n * th * slopeDown;
        f += fs;
        axial += -fs.z();
        push += fs.dot(outward);
        acc.addStiffness(slopeNormal, kNormal, hook.tip_part, acc.out->stiffness);
        acc.addStiffness(slopeDown, _mu * n * (1.0 - th * th) / vRef, hook.tip_part, acc.out->frictionDamping);
    }
    const double floorDepth = z - _ridgeHeight;
    if (floorDepth > 0.0) {
        const double n = kRim * floorDepth;
        const Eigen::Vector3d ff = n * up + acc.lateralFriction(_mu, n, vRef, hook.tip_part);
        f += ff;
        axial += n;
        push += ff.dot(outward);
        acc.addStiffness(Eigen::Vector3d::UnitZ(), kRim, hook.tip_part, acc.out->stiffness);
    }
    if (slopeDepth > 0.0 || floorDepth > 0.0) acc.addForce(f, hook.tip_part);
    st.axialForce_N = axial;
    st.lateralForce_N = -push * outward.dot(hook.normal);
    st.tangentialForce_N = std::abs(push * outward.dot(hook.tangent));
}

SnapFitContact::LatchTouch SnapFitContact::latchOverlap(double dn, double z) const {
    // Required deflection: the largest overlap between the catch profile and the latch profile.
    // Both are polylines, so the maximum sits on a vertex of one of them; the face touched at that
    // vertex decides how the push splits into P and W.
    LatchTouch t;
    auto consider = [&](double pen, double angle, int facing, double slopeDz) {
        if (pen > t.best) {
            t.best = pen; t.angle = angle; t.facing = facing; t.slope = slopeDz;
            t.touching = true;
        }
    };
    // (a) catch vertices against the latch faces
    const double zetaVertices[4] = {0.0, _zetaRampEnd, _zetaCrestEnd, _zetaReturnEnd};
    for (double zv : zetaVertices) {
        const double depth = z - zv;
        if (depth < 0.0 || depth > _zLip) continue;
        double a; int fc; double s;
        const double n = hookProfile(zv, &a, &fc, &s);
        if (depth < _latchChamferHeight) {
            const double wall = _latchChamfer - depth * _tanChamfer;
            consider(n + dn - wall, _chamfer, +1, _tanChamfer);
        } else {
            consider(n + dn, 0.0, +1, 0.0);
        }
    }
    // (b) latch vertices (chamfer top, chamfer foot, lip) against the catch faces
    const double lipDepths[3] = {0.0, _latchChamferHeight, _zLip};
    const double lipNormals[3] = {_latchChamfer, 0.0, 0.0};
    for (int i = 0; i < 3; ++i) {
        const double zeta = z - lipDepths[i];
        if (zeta < 0.0 || zeta > _zetaArmEnd) continue;
        double a; int fc; double s;
        const double n = hookProfile(zeta, &a, &fc, &s);
        consider(n + dn - lipNormals[i], a, fc, s);
    }
    return t;
}

// The push of the latch on a touching catch (P, and W from the wedge relation); returns W.
double SnapFitContact::applyLatchForce(const HookFrame& hook, const LatchTouch& t, double slide, double vRef,
                                       Accumulator& acc, HookContactState& st) const {
    const Eigen::Vector3d up(0.0, 0.0, -1.0);
    const double delta = t.best;
    const double deltaMax = _part.hook.maxDeflection_mm;
    double kLateral = _kArm;
    double lateral = _kArm * delta;
    if (delta > deltaMax) { // the arm bottoms out: the excess is rigid
        lateral = _kArm * deltaMax + _part.female.rimStiffness_N_per_mm * (delta - deltaMax);
        kLateral = _part.female.rimStiffness_N_per_mm;
    }
    double den = 1.0;
    double ratio = axialForceRatio(_mu, t.angle, t.facing, slide, &den);
    if (den < kMinDenominator) {
        den = kMinDenominator;
        ratio = std::copysign(kMaxAxialRatio, ratio);
    }
    const double axial = lateral * ratio;
    acc.addForce(-lateral * hook.normal + axial * up, hook.tip_part);
    // f = P (-N + ratio up) with dP = k (N + slope z) . dx
    acc.addCoupling(hook.normal - ratio * up, kLateral * (hook.normal + t.slope * Eigen::Vector3d::UnitZ()),
                    hook.tip_part, acc.out->stiffness);
    // dW/dv = P mu / den^2 * dslide/dv (see axialForceRatio): friction acts as a damper.
    const double cf = lateral * _mu / (den * den) * (1.0 - slide * slide) / vRef;
    acc.addStiffness(Eigen::Vector3d::UnitZ(), cf, hook.tip_part, acc.out->frictionDamping);
    st.deflection_mm = delta;
    st.lateralForce_N = lateral;
    return axial;
}

// Notch sides: the hook must pass between them; their chamfer steers it along the wall. Adds the
// sides' W to `axial`, sets `over` (how far the hook is beyond the clearance); returns the side force.
double SnapFitContact::applyNotchForce(const HookFrame& hook, double dt, double z, double slide, double vRef,
                                       Accumulator& acc, double& axial, double& over) const {
    const Eigen::Vector3d up(0.0, 0.0, -1.0);
    double sideForce = 0.0;
    const double allowed = _notchClearance +
                           (z < _notchChamferHeight ? _notchChamfer * (1.0 - z / _notchChamferHeight) : 0.0);
    over = std::abs(dt) - allowed;
    if (over > 0.0) {
        sideForce = _kTangential * over;
        const bool onChamfer = z < _notchChamferHeight;
        double den = 1.0;
        double ratio = axialForceRatio(_mu, onChamfer ? _chamfer : 0.0, +1, slide, &den);
        if (den < kMinDenominator) { den = kMinDenominator; ratio = std::copysign(kMaxAxialRatio, ratio); }
        const double w = sideForce * ratio;
        axial += w;
        const double sign = dt > 0.0 ? 1.0 : -1.0;
        acc.addForce(-sign * sideForce * hook.tangent + w * up, hook.tip_part);
        const Eigen::Vector3d side = sign * hook.tangent;
        acc.addCoupling(side - ratio * up,
                        _kTangential * (side + (onChamfer ? _tanChamfer : 0.0) * Eigen::Vector3d::UnitZ()),
                        hook.tip_part, acc.out->stiffness);
        acc.addStiffness(Eigen::Vector3d::UnitZ(), sideForce * _mu / (den * den) * (1.0 - slide * slide) / vRef,
                         hook.tip_part, acc.out->frictionDamping);
    }
    return sideForce;
}

// The phase of an entered hook from its latch and notch contacts (`unchanged` when neither decides).
HookPhase SnapFitContact::hookPhase(bool snapped, const LatchTouch& t, double over, HookPhase unchanged) {
    if (snapped) {
        return (t.touching && t.facing < 0) ? HookPhase::Releasing : HookPhase::Latched;
    } else if (t.touching) {
        if (t.facing < 0) return HookPhase::Releasing;
        else return t.angle > 1e-9 ? HookPhase::Entering : HookPhase::Sliding;
    } else if (over > 0.0) {
        return HookPhase::Entering;
    }
    return unchanged;
}

// A corner of the plug (or a point of its wall at the opening's edge) against the opening: the
// lead-in chamfer steers it (W from the wedge relation), the vertical wall only rubs (W = mu F),
// and beyond the chamfer it rests on the rim.
void SnapFitContact::evaluatePlugPoint(const Eigen::Vector3d& x, const Eigen::Vector3d& xPart, double vRef,
                                       Accumulator& acc) const {
    const double z = x.z();
    if (z < 0.0) return;
    const Eigen::Vector3d up(0.0, 0.0, -1.0);
    if (z <= _rimCaptureDepth &&
        (std::abs(x.x()) > _openHalfX + _bodyChamfer || std::abs(x.y()) > _openHalfY + _bodyChamfer)) {
        const double kRim = _part.female.rimStiffness_N_per_mm;
        const double w = kRim * z;
        Eigen::Vector3d f = w * up + acc.lateralFriction(_mu, w, vRef, xPart);
        acc.addForce(f, xPart);
        acc.addStiffness(Eigen::Vector3d::UnitZ(), kRim, xPart, acc.out->stiffness);
        acc.out->anyOnRim = true;
        return;
    }
    const double slide = slideSign(acc.pointVelocity(xPart).z(), vRef);
    const bool onChamfer = z < _bodyChamferHeight;
    const double widen = onChamfer ? _bodyChamfer * (1.0 - z / _bodyChamferHeight) : 0.0;
    const double kWall = _part.female.wallStiffness_N_per_mm;
    for (int axis = 0; axis < 2; ++axis) {
        const double half = (axis == 0 ? _openHalfX : _openHalfY) + widen;
        const double over = std::abs(x[axis]) - half;
        if (over <= 0.0) continue;
        const double lateral = kWall * over;
        double den = 1.0;
        double ratio = axialForceRatio(_mu, onChamfer ? _chamfer : 0.0, +1, slide, &den);
        if (den < kMinDenominator) { den = kMinDenominator; ratio = std::copysign(kMaxAxialRatio, ratio); }
        Eigen::Vector3d dir = Eigen::Vector3d::Zero();
        dir[axis] = x[axis] > 0.0 ? 1.0 : -1.0;
        acc.addForce(-lateral * dir + lateral * ratio * up, xPart);
        acc.addCoupling(dir - ratio * up, kWall * (dir + (onChamfer ? _tanChamfer : 0.0) * Eigen::Vector3d::UnitZ()),
                        xPart, acc.out->stiffness);
        acc.addStiffness(Eigen::Vector3d::UnitZ(), lateral * _mu / (den * den) * (1.0 - slide * slide) / vRef,
                         xPart, acc.out->frictionDamping);
    }
}

void SnapFitContact::evaluate(const PartPlacement& placement, const Eigen::Vector3d& velocity,
                              const Eigen::Vector3d& angularVelocity, const Eigen::Vector3d& reference,
                              double vRef, ContactResult& out) const {
    out.force_N.setZero();
    out.moment_Nmm.setZero();
    out.stiffness.setZero();
    out.frictionDamping.setZero();
    out.anyOnRim = false;
    out.seatContact = false;
    out.anyContact = false;
    out.hooks.resize(_hooks.size());

    Accumulator acc{placement.rotation.transpose(), reference, &out, &placement, velocity, angularVelocity};

    bool allSnapped = true;
    for (size_t i = 0; i < _hooks.size(); ++i) {
        evaluateHook(_hooks[i], _modes[i], _landedOutward[i], placement, vRef, acc, out.hooks[i]);
        allSnapped = allSnapped && out.hooks[i].snapped;
    }
    out.allSnapped = allSnapped;

    const double hx = 0.5 * _part.body.length_x_mm, hy = 0.5 * _part.body.width_y_mm;
    const Eigen::Vector3d zRow = placement.rotation.row(2).transpose();
    int seatCorners = 0;
    for (int sx = -1; sx <= 1; sx += 2) {
        for (int sy = -1; sy <= 1; sy += 2) {
            const Eigen::Vector3d bottom(sx * hx, sy * hy, 0.0);
            const Eigen::Vector3d xb = placement.rotation * bottom + placement.translation_mm;
            if (xb.z() >= 0.0) {
                evaluatePlugPoint(xb, bottom, vRef, acc);
                // The same wall edge where it passes the opening's lower chamfer edge: with the
                // plug inside, a tilt presses the wall there rather than at the bottom corner.
                const double rise = xb.z() - _bodyChamferHeight;
                if (rise > 0.0 && rise < _part.body.plugHeight_mm) {
                    const Eigen::Vector3d upper(sx * hx, sy * hy, -rise);
                    evaluatePlugPoint(placement.rotation * upper + placement.translation_mm, upper, vRef, acc);
                }
            }
            // Seat face: the part's shoulder lands on the rim.
            const Eigen::Vector3d seat(sx * hx, sy * hy, -_part.body.seatDepth_mm);
            const double zs = zRow.dot(seat) + placement.translation_mm.z();
            if (zs > -kSeatTolerance_mm) ++seatCorners;
            if (zs > 0.0) {
                const double kSeat = _part.female.seatStiffness_N_per_mm;
                const double w = kSeat * zs;
                const Eigen::Vector3d f = Eigen::Vector3d(0.0, 0.0, -w) + acc.lateralFriction(_mu, w, vRef, seat);
                acc.addForce(f, seat);
                acc.addStiffness(Eigen::Vector3d::UnitZ(), kSeat, seat, out.stiffness);
            }
        }
    }
    out.seatContact = seatCorners == 4;
}

} // namespace snapid::cell
