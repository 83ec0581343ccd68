// Optional step of repair_mesh(): fill small holes with CGAL PMP
// triangulate_hole (minimum-weight triangulation of the boundary cycle, over
// a 3D Delaunay triangulation when possible). Only holes that are small
// compared with the object are filled: closing a large opening (a cup's
// mouth, a scan's missing base) invents a surface and a volume.
#include "repair_internal.hpp"
#include "repair_surface_mesh.hpp"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/boost/graph/iterator.h>

#include <iterator>
#include <limits>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace inertigrasp::geometry::repair_detail {

HoleFilling fill_small_holes(TriangleMesh& oriented, double max_hole_diagonal) {
  HoleFilling result;
  SurfaceMesh sm = to_surface_mesh(oriented);
  std::vector<SurfaceMesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(sm, std::back_inserter(cycles));
  result.holes = cycles.size();
  for (SurfaceMesh::Halfedge_index h : cycles) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (SurfaceMesh::Halfedge_index g : CGAL::halfedges_around_face(h, sm)) {
      const Point3& p = sm.point(sm.target(g));
      const Eigen::Vector3d q(p.x(), p.y(), p.z());
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    if ((hi - lo).norm() > max_hole_diagonal) continue;
    std::vector<SurfaceMesh::Face_index> added;
    PMP::triangulate_hole(sm, h, std::back_inserter(added));
    if (!added.empty()) {
      ++result.filled;
      result.faces_added += added.size();
    }
  }
  oriented = to_triangle_mesh(sm);
  return result;
}

}  // namespace inertigrasp::geometry::repair_detail
