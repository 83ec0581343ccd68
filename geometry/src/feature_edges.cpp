// Edge table and feature-edge classification (sharp convex / concave,
// boundary, non-manifold), for contacts away from facet borders (seed paper,
// section V.B).
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/features.hpp>

#include "edge_sort.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

namespace inertigrasp::geometry {

const char* to_string(EdgeKind kind) {
  switch (kind) {
    case EdgeKind::sharp_convex: return "sharp-convex";
    case EdgeKind::sharp_concave: return "sharp-concave";
    case EdgeKind::boundary: return "boundary";
    case EdgeKind::non_manifold: return "non-manifold";
  }
  return "unknown";
}

MeshEdges mesh_edges(const TriangleMesh& mesh) {
  // Runs of equal ends among the sorted half-edges are the edges, in a
  // deterministic order, without a hash map.
  const std::vector<std::uint32_t> half = detail::sorted_half_edges(mesh);
  MeshEdges out;
  out.face_edges.resize(mesh.triangles.size());
  out.faces.reserve(half.size());
  out.face_start.push_back(0);
  for (std::size_t i = 0; i < half.size();) {
    const std::pair<Index, Index> edge = detail::half_edge_ends(mesh, half[i]);
    const auto e = static_cast<std::uint32_t>(out.vertices.size());
    out.vertices.push_back({edge.first, edge.second});
    std::size_t j = i;
    for (; j < half.size() && detail::half_edge_ends(mesh, half[j]) == edge; ++j) {
      out.faces.push_back(half[j] / 3);
      out.face_edges[half[j] / 3][half[j] % 3] = e;
    }
    out.face_start.push_back(static_cast<std::uint32_t>(out.faces.size()));
    i = j;
  }
  return out;
}

namespace {

// +1 when triangle f runs along the edge a -> b, -1 when b -> a.
int direction_in(const Triangle& t, Index a, Index b) {
  for (int k = 0; k < 3; ++k) {
    const Index p = t[static_cast<std::size_t>(k)], q = t[static_cast<std::size_t>((k + 1) % 3)];
    if (p == a && q == b) return 1;
    if (p == b && q == a) return -1;
  }
  return 0;
}

Index opposite_vertex(const Triangle& t, Index a, Index b) {
  for (Index v : t)
    if (v != a && v != b) return v;
  return t[0];
}

}  // namespace

std::vector<FeatureEdge> find_feature_edges(const TriangleMesh& mesh, const MeshEdges& edges,
                                            double sharp_angle_deg) {
  if (!(sharp_angle_deg >= 0.0 && sharp_angle_deg < 180.0))
    throw InputError("find_feature_edges: sharp_angle_deg = " + std::to_string(sharp_angle_deg) +
                     " must lie in [0, 180)");
  std::vector<FeatureEdge> out;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges.vertices[e];
    if (a == b) continue;  // zero-length edge of a degenerate triangle: no segment to avoid
    const std::size_t n = edges.face_count(e);
    const std::uint32_t* faces = edges.faces.data() + edges.face_start[e];
    FeatureEdge fe;
    fe.vertices = {a, b};
    fe.points = {mesh.vertices[a], mesh.vertices[b]};
    fe.normal_angle_deg = std::numeric_limits<double>::quiet_NaN();
    fe.faces = {faces[0], n > 1 ? faces[1] : kNoFace};
    if (n == 1) {
      fe.kind = EdgeKind::boundary;
      out.push_back(fe);
      continue;
    }
    if (n > 2) {
      fe.kind = EdgeKind::non_manifold;
      out.push_back(fe);
      continue;
    }
    const Triangle& t1 = mesh.triangles[faces[0]];
    const Triangle& t2 = mesh.triangles[faces[1]];
    const Eigen::Vector3d n1 = unit_normal(mesh, faces[0]);
    Eigen::Vector3d n2 = unit_normal(mesh, faces[1]);
    if (n1.isZero() || n2.isZero()) continue;
    // Consistently oriented neighbours traverse the shared edge in opposite
    // directions; otherwise flip one normal so the angle measures the fold.
    if (direction_in(t1, a, b) == direction_in(t2, a, b)) n2 = -n2;
    // atan2 keeps accuracy for nearly flat and nearly folded pairs, where
    // acos of the dot product loses half the digits.
    const double angle = std::atan2(n1.cross(n2).norm(), n1.dot(n2)) * 180.0 / M_PI;
    if (!(angle > sharp_angle_deg)) continue;
    fe.normal_angle_deg = angle;
    // Convex when the far vertex of the second triangle lies behind the
    // first triangle's (outward) plane.
    const Eigen::Vector3d far = mesh.vertices[opposite_vertex(t2, a, b)];
    fe.kind = n1.dot(far - mesh.vertices[a]) < 0.0 ? EdgeKind::sharp_convex : EdgeKind::sharp_concave;
    out.push_back(fe);
  }
  return out;
}

}  // namespace inertigrasp::geometry
