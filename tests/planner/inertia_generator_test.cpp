// The inertia generator (seed paper, sub-algorithm 1 + 2): the registry, the
// hand-computed first candidate on a box, the centrality order of the frame
// sequence, every candidate valid for every gripper kind, determinism, bad
// input, and a real YCB mesh.
#include "analytic_meshes.hpp"
#include "generator_test_checks.hpp"
#include "shared_meshes.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/generator.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace inertigrasp::planner {
namespace {

using Eigen::Vector3d;

const GraspGenerator& inertia() {
  const GraspGenerator* g = find_grasp_generator("inertia");
  if (!g) throw std::logic_error("inertia generator not registered");
  return *g;
}

TEST(GeneratorRegistry, ListsTheThreeGenerators) {
  std::vector<std::string_view> ids;
  for (const GraspGenerator* g : grasp_generators()) ids.push_back(g->id());
  EXPECT_EQ(ids, (std::vector<std::string_view>{"inertia", "borst-random", "surface-random"}));
  EXPECT_EQ(find_grasp_generator("nope"), nullptr);
  for (const GraspGenerator* g : grasp_generators()) {
    EXPECT_FALSE(g->summary().empty());
    for (GripperKind kind : {GripperKind::TwoFingerThreeContact, GripperKind::ParallelJaw, GripperKind::ThreeFinger})
      EXPECT_TRUE(g->supports(kind));
  }
}

// 6 x 10 x 8 cm box: principal axes (ascending moments) +y, +z, +x.
struct InertiaBox : ::testing::Test {
  std::shared_ptr<const geometry::GraspObject> object =
      test::object_from(inertigrasp::test::centered_box_mesh({0.06, 0.10, 0.08}), "box");
  GripperDescription gripper = test::gripper_of(GripperKind::TwoFingerThreeContact);
};

TEST_F(InertiaBox, SizeIsTheProductOfTheOptionCounts) {
  EXPECT_EQ(inertia().size(*object, gripper, {}), std::optional<std::uint64_t>(3 * 2 * 4 * 25 * 5));
  GeneratorOptions o;
  o.inertia.both_z_signs = false;
  o.inertia.tilt_steps = 0;
  o.inertia.roll_steps = 2;
  o.inertia.offset_steps = 1;
  EXPECT_EQ(inertia().size(*object, gripper, o), std::optional<std::uint64_t>(3 * 1 * 2 * 1 * 3));
  o.inertia.roll_steps = 0;
  EXPECT_THROW((void)inertia().size(*object, gripper, o), InputError);
}

TEST_F(InertiaBox, FirstCandidateByHand) {
  // Candidate 0: Z = +y (the long axis), X = +z, Y = Z x X = +x, at the CM.
  // P1 = (0, 0, 0.04), P1' = (0, 0, 0.048); the second tip swings from +z
  // over +x and lands at P2' = (0.022, 0, 0.048); Y_G = -x, X_G = Y_G x Z =
  // -z; the thumb closes up from below onto P3' = (0.011, 0, -0.048);
  // origin = (0.011, 0, 0); opening 0.096 < 0.11.
  const Candidate c = inertia().generate(*object, gripper, {}, 0);
  ASSERT_TRUE(c.grasp) << c.failure;
  const Grasp& g = *c.grasp;
  test::expect_valid_grasp(g, *object, gripper, "candidate 0");
  EXPECT_LT((g.fingertip_centers[0] - Vector3d(0, 0, 0.048)).norm(), 1e-15);
  EXPECT_LT((g.fingertip_centers[1] - Vector3d(0.022, 0, 0.048)).norm(), 1e-15);
  EXPECT_LT((g.fingertip_centers[2] - Vector3d(0.011, 0, -0.048)).norm(), 1e-12);
  EXPECT_LT((g.X_OG.linear().col(0) - Vector3d(0, 0, -1)).norm(), 1e-15);
  EXPECT_LT((g.X_OG.linear().col(1) - Vector3d(-1, 0, 0)).norm(), 1e-15);
  EXPECT_LT((g.X_OG.linear().col(2) - Vector3d(0, 1, 0)).norm(), 1e-15);
  EXPECT_LT((g.X_OG.translation() - Vector3d(0.011, 0, 0)).norm(), 1e-12);
  EXPECT_EQ(g.origin.generator, "inertia");
  EXPECT_EQ(g.origin.sample, 0u);
  EXPECT_EQ(g.origin.axis, 0);
  EXPECT_EQ(g.origin.offset, 0.0);
  EXPECT_EQ(g.origin.tilt_x, 0.0);
  EXPECT_EQ(g.origin.roll, 0.0);
}

TEST_F(InertiaBox, MostCentralCandidatesComeFirst) {
  const GenerationSetup setup(*object, gripper, {});
  const double step = std::numbers::pi / 12;
  auto origin_of = [&](std::uint64_t k) {
    // The frame parameters are recorded also when placement fails, so ask a
    // gripper wide enough to always succeed on the box's faces.
    return inertia().generate(setup, k);
  };
  std::map<int, int> axis_count;
  for (std::uint64_t k = 0; k < 24; ++k) {
    const Candidate c = origin_of(k);
    if (!c.grasp) continue;
    EXPECT_EQ(c.grasp->origin.offset, 0.0) << k;
    EXPECT_EQ(c.grasp->origin.tilt_x, 0.0) << k;
    EXPECT_EQ(c.grasp->origin.tilt_y, 0.0) << k;
    EXPECT_NEAR(c.grasp->origin.roll, (k % 4) * std::numbers::pi / 2, 1e-15) << k;
    EXPECT_EQ(c.grasp->origin.axis, static_cast<int>(k / 8)) << k;
    ++axis_count[c.grasp->origin.axis];
  }
  EXPECT_GE(axis_count[0], 4);  // the long axis as Z: all its frames close across x or z
  // Rank 1 of the tilt order is (-1, 0): a tilt of -15 deg about X.
  for (std::uint64_t k = 24; k < 48; ++k) {
    const Candidate c = origin_of(k);
    if (!c.grasp) continue;
    EXPECT_NEAR(c.grasp->origin.tilt_x, -step, 1e-15) << k;
    EXPECT_EQ(c.grasp->origin.tilt_y, 0.0) << k;
  }
  // Offsets: 0 for k < 600, then +0.15 and -0.15 of the extent along the axis.
  const std::uint64_t per_offset = 24 * 25;
  for (std::uint64_t k : {per_offset, 2 * per_offset, 3 * per_offset}) {
    const Candidate c = origin_of(k);
    ASSERT_TRUE(c.grasp) << k << ": " << c.failure;
    const double expected = (k == per_offset ? 0.15 : k == 2 * per_offset ? -0.15 : 0.30) * 0.10;
    EXPECT_NEAR(c.grasp->origin.offset, expected, 1e-15) << k;
  }
  EXPECT_THROW((void)inertia().generate(setup, 3000), InputError);
}

TEST_F(InertiaBox, EveryCandidateIsValidForEveryGripper) {
  for (GripperKind kind : {GripperKind::TwoFingerThreeContact, GripperKind::ParallelJaw, GripperKind::ThreeFinger}) {
    GripperDescription g = test::gripper_of(kind);
    if (kind == GripperKind::ThreeFinger) g.max_opening = 0.2;
    const GenerationSetup setup(*object, g, {});
    std::map<std::string_view, int> failures;
    int successes = 0;
    for (std::uint64_t k = 0; k < 3000; ++k) {
      const Candidate c = inertia().generate(setup, k);
      if (!c.grasp) {
        EXPECT_FALSE(c.failure.empty());
        ++failures[c.failure];
        continue;
      }
      EXPECT_TRUE(c.failure.empty());
      ++successes;
      test::expect_valid_grasp(*c.grasp, *object, g, std::string(to_string(kind)) + " k=" + std::to_string(k));
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(successes, 1000) << to_string(kind);
    for (const auto& [why, n] : failures) std::cout << to_string(kind) << ": " << n << " x " << why << "\n";
  }
}

TEST_F(InertiaBox, DeterministicInAnyOrder) {
  const GenerationSetup setup(*object, gripper, {});
  std::vector<Candidate> forward;
  for (std::uint64_t k = 0; k < 300; ++k) forward.push_back(inertia().generate(setup, k * 10));
  for (std::uint64_t i = 300; i-- > 0;) {
    const Candidate c = inertia().generate(setup, i * 10);
    ASSERT_EQ(c.grasp.has_value(), forward[i].grasp.has_value());
    EXPECT_EQ(c.failure, forward[i].failure);
    if (!c.grasp) continue;
    EXPECT_EQ(c.grasp->X_OG.matrix(), forward[i].grasp->X_OG.matrix());
    for (std::size_t j = 0; j < 3; ++j)
      EXPECT_EQ(c.grasp->contacts[j].position, forward[i].grasp->contacts[j].position);
  }
  // The convenience overload builds its own setup and agrees.
  const Candidate c = inertia().generate(*object, gripper, {}, 70);
  ASSERT_EQ(c.grasp.has_value(), forward[7].grasp.has_value());
  if (c.grasp) {
    EXPECT_EQ(c.grasp->X_OG.matrix(), forward[7].grasp->X_OG.matrix());
  }
}

TEST_F(InertiaBox, TooBigForTheHand) {
  GripperDescription small = gripper;
  small.max_opening = 0.05;  // the untilted frames at the CM close across >= 6 cm + 2 R_f
  const GenerationSetup setup(*object, small, {});
  for (std::uint64_t k = 0; k < 24; ++k) {
    const Candidate c = inertia().generate(setup, k);
    EXPECT_FALSE(c.grasp) << k;
    EXPECT_EQ(c.failure, failure::opening_too_large) << k;
  }
  // (Tilted and shifted frames can still find a short chord across a corner.)
  EXPECT_EQ(inertia().generate(setup, 0).failure, failure::opening_too_large);
}

TEST(InertiaGenerator, MustardBottleGraspsNearTheCentreFirst) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "ycb_006_mustard_bottle_google16k.obj");
  const auto object = geometry::GraspObject::load(path);
  const GripperDescription gripper = test::gripper_of(GripperKind::TwoFingerThreeContact);
  const GenerationSetup setup(*object, gripper, {});
  const Vector3d cm = object->mass().center_of_mass;
  int successes = 0;
  double first_distance = -1.0;
  for (std::uint64_t k = 0; k < 600; ++k) {
    const Candidate c = inertia().generate(setup, k);
    if (!c.grasp) continue;
    ++successes;
    test::expect_valid_grasp(*c.grasp, *object, gripper, "mustard k=" + std::to_string(k));
    if (first_distance < 0) first_distance = (c.grasp->X_OG.translation() - cm).norm();
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(successes, 50);
  // The first grasp is centred near the CM (within the fingertip geometry).
  EXPECT_GE(first_distance, 0.0);
  EXPECT_LT(first_distance, 0.03);
}

}  // namespace
}  // namespace inertigrasp::planner
