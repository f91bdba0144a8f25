// SPDX-License-Identifier: Apache-2.0
#include "partviewer/TriangleMesh.h"

#include <cmath>
#include <numbers>

namespace snapid::widgets::partviewer {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// One flat quad (a, b, c, d counter-clockwise seen from outside) with its own four vertices.
void addQuad(TriangleMesh& m, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
             const Eigen::Vector3f& d) {
    const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (const auto& p : {a, b, c, d}) {
        m.positions.push_back(p);
        m.normals.push_back(n);
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

void addTriangle(TriangleMesh& m, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
    const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (const auto& p : {a, b, c}) {
        m.positions.push_back(p);
        m.normals.push_back(n);
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
}

} // namespace

void TriangleMesh::append(const TriangleMesh& other, const Eigen::Affine3f& transform) {
    const auto base = static_cast<std::uint32_t>(positions.size());
    const Eigen::Matrix3f normalMatrix = transform.linear().inverse().transpose();
    for (std::size_t i = 0; i < other.positions.size(); ++i) {
        positions.push_back(transform * other.positions[i]);
        normals.push_back((normalMatrix * other.normals[i]).normalized());
    }
    for (const auto index : other.indices) indices.push_back(base + index);
}

Bounds TriangleMesh::bounds() const {
    Bounds b;
    for (const auto& p : positions) b.add(p.cast<double>());
    return b;
}

TriangleMesh makeBox(const Eigen::Vector3f& size) {
    const Eigen::Vector3f h = 0.5f * size;
    auto v = [&](float sx, float sy, float sz) { return Eigen::Vector3f(sx * h.x(), sy * h.y(), sz * h.z()); };
    TriangleMesh m;
    addQuad(m, v(1, -1, -1), v(1, 1, -1), v(1, 1, 1), v(1, -1, 1));      // +x
    addQuad(m, v(-1, 1, -1), v(-1, -1, -1), v(-1, -1, 1), v(-1, 1, 1));  // -x
    addQuad(m, v(1, 1, -1), v(-1, 1, -1), v(-1, 1, 1), v(1, 1, 1));      // +y
    addQuad(m, v(-1, -1, -1), v(1, -1, -1), v(1, -1, 1), v(-1, -1, 1));  // -y
    addQuad(m, v(-1, -1, 1), v(1, -1, 1), v(1, 1, 1), v(-1, 1, 1));      // +z
    addQuad(m, v(-1, 1, -1), v(1, 1, -1), v(1, -1, -1), v(-1, -1, -1));  // -z
    return m;
}

TriangleMesh makeCylinder(float radius, float length, int segments) {
    TriangleMesh m;
    const float z0 = -0.5f * length, z1 = 0.5f * length;
    // Side: smooth normals, one ring of vertices at each end.
    for (int i = 0; i <= segments; ++i) {
        const float a = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
        const Eigen::Vector3f n(std::cos(a), std::sin(a), 0.0f);
        m.positions.push_back(Eigen::Vector3f(radius * n.x(), radius * n.y(), z0));
        m.normals.push_back(n);
        m.positions.push_back(Eigen::Vector3f(radius * n.x(), radius * n.y(), z1));
        m.normals.push_back(n);
    }
    for (int i = 0; i < segments; ++i) {
        const auto k = static_cast<std::uint32_t>(2 * i);
        m.indices.insert(m.indices.end(), {k, k + 2, k + 3, k, k + 3, k + 1});
    }
    // Caps: flat, fanned around a centre vertex.
    for (const float z : {z0, z1}) {
        const Eigen::Vector3f n(0.0f, 0.0f, z > 0.0f ? 1.0f : -1.0f);
        const auto centre = static_cast<std::uint32_t>(m.positions.size());
        m.positions.push_back(Eigen::Vector3f(0.0f, 0.0f, z));
        m.normals.push_back(n);
        for (int i = 0; i <= segments; ++i) {
            const float a = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
            m.positions.push_back(Eigen::Vector3f(radius * std::cos(a), radius * std::sin(a), z));
            m.normals.push_back(n);
        }
        for (int i = 0; i < segments; ++i) {
            const auto a = centre + 1 + static_cast<std::uint32_t>(i);
            if (z > 0.0f)
                m.indices.insert(m.indices.end(), {centre, a, a + 1});
            else
                m.indices.insert(m.indices.end(), {centre, a + 1, a});
        }
    }
    return m;
}

TriangleMesh makeSphere(float radius, int rings, int segments) {
    TriangleMesh m;
    for (int r = 0; r <= rings; ++r) {
        const float polar = kPi * static_cast<float>(r) / static_cast<float>(rings);
        for (int s = 0; s <= segments; ++s) {
            const float a = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(segments);
            const Eigen::Vector3f n(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar));
            m.positions.push_back(radius * n);
            m.normals.push_back(n);
        }
    }
    const auto stride = static_cast<std::uint32_t>(segments + 1);
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const auto k = static_cast<std::uint32_t>(r) * stride + static_cast<std::uint32_t>(s);
            m.indices.insert(m.indices.end(), {k, k + stride, k + stride + 1, k, k + stride + 1, k + 1});
        }
    return m;
}

TriangleMesh makeCone(float radius, float height, int segments) {
    TriangleMesh m;
    const Eigen::Vector3f tip(0.0f, 0.0f, height);
    const float slope = radius / height;
    for (int i = 0; i < segments; ++i) {
        const float a0 = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
        const float a1 = 2.0f * kPi * static_cast<float>(i + 1) / static_cast<float>(segments);
        const float am = 0.5f * (a0 + a1);
        const Eigen::Vector3f p0(radius * std::cos(a0), radius * std::sin(a0), 0.0f);
        const Eigen::Vector3f p1(radius * std::cos(a1), radius * std::sin(a1), 0.0f);
        const auto base = static_cast<std::uint32_t>(m.positions.size());
        for (const auto& [p, a] : {std::pair{p0, a0}, std::pair{p1, a1}, std::pair{tip, am}}) {
            m.positions.push_back(p);
            m.normals.push_back(Eigen::Vector3f(std::cos(a), std::sin(a), slope).normalized());
        }
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
        addTriangle(m, Eigen::Vector3f::Zero(), p1, p0);
    }
    return m;
}

TriangleMesh makePrismXZ(const std::vector<Eigen::Vector2f>& outline, float depth) {
    TriangleMesh m;
    const float y0 = -0.5f * depth, y1 = 0.5f * depth;
    const auto n = outline.size();
    double twiceArea = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const auto& a = outline[i];
        const auto& b = outline[(i + 1) % n];
        twiceArea += double(a.x()) * b.y() - double(b.x()) * a.y();
    }
    const bool reversed = twiceArea < 0.0; // accept either winding
    auto at = [&](std::size_t i, float y) {
        const auto& p = outline[reversed ? n - 1 - i : i];
        return Eigen::Vector3f(p.x(), y, p.y());
    };
    // Counter-clockwise in (x, z) seen from -y: the cap at y0 faces -y, the one at y1 faces +y.
    for (std::size_t i = 1; i + 1 < n; ++i) {
        addTriangle(m, at(0, y0), at(i, y0), at(i + 1, y0));
        addTriangle(m, at(0, y1), at(i + 1, y1), at(i, y1));
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        addQuad(m, at(i, y0), at(i, y1), at(j, y1), at(j, y0));
    }
    return m;
}

} // namespace snapid::widgets::partviewer
