// The grasp-planning pipeline (seed paper, section III.1: random generation,
// filter, quality): candidates from a generator pass the reachability
// filter, the collision filter and a force-closure test, and the survivors
// are ranked by a quality metric.
//
// A Planner is built once per (object, gripper, environment): it owns the
// collision world and the metric's object context, and is immutable, so
// plan() may run from several threads. Candidate k is a pure function of
// (object, gripper, options, k) and candidates are merged in index order,
// so the result is identical for any number of threads.
#pragma once

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/collision.hpp>
#include <inertigrasp/planner/environment.hpp>
#include <inertigrasp/planner/generator.hpp>
#include <inertigrasp/planner/grasp.hpp>
#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/planner/refinement.hpp>
#include <inertigrasp/planner/robot_setup.hpp>
#include <inertigrasp/planner/robust_quality.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>
#include <inertigrasp/wrench/torque_scale.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace inertigrasp::planner {

struct PlanOptions {
  std::string generator = "inertia";  ///< a registered generator id
  GeneratorOptions generation;
  /// Candidates to evaluate at most; 0: the whole sequence of a finite
  /// generator (inertia), 2000 for the unbounded random ones.
  std::uint64_t budget = 0;
  /// Grasps to keep in the result (best first); 0 keeps every accepted one.
  std::size_t max_grasps = 0;
  /// Stop once max_grasps force-closure grasps are found (the seed paper's
  /// mode: the first ones in candidate order, for any thread count).
  bool stop_when_found = false;
  /// Force-closure test id; empty: li-geometric for three hard contacts,
  /// lp-margin otherwise.
  std::string closure;
  /// Ranking metric id (higher or lower is better, as the metric says).
  std::string metric = "epsilon-l1/fast";
  /// Further metrics computed for every accepted grasp (reported, not
  /// ranked): registry ids, "clearance" (distance from the gripper body
  /// to the obstacles and the table; absent when there are none), and
  /// "robust-force-closure", "robust-epsilon", "robust-epsilon-q05"
  /// (robust_quality.hpp: the probability of force closure, the expected
  /// epsilon-l1 and its lower 5 % quantile under the errors of `robust`).
  std::vector<std::string> report_metrics;
  /// The errors and sample count of the robust report metrics.
  RobustOptions robust;
  wrench::ConeOptions cone;
  wrench::TorqueScalePolicy rho_policy = wrench::TorqueScalePolicy::MaxRadius;
  std::optional<double> rho;  ///< a given length instead of the policy
  CollisionOptions collision;
  /// NLopt refinement of the best refine.grasps grasps after ranking
  /// (refinement.hpp); off by default.
  RefineOptions refine;
  /// The arm that must execute the grasps (robot_setup.hpp): IK, arm
  /// collision and a path from its home, for the grasps the gripper's own
  /// filters accept, best first (in candidate order with stop_when_found)
  /// until max_grasps pass. Empty: no robot, as the approach cone alone.
  std::optional<RobotSetup> robot;
  int threads = 0;  ///< 0: all hardware threads
  /// Called from the calling thread with (candidates done, budget) between
  /// chunks; for progress bars.
  std::function<void(std::uint64_t, std::uint64_t)> progress;
  /// Keep one CandidateRecord per evaluated candidate in
  /// PlanResult::candidates (for benchmark databases). Off: nothing is
  /// recorded and the planner does no extra work.
  bool record_candidates = false;
  /// With record_candidates: also keep the grasp of every candidate that
  /// reached the force-closure stage, so that a caller can evaluate other
  /// closure tests and metrics on exactly the planner's candidates.
  bool record_candidate_grasps = false;
};

/// The stage a candidate stopped at: the filter that rejected it, or
/// Accepted (passed every filter and the ranking metric decided). Ik,
/// ArmCollision and Path are the robot's (robot_setup.hpp), in that order.
enum class CandidateStage { Generation, Reachability, Collision, Closure, Quality, Ik, ArmCollision, Path, Accepted };

/// "generation", "reachability", "collision", "closure", "quality", "ik",
/// "arm_collision", "path", "accepted".
[[nodiscard]] const char* to_string(CandidateStage stage);

