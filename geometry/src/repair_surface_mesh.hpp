// Private to the CGAL repair translation units: conversions between
// TriangleMesh and CGAL::Surface_mesh over the Epick kernel. Includes CGAL, so
// it must never be included from a public header.
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <stdexcept>
#include <vector>

namespace inertigrasp::geometry::repair_detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;

inline std::vector<Point3> to_points(const TriangleMesh& mesh) {
  std::vector<Point3> points;
  points.reserve(mesh.vertices.size());
  for (const Eigen::Vector3d& v : mesh.vertices) points.emplace_back(v.x(), v.y(), v.z());
  return points;
}

inline std::vector<std::vector<std::size_t>> to_polygons(const TriangleMesh& mesh) {
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) polygons.push_back({t[0], t[1], t[2]});
  return polygons;
}

/// Copies a triangle Surface_mesh (garbage ignored) into a TriangleMesh with
/// compact indices, faces in the mesh's face order.
inline TriangleMesh to_triangle_mesh(const SurfaceMesh& sm) {
  TriangleMesh out;
  std::vector<Index> remap(sm.num_vertices() + sm.number_of_removed_vertices(), 0);
  out.vertices.reserve(sm.number_of_vertices());
  for (SurfaceMesh::Vertex_index v : sm.vertices()) {
    remap[v.idx()] = static_cast<Index>(out.vertices.size());
    const Point3& p = sm.point(v);
    out.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  out.triangles.reserve(sm.number_of_faces());
  for (SurfaceMesh::Face_index f : sm.faces()) {
    Triangle t{};
    std::size_t k = 0;
    for (SurfaceMesh::Vertex_index v : sm.vertices_around_face(sm.halfedge(f))) {
      if (k < 3) t[k] = remap[v.idx()];
      ++k;
    }
    if (k == 3) out.triangles.push_back(t);
  }
  return out;
}

/// Builds a Surface_mesh from an oriented, manifold TriangleMesh (as produced
/// by orient_soup); faces keep their order.
inline SurfaceMesh to_surface_mesh(const TriangleMesh& mesh) {
  SurfaceMesh sm;
  sm.reserve(static_cast<SurfaceMesh::size_type>(mesh.vertices.size()),
             static_cast<SurfaceMesh::size_type>(3 * mesh.triangles.size() / 2),
             static_cast<SurfaceMesh::size_type>(mesh.triangles.size()));
  for (const Eigen::Vector3d& v : mesh.vertices) sm.add_vertex(Point3(v.x(), v.y(), v.z()));
  for (const Triangle& t : mesh.triangles) {
    const SurfaceMesh::Face_index f =
        sm.add_face(SurfaceMesh::Vertex_index(t[0]), SurfaceMesh::Vertex_index(t[1]), SurfaceMesh::Vertex_index(t[2]));
    // Callers rely on face i of the Surface_mesh being triangle i.
    if (f == SurfaceMesh::null_face())
      throw std::logic_error("inertigrasp repair: to_surface_mesh got a non-manifold or inconsistently oriented mesh");
  }
  return sm;
}

}  // namespace inertigrasp::geometry::repair_detail
