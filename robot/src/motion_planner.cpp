// plan_joint_motion: RRTConnect in joint space (OMPL 1.5.2), shortening,
// and the dense re-check (motion_planner.hpp has the steps and the seeding).
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/robot/motion_planner.hpp>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <numbers>
#include <sstream>

namespace inertigrasp::robot {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const char* to_string(MotionPlanStatus status) {
  switch (status) {
    case MotionPlanStatus::Solved: return "solved";
    case MotionPlanStatus::InvalidStart: return "invalid-start";
    case MotionPlanStatus::InvalidGoal: return "invalid-goal";
    case MotionPlanStatus::Timeout: return "timeout";
    case MotionPlanStatus::ValidationFailed: return "validation-failed";
  }
  return "?";
}

void validate(const MotionPlanOptions& options) {
  const auto refuse = [](const std::string& field, double value, const std::string& accepted) {
    std::ostringstream message;
    message << "motion plan options: " << field << " = " << value << " (" << accepted << ")";
    throw InputError(message.str());
  };
  if (!std::isfinite(options.time_budget) || !(options.time_budget > 0.0))
    refuse("time_budget", options.time_budget, "seconds, finite and > 0");
  if (options.seed == 0) refuse("seed", 0, "must be > 0");
  if (!std::isfinite(options.resolution) || !(options.resolution > 0.0))
    refuse("resolution", options.resolution, "finite and > 0");
  if (!std::isfinite(options.range) || options.range < 0.0) refuse("range", options.range, "finite and >= 0");
  if (options.simplification_rounds < 0) refuse("simplification_rounds", options.simplification_rounds, "must be >= 0");
}

namespace {

// OMPL's information lines go to stdout: keep warnings and errors only.
void quiet_ompl_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (ompl::msg::getLogLevel() < ompl::msg::LOG_WARN) ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  });
}

class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : RealVectorStateSampler(space) { rng_.setLocalSeed(seed); }
};

class SeededSimplifier final : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed) : PathSimplifier(si) { rng_.setLocalSeed(seed); }
};

// The planning thread is the only caller, so one workspace serves.
class Validity final : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, const RobotModel& model, const EnvironmentCheck& environment)
      : StateValidityChecker(si), model_(model), environment_(environment), q_(model.dof()), data_(model) {}

  bool isValid(const ob::State* state) const override {
    const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < model_.dof(); ++i) q_[i] = values[i];
    return check_configuration(model_, q_, environment_, data_) == ConfigurationStatus::Valid;
  }

 private:
  const RobotModel& model_;
  const EnvironmentCheck& environment_;
  mutable Eigen::VectorXd q_;
  mutable KinematicsData data_;
};

// Motions are walked exactly as check_joint_path walks them: max-norm steps
// of at most `resolution`, states a + (k / n) (b - a). So every segment
// OMPL accepted passes the final re-check, unless it is a piece of an
// accepted segment that the shortening cut out (its own steps fall
// elsewhere): then the re-check can still find what the steps missed.
class MaxNormMotionValidator final : public ob::MotionValidator {
 public:
  MaxNormMotionValidator(const ob::SpaceInformationPtr& si, int dof, double resolution)
      : MotionValidator(si), dof_(static_cast<unsigned>(dof)), resolution_(resolution), work_(si->allocState()) {}
  ~MaxNormMotionValidator() override { si_->freeState(work_); }
  MaxNormMotionValidator(const MaxNormMotionValidator&) = delete;
  MaxNormMotionValidator& operator=(const MaxNormMotionValidator&) = delete;

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    std::pair<ob::State*, double> unused{nullptr, 0.0};
    return checkMotion(s1, s2, unused);
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const double* a = s1->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* b = s2->as<ob::RealVectorStateSpace::StateType>()->values;
    double longest = 0.0;
    for (unsigned i = 0; i < dof_; ++i) longest = std::max(longest, std::abs(b[i] - a[i]));
    const long steps = std::max<long>(1, static_cast<long>(std::ceil(longest / resolution_)));
    double* w = work_->as<ob::RealVectorStateSpace::StateType>()->values;
    for (long k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(steps);
      for (unsigned i = 0; i < dof_; ++i) w[i] = k == steps ? b[i] : a[i] + t * (b[i] - a[i]);
      if (!si_->isValid(work_)) {
        const double reached = static_cast<double>(k - 1) / static_cast<double>(steps);
        if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, reached, last_valid.first);
        last_valid.second = reached;
        ++invalid_;
        return false;
      }
    }
    ++valid_;
    return true;
  }

 private:
  unsigned dof_;
  double resolution_;
  ob::State* work_;  // the planning thread is the only caller
};

Eigen::VectorXd wrapped(const RobotModel& model, Eigen::VectorXd q) {
  for (int i = 0; i < model.dof(); ++i)
    if (model.continuous()[static_cast<std::size_t>(i)]) {
      q[i] = std::remainder(q[i], 2.0 * std::numbers::pi);
      if (q[i] <= -std::numbers::pi) q[i] += 2.0 * std::numbers::pi;
    }
  return q;
}

std::vector<Eigen::VectorXd> waypoints_of(const og::PathGeometric& path, int dof) {
  std::vector<Eigen::VectorXd> waypoints;
  for (std::size_t k = 0; k < path.getStateCount(); ++k) {
    const auto* values = path.getState(static_cast<unsigned>(k))->as<ob::RealVectorStateSpace::StateType>()->values;
    waypoints.emplace_back(Eigen::Map<const Eigen::VectorXd>(values, dof));
  }
  return waypoints;
}

