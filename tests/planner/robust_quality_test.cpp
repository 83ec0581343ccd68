// Quality under uncertainty (planner/robust_quality.hpp): without errors it
// is the grasp's own verdict and epsilon; with friction errors alone its
// force-closure probability is the closed form P(mu (1 + s N) > mu*), mu*
// the grasp's friction threshold found by bisection of the closure test;
// each grasp's estimate is deterministic and independent of the thread
// that computes it; bad options are refused.
#include "analytic_meshes.hpp"
#include "generator_test_checks.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/planner/robust_quality.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace inertigrasp::planner {
namespace {

struct BoxGrasps {
  std::shared_ptr<const geometry::GraspObject> object = test::object_from(
      inertigrasp::test::centered_box_mesh({0.05, 0.07, 0.06}), "box");
  GripperDescription gripper = builtin_gripper("two-finger-three-contact");
  PlanResult plan = [this] {
    PlanOptions options;
    options.threads = 1;
    options.max_grasps = 8;
    return Planner(object, gripper, Environment{}).plan(options);
  }();
  GenerationSetup setup{*object, gripper, GeneratorOptions{}};
  const closure::ForceClosureTest& test = closure::force_closure_test("li-geometric");
  const quality::QualityMetric& epsilon = quality::quality_metric("epsilon-l1/fast");
};

TEST(RobustQuality, WithoutErrorsItIsTheGraspsOwnVerdictAndEpsilon) {
  BoxGrasps box;
  ASSERT_GE(box.plan.grasps.size(), 4u);
  RobustOptions none;
  none.samples = 20;
  none.sigma_translation = none.sigma_rotation = none.sigma_mu = none.sigma_center_of_mass = 0.0;
  for (const PlannedGrasp& g : box.plan.grasps) {
    const RobustQuality r = robust_quality(box.setup, g.grasp, box.test, box.epsilon, box.plan.conventions, nullptr,
                                           none, g.candidate);
    EXPECT_EQ(r.force_closure_probability, 1.0);
    EXPECT_EQ(r.force_closure_standard_error, 0.0);
    EXPECT_EQ(r.placement_failures, 0);
    EXPECT_NEAR(r.expected_epsilon, g.score, 1e-12 * g.score);
    EXPECT_NEAR(r.epsilon_q05, g.score, 1e-12 * g.score);
  }
}

/// The smallest mu at which the grasp's contacts are force closure (the
/// test is monotone in mu: a wider cone contains the narrower one).
double friction_threshold(const Grasp& grasp, const closure::ForceClosureTest& test,
                          const wrench::WrenchConventions& conventions) {
  double lo = 0.0, hi = grasp.contacts.front().mu;
  closure::ClosureOptions options;
  options.conventions = conventions;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    std::vector<wrench::Contact> contacts = grasp.contacts;
    for (auto& c : contacts) c.mu = mid;
    const closure::ClosureResult r = test.test(contacts, options);
    (r.status == closure::ClosureStatus::Decided && r.force_closure ? hi : lo) = mid;
  }
  return hi;
}

TEST(RobustQuality, FrictionErrorsGiveTheClosedFormProbability) {
  BoxGrasps box;
  ASSERT_FALSE(box.plan.grasps.empty());
  RobustOptions friction;
  friction.samples = 4000;
  friction.sigma_translation = friction.sigma_rotation = friction.sigma_center_of_mass = 0.0;
  friction.sigma_mu = 0.5;
  for (const PlannedGrasp& g : box.plan.grasps) {
    const double mu_star = friction_threshold(g.grasp, box.test, box.plan.conventions);
    ASSERT_GT(mu_star, 0.0);  // three contacts are never force closure without friction
    // The grasp placed with mu = 1.5 mu*: P(1.5 mu* (1 + s N) > mu*) = Phi((1 - 1 / 1.5) / s).
    GeneratorOptions placed_with;
    placed_with.mu = 1.5 * mu_star;
    const GenerationSetup setup(*box.object, box.gripper, placed_with);
    const double expected = 0.5 * std::erfc(-((1.0 - 1.0 / 1.5) / friction.sigma_mu) / std::sqrt(2.0));
    const RobustQuality r =
        robust_quality(setup, g.grasp, box.test, box.epsilon, box.plan.conventions, nullptr, friction, g.candidate);
    const double sigma = std::sqrt(expected * (1.0 - expected) / friction.samples);
    EXPECT_NEAR(r.force_closure_probability, expected, 4.0 * sigma) << "grasp " << g.candidate << " mu* " << mu_star;
    EXPECT_NEAR(r.force_closure_standard_error, sigma, 1e-3);
  }
}

