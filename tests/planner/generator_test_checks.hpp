// Shared checks for the generator tests: the invariants every generated
// grasp must satisfy whatever the generator (fingertip centres exactly R_f
// from the surface, contacts = closest points with inward unit normals, the
// grasp frame orthonormal and right-handed with the centres in its plane
// z_G = 0, the gripper's spacing and opening respected), checked with the
// object's own closest-point query (an independent code path from the
// generators' marching), plus small solids.
#pragma once

#include "analytic_meshes.hpp"

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/generator.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

namespace inertigrasp::planner::test {

inline std::shared_ptr<const geometry::GraspObject> object_from(const geometry::TriangleMesh& mesh,
                                                                const std::string& name) {
  return geometry::GraspObject::from_mesh(mesh, {}, name);
}

/// UV sphere of radius r centred on the origin (rings x segments quads).
inline geometry::TriangleMesh uv_sphere_mesh(double r, int rings, int segments) {
  geometry::TriangleMesh m;
  m.vertices.emplace_back(0.0, 0.0, r);
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = std::numbers::pi * i / rings, ph = 2 * std::numbers::pi * j / segments;
      m.vertices.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
    }
  m.vertices.emplace_back(0.0, 0.0, -r);
  const auto south = static_cast<geometry::Index>(m.vertices.size() - 1);
  auto id = [&](int i, int j) { return static_cast<geometry::Index>(1 + (i - 1) * segments + (j % segments)); };
  for (int j = 0; j < segments; ++j) m.triangles.push_back({0, id(1, j), id(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  for (int j = 0; j < segments; ++j) m.triangles.push_back({south, id(rings - 1, j + 1), id(rings - 1, j)});
  return m;
}

/// Every invariant of a generated grasp; `where` names it in failures.
inline void expect_valid_grasp(const Grasp& g, const geometry::GraspObject& object, const GripperDescription& gripper,
                               const std::string& where) {
  const double Rf = gripper.fingertip_radius;
  const auto n = static_cast<std::size_t>(gripper.fingertips());
  ASSERT_EQ(g.contacts.size(), n) << where;
  ASSERT_EQ(g.fingertip_centers.size(), n) << where;
  const Eigen::Matrix3d R = g.X_OG.linear();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12) << where;
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12) << where;
  const Eigen::Vector3d o = g.X_OG.translation();
  const Eigen::Vector3d Z = R.col(2);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& x = g.fingertip_centers[i];
    const geometry::ClosestPoint cp = object.rays().closest_point(x);
    EXPECT_NEAR(cp.distance, Rf, 1e-9 * Rf) << where << " fingertip " << i;
    EXPECT_NEAR((g.contacts[i].position - x).norm(), Rf, 1e-9 * Rf) << where << " fingertip " << i;
    EXPECT_LT((g.contacts[i].position - cp.point).norm(), 1e-6 * Rf) << where << " contact " << i << " is not the closest point";
    EXPECT_NEAR(g.contacts[i].normal.norm(), 1.0, 1e-12) << where;
    EXPECT_LT((g.contacts[i].normal - (g.contacts[i].position - x) / Rf).norm(), 1e-8) << where << " normal not inward";
    EXPECT_NEAR((x - o).dot(Z), 0.0, 1e-9 * Rf + 1e-12) << where << " centre " << i << " off the grasp plane";
  }
  switch (gripper.kind) {
    case GripperKind::TwoFingerThreeContact: {
      const Eigen::Vector3d& p1 = g.fingertip_centers[0], &p2 = g.fingertip_centers[1], &p3 = g.fingertip_centers[2];
      EXPECT_NEAR((p1 - p2).norm(), gripper.finger_spacing, 1e-9 * gripper.finger_spacing) << where;
      EXPECT_LT((R.col(1) - (p1 - p2).normalized()).norm(), 1e-9) << where << " Y_G is not (P1'-P2')/R";
      const Eigen::Vector3d mid = 0.5 * (p1 + p2);
      EXPECT_LT((o - 0.5 * (p3 + mid)).norm(), 1e-12) << where << " origin is not mid(P3', mid(P1', P2'))";
      const double opening = (p3 - mid).norm();
      EXPECT_LE(opening, gripper.max_opening * (1 + 1e-12)) << where;
      EXPECT_GE(opening, gripper.min_opening) << where;
      EXPECT_GT((p3 - mid).normalized().dot(R.col(0)), 1.0 - 1e-9) << where << " thumb not along +X_G";
      break;
    }
    case GripperKind::ParallelJaw: {
      const double opening = (g.fingertip_centers[1] - g.fingertip_centers[0]).norm();
      EXPECT_LE(opening, gripper.max_opening * (1 + 1e-12)) << where;
      EXPECT_GE(opening, gripper.min_opening) << where;
      EXPECT_GT((g.fingertip_centers[1] - g.fingertip_centers[0]).normalized().dot(R.col(0)), 1.0 - 1e-9) << where;
      break;
    }
    case GripperKind::ThreeFinger: {
      const Eigen::Vector3d &a = g.fingertip_centers[0], &b = g.fingertip_centers[1], &c = g.fingertip_centers[2];
      const double diameter = (b - a).norm() * (c - b).norm() * (a - c).norm() / (b - a).cross(c - a).norm();
      EXPECT_LE(diameter, gripper.max_opening * (1 + 1e-12)) << where;
      EXPECT_GE(diameter, gripper.min_opening) << where;
      for (std::size_t i = 0; i < 3; ++i) {
        const Eigen::Vector3d d = g.fingertip_centers[i] - o;
        EXPECT_LE(d.norm(), 0.5 * gripper.max_opening * (1 + 1e-12)) << where;
        const double angle = 2.0 * std::numbers::pi * static_cast<double>(i) / 3.0;
        const Eigen::Vector3d expected = std::cos(angle) * R.col(0) + std::sin(angle) * R.col(1);
        EXPECT_GT(d.normalized().dot(expected), 1.0 - 1e-9) << where << " finger " << i << " not at 120 deg";
      }
      break;
    }
  }
}

inline GripperDescription gripper_of(GripperKind kind) {
  GripperDescription g;
  g.kind = kind;
  g.name = to_string(kind);
  return g;
}

}  // namespace inertigrasp::planner::test
