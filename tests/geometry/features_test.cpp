// Feature edges, facet regions and nearest-edge distances: counts and
// distances known in closed form on a box, a faceted cylinder and small
// hand-made sheets, and nearest-edge queries against brute force.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/features.hpp>
#include <inertigrasp/geometry/import.hpp>

#include <shared_meshes.hpp>

#include "analytic_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace inertigrasp::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using test::box_mesh;  // tests/support/analytic_meshes.hpp

// Regular n-gon prism (a faceted cylinder) of radius r around z, z in [0, h]:
// each side is a quad split in two, each cap a fan around its centre.
TriangleMesh cylinder(int n, double r, double h, bool caps = true) {
  TriangleMesh m;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
    m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), h);
  }
  const auto un = static_cast<Index>(n);
  for (Index i = 0; i < un; ++i) {
    const Index j = (i + 1) % un;
    m.triangles.push_back({2 * i, 2 * j, 2 * j + 1});
    m.triangles.push_back({2 * i, 2 * j + 1, 2 * i + 1});
  }
  if (caps) {
    m.vertices.emplace_back(0, 0, 0);
    m.vertices.emplace_back(0, 0, h);
    const Index bottom = 2 * un, top = 2 * un + 1;
    for (Index i = 0; i < un; ++i) {
      const Index j = (i + 1) % un;
      m.triangles.push_back({bottom, 2 * j, 2 * i});
      m.triangles.push_back({top, 2 * i + 1, 2 * j + 1});
    }
  }
  return m;
}

// Two triangles sharing the edge (0,0,0)-(1,0,0): one in z = 0 (normal +z),
// the other folded by `fold_deg` about the edge. Positive fold tilts it
// downward (a ridge: convex), negative upward (a valley: concave).
TriangleMesh folded_pair(double fold_deg) {
  const double a = fold_deg * M_PI / 180.0;
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -std::cos(a), -std::sin(a)}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}};
  return m;
}

// The shared files exactly as stored (no vertex joining), through the
// project's importer.
TriangleMesh read_raw(const std::filesystem::path& path) {
  ImportOptions options;
  options.join_identical_vertices = false;
  return import_mesh(path, options);
}

double brute_segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  // Independent of the library: minimise |a + s (b - a) - p| by dense
  // sampling refined with a closed-form projection per sample interval.
  const Eigen::Vector3d ab = b - a;
  double s = ab.squaredNorm() > 0 ? (p - a).dot(ab) / ab.squaredNorm() : 0.0;
  s = std::min(1.0, std::max(0.0, s));
  return (a + s * ab - p).norm();
}

// ---------------------------------------------------------------------- box

TEST(Features, BoxHasTwelveSharpEdgesAndSixRegions) {
  const double side = 2.0;
  const TriangleMesh mesh = box_mesh({0, 0, 0}, {side, side, side});
  const SurfaceFeatures f(mesh);
  EXPECT_EQ(f.mesh_edges().size(), 18u);  // 12 box edges + 6 face diagonals
  EXPECT_EQ(f.edges().size(), 12u);
  EXPECT_EQ(f.count(EdgeKind::sharp_convex), 12u);
  EXPECT_EQ(f.count(EdgeKind::sharp_concave), 0u);
  EXPECT_EQ(f.count(EdgeKind::boundary), 0u);
  for (const FeatureEdge& e : f.edges()) {
    EXPECT_NEAR(e.normal_angle_deg, 90.0, 1e-12);
    EXPECT_NEAR((e.points[1] - e.points[0]).norm(), side, 1e-15);  // never a diagonal
  }
  ASSERT_EQ(f.regions().size(), 6u);
  std::set<std::uint32_t> ids;
  for (std::size_t t = 0; t < 12; ++t) ids.insert(f.region_of(t));
  EXPECT_EQ(ids.size(), 6u);
  for (std::size_t t = 0; t < 12; t += 2) EXPECT_EQ(f.region_of(t), f.region_of(t + 1));  // the two halves of a face
  for (const Region& r : f.regions()) {
    EXPECT_NEAR(r.area, side * side, 1e-14);
    EXPECT_EQ(r.triangles, 2u);
    EXPECT_NEAR(r.normal.cwiseAbs().maxCoeff(), 1.0, 1e-15);  // an axis
  }
  EXPECT_EQ(f.region_borders().size(), 12u);
  // Face centre of the top face: half a side from the nearest edge/border.
  const Eigen::Vector3d centre(1, 1, 2);
  EXPECT_NEAR(f.distance_to_feature_edge(centre), side / 2, 1e-15);
  EXPECT_NEAR(f.distance_to_region_border(centre), side / 2, 1e-15);
  EXPECT_NEAR(f.distance_to_region_border(centre, f.region_of(2)), side / 2, 1e-15);
  // Off-centre point (0.3, 1.2) on the top face: nearest edge x = 0.
  EXPECT_NEAR(f.distance_to_feature_edge({0.3, 1.2, 2.0}), 0.3, 1e-15);
  const auto nearest = f.nearest_feature_edge({0.3, 1.2, 2.0});
  ASSERT_TRUE(nearest);
  EXPECT_NEAR((nearest->point - Eigen::Vector3d(0, 1.2, 2)).norm(), 0.0, 1e-15);
}

