// Step 1 of repair_mesh(): weld coincident vertices and drop what carries no
// surface (unreferenced vertices, faces with a repeated vertex, repeated
// faces). Exact comparison on purpose: a tolerance would have to be chosen
// per file and can collapse thin features; the formats that duplicate
// vertices (STL, per-face OBJ/OFF exports) duplicate them bit for bit.
#include "edge_sort.hpp"
#include "position_hash.hpp"
#include "repair_internal.hpp"

#include <algorithm>
#include <limits>

namespace inertigrasp::geometry::repair_detail {
// Drops vertices no triangle uses and renumbers the rest in first-use order;
// returns how many were dropped.
std::size_t compact_vertices(TriangleMesh& mesh) {
  constexpr Index unused = std::numeric_limits<Index>::max();
  std::vector<Index> used(mesh.vertices.size(), unused);
  std::vector<Eigen::Vector3d> kept;
  kept.reserve(mesh.vertices.size());
  for (Triangle& t : mesh.triangles)
    for (Index& v : t) {
      if (used[v] == unused) {
        used[v] = static_cast<Index>(kept.size());
        kept.push_back(mesh.vertices[v]);
      }
      v = used[v];
    }
  const std::size_t dropped = mesh.vertices.size() - kept.size();
  mesh.vertices = std::move(kept);
  return dropped;
}

CleanSoup clean_soup(const TriangleMesh& mesh) {
  CleanSoup out;
  // Keep the first vertex at each position, in input order.
  std::vector<Index> remap(mesh.vertices.size());
  detail::FirstAtPosition first_at(mesh.vertices.size());
  out.mesh.vertices.reserve(mesh.vertices.size());
  std::vector<bool> referenced(mesh.vertices.size(), false);
  for (const Triangle& t : mesh.triangles)
    for (Index v : t) referenced[v] = true;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!referenced[v]) continue;  // counted by compact_vertices below
    const Eigen::Vector3d& p = mesh.vertices[v];
    const auto next = static_cast<Index>(out.mesh.vertices.size());
    const Index first = first_at.find_or_insert(p, next, [&](Index i) -> const Eigen::Vector3d& { return out.mesh.vertices[i]; });
    if (first == next)
      out.mesh.vertices.push_back(p);
    else
      ++out.merged_vertices;
    remap[v] = first;
  }
  const std::size_t referenced_count = static_cast<std::size_t>(std::count(referenced.begin(), referenced.end(), true));
  out.unreferenced_vertices = mesh.vertices.size() - referenced_count;

  out.mesh.triangles.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) {
    const Triangle w{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2])
      ++out.degenerate_faces_removed;
    else
      out.mesh.triangles.push_back(w);
  }
  out.unreferenced_vertices += compact_vertices(out.mesh);  // vertices only degenerate faces used
  return out;
}

namespace {

// +1 when t is an even permutation of its sorted vertices, -1 when odd: two
// faces on the same vertices have the same orientation iff the signs agree.
int orientation_sign(const Triangle& t, const Triangle& sorted) {
  for (int k = 0; k < 3; ++k)
    if (t[0] == sorted[static_cast<std::size_t>(k)] && t[1] == sorted[static_cast<std::size_t>((k + 1) % 3)]) return 1;
  return -1;
}

std::size_t open_or_non_manifold_edges(const TriangleMesh& mesh) {
  const SoupDiagnostics d = diagnose_soup(mesh);
  return d.boundary_edges + d.non_manifold_edges;
}

}  // namespace

DuplicateRemoval remove_duplicate_faces(TriangleMesh& mesh) {
  DuplicateRemoval result;
  // Sort (vertex set, face) so that faces on the same vertex set are
  // adjacent: cheaper than a hash map of groups on 100k faces. Keyed in face
  // order, so the stable sort keeps faces in order within a set.
  struct Keyed {
    Triangle sorted;
    std::uint32_t face;
  };
  std::vector<Keyed> keyed(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    keyed[f] = {mesh.triangles[f], static_cast<std::uint32_t>(f)};
    std::sort(keyed[f].sorted.begin(), keyed[f].sorted.end());
  }
  detail::sort_by_edge(keyed, mesh.vertices.size(), [](const Keyed& k) { return k.sorted[0]; },
                       [](const Keyed& k) { return (std::uint64_t{k.sorted[1]} << 32) | k.sorted[2]; });
  std::vector<std::pair<Triangle, std::vector<std::uint32_t>>> groups;  // only the duplicated vertex sets
  std::vector<bool> singleton(mesh.triangles.size(), false);
  for (std::size_t i = 0; i < keyed.size();) {
    std::size_t j = i;
    while (j < keyed.size() && keyed[j].sorted == keyed[i].sorted) ++j;
    if (j - i == 1) {
      singleton[keyed[i].face] = true;
    } else {
      groups.emplace_back(keyed[i].sorted, std::vector<std::uint32_t>{});
      for (std::size_t k = i; k < j; ++k) groups.back().second.push_back(keyed[k].face);
    }
    i = j;
  }
  if (groups.empty()) return result;

  // Two candidates. keep_one: one face per vertex set (right for doubled
  // faces and for double-sided exports, where every face has a reversed
  // twin). cancel_pairs: a face and a reversed twin cancel out, both removed
  // (right for the zero-volume fins that welding a pinch leaves on a closed
  // surface). Keep the candidate that leaves fewer open or non-manifold edges.
  std::vector<bool> keep_one = singleton, cancel_pairs = singleton;
  std::size_t cancelled_pairs = 0;
  for (const auto& [sorted, faces] : groups) {
    keep_one[faces.front()] = true;
    std::vector<std::uint32_t> plus, minus;
    for (std::uint32_t f : faces) (orientation_sign(mesh.triangles[f], sorted) > 0 ? plus : minus).push_back(f);
    const std::size_t pairs = std::min(plus.size(), minus.size());
    cancelled_pairs += pairs;
    if (plus.size() > pairs) cancel_pairs[plus.front()] = true;
    if (minus.size() > pairs) cancel_pairs[minus.front()] = true;
  }
  auto select = [&mesh](const std::vector<bool>& keep) {
    TriangleMesh out;
    out.vertices = mesh.vertices;
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
      if (keep[f]) out.triangles.push_back(mesh.triangles[f]);
    return out;
  };
  TriangleMesh a = select(keep_one);
  TriangleMesh b = select(cancel_pairs);
  const bool use_cancel = cancelled_pairs > 0 && !b.empty() && open_or_non_manifold_edges(b) < open_or_non_manifold_edges(a);
  TriangleMesh& chosen = use_cancel ? b : a;
  result.removed = mesh.triangles.size() - chosen.triangles.size();
  result.back_to_back_pairs_removed = use_cancel ? cancelled_pairs : 0;
  mesh = std::move(chosen);
  compact_vertices(mesh);
  return result;
}

}  // namespace inertigrasp::geometry::repair_detail
