// SPDX-License-Identifier: Apache-2.0
#include "partviewer/PartMeshes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace snapid::widgets::partviewer {

namespace {

constexpr double kSlotClearance_mm = 0.3;  // hook to slot wall in the male body
constexpr double kSeatLip_mm = 1.0;        // seat shoulder beyond the opening's chamfer
constexpr double kFemaleWall_mm = 8.0;
constexpr double kFemaleFloor_mm = 4.0;
constexpr double kWindowBeyondCrest_mm = 0.6;

struct Rect {
    double x0, x1, y0, y1;
    bool contains(double x, double y) const { return x > x0 && x < x1 && y > y0 && y < y1; }
};

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

// Is the hook's normal along x or y (then its slot is an axis-aligned rectangle)?
bool axisAligned(double normal_deg) {
    const double r = std::fmod(std::fmod(normal_deg, 90.0) + 90.0, 90.0);
    return r < 1e-6 || r > 90.0 - 1e-6;
}

// The rectangle spanned by (n0..n1 along the hook normal) x (t0..t1 along its tangent).
Rect hookRect(double normal_deg, double n0, double n1, double t0, double t1) {
    const Eigen::Vector2d n(std::cos(rad(normal_deg)), std::sin(rad(normal_deg)));
    const Eigen::Vector2d t(-n.y(), n.x());
    Rect r{1e300, -1e300, 1e300, -1e300};
    for (const double a : {n0, n1})
        for (const double b : {t0, t1}) {
            const Eigen::Vector2d p = a * n + b * t;
            r.x0 = std::min(r.x0, p.x());
            r.x1 = std::max(r.x1, p.x());
            r.y0 = std::min(r.y0, p.y());
            r.y1 = std::max(r.y1, p.y());
        }
    return r;
}

// Fills `outer` minus `holes` between z0 and z1 with boxes: a grid on every edge, one box per
// solid cell (hidden inner faces cost nothing at this size).
void addSolidWithHoles(TriangleMesh& mesh, const Rect& outer, const std::vector<Rect>& holes, double z0, double z1) {
    std::vector<double> xs{outer.x0, outer.x1}, ys{outer.y0, outer.y1};
    for (const auto& h : holes) {
        for (const double x : {h.x0, h.x1})
            if (x > outer.x0 && x < outer.x1) xs.push_back(x);
        for (const double y : {h.y0, h.y1})
            if (y > outer.y0 && y < outer.y1) ys.push_back(y);
    }
    std::sort(xs.begin(), xs.end());
    std::sort(ys.begin(), ys.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
    for (std::size_t i = 0; i + 1 < xs.size(); ++i)
        for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
            const double cx = 0.5 * (xs[i] + xs[i + 1]), cy = 0.5 * (ys[j] + ys[j + 1]);
            if (std::any_of(holes.begin(), holes.end(), [&](const Rect& h) { return h.contains(cx, cy); })) continue;
            const Eigen::Vector3f size(float(xs[i + 1] - xs[i]), float(ys[j + 1] - ys[j]), float(z1 - z0));
            const Eigen::Vector3f centre(float(cx), float(cy), float(0.5 * (z0 + z1)));
            mesh.append(makeBox(size), Eigen::Affine3f(Eigen::Translation3f(centre)));
        }
}

} // namespace

