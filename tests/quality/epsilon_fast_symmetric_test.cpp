// epsilon-l1/fast on symmetric grasps, where the 6-D hull is most degenerate
// (many coplanar simplices, tied facet offsets, tied support points): the
// answer must match qhull and the exact CGAL referee without the qhull
// fallback, and must not depend on the orientation of the grasp. The
// equator grasp also pins why it is the slow case: no proper subset of its
// 24 wrenches certifies Q1, so the incremental hull must take every one.
#include "../wrench/canonical_grasps.hpp"

#include <inertigrasp/quality/epsilon.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <string>
#include <vector>

namespace inertigrasp::quality {
namespace {

using wrench::Contact;
using wrench::WrenchMatrix;

WrenchMatrix wrenches(const std::vector<Contact>& contacts, int edges) {
  wrench::WrenchConventions conventions;
  conventions.cone.edges = edges;
  return wrench::primitive_wrenches(contacts, conventions).wrenches;
}

// Contacts at the given points of the unit sphere, inward normals.
std::vector<Contact> inward(const std::vector<Eigen::Vector3d>& points, double mu) {
  std::vector<Contact> contacts;
  for (const Eigen::Vector3d& v : points) {
    const Eigen::Vector3d p = v.normalized();
    contacts.push_back({p, -p, mu, wrench::ContactModel::HardFinger, 0.0});
  }
  return contacts;
}
std::vector<Contact> tetrahedral(double mu) {
  return inward({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, mu);
}
std::vector<Contact> octahedral(double mu) {
  return inward({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}, mu);
}

struct Case {
  std::string name;
  WrenchMatrix w;
};

std::vector<Case> symmetric_cases() {
  std::vector<Case> cases;
  for (int m : {3, 4, 5, 6, 8, 12, 16})
    cases.push_back({"equator m=" + std::to_string(m), wrenches(test::equator_grasp(1.0, 0.5), m)});
  for (int m : {4, 8}) {
    cases.push_back({"tetrahedral m=" + std::to_string(m), wrenches(tetrahedral(0.4), m)});
    cases.push_back({"octahedral m=" + std::to_string(m), wrenches(octahedral(0.3), m)});
  }
  return cases;
}

TEST(EpsilonFastSymmetric, MatchesQhullWithoutFallingBack) {
  for (const Case& c : symmetric_cases()) {
    SCOPED_TRACE(c.name);
    const EpsilonResult q = epsilon_l1_qhull(c.w);
    const EpsilonResult f = epsilon_l1_fast(c.w);
    ASSERT_EQ(q.status, EpsilonStatus::Ok) << q.reason;
    ASSERT_EQ(f.status, EpsilonStatus::Ok) << f.reason;
    EXPECT_FALSE(f.fell_back);
    EXPECT_TRUE(q.origin_interior);
    EXPECT_EQ(f.origin_interior, q.origin_interior);
    EXPECT_NEAR(f.value, q.value, 1e-12);
    // The reported direction attains the support-function minimum.
    EXPECT_NEAR((f.direction.transpose() * c.w).maxCoeff(), f.value, 1e-12);
  }
}

TEST(EpsilonFastSymmetric, MatchesTheExactReferee) {
  for (const Case& c : symmetric_cases()) {
    if (c.w.cols() > 24) continue;  // the Epeck_d hull takes seconds beyond that
    SCOPED_TRACE(c.name);
    const EpsilonResult e = epsilon_l1_exact(c.w);
    const EpsilonResult f = epsilon_l1_fast(c.w);
    ASSERT_EQ(e.status, EpsilonStatus::Ok) << e.reason;
    EXPECT_EQ(f.origin_interior, e.origin_interior);
    EXPECT_NEAR(f.value, e.value, 1e-12);
  }
}

// Rotating the grasp about the origin maps every wrench by diag(R, R), an
// orthogonal map, so Q1 is unchanged. The wrenches are rotated directly
// (rotating the contacts would also re-pick the cone edges' tangent frame,
// t1 = z, and change the polytope); the rotated copy has no coordinate ties,
// so this compares the degenerate path with a generic one.
TEST(EpsilonFastSymmetric, RotatedEquatorWrenchesGiveTheClosedForm) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) *
                             Eigen::AngleAxisd(-1.3, Eigen::Vector3d(-2, 1, 0.5).normalized()))
                                .toRotationMatrix();
  const WrenchMatrix w = wrenches(test::equator_grasp(1.0, 0.5), 8);
  WrenchMatrix turned_w(6, w.cols());
  turned_w.topRows<3>() = r * w.topRows<3>();
  turned_w.bottomRows<3>() = r * w.bottomRows<3>();
  const EpsilonResult plain = epsilon_l1_fast(w);
  const EpsilonResult turned = epsilon_l1_fast(turned_w);
  ASSERT_EQ(plain.status, EpsilonStatus::Ok) << plain.reason;
  ASSERT_EQ(turned.status, EpsilonStatus::Ok) << turned.reason;
  EXPECT_FALSE(turned.fell_back);
  EXPECT_NEAR(plain.value, 0.275925, 5e-7);  // docs/algorithms.md section 4
  EXPECT_NEAR(turned.value, plain.value, 1e-12);
  EXPECT_NEAR(turned.value, epsilon_l1_qhull(turned_w).value, 1e-12);
}

// Why the equator grasp is the slow case: conv(V) certifies Q1 only when it
// contains the ball of radius Q1, and for this grasp dropping any single
// wrench lowers Q1 (qhull on the 23 others), so the algorithm ends only
// after all 24 wrenches are in V: 7 for the initial simplex + 17 added, one
// per iteration, plus the converged iteration.
TEST(EpsilonFastSymmetric, EquatorGraspNeedsEveryWrench) {
  const WrenchMatrix w = wrenches(test::equator_grasp(1.0, 0.5), 8);
  ASSERT_EQ(w.cols(), 24);
  const double q1 = epsilon_l1_qhull(w).value;
  for (Eigen::Index drop = 0; drop < w.cols(); ++drop) {
    WrenchMatrix rest(6, w.cols() - 1);
    for (Eigen::Index k = 0, j = 0; k < w.cols(); ++k)
      if (k != drop) rest.col(j++) = w.col(k);
    const EpsilonResult r = epsilon_l1_qhull(rest);
    EXPECT_LT(r.value, q1 - 1e-6) << "without wrench " << drop;
  }
  const EpsilonResult f = epsilon_l1_fast(w);
  EXPECT_EQ(f.iterations, 24 - 7 + 1);
  // The hull work of this insertion order (the full hull has 416 simplices);
  // pinned so that a change meant only to lay out the work differently shows
  // when it changes the path. A deliberate algorithm change updates it.
  EXPECT_EQ(f.facets, 685);
}

}  // namespace
}  // namespace inertigrasp::quality
