// Determinism and thread safety (docs/reliability.md). plan.hpp promises that candidate
// k is a pure function of (object, gripper, options, k) and that a Planner
// and a GraspObject are immutable, so:
// - the same seed gives bit-identical plans (poses, contacts, scores, every
//   reported metric and closure decision, the statistics) on 1 and 2 threads
//   and across two runs, for every registered generator and every built-in
//   gripper;
// - plan() called from 4 std::threads at once on ONE Planner, or on 4
//   Planners sharing ONE GraspObject, returns what sequential calls return;
// - every registered force-closure test and quality metric, called from 4
//   threads on the same registry instance with the same contacts, decides
//   and scores exactly as sequential calls do.
// tests/planner/plan_test.cpp covers the box with the default generator and
// gripper on 1 vs 2 threads; this covers the generator x gripper product, a
// rotated object (no axis-aligned shortcuts) and concurrency from outside.
// The helper "sanitize" runs this under TSan.
#include "analytic_meshes.hpp"
#include "shared_meshes.hpp"

#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/generator.hpp>
#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/quality/object_context.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace inertigrasp::planner {
namespace {

constexpr int kThreads = 4;

// A 5 x 9 x 7 cm box (three distinct principal moments) under a fixed
// random rigid motion, so the principal frame is not the file frame.
std::shared_ptr<const geometry::GraspObject> rotated_box() {
  std::mt19937_64 rng(8);
  const Eigen::Isometry3d X = test::random_rigid_transform(rng, 0.05);
  return geometry::GraspObject::from_mesh(test::transformed(test::centered_box_mesh({0.05, 0.09, 0.07}), X), {},
                                          "rotated box");
}

PlanOptions options_for(const std::string& generator, int threads) {
  PlanOptions o;
  o.generator = generator;
  o.generation.seed = 12345;
  o.budget = generator == "inertia" ? 600 : 300;  // the 600 most central inertia frames; 300 random
  o.max_grasps = 0;                             // keep every accepted grasp
  o.report_metrics = {"epsilon-linf", "gm-isotropy"};
  o.threads = threads;
  return o;
}

/// Everything a plan says, compared bit for bit (doubles with ==).
void expect_identical(const PlanResult& a, const PlanResult& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.generator, b.generator);
  EXPECT_EQ(a.closure, b.closure);
  EXPECT_EQ(a.metric, b.metric);
  EXPECT_EQ(a.conventions.rho.value, b.conventions.rho.value);
  const PlanStats &s = a.stats, &t = b.stats;
  EXPECT_EQ(s.candidates, t.candidates);
  EXPECT_EQ(s.generation_failures, t.generation_failures);
  EXPECT_EQ(s.generation_failure_reasons, t.generation_failure_reasons);
  EXPECT_EQ(s.rejected_reachability, t.rejected_reachability);
  EXPECT_EQ(s.rejected_collision, t.rejected_collision);
  EXPECT_EQ(s.rejected_closure, t.rejected_closure);
  EXPECT_EQ(s.rejected_quality, t.rejected_quality);
  EXPECT_EQ(s.force_closure_grasps, t.force_closure_grasps);
  EXPECT_EQ(s.first_force_closure_candidate, t.first_force_closure_candidate);
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    const PlannedGrasp &g = a.grasps[i], &h = b.grasps[i];
    EXPECT_EQ(g.candidate, h.candidate) << "grasp " << i;
    EXPECT_EQ(g.score, h.score) << "grasp " << i;
    EXPECT_EQ(g.metrics, h.metrics) << "grasp " << i;
    EXPECT_EQ(g.closure, h.closure) << "grasp " << i;
    EXPECT_TRUE(g.grasp.X_OG.matrix() == h.grasp.X_OG.matrix()) << "grasp " << i;
    ASSERT_EQ(g.grasp.contacts.size(), h.grasp.contacts.size()) << "grasp " << i;
    for (std::size_t c = 0; c < g.grasp.contacts.size(); ++c) {
      EXPECT_TRUE(g.grasp.contacts[c].position == h.grasp.contacts[c].position) << "grasp " << i << " contact " << c;
      EXPECT_TRUE(g.grasp.contacts[c].normal == h.grasp.contacts[c].normal) << "grasp " << i << " contact " << c;
      EXPECT_EQ(g.grasp.contacts[c].mu, h.grasp.contacts[c].mu);
      EXPECT_TRUE(g.grasp.fingertip_centers[c] == h.grasp.fingertip_centers[c]) << "grasp " << i;
    }
  }
}