double length_of(const std::vector<Eigen::VectorXd>& waypoints) {
  double length = 0.0;
  for (std::size_t k = 1; k < waypoints.size(); ++k) length += (waypoints[k] - waypoints[k - 1]).norm();
  return length;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

MotionPlanResult plan_joint_motion(const RobotModel& model, const Eigen::VectorXd& start_in, const Eigen::VectorXd& goal_in,
                                   const EnvironmentCheck& environment, const MotionPlanOptions& options) {
  validate(options);
  model.validate_configuration(start_in, "motion plan: start");
  model.validate_configuration(goal_in, "motion plan: goal");
  quiet_ompl_once();
  const Eigen::VectorXd start = wrapped(model, start_in);
  const Eigen::VectorXd goal = wrapped(model, goal_in);
  const int n = model.dof();

  MotionPlanResult result;
  KinematicsData data(model);
  if (check_configuration(model, start, environment, data) != ConfigurationStatus::Valid) {
    result.status = MotionPlanStatus::InvalidStart;
    result.reason = "start: " + describe_configuration(model, start, environment);
    return result;
  }
  if (check_configuration(model, goal, environment, data) != ConfigurationStatus::Valid) {
    result.status = MotionPlanStatus::InvalidGoal;
    result.reason = "goal: " + describe_configuration(model, goal, environment);
    return result;
  }

  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (int i = 0; i < n; ++i) {
    const bool wraps = model.continuous()[static_cast<std::size_t>(i)];
    bounds.setLow(static_cast<unsigned>(i), wraps ? -std::numbers::pi : model.lower_limits()[i]);
    bounds.setHigh(static_cast<unsigned>(i), wraps ? std::numbers::pi : model.upper_limits()[i]);
  }
  space->setBounds(bounds);
  const std::uint32_t seed = options.seed;
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Validity>(si, model, environment));
  si->setMotionValidator(std::make_shared<MaxNormMotionValidator>(si, n, options.resolution));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start_state(space), goal_state(space);
  for (int i = 0; i < n; ++i) {
    start_state[static_cast<unsigned>(i)] = start[i];
    goal_state[static_cast<unsigned>(i)] = goal[i];
  }
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(start_state, goal_state);

  og::RRTConnect planner(si);
  if (options.range > 0.0) planner.setRange(options.range);
  planner.setProblemDefinition(problem);
  planner.setup();
  const auto planning_start = std::chrono::steady_clock::now();
  (void)planner.solve(ob::timedPlannerTerminationCondition(options.time_budget));
  result.planning_seconds = seconds_since(planning_start);
  ob::PlannerData tree(si);
  planner.getPlannerData(tree);
  result.tree_states = tree.numVertices();
  if (!problem->hasExactSolution()) {
    std::ostringstream reason;
    reason << "RRTConnect found no path within the time budget of " << options.time_budget << " s (" << result.tree_states
           << " states in its trees)";
    result.status = MotionPlanStatus::Timeout;
    result.reason = reason.str();
    return result;
  }

  auto& path = *problem->getSolutionPath()->as<og::PathGeometric>();
  std::vector<Eigen::VectorXd> raw = waypoints_of(path, n);
  // OMPL returns the start and goal states it was given; pin them exactly.
  raw.front() = start;
  raw.back() = goal;
  result.length_before_simplification = length_of(raw);
  const auto simplification_start = std::chrono::steady_clock::now();
  std::vector<Eigen::VectorXd> waypoints = raw;
  if (options.simplification_rounds > 0) {
    SeededSimplifier simplifier(si, seed == UINT32_MAX ? 1u : seed + 1u);  // its own stream, never seed 0
    // Shortcuts start and end anywhere on the path, so give them states to
    // choose from; reduceVertices removes the ones left over.
    path.interpolate(std::max<unsigned>(32u, static_cast<unsigned>(path.getStateCount())));
    for (int round = 0; round < options.simplification_rounds; ++round) {
      bool changed = simplifier.shortcutPath(path);
      changed = simplifier.reduceVertices(path) || changed;
      changed = simplifier.collapseCloseVertices(path) || changed;
      if (!changed) break;
    }
    waypoints = waypoints_of(path, n);
    waypoints.front() = start;
    waypoints.back() = goal;
  }
  result.simplification_seconds = seconds_since(simplification_start);

  PathCheck check = check_joint_path(model, waypoints, environment, options.resolution);
  result.states_checked = check.states_checked;
  if (!check.valid && options.simplification_rounds > 0) {
    // A piece of a checked segment failed at its own steps: fall back to
    // RRTConnect's path, whose segments are the ones the planner checked.
    result.simplification_reverted = "the shortened path failed the dense re-check (" + check.reason + ")";
    waypoints = raw;
    check = check_joint_path(model, waypoints, environment, options.resolution);
    result.states_checked += check.states_checked;
  }
  if (!check.valid) {
    result.status = MotionPlanStatus::ValidationFailed;
    result.reason = "the planned path failed the dense re-check: " + check.reason;
    return result;
  }
  result.length = length_of(waypoints);
  result.status = MotionPlanStatus::Solved;
  result.waypoints = std::move(waypoints);
  return result;
}

}  // namespace inertigrasp::robot
