// refine_grasp (planner/refinement.hpp) with scorers whose optimum is known:
// the start frame regenerates an inertia grasp exactly, the optimiser moves
// towards a scorer's preferred side (and the other way for a lower-is-better
// metric), an infeasible neighbourhood keeps the start grasp, exceptions
// from the scorer come through, and bad options are refused.
#include "analytic_meshes.hpp"
#include "generator_test_checks.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/fingertip_placement.hpp>
#include <inertigrasp/planner/refinement.hpp>

#include <gtest/gtest.h>

#include <stdexcept>

namespace inertigrasp::planner {
namespace {

struct RefineBox : ::testing::Test {
  std::shared_ptr<const geometry::GraspObject> object =
      test::object_from(inertigrasp::test::centered_box_mesh({0.06, 0.10, 0.08}), "box");
  GripperDescription gripper = builtin_gripper("two-finger-three-contact");
  GenerationSetup setup{*object, gripper, {}};

  /// Inertia candidate k (must exist).
  Grasp candidate(std::uint64_t k) const {
    Candidate c = find_grasp_generator("inertia")->generate(setup, k);
    if (!c.grasp) throw std::logic_error("candidate " + std::to_string(k) + ": " + std::string(c.failure));
    return *c.grasp;
  }
  /// A tilted, offset candidate (all four parameters non-zero).
  Grasp tilted() const {
    for (std::uint64_t k = 24 * 25 * 2; k < 24 * 25 * 3; ++k) {
      Candidate c = find_grasp_generator("inertia")->generate(setup, k);
      if (c.grasp && c.grasp->origin.tilt_x != 0 && c.grasp->origin.tilt_y != 0 && c.grasp->origin.roll != 0)
        return *c.grasp;
    }
    throw std::logic_error("no tilted candidate");
  }
};

TEST(RefineMethodNames, RoundTripAndRefuseUnknown) {
  for (RefineMethod m : {RefineMethod::Cobyla, RefineMethod::Bobyqa, RefineMethod::Sbplx})
    EXPECT_EQ(parse_refine_method(to_string(m)), m);
  try {
    (void)parse_refine_method("simplex");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cobyla, bobyqa, sbplx"), std::string::npos);
  }
}

TEST(RefineOptionsValidation, RefusesEachBadOption) {
  auto refused = [](auto change) {
    RefineOptions o;
    change(o);
    EXPECT_THROW(validate(o), InputError);
  };
  EXPECT_NO_THROW(validate(RefineOptions{}));
  refused([](RefineOptions& o) { o.max_evaluations = 0; });
  refused([](RefineOptions& o) { o.grasps = 0; });
  refused([](RefineOptions& o) { o.offset_range = -0.1; });
  refused([](RefineOptions& o) { o.tilt_range = std::nan(""); });
  refused([](RefineOptions& o) { o.roll_range = 0.0; });
  refused([](RefineOptions& o) { o.relative_tolerance = 0.0; });
}

TEST_F(RefineBox, StartFrameRegeneratesTheInertiaGraspExactly) {
  for (const Grasp& g : {candidate(0), candidate(5), tilted()}) {
    bool generator_frame = false;
    const PlacementFrame frame = refinement_start_frame(setup, g, &generator_frame);
    EXPECT_TRUE(generator_frame);
    const Candidate again = place_fingertips(setup, perturbed_frame(frame, {}), g.origin);
    ASSERT_TRUE(again.grasp) << again.failure;
    ASSERT_EQ(again.grasp->fingertip_centers.size(), g.fingertip_centers.size());
    for (std::size_t i = 0; i < g.fingertip_centers.size(); ++i)
      EXPECT_LT((again.grasp->fingertip_centers[i] - g.fingertip_centers[i]).norm(), 1e-12);
    EXPECT_LT((again.grasp->X_OG.matrix() - g.X_OG.matrix()).norm(), 1e-12);
  }
  // A grasp of another generator: the frame is read off the grasp.
  Grasp other = candidate(0);
  other.origin.generator = "surface-random";
  bool generator_frame = true;
  const PlacementFrame frame = refinement_start_frame(setup, other, &generator_frame);
  EXPECT_FALSE(generator_frame);
  EXPECT_LT((frame.origin - other.X_OG.translation()).norm(), 1e-15);
  EXPECT_LT((frame.axes.col(2) - other.X_OG.linear().col(2)).norm(), 1e-15);
  EXPECT_LT((frame.axes.col(0) + other.X_OG.linear().col(0)).norm(), 1e-15);
}

TEST_F(RefineBox, StartFrameRegeneratesInertiaGraspsOfEveryGripperKind) {
  for (GripperKind kind : {GripperKind::ParallelJaw, GripperKind::ThreeFinger}) {
    const GripperDescription other = test::gripper_of(kind);
    const GenerationSetup other_setup(*object, other, {});
    int checked = 0;
    for (std::uint64_t k = 0; k < 200; k += 7) {
      const Candidate c = find_grasp_generator("inertia")->generate(other_setup, k);
      if (!c.grasp) continue;
      bool generator_frame = false;
      const PlacementFrame frame = refinement_start_frame(other_setup, *c.grasp, &generator_frame);
      EXPECT_TRUE(generator_frame) << to_string(kind) << " candidate " << k;
      const Candidate again = place_fingertips(other_setup, frame, c.grasp->origin);
      ASSERT_TRUE(again.grasp) << again.failure;
      EXPECT_LT((again.grasp->X_OG.matrix() - c.grasp->X_OG.matrix()).norm(), 1e-12) << to_string(kind) << " " << k;
      ++checked;
    }
    EXPECT_GT(checked, 5) << to_string(kind);
  }
}

TEST_F(RefineBox, PerturbedFrameComposesOffsetAndRotations) {
  const PlacementFrame start = refinement_start_frame(setup, tilted());
  const RefineParameters x{0.01, 0.1, -0.2, 0.3};
  const PlacementFrame f = perturbed_frame(start, x);
  EXPECT_LT((f.origin - (start.origin + 0.01 * start.axes.col(2))).norm(), 1e-15);
  EXPECT_LT((f.axes.transpose() * f.axes - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(f.axes.determinant(), 1.0, 1e-12);
  // Rz(roll) Rx(tilt_x) Ry(tilt_y) applied in the start frame.
  const Eigen::Matrix3d local = start.axes.transpose() * f.axes;
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()) *
                                    Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()))
                                       .toRotationMatrix();
  EXPECT_LT((local - expected).norm(), 1e-12);
}

// Scorer: the height of the grasp centre along the start frame's Z. Higher
// is better: the optimiser moves up (positive offset); as a lower-is-better
// metric it moves down. The box's faces are flat, so every nearby frame
// places a grasp.
TEST_F(RefineBox, MovesTowardsTheScorersOptimumInEitherDirection) {
  const Grasp start = candidate(0);
  const PlacementFrame frame = refinement_start_frame(setup, start);
  const Eigen::Vector3d z = frame.axes.col(2);
  const GraspScorer height = [&](const Grasp& g) -> std::optional<double> { return g.X_OG.translation().dot(z); };
  const double h0 = start.X_OG.translation().dot(z);
  for (RefineMethod method : {RefineMethod::Cobyla, RefineMethod::Bobyqa, RefineMethod::Sbplx}) {
    RefineOptions options;
    options.method = method;
    options.max_evaluations = 80;
    const RefinedGrasp up = refine_grasp(setup, start, h0, true, height, options);
    EXPECT_TRUE(up.report.improved) << to_string(method);
    EXPECT_GT(up.report.quality_after, h0 + 0.5 * options.offset_range * setup.scale()) << to_string(method);
    EXPECT_NEAR(up.report.quality_after, up.grasp.X_OG.translation().dot(z), 1e-15);
    EXPECT_GT(up.report.best.offset, 0.0);
    EXPECT_LE(up.report.evaluations, 80);
    EXPECT_GT(up.report.seconds, 0.0);
    const RefinedGrasp down = refine_grasp(setup, start, h0, false, height, options);
    EXPECT_TRUE(down.report.improved) << to_string(method);
    EXPECT_LT(down.report.quality_after, h0 - 0.5 * options.offset_range * setup.scale()) << to_string(method);
    EXPECT_LT(down.report.best.offset, 0.0);
  }
}

TEST_F(RefineBox, InfeasibleNeighbourhoodKeepsTheStartGrasp) {
  const Grasp start = candidate(0);
  int calls = 0;
  const GraspScorer none = [&](const Grasp&) -> std::optional<double> {
    ++calls;
    return std::nullopt;
  };
  RefineOptions options;
  options.max_evaluations = 25;
  const RefinedGrasp r = refine_grasp(setup, start, 0.25, true, none, options);
  EXPECT_FALSE(r.report.improved);
  EXPECT_EQ(r.report.quality_after, 0.25);
  EXPECT_EQ(r.report.quality_before, 0.25);
  EXPECT_EQ(r.report.infeasible, r.report.evaluations);
  EXPECT_EQ(calls, r.report.evaluations);
  EXPECT_GT(calls, 0);
  EXPECT_TRUE(r.grasp.X_OG.matrix() == start.X_OG.matrix());
  // A scorer that is worse everywhere also keeps the start.
  const GraspScorer worse = [](const Grasp&) -> std::optional<double> { return 0.1; };
  const RefinedGrasp w = refine_grasp(setup, start, 0.25, true, worse, options);
  EXPECT_FALSE(w.report.improved);
  EXPECT_EQ(w.report.quality_after, 0.25);
}

TEST_F(RefineBox, ScorerExceptionsAndBadInputComeThrough) {
  const Grasp start = candidate(0);
  const GraspScorer throwing = [](const Grasp&) -> std::optional<double> { throw InputError("scorer broke"); };
  EXPECT_THROW((void)refine_grasp(setup, start, 0.1, true, throwing, {}), InputError);
  const GraspScorer fine = [](const Grasp&) -> std::optional<double> { return 0.0; };
  EXPECT_THROW((void)refine_grasp(setup, start, std::nan(""), true, fine, {}), InputError);
  EXPECT_THROW((void)refine_grasp(setup, start, 0.1, true, GraspScorer{}, {}), InputError);
  RefineOptions bad;
  bad.max_evaluations = -3;
  EXPECT_THROW((void)refine_grasp(setup, start, 0.1, true, fine, bad), InputError);
}

}  // namespace
}  // namespace inertigrasp::planner
