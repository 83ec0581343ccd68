// Fingertip placement: the offset-surface queries against hand-computed
// touches on a box (faces, an edge cylinder in the gap between two offset
// facets, a tangent circle), the paper's closed form on one offset facet
// (eq. 4), and sub-algorithm 2 for the three grippers on a box, a faceted
// cylinder and a sphere with contacts worked out by hand.
#include "analytic_meshes.hpp"
#include "generator_test_checks.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/fingertip_placement.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>
#include <numbers>

namespace inertigrasp::planner {
namespace {

using Eigen::Vector3d;
constexpr double pi = std::numbers::pi;

// The unit cube [-0.5, 0.5]^3 with R_f = 0.1: offset faces at +-0.6.
struct UnitBox : ::testing::Test {
  std::shared_ptr<const geometry::GraspObject> object =
      test::object_from(inertigrasp::test::centered_box_mesh({1, 1, 1}), "unit box");
  OffsetSurface offset{object->rays(), 0.1};
};

TEST_F(UnitBox, SegmentTouchesTheOffsetFace) {
  const Touch t = offset.first_touch_on_segment({2, 0.1, 0.2}, {0, 0.1, 0.2});
  ASSERT_EQ(t.status, TouchStatus::Touch);
  EXPECT_NEAR(t.parameter, 1.4, 1e-10);
  EXPECT_LT((t.center - Vector3d(0.6, 0.1, 0.2)).norm(), 1e-10);
  EXPECT_LT((t.closest.point - Vector3d(0.5, 0.1, 0.2)).norm(), 1e-10);
}

TEST_F(UnitBox, SegmentTouchesAnEdgeCylinder) {
  // Diagonally onto the edge x = y = 0.5: the centre stops R_f from the edge
  // line, in the gap between the offset faces x = 0.6 and y = 0.6.
  const Touch t = offset.first_touch_on_segment({1.5, 1.5, 0.0}, {0, 0, 0});
  ASSERT_EQ(t.status, TouchStatus::Touch);
  const double s = 0.5 + 0.1 / std::sqrt(2.0);
  EXPECT_LT((t.center - Vector3d(s, s, 0)).norm(), 1e-10);
  EXPECT_NEAR(t.parameter, std::sqrt(2.0) - 0.1, 1e-10);
  EXPECT_LT((t.closest.point - Vector3d(0.5, 0.5, 0)).norm(), 1e-9);
}

TEST_F(UnitBox, SegmentThatMissesOrStartsInside) {
  EXPECT_EQ(offset.first_touch_on_segment({2, 2, 0}, {2, -2, 0}).status, TouchStatus::NoTouch);
  EXPECT_EQ(offset.first_touch_on_segment({0.55, 0, 0}, {2, 0, 0}).status, TouchStatus::StartsInside);
  EXPECT_THROW((void)offset.first_touch_on_segment({NAN, 0, 0}, {2, 0, 0}), InputError);
}

TEST_F(UnitBox, ArcTouchesTheFaceAtAQuarterTurn) {
  // P1' = (0.6, 0, 0) on the offset face; the circle of radius 0.3 in z = 0
  // from +X over +Y meets that face again at (0.6, 0.3, 0), psi = pi/2.
  const Touch t = offset.first_touch_on_arc({0.6, 0, 0}, Vector3d::UnitX(), Vector3d::UnitY(), 0.3, pi);
  ASSERT_EQ(t.status, TouchStatus::Touch);
  EXPECT_NEAR(t.parameter, pi / 2, 1e-9);
  EXPECT_LT((t.center - Vector3d(0.6, 0.3, 0)).norm(), 1e-10);
}

TEST_F(UnitBox, ArcLandsOnTheNeighbouringFace) {
  // From P1' = (0.6, 0.4, 0) the quarter-turn point (0.6, 0.7) is beyond the
  // face; the circle first meets the offset face y = 0.6 at sin psi = 2/3.
  const Touch t = offset.first_touch_on_arc({0.6, 0.4, 0}, Vector3d::UnitX(), Vector3d::UnitY(), 0.3, pi);
  ASSERT_EQ(t.status, TouchStatus::Touch);
  EXPECT_NEAR(t.parameter, pi - std::asin(2.0 / 3.0), 1e-9);
  EXPECT_NEAR(t.center.y(), 0.6, 1e-10);
}

TEST_F(UnitBox, ArcThroughTheGapTouchesTheEdgeCylinder) {
  // From P1' = (0.6, 0.25, 0) with R = 0.3 the circle passes beyond the
  // x-face's offset facet (y > 0.5) and touches the cylinder of radius 0.1
  // about the edge x = y = 0.5: |c(psi) - (0.5, 0.5)|^2 = 0.01, i.e.
  // 0.06 cos psi - 0.15 sin psi = -0.1525. Offset facets alone find nothing.
  const Touch t = offset.first_touch_on_arc({0.6, 0.25, 0}, Vector3d::UnitX(), Vector3d::UnitY(), 0.3, pi);
  ASSERT_EQ(t.status, TouchStatus::Touch);
  const double amplitude = std::hypot(0.06, 0.15), delta = std::atan2(0.15, 0.06);
  const double psi = std::acos(-0.1525 / amplitude) - delta;
  EXPECT_NEAR(t.parameter, psi, 1e-9);
  EXPECT_LT((t.closest.point - Vector3d(0.5, 0.5, 0)).norm(), 1e-9);
  EXPECT_NEAR((t.center - Vector3d(0.5, 0.5, 0)).norm(), 0.1, 1e-10);
  // The closed form on the x-face's offset facet has no root on this arc.
  const auto& mesh = object->mesh();
  for (std::size_t f = 0; f < mesh.num_triangles(); ++f) {
    if (geometry::unit_normal(mesh, f).x() < 0.99) continue;
    for (const Vector3d& x : offset_facet_circle_points(mesh.corner(f, 0), mesh.corner(f, 1), mesh.corner(f, 2), 0.1,
                                                        {0.6, 0.25, 0}, Vector3d::UnitZ(), {0.6, 0.25, 0}, 0.3))
      EXPECT_LT(x.y(), 0.25) << "only the -Y side root (psi < 0) exists on the x face";
  }
}

TEST_F(UnitBox, TangentArcIsATouch) {
  // c(psi) = (0.9 - 0.3 sin psi, 0.3 cos psi, 0) kisses the offset face
  // x = 0.6 at psi = pi/2 without crossing it.
  const Touch t = offset.first_touch_on_arc({0.9, 0, 0}, Vector3d::UnitY(), -Vector3d::UnitX(), 0.3, pi);
  ASSERT_EQ(t.status, TouchStatus::Touch);
  EXPECT_NEAR(t.parameter, pi / 2, 1e-4);
  EXPECT_NEAR(object->rays().closest_point(t.center).distance, 0.1, 1e-10);
}

TEST(OffsetFacetCirclePoints, PaperEquationFourOnAFacet) {
  // Triangle in x = 1 (normal +x), offset facet in x = 1.1; the plane z = 0
  // cuts it in the segment x = 1.1, y in [-1, 1]; circle of radius 0.5
  // about (1.1, 0, 0): roots (1.1, +-0.5, 0).
  const Vector3d a(1, -1, -1), b(1, 1, -1), c(1, 0, 2);
  auto pts = offset_facet_circle_points(a, b, c, 0.1, {0, 0, 0}, Vector3d::UnitZ(), {1.1, 0, 0}, 0.5);
  ASSERT_EQ(pts.size(), 2u);
  if (pts[0].y() > pts[1].y()) std::swap(pts[0], pts[1]);
  EXPECT_LT((pts[0] - Vector3d(1.1, -0.5, 0)).norm(), 1e-14);
  EXPECT_LT((pts[1] - Vector3d(1.1, 0.5, 0)).norm(), 1e-14);
  // Tangent: a circle of radius 0.5 about (0.6, 0, 0) touches x = 1.1 once.
  pts = offset_facet_circle_points(a, b, c, 0.1, {0, 0, 0}, Vector3d::UnitZ(), {0.6, 0, 0}, 0.5);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_LT((pts[0] - Vector3d(1.1, 0, 0)).norm(), 1e-14);
  // Too small a circle, a facet parallel to the plane, a zero-area facet.
  EXPECT_TRUE(offset_facet_circle_points(a, b, c, 0.1, {0, 0, 0}, Vector3d::UnitZ(), {0.5, 0, 0}, 0.5).empty());
  EXPECT_TRUE(offset_facet_circle_points({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0.1, {0, 0, 0}, Vector3d::UnitZ(),
                                         {0, 0, 0}, 0.5)
                  .empty());
  EXPECT_TRUE(offset_facet_circle_points(a, a, c, 0.1, {0, 0, 0}, Vector3d::UnitZ(), {1.1, 0, 0}, 0.5).empty());
  // Not the original facet shifted afterwards: with R_f = 0.3 the roots move
  // with the offset plane x = 1.3.
  pts = offset_facet_circle_points(a, b, c, 0.3, {0, 0, 0}, Vector3d::UnitZ(), {1.3, 0, 0}, 0.5);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_NEAR(pts[0].x(), 1.3, 1e-14);
}

// A 6 x 10 x 8 cm box and the default human-scale grippers.
struct PaperBox : ::testing::Test {
  std::shared_ptr<const geometry::GraspObject> object =
      test::object_from(inertigrasp::test::centered_box_mesh({0.06, 0.10, 0.08}), "box");
  PlacementFrame frame;  // at the centre, world axes
  GraspOrigin origin;

  Candidate place(GripperKind kind) {
    const GenerationSetup setup(*object, test::gripper_of(kind), {});
    return place_fingertips(setup, frame, origin);
  }
};

TEST_F(PaperBox, TwoFingerThreeContactByHand) {
  // Rf = 0.008, R = 0.022: P1 = (0.03, 0, 0), P1' = (0.038, 0, 0), P2' =
  // (0.038, 0.022, 0), Y_G = -y, X_G = Y x Z = -x, mid = (0.038, 0.011, 0),
  // P3' = (-0.038, 0.011, 0), origin (0, 0.011, 0), opening 0.076.
  const Candidate c = place(GripperKind::TwoFingerThreeContact);
  ASSERT_TRUE(c.grasp) << c.failure;
  const Grasp& g = *c.grasp;
  test::expect_valid_grasp(g, *object, test::gripper_of(GripperKind::TwoFingerThreeContact), "box");
  EXPECT_LT((g.fingertip_centers[0] - Vector3d(0.038, 0, 0)).norm(), 1e-15);
  EXPECT_LT((g.fingertip_centers[1] - Vector3d(0.038, 0.022, 0)).norm(), 1e-15);
  EXPECT_LT((g.fingertip_centers[2] - Vector3d(-0.038, 0.011, 0)).norm(), 1e-12);
  EXPECT_LT((g.contacts[0].position - Vector3d(0.03, 0, 0)).norm(), 1e-15);
  EXPECT_LT((g.contacts[1].position - Vector3d(0.03, 0.022, 0)).norm(), 1e-15);
  EXPECT_LT((g.contacts[2].position - Vector3d(-0.03, 0.011, 0)).norm(), 1e-12);
  EXPECT_LT((g.contacts[0].normal - Vector3d(-1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((g.contacts[2].normal - Vector3d(1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((g.X_OG.linear().col(0) - Vector3d(-1, 0, 0)).norm(), 1e-15);
  EXPECT_LT((g.X_OG.linear().col(1) - Vector3d(0, -1, 0)).norm(), 1e-15);
  EXPECT_LT((g.X_OG.translation() - Vector3d(0, 0.011, 0)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(g.contacts[0].mu, 0.5);
}

TEST_F(PaperBox, ParallelJawByHand) {
  const Candidate c = place(GripperKind::ParallelJaw);
  ASSERT_TRUE(c.grasp) << c.failure;
  test::expect_valid_grasp(*c.grasp, *object, test::gripper_of(GripperKind::ParallelJaw), "box");
  EXPECT_LT((c.grasp->fingertip_centers[0] - Vector3d(0.038, 0, 0)).norm(), 1e-15);
  EXPECT_LT((c.grasp->fingertip_centers[1] - Vector3d(-0.038, 0, 0)).norm(), 1e-12);
  EXPECT_LT(c.grasp->X_OG.translation().norm(), 1e-12);
}

TEST_F(PaperBox, ThreeFingerByHand) {
  // Finger 0 along +x stops at x = 0.038. The finger at 120 deg, d =
  // (-1/2, sqrt3/2), would meet the offset face y = 0.058 at x = -0.0335,
  // beyond the face (|x| > 0.03): it touches the cylinder of radius R_f about
  // the edge e = (-0.03, 0.05) instead, at the larger root of
  // |s d - e| = R_f. A reach of max_opening / 2 = 0.055 starts inside the
  // box: too small a hand.
  GripperDescription g = test::gripper_of(GripperKind::ThreeFinger);
  g.max_opening = 0.2;
  const GenerationSetup setup(*object, g, {});
  const Candidate c = place_fingertips(setup, frame, origin);
  ASSERT_TRUE(c.grasp) << c.failure;
  test::expect_valid_grasp(*c.grasp, *object, g, "box");
  EXPECT_LT((c.grasp->fingertip_centers[0] - Vector3d(0.038, 0, 0)).norm(), 1e-12);
  const Vector3d d(-0.5, std::sqrt(3.0) / 2, 0), e(-0.03, 0.05, 0);
  const double s = d.dot(e) + std::sqrt(d.dot(e) * d.dot(e) - e.squaredNorm() + 0.008 * 0.008);
  EXPECT_LT((c.grasp->fingertip_centers[1] - s * d).norm(), 1e-11);
  EXPECT_LT((c.grasp->contacts[1].position - e).norm(), 1e-9);
  GripperDescription small = test::gripper_of(GripperKind::ThreeFinger);
  small.max_opening = 0.11;
  const GenerationSetup small_setup(*object, small, {});
  EXPECT_EQ(place_fingertips(small_setup, frame, origin).failure, failure::opening_too_large);
}

TEST_F(PaperBox, DegenerateFramesGiveReasons) {
  frame.origin = Vector3d(1, 0, 0);  // outside, looking away
  EXPECT_EQ(place(GripperKind::TwoFingerThreeContact).failure, failure::first_ray_missed);
  EXPECT_EQ(place(GripperKind::ParallelJaw).failure, failure::first_ray_missed);
  EXPECT_EQ(place(GripperKind::ThreeFinger).failure, failure::closing_ray_missed);
}

TEST(Placement, ObjectTooWideForTheOpening) {
  const auto object = test::object_from(inertigrasp::test::centered_box_mesh({0.2, 0.1, 0.1}), "wide box");
  const GenerationSetup setup(*object, test::gripper_of(GripperKind::TwoFingerThreeContact), {});
  const Candidate c = place_fingertips(setup, PlacementFrame{}, GraspOrigin{});
  EXPECT_FALSE(c.grasp);
  EXPECT_EQ(c.failure, failure::opening_too_large);
}

TEST(Placement, OpeningBelowTheMinimum) {
  const auto object = test::object_from(inertigrasp::test::centered_box_mesh({0.01, 0.1, 0.1}), "thin box");
  GripperDescription g = test::gripper_of(GripperKind::ParallelJaw);
  g.min_opening = 0.04;  // the jaws close to 0.01 + 2 * 0.008
  const GenerationSetup setup(*object, g, {});
  EXPECT_EQ(place_fingertips(setup, PlacementFrame{}, GraspOrigin{}).failure, failure::opening_too_small);
}

TEST(Placement, CylinderByHand) {
  // Prism with 720 sides, circumradius 0.03: the double finger's tips lie
  // on the offset circle of radius ~0.038 (the apothem + R_f to 1e-5).
  const double r = 0.03;
  const auto object = test::object_from(inertigrasp::test::prism_mesh(720, r, 0.1), "cylinder");
  const GripperDescription gripper = test::gripper_of(GripperKind::TwoFingerThreeContact);
  const GenerationSetup setup(*object, gripper, {});
  const Candidate c = place_fingertips(setup, PlacementFrame{}, GraspOrigin{});
  ASSERT_TRUE(c.grasp) << c.failure;
  test::expect_valid_grasp(*c.grasp, *object, gripper, "cylinder");
  const double rho = r + 0.008;
  for (const Vector3d& x : c.grasp->fingertip_centers) EXPECT_NEAR(std::hypot(x.x(), x.y()), rho, 1e-4 * rho);
  // P1' and P2' on the circle of radius rho, a chord R apart, so the
  // chord's midpoint is sqrt(rho^2 - R^2/4) from the axis.
  const Vector3d& p1 = c.grasp->fingertip_centers[0];
  EXPECT_NEAR(p1.x(), rho, 1e-5);
  const double half = 0.011, along = std::sqrt(rho * rho - half * half);
  const Vector3d mid = 0.5 * (c.grasp->fingertip_centers[0] + c.grasp->fingertip_centers[1]);
  EXPECT_NEAR(mid.norm(), along, 1e-4 * rho);
  // The closing line is the chord's perpendicular bisector, through the
  // axis: the thumb is diametrically opposite the chord's midpoint.
  EXPECT_NEAR(c.grasp->fingertip_centers[2].normalized().dot(mid.normalized()), -1.0, 1e-9);
}

TEST(Placement, SphereByHand) {
  const double r = 0.04;
  const auto object = test::object_from(test::uv_sphere_mesh(r, 90, 180), "sphere");
  for (GripperKind kind : {GripperKind::TwoFingerThreeContact, GripperKind::ParallelJaw, GripperKind::ThreeFinger}) {
    GripperDescription gripper = test::gripper_of(kind);
    gripper.max_opening = 0.11;
    const GenerationSetup setup(*object, gripper, {});
    PlacementFrame frame;
    frame.axes = Eigen::AngleAxisd(0.3, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Candidate c = place_fingertips(setup, frame, GraspOrigin{});
    ASSERT_TRUE(c.grasp) << to_string(kind) << ": " << c.failure;
    test::expect_valid_grasp(*c.grasp, *object, gripper, std::string("sphere ") + to_string(kind));
    // Every centre on the offset sphere of radius r + R_f (faceting: 1e-3).
    for (const Vector3d& x : c.grasp->fingertip_centers) EXPECT_NEAR(x.norm(), r + 0.008, 1e-3 * r);
    // The contact normals point at the centre.
    for (const wrench::Contact& k : c.grasp->contacts) EXPECT_GT(k.normal.dot(-k.position.normalized()), 1 - 1e-3);
  }
}

// A 10 x 10 x 10 cm block whose top is a shallow V valley along y: the
// pentagon (-1,-1), (1,-1), (1,1), (0,0.9), (-1,1) in (x, z), times 0.05,
// extruded over y in [-0.05, 0.05]. Repair orients it outward.
geometry::TriangleMesh valley_block() {
  const std::vector<Eigen::Vector2d> polygon{{-1, -1}, {1, -1}, {1, 1}, {0, 0.9}, {-1, 1}};
  const std::vector<std::array<geometry::Index, 3>> cap{{3, 4, 0}, {3, 0, 1}, {3, 1, 2}};
  geometry::TriangleMesh m;
  const auto n = static_cast<geometry::Index>(polygon.size());
  for (double y : {-0.05, 0.05})
    for (const Eigen::Vector2d& q : polygon) m.vertices.emplace_back(0.05 * q.x(), y, 0.05 * q.y());
  for (const auto& t : cap) {
    m.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});  // top (y = +0.05) as listed
    m.triangles.push_back({t[0], t[2], t[1]});              // bottom reversed
  }
  for (geometry::Index i = 0; i < n; ++i) {
    const geometry::Index j = (i + 1) % n;
    m.triangles.push_back({j + n, i + n, i});
    m.triangles.push_back({j + n, i, j});
  }
  return m;
}

TEST(Placement, FirstFingertipIsPushedOutOfAConcaveCrease) {
  // A ray up from x0 = -0.4 mm hits the left valley face 0.4 mm from the
  // crease. P1 + R_f n_left is then only 7.92 mm from the right face (the
  // faces' normals differ by 11.4 deg): it penetrates. Pushed out along
  // n_left it touches the right face where d0 + s (n_left . n_right) = R_f,
  // d0 = (P1 - V) . n_right the distance of P1 from the right face's plane.
  const auto object = test::object_from(valley_block(), "valley");
  GripperDescription gripper = test::gripper_of(GripperKind::ParallelJaw);
  gripper.max_opening = 0.2;
  const GenerationSetup setup(*object, gripper, {});
  PlacementFrame frame;
  frame.origin = Vector3d(-0.0004, 0, 0);
  frame.axes << Vector3d::UnitZ(), Vector3d::UnitX(), Vector3d::UnitY();
  const Candidate c = place_fingertips(setup, frame, GraspOrigin{});
  ASSERT_TRUE(c.grasp) << c.failure;
  test::expect_valid_grasp(*c.grasp, *object, gripper, "valley");
  const Vector3d V(0, 0, 0.045), n_left = Vector3d(0.1, 0, 1).normalized(), n_right = Vector3d(-0.1, 0, 1).normalized();
  const Vector3d P1(-0.0004, 0, 0.045 + 0.1 * 0.0004);
  ASSERT_LT((P1 - V).dot(n_right) + 0.008 * n_left.dot(n_right), 0.008) << "the paper's P1' would penetrate";
  const double s = (0.008 - (P1 - V).dot(n_right)) / n_left.dot(n_right);
  EXPECT_GT(s, 0.008);
  EXPECT_LT((c.grasp->fingertip_centers[0] - (P1 + s * n_left)).norm(), 1e-10);
  EXPECT_LT((c.grasp->contacts[0].normal + n_right).norm(), 1e-9) << "the contact is on the right face";
}

TEST(Placement, OptionsAndGripperAreValidated) {
  const auto object = test::object_from(inertigrasp::test::centered_box_mesh({0.05, 0.05, 0.05}), "cube");
  GripperDescription g = test::gripper_of(GripperKind::TwoFingerThreeContact);
  g.fingertip_radius = 0.0;
  EXPECT_THROW(GenerationSetup(*object, g, {}), InputError);
  g = test::gripper_of(GripperKind::TwoFingerThreeContact);
  g.max_opening = NAN;
  EXPECT_THROW(GenerationSetup(*object, g, {}), InputError);
  GeneratorOptions o;
  o.mu = -1.0;
  EXPECT_THROW(GenerationSetup(*object, test::gripper_of(GripperKind::ParallelJaw), o), InputError);
  o = {};
  o.inertia.roll_steps = 0;
  EXPECT_THROW(GenerationSetup(*object, test::gripper_of(GripperKind::ParallelJaw), o), InputError);
  o = {};
  o.surface.approach_cone_half_angle = 2.0;
  EXPECT_THROW(GenerationSetup(*object, test::gripper_of(GripperKind::ParallelJaw), o), InputError);
  EXPECT_THROW(OffsetSurface(object->rays(), -1.0), InputError);
}

}  // namespace
}  // namespace inertigrasp::planner
