// CGAL Surface_mesh_simplification edge collapse (simplify.hpp).
#include "simplify_internal.hpp"

#include <inertigrasp/geometry/simplify.hpp>

#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

namespace inertigrasp::geometry {

TriangleMesh simplify_edge_collapse(const TriangleMesh& mesh, std::size_t target_triangles) {
  if (target_triangles < 4)
    throw InputError("simplify: target of " + std::to_string(target_triangles) +
                     " triangles (accepted: >= 4, a tetrahedron)");
  repair_detail::SurfaceMesh sm = simplify_detail::closed_surface_mesh(mesh, "simplify");
  if (sm.number_of_faces() <= target_triangles) return mesh;
  // The stop predicate counts edges; E = 3F/2 on a closed triangle mesh, and
  // collapsing stops as soon as fewer than the threshold remain.
  namespace SMS = CGAL::Surface_mesh_simplification;
  const SMS::Count_stop_predicate<repair_detail::SurfaceMesh> stop(3 * target_triangles / 2 + 1);
  SMS::edge_collapse(sm, stop);
  sm.collect_garbage();
  return repair_detail::to_triangle_mesh(sm);
}

}  // namespace inertigrasp::geometry
