// SurfaceFeatures: feature edges, facet regions and the two segment indexes
// (feature edges, region borders) built once per object, for the planner's
// "away from facet borders" test (seed paper, section V.B).
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/features.hpp>

#include <algorithm>
#include <limits>
#include <mutex>
#include <optional>
#include <string>

namespace inertigrasp::geometry {
namespace {
// A region with at most this many borders is searched by a plain loop over
// them, which beats a filtered BVH query: that one visits every other
// region's borders nearby (ray_scene_bench, RegionBorderDistance).
constexpr std::uint32_t kDirectBorders = 64;
}  // namespace

struct SurfaceFeatures::Impl {
  FeatureOptions options;
  MeshEdges edges;
  std::vector<FeatureEdge> feature_edges;
  FacetRegions regions;
  SegmentIndex feature_index;
  // Built on first use: only a global query or a region with more than
  // kDirectBorders borders needs it, and a scanned mesh, whose region
  // borders are most of its edges (an index as large as the mesh), rarely
  // has either.
  mutable std::once_flag border_index_once;
  mutable std::optional<SegmentIndex> border_index_storage;
  [[nodiscard]] const SegmentIndex& border_index() const {
    std::call_once(border_index_once, [this] { border_index_storage.emplace(segments_of(regions.borders)); });
    return *border_index_storage;
  }
  // Border edges of each region (compressed rows).
  std::vector<std::uint32_t> region_border_start, region_border_ids;

  Impl(const TriangleMesh& mesh, const FeatureOptions& opts, MeshEdges e, std::vector<FeatureEdge> fe,
       FacetRegions fr)
      : options(opts),
        edges(std::move(e)),
        feature_edges(std::move(fe)),
        regions(std::move(fr)),
        feature_index(segments_of(feature_edges)) {
    (void)mesh;
    region_border_start.assign(regions.regions.size() + 1, 0);
    for (const RegionBorder& b : regions.borders)
      for (std::uint32_t r : b.regions)
        if (r != kNoRegion) ++region_border_start[r + 1];
    for (std::size_t r = 1; r < region_border_start.size(); ++r) region_border_start[r] += region_border_start[r - 1];
    region_border_ids.resize(region_border_start.back());
    std::vector<std::uint32_t> fill(region_border_start.begin(), region_border_start.end() - 1);
    for (std::size_t i = 0; i < regions.borders.size(); ++i)
      for (std::uint32_t r : regions.borders[i].regions)
        if (r != kNoRegion) region_border_ids[fill[r]++] = static_cast<std::uint32_t>(i);
  }

  template <class Edges>
  static std::vector<SegmentIndex::Segment> segments_of(const Edges& list) {
    std::vector<SegmentIndex::Segment> s;
    s.reserve(list.size());
    for (const auto& e : list) s.push_back(e.points);
    return s;
  }
};

namespace {
const TriangleMesh& checked(const TriangleMesh& mesh) {
  validate(mesh, "SurfaceFeatures mesh");
  if (mesh.triangles.empty()) throw InputError("SurfaceFeatures mesh: has no triangles; at least one is required");
  return mesh;
}
}  // namespace

SurfaceFeatures::SurfaceFeatures(const TriangleMesh& mesh, FeatureOptions options) {
  MeshEdges edges = geometry::mesh_edges(checked(mesh));
  std::vector<FeatureEdge> fe = find_feature_edges(mesh, edges, options.sharp_angle_deg);
  FacetRegions fr = find_facet_regions(mesh, edges, options);
  impl_ = std::make_unique<Impl>(mesh, options, std::move(edges), std::move(fe), std::move(fr));
}

SurfaceFeatures::~SurfaceFeatures() = default;
SurfaceFeatures::SurfaceFeatures(SurfaceFeatures&&) noexcept = default;
SurfaceFeatures& SurfaceFeatures::operator=(SurfaceFeatures&&) noexcept = default;

const FeatureOptions& SurfaceFeatures::options() const { return impl_->options; }
const MeshEdges& SurfaceFeatures::mesh_edges() const { return impl_->edges; }
const std::vector<FeatureEdge>& SurfaceFeatures::edges() const { return impl_->feature_edges; }

std::size_t SurfaceFeatures::count(EdgeKind kind) const {
  std::size_t n = 0;
  for (const FeatureEdge& e : impl_->feature_edges) n += e.kind == kind ? 1 : 0;
  return n;
}

std::uint32_t SurfaceFeatures::region_of(std::size_t triangle) const {
  if (triangle >= impl_->regions.region_of.size())
    throw InputError("SurfaceFeatures::region_of: triangle " + std::to_string(triangle) + " out of range (mesh has " +
                     std::to_string(impl_->regions.region_of.size()) + " triangles)");
  return impl_->regions.region_of[triangle];
}

const std::vector<Region>& SurfaceFeatures::regions() const { return impl_->regions.regions; }
const std::vector<RegionBorder>& SurfaceFeatures::region_borders() const { return impl_->regions.borders; }

std::optional<SegmentIndex::Nearest> SurfaceFeatures::nearest_feature_edge(const Eigen::Vector3d& p) const {
  return impl_->feature_index.nearest(p);
}

double SurfaceFeatures::distance_to_feature_edge(const Eigen::Vector3d& p) const {
  const auto n = nearest_feature_edge(p);
  return n ? n->distance : std::numeric_limits<double>::infinity();
}

std::optional<SegmentIndex::Nearest> SurfaceFeatures::nearest_region_border(const Eigen::Vector3d& p,
                                                                            std::optional<std::uint32_t> region) const {
  if (!region) return impl_->border_index().nearest(p);
  if (*region >= impl_->regions.regions.size())
    throw InputError("SurfaceFeatures::nearest_region_border: region " + std::to_string(*region) +
                     " out of range (there are " + std::to_string(impl_->regions.regions.size()) + " regions)");
  const auto& borders = impl_->regions.borders;
  const std::uint32_t r = *region;
  const std::uint32_t begin = impl_->region_border_start[r], end = impl_->region_border_start[r + 1];
  if (end - begin <= kDirectBorders) {
    if (!p.allFinite())
      throw InputError("SurfaceFeatures::nearest_region_border: query point has a non-finite coordinate (NaN or inf)");
    std::optional<SegmentIndex::Nearest> best;
    for (std::uint32_t k = begin; k < end; ++k) {
      const std::uint32_t i = impl_->region_border_ids[k];
      const Eigen::Vector3d& a = borders[i].points[0];
      const Eigen::Vector3d ab = borders[i].points[1] - a;
      const double len2 = ab.squaredNorm();
      const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      const Eigen::Vector3d q = a + t * ab;
      const double d = (q - p).norm();
      if (!best || d < best->distance) best = SegmentIndex::Nearest{i, q, d};
    }
    return best;
  }
  return impl_->border_index().nearest(
      p, [&borders, r](std::size_t s) { return borders[s].regions[0] == r || borders[s].regions[1] == r; });
}

double SurfaceFeatures::distance_to_region_border(const Eigen::Vector3d& p, std::optional<std::uint32_t> region) const {
  const auto n = nearest_region_border(p, region);
  return n ? n->distance : std::numeric_limits<double>::infinity();
}

}  // namespace inertigrasp::geometry
