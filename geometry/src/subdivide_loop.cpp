// CGAL Subdivision_method_3 Loop subdivision (simplify.hpp).
#include "simplify_internal.hpp"

#include <inertigrasp/geometry/simplify.hpp>

#include <CGAL/subdivision_method_3.h>

#include <cmath>

namespace inertigrasp::geometry {

TriangleMesh subdivide_loop(const TriangleMesh& mesh, int iterations) {
  if (iterations < 0 || iterations > 8)
    throw InputError("subdivide: " + std::to_string(iterations) + " iterations (accepted: 0 to 8)");
  constexpr double kMaxTriangles = 134217728.0;  // 2^27: about 10 GB of Surface_mesh
  if (static_cast<double>(mesh.num_triangles()) * std::pow(4.0, iterations) > kMaxTriangles)
    throw InputError("subdivide: " + std::to_string(mesh.num_triangles()) + " triangles x 4^" +
                     std::to_string(iterations) + " exceeds 2^27 triangles");
  repair_detail::SurfaceMesh sm = simplify_detail::closed_surface_mesh(mesh, "subdivide");
  if (iterations == 0) return mesh;
  CGAL::Subdivision_method_3::Loop_subdivision(sm, CGAL::parameters::number_of_iterations(iterations));
  return repair_detail::to_triangle_mesh(sm);
}

}  // namespace inertigrasp::geometry
