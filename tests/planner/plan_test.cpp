// The plan() pipeline end to end (planner/plan.hpp): force-closure grasps on
// a box with the seed paper's gripper, identical results for 1 and 2 threads
// and across runs, stop_when_found returning the first N in candidate order,
// an obstacle on the best grasp moving the plan elsewhere (the paper's
// Figs. 3-4), statistics that add up, InputError for unknown ids, and
// refinement never lowering the quality.
#include "analytic_meshes.hpp"
#include "generator_test_checks.hpp"

#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/gripper_body.hpp>
#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/quality/object_context.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

#include <gtest/gtest.h>

#include <algorithm>

namespace inertigrasp::planner {
namespace {

// 6 x 10 x 8 cm box: every face reachable within the paper gripper's 11 cm.
struct PlanBox : ::testing::Test {
  std::shared_ptr<const geometry::GraspObject> object =
      test::object_from(inertigrasp::test::centered_box_mesh({0.06, 0.10, 0.08}), "box");
  GripperDescription gripper = builtin_gripper("two-finger-three-contact");

  PlanResult run(PlanOptions options, const Environment& environment = {}) const {
    return Planner(object, gripper, environment).plan(options);
  }
};

void expect_same_stats(const PlanStats& a, const PlanStats& b) {
  EXPECT_EQ(a.candidates, b.candidates);
  EXPECT_EQ(a.generation_failures, b.generation_failures);
  EXPECT_EQ(a.generation_failure_reasons, b.generation_failure_reasons);
  EXPECT_EQ(a.rejected_reachability, b.rejected_reachability);
  EXPECT_EQ(a.rejected_collision, b.rejected_collision);
  EXPECT_EQ(a.rejected_closure, b.rejected_closure);
  EXPECT_EQ(a.rejected_quality, b.rejected_quality);
  EXPECT_EQ(a.force_closure_grasps, b.force_closure_grasps);
  EXPECT_EQ(a.first_force_closure_candidate, b.first_force_closure_candidate);
  EXPECT_EQ(a.refine_evaluations, b.refine_evaluations);
}

/// Same grasps in the same order, bit for bit.
void expect_same_grasps(const PlanResult& a, const PlanResult& b) {
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_EQ(a.grasps[i].candidate, b.grasps[i].candidate) << i;
    EXPECT_EQ(a.grasps[i].score, b.grasps[i].score) << i;
    EXPECT_EQ(a.grasps[i].metrics, b.grasps[i].metrics) << i;
    EXPECT_TRUE(a.grasps[i].grasp.X_OG.matrix() == b.grasps[i].grasp.X_OG.matrix()) << i;
  }
}

void expect_stats_add_up(const PlanStats& s) {
  EXPECT_EQ(s.candidates, s.generation_failures + s.rejected_reachability + s.rejected_collision +
                              s.rejected_closure + s.rejected_quality + s.force_closure_grasps);
  std::uint64_t reasons = 0;
  for (const auto& [reason, count] : s.generation_failure_reasons) reasons += count;
  EXPECT_EQ(reasons, s.generation_failures);
}

TEST_F(PlanBox, PaperGripperFindsForceClosureGraspsSortedBestFirst) {
  PlanOptions options;
  options.threads = 2;
  const PlanResult result = run(options);
  EXPECT_EQ(result.closure, "li-geometric");
  ASSERT_FALSE(result.grasps.empty());
  EXPECT_EQ(result.grasps.size(), result.stats.force_closure_grasps);
  for (std::size_t i = 0; i < result.grasps.size(); ++i) {
    const PlannedGrasp& g = result.grasps[i];
    test::expect_valid_grasp(g.grasp, *object, gripper, "grasp " + std::to_string(i));
    EXPECT_EQ(g.closure.at("li-geometric"), true);
    EXPECT_EQ(g.metrics.at("epsilon-l1/fast"), g.score);
    EXPECT_GT(g.score, 0.0);  // force closure: the origin strictly inside the GWS
    if (i > 0) {
      EXPECT_GE(result.grasps[i - 1].score, g.score);
    }
  }
  // An independent re-evaluation of the best grasp with the registry's test
  // and metric gives the same decision and value.
  const Grasp& best = result.grasps.front().grasp;
  closure::ClosureOptions closure_options;
  closure_options.conventions = result.conventions;
  const closure::ClosureResult closed =
      closure::find_force_closure_test("lp-margin")->test(best.contacts, closure_options);
  EXPECT_TRUE(closed.force_closure);
  const quality::ObjectContext context = quality::make_object_context(*object, result.conventions);
  const quality::QualityResult q = quality::find_quality_metric("epsilon-l1/fast")
                                       ->evaluate(best.contacts, quality::QualityOptions{result.conventions, &context});
  EXPECT_NEAR(q.value, result.grasps.front().score, 1e-12);
}

TEST_F(PlanBox, OneAndTwoThreadsGiveIdenticalResults) {
  PlanOptions options;
  options.threads = 1;
  const PlanResult one = run(options);
  options.threads = 2;
  const PlanResult two = run(options);
  expect_same_stats(one.stats, two.stats);
  expect_same_grasps(one, two);
}

TEST_F(PlanBox, RandomGeneratorIsDeterministicAcrossRunsAndThreads) {
  PlanOptions options;
  options.generator = "surface-random";
  options.generation.seed = 7;
  options.budget = 600;
  options.threads = 2;
  const PlanResult a = run(options);
  const PlanResult b = run(options);
  options.threads = 1;
  const PlanResult c = run(options);
  ASSERT_FALSE(a.grasps.empty());
  expect_same_stats(a.stats, b.stats);
  expect_same_grasps(a, b);
  expect_same_stats(a.stats, c.stats);
  expect_same_grasps(a, c);
  options.generation.seed = 8;  // a different seed is a different plan
  const PlanResult d = run(options);
  ASSERT_FALSE(d.grasps.empty());
  EXPECT_NE(a.grasps.front().grasp.X_OG.matrix(), d.grasps.front().grasp.X_OG.matrix());
}

TEST_F(PlanBox, StopWhenFoundReturnsTheFirstNInCandidateOrder) {
  PlanOptions all;
  all.threads = 2;
  const PlanResult full = run(all);
  std::vector<std::uint64_t> accepted;
  for (const PlannedGrasp& g : full.grasps) accepted.push_back(g.candidate);
  std::sort(accepted.begin(), accepted.end());
  const std::size_t n = 30;
  ASSERT_GT(accepted.size(), n);
  const std::vector<std::uint64_t> first(accepted.begin(), accepted.begin() + static_cast<std::ptrdiff_t>(n));
  for (int threads : {1, 2}) {
    PlanOptions options;
    options.threads = threads;
    options.max_grasps = n;
    options.stop_when_found = true;
    const PlanResult result = run(options);
    std::vector<std::uint64_t> got;
    for (const PlannedGrasp& g : result.grasps) got.push_back(g.candidate);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, first) << threads << " threads";
    EXPECT_EQ(result.stats.force_closure_grasps, n);
    EXPECT_EQ(result.stats.candidates, first.back() + 1) << "stops right after the N-th";
    expect_stats_add_up(result.stats);
  }
}

