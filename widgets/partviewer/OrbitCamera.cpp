// SPDX-License-Identifier: Apache-2.0
#include "partviewer/OrbitCamera.h"

#include <algorithm>
#include <cmath>

namespace snapid::widgets::partviewer {

namespace {
constexpr double kDegPerPixel = 0.4;
constexpr double kZoomPerStep = 1.15;
constexpr double kMaxElevation_deg = 89.5; // keeps the up vector defined straight above
constexpr double kMinDistance_m = 0.005;
constexpr double kMaxDistance_m = 50.0;
double rad(double deg) { return deg * EIGEN_PI / 180.0; }
} // namespace

Eigen::Vector3d OrbitCamera::eye() const {
    const double az = rad(azimuth_deg), el = rad(elevation_deg);
    return target + distance_m * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

Eigen::Matrix4d OrbitCamera::view() const {
    const Eigen::Vector3d e = eye();
    const Eigen::Vector3d f = (target - e).normalized();
    const Eigen::Vector3d s = f.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d u = s.cross(f);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<1, 3>(0, 0) = s.transpose();
    m.block<1, 3>(1, 0) = u.transpose();
    m.block<1, 3>(2, 0) = -f.transpose();
    m(0, 3) = -s.dot(e);
    m(1, 3) = -u.dot(e);
    m(2, 3) = f.dot(e);
    return m;
}

Eigen::Matrix4d OrbitCamera::projection(double aspect, double n, double f) const {
    const double t = 1.0 / std::tan(0.5 * rad(fovY_deg));
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    p(0, 0) = t / aspect;
    p(1, 1) = t;
    p(2, 2) = (f + n) / (n - f);
    p(2, 3) = 2.0 * f * n / (n - f);
    p(3, 2) = -1.0;
    return p;
}

std::pair<double, double> OrbitCamera::clipRange(const Eigen::Vector3d& centre, double radius) const {
    const double toCentre = (centre - eye()).norm();
    const double farPlane = std::max(toCentre + radius, distance_m * 1.01) * 1.05;
    const double nearPlane = std::max(toCentre - radius, distance_m / 200.0);
    return {std::min(nearPlane, farPlane * 0.5), farPlane};
}

void OrbitCamera::orbit(double dx_px, double dy_px) {
    azimuth_deg = std::remainder(azimuth_deg - dx_px * kDegPerPixel, 360.0);
    elevation_deg = std::clamp(elevation_deg + dy_px * kDegPerPixel, -kMaxElevation_deg, kMaxElevation_deg);
}

void OrbitCamera::pan(double dx_px, double dy_px, double viewportHeight_px) {
    const Eigen::Matrix4d v = view();
    const Eigen::Vector3d right = v.block<1, 3>(0, 0).transpose();
    const Eigen::Vector3d up = v.block<1, 3>(1, 0).transpose();
    const double metresPerPixel = 2.0 * distance_m * std::tan(0.5 * rad(fovY_deg)) / std::max(1.0, viewportHeight_px);
    target += (-dx_px * right + dy_px * up) * metresPerPixel;
}

void OrbitCamera::zoom(double steps) {
    distance_m = std::clamp(distance_m / std::pow(kZoomPerStep, steps), kMinDistance_m, kMaxDistance_m);
}

void OrbitCamera::fit(const Eigen::Vector3d& centre, double radius, double aspect) {
    target = centre;
    const double halfFov = 0.5 * rad(fovY_deg);
    const double halfFovX = std::atan(std::tan(halfFov) * std::max(aspect, 1e-3));
    const double limiting = std::min(halfFov, halfFovX);
    distance_m = std::clamp(std::max(radius, 1e-3) / std::sin(limiting), kMinDistance_m, kMaxDistance_m);
}

void OrbitCamera::setPreset(ViewPreset preset) {
    switch (preset) {
    case ViewPreset::Front: azimuth_deg = -90.0; elevation_deg = 0.0; break;
    case ViewPreset::Side: azimuth_deg = 0.0; elevation_deg = 0.0; break;
    case ViewPreset::Top: azimuth_deg = -90.0; elevation_deg = kMaxElevation_deg; break;
    case ViewPreset::Iso: azimuth_deg = -45.0; elevation_deg = 30.0; break;
    }
}

} // namespace snapid::widgets::partviewer
