// Private to simplify_edge_collapse.cpp and subdivide_loop.cpp: the checked
// conversion of their input to a CGAL Surface_mesh. Includes CGAL.
#pragma once

#include "repair_surface_mesh.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <CGAL/boost/graph/helpers.h>

#include <stdexcept>
#include <string>

namespace inertigrasp::geometry::simplify_detail {

/// The mesh as a Surface_mesh; InputError naming `what` when it is empty or
/// not a closed, manifold, consistently oriented triangle mesh.
inline repair_detail::SurfaceMesh closed_surface_mesh(const TriangleMesh& mesh, const std::string& what) {
  if (mesh.empty()) throw InputError(what + ": the mesh has no triangles (accepted: a closed triangle mesh)");
  validate(mesh, what.c_str());
  repair_detail::SurfaceMesh sm;
  try {
    sm = repair_detail::to_surface_mesh(mesh);
  } catch (const std::logic_error&) {
    throw InputError(what + ": the mesh is not manifold or not consistently oriented (accepted: a closed, "
                            "oriented 2-manifold, e.g. a GraspObject's repaired surface)");
  }
  if (!CGAL::is_closed(sm))
    throw InputError(what + ": the mesh has boundary edges (accepted: a closed surface)");
  return sm;
}

}  // namespace inertigrasp::geometry::simplify_detail
