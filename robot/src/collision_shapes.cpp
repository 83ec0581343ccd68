#include <inertigrasp/robot/collision_shapes.hpp>

#include <algorithm>
#include <cmath>

namespace inertigrasp::robot {

const CollisionShape& shape_of(const RobotModel& model, const PosedShape& posed) {
  return model.links()[static_cast<std::size_t>(posed.link)].shapes[static_cast<std::size_t>(posed.shape)];
}

void posed_collision_shapes(const RobotModel& model, const KinematicsData& kinematics, std::vector<PosedShape>& out) {
  out.clear();
  const auto& links = model.links();
  for (std::size_t i = 0; i < links.size(); ++i)
    for (std::size_t s = 0; s < links[i].shapes.size(); ++s)
      out.push_back({static_cast<int>(i), static_cast<int>(s), kinematics.X_BL[i] * links[i].shapes[s].X_LS});
}

std::vector<PosedShape> posed_collision_shapes(const RobotModel& model, const Eigen::VectorXd& q) {
  KinematicsData data(model);
  forward_kinematics(model, q, data);
  std::vector<PosedShape> shapes;
  posed_collision_shapes(model, data, shapes);
  return shapes;
}

BoundingSphere bounding_sphere(const CollisionShape& shape) {
  BoundingSphere sphere;
  switch (shape.kind) {
    case CollisionShape::Kind::Sphere: sphere.radius = shape.radius; break;
    case CollisionShape::Kind::Box: sphere.radius = 0.5 * shape.size.norm(); break;
    case CollisionShape::Kind::Cylinder: sphere.radius = std::hypot(shape.radius, 0.5 * shape.length); break;
    case CollisionShape::Kind::Mesh: {
      if (!shape.mesh || shape.mesh->vertices.empty()) break;
      const geometry::Box3 box = geometry::bounding_box(*shape.mesh);
      sphere.center = box.center();
      for (const auto& v : shape.mesh->vertices) sphere.radius = std::max(sphere.radius, (v - sphere.center).norm());
      break;
    }
  }
  return sphere;
}

}  // namespace inertigrasp::robot
