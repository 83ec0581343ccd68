// The 6-D wrench hulls (qhull and exact CGAL) against closed forms: the
// cross-polytope conv{+-r e_i} (volume 2^6 r^6 / 6!, every facet at distance
// r / sqrt 6), the cube [-1, 1]^6 (volume 64, facets at distance 1), shifted
// copies with the origin outside or exactly on the boundary; the degenerate
// cases; and the two implementations against each other on grasps.
#include "canonical_grasps.hpp"

#include "captured_stderr.hpp"

#include <inertigrasp/wrench/primitive_wrenches.hpp>
#include <inertigrasp/wrench/wrench_hull.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>

namespace inertigrasp::wrench {
namespace {

using HullFunction = std::function<WrenchHull(const WrenchMatrix&)>;

WrenchMatrix cross_polytope(double r, const Wrench& shift = Wrench::Zero()) {
  WrenchMatrix w(6, 12);
  for (int i = 0; i < 6; ++i) {
    w.col(2 * i) = r * Wrench::Unit(i) + shift;
    w.col(2 * i + 1) = -r * Wrench::Unit(i) + shift;
  }
  return w;
}

WrenchMatrix cube_vertices() {
  WrenchMatrix w(6, 64);
  for (int v = 0; v < 64; ++v)
    for (int i = 0; i < 6; ++i) w(i, v) = (v >> i) & 1 ? 1.0 : -1.0;
  return w;
}

WrenchMatrix equator_wrenches(double mu = 0.5, int edges = 8) {
  WrenchConventions conventions;
  conventions.cone.edges = edges;
  return primitive_wrenches(test::equator_grasp(1.0, mu), conventions).wrenches;
}

class WrenchHullTest : public ::testing::TestWithParam<const char*> {
 protected:
  WrenchHull hull(const WrenchMatrix& w) const {
    return std::string(GetParam()) == "qhull" ? wrench_hull_qhull(w) : wrench_hull_exact(w);
  }
};

TEST_P(WrenchHullTest, CrossPolytopeVolumeAndOffsets) {
  const double r = 1.5;
  const WrenchHull h = hull(cross_polytope(r));
  ASSERT_EQ(h.status, HullStatus::Ok) << h.reason;
  EXPECT_EQ(h.rank, 6);
  EXPECT_EQ(h.facets.size(), 64u);  // one simplex facet per sign pattern
  EXPECT_NEAR(h.volume, std::pow(2.0 * r, 6) / 720.0, 1e-12);
  EXPECT_TRUE(h.origin_strictly_inside);
  EXPECT_NEAR(h.min_offset, r / std::sqrt(6.0), 1e-14);
  for (const HullFacet& f : h.facets) {
    EXPECT_NEAR(f.offset, r / std::sqrt(6.0), 1e-14);
    EXPECT_NEAR(f.normal.norm(), 1.0, 1e-14);
    // The facet normal is a sign pattern / sqrt 6.
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(std::abs(f.normal(i)), 1.0 / std::sqrt(6.0), 1e-14);
  }
}

TEST_P(WrenchHullTest, CubeVolumeAndOffsets) {
  const WrenchHull h = hull(cube_vertices());
  ASSERT_EQ(h.status, HullStatus::Ok) << h.reason;
  EXPECT_NEAR(h.volume, 64.0, 1e-10);
  EXPECT_TRUE(h.origin_strictly_inside);
  EXPECT_NEAR(h.min_offset, 1.0, 1e-14);
  // Triangulated square facets: every simplex facet lies on one of the 12
  // planes x_i = +-1.
  for (const HullFacet& f : h.facets) {
    EXPECT_NEAR(f.offset, 1.0, 1e-14);
    Eigen::Index axis;
    f.normal.cwiseAbs().maxCoeff(&axis);
    EXPECT_NEAR(std::abs(f.normal(axis)), 1.0, 1e-14);
  }
}

TEST_P(WrenchHullTest, ShiftedCrossPolytopeHasOriginOutside) {
  // conv{+-e_i} + 2 e_1: the facet s . x = 1 becomes s . x = 1 + 2 s_1,
  // so the smallest offset is (1 - 2) / sqrt 6.
  const WrenchHull h = hull(cross_polytope(1.0, 2.0 * Wrench::Unit(0)));
  ASSERT_EQ(h.status, HullStatus::Ok) << h.reason;
  EXPECT_FALSE(h.origin_strictly_inside);
  EXPECT_NEAR(h.min_offset, -1.0 / std::sqrt(6.0), 1e-14);
  EXPECT_NEAR(h.volume, 64.0 / 720.0, 1e-12);
}

TEST_P(WrenchHullTest, OriginExactlyOnTheBoundaryIsNotStrictlyInside) {
  // Radius 3/4 shifted by (1/8)(1, ..., 1): the facet with s = -(1, ..., 1)
  // passes through the origin, (3/4 - 6/8) / sqrt 6 = 0. All values are
  // binary fractions, so the input is exactly that polytope.
  const WrenchHull h = hull(cross_polytope(0.75, Wrench::Constant(0.125)));
  ASSERT_EQ(h.status, HullStatus::Ok) << h.reason;
  EXPECT_NEAR(h.min_offset, 0.0, 1e-15);
  if (std::string(GetParam()) == "exact") {
    EXPECT_FALSE(h.origin_strictly_inside);
  }
}

TEST_P(WrenchHullTest, EquatorGraspIsClosedWithKnownQ1) {
  const WrenchHull h = hull(equator_wrenches());
  ASSERT_EQ(h.status, HullStatus::Ok) << h.reason;
  EXPECT_TRUE(h.origin_strictly_inside);
  EXPECT_NEAR(h.min_offset, 0.275925, 5e-7);  // docs/algorithms.md section 4
}

TEST_P(WrenchHullTest, RankDeficientSetsAreReportedNotBuilt) {
  WrenchConventions conventions;
  const WrenchMatrix antipodal = primitive_wrenches(test::antipodal_pair(), conventions).wrenches;
  WrenchHull h = hull(antipodal);
  EXPECT_EQ(h.status, HullStatus::RankDeficient);
  EXPECT_EQ(h.rank, 5);
  EXPECT_FALSE(h.origin_strictly_inside);
  EXPECT_EQ(h.min_offset, 0.0);
  EXPECT_NE(h.reason.find("rank 5"), std::string::npos) << h.reason;

  // mu = 0: three radial forces in the xy plane with no moment, rank 2.
  h = hull(primitive_wrenches(test::equator_grasp(1.0, 0.0), conventions).wrenches);
  EXPECT_EQ(h.status, HullStatus::RankDeficient);
  EXPECT_EQ(h.rank, 2);

  // Linear rank 6, but every point on the affine hyperplane x_0 = 1.
  WrenchMatrix flat = cross_polytope(1.0);
  flat.row(0).setOnes();
  h = hull(flat);
  EXPECT_EQ(h.status, HullStatus::RankDeficient);
  EXPECT_EQ(h.rank, 6);
  EXPECT_NE(h.reason.find("affine"), std::string::npos) << h.reason;

  // Duplicated columns only: a single point.
  h = hull(WrenchMatrix::Ones(6, 10));
  EXPECT_EQ(h.status, HullStatus::RankDeficient);
}

TEST_P(WrenchHullTest, DuplicatePointsDoNotChangeTheHull) {
  WrenchMatrix w(6, 24);
  w << cross_polytope(1.0), cross_polytope(1.0);
  const WrenchHull h = hull(w);
  ASSERT_EQ(h.status, HullStatus::Ok) << h.reason;
  EXPECT_NEAR(h.volume, 64.0 / 720.0, 1e-12);
  EXPECT_NEAR(h.min_offset, 1.0 / std::sqrt(6.0), 1e-14);
}

TEST_P(WrenchHullTest, NonFiniteAndEmptyInputFail) {
  WrenchMatrix w = cross_polytope(1.0);
  w(3, 7) = std::numeric_limits<double>::quiet_NaN();
  WrenchHull h = hull(w);
  EXPECT_EQ(h.status, HullStatus::Failed);
  EXPECT_NE(h.reason.find("wrench 7"), std::string::npos) << h.reason;
  w(3, 7) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(hull(w).status, HullStatus::Failed);
  EXPECT_EQ(hull(WrenchMatrix(6, 0)).status, HullStatus::Failed);
}

// The capture itself sees C-level writes, so the "prints nothing" tests can fail.
TEST(CapturedStderr, SeesWhatCLibrariesPrint) {
  EXPECT_EQ(test::captured_stderr([] { std::fputs("qhull-like message\n", stderr); }), "qhull-like message\n");
}

TEST_P(WrenchHullTest, DegenerateInputPrintsNothing) {
  WrenchConventions conventions;
  const std::string text = test::captured_stderr([&] {
    (void)hull(primitive_wrenches(test::antipodal_pair(), conventions).wrenches);
    WrenchMatrix nan = cross_polytope(1.0);
    nan(0, 0) = std::nan("");
    (void)hull(nan);
    // Nearly flat (passes the 1e-9 rank test): qhull may warn or fail here.
    WrenchMatrix thin = cross_polytope(1.0);
    thin.row(5) *= 1e-8;
    (void)hull(thin);
    (void)hull(WrenchMatrix::Zero(6, 8));
  });
  EXPECT_TRUE(text.empty()) << text;
}

INSTANTIATE_TEST_SUITE_P(Implementations, WrenchHullTest, ::testing::Values("qhull", "exact"));

TEST(WrenchHullAgreement, QhullMatchesExactOnGrasps) {
  for (int edges : {4, 8, 16}) {
    for (double mu : {0.3, 0.5, 1.0}) {
      const WrenchMatrix w = equator_wrenches(mu, edges);
      const WrenchHull q = wrench_hull_qhull(w);
      const WrenchHull e = wrench_hull_exact(w);
      ASSERT_EQ(q.status, HullStatus::Ok) << q.reason;
      ASSERT_EQ(e.status, HullStatus::Ok) << e.reason;
      EXPECT_EQ(q.origin_strictly_inside, e.origin_strictly_inside);
      EXPECT_NEAR(q.min_offset, e.min_offset, 1e-12) << "m=" << edges << " mu=" << mu;
      EXPECT_NEAR(q.volume, e.volume, 1e-9 * e.volume);
    }
  }
}

TEST(WrenchHullAgreement, QhullIsThreadSafe) {
  const WrenchMatrix a = equator_wrenches(0.5, 8);
  const WrenchMatrix b = cross_polytope(2.0);
  const double qa = wrench_hull_qhull(a).min_offset;
  const double qb = wrench_hull_qhull(b).min_offset;
  bool ok_a = true, ok_b = true;
  std::thread ta([&] {
    for (int i = 0; i < 50; ++i) ok_a = ok_a && wrench_hull_qhull(a).min_offset == qa;
  });
  std::thread tb([&] {
    for (int i = 0; i < 200; ++i) ok_b = ok_b && wrench_hull_qhull(b).min_offset == qb;
  });
  ta.join();
  tb.join();
  EXPECT_TRUE(ok_a);
  EXPECT_TRUE(ok_b);
}

}  // namespace
}  // namespace inertigrasp::wrench