struct Determinism : ::testing::Test {
  std::shared_ptr<const geometry::GraspObject> object = rotated_box();
};

TEST_F(Determinism, EveryGeneratorAndGripperGivesTheSamePlanOnOneAndTwoThreadsAndAcrossRuns) {
  std::size_t plans_with_grasps = 0;
  for (const std::string& gripper_name : builtin_gripper_names()) {
    const Planner planner(object, builtin_gripper(gripper_name), {});
    for (const GraspGenerator* generator : grasp_generators()) {
      const std::string id(generator->id());
      const std::string what = gripper_name + " / " + id;
      const PlanResult one = planner.plan(options_for(id, 1));
      const PlanResult two = planner.plan(options_for(id, 2));
      const PlanResult again = Planner(object, builtin_gripper(gripper_name), {}).plan(options_for(id, 2));
      expect_identical(one, two, what + ": 1 vs 2 threads");
      expect_identical(two, again, what + ": two runs");
      if (!one.grasps.empty()) ++plans_with_grasps;
      EXPECT_GT(one.stats.candidates, 0u) << what;
    }
  }
  // A test of identical empty plans could not fail: most combinations must
  // find grasps on a hand-sized box.
  EXPECT_GE(plans_with_grasps, 2 * builtin_gripper_names().size()) << "too few plans found grasps";
}

TEST_F(Determinism, ADifferentSeedGivesADifferentRandomPlan) {
  const Planner planner(object, builtin_gripper("two-finger-three-contact"), {});
  PlanOptions a = options_for("borst-random", 2);
  PlanOptions b = a;
  b.generation.seed = a.generation.seed + 1;
  const PlanResult x = planner.plan(a), y = planner.plan(b);
  ASSERT_FALSE(x.grasps.empty());
  ASSERT_FALSE(y.grasps.empty());
  EXPECT_FALSE(x.grasps.front().grasp.X_OG.matrix() == y.grasps.front().grasp.X_OG.matrix());
}

/// Runs `work(i)` for i in [0, kThreads) on kThreads std::threads at once.
template <typename Work>
void on_threads(Work work) {
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i) threads.emplace_back([&work, i] { work(i); });
  for (std::thread& t : threads) t.join();
}

TEST_F(Determinism, ConcurrentPlanCallsOnOnePlannerMatchSequentialCalls) {
  const Planner planner(object, builtin_gripper("two-finger-three-contact"), {});
  const std::vector<std::string> generators = {"inertia", "borst-random", "surface-random", "inertia"};
  std::vector<PlanResult> sequential, concurrent(kThreads);
  // Each thread also lets plan() use 2 TBB threads: nested parallelism.
  for (int i = 0; i < kThreads; ++i) sequential.push_back(planner.plan(options_for(generators[i], 1)));
  on_threads([&](int i) { concurrent[i] = planner.plan(options_for(generators[i], 2)); });
  for (int i = 0; i < kThreads; ++i) expect_identical(sequential[i], concurrent[i], "thread " + std::to_string(i));
  ASSERT_FALSE(sequential[0].grasps.empty());
}

TEST_F(Determinism, PlannersBuiltConcurrentlyOnOneGraspObjectMatchSequentialOnes) {
  const std::vector<std::string> grippers = builtin_gripper_names();
  auto run = [&](int i, int threads) {
    const std::string& name = grippers[static_cast<std::size_t>(i) % grippers.size()];
    return Planner(object, builtin_gripper(name), {}).plan(options_for(i % 2 ? "surface-random" : "inertia", threads));
  };
  std::vector<PlanResult> sequential, concurrent(kThreads);
  for (int i = 0; i < kThreads; ++i) sequential.push_back(run(i, 1));
  on_threads([&](int i) { concurrent[i] = run(i, 1); });
  for (int i = 0; i < kThreads; ++i) expect_identical(sequential[i], concurrent[i], "thread " + std::to_string(i));
}

TEST_F(Determinism, ConcurrentPlansOnASharedRealMeshMatchSequential) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "decimated-knight.off");
  geometry::GraspObjectOptions o;
  o.longest_side = 0.12;
  const auto knight = geometry::GraspObject::load(path, o);
  const Planner planner(knight, builtin_gripper("two-finger-three-contact"), {});
  const PlanResult reference = planner.plan(options_for("inertia", 1));
  std::vector<PlanResult> concurrent(kThreads);
  on_threads([&](int i) { concurrent[i] = planner.plan(options_for("inertia", 1 + i % 2)); });
  for (int i = 0; i < kThreads; ++i) expect_identical(reference, concurrent[i], "knight thread " + std::to_string(i));
  ASSERT_FALSE(reference.grasps.empty());
}

