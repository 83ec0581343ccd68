// Step 4 of repair_mesh(): count self-intersecting face pairs with CGAL PMP
// self_intersections (box intersection plus exact predicates). Sequential on
// purpose: on the 97k-triangle horse, CGAL's Parallel_tag version took 0.39 s
// of CPU and 1.4 s wall against 0.13 s CPU and 0.44 s wall sequentially
// (2-core VM under load 15, 2026-12-14): its concurrent containers cost more
// than the pair tests they spread.
//
// Face pairs that share a vertex *position* but no vertex *index* are
// reported by CGAL (their triangles touch) but are not counted: they are the
// vertices orient_polygon_soup split at pinches and non-manifold edges, or
// shells touching along an edge, which do not spoil the volume.
#include "repair_internal.hpp"
#include "repair_surface_mesh.hpp"

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <iterator>
#include <unordered_set>
#include <utility>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace inertigrasp::geometry::repair_detail {

SelfIntersections count_self_intersections(const TriangleMesh& oriented) {
  SurfaceMesh sm = to_surface_mesh(oriented);
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  PMP::self_intersections<CGAL::Sequential_tag>(sm, std::back_inserter(pairs));
  SelfIntersections result;
  if (pairs.empty()) return result;

  // Components through shared edges: an intersection between two of them is
  // an overlap of shells (the volume is counted twice), not a local fold.
  auto component = sm.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:component", 0).first;
  PMP::connected_components(sm, component);
  std::unordered_set<std::uint32_t> faces_involved;
  for (const auto& [f, g] : pairs) {
    const Triangle& a = oriented.triangles[f.idx()];
    const Triangle& b = oriented.triangles[g.idx()];
    bool share_index = false, share_position = false;
    for (Index u : a)
      for (Index v : b) {
        share_index = share_index || u == v;
        share_position = share_position || oriented.vertices[u] == oriented.vertices[v];
      }
    if (share_position && !share_index) {
      ++result.touching_pairs;
      continue;
    }
    ++result.intersecting_pairs;
    if (component[f] != component[g]) ++result.between_components;
    faces_involved.insert(static_cast<std::uint32_t>(f.idx()));
    faces_involved.insert(static_cast<std::uint32_t>(g.idx()));
  }
  for (std::uint32_t f : faces_involved) result.intersecting_area += 0.5 * area_vector(oriented, f).norm();
  return result;
}

}  // namespace inertigrasp::geometry::repair_detail
