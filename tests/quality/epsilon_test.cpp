// Ferrari-Canny Q1 three ways (qhull, exact CGAL, fast incremental) against
// the closed forms of docs/algorithms.md section 4 and against each other on
// random grasps; degenerate sets give a status and print nothing.
#include "../wrench/canonical_grasps.hpp"

#include "captured_stderr.hpp"

#include <inertigrasp/quality/epsilon.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <ostream>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>

namespace inertigrasp::quality {
namespace {

using wrench::Contact;
using wrench::Wrench;
using wrench::WrenchMatrix;

using EpsilonFunction = EpsilonResult (*)(const WrenchMatrix&);
EpsilonResult fast_default(const WrenchMatrix& w) { return epsilon_l1_fast(w); }

struct Implementation {
  const char* name;
  EpsilonFunction run;
};
// Names the parameter in test listings (ctest shows "qhull", not bytes).
void PrintTo(const Implementation& implementation, std::ostream* out) { *out << implementation.name; }

const Implementation kImplementations[] = {
    {"qhull", &epsilon_l1_qhull}, {"exact", &epsilon_l1_exact}, {"fast", &fast_default}};

WrenchMatrix wrenches(const std::vector<Contact>& contacts, int edges = 8, double rho = 1.0,
                      wrench::ConeApproximation cone = wrench::ConeApproximation::Inscribed) {
  wrench::WrenchConventions conventions;
  conventions.cone.edges = edges;
  conventions.cone.approximation = cone;
  conventions.rho = wrench::given_torque_scale(rho);
  return wrench::primitive_wrenches(contacts, conventions).wrenches;
}

double support(const WrenchMatrix& w, const Wrench& u) { return (u.transpose() * w).maxCoeff(); }

// Random grasps: contacts on the unit sphere, normals inward with noise
// (so that some grasps are not force closure), mu in [0.1, 1].
// One draw per statement: the arguments of Vector3d(gauss(rng), ...) are
// evaluated in an unspecified order (gcc right to left, clang left to
// right), so the same seed gave clang other grasps, and the agreement test
// below then drew only 5 interior ones. z, y, x is gcc's order: the sample
// the tests' counts were written against.
Eigen::Vector3d gaussian_vector(std::mt19937& rng, std::normal_distribution<double>& gauss) {
  const double z = gauss(rng);
  const double y = gauss(rng);
  const double x = gauss(rng);
  return {x, y, z};
}

std::vector<Contact> random_grasp(std::mt19937& rng, int count) {
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> mu(0.1, 1.0);
  std::vector<Contact> contacts;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d p = gaussian_vector(rng, gauss).normalized();
    const Eigen::Vector3d noise = gaussian_vector(rng, gauss);
    const Eigen::Vector3d n = (-p + 0.6 * noise).normalized();
    contacts.push_back({p, n, mu(rng), wrench::ContactModel::HardFinger, 0.0});
  }
  return contacts;
}

class EpsilonClosedForms : public ::testing::TestWithParam<Implementation> {};

TEST_P(EpsilonClosedForms, EquatorGrasp) {
  const WrenchMatrix w = wrenches(test::equator_grasp(1.0, 0.5));
  const EpsilonResult r = GetParam().run(w);
  ASSERT_EQ(r.status, EpsilonStatus::Ok) << r.reason;
  EXPECT_TRUE(r.origin_interior);
  EXPECT_NEAR(r.value, 0.275925, 5e-7);
  // The direction attains the minimum of the support function.
  EXPECT_NEAR(r.direction.norm(), 1.0, 1e-12);
  EXPECT_NEAR(support(w, r.direction), r.value, 1e-12);
}

TEST_P(EpsilonClosedForms, EquatorGraspIsScaleInvariantWithSizeTiedRho) {
  const double reference = GetParam().run(wrenches(test::equator_grasp(1.0, 0.5))).value;
  for (double r : {0.01, 0.37, 25.0}) {
    const EpsilonResult q = GetParam().run(wrenches(test::equator_grasp(r, 0.5), 8, r));
    ASSERT_EQ(q.status, EpsilonStatus::Ok) << q.reason;
    EXPECT_NEAR(q.value, reference, 1e-12) << "r = " << r;
  }
  // With a fixed rho the value does change with size.
  const double fixed = GetParam().run(wrenches(test::equator_grasp(25.0, 0.5), 8, 1.0)).value;
  EXPECT_GT(std::abs(fixed - reference), 1e-3);
}

TEST_P(EpsilonClosedForms, FrictionlessAndTwoFingerGraspsAreNotClosed) {
  for (const auto& contacts : {test::equator_grasp(1.0, 0.0), test::antipodal_pair(1.0, 0.5)}) {
    const EpsilonResult r = GetParam().run(wrenches(contacts));
    EXPECT_EQ(r.status, EpsilonStatus::RankDeficient) << r.reason;
    EXPECT_FALSE(r.origin_interior);
    EXPECT_EQ(r.value, 0.0);
    EXPECT_FALSE(r.reason.empty());
  }
}

// The 2-D antipodal formula, tested in the plane: the planar wrenches
// (f_x, f_y, tau / rho) of two contacts at (+-r, 0) with inward normals form a
// tetrahedron A in R^3 with Q1(A) = a = k mu / sqrt(1 + k^2 (1 + mu^2)),
// k = r / rho. Embed A in coordinates 0-2 and an octahedron B = {+-s e_j}
// (Q1(B) = b = s / sqrt 3) in coordinates 3-5. The hull of both is their free
// sum, with support function max(h_A(u), h_B(v)), whose minimum over the unit
// sphere is a b / sqrt(a^2 + b^2).
TEST_P(EpsilonClosedForms, PlanarAntipodalFormulaThroughAFreeSum) {
  for (double k : {0.5, 1.0, 2.0}) {
    for (double mu : {0.3, 0.5, 1.0}) {
      const double s = 0.7;
      WrenchMatrix w = WrenchMatrix::Zero(6, 10);
      int col = 0;
      for (int side : {+1, -1}) {      // contact at x = side r, normal -side x
        for (int edge : {+1, -1}) {    // f = n + edge mu y
          const double fx = -side, fy = edge * mu;
          w.col(col++).head<3>() << fx, fy, side * k * fy;  // tau / rho = x f_y / rho
        }
      }
      for (int j = 0; j < 3; ++j) {
        w(3 + j, col++) = s;
        w(3 + j, col++) = -s;
      }
      const double a = k * mu / std::sqrt(1.0 + k * k * (1.0 + mu * mu));
      const double b = s / std::sqrt(3.0);
      const EpsilonResult r = GetParam().run(w);
      ASSERT_EQ(r.status, EpsilonStatus::Ok) << r.reason;
      EXPECT_TRUE(r.origin_interior);
      EXPECT_NEAR(r.value, a * b / std::hypot(a, b), 1e-13) << "k=" << k << " mu=" << mu;
    }
  }
  // mu = 0.5, k = 1: a = 1/3, the check value of docs/algorithms.md section 4.
  EXPECT_NEAR(0.5 / std::sqrt(1.0 + 1.25), 1.0 / 3.0, 1e-15);
}

TEST_P(EpsilonClosedForms, InscribedAndCircumscribedConesBracketTheTrueValue) {
  double previous_gap = std::numeric_limits<double>::infinity();
  // The reference is qhull's (independent of the fast and exact code) at m = 32.
  const double fine = epsilon_l1_qhull(wrenches(test::equator_grasp(), 32)).value;
  for (int m : {4, 8, 16}) {
    if (std::string(GetParam().name) == "exact" && m > 8) break;  // slow
    const double in = GetParam().run(wrenches(test::equator_grasp(), m)).value;
    const double out =
        GetParam().run(wrenches(test::equator_grasp(), m, 1.0, wrench::ConeApproximation::Circumscribed)).value;
    EXPECT_LT(in, out) << "m=" << m;
    // The inscribed 32-gon lies between the inscribed and circumscribed m-gons.
    EXPECT_LE(in, fine + 1e-12);
    EXPECT_GE(out, fine - 1e-12);
    EXPECT_LT(out - in, previous_gap);
    previous_gap = out - in;
  }
}

// Polytopes with many coplanar points (hard for an incremental hull):
// the cube [-1, 1]^6 (Q1 = 1), the cross-polytope conv{+-r e_i}
// (Q1 = r / sqrt 6), the latter shifted so that the origin is outside, and
// shifted so that the origin lies exactly on a facet (Q1 = 0).
TEST_P(EpsilonClosedForms, CoplanarPolytopes) {
  WrenchMatrix cube(6, 64);
  for (int v = 0; v < 64; ++v)
    for (int i = 0; i < 6; ++i) cube(i, v) = (v >> i) & 1 ? 1.0 : -1.0;
  EpsilonResult r = GetParam().run(cube);
  ASSERT_EQ(r.status, EpsilonStatus::Ok) << r.reason;
  EXPECT_TRUE(r.origin_interior);
  EXPECT_NEAR(r.value, 1.0, 1e-14);
  EXPECT_FALSE(r.fell_back);  // the fast hull copes with coplanar points itself

  auto cross = [](double radius, const Wrench& shift) {
    WrenchMatrix w(6, 12);
    for (int i = 0; i < 6; ++i) {
      w.col(2 * i) = radius * Wrench::Unit(i) + shift;
      w.col(2 * i + 1) = -radius * Wrench::Unit(i) + shift;
    }
    return w;
  };
  r = GetParam().run(cross(1.5, Wrench::Zero()));
  ASSERT_EQ(r.status, EpsilonStatus::Ok) << r.reason;
  EXPECT_NEAR(r.value, 1.5 / std::sqrt(6.0), 1e-14);
  EXPECT_NEAR(r.direction.cwiseAbs().minCoeff(), 1.0 / std::sqrt(6.0), 1e-12);

  r = GetParam().run(cross(1.0, 2.0 * Wrench::Unit(0)));
  ASSERT_EQ(r.status, EpsilonStatus::Ok) << r.reason;
  EXPECT_FALSE(r.origin_interior);
  EXPECT_EQ(r.value, 0.0);

  // (3/4 - 6/8) / sqrt 6 = 0, in binary fractions: exactly on the boundary.
  r = GetParam().run(cross(0.75, Wrench::Constant(0.125)));
  ASSERT_EQ(r.status, EpsilonStatus::Ok) << r.reason;
  EXPECT_LE(r.value, 1e-15);
  if (std::string(GetParam().name) == "exact") {
    EXPECT_FALSE(r.origin_interior);
  }
}

TEST_P(EpsilonClosedForms, DuplicatedContactsDoNotChangeQ1) {
  std::vector<Contact> contacts = test::equator_grasp();
  const double once = GetParam().run(wrenches(contacts)).value;
  std::vector<Contact> twice = contacts;
  twice.insert(twice.end(), contacts.begin(), contacts.end());
  const EpsilonResult r = GetParam().run(wrenches(twice));
  ASSERT_EQ(r.status, EpsilonStatus::Ok) << r.reason;
  EXPECT_NEAR(r.value, once, 1e-13);
}

TEST_P(EpsilonClosedForms, NonFiniteAndEmptyInputFail) {
  WrenchMatrix w = wrenches(test::equator_grasp());
  w(4, 9) = std::numeric_limits<double>::quiet_NaN();
  EpsilonResult r = GetParam().run(w);
  EXPECT_EQ(r.status, EpsilonStatus::Failed);
  EXPECT_EQ(r.value, 0.0);
  EXPECT_NE(r.reason.find("9"), std::string::npos) << r.reason;
  w(4, 9) = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(GetParam().run(w).status, EpsilonStatus::Failed);
  EXPECT_EQ(GetParam().run(WrenchMatrix(6, 0)).status, EpsilonStatus::Failed);
}

TEST_P(EpsilonClosedForms, DegenerateSetsPrintNothing) {
  const std::string text = test::captured_stderr([&] {
    (void)GetParam().run(wrenches(test::antipodal_pair()));
    (void)GetParam().run(wrenches(test::equator_grasp(1.0, 0.0)));
    (void)GetParam().run(WrenchMatrix::Ones(6, 12));
    WrenchMatrix thin = wrenches(test::equator_grasp());
    thin.row(5) *= 1e-8;
    (void)GetParam().run(thin);
    WrenchMatrix nan = wrenches(test::equator_grasp());
    nan(0, 0) = std::nan("");
    (void)GetParam().run(nan);
  });
  EXPECT_TRUE(text.empty()) << text;
}

INSTANTIATE_TEST_SUITE_P(Implementations, EpsilonClosedForms, ::testing::ValuesIn(kImplementations),
                         [](const auto& info) { return std::string(info.param.name); });

// |a - b| relative to the larger value, with a floor of 1e-12 for values at
// the round-off level (near-boundary grasps).
double relative_difference(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-12});
}

