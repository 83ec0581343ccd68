// The inertia generator's ablations and its randomised variant
// (InertiaGridOptions center, directions, order, jitter): the defaults are
// the paper's sequence bit for bit, frames centred on the principal-frame
// box pass through it (closed form on an L-shaped prism), random frames are
// orthonormal rotations of candidate k's own stream, the shuffled order is a
// permutation of the same frames, the jittered grid stays within its
// fraction of a step, and a plan with each option does not depend on the
// thread count.
#include "analytic_meshes.hpp"
#include "generator_test_checks.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/generator.hpp>
#include <inertigrasp/planner/plan.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

namespace inertigrasp::planner {
namespace {

using Eigen::Vector3d;

const GraspGenerator& inertia() { return grasp_generator("inertia"); }

// An L of 2 cm arms (6 x 6 cm overall), 3 cm high: CM (2.2, 2.2, 1.5) cm,
// principal-frame box centre (2, 2, 1.5) cm, axis-aligned box centre
// (3, 3, 1.5) cm (analytic_meshes.hpp).
constexpr double kUnit = 0.02, kHeight = 0.03;

struct LPrism : ::testing::Test {
  std::shared_ptr<const geometry::GraspObject> object =
      test::object_from(inertigrasp::test::l_prism_mesh(kUnit, kHeight), "l-prism");
  GripperDescription gripper = test::gripper_of(GripperKind::TwoFingerThreeContact);
  std::uint64_t size = *inertia().size(*object, gripper, {});

