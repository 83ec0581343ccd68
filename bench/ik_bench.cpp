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
#include <inertigrasp/robot/builtin_robots.hpp>
#include <inertigrasp/robot/inverse_kinematics.hpp>
#include <inertigrasp/robot/kinematics.hpp>
#include <inertigrasp/robot/self_collision.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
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

}  // namespace
}  // namespace inertigrasp::robot

BENCHMARK_MAIN();