PartMeshes partMeshes(const snapid::cell::PartDescription& part) {
    PartMeshes out;
    const auto& body = part.body;
    const auto& hook = part.hook;
    const double hx = 0.5 * body.length_x_mm, hy = 0.5 * body.width_y_mm;
    const double protrusion = hook.leadInset_mm + hook.undercut_mm; // catch beyond the arm's outer face
    const double tipZ = hook.tipBelowBody_mm;                        // part frame, z down
    const double big = 1e3;

    std::vector<Rect> slots, windows;
    for (const auto& placement : part.hooks) {
        const Eigen::Vector2d n(std::cos(rad(placement.normal_deg)), std::sin(rad(placement.normal_deg)));
        const Eigen::Vector2d t(-n.y(), n.x());
        const Eigen::Vector2d at(placement.x_mm, placement.y_mm);
        const double wall = at.dot(n);            // latch wall, along the normal
        const double outer = wall - hook.leadInset_mm; // arm's outer face
        const double along = at.dot(t);

        // Hook in its own frame (x = outward normal, y = tangent, z down), then turned to the normal.
        TriangleMesh local;
        local.append(makeBox(Eigen::Vector3f(float(hook.thickness_mm), float(hook.width_mm), float(hook.beamLength_mm))),
                     Eigen::Affine3f(Eigen::Translation3f(float(outer - 0.5 * hook.thickness_mm), float(along),
                                                          float(tipZ - 0.5 * hook.beamLength_mm))));
        const double rampHeight = protrusion / std::tan(rad(hook.entranceAngle_deg));
        const double returnHeight = protrusion / std::tan(rad(hook.returnAngle_deg));
        const std::vector<Eigen::Vector2f> catchOutline{
            {float(outer), float(tipZ)},
            {float(outer + protrusion), float(tipZ - rampHeight)},
            {float(outer + protrusion), float(tipZ - rampHeight - hook.crestLength_mm)},
            {float(outer), float(tipZ - rampHeight - hook.crestLength_mm - returnHeight)}};
        local.append(makePrismXZ(catchOutline, float(hook.width_mm)),
                     Eigen::Affine3f(Eigen::Translation3f(0.0f, float(along), 0.0f)));
        HookMesh h;
        h.mesh.append(local, Eigen::Affine3f(Eigen::AngleAxisf(float(rad(placement.normal_deg)), Eigen::Vector3f::UnitZ())));
        const Eigen::Vector2d root = (outer - 0.5 * hook.thickness_mm) * n + along * t;
        h.root_mm = Eigen::Vector3d(root.x(), root.y(), tipZ - hook.beamLength_mm);
        h.normal = Eigen::Vector3d(n.x(), n.y(), 0.0);
        h.beamLength_mm = hook.beamLength_mm;
        out.hooks.push_back(std::move(h));

        if (axisAligned(placement.normal_deg)) {
            const double halfSlot = 0.5 * hook.width_mm + kSlotClearance_mm;
            slots.push_back(hookRect(placement.normal_deg, outer - hook.thickness_mm - kSlotClearance_mm, big,
                                     along - halfSlot, along + halfSlot));
            const double halfWindow = 0.5 * hook.width_mm + part.female.notchClearance_mm;
            windows.push_back(hookRect(placement.normal_deg, wall - 1.0, wall + hook.undercut_mm + kWindowBeyondCrest_mm,
                                       along - halfWindow, along + halfWindow));
        }
    }

    // Male: the plug below the seat face, the wider shoulder above it (part frame, z down).
    const Rect plug{-hx, hx, -hy, hy};
    const double shoulder = part.female.bodyClearance_mm + part.female.bodyChamfer_mm + kSeatLip_mm;
    const Rect head{-hx - shoulder, hx + shoulder, -hy - shoulder, hy + shoulder};
    addSolidWithHoles(out.maleBody, plug, slots, -body.seatDepth_mm, 0.0);
    addSolidWithHoles(out.maleBody, head, slots, -body.plugHeight_mm, -body.seatDepth_mm);

    // Female (female frame, z down from the rim): a wall ring around the opening, hook windows
    // below the latch lips, the floor under the ridges.
    const double ox = hx + part.female.bodyClearance_mm, oy = hy + part.female.bodyClearance_mm;
    const Rect opening{-ox, ox, -oy, oy};
    const Rect outerRect{-ox - kFemaleWall_mm, ox + kFemaleWall_mm, -oy - kFemaleWall_mm, oy + kFemaleWall_mm};
    const double lipBottom = part.female.latchChamfer_mm + part.female.latchWallHeight_mm;
    const double pocket = body.seatDepth_mm + hook.tipBelowBody_mm + part.female.ridgeHeight_mm;
    std::vector<Rect> windowed = windows;
    windowed.push_back(opening);
    addSolidWithHoles(out.female, outerRect, {opening}, 0.0, lipBottom);
    addSolidWithHoles(out.female, outerRect, windowed, lipBottom, pocket);
    addSolidWithHoles(out.female, outerRect, {}, pocket, pocket + kFemaleFloor_mm);
    out.femaleDepth_mm = pocket + kFemaleFloor_mm;
    out.gripHalfWidth_mm = head.y1;
    out.gripBottom_mm = body.seatDepth_mm;
    out.gripTop_mm = body.plugHeight_mm;
    return out;
}

} // namespace snapid::widgets::partviewer