  [[nodiscard]] GeneratorOptions with(void (*change)(InertiaGridOptions&), std::uint64_t seed = 0) const {
    GeneratorOptions o;
    o.seed = seed;
    change(o.inertia);
    return o;
  }
};

void expect_same_candidate(const Candidate& a, const Candidate& b, const std::string& where) {
  ASSERT_EQ(a.grasp.has_value(), b.grasp.has_value()) << where;
  EXPECT_EQ(a.failure, b.failure) << where;
  if (!a.grasp) return;
  EXPECT_TRUE(a.grasp->X_OG.matrix() == b.grasp->X_OG.matrix()) << where;
  for (std::size_t j = 0; j < a.grasp->contacts.size(); ++j)
    EXPECT_EQ(a.grasp->contacts[j].position, b.grasp->contacts[j].position) << where;
  EXPECT_EQ(a.grasp->origin.tilt_x, b.grasp->origin.tilt_x) << where;
  EXPECT_EQ(a.grasp->origin.offset, b.grasp->origin.offset) << where;
}

void expect_same_frame(const InertiaFrame& a, const InertiaFrame& b, const std::string& where) {
  EXPECT_EQ(a.origin, b.origin) << where;
  EXPECT_TRUE(a.axes == b.axes) << where;
  EXPECT_EQ(a.record.axis, b.record.axis) << where;
  EXPECT_EQ(a.record.tilt_x, b.record.tilt_x) << where;
  EXPECT_EQ(a.record.tilt_y, b.record.tilt_y) << where;
  EXPECT_EQ(a.record.roll, b.record.roll) << where;
  EXPECT_EQ(a.record.offset, b.record.offset) << where;
}

TEST_F(LPrism, DefaultsSpelledOutAndAnySeedGiveThePapersSequence) {
  GeneratorOptions spelled;
  spelled.inertia.center = InertiaCenter::CenterOfMass;
  spelled.inertia.directions = InertiaDirections::Principal;
  spelled.inertia.order = InertiaOrder::Central;
  spelled.inertia.jitter = 0.0;
  spelled.seed = 12345;  // unused without a randomised option
  const GenerationSetup paper(*object, gripper, {}), same(*object, gripper, spelled);
  EXPECT_EQ(paper.inertia_center(), object->mass().center_of_mass);
  int grasps = 0;
  for (std::uint64_t k = 0; k < size; ++k) {
    const Candidate a = inertia().generate(paper, k);
    expect_same_candidate(a, inertia().generate(same, k), "k=" + std::to_string(k));
    expect_same_frame(inertia_frame(paper, k), inertia_frame(same, k), "k=" + std::to_string(k));
    EXPECT_EQ(paper.inertia_grid_point(k), k);
    grasps += a.grasp.has_value();
    if (HasFailure()) return;
  }
  EXPECT_GT(grasps, 300);
  EXPECT_THROW((void)inertia_frame(paper, size), InputError);
}

TEST_F(LPrism, BoundingBoxFramesPassThroughThePrincipalBoxCentre) {
  const Vector3d cm(1.1 * kUnit, 1.1 * kUnit, 0.5 * kHeight), box_centre(kUnit, kUnit, 0.5 * kHeight);
  ASSERT_LT((object->mass().center_of_mass - cm).norm(), 1e-12);
  const GenerationSetup setup(*object, gripper, with([](InertiaGridOptions& o) { o.center = InertiaCenter::BoundingBox; }));
  EXPECT_LT((setup.inertia_center() - box_centre).norm(), 1e-12);
  const GenerationSetup paper(*object, gripper, {});
  int on_ray = 0;
  for (std::uint64_t k = 0; k < size; ++k) {
    const InertiaFrame f = inertia_frame(setup, k), p = inertia_frame(paper, k);
    const Vector3d axis = object->mass().principal.axes.col(f.record.axis);
    // Only the centre moves: same axes, tilts and offset as the paper's frame.
    EXPECT_TRUE(f.axes == p.axes) << k;
    EXPECT_EQ(f.record.offset, p.record.offset) << k;
    EXPECT_LT((f.origin - (box_centre + f.record.offset * axis)).norm(), 1e-12) << k;
    if (f.record.offset != 0.0) continue;
    // Frames at the centre: sub-algorithm 2's first ray leaves the box centre
    // along the frame's X, so the first contact lies on that ray.
    const Candidate c = inertia().generate(setup, k);
    if (!c.grasp) continue;
    const Vector3d to_contact = c.grasp->contacts[0].position - box_centre;
    EXPECT_LT(to_contact.cross(f.axes.col(0)).norm(), 1e-9) << k;
    EXPECT_GT(to_contact.dot(f.axes.col(0)), 0.0) << k;
    ++on_ray;
    if (HasFailure()) return;
  }
  EXPECT_GE(on_ray, 100);
  // Along (1, 1) / sqrt 2 the CM is 0.2 sqrt 2 unit (5.7 mm) away from the box
  // centre: the ablation really moves the frames there.
  const Vector3d diagonal = Vector3d(1, 1, 0).normalized();
  EXPECT_NEAR(std::abs((paper.inertia_center() - setup.inertia_center()).dot(diagonal)), 0.1 * std::sqrt(2.0) * kUnit,
              1e-12);
}

TEST_F(LPrism, RandomDirectionsAreOrthonormalAndDrawnFromSeedAndK) {
  const auto random = [](InertiaGridOptions& o) { o.directions = InertiaDirections::Random; };
  const GenerationSetup setup(*object, gripper, with(random, 3)), again(*object, gripper, with(random, 3)),
      other_seed(*object, gripper, with(random, 4));
  Vector3d z_sum = Vector3d::Zero();
  for (std::uint64_t k = 0; k < size; ++k) {
    const InertiaFrame f = inertia_frame(setup, k);
    EXPECT_LT((f.axes.transpose() * f.axes - Eigen::Matrix3d::Identity()).norm(), 1e-12) << k;
    EXPECT_NEAR(f.axes.determinant(), 1.0, 1e-12) << k;
    expect_same_frame(f, inertia_frame(again, k), "same seed, k=" + std::to_string(k));
    EXPECT_GT((f.axes - inertia_frame(other_seed, k).axes).norm(), 1e-6) << k;
    if (k > 0) {
      EXPECT_GT((f.axes - inertia_frame(setup, k - 1).axes).norm(), 1e-6) << k;
    }
    // The CM stays; offsets move along the frame's own (random) axis, which
    // is its Z when untilted.
    const Vector3d along = f.origin - object->mass().center_of_mass;
    if (f.record.offset == 0.0) {
      EXPECT_EQ(along.norm(), 0.0) << k;
    }
    if (f.record.tilt_x == 0.0 && f.record.tilt_y == 0.0) {
      EXPECT_NEAR(std::abs(along.dot(f.axes.col(2))), std::abs(f.record.offset), 1e-12) << k;
    }
    z_sum += f.axes.col(2);
    if (HasFailure()) return;
  }
  // A uniform rotation's Z is uniform on the sphere: mean 0, each component
  // with standard deviation 1 / sqrt(3 n) = 0.011 here.
  EXPECT_LT((z_sum / static_cast<double>(size)).cwiseAbs().maxCoeff(), 0.05);
  // Placed grasps are the usual valid grasps.
  int grasps = 0;
  for (std::uint64_t k = 0; k < 300; ++k)
    if (const Candidate c = inertia().generate(setup, k); c.grasp) {
      ++grasps;
      test::expect_valid_grasp(*c.grasp, *object, gripper, "random k=" + std::to_string(k));
    }
  EXPECT_GT(grasps, 30);
}

TEST_F(LPrism, ShuffledOrderIsASeededPermutationOfThePapersFrames) {
  const auto shuffled = [](InertiaGridOptions& o) { o.order = InertiaOrder::Shuffled; };
  const GenerationSetup paper(*object, gripper, {}), setup(*object, gripper, with(shuffled, 5)),
      again(*object, gripper, with(shuffled, 5)), other_seed(*object, gripper, with(shuffled, 6));
  std::vector<std::uint64_t> points, others;
  std::uint64_t fixed = 0;
  for (std::uint64_t k = 0; k < size; ++k) {
    const std::uint64_t g = setup.inertia_grid_point(k);
    points.push_back(g);
    others.push_back(other_seed.inertia_grid_point(k));
    fixed += g == k;
    EXPECT_EQ(again.inertia_grid_point(k), g) << k;
    InertiaFrame f = inertia_frame(setup, k);
    EXPECT_EQ(f.record.sample, k);
    f.record.sample = g;
    expect_same_frame(f, inertia_frame(paper, g), "k=" + std::to_string(k));
    if (k % 97 == 0) {
      Candidate c = inertia().generate(setup, k);
      if (c.grasp) c.grasp->origin.sample = g;
      expect_same_candidate(c, inertia().generate(paper, g), "candidate k=" + std::to_string(k));
    }
    if (HasFailure()) return;
  }
  EXPECT_NE(points, others);
  std::vector<std::uint64_t> sorted = points;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint64_t> identity(size);
  std::iota(identity.begin(), identity.end(), 0);
  EXPECT_EQ(sorted, identity);  // every grid point exactly once
  EXPECT_LT(fixed, 20u);        // a uniform permutation fixes 1 point on average
  // The central frames are spread over the sequence, not first.
  const auto first_central = std::find_if(points.begin(), points.end(), [](std::uint64_t g) { return g < 24; });
  EXPECT_GT(std::distance(points.begin(), first_central), 0);
}

TEST_F(LPrism, JitterMovesTiltsAndOffsetsWithinItsFractionOfAStep) {
  GeneratorOptions zero;
  zero.inertia.jitter = 0.0;
  zero.seed = 9;
  const GenerationSetup paper(*object, gripper, {}), unjittered(*object, gripper, zero);
  const auto jittered = [](InertiaGridOptions& o) { o.jitter = 0.3; };
  const GenerationSetup setup(*object, gripper, with(jittered, 1)), again(*object, gripper, with(jittered, 1)),
      other_seed(*object, gripper, with(jittered, 2));
  const InertiaGridOptions grid;
  int moved_tilts = 0, moved_offsets = 0;
  for (std::uint64_t k = 0; k < size; ++k) {
    const InertiaFrame p = inertia_frame(paper, k), f = inertia_frame(setup, k);
    expect_same_frame(inertia_frame(unjittered, k), p, "jitter 0, k=" + std::to_string(k));
    expect_same_frame(inertia_frame(again, k), f, "same seed, k=" + std::to_string(k));
    EXPECT_EQ(f.record.roll, p.record.roll) << k;
    EXPECT_EQ(f.record.axis, p.record.axis) << k;
    EXPECT_LE(std::abs(f.record.tilt_x - p.record.tilt_x), 0.3 * grid.tilt_step) << k;
    EXPECT_LE(std::abs(f.record.tilt_y - p.record.tilt_y), 0.3 * grid.tilt_step) << k;
    const auto [lo, hi] = paper.axis_extent(p.record.axis);
    EXPECT_LE(std::abs(f.record.offset - p.record.offset), 0.3 * grid.offset_step * (hi - lo) + 1e-15) << k;
    moved_tilts += f.record.tilt_x != p.record.tilt_x && f.record.tilt_y != p.record.tilt_y;
    moved_offsets += f.record.offset != p.record.offset;
    EXPECT_NE(inertia_frame(other_seed, k).record.tilt_x, f.record.tilt_x) << k;
    if (HasFailure()) return;
  }
  EXPECT_EQ(moved_tilts, static_cast<int>(size));
  EXPECT_EQ(moved_offsets, static_cast<int>(size));
}

TEST_F(LPrism, EachOptionPlansTheSameForOneAndTwoThreads) {
  const std::vector<std::pair<std::string, GeneratorOptions>> variants = {
      {"bounding-box", with([](InertiaGridOptions& o) { o.center = InertiaCenter::BoundingBox; })},
      {"random directions", with([](InertiaGridOptions& o) { o.directions = InertiaDirections::Random; }, 7)},
      {"shuffled", with([](InertiaGridOptions& o) { o.order = InertiaOrder::Shuffled; }, 7)},
      {"jitter", with([](InertiaGridOptions& o) { o.jitter = 0.5; }, 7)},
  };
  const Planner planner(object, gripper, {});
  for (const auto& [name, generation] : variants) {
    std::vector<PlanResult> results;
    for (int threads : {1, 2}) {
      PlanOptions options;
      options.generation = generation;
      options.budget = 400;
      options.threads = threads;
      options.record_candidates = true;
      results.push_back(planner.plan(options));
    }
    const PlanResult &one = results[0], &two = results[1];
    EXPECT_EQ(one.stats.candidates, 400u) << name;
    EXPECT_GT(one.stats.force_closure_grasps, 0u) << name;
    EXPECT_EQ(one.stats.force_closure_grasps, two.stats.force_closure_grasps) << name;
    EXPECT_EQ(one.stats.generation_failure_reasons, two.stats.generation_failure_reasons) << name;
    EXPECT_EQ(one.stats.first_force_closure_candidate, two.stats.first_force_closure_candidate) << name;
    ASSERT_EQ(one.grasps.size(), two.grasps.size()) << name;
    for (std::size_t i = 0; i < one.grasps.size(); ++i) {
      EXPECT_EQ(one.grasps[i].candidate, two.grasps[i].candidate) << name << " " << i;
      EXPECT_EQ(one.grasps[i].score, two.grasps[i].score) << name << " " << i;
      EXPECT_TRUE(one.grasps[i].grasp.X_OG.matrix() == two.grasps[i].grasp.X_OG.matrix()) << name << " " << i;
    }
    ASSERT_EQ(one.candidates.size(), two.candidates.size()) << name;
    for (std::size_t i = 0; i < one.candidates.size(); ++i) {
      EXPECT_EQ(one.candidates[i].stage, two.candidates[i].stage) << name << " " << i;
      EXPECT_EQ(one.candidates[i].reason, two.candidates[i].reason) << name << " " << i;
    }
  }
}

TEST_F(LPrism, UnusableValuesAreRefusedNamingTheOption) {
  const auto message = [&](const GeneratorOptions& o) {
    try {
      const GenerationSetup setup(*object, gripper, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  for (double bad : {1.0, -0.1, std::nan("")}) {
    GeneratorOptions o;
    o.inertia.jitter = bad;
    EXPECT_NE(message(o).find("generator option jitter = "), std::string::npos) << bad;
    EXPECT_THROW((void)inertia().size(*object, gripper, o), InputError) << bad;
  }
  GeneratorOptions huge;
  huge.inertia.order = InertiaOrder::Shuffled;
  huge.inertia.tilt_steps = 90;
  huge.inertia.roll_steps = 360;
  EXPECT_NE(message(huge).find("generator option order = shuffled"), std::string::npos) << message(huge);
  huge.inertia.order = InertiaOrder::Central;  // the central order needs no permutation
  EXPECT_EQ(message(huge), "");
}

}  // namespace
}  // namespace inertigrasp::planner
