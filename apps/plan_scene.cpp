// The plan's scene as coloured meshes (plan_scene.hpp): tessellated gripper
// bodies, contact markers, the object and the obstacles.
#include "plan_scene.hpp"

#include <inertigrasp/planner/gripper_body.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace inertigrasp::apps {
namespace {

using Eigen::Vector3d;

/// Revolves a profile (radius, z), from the top pole (radius 0) to the
/// bottom pole (radius 0), about the z axis: a closed surface of
/// revolution, triangles counter-clockwise from outside.
geometry::TriangleMesh lathe(const std::vector<std::pair<double, double>>& profile, int segments) {
  geometry::TriangleMesh m;
  const int rings = static_cast<int>(profile.size()) - 2;
  m.vertices.emplace_back(0.0, 0.0, profile.front().second);
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / segments;
      const auto [r, z] = profile[static_cast<std::size_t>(i)];
      m.vertices.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
    }
  m.vertices.emplace_back(0.0, 0.0, profile.back().second);
  const auto bottom = static_cast<geometry::Index>(m.vertices.size() - 1);
  auto id = [&](int i, int j) { return static_cast<geometry::Index>(1 + (i - 1) * segments + (j % segments)); };
  for (int j = 0; j < segments; ++j) m.triangles.push_back({0, id(1, j), id(1, j + 1)});
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  for (int j = 0; j < segments; ++j) m.triangles.push_back({bottom, id(rings, j + 1), id(rings, j)});
  return m;
}

/// A capsule of radius r along local z from 0 to length (a sphere when 0).
geometry::TriangleMesh capsule_local(double r, double length, int half_rings = 6, int segments = 20) {
  std::vector<std::pair<double, double>> profile;
  for (int i = 0; i <= half_rings; ++i) {  // upper cap, shifted up by length
    const double theta = 0.5 * std::numbers::pi * i / half_rings;
    profile.emplace_back(r * std::sin(theta), length + r * std::cos(theta));
  }
  for (int i = length > 0.0 ? 0 : 1; i <= half_rings; ++i) {  // lower cap
    const double theta = 0.5 * std::numbers::pi + 0.5 * std::numbers::pi * i / half_rings;
    profile.emplace_back(r * std::sin(theta), r * std::cos(theta));
  }
  profile.front().first = profile.back().first = 0.0;
  return lathe(profile, segments);
}

geometry::TriangleMesh placed(geometry::TriangleMesh mesh, const Eigen::Isometry3d& X) {
  for (Vector3d& v : mesh.vertices) v = X * v;
  return mesh;
}

geometry::TriangleMesh sphere(const Vector3d& center, double r) {
  return placed(capsule_local(r, 0.0), Eigen::Isometry3d(Eigen::Translation3d(center)));
}

geometry::TriangleMesh capsule(const Vector3d& a, const Vector3d& b, double r) {
  const Vector3d axis = b - a;
  const double length = axis.norm();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = a;
  if (length > 0.0) X.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), axis / length).toRotationMatrix();
  return placed(capsule_local(r, length), X);
}

geometry::TriangleMesh box(const planner::OrientedBox& b) {
  geometry::TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1 ? 1.0 : -1.0) * b.half_extents.x(), (i & 2 ? 1.0 : -1.0) * b.half_extents.y(),
                            (i & 4 ? 1.0 : -1.0) * b.half_extents.z());
  // Two triangles per face, counter-clockwise seen from outside.
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return placed(std::move(m), b.X_OB);
}

}  // namespace

std::vector<ScenePart> plan_scene(const planner::Planner& planner, const planner::PlanResult& result,
                                  std::size_t best_k) {
  std::vector<ScenePart> scene;
  scene.push_back({"object", ScenePartKind::Object, -1, planner.object().mesh(), {0.78f, 0.76f, 0.70f}});
  const planner::Environment& environment = planner.collision_world().environment();
  for (std::size_t i = 0; i < environment.obstacles.size(); ++i)
    scene.push_back({"obstacle " + std::to_string(i) + " " + environment.obstacles[i].name, ScenePartKind::Obstacle,
                     -1, planner::mesh_in_object_frame(environment.obstacles[i]), {0.62f, 0.40f, 0.22f}});
  const planner::GripperDescription& gripper = planner.gripper();
  const std::size_t k = std::min(best_k, result.grasps.size());
  for (std::size_t rank = 0; rank < k; ++rank) {
    const planner::Grasp& grasp = result.grasps[rank].grasp;
    const planner::GripperBody body = planner::gripper_body(gripper, grasp);
    // The best grasp in a saturated blue, the others paler.
    const std::array<float, 3> color = rank == 0 ? std::array<float, 3>{0.15f, 0.40f, 0.90f}
                                                 : std::array<float, 3>{0.55f, 0.70f, 0.95f};
    const std::string prefix = "grasp " + std::to_string(rank) + " ";
    const int r = static_cast<int>(rank);
    for (std::size_t i = 0; i < body.fingertips.size(); ++i)
      scene.push_back({prefix + "fingertip " + std::to_string(i), ScenePartKind::Gripper, r,
                       sphere(body.fingertips[i].center, body.fingertips[i].radius), color});
    for (std::size_t i = 0; i < body.links.size(); ++i)
      scene.push_back({prefix + "link " + std::to_string(i), ScenePartKind::Gripper, r,
                       capsule(body.links[i].a, body.links[i].b, body.links[i].radius), color});
    scene.push_back({prefix + "palm", ScenePartKind::Gripper, r, box(body.palm), color});
    // Contact markers: big enough to show beside the fingertip that touches there.
    for (std::size_t i = 0; i < grasp.contacts.size(); ++i)
      scene.push_back({prefix + "contact " + std::to_string(i), ScenePartKind::Contact, r,
                       sphere(grasp.contacts[i].position, 0.45 * gripper.fingertip_radius), {0.92f, 0.12f, 0.08f}});
  }
  return scene;
}

}  // namespace inertigrasp::apps
