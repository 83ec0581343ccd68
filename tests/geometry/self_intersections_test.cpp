// The self-intersection count of repair (geometry/src/repair_self_intersections.cpp):
// its 2-D projection prefilter against the exact 3-D predicates alone, and
// its Morton-tree broad phase against CGAL's box_self_intersection_d, on
// the cases the prefilter exists for (exactly and nearly coplanar faces
// sharing edges and corners, folds and overlaps among them) and on every
// shared mesh; and flat midpoint subdivision, which produces such surfaces.
#include <gtest/gtest.h>

#include <cmath>
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/mass_properties.hpp>
#include <inertigrasp/geometry/simplify.hpp>
#include <random>
#include <string>

#include "../../geometry/src/repair_internal.hpp"
#include "analytic_meshes.hpp"
#include "shared_meshes.hpp"

namespace inertigrasp::geometry {
namespace {

using repair_detail::BroadPhase;
using repair_detail::count_self_intersections;
using repair_detail::NarrowPhase;
using repair_detail::SelfIntersections;

void expect_equal(const SelfIntersections& a, const SelfIntersections& b, const std::string& what) {
  EXPECT_EQ(a.intersecting_pairs, b.intersecting_pairs) << what;
  EXPECT_EQ(a.touching_pairs, b.touching_pairs) << what;
  EXPECT_EQ(a.between_components, b.between_components) << what;
  EXPECT_EQ(a.intersecting_area, b.intersecting_area) << what;
}

/// The default (Morton tree, projection first) against the exact 3-D
/// predicates alone and against CGAL's broad phase.
void expect_same_count(const TriangleMesh& mesh, const std::string& what) {
  const SelfIntersections fast = count_self_intersections(mesh);
  expect_equal(fast, count_self_intersections(mesh, NarrowPhase::ExactOnly), what + " (exact narrow phase)");
  expect_equal(fast, count_self_intersections(mesh, NarrowPhase::ProjectionFirst, BroadPhase::CgalBoxes),
               what + " (CGAL broad phase)");
}

/// A soup of `faces` random triangles over a pool of `pool` random points of
/// the integer grid [0, 6]^2 lifted to the plane z = slope_x x + slope_y y
/// (exactly representable), so that faces share edges and corners, fold
/// onto each other and overlap; each point moved off the plane by up to
/// `jitter` when it is not 0.
TriangleMesh random_planar_soup(std::mt19937_64& random, int pool, int faces, double slope_x, double slope_y,
                                double jitter) {
  std::uniform_int_distribution<int> coordinate(0, 6);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  TriangleMesh soup;
  for (int i = 0; i < pool; ++i) {
    const double x = coordinate(random), y = coordinate(random);
    soup.vertices.emplace_back(x, y, slope_x * x + slope_y * y + (jitter > 0 ? offset(random) : 0.0));
  }
  std::uniform_int_distribution<Index> corner(0, static_cast<Index>(pool - 1));
  while (static_cast<int>(soup.triangles.size()) < faces) {
    const Triangle t{corner(random), corner(random), corner(random)};
    if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) soup.triangles.push_back(t);
  }
  return soup;
}

TEST(SelfIntersections, ProjectionPrefilterAgreesWithExactPredicatesOnCoplanarSoups) {
  std::mt19937_64 random(18);
  int counted = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const bool tilted = trial % 2 == 1;
    const TriangleMesh soup =
        random_planar_soup(random, 6 + trial % 9, 4 + trial % 13, tilted ? 1.0 : 0.0, tilted ? 2.0 : 0.0, 0.0);
    expect_same_count(soup, "coplanar soup " + std::to_string(trial));
    counted += static_cast<int>(count_self_intersections(soup, NarrowPhase::ExactOnly).intersecting_pairs);
  }
  EXPECT_GT(counted, 300);  // the soups do overlap: the comparison is not between zeros
}

TEST(SelfIntersections, ProjectionPrefilterAgreesWithExactPredicatesOnNearlyCoplanarSoups) {
  std::mt19937_64 random(19);
  for (int trial = 0; trial < 300; ++trial) {
    const double jitter = std::ldexp(1.0, -10 - trial % 40);  // 1e-3 down to 1e-15
    const TriangleMesh soup = random_planar_soup(random, 6 + trial % 9, 4 + trial % 13, 0.5, -1.5, jitter);
    expect_same_count(soup, "soup " + std::to_string(trial) + " jitter " + std::to_string(jitter));
  }
}

