#include <inertigrasp/core/error.hpp>
#include <inertigrasp/core/triangle_mesh.hpp>

#include <limits>
#include <string>

namespace inertigrasp::geometry {

Box3 bounding_box(const TriangleMesh& mesh) {
  Box3 box;
  if (mesh.triangles.empty()) return box;
  box.min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  box.max = -box.min;
  for (const Triangle& t : mesh.triangles) {
    for (Index v : t) {
      box.min = box.min.cwiseMin(mesh.vertices[v]);
      box.max = box.max.cwiseMax(mesh.vertices[v]);
    }
  }
  return box;
}

Eigen::Vector3d area_vector(const TriangleMesh& mesh, std::size_t f) {
  const Eigen::Vector3d& a = mesh.corner(f, 0);
  return (mesh.corner(f, 1) - a).cross(mesh.corner(f, 2) - a);
}

Eigen::Vector3d unit_normal(const TriangleMesh& mesh, std::size_t f) {
  const Eigen::Vector3d n = area_vector(mesh, f);
  const double length = n.norm();
  return length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

double surface_area(const TriangleMesh& mesh) {
  double twice_area = 0.0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) twice_area += area_vector(mesh, f).norm();
  return 0.5 * twice_area;
}

bool all_finite(const TriangleMesh& mesh) {
  for (const Eigen::Vector3d& v : mesh.vertices)
    if (!v.allFinite()) return false;
  return true;
}

void validate(const TriangleMesh& mesh, const char* what) {
  const std::size_t n = mesh.vertices.size();
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (Index v : mesh.triangles[f]) {
      if (v >= n)
        throw InputError(std::string(what) + ": triangle " + std::to_string(f) + " refers to vertex " +
                         std::to_string(v) + " but the mesh has " + std::to_string(n) + " vertices");
      if (!mesh.vertices[v].allFinite())
        throw InputError(std::string(what) + ": vertex " + std::to_string(v) +
                         " has a non-finite coordinate (NaN or inf)");
    }
  }
}

}  // namespace inertigrasp::geometry
