// FCL 0.7 primitive queries for the collision filter (collision_internal.hpp).
// The mesh is a BVHModel<OBBRSS>: with an oriented BV, FCL's mesh-shape
// traversal reads the const model in place (with AABB it would copy and
// transform the whole model on every query), which is what makes one model
// safe to share between threads.
#include "collision_internal.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <stdexcept>

namespace inertigrasp::planner::detail {

struct FclMesh {
  fcl::BVHModel<fcl::OBBRSSd> model;
};

std::shared_ptr<const FclMesh> make_fcl_mesh(const geometry::TriangleMesh& mesh) {
  auto result = std::make_shared<FclMesh>();
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  if (result->model.beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size())) != fcl::BVH_OK ||
      result->model.addSubModel(vertices, triangles) != fcl::BVH_OK || result->model.endModel() != fcl::BVH_OK)
    throw std::runtime_error("FCL could not build the BVH of a mesh");
  result->model.computeLocalAABB();
  return result;
}

namespace {

const fcl::Transform3d& identity() {
  static const fcl::Transform3d pose = fcl::Transform3d::Identity();
  return pose;
}

fcl::Transform3d sphere_pose(const Sphere& s) {
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.translation() = s.center;
  return pose;
}

// FCL's capsule is centred on its frame with its axis along local z.
fcl::Transform3d capsule_pose(const Capsule& c) {
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  const Eigen::Vector3d axis = c.b - c.a;
  if (axis.norm() > 0.0) pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
  pose.translation() = 0.5 * (c.a + c.b);
  return pose;
}

bool collide(const FclMesh& mesh, const fcl::CollisionGeometryd& shape, const fcl::Transform3d& pose) {
  fcl::CollisionRequestd request;  // one contact, no contact details: a yes/no answer
  fcl::CollisionResultd result;
  fcl::collide(&mesh.model, identity(), &shape, pose, request, result);
  return result.isCollision();
}

double distance(const FclMesh& mesh, const fcl::CollisionGeometryd& shape, const fcl::Transform3d& pose) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  return fcl::distance(&mesh.model, identity(), &shape, pose, request, result);
}

}  // namespace

bool fcl_intersects(const FclMesh& mesh, const Sphere& s) { return collide(mesh, fcl::Sphered(s.radius), sphere_pose(s)); }

bool fcl_intersects(const FclMesh& mesh, const Capsule& c) {
  return collide(mesh, fcl::Capsuled(c.radius, (c.b - c.a).norm()), capsule_pose(c));
}

bool fcl_intersects(const FclMesh& mesh, const OrientedBox& b) {
  return collide(mesh, fcl::Boxd(2.0 * b.half_extents), b.X_OB);
}

bool fcl_intersects(const FclMesh& mesh, const robot::CollisionShape& shape, const Eigen::Isometry3d& X_OS,
                    const FclMesh* shape_mesh) {
  switch (shape.kind) {
    case robot::CollisionShape::Kind::Sphere: return collide(mesh, fcl::Sphered(shape.radius), X_OS);
    case robot::CollisionShape::Kind::Box: return collide(mesh, fcl::Boxd(shape.size), X_OS);
    case robot::CollisionShape::Kind::Cylinder:  // both centred, axis along local z
      return collide(mesh, fcl::Cylinderd(shape.radius, shape.length), X_OS);
    case robot::CollisionShape::Kind::Mesh:
      if (shape_mesh == nullptr) throw std::logic_error("fcl_intersects: a mesh shape without its FCL model");
      return collide(mesh, shape_mesh->model, X_OS);
  }
  return false;
}

double fcl_distance(const FclMesh& mesh, const Sphere& s) { return distance(mesh, fcl::Sphered(s.radius), sphere_pose(s)); }

double fcl_distance(const FclMesh& mesh, const Capsule& c) {
  return distance(mesh, fcl::Capsuled(c.radius, (c.b - c.a).norm()), capsule_pose(c));
}

double fcl_distance(const FclMesh& mesh, const OrientedBox& b) {
  return distance(mesh, fcl::Boxd(2.0 * b.half_extents), b.X_OB);
}

}  // namespace inertigrasp::planner::detail
