// Exact closest-point queries whose cost grows little with the mesh's
// resolution on a smooth or piecewise-flat surface (docs/geometry.md,
// "Closest points: the patch tree").
//
// Why not the ray scene's BVH: a sphere of radius d tangent to a surface
// meshed with triangles of edge e overlaps the axis-aligned boxes of about
// d / e triangles about the tangent point (a box is as thick as its
// triangle is wide unless the triangle is axis aligned), so a fingertip
// query at d = R_f visits 16 times more triangles when e shrinks 16 times.
// Here the triangles are grouped into *patches*, connected regions whose
// normals lie within a small angle of the patch's mean normal, and each
// patch has its own tree of boxes in a frame whose third axis is that mean
// normal: a box of such a tree is as thick as its triangles tilt, not as
// they are wide, so the tangent sphere opens only the boxes that hold the
// tangent point, and a patch whose outline (the convex hull of its vertices
// in its plane, with its height range) is farther than the best answer so
// far is skipped before its tree is opened. Embree's BVH over the patches'
// world boxes finds the patches near a query. The ray scene uses it when
// the patches are large (docs/geometry.md, "Which search a mesh gets").
//
// Answers are exact: the minimum over all triangles of (squared distance
// in double, triangle index), the bounds being conservative (float boxes
// rounded outwards, the search radius padded far beyond the double
// rounding of the frame changes). So the answer does not depend on the
// patches, the trees or the order of the search.
#pragma once

#include "closest_point_search.hpp"

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <Eigen/Core>
#include <embree3/rtcore.h>

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace inertigrasp::geometry::detail {

/// The triangles in patches: patch k holds triangles[begin[k] .. begin[k + 1]).
struct PatchGrouping {
  std::vector<std::uint32_t> triangles, begin;
  [[nodiscard]] double mean_size() const {
    return begin.size() > 1 ? static_cast<double>(triangles.size()) / static_cast<double>(begin.size() - 1) : 0.0;
  }
};

/// Region growing over triangles that share a vertex (`vertex_start` /
/// `vertex_faces`, CSR), seeds in index order: a triangle joins a patch when
/// its normal is within `max_normal_angle_deg` of the seed's. A degenerate
/// triangle is a patch of its own.
PatchGrouping group_into_patches(const TriangleMesh& mesh, std::span<const std::uint32_t> vertex_start,
                                 std::span<const std::uint32_t> vertex_faces, double max_normal_angle_deg = 3.0);

struct PatchTreeOptions {
  std::uint32_t leaf_triangles = 4;
};

class PatchTree final : public ClosestPointSearch {
 public:
  /// Indexes the triangles of `mesh` (which must outlive the tree and not
  /// change) in the given patches.
  PatchTree(const TriangleMesh& mesh, PatchGrouping patches, const PatchTreeOptions& options = {});
  ~PatchTree() override;
  PatchTree(const PatchTree&) = delete;
  PatchTree& operator=(const PatchTree&) = delete;

  void closest(const Eigen::Vector3d& p, double max_distance, ClosestCandidate& best) const override;
  [[nodiscard]] bool any_within(const Eigen::Vector3d& p, double max_distance) const override;

 private:
  // A box in its patch's frame, 32 bytes, so that the two children of a
  // node, stored side by side, fill one cache line.
  // count == 0: an inner node, children at first and first + 1; else a leaf
  // holding items [first, first + count) of its item list.
  struct alignas(32) Node {
    std::array<float, 3> lo, hi;
    std::uint32_t first, count;
  };
  // A patch lies in the prism (hull grown by hull_slack) x [z_lo, z_hi] of
  // its frame: the convex hull of its vertices projected on the frame's
  // first two axes, and their heights along the third. On a flat patch that
  // prism is the patch's own outline, so a query whose nearest point lies
  // on a neighbouring patch across a crease skips this one at once.
  struct Patch {
    Eigen::Matrix3d rotation;  // rows: the frame's axes in world coordinates
    Eigen::Vector3d origin;
    double z_lo, z_hi, hull_slack;
    std::uint32_t root;        // in patch_nodes_
    std::uint32_t hull_begin, hull_size;  // in hull_, counter-clockwise
  };
  struct Search;

  const TriangleMesh* mesh_;
  double scale_;  // bounding-box diagonal: the absolute part of the margins
  std::vector<Patch> patches_;
  std::vector<Node> patch_nodes_;     // every patch's tree
  std::vector<std::uint32_t> triangles_;  // patch-tree leaf items: mesh triangles
  std::vector<Eigen::Vector2d> hull_;  // every patch's hull
  std::vector<std::array<float, 6>> world_boxes_;  // by patch: lo xyz, hi xyz
  RTCScene top_ = nullptr;  // Embree's BVH over world_boxes_
  double float_pad_ = 0.0;  // float rounding of the scene's coordinates

  [[nodiscard]] double patch_distance2(const Patch& patch, const Eigen::Vector3d& q) const;
  struct Query;
  using VisitTriangle = bool (*)(Query&, std::uint32_t);
  [[nodiscard]] Query start_query(const Eigen::Vector3d& p, VisitTriangle visit, void* state) const;
  void build_top_scene(std::span<const std::array<float, 6>> world);
  void run(Query& query) const;
  static bool search_callback(RTCPointQueryFunctionArguments* args);
  bool search_patch(Query& query, std::uint32_t id) const;
  static std::uint32_t build(std::vector<Node>& nodes, std::span<std::uint32_t> items, std::uint32_t items_offset,
                             std::span<const std::array<float, 6>> boxes, std::uint32_t leaf_size);
};

}  // namespace inertigrasp::geometry::detail