TEST(RobustQuality, PoseErrorsLowerTheProbabilityDeterministically) {
  BoxGrasps box;
  ASSERT_FALSE(box.plan.grasps.empty());
  const PlannedGrasp& g = box.plan.grasps.front();
  RobustOptions options;  // the defaults
  const RobustQuality a = robust_quality(box.setup, g.grasp, box.test, box.epsilon, box.plan.conventions, nullptr,
                                         options, g.candidate);
  const RobustQuality b = robust_quality(box.setup, g.grasp, box.test, box.epsilon, box.plan.conventions, nullptr,
                                         options, g.candidate);
  EXPECT_EQ(a.force_closure_probability, b.force_closure_probability);
  EXPECT_EQ(a.expected_epsilon, b.expected_epsilon);
  EXPECT_LE(a.expected_epsilon, g.score);
  EXPECT_LE(a.epsilon_q05, a.expected_epsilon);
  RobustOptions wide = options;
  wide.sigma_translation = 0.03;  // half the box: fingers miss or slide off
  wide.sigma_rotation = 0.5;
  const RobustQuality c = robust_quality(box.setup, g.grasp, box.test, box.epsilon, box.plan.conventions, nullptr,
                                         wide, g.candidate);
  EXPECT_LT(c.force_closure_probability, 1.0);
  EXPECT_LT(c.expected_epsilon, a.expected_epsilon);
  const RobustQuality other = robust_quality(box.setup, g.grasp, box.test, box.epsilon, box.plan.conventions,
                                             nullptr, wide, g.candidate + 1);
  EXPECT_NE(other.expected_epsilon, c.expected_epsilon);  // another stream
}

TEST(RobustQuality, ReportMetricsOfAPlanDoNotDependOnTheThreadCount) {
  BoxGrasps box;
  PlanOptions options;
  options.max_grasps = 6;
  options.report_metrics = {"robust-force-closure", "robust-epsilon", "robust-epsilon-q05"};
  options.robust.samples = 30;
  const Planner planner(box.object, box.gripper, Environment{});
  options.threads = 1;
  const PlanResult one = planner.plan(options);
  options.threads = 2;
  const PlanResult two = planner.plan(options);
  ASSERT_EQ(one.grasps.size(), two.grasps.size());
  ASSERT_FALSE(one.grasps.empty());
  for (std::size_t i = 0; i < one.grasps.size(); ++i) {
    for (const char* id : {"robust-force-closure", "robust-epsilon", "robust-epsilon-q05"}) {
      ASSERT_TRUE(one.grasps[i].metrics.contains(id)) << id;
      EXPECT_EQ(one.grasps[i].metrics.at(id), two.grasps[i].metrics.at(id)) << id;
    }
    const double p = one.grasps[i].metrics.at("robust-force-closure");
    EXPECT_TRUE(p >= 0.0 && p <= 1.0);
    EXPECT_LE(one.grasps[i].metrics.at("robust-epsilon-q05"), one.grasps[i].metrics.at("robust-epsilon"));
  }
}

TEST(RobustQuality, BadOptionsAreRefused) {
  RobustOptions o;
  o.samples = 0;
  EXPECT_THROW(validate(o), InputError);
  o = {};
  o.sigma_rotation = -1.0;
  EXPECT_THROW(validate(o), InputError);
  o = {};
  o.sigma_mu = std::nan("");
  EXPECT_THROW(validate(o), InputError);
  BoxGrasps box;
  PlanOptions options;
  options.report_metrics = {"robust-epsilon"};
  options.robust.samples = 200000;
  EXPECT_THROW((void)Planner(box.object, box.gripper, Environment{}).plan(options), InputError);
  options.report_metrics = {"robust-magic"};
  try {
    (void)Planner(box.object, box.gripper, Environment{}).plan(options);
    FAIL() << "an unknown report metric was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robust-force-closure"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace inertigrasp::planner
