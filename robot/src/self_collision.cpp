#include "fcl_geometry.hpp"
#include "robot_model_impl.hpp"

#include <inertigrasp/robot/collision_shapes.hpp>
#include <inertigrasp/robot/self_collision.hpp>

namespace inertigrasp::robot {

namespace {

// A tiny margin on the rejection test so that rounding never rejects a
// touching pair FCL would report.
constexpr double kSphereSlack = 1e-9;

bool spheres_apart(const BoundingSphere& a, const Eigen::Isometry3d& X_a, const BoundingSphere& b,
                   const Eigen::Isometry3d& X_b) {
  const double reach = a.radius + b.radius + kSphereSlack;
  return (X_a * a.center - X_b * b.center).squaredNorm() > reach * reach;
}

bool links_collide(const RobotModel& model, const KinematicsData& kinematics, const LinkPair& pair) {
  const detail::RobotModelImpl& impl = model.impl();
  const auto& link_spheres = detail::link_bounding_spheres(*impl.fcl);
  const auto a = static_cast<std::size_t>(pair.link_a);
  const auto b = static_cast<std::size_t>(pair.link_b);
  if (spheres_apart(link_spheres[a], kinematics.X_BL[a], link_spheres[b], kinematics.X_BL[b])) return false;
  const auto& shapes_a = impl.links[a].shapes;
  const auto& shapes_b = impl.links[b].shapes;
  for (std::size_t i = 0; i < shapes_a.size(); ++i) {
    const Eigen::Isometry3d X_Sa = kinematics.X_BL[a] * shapes_a[i].X_LS;
    const BoundingSphere sphere_a = bounding_sphere(shapes_a[i]);
    for (std::size_t j = 0; j < shapes_b.size(); ++j) {
      const Eigen::Isometry3d X_Sb = kinematics.X_BL[b] * shapes_b[j].X_LS;
      if (spheres_apart(sphere_a, X_Sa, bounding_sphere(shapes_b[j]), X_Sb)) continue;
      if (detail::fcl_shapes_collide(*impl.fcl, pair.link_a, static_cast<int>(i), X_Sa, pair.link_b, static_cast<int>(j), X_Sb))
        return true;
    }
  }
  return false;
}

}  // namespace

std::string SelfCollisionResult::describe(const RobotModel& model) const {
  if (pairs.empty()) return "no self-collision";
  std::string text;
  for (const LinkPair& pair : pairs) {
    if (!text.empty()) text += "; ";
    text += model.links()[static_cast<std::size_t>(pair.link_b)].name + " hits " +
            model.links()[static_cast<std::size_t>(pair.link_a)].name;
  }
  return text;
}

SelfCollisionResult check_self_collision(const RobotModel& model, const KinematicsData& kinematics, bool first_hit_only) {
  SelfCollisionResult result;
  for (const LinkPair& pair : model.impl().checked_pairs) {
    if (!links_collide(model, kinematics, pair)) continue;
    result.pairs.push_back(pair);
    if (first_hit_only) break;
  }
  return result;
}

bool self_collision_free(const RobotModel& model, const Eigen::VectorXd& q) {
  KinematicsData data(model);
  forward_kinematics(model, q, data);
  return check_self_collision(model, data).collision_free();
}

const std::vector<LinkPair>& checked_link_pairs(const RobotModel& model) { return model.impl().checked_pairs; }

}  // namespace inertigrasp::robot
