// Q_inf (docs/algorithms.md section 4): the equator closed form, a parallelotope
// closed form (frictionless antipodal pairs: the Minkowski sum of segments
// [-a_k, a_k] is A [-1, 1]^6, facet distances 1 / |row_k(A^-1)|), the support-
// point method and epsilon_l1_fast on the enumerated sum against qhull's hull
// of the enumerated sum, and the bracket Q1 <= Q_inf <= n Q1.
#include "quality_test_objects.hpp"

#include <inertigrasp/quality/epsilon.hpp>
#include <inertigrasp/quality/epsilon_linf.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <random>

namespace inertigrasp::quality {
namespace {

constexpr LinfMethod kAllMethods[] = {LinfMethod::Auto, LinfMethod::EnumerateFast, LinfMethod::SupportPoints,
                                      LinfMethod::EnumerateQhull};

wrench::WrenchSet wrenches(const std::vector<wrench::Contact>& contacts, int edges = 8, double rho = 1.0) {
  wrench::WrenchConventions conventions;
  conventions.cone.edges = edges;
  conventions.rho = wrench::given_torque_scale(rho);
  return wrench::primitive_wrenches(contacts, conventions);
}

TEST(EpsilonLinf, EquatorGraspClosedForm) {
  for (LinfMethod method : kAllMethods) {
    LinfOptions options;
    options.method = method;
    const EpsilonLinfResult r = epsilon_linf(wrenches(test::equator_grasp()), options);
    EXPECT_EQ(r.method, method == LinfMethod::Auto ? LinfMethod::EnumerateFast : method);
    ASSERT_EQ(r.status, LinfStatus::Ok) << r.reason;
    EXPECT_TRUE(r.origin_interior);
    EXPECT_NEAR(r.value, 0.670820, 1e-6);
    EXPECT_NEAR(r.direction.norm(), 1.0, 1e-12);
  }
}

TEST(EpsilonLinf, EquatorGraspIsScaleInvariantWithRhoTiedToSize) {
  const double reference = epsilon_linf(wrenches(test::equator_grasp())).value;
  for (double r : {0.01, 3.0, 250.0})
    EXPECT_NEAR(epsilon_linf(wrenches(test::equator_grasp(r), 8, r)).value, reference, 1e-9 * reference) << r;
}

/// 6 antipodal frictionless pairs with wrenches +-a_k, a_k = (n_k, p_k x n_k / rho).
std::vector<wrench::Contact> antipodal_frictionless_pairs(const Eigen::Matrix<double, 3, 6>& p,
                                                          const Eigen::Matrix<double, 3, 6>& n) {
  std::vector<wrench::Contact> contacts;
  for (int k = 0; k < 6; ++k) {
    const Eigen::Vector3d nk = n.col(k).normalized();
    // Moving a contact along its normal line keeps its moment; flipping the
    // normal negates the whole wrench.
    contacts.push_back({p.col(k), nk, 0.0, wrench::ContactModel::Frictionless, 0.0});
    contacts.push_back({p.col(k) + 2.0 * nk, -nk, 0.0, wrench::ContactModel::Frictionless, 0.0});
  }
  return contacts;
}

TEST(EpsilonLinf, ParallelotopeOfAntipodalFrictionlessPairs) {
  std::mt19937 rng(11);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::Matrix<double, 3, 6> p, n;
    for (int k = 0; k < 6; ++k) {
      p.col(k) = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
      n.col(k) = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
    }
    const auto contacts = antipodal_frictionless_pairs(p, n);
    Eigen::Matrix<double, 6, 6> A;
    for (int k = 0; k < 6; ++k) {
      const Eigen::Vector3d nk = n.col(k).normalized();
      A.col(k) << nk, p.col(k).cross(nk);
    }
    const Eigen::Matrix<double, 6, 6> inverse = A.inverse();
    double expected = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 6; ++k) expected = std::min(expected, 1.0 / inverse.row(k).norm());

    for (LinfMethod method : kAllMethods) {
      LinfOptions options;
      options.method = method;
      const EpsilonLinfResult r = epsilon_linf(wrenches(contacts), options);
      ASSERT_EQ(r.status, LinfStatus::Ok) << r.reason;
      EXPECT_NEAR(r.value, expected, 1e-10 * expected) << "trial " << trial;
    }
  }
}

