// The early link test (GeneratorOptions::early_link_rejection, generator.hpp
// EarlyReject): the hook sees exactly the fingertip centres and Z_G of the
// finished grasp (bit for bit, so plan()'s link capsule is the one
// gripper_body() builds), a hook verdict stops the candidate with its
// origin, and plan() with the option finds the same grasps in the same
// order, with candidates moving only from "generation" to "collision"; with
// a table or the FCL backend the option changes nothing.
#include "analytic_meshes.hpp"
#include "generator_test_checks.hpp"

#include <inertigrasp/planner/collision.hpp>
#include <inertigrasp/planner/generator.hpp>
#include <inertigrasp/planner/gripper_body.hpp>
#include <inertigrasp/planner/plan.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace inertigrasp::planner {
namespace {

// An elongated box (12 x 4 x 3 cm): tilted frames put the first finger's
// link through the object, so early rejections occur.
std::shared_ptr<const geometry::GraspObject> bar() {
  return test::object_from(inertigrasp::test::centered_box_mesh({0.12, 0.04, 0.03}), "bar");
}

struct Seen {
  std::size_t finger;
  Eigen::Vector3d center, z;
};

TEST(EarlyReject, HookSeesTheFinishedGraspsCentresAndAxisAndChangesNothingWhenUndecided) {
  const auto object = bar();
  const GripperDescription gripper = builtin_gripper("two-finger-three-contact");
  const GenerationSetup setup(*object, gripper, GeneratorOptions{});
  const GraspGenerator& inertia = *find_grasp_generator("inertia");
  const std::uint64_t n = *inertia.size(*object, gripper, setup.options());
  int checked = 0;
  for (std::uint64_t k = 0; k < n; k += 7) {
    std::vector<Seen> seen;
    const EarlyReject watch = [&](std::size_t finger, const Eigen::Vector3d& c, const Eigen::Vector3d& z) {
      seen.push_back({finger, c, z});
      return EarlyVerdict::None;
    };
    const Candidate plain = inertia.generate(setup, k);
    const Candidate hooked = inertia.generate(setup, k, watch);
    EXPECT_EQ(hooked.early, EarlyVerdict::None);
    EXPECT_EQ(plain.failure, hooked.failure) << k;
    ASSERT_EQ(plain.grasp.has_value(), hooked.grasp.has_value()) << k;
    if (!plain.grasp) continue;
    EXPECT_TRUE(plain.grasp->X_OG.matrix() == hooked.grasp->X_OG.matrix()) << k;
    // Two fingers known before the thumb: the double finger's two centres.
    ASSERT_EQ(seen.size(), 2u) << k;
    const Eigen::Vector3d z_G = plain.grasp->X_OG.linear().col(2);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(seen[i].finger, i);
      EXPECT_TRUE(seen[i].center == plain.grasp->fingertip_centers[i]) << k << " finger " << i;
      EXPECT_TRUE(seen[i].z == z_G) << k;
      // So the link capsule built from them is gripper_body()'s, bit for bit.
      const Capsule link{seen[i].center, seen[i].center + gripper.finger_length * seen[i].z, gripper.finger_radius};
      const GripperBody body = gripper_body(gripper, *plain.grasp);
      const Capsule& body_link = body.links[i];
      EXPECT_TRUE(link.a == body_link.a && link.b == body_link.b && link.radius == body_link.radius) << k;
    }
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(EarlyReject, AVerdictStopsTheCandidateWithItsOrigin) {
  const auto object = bar();
  const GripperDescription gripper = builtin_gripper("two-finger-three-contact");
  const GenerationSetup setup(*object, gripper, GeneratorOptions{});
  const GraspGenerator& inertia = *find_grasp_generator("inertia");
  const EarlyReject reject_first = [](std::size_t finger, const Eigen::Vector3d&, const Eigen::Vector3d&) {
    return finger == 0 ? EarlyVerdict::Collision : EarlyVerdict::None;
  };
  int stopped = 0;
  for (std::uint64_t k = 0; k < 200; ++k) {
    const Candidate plain = inertia.generate(setup, k);
    const Candidate hooked = inertia.generate(setup, k, reject_first);
    if (plain.failure == failure::first_ray_missed || plain.failure == failure::penetrates) {
      // Failed before the first centre was fixed: the hook is never asked.
      // (penetrates can also come from the finished grasp's check.)
      if (plain.failure == failure::first_ray_missed) {
        EXPECT_EQ(hooked.early, EarlyVerdict::None) << k;
        EXPECT_EQ(hooked.failure, plain.failure) << k;
      }
      continue;
    }
    ASSERT_EQ(hooked.early, EarlyVerdict::Collision) << k << " " << plain.failure;
    EXPECT_FALSE(hooked.grasp.has_value());
    EXPECT_TRUE(hooked.failure.empty());
    ASSERT_TRUE(hooked.early_origin.has_value());
    EXPECT_EQ(hooked.early_origin->sample, k);
    EXPECT_EQ(hooked.early_origin->generator, "inertia");
    if (plain.grasp) {
      EXPECT_EQ(hooked.early_origin->roll, plain.grasp->origin.roll);
    }
    ++stopped;
  }
  EXPECT_GT(stopped, 50);
}

PlanResult plan_bar(bool early, const Environment& environment = {}, CollisionBackend backend =
                                                                         CollisionBackend::EmbreeSpheres) {
  PlanOptions options;
  options.threads = 1;
  options.record_candidates = true;
  options.generation.early_link_rejection = early;
  options.collision.backend = backend;
  return plan(bar(), builtin_gripper("two-finger-three-contact"), environment, options);
}

TEST(EarlyReject, PlanFindsTheSameGraspsAndOnlyMovesGenerationFailuresToCollision) {
  const PlanResult off = plan_bar(false), on = plan_bar(true);
  ASSERT_FALSE(off.grasps.empty());
  ASSERT_EQ(off.grasps.size(), on.grasps.size());
  for (std::size_t i = 0; i < off.grasps.size(); ++i) {
    EXPECT_EQ(off.grasps[i].candidate, on.grasps[i].candidate);
    EXPECT_EQ(off.grasps[i].score, on.grasps[i].score);
    EXPECT_TRUE(off.grasps[i].grasp.X_OG.matrix() == on.grasps[i].grasp.X_OG.matrix());
  }
  const PlanStats &a = off.stats, &b = on.stats;
  EXPECT_EQ(a.candidates, b.candidates);
  EXPECT_EQ(a.rejected_reachability, b.rejected_reachability);
  EXPECT_EQ(a.rejected_closure, b.rejected_closure);
  EXPECT_EQ(a.rejected_quality, b.rejected_quality);
  EXPECT_EQ(a.force_closure_grasps, b.force_closure_grasps);
  EXPECT_EQ(a.generation_failures + a.rejected_collision, b.generation_failures + b.rejected_collision);
  EXPECT_GT(a.rejected_collision, 0u);
  ASSERT_EQ(off.candidates.size(), on.candidates.size());
  int moved = 0;
  for (std::size_t i = 0; i < off.candidates.size(); ++i) {
    const CandidateRecord &x = off.candidates[i], &y = on.candidates[i];
    ASSERT_EQ(x.index, y.index);
    if (x.stage == y.stage) continue;
    ++moved;
    // The only change allowed: a contact search that failed after a link
    // that already hits the object.
    EXPECT_EQ(x.stage, CandidateStage::Generation) << x.index;
    EXPECT_EQ(y.stage, CandidateStage::Collision) << x.index;
    EXPECT_NE(x.reason, failure::first_ray_missed) << x.index;
  }
  // The bar has such candidates: the hook did run (and decided).
  EXPECT_GT(moved, 0);
  // Every early rejection is recorded with its origin, like a late one.
  for (const CandidateRecord& y : on.candidates)
    if (y.stage == CandidateStage::Collision) {
      ASSERT_TRUE(y.origin.has_value()) << y.index;
      EXPECT_EQ(y.origin->sample, y.index);
    }
}

TEST(EarlyReject, NoEffectWithATableOrTheFclBackend) {
  Environment table;
  table.table_height = -0.5;  // far below: the table rejects nothing, but reachability depends on it
  for (const auto& [environment, backend] :
       {std::pair{table, CollisionBackend::EmbreeSpheres}, std::pair{Environment{}, CollisionBackend::Fcl}}) {
    const PlanResult off = plan_bar(false, environment, backend), on = plan_bar(true, environment, backend);
    EXPECT_EQ(off.stats.generation_failures, on.stats.generation_failures);
    EXPECT_EQ(off.stats.generation_failure_reasons, on.stats.generation_failure_reasons);
    EXPECT_EQ(off.stats.rejected_collision, on.stats.rejected_collision);
    EXPECT_EQ(off.grasps.size(), on.grasps.size());
  }
}

}  // namespace
}  // namespace inertigrasp::planner
