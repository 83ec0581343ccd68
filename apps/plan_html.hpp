// The self-contained HTML page of a plan (`inertigrasp view RESULT.json
// --html OUT`, `inertigrasp plan ... --html OUT`): the viewer script
// (apps/viewer, three.js bundled at build time) and the scene inlined, so
// the page opens from file:// with no network. The scene is the plan JSON
// (docs/cli.md; the viewer needs its "environment" and each grasp's
// "gripper_body") plus the object and obstacle triangles as base64 float32 /
// uint32 buffers (format in apps/viewer/src/scene_data.js and docs/cli.md,
// section "view").
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace inertigrasp::apps {

struct ViewerObstacle {
  std::string name;
  Eigen::Isometry3d X_OB = Eigen::Isometry3d::Identity();  ///< pose of the obstacle frame B in O
  geometry::TriangleMesh mesh;                             ///< in B, metres
};

/// Throws InputError naming `--html` when the tool was built without the
/// viewer (apps/viewer/CMakeLists.txt); commands call it before their work.
void require_viewer();

/// The page as text. `object` is in the object frame O, metres. Throws
/// InputError when a mesh has a non-finite vertex or an out-of-range index.
[[nodiscard]] std::string viewer_html(const nlohmann::json& plan, const geometry::TriangleMesh& object,
                                      const std::vector<ViewerObstacle>& obstacles);

/// Writes viewer_html(...) to `file`; throws InputError when it cannot.
void write_viewer_html(const nlohmann::json& plan, const geometry::TriangleMesh& object,
                       const std::vector<ViewerObstacle>& obstacles, const std::string& file);

}  // namespace inertigrasp::apps