/// What happened to one candidate (PlanOptions::record_candidates).
struct CandidateRecord {
  std::uint64_t index = 0;  ///< k in the generator's sequence
  CandidateStage stage = CandidateStage::Generation;
  /// Why the candidate stopped: the generation failure (failure::*), the
  /// closure test's reason, or the metric's reason; empty when accepted or
  /// rejected by reachability or collision.
  std::string reason;
  std::optional<double> score;        ///< the ranking metric's value, when accepted
  std::optional<GraspOrigin> origin;  ///< set when the generator produced a grasp
  /// With record_candidate_grasps: the grasp, for stages Closure, Quality
  /// and Accepted.
  std::optional<Grasp> grasp;
};

struct PlannedGrasp {
  Grasp grasp;
  std::uint64_t candidate = 0;  ///< index in the generator's sequence
  double score = 0.0;           ///< the ranking metric's value
  std::map<std::string, double> metrics;  ///< ranking and report metrics that decided
  std::map<std::string, bool> closure;    ///< force-closure decisions
  /// Set when the grasp went through refinement (refined or kept).
  std::optional<RefinementReport> refinement;
  /// How the arm executes the grasp, when the plan has a robot.
  std::optional<RobotPlan> robot;
  /// Largest distance (metres) from the grasp's contacts to the object's
  /// contact surface, by an independent closest-point query
  /// (GraspObject::reference_distance): measured, not assumed.
  double surface_deviation = 0.0;
};

/// Counts and CPU seconds per stage (summed over threads).
struct PlanStats {
  std::uint64_t candidates = 0;            ///< evaluated (generated or failed to generate)
  std::uint64_t generation_failures = 0;   ///< the generator found no grasp for the candidate
  std::map<std::string, std::uint64_t> generation_failure_reasons;
  std::uint64_t rejected_reachability = 0;
  std::uint64_t rejected_collision = 0;
  std::uint64_t rejected_closure = 0;      ///< not force closure, or the test could not decide
  std::uint64_t rejected_quality = 0;      ///< the ranking metric could not decide
  std::uint64_t force_closure_grasps = 0;  ///< passed the gripper's filters and scored
  /// The robot's filters (robot_setup.hpp), on the grasps they were tried on
  /// (best first until max_grasps passed; so not every force-closure grasp).
  std::uint64_t rejected_ik = 0;
  std::uint64_t rejected_arm_collision = 0;
  std::uint64_t rejected_path = 0;
  std::uint64_t robot_accepted = 0;
  std::optional<std::uint64_t> first_force_closure_candidate;
  double setup_seconds = 0.0;  ///< collision world and metric context
  double generate_seconds = 0.0, reachability_seconds = 0.0, collision_seconds = 0.0, closure_seconds = 0.0,
         quality_seconds = 0.0;
  double refine_seconds = 0.0;      ///< wall clock of the refinement step (part of planning_seconds)
  double robot_seconds = 0.0;       ///< CPU seconds of the robot filters (summed over threads)
  std::uint64_t refine_evaluations = 0;  ///< objective evaluations over all refined grasps
  double planning_seconds = 0.0;  ///< wall clock of plan(), setup excluded
  /// Wall clock of measuring the surface deviation of the kept grasps (after
  /// planning_seconds; the reference tree is built on the object's first use).
  double verification_seconds = 0.0;
};

struct PlanResult {
  std::vector<PlannedGrasp> grasps;  ///< best first
  PlanStats stats;
  wrench::WrenchConventions conventions;
  std::string generator, closure, metric;
  GeneratorOptions generation;  ///< the generator's options as used
  bool higher_is_better = true;
  /// With PlanOptions::record_candidates: every evaluated candidate in index
  /// order (the same for any thread count; a stop_when_found run ends at the
  /// candidate that completed it). Empty otherwise.
  std::vector<CandidateRecord> candidates;
};

class Planner {
 public:
  /// Validates the gripper and the environment (InputError) and builds the
  /// collision world. The object must have mass properties.
  Planner(std::shared_ptr<const geometry::GraspObject> object, GripperDescription gripper, Environment environment);
  ~Planner();
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;

  /// Throws InputError for unknown ids, a generator that does not support
  /// the gripper, or invalid options.
  [[nodiscard]] PlanResult plan(const PlanOptions& options) const;

  [[nodiscard]] const geometry::GraspObject& object() const;
  [[nodiscard]] const GripperDescription& gripper() const;
  [[nodiscard]] const CollisionWorld& collision_world() const;
  [[nodiscard]] double setup_seconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Planner(object, gripper, environment).plan(options), setup time included
/// in stats.setup_seconds.
[[nodiscard]] PlanResult plan(std::shared_ptr<const geometry::GraspObject> object, const GripperDescription& gripper,
                              const Environment& environment, const PlanOptions& options);

}  // namespace inertigrasp::planner
