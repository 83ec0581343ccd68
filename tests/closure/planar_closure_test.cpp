// Li's planar building blocks against closed forms (docs/algorithms.md section 2a): the
// in-plane half-angle of a cone cut by a tilted plane (with the cos(beta)
// factor), and the planar three-finger decision on grasps with known answers.
#include <inertigrasp/closure/planar_closure.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace inertigrasp::closure {
namespace {

TEST(InPlaneHalfAngle, EqualsTheConeAngleInAPlaneThroughTheAxis) {
  for (double mu : {0.1, 0.5, 1.0, 2.0}) EXPECT_NEAR(*in_plane_half_angle(std::atan(mu), 0.0), std::atan(mu), 1e-15);
}

TEST(InPlaneHalfAngle, MatchesTheClosedFormWithTheCosBetaFactor) {
  // tan(alpha') = cos(beta) sqrt(mu^2 - tan^2 beta).
  for (double mu : {0.2, 0.5, 1.0})
    for (double fraction : {0.1, 0.5, 0.9}) {
      const double beta = fraction * std::atan(mu);
      const double expected = std::atan(std::cos(beta) * std::sqrt(mu * mu - std::tan(beta) * std::tan(beta)));
      const auto got = in_plane_half_angle(std::atan(mu), std::sin(beta));
      ASSERT_TRUE(got.has_value());
      EXPECT_NEAR(*got, expected, 1e-12) << "mu " << mu << " beta " << beta;
      // Without cos(beta) the angle would be atan(sqrt(mu^2 - tan^2 beta)): measurably larger.
      EXPECT_GT(std::atan(std::sqrt(mu * mu - std::tan(beta) * std::tan(beta))) - *got, 1e-6);
    }
}

TEST(InPlaneHalfAngle, BoundaryRayLiesOnTheCone) {
  // Independent check: the in-plane direction at alpha' from the projected
  // axis makes exactly the angle alpha with the 3D cone axis.
  const double alpha = std::atan(0.7);
  for (double beta : {0.05, 0.3, 0.55}) {
    const Eigen::Vector3d p = Eigen::Vector3d::UnitZ();                    // plane normal
    const Eigen::Vector3d n(std::cos(beta), 0.0, std::sin(beta));          // axis tilted by beta
    const double a = *in_plane_half_angle(alpha, n.dot(p));
    const Eigen::Vector3d ray(std::cos(a), std::sin(a), 0.0);              // in-plane, from u = x
    EXPECT_NEAR(std::acos(ray.dot(n)), alpha, 1e-12) << beta;
  }
}

TEST(InPlaneHalfAngle, NothingWhenTheConeMissesThePlane) {
  const double alpha = std::atan(0.5);
  EXPECT_FALSE(in_plane_half_angle(alpha, std::sin(alpha)).has_value());
  EXPECT_FALSE(in_plane_half_angle(alpha, 0.99).has_value());
  EXPECT_FALSE(in_plane_half_angle(alpha, -0.99).has_value());
  EXPECT_FALSE(in_plane_half_angle(0.0, 0.0).has_value());  // frictionless: a ray, no wedge
}

/// A wedge of half-angle `alpha` about the inward normal at angle `deg` on a
/// circle of radius r.
PlanarWedge disc_wedge(double deg, double alpha, double r = 1.0, double normal_turn = 0.0) {
  const double a = deg * std::numbers::pi / 180.0;
  PlanarWedge w;
  w.position = r * Eigen::Vector2d(std::cos(a), std::sin(a));
  const Eigen::Vector2d n = Eigen::Rotation2Dd(normal_turn) * (-w.position.normalized());
  w.right = Eigen::Rotation2Dd(-alpha) * n;
  w.left = Eigen::Rotation2Dd(alpha) * n;
  return w;
}

TEST(PlanarThreeFinger, DiscAt120DegreesIsForceClosure) {
  for (double alpha : {0.05, 0.3, 1.0}) {
    const auto result = planar_three_finger_closure({disc_wedge(0, alpha), disc_wedge(120, alpha), disc_wedge(240, alpha)},
                                                    1.0, 1e-12);
    EXPECT_TRUE(result.force_closure) << alpha;
    EXPECT_GT(result.slack, 0.0);
  }
}

TEST(PlanarThreeFinger, SlackGrowsWithFriction) {
  double previous = 0.0;
  for (double alpha : {0.05, 0.2, 0.4}) {
    const auto r = planar_three_finger_closure({disc_wedge(0, alpha), disc_wedge(120, alpha), disc_wedge(240, alpha)},
                                               1.0, 0.0);
    EXPECT_GT(r.slack, previous);
    previous = r.slack;
  }
}

TEST(PlanarThreeFinger, ContactsOnAShortArcAreNotForceClosure) {
  const auto r = planar_three_finger_closure({disc_wedge(0, 0.3), disc_wedge(30, 0.3), disc_wedge(60, 0.3)}, 1.0, 1e-12);
  EXPECT_FALSE(r.force_closure);
}

TEST(PlanarThreeFinger, NormalsTurnedBeyondTheWedgeBreakClosure) {
  // Turning every normal the same way by more than the half-angle leaves a
  // net torque no wedge can cancel; by less keeps closure.
  const double alpha = 0.3;
  const auto inside = planar_three_finger_closure(
      {disc_wedge(0, alpha, 1, 0.8 * alpha), disc_wedge(120, alpha, 1, 0.8 * alpha), disc_wedge(240, alpha, 1, 0.8 * alpha)},
      1.0, 1e-12);
  const auto beyond = planar_three_finger_closure(
      {disc_wedge(0, alpha, 1, 1.2 * alpha), disc_wedge(120, alpha, 1, 1.2 * alpha), disc_wedge(240, alpha, 1, 1.2 * alpha)},
      1.0, 1e-12);
  EXPECT_TRUE(inside.force_closure);
  EXPECT_FALSE(beyond.force_closure);
}

TEST(PlanarThreeFinger, DegenerateWedgesAreNotForceClosure) {
  EXPECT_FALSE(planar_three_finger_closure({disc_wedge(0, 0.0), disc_wedge(120, 0.0), disc_wedge(240, 0.0)}, 1.0, 1e-12)
                   .force_closure);
}

TEST(PlanarThreeFinger, DecisionDoesNotDependOnRho) {
  for (double rho : {1e-3, 1.0, 1e3}) {
    EXPECT_TRUE(planar_three_finger_closure({disc_wedge(0, 0.2), disc_wedge(120, 0.2), disc_wedge(240, 0.2)}, rho, 1e-12)
                    .force_closure);
    EXPECT_FALSE(planar_three_finger_closure({disc_wedge(0, 0.2), disc_wedge(30, 0.2), disc_wedge(60, 0.2)}, rho, 1e-12)
                     .force_closure);
  }
}

}  // namespace
}  // namespace inertigrasp::closure