TEST_F(PlanBox, ObstacleOnTheBestGraspMovesThePlanToAnotherGrasp) {
  PlanOptions options;
  options.threads = 2;
  const PlanResult free_plan = run(options);
  ASSERT_FALSE(free_plan.grasps.empty());
  const PlannedGrasp& best = free_plan.grasps.front();
  // A box where the best grasp's palm is, a little larger (the paper's
  // Fig. 4: an obstacle in the way of the CM grasp).
  const GripperBody body = gripper_body(gripper, best.grasp);
  Obstacle obstacle;
  obstacle.name = "palm blocker";
  obstacle.mesh = inertigrasp::test::centered_box_mesh(2.0 * body.palm.half_extents + Eigen::Vector3d::Constant(0.004));
  obstacle.X_OB = body.palm.X_OB;
  Environment environment;
  environment.obstacles.push_back(obstacle);
  const PlanResult blocked = run(options, environment);
  ASSERT_FALSE(blocked.grasps.empty());
  EXPECT_NE(blocked.grasps.front().candidate, best.candidate);
  for (const PlannedGrasp& g : blocked.grasps) EXPECT_NE(g.candidate, best.candidate);
  EXPECT_GT(blocked.stats.rejected_collision, free_plan.stats.rejected_collision);
  EXPECT_EQ(blocked.stats.candidates, free_plan.stats.candidates);
  // The new best is no better than the old one (it was a candidate before).
  EXPECT_LE(blocked.grasps.front().score, best.score);
  expect_stats_add_up(blocked.stats);
}

TEST_F(PlanBox, StatsAddUpWithEveryFilterRejecting) {
  PlanOptions options;
  options.threads = 2;
  Environment environment;
  environment.table_height = -0.03;  // the box stands on z = -0.04: grasps from below are cut
  const PlanResult result = run(options, environment);
  expect_stats_add_up(result.stats);
  EXPECT_GT(result.stats.rejected_reachability, 0u);
  EXPECT_GT(result.stats.generation_failures + result.stats.rejected_closure + result.stats.rejected_collision, 0u);
  EXPECT_GT(result.stats.force_closure_grasps, 0u);
  EXPECT_EQ(result.stats.candidates, *find_grasp_generator("inertia")->size(*object, gripper, {}));
  EXPECT_GE(result.stats.planning_seconds, 0.0);
}

