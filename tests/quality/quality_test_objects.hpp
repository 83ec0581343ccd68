// Objects and grasps shared by the quality suites: closed meshes with known
// surface integrals, random force-closure-ish grasps, and an object context.
#pragma once

#include "../wrench/canonical_grasps.hpp"

#include <inertigrasp/geometry/triangle_mesh.hpp>
#include <inertigrasp/quality/quality_metric.hpp>
#include <inertigrasp/wrench/contact.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace inertigrasp::test {

/// Cube [-a, a]^3, 12 outward triangles.
inline geometry::TriangleMesh cube_mesh(double a = 1.0) {
  geometry::TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) mesh.vertices.emplace_back(i & 1 ? a : -a, i & 2 ? a : -a, i & 4 ? a : -a);
  // Quads (counter-clockwise seen from outside), split into two triangles each.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({geometry::Index(q[0]), geometry::Index(q[1]), geometry::Index(q[2])});
    mesh.triangles.push_back({geometry::Index(q[0]), geometry::Index(q[2]), geometry::Index(q[3])});
  }
  return mesh;
}

/// UV sphere of radius r about the origin, outward triangles.
inline geometry::TriangleMesh uv_sphere_mesh(double r = 1.0, int rings = 48, int segments = 96) {
  geometry::TriangleMesh mesh;
  mesh.vertices.emplace_back(0, 0, r);
  for (int i = 1; i < rings; ++i) {
    const double theta = std::numbers::pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * std::numbers::pi * j / segments;
      mesh.vertices.emplace_back(r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
                                 r * std::cos(theta));
    }
  }
  mesh.vertices.emplace_back(0, 0, -r);
  const auto ring = [&](int i, int j) { return geometry::Index(1 + (i - 1) * segments + (j % segments)); };
  const auto south = geometry::Index(mesh.vertices.size() - 1);
  for (int j = 0; j < segments; ++j) {
    mesh.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i + 1 < rings; ++i) {
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
    mesh.triangles.push_back({ring(rings - 1, j), south, ring(rings - 1, j + 1)});
  }
  return mesh;
}

/// n contacts on the unit sphere with inward normals tilted by up to
/// `tilt` radians, random mu in [0.3, 1]: mostly force closure for n >= 3.
inline std::vector<wrench::Contact> random_sphere_grasp(std::mt19937& rng, int n, double tilt = 0.2) {
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> mu(0.3, 1.0);
  std::vector<wrench::Contact> contacts;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p(gauss(rng), gauss(rng), gauss(rng));
    p.normalize();
    Eigen::Vector3d d(gauss(rng), gauss(rng), gauss(rng));
    const Eigen::Vector3d normal = (-p + tilt * d.normalized()).normalized();
    contacts.push_back({p, normal, mu(rng), wrench::ContactModel::HardFinger, 0.0});
  }
  return contacts;
}

/// Rotates contact positions and normals about the origin.
inline std::vector<wrench::Contact> rotated(std::vector<wrench::Contact> contacts, const Eigen::Matrix3d& R) {
  for (auto& c : contacts) {
    c.position = R * c.position;
    c.normal = R * c.normal;
  }
  return contacts;
}

}  // namespace inertigrasp::test
