// The plan as coloured triangle meshes, for the pictures `inertigrasp plan`
// writes (--glb, --png): the object, the obstacles, the gripper's collision
// body (gripper_body.hpp: fingertip spheres, link capsules, the palm box) at
// the best k grasps, and small spheres at the contact points. Spheres and
// capsules are tessellated here (UV spheres, capped cylinders); everything
// is in the object frame, metres, triangles counter-clockwise from outside.
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>
#include <inertigrasp/planner/plan.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace inertigrasp::apps {

enum class ScenePartKind { Object, Obstacle, Gripper, Contact };

struct ScenePart {
  std::string name;  ///< "object", "obstacle 0 wall", "grasp 0 palm", "grasp 0 contact 1", ...
  ScenePartKind kind = ScenePartKind::Object;
  int grasp = -1;    ///< rank of the grasp (0 = best) for gripper and contact parts
  geometry::TriangleMesh mesh;
  std::array<float, 3> color{0.7f, 0.7f, 0.7f};  ///< linear RGB in [0, 1]
};

/// The scene of the best `best_k` grasps (fewer when the plan has fewer).
[[nodiscard]] std::vector<ScenePart> plan_scene(const planner::Planner& planner, const planner::PlanResult& result,
                                                std::size_t best_k);

/// Writes the scene as a binary glTF 2.0 file with assimp's "glb2" exporter:
/// one mesh, one material (its colour) and one node per part. Throws
/// InputError when the file cannot be written.
void write_plan_glb(const std::vector<ScenePart>& scene, const std::string& file);

/// Ray-traces the scene (Embree, through geometry::RayScene) looking at the
/// best grasp (the object alone when the plan has none), Lambert shading,
/// and writes a width x height RGB PNG. Throws InputError when the file
/// cannot be written.
void write_plan_png(const std::vector<ScenePart>& scene, const planner::PlanResult& result, const std::string& file,
                    int width = 640, int height = 480);

}  // namespace inertigrasp::apps