// ---------------------------------------------------------------- cylinder

TEST(Features, CylinderRimsAreSharpAndSidesAreStrips) {
  const int n = 64;
  const double r = 1.0, h = 2.0;
  const TriangleMesh mesh = cylinder(n, r, h);
  const SurfaceFeatures f(mesh);
  // Rims: 2n edges at 90 deg. Side edges are 360/n = 5.6 deg: not sharp.
  EXPECT_EQ(f.count(EdgeKind::sharp_convex), 2u * n);
  EXPECT_EQ(f.edges().size(), 2u * n);
  for (const FeatureEdge& e : f.edges()) EXPECT_NEAR(e.normal_angle_deg, 90.0, 1e-9);
  // Regions: 2 caps + n side strips (each strip's two triangles are coplanar).
  ASSERT_EQ(f.regions().size(), 2u + n);
  const double cap_area = 0.5 * n * r * r * std::sin(2 * M_PI / n);
  const double strip_area = 2.0 * r * std::sin(M_PI / n) * h;
  int caps = 0, strips = 0;
  for (const Region& reg : f.regions()) {
    if (std::abs(reg.area - cap_area) < 1e-12) {
      ++caps;
      EXPECT_EQ(reg.triangles, static_cast<std::uint32_t>(n));
      EXPECT_NEAR(std::abs(reg.normal.z()), 1.0, 1e-12);
    } else {
      EXPECT_NEAR(reg.area, strip_area, 1e-12);
      EXPECT_NEAR(reg.normal.z(), 0.0, 1e-12);
      ++strips;
    }
  }
  EXPECT_EQ(caps, 2);
  EXPECT_EQ(strips, n);
  // Borders: 2n rim edges + n vertical strip seams.
  EXPECT_EQ(f.region_borders().size(), 3u * n);
  // Middle of the top cap: the rim is at the apothem r cos(pi/n).
  EXPECT_NEAR(f.distance_to_feature_edge({0, 0, h}), r * std::cos(M_PI / n), 1e-12);
}

TEST(Features, CylinderSidesMergeWhenToleranceIsLargeAndPlanarityOff) {
  const int n = 64;
  const TriangleMesh mesh = cylinder(n, 1.0, 2.0);
  FeatureOptions smooth;
  smooth.coplanar_angle_deg = 10.0;  // above the 5.6 deg between strips
  smooth.plane_distance_rel = kInf;
  const SurfaceFeatures merged(mesh, smooth);
  EXPECT_EQ(merged.regions().size(), 3u);  // 2 caps + 1 side
  EXPECT_EQ(merged.region_borders().size(), 2u * n);
  // The same angle tolerance with the planarity test on keeps the strips:
  // a neighbour strip's far vertices lie 0.0096 from a strip's plane, more
  // than 1e-3 of the diagonal (0.0028).
  FeatureOptions planar;
  planar.coplanar_angle_deg = 10.0;
  const SurfaceFeatures strips(mesh, planar);
  EXPECT_EQ(strips.regions().size(), 2u + n);
}