TEST_F(PlanBox, UnknownIdsAndBadOptionsThrowInputError) {
  const Planner planner(object, gripper, {});
  auto expect_input_error = [&](PlanOptions options, const std::string& needle) {
    try {
      (void)planner.plan(options);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  PlanOptions o;
  o.generator = "nope-gen";
  expect_input_error(o, "nope-gen");
  o = {};
  o.closure = "nope-closure";
  expect_input_error(o, "nope-closure");
  o = {};
  o.metric = "nope-metric";
  expect_input_error(o, "nope-metric");
  o = {};
  o.report_metrics = {"nope-report"};
  expect_input_error(o, "nope-report");
  o = {};
  o.threads = -1;
  expect_input_error(o, "threads");
  o = {};
  o.refine.enabled = true;
  o.refine.max_evaluations = 0;
  expect_input_error(o, "max_evaluations");
  EXPECT_THROW(Planner(nullptr, gripper, {}), InputError);
}

TEST_F(PlanBox, RefinementNeverLowersTheQualityAndKeepsGraspsFeasible) {
  PlanOptions base;
  base.threads = 2;
  base.max_grasps = 6;
  const PlanResult plain = run(base);
  ASSERT_EQ(plain.grasps.size(), 6u);
  const Planner planner(object, gripper, {});
  int improved = 0;
  for (RefineMethod method : {RefineMethod::Cobyla, RefineMethod::Bobyqa, RefineMethod::Sbplx}) {
    PlanOptions options = base;
    options.refine.enabled = true;
    options.refine.method = method;
    options.refine.grasps = 6;
    options.refine.max_evaluations = 40;
    const PlanResult refined = planner.plan(options);
    ASSERT_EQ(refined.grasps.size(), 6u);
    EXPECT_GT(refined.stats.refine_evaluations, 0u);
    EXPECT_GT(refined.stats.refine_seconds, 0.0);
    // Each start grasp's quality is a lower bound for its refined version,
    // and the refined plan's k-th best is at least the plain plan's.
    for (std::size_t i = 0; i < 6; ++i) {
      const PlannedGrasp& g = refined.grasps[i];
      ASSERT_TRUE(g.refinement) << i;
      EXPECT_EQ(g.refinement->method, method);
      EXPECT_GE(g.refinement->quality_after, g.refinement->quality_before) << to_string(method);
      EXPECT_EQ(g.score, g.refinement->quality_after);
      EXPECT_LE(g.refinement->evaluations, 40);
      EXPECT_GE(g.score, plain.grasps[i].score) << to_string(method) << " rank " << i;
      if (g.refinement->improved) {
        ++improved;
        test::expect_valid_grasp(g.grasp, *object, gripper, std::string(to_string(method)) + " refined");
        EXPECT_TRUE(planner.collision_world().check(gripper_body(gripper, g.grasp)).collision_free());
      }
    }
  }
  EXPECT_GT(improved, 0) << "no method improved any of the six best box grasps";
}

TEST_F(PlanBox, RefinedPlansAreIdenticalForOneAndTwoThreads) {
  PlanOptions options;
  options.max_grasps = 8;
  options.refine.enabled = true;
  options.refine.grasps = 4;
  options.refine.method = RefineMethod::Sbplx;
  options.threads = 1;
  const PlanResult one = run(options);
  options.threads = 2;
  const PlanResult two = run(options);
  expect_same_stats(one.stats, two.stats);
  expect_same_grasps(one, two);
  for (std::size_t i = 0; i < one.grasps.size(); ++i)
    EXPECT_EQ(one.grasps[i].refinement.has_value(), two.grasps[i].refinement.has_value()) << i;
}

}  // namespace
}  // namespace inertigrasp::planner

namespace inertigrasp::planner {
namespace {

// "clearance" (the paper's third criterion) is the distance from the gripper
// body to the table and the obstacles; with only a table far below, it is
// the body's lowest point above the table. Without either it is absent.
TEST_F(PlanBox, ClearanceIsTheGapToTheTable) {
  PlanOptions options;
  options.report_metrics = {"clearance", "cm-distance"};
  options.max_grasps = 20;
  Environment table;
  table.table_height = -0.5;
  const PlanResult with_table = run(options, table);
  ASSERT_FALSE(with_table.grasps.empty());
  for (const PlannedGrasp& g : with_table.grasps) {
    ASSERT_TRUE(g.metrics.contains("clearance"));
    EXPECT_NEAR(g.metrics.at("clearance"), lowest_point_z(gripper_body(gripper, g.grasp)) + 0.5, 1e-9);
    EXPECT_TRUE(g.metrics.contains("cm-distance"));
  }
  const PlanResult free = run(options);
  ASSERT_FALSE(free.grasps.empty());
  for (const PlannedGrasp& g : free.grasps) EXPECT_FALSE(g.metrics.contains("clearance"));
  options.report_metrics = {"no-such-metric"};
  EXPECT_THROW((void)run(options), InputError);
}

}  // namespace
}  // namespace inertigrasp::planner
