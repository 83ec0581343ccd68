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
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  std::uint32_t find(std::uint32_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::uint32_t> parent_;
};

// Half-edge h = 3 f + k runs from corner k to corner k + 1 of face f.
bool forward(const TriangleMesh& mesh, std::uint32_t h) {  // from the lower vertex index to the higher
  const Triangle& t = mesh.triangles[h / 3];
  return t[h % 3] < t[(h % 3 + 1) % 3];
}
std::uint32_t corner_of_lo(const TriangleMesh& mesh, std::uint32_t h) {  // as a corner number 3 f + k
  return forward(mesh, h) ? h : h - h % 3 + (h % 3 + 1) % 3;
}
std::uint32_t corner_of_hi(const TriangleMesh& mesh, std::uint32_t h) {
  return forward(mesh, h) ? h - h % 3 + (h % 3 + 1) % 3 : h;
}

}  // namespace

SoupDiagnostics diagnose_soup(const TriangleMesh& mesh) {
  SoupDiagnostics d;
  const std::size_t nf = mesh.triangles.size();
  for (std::size_t f = 0; f < nf; ++f) {
    // Zero area relative to the longest edge: sin(angle) below 1e-12.
    const Triangle& t = mesh.triangles[f];
    const Eigen::Vector3d& p = mesh.vertices[t[0]];
    const Eigen::Vector3d& q = mesh.vertices[t[1]];
    const Eigen::Vector3d& r = mesh.vertices[t[2]];
    const double longest2 = std::max({(q - p).squaredNorm(), (r - q).squaredNorm(), (p - r).squaredNorm()});
    if ((q - p).cross(r - p).norm() <= 1e-12 * longest2) ++d.zero_area_faces;
  }
  const std::vector<std::uint32_t> uses = detail::sorted_half_edges(mesh);

  UnionFind faces(nf);
  UnionFind corners(3 * nf);  // corners joined when their faces share an edge at that vertex
  for (std::size_t i = 0; i < uses.size();) {
    const std::pair<Index, Index> edge = detail::half_edge_ends(mesh, uses[i]);
    std::size_t j = i;
    while (j < uses.size() && detail::half_edge_ends(mesh, uses[j]) == edge) ++j;
    const std::size_t count = j - i;
    if (count == 1) ++d.boundary_edges;
    if (count > 2) ++d.non_manifold_edges;
    if (count == 2 && forward(mesh, uses[i]) == forward(mesh, uses[i + 1])) ++d.misoriented_edges;
    for (std::size_t k = i + 1; k < j; ++k) {
      faces.unite(uses[i] / 3, uses[k] / 3);
      corners.unite(corner_of_lo(mesh, uses[i]), corner_of_lo(mesh, uses[k]));
      corners.unite(corner_of_hi(mesh, uses[i]), corner_of_hi(mesh, uses[k]));
    }
    i = j;
  }
  for (std::size_t f = 0; f < nf; ++f)
    if (faces.find(static_cast<std::uint32_t>(f)) == f) ++d.components;

  // A vertex whose corners fall into more than one edge-connected fan is a
  // pinch (non-manifold vertex). Vertices on non-manifold edges are not
  // counted again: all faces of such an edge are joined above.
  std::vector<std::uint32_t> first_fan(mesh.vertices.size(), UINT32_MAX);
  std::vector<bool> pinched(mesh.vertices.size(), false);
  for (std::size_t f = 0; f < nf; ++f)
    for (std::size_t k = 0; k < 3; ++k) {
      const Index v = mesh.triangles[f][k];
      const std::uint32_t fan = corners.find(static_cast<std::uint32_t>(3 * f + k));
      if (first_fan[v] == UINT32_MAX)
        first_fan[v] = fan;
      else if (first_fan[v] != fan)
        pinched[v] = true;
    }
  d.non_manifold_vertices = static_cast<std::size_t>(std::count(pinched.begin(), pinched.end(), true));
  return d;
}

std::vector<std::uint32_t> face_components(const TriangleMesh& mesh) {
  const std::size_t nf = mesh.triangles.size();
  const std::vector<std::uint32_t> half = detail::sorted_half_edges(mesh);
  UnionFind faces(nf);
  for (std::size_t i = 1; i < half.size(); ++i)
    if (detail::half_edge_ends(mesh, half[i]) == detail::half_edge_ends(mesh, half[i - 1]))
      faces.unite(half[i] / 3, half[i - 1] / 3);
  std::vector<std::uint32_t> id(nf), label(nf, UINT32_MAX);
  std::uint32_t next = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    std::uint32_t& l = label[faces.find(static_cast<std::uint32_t>(f))];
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