TEST(Features, OpenCylinderHasBoundaryRims) {
  const int n = 32;
  const SurfaceFeatures f(cylinder(n, 1.0, 1.0, /*caps=*/false));
  EXPECT_EQ(f.count(EdgeKind::boundary), 2u * n);
  EXPECT_EQ(f.count(EdgeKind::sharp_convex) + f.count(EdgeKind::sharp_concave), 0u);
  for (const FeatureEdge& e : f.edges()) {
    EXPECT_TRUE(std::isnan(e.normal_angle_deg));
    EXPECT_EQ(e.faces[1], kNoFace);
  }
  // Each boundary edge borders one region and "no region".
  for (const RegionBorder& b : f.region_borders())
    if (b.regions[1] == kNoRegion) {
      EXPECT_NE(b.regions[0], kNoRegion);
    }
}

// ------------------------------------------------------- convex / concave etc.

TEST(Features, FoldDirectionDecidesConvexOrConcave) {
  for (double fold : {45.0, 90.0, 150.0}) {
    const SurfaceFeatures ridge(folded_pair(fold));
    EXPECT_EQ(ridge.count(EdgeKind::sharp_convex), 1u) << fold;
    EXPECT_EQ(ridge.count(EdgeKind::sharp_concave), 0u) << fold;
    EXPECT_EQ(ridge.count(EdgeKind::boundary), 4u);
    const SurfaceFeatures valley(folded_pair(-fold));
    EXPECT_EQ(valley.count(EdgeKind::sharp_concave), 1u) << fold;
    EXPECT_EQ(valley.count(EdgeKind::sharp_convex), 0u) << fold;
    for (const FeatureEdge& e : valley.edges())
      if (e.kind == EdgeKind::sharp_concave) {
        EXPECT_NEAR(e.normal_angle_deg, fold, 1e-9);
      }
  }
  // Below the threshold (default 30 deg) the fold is not an edge, and the
  // two triangles form two regions (above coplanar_angle_deg = 1).
  const SurfaceFeatures gentle(folded_pair(20.0));
  EXPECT_EQ(gentle.count(EdgeKind::sharp_convex), 0u);
  EXPECT_EQ(gentle.regions().size(), 2u);
  FeatureOptions low;
  low.sharp_angle_deg = 15.0;
  EXPECT_EQ(SurfaceFeatures(folded_pair(20.0), low).count(EdgeKind::sharp_convex), 1u);
}

TEST(Features, NonManifoldAndMisorientedEdges) {
  TriangleMesh fan;  // three triangles on the edge 0-1
  fan.vertices = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0.2}, {0.5, 0, 1}};
  fan.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const SurfaceFeatures f(fan);
  EXPECT_EQ(f.count(EdgeKind::non_manifold), 1u);
  EXPECT_EQ(f.count(EdgeKind::boundary), 6u);
  // Flat square split in two with the second triangle wound the other way:
  // the normals are opposite, but the pair is flat, not a 180 deg fold.
  TriangleMesh flipped;
  flipped.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  flipped.triangles = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_EQ(SurfaceFeatures(flipped).edges().size(), 4u);  // just the boundary
  flipped.triangles[1] = {0, 3, 2};
  const SurfaceFeatures g(flipped);
  EXPECT_EQ(g.edges().size(), 4u);
  EXPECT_EQ(g.count(EdgeKind::boundary), 4u);
}

TEST(Features, SmoothClosedSurfaceHasNoFeatureEdges) {
  const SurfaceFeatures f(cylinder(64, 1.0, 2.0), FeatureOptions{95.0, 1.0, 1e-3});
  EXPECT_TRUE(f.edges().empty());
  EXPECT_FALSE(f.nearest_feature_edge({0, 0, 0}));
  EXPECT_EQ(f.distance_to_feature_edge({0, 0, 0}), kInf);
}

