// The planner's opt-in candidate log (planner/plan.hpp, PlanOptions::
// record_candidates), which the benchmark harness stores row by row: it must
// agree with the plan's own counts and grasps, be the same for any thread
// count, and cost nothing when off.
#include <inertigrasp/planner/plan.hpp>

#include "analytic_meshes.hpp"

#include <gtest/gtest.h>

#include <map>
#include <memory>

namespace inertigrasp::planner {
namespace {

std::shared_ptr<const geometry::GraspObject> box_object() {
  static const auto object = geometry::GraspObject::from_mesh(test::centered_box_mesh({0.04, 0.06, 0.08}),
                                                              geometry::GraspObjectOptions{}, "box");
  return object;
}

PlanOptions logged(const std::string& generator, int threads) {
  PlanOptions o;
  o.generator = generator;
  o.budget = 300;
  o.threads = threads;
  o.generation.seed = 7;
  o.record_candidates = true;
  return o;
}

TEST(CandidateLog, OffRecordsNothing) {
  const Planner planner(box_object(), builtin_gripper("two-finger-three-contact"), Environment{});
  PlanOptions o = logged("surface-random", 1);
  o.record_candidates = false;
  const PlanResult result = planner.plan(o);
  EXPECT_GT(result.stats.candidates, 0u);
  EXPECT_TRUE(result.candidates.empty());
}

TEST(CandidateLog, AgreesWithTheStatsAndTheGrasps) {
  const Planner planner(box_object(), builtin_gripper("two-finger-three-contact"), Environment{});
  for (const std::string generator : {"inertia", "borst-random", "surface-random"}) {
    SCOPED_TRACE(generator);
    const PlanResult result = planner.plan(logged(generator, 1));
    const PlanStats& s = result.stats;
    ASSERT_EQ(result.candidates.size(), s.candidates);
    std::map<CandidateStage, std::uint64_t> per_stage;
    std::map<std::string, std::uint64_t> failures;
    std::map<std::uint64_t, double> accepted;
    for (std::size_t i = 0; i < result.candidates.size(); ++i) {
      const CandidateRecord& r = result.candidates[i];
      EXPECT_EQ(r.index, i);
      ++per_stage[r.stage];
      EXPECT_EQ(r.origin.has_value(), r.stage != CandidateStage::Generation);
      if (r.origin) {
        EXPECT_EQ(r.origin->generator, generator);
        EXPECT_EQ(r.origin->sample, r.index);
      }
      EXPECT_EQ(r.score.has_value(), r.stage == CandidateStage::Accepted);
      EXPECT_FALSE(r.grasp.has_value());  // record_candidate_grasps is off
      if (r.stage == CandidateStage::Generation) {
        EXPECT_FALSE(r.reason.empty());
        ++failures[r.reason];
      }
      if (r.stage == CandidateStage::Closure) {
        EXPECT_FALSE(r.reason.empty());
      }
      if (r.score) accepted[r.index] = *r.score;
    }
    EXPECT_EQ(per_stage[CandidateStage::Generation], s.generation_failures);
    EXPECT_EQ(per_stage[CandidateStage::Reachability], s.rejected_reachability);
    EXPECT_EQ(per_stage[CandidateStage::Collision], s.rejected_collision);
    EXPECT_EQ(per_stage[CandidateStage::Closure], s.rejected_closure);
    EXPECT_EQ(per_stage[CandidateStage::Quality], s.rejected_quality);
    EXPECT_EQ(per_stage[CandidateStage::Accepted], s.force_closure_grasps);
    std::map<std::string, std::uint64_t> expected_failures(s.generation_failure_reasons.begin(),
                                                           s.generation_failure_reasons.end());
    EXPECT_EQ(failures, expected_failures);
    // max_grasps = 0 keeps every accepted grasp: the log's scores are theirs.
    ASSERT_EQ(result.grasps.size(), accepted.size());
    for (const PlannedGrasp& g : result.grasps) {
      ASSERT_TRUE(accepted.contains(g.candidate));
      EXPECT_EQ(accepted[g.candidate], g.score);
    }
  }
}

TEST(CandidateLog, SameForAnyThreadCount) {
  const Planner planner(box_object(), builtin_gripper("two-finger-three-contact"), Environment{});
  const PlanResult one = planner.plan(logged("surface-random", 1));
  const PlanResult two = planner.plan(logged("surface-random", 2));
  ASSERT_EQ(one.candidates.size(), two.candidates.size());
  for (std::size_t i = 0; i < one.candidates.size(); ++i) {
    const CandidateRecord& a = one.candidates[i];
    const CandidateRecord& b = two.candidates[i];
    EXPECT_EQ(a.index, b.index);
    EXPECT_EQ(a.stage, b.stage);
    EXPECT_EQ(a.reason, b.reason);
    EXPECT_EQ(a.score, b.score);
    ASSERT_EQ(a.origin.has_value(), b.origin.has_value());
    if (a.origin) {
      EXPECT_EQ(a.origin->roll, b.origin->roll);
      EXPECT_EQ(a.origin->offset, b.origin->offset);
    }
  }
}

TEST(CandidateLog, GraspsOfCandidatesThatReachedClosure) {
  const Planner planner(box_object(), builtin_gripper("two-finger-three-contact"), Environment{});
  PlanOptions o = logged("surface-random", 2);
  o.record_candidate_grasps = true;
  const PlanResult result = planner.plan(o);
  std::map<std::uint64_t, const PlannedGrasp*> planned;
  for (const PlannedGrasp& g : result.grasps) planned[g.candidate] = &g;
  std::size_t with_grasp = 0;
  for (const CandidateRecord& r : result.candidates) {
    const bool reached = r.stage == CandidateStage::Closure || r.stage == CandidateStage::Quality ||
                         r.stage == CandidateStage::Accepted;
    EXPECT_EQ(r.grasp.has_value(), reached);
    if (!r.grasp) continue;
    ++with_grasp;
    if (r.stage != CandidateStage::Accepted) continue;
    const Grasp& kept = planned.at(r.index)->grasp;
    ASSERT_EQ(r.grasp->contacts.size(), kept.contacts.size());
    for (std::size_t c = 0; c < kept.contacts.size(); ++c)
      EXPECT_EQ(r.grasp->contacts[c].position, kept.contacts[c].position);
  }
  EXPECT_EQ(with_grasp, result.stats.rejected_closure + result.stats.rejected_quality +
                            result.stats.force_closure_grasps);
  EXPECT_GT(result.stats.force_closure_grasps, 0u);
}

TEST(CandidateLog, StopWhenFoundEndsAtTheCompletingCandidate) {
  const Planner planner(box_object(), builtin_gripper("two-finger-three-contact"), Environment{});
  PlanOptions o = logged("surface-random", 2);
  o.max_grasps = 3;
  o.stop_when_found = true;
  const PlanResult result = planner.plan(o);
  ASSERT_EQ(result.stats.force_closure_grasps, 3u);
  ASSERT_EQ(result.candidates.size(), result.stats.candidates);
  EXPECT_EQ(result.candidates.back().stage, CandidateStage::Accepted);
}

TEST(CandidateStageNames, AreTheDatabaseStrings) {
  EXPECT_STREQ(to_string(CandidateStage::Generation), "generation");
  EXPECT_STREQ(to_string(CandidateStage::Reachability), "reachability");
  EXPECT_STREQ(to_string(CandidateStage::Collision), "collision");
  EXPECT_STREQ(to_string(CandidateStage::Closure), "closure");
  EXPECT_STREQ(to_string(CandidateStage::Quality), "quality");
  EXPECT_STREQ(to_string(CandidateStage::Accepted), "accepted");
}

}  // namespace
}  // namespace inertigrasp::planner
