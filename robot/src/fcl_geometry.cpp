// Shapes as FCL objects. Meshes are BVHModel<OBBRSS>: with an oriented BV
// FCL's traversal reads the const model in place (planner/src/collision_fcl.cpp
// relies on the same), so one model serves many threads.
#include "fcl_geometry.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>

namespace inertigrasp::robot::detail {

struct FclGeometry {
  std::vector<std::vector<std::shared_ptr<const fcl::CollisionGeometryd>>> shapes;  ///< [link][shape]
  std::vector<BoundingSphere> link_spheres;
};

namespace {

std::shared_ptr<const fcl::CollisionGeometryd> make_mesh(const CollisionShape& shape) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  const geometry::TriangleMesh& mesh = *shape.mesh;
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  if (model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size())) != fcl::BVH_OK ||
      model->addSubModel(vertices, triangles) != fcl::BVH_OK || model->endModel() != fcl::BVH_OK)
    throw InputError(shape.mesh_file + ": FCL could not build the collision BVH of the mesh");
  model->computeLocalAABB();
  return model;
}

std::shared_ptr<const fcl::CollisionGeometryd> make_shape(const CollisionShape& shape) {
  switch (shape.kind) {
    case CollisionShape::Kind::Sphere: return std::make_shared<fcl::Sphered>(shape.radius);
    case CollisionShape::Kind::Box: return std::make_shared<fcl::Boxd>(shape.size);
    case CollisionShape::Kind::Cylinder: return std::make_shared<fcl::Cylinderd>(shape.radius, shape.length);
    case CollisionShape::Kind::Mesh: return make_mesh(shape);
  }
  return nullptr;
}

// A sphere around a set of spheres: centred on the mean of their centres
// (not the smallest, but tight enough for rejection tests).
BoundingSphere enclosing(const std::vector<BoundingSphere>& spheres) {
  BoundingSphere result;
  if (spheres.empty()) return result;
  for (const auto& s : spheres) result.center += s.center;
  result.center /= static_cast<double>(spheres.size());
  for (const auto& s : spheres) result.radius = std::max(result.radius, (s.center - result.center).norm() + s.radius);
  return result;
}

}  // namespace

std::shared_ptr<const FclGeometry> make_fcl_geometry(const std::vector<Link>& links) {
  auto geometry = std::make_shared<FclGeometry>();
  geometry->shapes.resize(links.size());
  geometry->link_spheres.resize(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    std::vector<BoundingSphere> spheres;
    for (const CollisionShape& shape : links[i].shapes) {
      geometry->shapes[i].push_back(make_shape(shape));
      BoundingSphere s = bounding_sphere(shape);
      s.center = shape.X_LS * s.center;
      spheres.push_back(s);
    }
    geometry->link_spheres[i] = enclosing(spheres);
  }
  return geometry;
}

bool fcl_shapes_collide(const FclGeometry& geometry, int link_a, int shape_a, const Eigen::Isometry3d& X_BSa, int link_b,
                        int shape_b, const Eigen::Isometry3d& X_BSb) {
  const auto& a = geometry.shapes[static_cast<std::size_t>(link_a)][static_cast<std::size_t>(shape_a)];
  const auto& b = geometry.shapes[static_cast<std::size_t>(link_b)][static_cast<std::size_t>(shape_b)];
  const fcl::CollisionRequestd request;  // one contact, no details: yes or no
  fcl::CollisionResultd result;
  fcl::collide(a.get(), X_BSa, b.get(), X_BSb, request, result);  // fcl::Transform3d is Eigen::Isometry3d
  return result.isCollision();
}

const std::vector<BoundingSphere>& link_bounding_spheres(const FclGeometry& geometry) { return geometry.link_spheres; }

}  // namespace inertigrasp::robot::detail
