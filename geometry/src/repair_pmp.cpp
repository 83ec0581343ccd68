// Step 3 of repair_mesh(): consistent orientation with CGAL Polygon Mesh
// Processing (CGAL 5.5). orient_polygon_soup makes the welded soup orientable
// (splitting non-manifold vertices and edges), polygon_soup_to_polygon_mesh
// builds the halfedge mesh, stitch_borders joins border edges that coincide,
// remove_degenerate_faces collapses zero-area faces (present in 5.5, though
// documented only from 6.0), and orient_to_bound_a_volume makes a closed mesh
// outward (inner shells inward).
#include "repair_internal.hpp"
#include "repair_surface_mesh.hpp"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/boost/graph/helpers.h>

#include <iterator>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace inertigrasp::geometry::repair_detail {
namespace {

Eigen::Vector3d area_vector_of(const std::vector<Point3>& points, const std::vector<std::size_t>& polygon) {
  const Point3& a = points[polygon[0]];
  const Point3& b = points[polygon[1]];
  const Point3& c = points[polygon[2]];
  const Eigen::Vector3d u(b.x() - a.x(), b.y() - a.y(), b.z() - a.z());
  const Eigen::Vector3d v(c.x() - a.x(), c.y() - a.y(), c.z() - a.z());
  return u.cross(v);
}

std::size_t count_degenerate_faces(const SurfaceMesh& sm) {
  std::size_t n = 0;
  for (SurfaceMesh::Face_index f : sm.faces())
    if (PMP::is_degenerate_triangle_face(f, sm)) ++n;
  return n;
}

}  // namespace

OrientedMesh orient_soup(const TriangleMesh& clean) {
  OrientedMesh out;
  std::vector<Point3> points = to_points(clean);
  std::vector<std::vector<std::size_t>> polygons = to_polygons(clean);
  std::vector<Eigen::Vector3d> normal_before(polygons.size());
  for (std::size_t i = 0; i < polygons.size(); ++i) normal_before[i] = area_vector_of(points, polygons[i]);

  const std::size_t points_before = points.size();
  PMP::orient_polygon_soup(points, polygons);  // false only means "points were split", counted below
  out.vertices_split = points.size() - points_before;
  // Polygons keep their order and their points' positions: a negative dot
  // product of the area vectors means the polygon was reversed.
  for (std::size_t i = 0; i < polygons.size(); ++i)
    if (normal_before[i].dot(area_vector_of(points, polygons[i])) < 0.0) ++out.faces_flipped;

  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  out.stitched_edges = PMP::stitch_borders(sm);
  out.zero_area_faces_before = count_degenerate_faces(sm);
  if (out.zero_area_faces_before > 0) {
    PMP::remove_degenerate_faces(sm);
    sm.collect_garbage();
    out.zero_area_faces_after = count_degenerate_faces(sm);
  }
  std::vector<SurfaceMesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(sm, std::back_inserter(cycles));
  out.boundary_cycles = cycles.size();
  out.closed = CGAL::is_closed(sm);
  out.mesh = to_triangle_mesh(sm);
  return out;
}

std::size_t orient_to_bound_volume(TriangleMesh& closed_mesh) {
  SurfaceMesh sm = to_surface_mesh(closed_mesh);
  PMP::orient_to_bound_a_volume(sm);
  // Face descriptors survive reverse_face_orientations; compare cyclic orders.
  std::size_t reversed = 0;
  const TriangleMesh after = to_triangle_mesh(sm);
  for (std::size_t f = 0; f < after.triangles.size(); ++f) {
    const Triangle& a = closed_mesh.triangles[f];
    const Triangle& b = after.triangles[f];
    const bool same = (b[0] == a[0] && b[1] == a[1]) || (b[0] == a[1] && b[1] == a[2]) || (b[0] == a[2] && b[1] == a[0]);
    if (!same) ++reversed;
  }
  closed_mesh = after;
  return reversed;
}

}  // namespace inertigrasp::geometry::repair_detail
