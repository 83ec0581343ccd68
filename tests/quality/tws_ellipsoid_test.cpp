// tws-ellipsoid (Borst 2004; docs/algorithms.md section 6): the OWS second moment
// M in closed form on a cube and approximately on a sphere, and k* against
// the independent route "Q1 of the hull of M^(-1/2) w_ij" (epsilon_l1_qhull).
#include "quality_test_objects.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/quality/epsilon.hpp>
#include <inertigrasp/quality/quality_metric.hpp>
#include <inertigrasp/quality/tws_ellipsoid.hpp>
#include <inertigrasp/wrench/grasp_matrix.hpp>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

namespace inertigrasp::quality {
namespace {

TEST(ObjectWrenchMoment, CubeClosedForm) {
  // Cube [-a, a]^3 about its centre: E[n n^T] = I/3; on the face x = a the
  // torque is (0, -z, y) a-independent in direction, E = diag(0, a^2/3, a^2/3),
  // averaged over the six faces 2 a^2 / 9 per axis; cross terms vanish.
  for (double a : {0.5, 1.0, 3.0})
    for (double rho : {1.0, 2.5}) {
      const auto mesh = test::cube_mesh(a);
      const WrenchMoment M = object_wrench_second_moment(mesh, Eigen::Vector3d::Zero(), rho);
      WrenchMoment expected = WrenchMoment::Zero();
      expected.diagonal() << 1. / 3, 1. / 3, 1. / 3, Eigen::Vector3d::Constant(2 * a * a / (9 * rho * rho));
      EXPECT_LT((M - expected).cwiseAbs().maxCoeff(), 1e-14) << "a " << a << " rho " << rho << "\n" << M;
    }
}

TEST(ObjectWrenchMoment, OffCentreMomentShiftsTheTorqueBlock) {
  // About c instead of the centre, torques gain -c x n: the torque block
  // becomes E[(p x n - c x n)(...)^T] = M_tt + [c]x E[n n^T] [c]x^T (cross terms
  // with E[p x n] vanish by symmetry) and the coupling block -E[n n^T][c]x^T.
  const auto mesh = test::cube_mesh(1.0);
  const Eigen::Vector3d c(0.2, -0.1, 0.3);
  const WrenchMoment M0 = object_wrench_second_moment(mesh, Eigen::Vector3d::Zero(), 1.0);
  const WrenchMoment M = object_wrench_second_moment(mesh, c, 1.0);
  const Eigen::Matrix3d C = wrench::cross_matrix(c);
  const Eigen::Matrix3d Nn = Eigen::Matrix3d::Identity() / 3;
  EXPECT_LT((M.block<3, 3>(0, 0) - Nn).norm(), 1e-14);
  EXPECT_LT((M.block<3, 3>(3, 3) - (M0.block<3, 3>(3, 3) + C * Nn * C.transpose())).norm(), 1e-14);
  EXPECT_LT((M.block<3, 3>(0, 3) - Nn * (-C).transpose()).norm(), 1e-14);
}

TEST(ObjectWrenchMoment, SphereHasForceBlockIOver3AndNoTorque) {
  const auto mesh = test::uv_sphere_mesh(2.0, 64, 128);
  const WrenchMoment M = object_wrench_second_moment(mesh, Eigen::Vector3d::Zero(), 1.0);
  EXPECT_LT((M.block<3, 3>(0, 0) - Eigen::Matrix3d::Identity() / 3).cwiseAbs().maxCoeff(), 2e-3);
  const Eigen::Matrix3d torque_block = M.block<3, 3>(3, 3);
  // Facet normals miss the centre by O(edge length): torques O(h^2) ~ 1e-3 here.
  EXPECT_LT(torque_block.cwiseAbs().maxCoeff(), 1e-3);
}

TEST(ObjectWrenchMoment, BadInputThrows) {
  EXPECT_THROW((void)object_wrench_second_moment({}, Eigen::Vector3d::Zero(), 1.0), InputError);
  EXPECT_THROW((void)object_wrench_second_moment(test::cube_mesh(), Eigen::Vector3d::Zero(), 0.0), InputError);
  geometry::TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}};
  EXPECT_THROW((void)object_wrench_second_moment(flat, Eigen::Vector3d::Zero(), 1.0), InputError);
}

/// Four contacts on the faces of the cube [-1, 1]^3, mu = 0.5.
std::vector<wrench::Contact> cube_grasp() {
  return {{{1, 0.2, 0.1}, {-1, 0, 0}, 0.5, wrench::ContactModel::HardFinger, 0},
          {{-1, -0.1, 0.3}, {1, 0, 0}, 0.5, wrench::ContactModel::HardFinger, 0},
          {{0.3, 1, -0.2}, {0, -1, 0}, 0.5, wrench::ContactModel::HardFinger, 0},
          {{-0.2, -1, 0}, {0, 1, 0}, 0.5, wrench::ContactModel::HardFinger, 0}};
}