// Grasps whose true Q1 is exactly 0 occur with positive probability: two
// contacts that can squeeze each other (the segment between them inside both
// cones) put the origin in a 5-D face, and when every other contact twists the
// same way about their axis that face is a facet through the origin. The
// rounded input then has |Q1| ~ 1e-17 and "interior" is decided by round-off,
// even by the exact referee. Such grasps form the named boundary class: every
// implementation must report a value <= 1e-12 max|w| there, interior or not.
bool at_boundary(const WrenchMatrix& w, std::initializer_list<EpsilonResult> results) {
  const double limit = 1e-12 * w.colwise().norm().maxCoeff();
  bool some_interior = false;
  for (const EpsilonResult& r : results) {
    if (r.value > limit) return false;
    some_interior = some_interior || r.origin_interior;
  }
  return some_interior;
}

TEST(EpsilonAgreement, FastMatchesQhullOnThousandsOfRandomGrasps) {
  std::mt19937 rng(20240601);
  std::uniform_int_distribution<int> contacts(3, 10);
  const int edge_counts[] = {4, 5, 6, 8, 10, 12, 16, 24, 32};
  std::uniform_int_distribution<int> edge_index(0, 8);
  int interior = 0, boundary = 0, fell_back = 0, compared = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    int n = contacts(rng);
    int m = edge_counts[edge_index(rng)];
    // qhull's hull grows like K^3 in 6-D: keep K = n m <= 48 for the bulk
    // and <= 160 (10 x 16) for every 250th grasp.
    while (n * m > (trial % 250 == 0 ? 160 : 48)) m = edge_counts[edge_index(rng)], n = contacts(rng);
    const WrenchMatrix w = wrenches(random_grasp(rng, n), m);
    const EpsilonResult q = epsilon_l1_qhull(w);
    const EpsilonResult f = epsilon_l1_fast(w);
    ASSERT_EQ(q.status, EpsilonStatus::Ok) << q.reason;
    ASSERT_EQ(f.status, EpsilonStatus::Ok) << f.reason;
    ++compared;
    if (f.fell_back) ++fell_back;
    if (at_boundary(w, {q, f})) {
      ++boundary;
      continue;
    }
    EXPECT_EQ(f.origin_interior, q.origin_interior) << "trial " << trial << " qhull " << q.value << " fast " << f.value;
    if (q.origin_interior && f.origin_interior) {
      ++interior;
      const double d = relative_difference(f.value, q.value);
      worst = std::max(worst, d);
      EXPECT_LE(d, 1e-9) << "trial " << trial << ": fast " << f.value << " qhull " << q.value;
    } else {
      EXPECT_EQ(f.value, 0.0);
      EXPECT_EQ(q.value, 0.0);
    }
  }
  std::printf("compared %d grasps: %d interior, %d at the boundary, worst relative difference %.3g, "
              "fast fell back %d times\n",
              compared, interior, boundary, worst, fell_back);
  EXPECT_GT(interior, compared / 5);  // the sample exercises both answers
  EXPECT_LT(interior, compared - compared / 10);
  EXPECT_LE(boundary, compared / 50);
  EXPECT_LE(fell_back, compared / 100);
}