TEST(EpsilonLinf, AllMethodsAgreeWithQhullOfTheEnumeratedSum) {
  std::mt19937 rng(2026);
  int interior = 0;
  const int trials = 24;
  for (int trial = 0; trial < trials; ++trial) {
    const int n = 3 + trial % 2;
    const int edges = n == 3 ? 4 + 2 * (trial % 2) : 4;  // at most 7^3 = 343 or 5^4 = 625 points
    const auto set = wrenches(test::random_sphere_grasp(rng, n, 0.6), edges);
    LinfOptions referee;
    referee.method = LinfMethod::EnumerateQhull;
    const EpsilonLinfResult full = epsilon_linf(set, referee);
    ASSERT_EQ(full.status, LinfStatus::Ok) << full.reason;
    interior += full.origin_interior ? 1 : 0;
    for (LinfMethod method : {LinfMethod::EnumerateFast, LinfMethod::SupportPoints}) {
      LinfOptions options;
      options.method = method;
      const EpsilonLinfResult r = epsilon_linf(set, options);
      ASSERT_EQ(r.status, LinfStatus::Ok) << r.reason;
      EXPECT_NEAR(r.value, full.value, 1e-9 * std::max(1.0, full.value)) << "trial " << trial;
      // Near the boundary (Q_inf ~ 1e-16) the interior decision is round-off.
      if (r.origin_interior != full.origin_interior) {
        EXPECT_LT(std::max(r.value, full.value), 1e-12) << "trial " << trial << " " << to_string(method);
      }
    }
  }
  EXPECT_GT(interior, 5);  // both answers occur
  EXPECT_LT(interior, trials);
}

TEST(EpsilonLinf, BracketedByQ1AndContactsTimesQ1) {
  // W1 is inside the Minkowski sum (each summand holds 0), which is inside n W1.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 3 + trial % 3;  // up to 9^5 points: the fast enumeration
    const auto set = wrenches(test::random_sphere_grasp(rng, n, 0.3));
    const EpsilonLinfResult linf = epsilon_linf(set);
    const EpsilonResult q1 = epsilon_l1_qhull(set.wrenches);
    ASSERT_EQ(linf.status, LinfStatus::Ok) << linf.reason;
    ASSERT_EQ(q1.status, EpsilonStatus::Ok) << q1.reason;
    // A grasp on the boundary (values ~1e-16) may be called either way.
    if (std::max(linf.value, q1.value) > 1e-12) {
      EXPECT_EQ(linf.origin_interior, q1.origin_interior);
    }
    EXPECT_GE(linf.value, q1.value * (1 - 1e-9) - 1e-12);
    EXPECT_LE(linf.value, n * q1.value * (1 + 1e-9) + 1e-12);
  }
}

TEST(EpsilonLinf, NotForceClosureIsZero) {
  auto contacts = test::equator_grasp();
  for (auto& c : contacts) c.normal = Eigen::Vector3d(0, 0, 1);  // all push up: no closure, rank 6
  const auto set = wrenches(contacts);
  ASSERT_EQ(wrench::wrench_rank(set.wrenches), 6);
  const EpsilonLinfResult r = epsilon_linf(set);
  EXPECT_EQ(r.status, LinfStatus::Ok) << r.reason;
  EXPECT_FALSE(r.origin_interior);
  EXPECT_EQ(r.value, 0.0);
}

TEST(EpsilonLinf, DegenerateSetsGiveStatus) {
  EXPECT_EQ(epsilon_linf(wrenches(test::antipodal_pair())).status, LinfStatus::RankDeficient);
  EXPECT_EQ(epsilon_linf(wrenches(test::equator_grasp(1.0, 0.0))).status, LinfStatus::RankDeficient);
  wrench::WrenchSet empty;
  EXPECT_EQ(epsilon_linf(empty).status, LinfStatus::Failed);
  auto bad = wrenches(test::equator_grasp());
  bad.wrenches(3, 5) = std::nan("");
  const EpsilonLinfResult r = epsilon_linf(bad);
  EXPECT_EQ(r.status, LinfStatus::Failed);
  EXPECT_FALSE(r.reason.empty());
}

TEST(EpsilonLinf, EnumerationRefusesHugeSumsAndAutoSwitchesToSupportPoints) {
  std::mt19937 rng(3);
  const auto set = wrenches(test::random_sphere_grasp(rng, 6), 16);  // 17^6 = 2.4e7 points
  for (LinfMethod method : {LinfMethod::EnumerateQhull, LinfMethod::EnumerateFast}) {
    LinfOptions enumerate;
    enumerate.method = method;
    const EpsilonLinfResult r = epsilon_linf(set, enumerate);
    EXPECT_EQ(r.status, LinfStatus::TooLarge);
    EXPECT_NE(r.reason.find("24137569"), std::string::npos) << r.reason;
  }
  const EpsilonLinfResult fast = epsilon_linf(set);
  EXPECT_EQ(fast.method, LinfMethod::SupportPoints);
  EXPECT_EQ(fast.status, LinfStatus::Ok) << fast.reason;
  EXPECT_LT(fast.points, 5000u);
  // Support points bracket the value: d_min <= Q_inf <= U, and they met.
  EXPECT_NEAR(fast.upper_bound, fast.value, 1e-9 * fast.value);
}

}  // namespace
}  // namespace inertigrasp::quality
