// `inertigrasp plan --png OUT`: a picture of the best grasp. The scene's
// parts are merged into one mesh and ray-traced with Embree (through
// geometry::RayScene, one primary ray per pixel, in parallel), shaded with
// Lambert's cosine law under a head light and a key light, and written by
// the small PNG encoder (png_writer.hpp). No GPU, no display.
//
// Camera: it looks at the object and best gripper from the side of the double
// finger, raised towards the palm and turned a little towards the closing
// direction, dir = (0.25 X_G + 0.75 Y_G + 0.45 Z_G) normalised, with Z_G up
// on the picture (the gripper comes from the top), 40 degree vertical field
// of view, far enough to frame the object and that gripper.
#include "plan_scene.hpp"
#include "png_writer.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/ray_scene.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace inertigrasp::apps {

void write_plan_png(const std::vector<ScenePart>& scene, const planner::PlanResult& result, const std::string& file,
                    int width, int height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw InputError("PNG size " + std::to_string(width) + "x" + std::to_string(height) + " (accepted: 16..8192)");

  // One mesh; part_of[t] = the part triangle t came from.
  geometry::TriangleMesh merged;
  std::vector<std::uint32_t> part_of;
  for (std::size_t p = 0; p < scene.size(); ++p) {
    const auto base = static_cast<geometry::Index>(merged.vertices.size());
    merged.vertices.insert(merged.vertices.end(), scene[p].mesh.vertices.begin(), scene[p].mesh.vertices.end());
    for (const auto& t : scene[p].mesh.triangles) {
      merged.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
      part_of.push_back(static_cast<std::uint32_t>(p));
    }
  }

  // Without a grasp the object alone, seen in its own frame's axes.
  const Eigen::Isometry3d X = result.grasps.empty() ? Eigen::Isometry3d::Identity() : result.grasps.front().grasp.X_OG;
  const Eigen::Vector3d x = X.linear().col(0), y = X.linear().col(1), z = X.linear().col(2);
  // Frame the object and the best gripper: the centre of their bounding
  // box, and the radius of the sphere about it holding them.
  Eigen::AlignedBox3d bounds;
  for (const ScenePart& part : scene)
    if (part.kind == ScenePartKind::Object || part.grasp == 0)
      for (const Eigen::Vector3d& v : part.mesh.vertices) bounds.extend(v);
  const Eigen::Vector3d center = bounds.center();
  double radius = 0.0;
  for (const ScenePart& part : scene)
    if (part.kind == ScenePartKind::Object || part.grasp == 0)
      for (const Eigen::Vector3d& v : part.mesh.vertices) radius = std::max(radius, (v - center).norm());
  const Eigen::Vector3d dir = (0.25 * x + 0.75 * y + 0.45 * z).normalized();
  const double half_fov = 20.0 * std::numbers::pi / 180.0;
  const double distance = 1.05 * radius / std::sin(half_fov);
  const Eigen::Vector3d eye = center + distance * dir;
  const Eigen::Vector3d forward = -dir;
  const Eigen::Vector3d right = forward.cross(z).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const double tan_half = std::tan(half_fov);
  const double aspect = static_cast<double>(width) / height;

  const auto w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
  std::vector<geometry::Ray> rays(w * h);
  for (std::size_t j = 0; j < h; ++j)
    for (std::size_t i = 0; i < w; ++i) {
      const double sx = (2.0 * (static_cast<double>(i) + 0.5) / width - 1.0) * tan_half * aspect;
      const double sy = (1.0 - 2.0 * (static_cast<double>(j) + 0.5) / height) * tan_half;
      geometry::Ray& ray = rays[j * w + i];
      ray.origin = eye;
      ray.direction = (forward + sx * right + sy * up).normalized();
    }
  std::vector<std::optional<geometry::RayHit>> hits(rays.size());
  const geometry::RayScene tracer(std::move(merged));
  tracer.first_hits(rays, hits, true);

  // Key light from above, behind the camera's right shoulder.
  const Eigen::Vector3d key = (0.5 * right + 0.8 * up + 0.6 * dir).normalized();
  std::vector<std::uint8_t> rgb(3 * w * h);
  auto encode = [](double linear) {  // sRGB-like gamma
    return static_cast<std::uint8_t>(std::lround(255.0 * std::pow(std::clamp(linear, 0.0, 1.0), 1.0 / 2.2)));
  };
  for (std::size_t p = 0; p < rays.size(); ++p) {
    std::array<double, 3> color;
    if (hits[p]) {
      const ScenePart& part = scene[part_of[hits[p]->triangle]];
      Eigen::Vector3d n = hits[p]->normal;
      if (n.dot(rays[p].direction) > 0) n = -n;  // shade the side facing the camera
      const double light = 0.15 + 0.45 * std::max(0.0, -n.dot(rays[p].direction)) + 0.5 * std::max(0.0, n.dot(key));
      for (int c = 0; c < 3; ++c) color[static_cast<std::size_t>(c)] = part.color[static_cast<std::size_t>(c)] * light;
    } else {  // background: a vertical gradient
      const double t = static_cast<double>(p / w) / static_cast<double>(h);
      color = {0.85 - 0.3 * t, 0.88 - 0.3 * t, 0.95 - 0.25 * t};
    }
    for (std::size_t c = 0; c < 3; ++c) rgb[3 * p + c] = encode(color[c]);
  }
  write_png_rgb(file, rgb, width, height);
}

}  // namespace inertigrasp::apps