TEST(SelfIntersections, ProjectionPrefilterAgreesWithExactPredicatesOnEverySharedMesh) {
  if (!test::have_shared_meshes()) GTEST_SKIP() << "../shared/meshes absent";
  int compared = 0;
  for (const auto& path : test::all_shared_meshes()) {
    TriangleMesh mesh;
    try {
      mesh = repair_detail::clean_soup(import_mesh(path)).mesh;
    } catch (const InputError&) {
      continue;  // the hostile corpus of import_test; nothing to count here
    }
    if (mesh.num_triangles() > 200000) continue;  // the exact-only reference takes minutes
    expect_same_count(mesh, path.filename().string());
    ++compared;
  }
  EXPECT_GE(compared, 20);
}

TEST(SelfIntersections, SubdividedSurfacesHaveNoneAndTheSameAsTheirCoarseMesh) {
  const TriangleMesh coarse = test::prism_mesh(7, 0.05, 0.1, 2);
  ASSERT_EQ(count_self_intersections(coarse).intersecting_pairs, 0u);
  const TriangleMesh fine = subdivide_midpoint(coarse, 3);
  expect_same_count(fine, "prism x64");
  EXPECT_EQ(count_self_intersections(fine).intersecting_pairs, 0u);
  // A second copy shifted through the first: overlapping shells, found at
  // both resolutions.
  TriangleMesh overlapping = fine;
  for (const Eigen::Vector3d& v : fine.vertices) overlapping.vertices.push_back(v + Eigen::Vector3d(0.03, 0, 0));
  const Index n = static_cast<Index>(fine.vertices.size());
  for (const Triangle& t : fine.triangles) overlapping.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});
  expect_same_count(overlapping, "overlapping prisms x64");
  const SelfIntersections found = count_self_intersections(overlapping);
  EXPECT_GT(found.intersecting_pairs, 0u);
  EXPECT_EQ(found.between_components, found.intersecting_pairs);
}

TEST(SubdivideMidpoint, FacetsQuadrupleAndTheSurfaceStaysWhereItWas) {
  const TriangleMesh box = test::box_mesh(Eigen::Vector3d(-1, -2, -3), Eigen::Vector3d(1, 2, 3));
  const MassProperties coarse = mass_properties(box);
  const double coarse_area = surface_area(box);
  for (int k = 0; k <= 3; ++k) {
    const TriangleMesh fine = subdivide_midpoint(box, k);
    EXPECT_EQ(fine.num_triangles(), box.num_triangles() << (2 * k));
    // Euler: a closed genus-0 surface keeps V - E + F = 2, so V = F / 2 + 2.
    EXPECT_EQ(fine.vertices.size(), fine.num_triangles() / 2 + 2);
    const MassProperties props = mass_properties(fine);
    EXPECT_NEAR(props.volume, coarse.volume, 1e-12 * coarse.volume);
    EXPECT_NEAR((props.inertia - coarse.inertia).norm(), 0.0, 1e-12 * coarse.inertia.norm());
    EXPECT_NEAR(surface_area(fine), coarse_area, 1e-12 * coarse_area);
    for (const Eigen::Vector3d& v : fine.vertices)  // every new vertex on a face of the box
      EXPECT_TRUE(std::abs(v.x()) == 1 || std::abs(v.y()) == 2 || std::abs(v.z()) == 3) << v.transpose();
  }
}

TEST(SubdivideMidpoint, BadInputGivesInputError) {
  const TriangleMesh box = test::box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  EXPECT_THROW((void)subdivide_midpoint(box, -1), InputError);
  EXPECT_THROW((void)subdivide_midpoint(box, 9), InputError);
  TriangleMesh big;
  big.vertices.assign(3, Eigen::Vector3d::Zero());
  big.triangles.assign(600000, Triangle{0, 1, 2});
  EXPECT_THROW((void)subdivide_midpoint(big, 8), InputError);  // 1.5e11 triangles
  TriangleMesh broken = box;
  broken.triangles.push_back({0, 1, 99});
  EXPECT_THROW((void)subdivide_midpoint(broken, 1), InputError);
  EXPECT_EQ(subdivide_midpoint(box, 0).triangles, box.triangles);
}

}  // namespace
}  // namespace inertigrasp::geometry
