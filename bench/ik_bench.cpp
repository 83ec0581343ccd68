// Inverse kinematics throughput and accuracy (robot/inverse_kinematics.hpp):
// every solver on every built-in arm it applies to, on target poses sampled
// by forward kinematics from random valid configurations (uniform within the
// joint limits, free of self-collision; 2000 poses, fixed seed). One
// iteration solves one pose (max_solutions 1 unless named, default options,
// random_seed = the pose's index); items per second = solves per second on
// one thread. The counters come from one more, untimed pass over all 2000
// poses with the same options: success (fraction solved), worst_position_m
// and worst_orientation_rad (FK of every returned solution against its
// target), attempts and iterations per pose, solutions per solved pose.
//
//   build/bench/ik_bench --benchmark_min_time=1
//   (goals for the 6-axis arm: success >= 0.995, >= 5000 solves/s, errors < 1e-6)
//
// Also what the other per-configuration queries of the module cost, for
// callers that run them in loops: forward kinematics of every link, a
// self-collision check (counter: the fraction of the uniformly sampled
// configurations in self-collision), and one joint-space plan around a
// box in joint space (motion_planner_test's problem).
#include <inertigrasp/robot/builtin_robots.hpp>
#include <inertigrasp/robot/inverse_kinematics.hpp>
#include <inertigrasp/robot/kinematics.hpp>
#include <inertigrasp/robot/motion_planner.hpp>
#include <inertigrasp/robot/self_collision.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace inertigrasp::robot {
namespace {

constexpr int kPoses = 2000;

std::vector<Eigen::Isometry3d> sample_targets(const RobotModel& model) {
  std::mt19937_64 random(2024);
  std::vector<Eigen::Isometry3d> targets;
  while (static_cast<int>(targets.size()) < kPoses) {
    Eigen::VectorXd q(model.dof());
    for (int i = 0; i < model.dof(); ++i) {
      const double lo = model.continuous()[static_cast<std::size_t>(i)] ? -3.14159 : model.lower_limits()[i];
      const double hi = model.continuous()[static_cast<std::size_t>(i)] ? 3.14159 : model.upper_limits()[i];
      q[i] = lo + (hi - lo) * std::uniform_real_distribution<double>(0.0, 1.0)(random);
    }
    if (self_collision_free(model, q)) targets.push_back(tool_pose(model, q));
  }
  return targets;
}

void solve(benchmark::State& state, const std::string& robot, const std::string& solver_id, int max_solutions) {
  const RobotModel model = builtin_robot(robot);
  const auto solver = make_ik_solver(model, solver_id);
  const std::vector<Eigen::Isometry3d> targets = sample_targets(model);
  IkOptions options;
  options.max_solutions = max_solutions;
  std::size_t next = 0;
  std::int64_t solves = 0;
  for (auto _ : state) {
    options.random_seed = next;
    benchmark::DoNotOptimize(solver->solve(targets[next], options));
    ++solves;
    next = (next + 1) % targets.size();
  }
  state.SetItemsProcessed(solves);

  // Accuracy, untimed: every pose once, same options and seeds.
  std::int64_t solved = 0, attempts = 0, iterations = 0, solutions = 0;
  double worst_position = 0.0, worst_orientation = 0.0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    options.random_seed = i;
    const IkResult result = solver->solve(targets[i], options);
    attempts += result.attempts;
    iterations += result.iterations;
    if (!result.solved()) continue;
    ++solved;
    for (const IkSolution& solution : result.solutions) {
      ++solutions;
      const PoseError error = pose_error(tool_pose(model, solution.q), targets[i]);
      worst_position = std::max(worst_position, error.position);
      worst_orientation = std::max(worst_orientation, error.orientation);
    }
  }
  const auto poses = static_cast<double>(targets.size());
  state.counters["success"] = static_cast<double>(solved) / poses;
  state.counters["worst_position_m"] = worst_position;
  state.counters["worst_orientation_rad"] = worst_orientation;
  state.counters["attempts"] = static_cast<double>(attempts) / poses;
  state.counters["iterations"] = static_cast<double>(iterations) / poses;
  state.counters["solutions"] = static_cast<double>(solutions) / static_cast<double>(std::max<std::int64_t>(solved, 1));
}

