// Closed test solids with known mass properties, for any test or benchmark:
// axis-aligned boxes, the corner and the regular tetrahedron, regular N-gon
// prisms, an L-shaped prism, an icosphere, plus a rigid transform, an orientation flip and
// random rotations.
// Every generator returns a closed, manifold geometry::TriangleMesh with
// triangles counter-clockwise seen from outside (outward normals). Closed
// forms of their volumes and inertia tensors: docs/algorithms.md section 1.
// Header-only so that inertigrasp_test_support stays an INTERFACE target.
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <vector>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>

namespace inertigrasp::test {

/// The box [min, max] (min < max componentwise): 8 vertices, 12 triangles.
/// A zero extent on some axis gives a flat, closed "box" of zero volume.
inline geometry::TriangleMesh box_mesh(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  geometry::TriangleMesh mesh;
  // Vertex i has x from bit 0, y from bit 1, z from bit 2.
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back((i & 1) ? max.x() : min.x(), (i & 2) ? max.y() : min.y(),
                               (i & 4) ? max.z() : min.z());
  // Two triangles per face, each quad listed counter-clockwise from outside.
  const geometry::Index quads[6][4] = {
      {0, 2, 3, 1},  // z = min, normal -z
      {4, 5, 7, 6},  // z = max, normal +z
      {0, 1, 5, 4},  // y = min, normal -y
      {2, 6, 7, 3},  // y = max, normal +y
      {0, 4, 6, 2},  // x = min, normal -x
      {1, 3, 7, 5},  // x = max, normal +x
  };
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

/// Icosphere of radius r: an icosahedron subdivided `levels` times, vertices
/// pushed to the sphere. 20 * 4^levels triangles, outward.
inline geometry::TriangleMesh icosphere(double r, int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  geometry::TriangleMesh m;
  m.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<geometry::Index, geometry::Index>, geometry::Index> midpoint;
    auto mid = [&](geometry::Index a, geometry::Index b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      m.vertices.push_back(0.5 * (m.vertices[a] + m.vertices[b]));
      const geometry::Index id = static_cast<geometry::Index>(m.vertices.size() - 1);
      midpoint.emplace(key, id);
      return id;
    };
    std::vector<geometry::Triangle> next;
    for (const geometry::Triangle& f : m.triangles) {
      const geometry::Index ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    m.triangles = std::move(next);
  }
  for (Eigen::Vector3d& v : m.vertices) v = r * v.normalized();
  return m;
}

/// Box of the given size centred on the origin.
inline geometry::TriangleMesh centered_box_mesh(const Eigen::Vector3d& size) {
  return box_mesh(-0.5 * size, 0.5 * size);
}

/// The tetrahedron (0, s e_x, s e_y, s e_z).
inline geometry::TriangleMesh corner_tetrahedron_mesh(double scale = 1.0) {
  geometry::TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {scale, 0, 0}, {0, scale, 0}, {0, 0, scale}};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return mesh;
}

/// Regular tetrahedron of edge length `edge`, centred on the origin
/// (alternate corners of a cube).
inline geometry::TriangleMesh regular_tetrahedron_mesh(double edge = 1.0) {
  const double h = edge / (2.0 * std::numbers::sqrt2);
  geometry::TriangleMesh mesh;
  mesh.vertices = {{h, h, h}, {h, -h, -h}, {-h, h, -h}, {-h, -h, h}};
  mesh.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  return mesh;
}

/// Right prism over the regular N-gon (N >= 3) of circumradius `radius` in
/// the xy-plane, vertex k at angle 2 pi k / N, axis z, z in [-h/2, h/2].
/// `layers` >= 1 splits the sides into that many stacked rings; each cap is
/// a fan around its centre. Triangles: 2 N layers + 2 N.
inline geometry::TriangleMesh prism_mesh(int sides, double radius, double height, int layers = 1) {
  if (sides < 3 || layers < 1) throw std::invalid_argument("prism_mesh: needs sides >= 3 and layers >= 1");
  const auto n = static_cast<geometry::Index>(sides);
  const auto rings = static_cast<geometry::Index>(layers) + 1;
  geometry::TriangleMesh mesh;
  for (geometry::Index r = 0; r < rings; ++r) {
    const double z = -0.5 * height + height * static_cast<double>(r) / static_cast<double>(layers);
    for (geometry::Index k = 0; k < n; ++k) {
      const double angle = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(sides);
      mesh.vertices.emplace_back(radius * std::cos(angle), radius * std::sin(angle), z);
    }
  }
  const geometry::Index bottom_centre = rings * n, top_centre = rings * n + 1;
  mesh.vertices.emplace_back(0.0, 0.0, -0.5 * height);
  mesh.vertices.emplace_back(0.0, 0.0, 0.5 * height);
  auto at = [n](geometry::Index ring, geometry::Index k) { return ring * n + k % n; };
  for (geometry::Index r = 0; r + 1 < rings; ++r) {
    for (geometry::Index k = 0; k < n; ++k) {
      // Side quad (k, k+1) between rings r and r+1, counter-clockwise seen
      // from outside: the vertices go round counter-clockwise seen from +z.
      mesh.triangles.push_back({at(r, k), at(r, k + 1), at(r + 1, k + 1)});
      mesh.triangles.push_back({at(r, k), at(r + 1, k + 1), at(r + 1, k)});
    }
  }
  for (geometry::Index k = 0; k < n; ++k) {
    mesh.triangles.push_back({bottom_centre, at(0, k + 1), at(0, k)});             // normal -z
    mesh.triangles.push_back({top_centre, at(rings - 1, k), at(rings - 1, k + 1)});  // normal +z
  }
  return mesh;
}

/// Right prism over an L: the union of [0, 3u] x [0, u] and [0, u] x [0, 3u]
/// in the xy-plane, z in [0, height]; 12 vertices, 20 triangles (each cap a
/// fan from the corner (0, 0), which sees the whole L). Not centrally
/// symmetric, so its centre of mass, (1.1 u, 1.1 u, h / 2) (area 5 u^2), is
/// neither the axis-aligned box centre (1.5 u, 1.5 u, h / 2) nor the centre
/// (u, u, h / 2) of its box in the principal frame, whose axes are z and
/// (1, +-1, 0) / sqrt 2 (the L is symmetric about x = y): along (1, 1) it
/// spans [0, 4u / sqrt 2], along (1, -1) [-3u / sqrt 2, 3u / sqrt 2].
inline geometry::TriangleMesh l_prism_mesh(double unit, double height) {
  const double corners[6][2] = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};  // counter-clockwise from +z
  geometry::TriangleMesh mesh;
  for (const double z : {0.0, height})
    for (const auto& c : corners) mesh.vertices.emplace_back(unit * c[0], unit * c[1], z);
  const geometry::Index n = 6;
  for (geometry::Index k = 0; k < n; ++k) {
    const geometry::Index next = (k + 1) % n;
    mesh.triangles.push_back({k, next, n + next});
    mesh.triangles.push_back({k, n + next, n + k});
  }
  for (geometry::Index k = 1; k + 1 < n; ++k) {
    mesh.triangles.push_back({0, k + 1, k});          // z = 0, normal -z
    mesh.triangles.push_back({n, n + k, n + k + 1});  // z = height, normal +z
  }
  return mesh;
}

/// `mesh` with every vertex mapped by the rigid transform X (x -> R x + t).
inline geometry::TriangleMesh transformed(geometry::TriangleMesh mesh, const Eigen::Isometry3d& X) {
  for (Eigen::Vector3d& v : mesh.vertices) v = X * v;
  return mesh;
}

/// `mesh` with every triangle's orientation reversed (normals inward).
inline geometry::TriangleMesh inverted(geometry::TriangleMesh mesh) {
  for (geometry::Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
}

/// A rotation uniformly distributed over SO(3) (normalised Gaussian quaternion).
inline Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  q.normalize();
  return q.toRotationMatrix();
}

/// A random rigid transform: uniform rotation, translation uniform in the
/// cube [-max_offset, max_offset]^3.
inline Eigen::Isometry3d random_rigid_transform(std::mt19937_64& rng, double max_offset) {
  std::uniform_real_distribution<double> offset(-max_offset, max_offset);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = random_rotation(rng);
  X.translation() = Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
  return X;
}

}  // namespace inertigrasp::test
