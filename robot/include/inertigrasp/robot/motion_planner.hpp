// A collision-free joint-space path from one configuration to another (the
// home posture to a pre-grasp posture): OMPL 1.5.2's RRTConnect in the box
// of the joint limits, then path shortening, then a dense re-check. The
// seed paper (section IV.B) checks that executing a grasp is free of
// collisions of the arm with the object and the obstacles; this finds that
// motion.
//
// What it does, in order:
// 1. checks start and goal (check_configuration: limits, self-collision,
//    the caller's environment check) and says which fails;
// 2. RRTConnect on a RealVectorStateSpace bounded by the limits (continuous
//    joints in [-pi, pi]: start and goal are wrapped there first, so a path
//    never crosses the +-pi seam), states checked as in 1, motions walked
//    as check_joint_path walks them (max-norm steps of at most
//    `resolution`), stopped at `time_budget` seconds (status Timeout, with
//    the tree sizes);
// 3. shortening: the path interpolated to at least 32 states, then rounds
//    of OMPL's PathSimplifier (shortcutPath, reduceVertices,
//    collapseCloseVertices) until a round changes nothing or
//    `simplification_rounds` is reached; no B-spline smoothing;
// 4. the returned waypoints are re-checked by check_joint_path at
//    `resolution`. Pieces of checked segments that shortening cut out have
//    steps of their own, which can land on an obstacle the planner's steps
//    straddled: then the shortened path is dropped for RRTConnect's own
//    (MotionPlanResult::simplification_reverted says why), which is
//    re-checked too; a path that fails is never returned
//    (ValidationFailed).
//
// Determinism and threads: OMPL draws random numbers from RNG objects that
// are seeded from one process-wide seed generator, and ompl::RNG::setSeed
// changes that generator for the whole process (and logs an error once any
// RNG exists). This module never calls it. Instead the state sampler and
// the path simplifier get their own RNG seeded from MotionPlanOptions::seed
// (RNG::setLocalSeed), and RRTConnect draws from nothing else (its nearest
// neighbours are exact). So the same inputs and seed give the same path,
// whatever runs in other threads, as long as the planner finishes within its
// time budget (a timeout depends on the clock). Calls on different threads
// are independent. OMPL's log is raised to warnings once (its information
// lines go to stdout, where the tool writes JSON).
#pragma once

#include <inertigrasp/robot/configuration_check.hpp>
#include <inertigrasp/robot/robot_model.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace inertigrasp::robot {

struct MotionPlanOptions {
  double time_budget = 5.0;  ///< seconds (wall clock) for RRTConnect; > 0
  std::uint32_t seed = 1;    ///< > 0
  /// Largest joint step (radians or metres) between checked states, in
  /// OMPL's motion checks and in the final re-check; > 0.
  double resolution = 0.01;
  /// RRTConnect's extension length (joint space, Euclidean); 0: OMPL's
  /// default (a fifth of the space's diagonal).
  double range = 0.0;
  int simplification_rounds = 10;  ///< 0: no shortening
};

/// InputError naming the field unless usable.
void validate(const MotionPlanOptions& options);

enum class MotionPlanStatus { Solved, InvalidStart, InvalidGoal, Timeout, ValidationFailed };
[[nodiscard]] const char* to_string(MotionPlanStatus status);

struct MotionPlanResult {
  MotionPlanStatus status = MotionPlanStatus::Timeout;
  std::string reason;                    ///< empty when solved
  std::vector<Eigen::VectorXd> waypoints;  ///< start ... goal, when solved
  double planning_seconds = 0.0;         ///< RRTConnect
  double simplification_seconds = 0.0;
  std::size_t tree_states = 0;           ///< states in both trees at the end
  std::size_t states_checked = 0;        ///< by the final re-check
  double length_before_simplification = 0.0;  ///< joint-space Euclidean length
  double length = 0.0;
  /// Non-empty when the shortened path failed the re-check and RRTConnect's
  /// own path was returned instead: why.
  std::string simplification_reverted;
  [[nodiscard]] bool solved() const { return status == MotionPlanStatus::Solved; }
};

/// InputError when start or goal does not fit the model or the options are
/// bad; every other outcome is a status.
[[nodiscard]] MotionPlanResult plan_joint_motion(const RobotModel& model, const Eigen::VectorXd& start,
                                                 const Eigen::VectorXd& goal, const EnvironmentCheck& environment,
                                                 const MotionPlanOptions& options = {});

}  // namespace inertigrasp::robot