BENCHMARK_CAPTURE(solve, pa10/analytic, "pa10", "analytic", 1);
BENCHMARK_CAPTURE(solve, pa10/analytic_all_branches, "pa10", "analytic", 64);
BENCHMARK_CAPTURE(solve, pa10/lm, "pa10", "lm", 1);
BENCHMARK_CAPTURE(solve, pa10/kdl-lma, "pa10", "kdl-lma", 1);
BENCHMARK_CAPTURE(solve, pa10-7/analytic, "pa10-7", "analytic", 1);
BENCHMARK_CAPTURE(solve, pa10-7/lm, "pa10-7", "lm", 1);
BENCHMARK_CAPTURE(solve, pa10-7/kdl-lma, "pa10-7", "kdl-lma", 1);
BENCHMARK_CAPTURE(solve, panda/lm, "panda", "lm", 1);
BENCHMARK_CAPTURE(solve, panda/kdl-lma, "panda", "kdl-lma", 1);

std::vector<Eigen::VectorXd> uniform_configurations(const RobotModel& model) {
  std::mt19937_64 random(99);
  std::vector<Eigen::VectorXd> configurations;
  for (int k = 0; k < kPoses; ++k) {
    Eigen::VectorXd q(model.dof());
    for (int i = 0; i < model.dof(); ++i)
      q[i] = model.lower_limits()[i] +
             (model.upper_limits()[i] - model.lower_limits()[i]) * std::uniform_real_distribution<double>(0.0, 1.0)(random);
    configurations.push_back(q);
  }
  return configurations;
}

void forward(benchmark::State& state, const std::string& robot) {
  const RobotModel model = builtin_robot(robot);
  const auto configurations = uniform_configurations(model);
  KinematicsData data(model);
  std::size_t next = 0;
  for (auto _ : state) {
    forward_kinematics(model, configurations[next], data);
    benchmark::DoNotOptimize(data.X_BL.back());
    next = (next + 1) % configurations.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void self_collision(benchmark::State& state, const std::string& robot) {
  const RobotModel model = builtin_robot(robot);
  const auto configurations = uniform_configurations(model);
  KinematicsData data(model);
  std::size_t next = 0;
  for (auto _ : state) {
    forward_kinematics(model, configurations[next], data);
    benchmark::DoNotOptimize(check_self_collision(model, data));
    next = (next + 1) % configurations.size();
  }
  state.SetItemsProcessed(state.iterations());
  int colliding = 0;
  for (const auto& q : configurations) colliding += !self_collision_free(model, q);
  state.counters["in_collision"] = static_cast<double>(colliding) / static_cast<double>(configurations.size());
}

void plan_around_box(benchmark::State& state) {
  const RobotModel model = builtin_robot("pa10");
  Eigen::VectorXd start = builtin_robot_home("pa10");
  Eigen::VectorXd goal = start;
  start[0] = -1.0;
  goal[0] = 1.0;
  const EnvironmentCheck outside_box = [](const Eigen::VectorXd& q) {
    return !(std::abs(q[0]) < 0.4 && q[1] > -0.5 && q[1] < 1.2);
  };
  MotionPlanOptions options;
  std::int64_t solved = 0;
  double waypoints = 0.0;
  for (auto _ : state) {
    options.seed = static_cast<std::uint32_t>(state.iterations() % 1000 + 1);
    const MotionPlanResult result = plan_joint_motion(model, start, goal, outside_box, options);
    solved += result.solved();
    waypoints += static_cast<double>(result.waypoints.size());
  }
  state.counters["success"] = static_cast<double>(solved) / static_cast<double>(state.iterations());
  state.counters["waypoints"] = waypoints / static_cast<double>(state.iterations());
}

BENCHMARK_CAPTURE(forward, pa10, "pa10");
BENCHMARK_CAPTURE(forward, panda, "panda");
BENCHMARK_CAPTURE(self_collision, pa10, "pa10");
BENCHMARK_CAPTURE(self_collision, pa10-7, "pa10-7");
BENCHMARK_CAPTURE(self_collision, panda, "panda");
BENCHMARK(plan_around_box)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace inertigrasp::robot

BENCHMARK_MAIN();
