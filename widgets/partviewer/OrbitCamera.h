// SPDX-License-Identifier: Apache-2.0
// An orbit camera around a target point (z up): orbit, pan, zoom, fit, preset views, clip planes.
#pragma once

#include "partviewer/TriangleMesh.h"

#include <Eigen/Geometry>

namespace snapid::widgets::partviewer {

enum class ViewPreset { Front, Side, Top, Iso };

class OrbitCamera {
public:
    /// Camera position = target + distance * (cos el cos az, cos el sin az, sin el).
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    double distance_m = 1.5;
    double azimuth_deg = -60.0;
    double elevation_deg = 25.0;
    double fovY_deg = 35.0;

    Eigen::Vector3d eye() const;
    Eigen::Matrix4d view() const;
    /// Perspective projection; `near_m` and `far_m` from clipRange().
    Eigen::Matrix4d projection(double aspect, double near_m, double far_m) const;
    /// Near and far planes that hold a sphere of `sceneRadius_m` around `sceneCentre` with a
    /// usable depth resolution: near never below 1/200 of the distance (a 24-bit depth buffer then
    /// still separates 0.1 mm at a close-up).
    std::pair<double, double> clipRange(const Eigen::Vector3d& sceneCentre, double sceneRadius_m) const;

    /// Turns about the target: `dx_px`, `dy_px` of mouse motion.
    void orbit(double dx_px, double dy_px);
    /// Moves the target in the view plane so that the point under the cursor follows it.
    void pan(double dx_px, double dy_px, double viewportHeight_px);
    /// Zooms by `steps` wheel notches (positive: closer).
    void zoom(double steps);
    /// Frames a sphere so that it fills the view (keeps the direction).
    void fit(const Eigen::Vector3d& centre, double radius_m, double aspect = 1.0);
    void fit(const Bounds& bounds, double aspect = 1.0) { fit(bounds.centre(), bounds.radius(), aspect); }
    /// front: from -y looking +y; side: from +x looking -x; top: from +z; iso: from (+x, -y, +z).
    void setPreset(ViewPreset preset);
};

} // namespace snapid::widgets::partviewer