TEST(Features, RejectsBadInput) {
  const TriangleMesh box = box_mesh({0, 0, 0}, {1, 1, 1});
  EXPECT_THROW(SurfaceFeatures(box, FeatureOptions{-1.0, 1.0, 1e-3}), InputError);
  EXPECT_THROW(SurfaceFeatures(box, FeatureOptions{180.0, 1.0, 1e-3}), InputError);
  EXPECT_THROW(SurfaceFeatures(box, FeatureOptions{kNaN, 1.0, 1e-3}), InputError);
  EXPECT_THROW(SurfaceFeatures(box, FeatureOptions{30.0, kNaN, 1e-3}), InputError);
  EXPECT_THROW(SurfaceFeatures(box, FeatureOptions{30.0, 1.0, -1.0}), InputError);
  EXPECT_THROW(SurfaceFeatures(TriangleMesh{}), InputError);
  TriangleMesh bad = box;
  bad.vertices[2].x() = kNaN;
  EXPECT_THROW(SurfaceFeatures{bad}, InputError);
  const SurfaceFeatures f(box);
  EXPECT_THROW((void)f.region_of(12), InputError);
  EXPECT_THROW((void)f.distance_to_region_border({0, 0, 0}, 6u), InputError);
  EXPECT_THROW((void)f.distance_to_feature_edge({kNaN, 0, 0}), InputError);
  EXPECT_THROW(SegmentIndex({SegmentIndex::Segment{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(kInf, 0, 0)}}),
               InputError);
  EXPECT_FALSE(SegmentIndex({}).nearest({0, 0, 0}));
  EXPECT_THROW((void)f.distance_to_feature_edge({0, 1e20, 0}), InputError);
}

TEST(Features, DegenerateTriangleDoesNotBreakRegionsOrEdges) {
  TriangleMesh m = box_mesh({0, 0, 0}, {1, 1, 1});
  m.triangles.push_back({0, 0, 1});  // zero area on the box edge 0-1
  const SurfaceFeatures f(m);
  EXPECT_EQ(f.regions().size(), 7u);  // it forms its own zero-area region
  EXPECT_EQ(f.regions().back().area, 0.0);
  EXPECT_NEAR(f.distance_to_feature_edge({0.5, 0.5, 1.0}), 0.5, 1e-15);
}

// ------------------------------------------------------------- brute force

// Nearest feature edge / region border against a loop over all segments.
void expect_nearest_matches_brute_force(const TriangleMesh& mesh, const FeatureOptions& options, int n,
                                        std::uint64_t seed, double tol) {
  const SurfaceFeatures f(mesh, options);
  ASSERT_FALSE(f.edges().empty());
  const Box3 box = bounding_box(mesh);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  std::uniform_int_distribution<std::uint32_t> pick_region(0, static_cast<std::uint32_t>(f.regions().size() - 1));
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = box.center() + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(box.extent());
    double best = kInf;
    for (const FeatureEdge& e : f.edges()) best = std::min(best, brute_segment_distance(p, e.points[0], e.points[1]));
    EXPECT_NEAR(f.distance_to_feature_edge(p), best, tol) << "point " << i;
    const std::uint32_t r = pick_region(rng);
    double best_all = kInf, best_r = kInf;
    for (const RegionBorder& b : f.region_borders()) {
      const double d = brute_segment_distance(p, b.points[0], b.points[1]);
      best_all = std::min(best_all, d);
      if (b.regions[0] == r || b.regions[1] == r) best_r = std::min(best_r, d);
    }
    EXPECT_NEAR(f.distance_to_region_border(p), best_all, tol) << "point " << i;
    EXPECT_NEAR(f.distance_to_region_border(p, r), best_r, tol) << "point " << i << " region " << r;
  }
}

