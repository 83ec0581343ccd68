// Optional step of repair_mesh(): fill small holes of the welded soup with
// CGAL PMP triangulate_hole_polyline (minimum-weight triangulation of the
// boundary loop). Only holes small compared with the object are filled:
// closing a large opening (a cup's mouth, a scan's missing base) invents a
// surface and a volume.
//
// Loops are found on the soup, before orientation, and split at boundary
// vertices visited twice (a hole whose rim touches itself, as in
// sphereWithHole.stl): filling the figure-eight as one polygon would make the
// patch cross the surface at the pinch.
#include "repair_internal.hpp"
#include "repair_surface_mesh.hpp"

#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/utility.h>

#include <algorithm>
#include <iterator>
#include <limits>
#include <unordered_map>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace inertigrasp::geometry::repair_detail {

std::vector<std::vector<Index>> boundary_loops(const TriangleMesh& soup) {
  // Boundary edges: undirected edges used by exactly one face. The walk is
  // undirected because the soup's orientation may still be inconsistent.
  std::vector<std::pair<Index, Index>> edges;
  edges.reserve(3 * soup.triangles.size());
  for (const Triangle& t : soup.triangles)
    for (std::size_t k = 0; k < 3; ++k) edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<Index, Index>> boundary;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) boundary.push_back(edges[i]);
    i = j;
  }
  std::unordered_multimap<Index, std::size_t> incident;  // vertex -> boundary edge
  for (std::size_t e = 0; e < boundary.size(); ++e) {
    incident.emplace(boundary[e].first, e);
    incident.emplace(boundary[e].second, e);
  }
  std::vector<bool> used(boundary.size(), false);
  auto next_unused = [&](Index v) -> std::ptrdiff_t {
    auto [lo, hi] = incident.equal_range(v);
    for (auto it = lo; it != hi; ++it)
      if (!used[it->second]) return static_cast<std::ptrdiff_t>(it->second);
    return -1;
  };

  std::vector<std::vector<Index>> loops;
  for (std::size_t start = 0; start < boundary.size(); ++start) {
    if (used[start]) continue;
    // Walk until stuck; every time a vertex repeats, the part of the path
    // since its first visit is a simple loop.
    std::vector<Index> path{boundary[start].first};
    std::unordered_map<Index, std::size_t> position{{boundary[start].first, 0}};
    std::ptrdiff_t e = static_cast<std::ptrdiff_t>(start);
    Index at = boundary[start].first;
    while (e >= 0) {
      used[static_cast<std::size_t>(e)] = true;
      const auto& edge = boundary[static_cast<std::size_t>(e)];
      at = edge.first == at ? edge.second : edge.first;
      const auto seen = position.find(at);
      if (seen != position.end()) {
        const std::size_t first = seen->second;
        std::vector<Index> loop(path.begin() + static_cast<std::ptrdiff_t>(first), path.end());
        for (std::size_t k = first + 1; k < path.size(); ++k) position.erase(path[k]);
        path.resize(first + 1);
        if (loop.size() >= 3) loops.push_back(std::move(loop));
      } else {
        position.emplace(at, path.size());
        path.push_back(at);
      }
      e = next_unused(at);
    }
  }
  return loops;
}

HoleFilling fill_small_holes(TriangleMesh& soup, double max_hole_diagonal) {
  HoleFilling result;
  const std::vector<std::vector<Index>> loops = boundary_loops(soup);
  result.holes = loops.size();
  for (const std::vector<Index>& loop : loops) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    std::vector<Point3> polyline;
    polyline.reserve(loop.size());
    for (Index v : loop) {
      const Eigen::Vector3d& p = soup.vertices[v];
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      polyline.emplace_back(p.x(), p.y(), p.z());
    }
    const double diagonal = (hi - lo).norm();
    if (diagonal > max_hole_diagonal) continue;
    std::vector<CGAL::Triple<int, int, int>> patch;
    PMP::triangulate_hole_polyline(polyline, std::back_inserter(patch));
    if (patch.empty()) continue;
    for (const auto& t : patch) {
      soup.triangles.push_back({loop[static_cast<std::size_t>(t.first)], loop[static_cast<std::size_t>(t.second)],
                                loop[static_cast<std::size_t>(t.third)]});
      result.area_added += 0.5 * area_vector(soup, soup.triangles.size() - 1).norm();
    }
    ++result.filled;
    result.faces_added += patch.size();
    result.largest_diagonal = std::max(result.largest_diagonal, diagonal);
  }
  return result;
}

}  // namespace inertigrasp::geometry::repair_detail
