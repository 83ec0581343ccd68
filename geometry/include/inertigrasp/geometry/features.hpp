// Surface features for "stable grasps away from facet borders" (seed paper,
// section V.B): a grasp is more stable when its contacts lie in the middle of
// the object's facets, far from the edges between them. This header gives
//
//  - the mesh's undirected edges with their incident triangles (`MeshEdges`);
//  - feature edges: sharp edges (angle between the two incident triangles'
//    normals above a threshold, convex or concave), boundary edges (one
//    triangle) and non-manifold edges (three or more), as segments;
//  - planar facet regions: the paper's "facets" are the polygons of the
//    model, which a triangle mesh has split into coplanar triangles; region
//    growing merges them back (`FacetRegions`), with each region's normal,
//    area and the edges bordering it;
//  - nearest-segment queries over those edges (`SegmentIndex`, an Embree BVH
//    of user segments with `rtcPointQuery`, distances exact in double), and
//    `SurfaceFeatures`, the bundle a grasp planner keeps per object.
//
// Conventions: vertices are welded by index only (run repair first on soups:
// duplicated positions make every edge a boundary). Normals are the unit
// (b - a) x (c - a) of each triangle, outward on a repaired mesh. Angles are
// in degrees in the options, distances in mesh units. An edge next to a
// zero-area triangle is never sharp (that triangle has no normal). Where the
// two triangles of an edge are inconsistently oriented (the edge runs the same
// way in both), one normal is flipped before measuring the angle, so a
// mis-oriented but flat pair is not reported as a sharp edge.
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace inertigrasp::geometry {

inline constexpr std::uint32_t kNoRegion = std::numeric_limits<std::uint32_t>::max();
inline constexpr std::uint32_t kNoFace = std::numeric_limits<std::uint32_t>::max();

// ------------------------------------------------------------------ edge table

/// Undirected edges of an indexed mesh, each with its incident triangles
/// (compressed rows: the faces of edge e are faces[face_start[e] ..
/// face_start[e + 1])), and for each triangle its three edges, edge k joining
/// corner k to corner (k + 1) % 3.
struct MeshEdges {
  std::vector<std::array<Index, 2>> vertices;           ///< #E (v0 < v1)
  std::vector<std::uint32_t> face_start;                ///< #E + 1
  std::vector<std::uint32_t> faces;                     ///< incident triangles
  std::vector<std::array<std::uint32_t, 3>> face_edges;  ///< #F

  [[nodiscard]] std::size_t size() const { return vertices.size(); }
  [[nodiscard]] std::size_t face_count(std::size_t e) const { return face_start[e + 1] - face_start[e]; }
};

/// Builds the edge table. Zero-length edges (a triangle with a repeated
/// index) are kept so every triangle has three edges.
[[nodiscard]] MeshEdges mesh_edges(const TriangleMesh& mesh);

// --------------------------------------------------------------- feature edges

enum class EdgeKind : std::uint8_t {
  sharp_convex,   ///< two triangles, angle > threshold, the solid lies inside the wedge < 180 deg
  sharp_concave,  ///< two triangles, angle > threshold, a re-entrant (valley) edge
  boundary,       ///< one triangle: a hole or an open sheet
  non_manifold,   ///< three or more triangles
};

[[nodiscard]] const char* to_string(EdgeKind kind);

struct FeatureEdge {
  std::array<Index, 2> vertices;         ///< mesh vertex ids, v0 < v1
  std::array<Eigen::Vector3d, 2> points;  ///< the segment's end points
  EdgeKind kind;
  /// Angle between the two triangles' normals in degrees (0 = flat); NaN for
  /// boundary and non-manifold edges.
  double normal_angle_deg;
  std::array<std::uint32_t, 2> faces;  ///< first two incident triangles (kNoFace when absent)
};

/// Sharp, boundary and non-manifold edges, in edge-table order.
/// sharp_angle_deg must lie in [0, 180).
[[nodiscard]] std::vector<FeatureEdge> find_feature_edges(const TriangleMesh& mesh, const MeshEdges& edges,
                                                          double sharp_angle_deg);

// --------------------------------------------------------------- facet regions

struct FeatureOptions {
  double sharp_angle_deg = 30.0;    ///< normal angle above which an edge is sharp, [0, 180)
  double coplanar_angle_deg = 1.0;  ///< max normal angle between neighbours of one region, [0, 180)
  /// Max distance of a region's vertices from the plane of its seed triangle,
  /// relative to the bounding-box diagonal; +inf turns region growing into
  /// smooth-patch growing (only the neighbour angle matters). Must be >= 0.
  double plane_distance_rel = 1e-3;
};

struct Region {
  Eigen::Vector3d normal;    ///< area-weighted mean unit normal (zero if all its triangles have zero area)
  double area = 0.0;
  Eigen::Vector3d centroid;  ///< area-weighted centroid of its triangles (vertex mean if area is zero)
  std::uint32_t seed = 0;    ///< triangle the region was grown from (its largest)
  std::uint32_t triangles = 0;
};

/// An edge on the border of a region: between two regions, or a boundary or
/// non-manifold edge (then `regions[1]` is kNoRegion; a non-manifold edge
/// appears once per distinct region around it).
struct RegionBorder {
  std::array<Index, 2> vertices;
  std::array<Eigen::Vector3d, 2> points;
  std::array<std::uint32_t, 2> regions;
};

struct FacetRegions {
  std::vector<std::uint32_t> region_of;  ///< #F region id per triangle
  std::vector<Region> regions;
  std::vector<RegionBorder> borders;
};

/// Region growing from the largest unassigned triangle: a neighbour across a
/// two-triangle edge joins when its normal is within coplanar_angle_deg of
/// the triangle it is reached from and its vertices are within
/// plane_distance_rel * diagonal of the seed's plane. Deterministic.
[[nodiscard]] FacetRegions find_facet_regions(const TriangleMesh& mesh, const MeshEdges& edges,
                                              const FeatureOptions& options);

// ------------------------------------------------------------- segment queries

/// BVH over 3D segments answering "nearest segment to p", optionally among
/// those a predicate accepts. Embree user geometry + rtcPointQuery; distances
/// are computed in double. Immutable, thread-safe queries.
class SegmentIndex {
 public:
  struct Nearest {
    std::size_t segment;    ///< index into the constructor's list
    Eigen::Vector3d point;  ///< closest point on that segment
    double distance;
  };
  using Segment = std::array<Eigen::Vector3d, 2>;

  /// Segments must have finite end points (InputError otherwise); an empty
  /// list is allowed (every query then returns nullopt).
  explicit SegmentIndex(std::vector<Segment> segments);
  ~SegmentIndex();
  SegmentIndex(SegmentIndex&&) noexcept;
  SegmentIndex& operator=(SegmentIndex&&) noexcept;
  SegmentIndex(const SegmentIndex&) = delete;
  SegmentIndex& operator=(const SegmentIndex&) = delete;

  /// Nearest segment to p (finite, else InputError), or nullopt when there is
  /// none (empty index, or no segment passes `accept`).
  [[nodiscard]] std::optional<Nearest> nearest(const Eigen::Vector3d& p,
                                               const std::function<bool(std::size_t)>& accept = {}) const;
  [[nodiscard]] std::size_t size() const;
  [[nodiscard]] const std::vector<Segment>& segments() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ------------------------------------------------------------------ the bundle

/// Everything above for one mesh, built once. Immutable and thread-safe.
class SurfaceFeatures {
 public:
  /// Throws InputError for an invalid mesh (see validate()), an empty mesh
  /// or options out of range.
  explicit SurfaceFeatures(const TriangleMesh& mesh, FeatureOptions options = {});
  ~SurfaceFeatures();
  SurfaceFeatures(SurfaceFeatures&&) noexcept;
  SurfaceFeatures& operator=(SurfaceFeatures&&) noexcept;

  [[nodiscard]] const FeatureOptions& options() const;
  [[nodiscard]] const MeshEdges& mesh_edges() const;
  /// Sharp, boundary and non-manifold edges.
  [[nodiscard]] const std::vector<FeatureEdge>& edges() const;
  [[nodiscard]] std::size_t count(EdgeKind kind) const;

  [[nodiscard]] std::uint32_t region_of(std::size_t triangle) const;  ///< InputError when out of range
  [[nodiscard]] const std::vector<Region>& regions() const;
  [[nodiscard]] const std::vector<RegionBorder>& region_borders() const;

  /// Nearest feature edge to p; nullopt when the mesh has none (a smooth
  /// closed surface).
  [[nodiscard]] std::optional<SegmentIndex::Nearest> nearest_feature_edge(const Eigen::Vector3d& p) const;
  /// Distance to the nearest feature edge, +inf when there is none.
  [[nodiscard]] double distance_to_feature_edge(const Eigen::Vector3d& p) const;

  /// Nearest region-border edge to p; with `region`, only the borders of that
  /// region (the useful one for a contact on that region: across a thin part
  /// another region's border may be nearer in space). `segment` indexes
  /// region_borders().
  [[nodiscard]] std::optional<SegmentIndex::Nearest> nearest_region_border(
      const Eigen::Vector3d& p, std::optional<std::uint32_t> region = std::nullopt) const;
  /// Distance to the nearest region border, +inf when there is none.
  [[nodiscard]] double distance_to_region_border(const Eigen::Vector3d& p,
                                                 std::optional<std::uint32_t> region = std::nullopt) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inertigrasp::geometry
