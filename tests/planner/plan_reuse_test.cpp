// A Planner reused with changing options (plan.cpp keeps the per-object
// preprocessing of the last option set: rho, the quality ObjectContext, the
// GenerationSetup) gives bit for bit the results of a fresh Planner per
// call, and stop-when-found runs (whose chunks plan.cpp sizes by the yield
// so far) give the same grasps and counts for one and two threads.
#include "analytic_meshes.hpp"
#include "generator_test_checks.hpp"

#include <inertigrasp/planner/plan.hpp>

#include <gtest/gtest.h>

namespace inertigrasp::planner {
namespace {

void expect_same(const PlanResult& a, const PlanResult& b, const char* what) {
  EXPECT_EQ(a.stats.candidates, b.stats.candidates) << what;
  EXPECT_EQ(a.stats.force_closure_grasps, b.stats.force_closure_grasps) << what;
  EXPECT_EQ(a.stats.rejected_collision, b.stats.rejected_collision) << what;
  EXPECT_EQ(a.stats.generation_failures, b.stats.generation_failures) << what;
  EXPECT_EQ(a.conventions.rho.value, b.conventions.rho.value) << what;
  ASSERT_EQ(a.grasps.size(), b.grasps.size()) << what;
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_EQ(a.grasps[i].candidate, b.grasps[i].candidate) << what << " " << i;
    EXPECT_EQ(a.grasps[i].score, b.grasps[i].score) << what << " " << i;
    EXPECT_TRUE(a.grasps[i].grasp.X_OG.isApprox(b.grasps[i].grasp.X_OG, 0.0)) << what << " " << i;
  }
}

TEST(PlanReuse, ChangedOptionsGiveTheResultsOfAFreshPlanner) {
  const auto object = test::object_from(inertigrasp::test::centered_box_mesh({0.06, 0.10, 0.08}), "box");
  const GripperDescription gripper = builtin_gripper("two-finger-three-contact");
  PlanOptions a;
  a.threads = 1;
  a.max_grasps = 6;
  a.stop_when_found = true;
  PlanOptions b = a;  // every input of the cached preprocessing changed
  b.rho_policy = wrench::TorqueScalePolicy::Gyration;
  b.cone.edges = 6;
  b.generation.inertia.tilt_steps = 1;
  b.generation.inertia.roll_steps = 3;
  b.generation.mu = 0.3;
  b.metric = "tws-ellipsoid";  // reads the ObjectContext's moment, which depends on rho
  PlanOptions c = a;
  c.rho = 0.05;

  const Planner reused(object, gripper, Environment{});
  const PlanResult ra = reused.plan(a), rb = reused.plan(b), rc = reused.plan(c), ra_again = reused.plan(a);
  ASSERT_GT(ra.grasps.size(), 0u);
  ASSERT_GT(rb.grasps.size(), 0u);
  EXPECT_NE(ra.conventions.rho.value, rb.conventions.rho.value);  // the options really differ
  EXPECT_EQ(rc.conventions.rho.value, 0.05);
  expect_same(ra, Planner(object, gripper, Environment{}).plan(a), "a");
  expect_same(rb, Planner(object, gripper, Environment{}).plan(b), "b");
  expect_same(rc, Planner(object, gripper, Environment{}).plan(c), "c");
  expect_same(ra_again, ra, "a again");
}

TEST(PlanReuse, StopWhenFoundIsThreadInvariant) {
  const auto object = test::object_from(inertigrasp::test::prism_mesh(24, 0.03, 0.09, 3), "cylinder");
  const Planner planner(object, builtin_gripper("two-finger-three-contact"), Environment{});
  for (const std::size_t wanted : {1u, 5u, 17u, 40u}) {
    PlanOptions one;
    one.max_grasps = wanted;
    one.stop_when_found = true;
    one.threads = 1;
    PlanOptions two = one;
    two.threads = 2;
    const PlanResult r1 = planner.plan(one), r2 = planner.plan(two);
    expect_same(r1, r2, ("wanted " + std::to_string(wanted)).c_str());
    EXPECT_LE(r1.grasps.size(), wanted);
  }
}

}  // namespace
}  // namespace inertigrasp::planner