TEST(EpsilonAgreement, FastAndQhullMatchTheExactReferee) {
  std::mt19937 rng(777);
  std::uniform_int_distribution<int> contacts(3, 4);
  std::uniform_int_distribution<int> edges(4, 8);
  int interior = 0;
  for (int trial = 0; trial < 30; ++trial) {
    // Draw in a fixed order: function arguments are evaluated in an
    // unspecified order, and gcc and clang differ (this drew other grasps
    // under clang).
    const int m = edges(rng);
    const int n = contacts(rng);
    const WrenchMatrix w = wrenches(random_grasp(rng, n), m);
    const EpsilonResult e = epsilon_l1_exact(w);
    const EpsilonResult q = epsilon_l1_qhull(w);
    const EpsilonResult f = epsilon_l1_fast(w);
    ASSERT_EQ(e.status, EpsilonStatus::Ok) << e.reason;
    if (at_boundary(w, {e, q, f})) continue;
    EXPECT_EQ(q.origin_interior, e.origin_interior) << "trial " << trial;
    EXPECT_EQ(f.origin_interior, e.origin_interior) << "trial " << trial;
    if (e.origin_interior) {
      ++interior;
      EXPECT_LE(relative_difference(f.value, e.value), 1e-9) << "trial " << trial;
      EXPECT_LE(relative_difference(q.value, e.value), 1e-9) << "trial " << trial;
    } else {
      EXPECT_EQ(f.value, 0.0);
      EXPECT_EQ(q.value, 0.0);
    }
  }
  EXPECT_GT(interior, 5);
}

