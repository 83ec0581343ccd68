// Step 2 of repair_mesh(): topological counts on an indexed triangle soup, and
// the signed volume. Plain C++ on purpose: these run on the welded soup, before
// CGAL's orient_polygon_soup splits the very defects they count.
#include "edge_sort.hpp"
#include "repair_internal.hpp"

#include <inertigrasp/geometry/repair.hpp>

#include <algorithm>
#include <numeric>

namespace inertigrasp::geometry {
namespace repair_detail {
namespace {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t{0}); }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void unite(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::size_t> parent_;
};

// One use of an undirected edge by a face, with the corners of its endpoints.
struct EdgeUse {
  Index lo, hi;       // endpoints, lo < hi
  bool forward;       // the face walks lo -> hi
  std::uint32_t face;
  std::uint8_t corner_lo, corner_hi;
};

}  // namespace

SoupDiagnostics diagnose_soup(const TriangleMesh& mesh) {
  SoupDiagnostics d;
  const std::size_t nf = mesh.triangles.size();
  std::vector<EdgeUse> uses;
  uses.reserve(3 * nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const Triangle& t = mesh.triangles[f];
    for (std::uint8_t k = 0; k < 3; ++k) {
      const auto k1 = static_cast<std::uint8_t>((k + 1) % 3);
      const Index a = t[k], b = t[k1];
      if (a < b)
        uses.push_back({a, b, true, static_cast<std::uint32_t>(f), k, k1});
      else
        uses.push_back({b, a, false, static_cast<std::uint32_t>(f), k1, k});
    }
    // Zero area relative to the longest edge: sin(angle) below 1e-12.
    const Eigen::Vector3d& p = mesh.vertices[t[0]];
    const Eigen::Vector3d& q = mesh.vertices[t[1]];
    const Eigen::Vector3d& r = mesh.vertices[t[2]];
    const double longest2 = std::max({(q - p).squaredNorm(), (r - q).squaredNorm(), (p - r).squaredNorm()});
    if ((q - p).cross(r - p).norm() <= 1e-12 * longest2) ++d.zero_area_faces;
  }
  detail::sort_by_edge(uses, mesh.vertices.size(), [](const EdgeUse& u) { return u.lo; },
                       [](const EdgeUse& u) { return u.hi; });

  UnionFind faces(nf);
  UnionFind corners(3 * nf);  // corners joined when their faces share an edge at that vertex
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    const std::size_t count = j - i;
    if (count == 1) ++d.boundary_edges;
    if (count > 2) ++d.non_manifold_edges;
    if (count == 2 && uses[i].forward == uses[i + 1].forward) ++d.misoriented_edges;
    for (std::size_t k = i + 1; k < j; ++k) {
      faces.unite(uses[i].face, uses[k].face);
      corners.unite(3 * std::size_t{uses[i].face} + uses[i].corner_lo, 3 * std::size_t{uses[k].face} + uses[k].corner_lo);
      corners.unite(3 * std::size_t{uses[i].face} + uses[i].corner_hi, 3 * std::size_t{uses[k].face} + uses[k].corner_hi);
    }
    i = j;
  }
  for (std::size_t f = 0; f < nf; ++f)
    if (faces.find(f) == f) ++d.components;

  // A vertex whose corners fall into more than one edge-connected fan is a
  // pinch (non-manifold vertex). Vertices on non-manifold edges are not
  // counted again: all faces of such an edge are joined above.
  std::vector<std::size_t> first_fan(mesh.vertices.size(), SIZE_MAX);
  std::vector<bool> pinched(mesh.vertices.size(), false);
  for (std::size_t f = 0; f < nf; ++f)
    for (std::size_t k = 0; k < 3; ++k) {
      const Index v = mesh.triangles[f][k];
      const std::size_t fan = corners.find(3 * f + k);
      if (first_fan[v] == SIZE_MAX)
        first_fan[v] = fan;
      else if (first_fan[v] != fan)
        pinched[v] = true;
    }
  d.non_manifold_vertices = static_cast<std::size_t>(std::count(pinched.begin(), pinched.end(), true));
  return d;
}

std::vector<std::uint32_t> face_components(const TriangleMesh& mesh) {
  const std::size_t nf = mesh.triangles.size();
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edges;  // (edge key, face)
  edges.reserve(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (std::size_t k = 0; k < 3; ++k) {
      const Index a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
      edges.emplace_back((std::uint64_t{std::min(a, b)} << 32) | std::max(a, b), static_cast<std::uint32_t>(f));
    }
  detail::sort_by_edge(edges, mesh.vertices.size(), [](const auto& e) { return e.first >> 32; },
                       [](const auto& e) { return e.first & 0xFFFFFFFFu; });
  UnionFind faces(nf);
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i].first == edges[i - 1].first) faces.unite(edges[i].second, edges[i - 1].second);
  std::vector<std::uint32_t> id(nf), label(nf, UINT32_MAX);
  std::uint32_t next = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    std::uint32_t& l = label[faces.find(f)];
    if (l == UINT32_MAX) l = next++;
    id[f] = l;
  }
  return id;
}

}  // namespace repair_detail

double signed_volume(const TriangleMesh& mesh) {
  const Eigen::Vector3d centre = bounding_box(mesh).center();
  double six_v = 0.0;
  for (const Triangle& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - centre;
    const Eigen::Vector3d b = mesh.vertices[t[1]] - centre;
    const Eigen::Vector3d c = mesh.vertices[t[2]] - centre;
    six_v += a.dot(b.cross(c));
  }
  return six_v / 6.0;
}

}  // namespace inertigrasp::geometry
