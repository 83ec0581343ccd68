// principal_frame(): moments, a right-handed orthonormal frame that
// diagonalises the tensor, the documented canonical signs, canonical bases of
// repeated moments (stable under perturbations inside the tolerance), and the
// degeneracy count on analytic solids.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/mass_properties.hpp>

#include "analytic_meshes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace inertigrasp::geometry {
namespace {

// Properties every frame must have, whatever the degeneracy.
void expect_valid_frame(const PrincipalFrame& frame, const Eigen::Matrix3d& tensor, double tolerance) {
  const Eigen::Matrix3d& R = frame.axes;
  EXPECT_LE((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-13) << "not orthonormal";
  EXPECT_NEAR(R.determinant(), 1.0, 1e-13);
  EXPECT_LE(frame.moments[0], frame.moments[1]);
  EXPECT_LE(frame.moments[1], frame.moments[2]);
  const double scale = tensor.norm();
  Eigen::Matrix3d diagonalised = R.transpose() * tensor * R;
  EXPECT_LE((diagonalised.diagonal() - frame.moments).norm(), tolerance * scale) << diagonalised;
  diagonalised.diagonal().setZero();
  EXPECT_LE(diagonalised.norm(), tolerance * scale) << "R^T I R is not diagonal";
}

Eigen::Vector3d canonical(const Eigen::Vector3d& v) {
  Eigen::Index k = 0;
  v.cwiseAbs().maxCoeff(&k);
  return v[k] < 0 ? Eigen::Vector3d(-v) : v;
}

TEST(PrincipalFrame, BoxTensorGivesARotationNotAReflection) {
  // Eigen's raw eigenvector matrix for diag(6.5, 5, 2.5) has det = -1.
  const Eigen::Matrix3d tensor = Eigen::Vector3d(6.5, 5.0, 2.5).asDiagonal();
  const PrincipalFrame frame = principal_frame(tensor);
  EXPECT_EQ(frame.distinct_moments, 3);
  EXPECT_TRUE(frame.moments.isApprox(Eigen::Vector3d(2.5, 5.0, 6.5), 1e-15));
  expect_valid_frame(frame, tensor, 1e-15);
  // Canonical signs on the first two axes; the third completes the frame.
  EXPECT_TRUE(frame.axes.col(0).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(frame.axes.col(1).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(frame.axes.col(2).isApprox(-Eigen::Vector3d::UnitX()));
}

TEST(PrincipalFrame, ExactTiesInAxisComponentsAreStable) {
  // A 1x2x3 box turned 45 degrees about z: two axes are (1, +-1, 0)/sqrt 2,
  // whose components tie in magnitude. Angles a rounding error away must
  // give the same frame, with the tie resolved towards +x.
  const Eigen::Matrix3d body = Eigen::Vector3d(6.5, 5.0, 2.5).asDiagonal();
  PrincipalFrame reference;
  bool first = true;
  for (const double delta : {0.0, 1e-14, -1e-14, 3e-13, -3e-13}) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(std::numbers::pi / 4 + delta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d tensor = R * body * R.transpose();
    const PrincipalFrame frame = principal_frame(tensor);
    expect_valid_frame(frame, tensor, 1e-14);
    EXPECT_GT(frame.axes(0, 1), 0.0) << "tie not resolved towards +x";
    EXPECT_GT(frame.axes(0, 2), 0.0) << "tie not resolved towards +x";
    if (first) reference = frame;
    first = false;
    EXPECT_LE((frame.axes - reference.axes).norm(), 1e-12) << "delta " << delta;
  }
}

TEST(PrincipalFrame, DistinctMomentsOfRandomTensors) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> moment(0.1, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Vector3d l(moment(rng), moment(rng), moment(rng));
    std::sort(l.data(), l.data() + 3);
    if (l[1] - l[0] < 1e-3 * l[2] || l[2] - l[1] < 1e-3 * l[2]) continue;  // keep them well separated
    const Eigen::Matrix3d R = test::random_rotation(rng);
    const Eigen::Matrix3d tensor = R * l.asDiagonal() * R.transpose();
    const PrincipalFrame frame = principal_frame(tensor);
    EXPECT_EQ(frame.distinct_moments, 3);
    EXPECT_LE((frame.moments - l).norm(), 1e-13 * l[2]);
    expect_valid_frame(frame, tensor, 1e-13);
    // The documented convention, with R's columns as the exact eigenvectors.
    EXPECT_LE((frame.axes.col(0) - canonical(R.col(0))).norm(), 1e-10);
    EXPECT_LE((frame.axes.col(1) - canonical(R.col(1))).norm(), 1e-10);
    EXPECT_LE((frame.axes.col(2) - canonical(R.col(0)).cross(canonical(R.col(1)))).norm(), 1e-10);
  }
}

TEST(PrincipalFrame, RepeatedPairGetsACanonicalStableBasis) {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Matrix3d R = test::random_rotation(rng);
    for (const bool low_pair : {true, false}) {
      SCOPED_TRACE(low_pair ? "l0 = l1" : "l1 = l2");
      const Eigen::Vector3d l = low_pair ? Eigen::Vector3d(1, 1, 2) : Eigen::Vector3d(1, 3, 3);
      const int unique = low_pair ? 2 : 0;
      const Eigen::Matrix3d tensor = R * l.asDiagonal() * R.transpose();
      const PrincipalFrame frame = principal_frame(tensor);
      EXPECT_EQ(frame.distinct_moments, 2);
      EXPECT_LE((frame.moments - l).norm(), 1e-13 * l.maxCoeff());
      expect_valid_frame(frame, tensor, 1e-13);
      EXPECT_LE((frame.axes.col(unique) - canonical(R.col(unique))).norm(), 1e-12);
      // The plane's first axis is the projection of the world axis closest
      // to the plane.
      const int first = low_pair ? 0 : 1;
      const Eigen::Vector3d u = frame.axes.col(unique);
      Eigen::Index closest = 0;
      u.cwiseAbs().minCoeff(&closest);
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(closest);
      EXPECT_LE((frame.axes.col(first) - (e - e.dot(u) * u).normalized()).norm(), 1e-12);

      // A split far below the tolerance gives the same frame: the basis does
      // not follow whatever the eigensolver picked in the degenerate plane.
      Eigen::Vector3d split = l;
      split[low_pair ? 1 : 2] *= 1.0 + 1e-12;
      const PrincipalFrame perturbed = principal_frame(R * split.asDiagonal() * R.transpose());
      EXPECT_EQ(perturbed.distinct_moments, 2);
      EXPECT_LE((perturbed.axes - frame.axes).norm(), 1e-9);
      // With a zero tolerance the same split counts as distinct.
      EXPECT_EQ(principal_frame(R * split.asDiagonal() * R.transpose(), 0.0).distinct_moments, 3);
    }
  }
}

TEST(PrincipalFrame, IsotropicAndZeroTensorsGiveTheIdentity) {
  std::mt19937_64 rng(13);
  const Eigen::Matrix3d R = test::random_rotation(rng);
  const Eigen::Matrix3d near_isotropic = R * Eigen::Vector3d(3.0, 3.0 * (1 + 1e-12), 3.0 * (1 - 1e-12)).asDiagonal() *
                                         R.transpose();
  for (const Eigen::Matrix3d& tensor :
       {Eigen::Matrix3d(3.0 * Eigen::Matrix3d::Identity()), near_isotropic, Eigen::Matrix3d(Eigen::Matrix3d::Zero())}) {
    const PrincipalFrame frame = principal_frame(tensor);
    EXPECT_EQ(frame.distinct_moments, 1);
    EXPECT_EQ(frame.axes, Eigen::Matrix3d::Identity());
    EXPECT_LE((frame.moments - tensor.diagonal().mean() * Eigen::Vector3d::Ones()).norm(), 1e-11);
  }
}

TEST(PrincipalFrame, BadInputIsAnError) {
  Eigen::Matrix3d tensor = Eigen::Matrix3d::Identity();
  tensor(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)principal_frame(tensor), InputError);
  tensor(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)principal_frame(tensor), InputError);
  for (const double bad : {-1e-9, 1.0, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_THROW((void)principal_frame(Eigen::Matrix3d::Identity(), bad), InputError) << bad;
}

TEST(PrincipalFrame, OnlyTheSymmetricPartCounts) {
  Eigen::Matrix3d tensor = Eigen::Vector3d(1, 2, 4).asDiagonal();
  tensor(0, 1) = 0.5;
  tensor(1, 0) = -0.5;
  const PrincipalFrame frame = principal_frame(tensor);
  EXPECT_TRUE(frame.moments.isApprox(Eigen::Vector3d(1, 2, 4), 1e-15));
}

// Degeneracy counts on meshes moved by random rigid transforms.
int distinct_moments_of(const TriangleMesh& body, std::mt19937_64& rng, MassMethod method) {
  MassOptions options;
  options.method = method;
  const MassProperties props = mass_properties(test::transformed(body, test::random_rigid_transform(rng, 1e3)), options);
  expect_valid_frame(props.principal, props.inertia, 1e-10);
  return props.principal.distinct_moments;
}

TEST(PrincipalFrame, DegeneracyOfAnalyticSolids) {
  std::mt19937_64 rng(14);
  const double radius = 0.7, phi = 2.0 * std::numbers::pi / 6.0;
  // A hexagonal prism as tall as its inertia is isotropic: h^2 = R^2 (2 + cos phi).
  const double isotropic_height = radius * std::sqrt(2.0 + std::cos(phi));
  for (const MassMethod method : {MassMethod::Mirtich, MassMethod::SignedTetrahedra}) {
    SCOPED_TRACE(to_string(method));
    for (int trial = 0; trial < 5; ++trial) {
      EXPECT_EQ(distinct_moments_of(test::centered_box_mesh(Eigen::Vector3d(1, 1, 1)), rng, method), 1);
      EXPECT_EQ(distinct_moments_of(test::regular_tetrahedron_mesh(1.3), rng, method), 1);
      EXPECT_EQ(distinct_moments_of(test::prism_mesh(6, radius, isotropic_height), rng, method), 1);
      EXPECT_EQ(distinct_moments_of(test::prism_mesh(6, radius, 2.0), rng, method), 2);
      EXPECT_EQ(distinct_moments_of(test::prism_mesh(5, radius, 0.2), rng, method), 2);
      EXPECT_EQ(distinct_moments_of(test::centered_box_mesh(Eigen::Vector3d(1, 1, 3)), rng, method), 2);
      EXPECT_EQ(distinct_moments_of(test::centered_box_mesh(Eigen::Vector3d(1, 2, 3)), rng, method), 3);
      EXPECT_EQ(distinct_moments_of(test::corner_tetrahedron_mesh(), rng, method), 2);
    }
  }
}

TEST(PrincipalFrame, PrismAxisIsTheUniqueAxis) {
  std::mt19937_64 rng(15);
  const Eigen::Isometry3d X = test::random_rigid_transform(rng, 10.0);
  const MassProperties props = mass_properties(test::transformed(test::prism_mesh(8, 1.0, 3.0), X));
  ASSERT_EQ(props.principal.distinct_moments, 2);
  // Tall prism: the axial moment is the smallest, so it is column 0.
  EXPECT_LE((props.principal.axes.col(0) - canonical(X.linear().col(2))).norm(), 1e-10);
}

}  // namespace
}  // namespace inertigrasp::geometry