TEST(EpsilonFast, ConvergesInFewIterationsAndReportsItsWork) {
  const EpsilonResult r8 = epsilon_l1_fast(wrenches(test::equator_grasp(), 8));
  const EpsilonResult r64 = epsilon_l1_fast(wrenches(test::equator_grasp(), 64));
  ASSERT_EQ(r8.status, EpsilonStatus::Ok);
  ASSERT_EQ(r64.status, EpsilonStatus::Ok);
  EXPECT_FALSE(r8.fell_back);
  EXPECT_FALSE(r64.fell_back);
  EXPECT_GE(r8.iterations, 1);
  EXPECT_LE(r8.iterations, 24);  // at most one new point per iteration
  EXPECT_LE(r64.iterations, 3 * 64);
  EXPECT_GE(r8.facets, 7);
  std::printf("equator grasp: m = 8 %d iterations %d facets; m = 64 %d iterations %d facets\n", r8.iterations,
              r8.facets, r64.iterations, r64.facets);
}

TEST(EpsilonFast, LooseToleranceStaysABracketedLowerBound) {
  // With a loose tolerance the answer d still satisfies d <= Q1 <= d + tol.
  const WrenchMatrix w = wrenches(test::equator_grasp(), 16);
  const double exact = epsilon_l1_qhull(w).value;
  FastEpsilonOptions loose;
  loose.relative_tolerance = 1e-2;
  const double scale = w.colwise().norm().maxCoeff();
  const EpsilonResult r = epsilon_l1_fast(w, loose);
  ASSERT_EQ(r.status, EpsilonStatus::Ok);
  EXPECT_LE(r.value, exact + 1e-12);
  EXPECT_GE(r.value, exact - 1e-2 * scale);
}

}  // namespace
}  // namespace inertigrasp::quality
