// SPDX-License-Identifier: Apache-2.0
// A triangle mesh on the CPU (positions, normals, indices) and the primitive shapes the viewer draws.
#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace snapid::widgets::partviewer {

/// Axis-aligned bounds; empty until a point is added.
struct Bounds {
    Eigen::Vector3d min{1e300, 1e300, 1e300};
    Eigen::Vector3d max{-1e300, -1e300, -1e300};

    bool empty() const { return min.x() > max.x(); }
    void add(const Eigen::Vector3d& p) {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
    void add(const Bounds& other) {
        if (!other.empty()) {
            add(other.min);
            add(other.max);
        }
    }
    Eigen::Vector3d centre() const { return 0.5 * (min + max); }
    double radius() const { return empty() ? 0.0 : 0.5 * (max - min).norm(); }
};

/// Triangles with one normal per vertex; units are whatever the source used (the viewer scales).
struct TriangleMesh {
    std::vector<Eigen::Vector3f> positions;
    std::vector<Eigen::Vector3f> normals;
    std::vector<std::uint32_t> indices; ///< three per triangle

    std::size_t triangleCount() const { return indices.size() / 3; }
    bool empty() const { return indices.empty(); }
    /// Appends `other` transformed by `transform` (normals by its rotation part).
    void append(const TriangleMesh& other, const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());
    Bounds bounds() const;
};

/// A box centred at the origin with the given full edge lengths (flat-shaded faces).
TriangleMesh makeBox(const Eigen::Vector3f& size);
/// A closed cylinder along z, centred at the origin (URDF convention).
TriangleMesh makeCylinder(float radius, float length, int segments = 32);
/// A sphere centred at the origin.
TriangleMesh makeSphere(float radius, int rings = 12, int segments = 24);
/// A cone along +z: base (radius) at z = 0, tip at z = height.
TriangleMesh makeCone(float radius, float height, int segments = 24);
/// A prism: the convex polygon `outline` (in the xz plane, as (x, z), either winding) extruded
/// along y from -depth/2 to +depth/2 (flat-shaded).
TriangleMesh makePrismXZ(const std::vector<Eigen::Vector2f>& outline, float depth);

} // namespace snapid::widgets::partviewer