TEST(FeaturesVsBruteForce, CylinderAndFarAwayBox) {
  expect_nearest_matches_brute_force(cylinder(48, 0.5, 1.5), {}, 500, 1, 1e-14);
  // Merged sides: a region with 96 border edges, past the 64 up to which
  // region-restricted queries loop instead of using the filtered BVH.
  expect_nearest_matches_brute_force(cylinder(48, 0.5, 1.5), FeatureOptions{30.0, 10.0, kInf}, 500, 5, 1e-14);
  // Coordinates near 1e4: the float BVH must not drop the true nearest edge.
  expect_nearest_matches_brute_force(box_mesh({1e4, 1e4, 1e4}, {1e4 + 1, 1e4 + 2, 1e4 + 3}), {}, 500, 2, 1e-11);
}

TEST(FeaturesVsBruteForce, Bunny) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "bunny_decimated.off");
  const TriangleMesh bunny = read_raw(path);
  FeatureOptions options;
  options.sharp_angle_deg = 40.0;
  const SurfaceFeatures f(bunny, options);
  // A closed scan: no boundary, some creases, and every triangle in a region.
  EXPECT_EQ(f.count(EdgeKind::boundary), 0u);
  EXPECT_EQ(f.count(EdgeKind::non_manifold), 0u);
  EXPECT_GT(f.edges().size(), 0u);
  double area = 0.0;
  for (const Region& r : f.regions()) area += r.area;
  EXPECT_NEAR(area, surface_area(bunny), 1e-12 * area);
  expect_nearest_matches_brute_force(bunny, options, 300, 3, 1e-14);
}

// Welds vertices at exactly equal positions (importers split vertices where
// per-corner normals differ, which would make every edge a boundary).
TriangleMesh weld_exact(const TriangleMesh& in) {
  TriangleMesh out;
  std::map<std::array<double, 3>, Index> ids;
  std::vector<Index> remap(in.vertices.size());
  for (std::size_t i = 0; i < in.vertices.size(); ++i) {
    const std::array<double, 3> key = {in.vertices[i].x(), in.vertices[i].y(), in.vertices[i].z()};
    auto [it, added] = ids.emplace(key, static_cast<Index>(out.vertices.size()));
    if (added) out.vertices.push_back(in.vertices[i]);
    remap[i] = it->second;
  }
  for (const Triangle& t : in.triangles) out.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  return out;
}

TEST(FeaturesOnSharedMeshes, CubeOff) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "cube.off");
  const SurfaceFeatures f(weld_exact(import_mesh(path)));
  EXPECT_EQ(f.count(EdgeKind::sharp_convex), 12u);
  EXPECT_EQ(f.edges().size(), 12u);
  EXPECT_EQ(f.regions().size(), 6u);
  for (const Region& r : f.regions()) EXPECT_NEAR(r.area, 4.0, 1e-12);  // side 2
  const Box3 box = bounding_box(weld_exact(import_mesh(path)));
  const Eigen::Vector3d top_centre(box.center().x(), box.center().y(), box.max.z());
  EXPECT_NEAR(f.distance_to_feature_edge(top_centre), 1.0, 1e-12);
}

TEST(FeaturesOnSharedMeshes, CylinderObj) {
  // 20 sides of 10 quads each along y, two 20-gon caps (triangulated by the
  // importer): the rims are 2 x 20 sharp edges (90 deg), the 18 deg side
  // edges are not; regions = 2 caps + 20 side strips.
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "cylinder.obj");
  const TriangleMesh mesh = weld_exact(import_mesh(path));
  const SurfaceFeatures f(mesh);
  EXPECT_EQ(f.count(EdgeKind::boundary), 0u);
  EXPECT_EQ(f.count(EdgeKind::non_manifold), 0u);
  EXPECT_EQ(f.count(EdgeKind::sharp_convex), 40u);
  EXPECT_EQ(f.count(EdgeKind::sharp_concave), 0u);
  EXPECT_EQ(f.regions().size(), 22u);
  expect_nearest_matches_brute_force(mesh, {}, 300, 4, 1e-14);
}

}  // namespace
}  // namespace inertigrasp::geometry