// Contact sets from a real plan (force-closure grasps of all three grippers)
// and the same sets perturbed, some into non-closure.
std::vector<std::vector<wrench::Contact>> contact_sets(const std::shared_ptr<const geometry::GraspObject>& object) {
  std::vector<std::vector<wrench::Contact>> sets;
  for (const std::string& name : builtin_gripper_names()) {
    const PlanResult r = Planner(object, builtin_gripper(name), {}).plan(options_for("inertia", 2));
    for (std::size_t i = 0; i < r.grasps.size() && i < 6; ++i) sets.push_back(r.grasps[i].grasp.contacts);
  }
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.3);
  const std::size_t real = sets.size();
  for (std::size_t i = 0; i < real; ++i) {
    std::vector<wrench::Contact> c = sets[i];
    for (wrench::Contact& contact : c) contact.normal += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    sets.push_back(std::move(c));
  }
  return sets;
}

struct Decision {
  bool force_closure;
  closure::ClosureStatus status;
  std::optional<double> margin;
  std::string reason;
  bool operator==(const Decision&) const = default;
};
struct Score {
  std::uint64_t value_bits;  // NaN-safe bit-for-bit comparison
  quality::QualityStatus status;
  std::string reason;
  bool operator==(const Score&) const = default;
};

TEST_F(Determinism, ClosureTestsAndMetricsOnOneRegistryInstanceMatchSequentialFromFourThreads) {
  const auto sets = contact_sets(object);
  ASSERT_GE(sets.size(), 12u);
  wrench::WrenchConventions conventions;
  conventions.reference_point = object->mass().center_of_mass;
  conventions.rho = wrench::torque_scale(wrench::TorqueScalePolicy::MaxRadius, object->mesh(),
                                         object->mass().center_of_mass, object->mass().inertia, object->mass().mass);
  closure::ClosureOptions closure_options;
  closure_options.conventions = conventions;
  const quality::ObjectContext context = quality::make_object_context(*object, conventions);
  const quality::QualityOptions quality_options = quality::quality_options(context, conventions.cone, conventions.rho);

  auto decide_all = [&](const closure::ForceClosureTest& t) {
    std::vector<Decision> out;
    const std::size_t n = t.id() == "hull-exact" ? 3 : t.id() == "hull-qhull" ? 12 : sets.size();
    for (std::size_t i = 0; i < n; ++i) {
      const closure::ClosureResult r = t.test(sets[i], closure_options);
      out.push_back({r.force_closure, r.status, r.margin, r.reason});
    }
    return out;
  };
  auto score_all = [&](const quality::QualityMetric& m) {
    std::vector<Score> out;
    const std::size_t n = m.capabilities().exact ? 3 : sets.size();
    for (std::size_t i = 0; i < n; ++i) {
      const quality::QualityResult r = m.evaluate(sets[i], quality_options);
      out.push_back({std::bit_cast<std::uint64_t>(r.value), r.status, r.reason});
    }
    return out;
  };

  std::size_t decided_fc = 0;
  for (const closure::ForceClosureTest* t : closure::force_closure_tests()) {
    SCOPED_TRACE(std::string(t->id()));
    const std::vector<Decision> sequential = decide_all(*t);
    for (const Decision& d : sequential) decided_fc += d.force_closure ? 1 : 0;
    std::vector<std::vector<Decision>> concurrent(kThreads);
    on_threads([&](int i) { concurrent[i] = decide_all(*t); });
    for (int i = 0; i < kThreads; ++i) EXPECT_TRUE(concurrent[i] == sequential) << "thread " << i;
  }
  EXPECT_GT(decided_fc, 0u) << "no contact set was force closure: the comparison saw only one outcome";

  for (const quality::QualityMetric* m : quality::quality_metrics()) {
    SCOPED_TRACE(std::string(m->id()));
    const std::vector<Score> sequential = score_all(*m);
    std::vector<std::vector<Score>> concurrent(kThreads);
    on_threads([&](int i) { concurrent[i] = score_all(*m); });
    for (int i = 0; i < kThreads; ++i) EXPECT_TRUE(concurrent[i] == sequential) << "thread " << i;
  }
}

}  // namespace
}  // namespace inertigrasp::planner
