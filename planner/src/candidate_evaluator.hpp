// Private to planner: the named steps of Planner::plan (plan.hpp). plan()
// resolves the ids once (resolve_ids), evaluates candidates through one
// filter chain (CandidateEvaluator, shared by the candidate loop and the
// refinement scorer), merges the outcomes in candidate order (merge) and
// ranks the accepted grasps (rank).
#pragma once

#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace inertigrasp::planner::detail {

struct Prepared;
class RobotFilter;

/// The seed paper's proposed third criterion (its conclusion): the distance
/// from the gripper body to the obstacles and the table. It needs the
/// gripper's pose, which the contact-based metric registry does not see, so
/// the planner computes it (CollisionWorld::clearance) as a report metric.
inline constexpr std::string_view kClearance = "clearance";

/// The robust report metrics (robust_quality.hpp): they re-place the
/// fingertips, which the contact-based registry cannot.
inline constexpr std::string_view kRobustForceClosure = robust_force_closure_id;
inline constexpr std::string_view kRobustEpsilon = robust_epsilon_id;
inline constexpr std::string_view kRobustEpsilonQ05 = robust_epsilon_q05_id;

/// The registry members a plan uses, looked up once per plan() call.
struct ResolvedIds {
  const GraspGenerator* generator = nullptr;
  std::string closure_id;
  const closure::ForceClosureTest* closure = nullptr;
  const quality::QualityMetric* metric = nullptr;
  std::vector<const quality::QualityMetric*> report_metrics;
  bool report_clearance = false;
  bool report_robust_force_closure = false, report_robust_epsilon = false, report_robust_epsilon_q05 = false;
  const quality::QualityMetric* robust_epsilon = nullptr;  ///< epsilon-l1/fast when any robust metric is asked
};

/// Throws InputError for an unknown id (one wording for every registry) or
/// a generator that does not support the gripper.
[[nodiscard]] ResolvedIds resolve_ids(const PlanOptions& options, const GripperDescription& gripper);

/// The test the seed paper uses where it applies (three hard fingers), the
/// LP test (any contact count and model) elsewhere.
[[nodiscard]] std::string default_closure(const GripperDescription& gripper);

/// What happened to one candidate: how far it got and what it cost.
struct Outcome {
  CandidateStage stage = CandidateStage::Generation;
  std::string_view failure;  ///< generation failure reason
  std::optional<PlannedGrasp> grasp;
  double generate = 0, reachability = 0, collision = 0, closure = 0, quality = 0, robot = 0;
  /// Filled only with PlanOptions::record_candidates.
  std::optional<CandidateRecord> record;
};

/// The filter chain of the seed paper (reachability, collision, force
/// closure, quality) for one plan() call. Immutable; evaluate() and score()
/// may run on many threads at once.
class CandidateEvaluator {
 public:
  /// `robot_in_loop`: also run the robot's filters on each accepted
  /// candidate (stop_when_found with a robot: the first executable grasps
  /// in candidate order); null: they run after ranking, if at all.
  CandidateEvaluator(const geometry::GraspObject& object, const GripperDescription& gripper,
                     const Environment& environment, const CollisionWorld& world, const Prepared& prepared,
                     const ResolvedIds& ids, const PlanOptions& options, const RobotFilter* robot_in_loop);

  /// Candidate k of the generator, through every filter.
  [[nodiscard]] Outcome evaluate(std::uint64_t k) const;

  /// A grasp built elsewhere (refinement) through the same filters: its
  /// score, or nullopt when a filter rejects it.
  [[nodiscard]] std::optional<double> score(const Grasp& grasp) const;

  /// The report metrics of an accepted grasp, added to planned.metrics;
  /// returns their seconds.
  double add_report_metrics(PlannedGrasp& planned) const;

 private:
  /// Runs the filters on a generated grasp, advancing out.stage to the one
  /// that stopped it (Accepted when none did), with times and reasons.
  void filter(Grasp& grasp, std::uint64_t k, Outcome& out) const;

  const geometry::GraspObject& object_;
  const GripperDescription& gripper_;
  const Environment& environment_;
  const CollisionWorld& world_;
  const GenerationSetup& setup_;
  const ResolvedIds& ids_;
  const PlanOptions& options_;
  quality::QualityOptions quality_options_;
  closure::ClosureOptions closure_options_;
  EarlyReject early_;
  const RobotFilter* robot_in_loop_;
};

/// Adds one outcome to the result: counts, stage times, the accepted grasp,
/// the candidate record. Outcomes must be merged in candidate order.
void merge(Outcome&& outcome, PlanResult& result);

/// Counts a robot verdict in the stats (ik, arm_collision, path, accepted).
void count_robot_verdict(CandidateStage stage, double seconds, PlanStats& stats);

/// Best first (by score, in the metric's direction), ties by candidate
/// index: the order is the same for any number of threads.
void rank(std::vector<PlannedGrasp>& grasps, bool higher_is_better);

[[nodiscard]] inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace inertigrasp::planner::detail