TEST(TwsEllipsoid, EqualsQ1OfTheWhitenedWrenches) {
  const auto mesh = test::cube_mesh(1.0);
  ObjectContext object;
  object.mesh = &mesh;
  QualityOptions options;
  options.object = &object;
  for (double rho : {1.0, 1.7}) {
    options.conventions.rho = wrench::given_torque_scale(rho);
    const QualityResult r = evaluate_quality("tws-ellipsoid", cube_grasp(), options);
    ASSERT_EQ(r.status, QualityStatus::Decided) << r.reason;
    ASSERT_GT(r.value, 0.0);

    const WrenchMoment M = object_wrench_second_moment(mesh, Eigen::Vector3d::Zero(), rho);
    const Eigen::SelfAdjointEigenSolver<WrenchMoment> eigen(M);
    const wrench::WrenchSet set = wrench::primitive_wrenches(cube_grasp(), options.conventions);
    const EpsilonResult whitened = epsilon_l1_qhull(eigen.operatorInverseSqrt() * set.wrenches);
    ASSERT_EQ(whitened.status, EpsilonStatus::Ok);
    EXPECT_NEAR(r.value, whitened.value, 1e-9 * whitened.value) << "rho " << rho;
    // And the facet formula on the unwhitened hull (the singular-M route).
    const auto hull = wrench::wrench_hull_qhull(set.wrenches);
    EXPECT_NEAR(r.value, tws_ellipsoid_scale(hull.facets, M), 1e-9 * r.value) << "rho " << rho;
  }
}

TEST(TwsEllipsoid, PrecomputedMomentGivesTheSameValue) {
  const auto mesh = test::cube_mesh(1.0);
  ObjectContext object;
  object.mesh = &mesh;
  QualityOptions options;
  options.object = &object;
  const double from_mesh = evaluate_quality("tws-ellipsoid", cube_grasp(), options).value;
  const WrenchMoment M = object_wrench_second_moment(mesh, Eigen::Vector3d::Zero(), 1.0);
  object.ows_second_moment.emplace(M);
  EXPECT_EQ(evaluate_quality("tws-ellipsoid", cube_grasp(), options).value, from_mesh);
  object.ows_second_moment.emplace(4.0 * M);  // twice the ellipsoid: half the scale
  EXPECT_NEAR(evaluate_quality("tws-ellipsoid", cube_grasp(), options).value, from_mesh / 2, 1e-12);
}

TEST(TwsEllipsoid, SphereEquatorGraspIsLimitedByForceDirectionsOnly) {
  // M = diag(I/3, 0) on a sphere: k* = sqrt(3) min_f b_f / |a_f force part|,
  // finite although E is flat; compare the faceted sphere against that formula.
  const auto mesh = test::uv_sphere_mesh(1.0, 64, 128);
  ObjectContext object;
  object.mesh = &mesh;
  QualityOptions options;
  options.object = &object;
  const QualityResult r = evaluate_quality("tws-ellipsoid", test::equator_grasp(), options);
  ASSERT_EQ(r.status, QualityStatus::Decided) << r.reason;
  WrenchMoment ideal = WrenchMoment::Zero();
  ideal.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() / 3;
  const auto hull = wrench::wrench_hull_qhull(wrench::primitive_wrenches(test::equator_grasp(), {}).wrenches);
  const double expected = tws_ellipsoid_scale(hull.facets, ideal);
  EXPECT_NEAR(r.value, expected, 5e-3 * expected);
}

TEST(TwsEllipsoid, NotForceClosureIsZeroAndDegenerateIsAStatus) {
  const auto mesh = test::cube_mesh(1.0);
  ObjectContext object;
  object.mesh = &mesh;
  QualityOptions options;
  options.object = &object;
  auto one_side = cube_grasp();
  // All forces have f_z > 0 (normals tilted differently, so the wrenches
  // are not all in the hyperplane f_z = 1): rank 6, not force closure.
  for (std::size_t i = 0; i < one_side.size(); ++i)
    one_side[i].normal = Eigen::Vector3d(0.3 * static_cast<double>(i), 0.2 - 0.1 * static_cast<double>(i), 1.0);
  const QualityResult r = evaluate_quality("tws-ellipsoid", one_side, options);
  EXPECT_EQ(r.status, QualityStatus::Decided) << r.reason;
  EXPECT_EQ(r.value, 0.0);
  object.ows_second_moment = WrenchMoment::Zero();
  const QualityResult flat = evaluate_quality("tws-ellipsoid", cube_grasp(), options);
  EXPECT_EQ(flat.status, QualityStatus::DegenerateInput);
  geometry::TriangleMesh empty;
  object.ows_second_moment.reset();
  object.mesh = &empty;
  EXPECT_EQ(evaluate_quality("tws-ellipsoid", cube_grasp(), options).status, QualityStatus::NotApplicable);
}

}  // namespace
}  // namespace inertigrasp::quality
