// Private to geometry: the sort every edge table here starts with. Items
// keyed by an undirected edge (lo, hi) with lo < hi, lo and hi vertex
// indices, are ordered by (lo, hi) and, within one edge, kept in their input
// order (a stable sort): a counting sort on lo, then an insertion sort on hi
// within each vertex's bucket, which holds about six items on a mesh (a
// stable comparison sort for the rare large bucket). Linear in the number of
// items for bounded vertex degree, against a full comparison sort's n log n
// with a multi-field comparator.
#pragma once

#include <inertigrasp/core/triangle_mesh.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace inertigrasp::geometry::detail {

/// Sorts `items` by (lo(item), hi(item)), stably; lo values must be below
/// `vertices`.
template <class T, class Lo, class Hi>
void sort_by_edge(std::vector<T>& items, std::size_t vertices, Lo lo, Hi hi) {
  std::vector<std::uint32_t> start(vertices + 1, 0);
  for (const T& item : items) ++start[lo(item) + 1];
  for (std::size_t v = 0; v < vertices; ++v) start[v + 1] += start[v];
  std::vector<T> sorted(items.size());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (T& item : items) sorted[fill[lo(item)]++] = std::move(item);
  for (std::size_t v = 0; v < vertices; ++v) {
    const auto begin = sorted.begin() + start[v], end = sorted.begin() + start[v + 1];
    if (end - begin > 32) {  // a high-degree vertex (a fan's centre): no quadratic insertion sort
      std::stable_sort(begin, end, [&hi](const T& a, const T& b) { return hi(a) < hi(b); });
      continue;
    }
    for (auto i = begin + 1; i < end; ++i)
      for (auto j = i; j > begin && hi(*j) < hi(*(j - 1)); --j) std::swap(*j, *(j - 1));
  }
  items = std::move(sorted);
}

/// The ends (lo, hi), lo <= hi, of half-edge h = 3 f + k: corner k to
/// corner k + 1 of face f.
inline std::pair<Index, Index> half_edge_ends(const TriangleMesh& mesh, std::uint32_t h) {
  const Triangle& t = mesh.triangles[h / 3];
  const Index a = t[h % 3], b = t[(h % 3 + 1) % 3];
  return {std::min(a, b), std::max(a, b)};
}

/// The 3F half-edge numbers sorted by their ends, stably (within an edge
/// in face, then corner order): runs of equal ends are the edges. Numbers
/// of 4 bytes, the ends read from the mesh: at a million faces, records
/// carrying their key made the sort's two copies the peak of the load.
inline std::vector<std::uint32_t> sorted_half_edges(const TriangleMesh& mesh) {
  std::vector<std::uint32_t> half(3 * mesh.triangles.size());
  std::iota(half.begin(), half.end(), 0u);
  sort_by_edge(half, mesh.vertices.size(), [&](std::uint32_t h) { return half_edge_ends(mesh, h).first; },
               [&](std::uint32_t h) { return half_edge_ends(mesh, h).second; });
  return half;
}

}  // namespace inertigrasp::geometry::detail
