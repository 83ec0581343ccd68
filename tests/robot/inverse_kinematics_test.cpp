// Inverse kinematics: FK -> IK -> FK round trips on random configurations
// of the three built-in arms, the closed form against the numeric solvers,
// unreachable poses refused with their reason, joint limits, several
// distinct solutions for the redundant arms, determinism, bad input.
#include "robot_test_support.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/robot/builtin_robots.hpp>
#include <inertigrasp/robot/inverse_kinematics.hpp>
#include <inertigrasp/robot/kinematics.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <numbers>
#include <random>
#include <thread>

namespace inertigrasp::robot {
namespace {

struct RoundTrips {
  int solved = 0;
  int total = 0;
  double worst_position = 0.0;
  double worst_orientation = 0.0;
  int contains_original = 0;  // the sampled q among the solutions
};

RoundTrips round_trips(const RobotModel& model, const IkSolver& solver, int count, std::uint64_t seed, int max_solutions = 1) {
  std::mt19937_64 random(seed);
  RoundTrips stats;
  IkOptions options;
  options.max_solutions = max_solutions;
  if (max_solutions > 1) options.min_separation = 1e-7;  // keep branches that nearly coincide
  options.random_seed = seed;
  for (int s = 0; s < count; ++s) {
    const Eigen::VectorXd q = test::random_configuration(model, random);
    const Eigen::Isometry3d target = tool_pose(model, q);
    const IkResult result = solver.solve(target, options);
    ++stats.total;
    if (!result.solved()) continue;
    ++stats.solved;
    bool found_original = false;
    for (const IkSolution& solution : result.solutions) {
      EXPECT_TRUE(model.within_limits(solution.q));
      // Independent of the solver's own check: FK again, here.
      const PoseError error = pose_error(tool_pose(model, solution.q), target);
      stats.worst_position = std::max(stats.worst_position, error.position);
      stats.worst_orientation = std::max(stats.worst_orientation, error.orientation);
      if ((solution.q - q).cwiseAbs().maxCoeff() < 1e-6) found_original = true;
    }
    stats.contains_original += found_original;
    if (!found_original && max_solutions > 1) std::printf("missing: %s\n", (std::ostringstream() << q.transpose()).str().c_str());
  }
  return stats;
}

void expect_goals(const RoundTrips& stats, const std::string& what) {
  std::printf("%s: %d / %d solved, worst errors %.2e m, %.2e rad\n", what.c_str(), stats.solved, stats.total,
              stats.worst_position, stats.worst_orientation);
  EXPECT_GE(stats.solved, static_cast<int>(0.995 * stats.total)) << what;
  EXPECT_LT(stats.worst_position, 1e-6) << what;
  EXPECT_LT(stats.worst_orientation, 1e-6) << what;
}

TEST(InverseKinematics, Pa10AnalyticRoundTripsFindEveryBranch) {
  const RobotModel pa10 = builtin_robot("pa10");
  const auto solver = make_ik_solver(pa10, "auto");
  EXPECT_EQ(solver->id(), "analytic");
  // All branches: the sampled configuration must be one of them.
  const RoundTrips stats = round_trips(pa10, *solver, 10000, 1, 64);
  expect_goals(stats, "pa10 analytic");
  EXPECT_EQ(stats.solved, stats.total);
  EXPECT_EQ(stats.contains_original, stats.total) << "original configurations missing from the branches";
}

TEST(InverseKinematics, NumericSolversRoundTrips) {
  const RobotModel pa10 = builtin_robot("pa10");
  expect_goals(round_trips(pa10, *make_ik_solver(pa10, "lm"), 2000, 2), "pa10 lm");
  expect_goals(round_trips(pa10, *make_ik_solver(pa10, "kdl-lma"), 300, 3), "pa10 kdl-lma");
  const RobotModel pa10_7 = builtin_robot("pa10-7");
  expect_goals(round_trips(pa10_7, *make_ik_solver(pa10_7, "analytic"), 2000, 4), "pa10-7 analytic");
  expect_goals(round_trips(pa10_7, *make_ik_solver(pa10_7, "lm"), 2000, 5), "pa10-7 lm");
  const RobotModel panda = builtin_robot("panda");
  const auto panda_solver = make_ik_solver(panda, "auto");
  EXPECT_EQ(panda_solver->id(), "lm");
  expect_goals(round_trips(panda, *panda_solver, 2000, 6), "panda lm");
}

// Every numeric solution of the 6-axis arm is one of the closed form's
// branches (a numeric solver must agree with the closed form).
TEST(InverseKinematics, NumericSolutionsAreAnalyticBranches) {
  const RobotModel pa10 = builtin_robot("pa10");
  const auto analytic = make_ik_solver(pa10, "analytic");
  const auto lm = make_ik_solver(pa10, "lm");
  std::mt19937_64 random(9);
  IkOptions all;
  all.max_solutions = 64;
  all.min_separation = 1e-7;
  IkOptions several;
  several.max_solutions = 4;
  several.max_attempts = 40;
  int compared = 0;
  for (int s = 0; s < 200; ++s) {
    const Eigen::Isometry3d target = tool_pose(pa10, test::random_configuration(pa10, random));
    const IkResult branches = analytic->solve(target, all);
    const IkResult numeric = lm->solve(target, several);
    ASSERT_TRUE(branches.solved());
    for (const IkSolution& n : numeric.solutions) {
      double nearest = 1e9;
      for (const IkSolution& b : branches.solutions) nearest = std::min(nearest, (n.q - b.q).cwiseAbs().maxCoeff());
      EXPECT_LT(nearest, 1e-5) << "sample " << s;
      ++compared;
    }
  }
  EXPECT_GT(compared, 400);
}

TEST(InverseKinematics, UnreachablePosesHaveReasons) {
  const RobotModel pa10 = builtin_robot("pa10");
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.5, 0.2, 0.8);
  for (const char* id : {"analytic", "lm", "kdl-lma"}) {
    const IkResult result = make_ik_solver(pa10, id)->solve(far);
    EXPECT_EQ(result.status, IkStatus::Unreachable) << id;
    EXPECT_NE(result.reason.find("beyond the arm's reach"), std::string::npos) << result.reason;
    EXPECT_TRUE(result.solutions.empty());
  }
  // Within the reach sphere, but the wrist centre is 1.13 m from the
  // shoulder and upper arm + forearm are 0.93 m.
  Eigen::Isometry3d stretched = Eigen::Isometry3d::Identity();
  stretched.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // z_T = +x
  stretched.translation() = Eigen::Vector3d(1.2, 0, 0.317);
  const IkResult analytic = make_ik_solver(pa10, "analytic")->solve(stretched);
  EXPECT_EQ(analytic.status, IkStatus::Unreachable);
  EXPECT_EQ(analytic.reason, "the wrist centre is out of the elbow's range");
  const IkResult numeric = make_ik_solver(pa10, "lm")->solve(stretched);
  EXPECT_EQ(numeric.status, IkStatus::NotFound);
  EXPECT_NE(numeric.reason.find("no solution found from 100 starts"), std::string::npos) << numeric.reason;
}

TEST(InverseKinematics, JointLimitsRespected) {
  // The PA10 with the shoulder yaw limited to +-0.3 rad.
  std::string urdf(builtin_robot_urdf("pa10"));
  const std::string wide = "lower=\"-3.0892327760299634\" upper=\"3.0892327760299634\"";
  ASSERT_NE(urdf.find(wide), std::string::npos);
  urdf.replace(urdf.find(wide), wide.size(), "lower=\"-0.3\" upper=\"0.3\"");
  const RobotModel narrow = parse_robot_urdf(urdf, "narrow-pa10", test::fast_load("flange"));
  Eigen::VectorXd q = builtin_robot_home("pa10");
  q[0] = 1.0;  // the shoulder yaw of every branch is 1.0 or 1.0 - pi
  const Eigen::Isometry3d target = tool_pose(narrow, q);
  const IkResult analytic = make_ik_solver(narrow, "analytic")->solve(target);
  EXPECT_EQ(analytic.status, IkStatus::Unreachable);
  EXPECT_NE(analytic.reason.find("violate the joint limits"), std::string::npos) << analytic.reason;
  EXPECT_FALSE(make_ik_solver(narrow, "lm")->solve(target).solved());
  EXPECT_FALSE(make_ik_solver(narrow, "kdl-lma")->solve(target).solved());
  // Every solution of every solver within the limits (round_trips checks it).
  std::mt19937_64 random(12);
  for (const char* id : {"analytic", "lm", "kdl-lma"}) {
    const auto solver = make_ik_solver(narrow, id);
    IkOptions options;
    options.max_solutions = 8;
    for (int s = 0; s < 50; ++s) {
      const IkResult result = solver->solve(tool_pose(narrow, test::random_configuration(narrow, random)), options);
      EXPECT_TRUE(result.solved()) << id;
      for (const IkSolution& solution : result.solutions) {
        EXPECT_GE(solution.q[0], -0.3) << id;
        EXPECT_LE(solution.q[0], 0.3) << id;
        EXPECT_TRUE(narrow.within_limits(solution.q)) << id;
      }
    }
  }
}

TEST(InverseKinematics, RedundantArmsGiveSeveralDistinctSolutions) {
  for (const char* name : {"pa10-7", "panda"}) {
    const RobotModel model = builtin_robot(name);
    const auto solver = make_ik_solver(model, "auto");
    IkOptions options;
    options.max_solutions = 6;
    const IkResult result = solver->solve(tool_pose(model, builtin_robot_home(name)), options);
    ASSERT_TRUE(result.solved()) << name << ": " << result.reason;
    EXPECT_EQ(result.solutions.size(), 6u) << name;
    for (std::size_t i = 0; i < result.solutions.size(); ++i)
      for (std::size_t j = i + 1; j < result.solutions.size(); ++j)
        EXPECT_GE((result.solutions[i].q - result.solutions[j].q).cwiseAbs().maxCoeff(), options.min_separation);
  }
}

TEST(InverseKinematics, SeedComesFirstAndResultsAreDeterministic) {
  const RobotModel panda = builtin_robot("panda");
  const auto solver = make_ik_solver(panda, "lm");
  const Eigen::VectorXd q = builtin_robot_home("panda");
  IkOptions options;
  options.seed = q + Eigen::VectorXd::Constant(7, 0.01);
  options.max_solutions = 3;
  const IkResult near = solver->solve(tool_pose(panda, q), options);
  ASSERT_TRUE(near.solved());
  EXPECT_LT((near.solutions.front().q - q).cwiseAbs().maxCoeff(), 0.05);

  // The closed form keeps the branch nearest the seed.
  const RobotModel pa10 = builtin_robot("pa10");
  const auto analytic = make_ik_solver(pa10, "analytic");
  std::mt19937_64 random(31);
  for (int s = 0; s < 100; ++s) {
    const Eigen::Isometry3d target = tool_pose(pa10, test::random_configuration(pa10, random));
    IkOptions all;
    all.max_solutions = 64;
    IkOptions nearest;
    nearest.seed = test::random_configuration(pa10, random);
    const IkResult every = analytic->solve(target, all);
    const IkResult one = analytic->solve(target, nearest);
    ASSERT_TRUE(one.solved());
    double best = 1e9;
    for (const IkSolution& solution : every.solutions) best = std::min(best, (solution.q - *nearest.seed).cwiseAbs().maxCoeff());
    EXPECT_NEAR((one.solutions.front().q - *nearest.seed).cwiseAbs().maxCoeff(), best, 1e-9);
  }

  IkOptions random_starts;
  random_starts.max_solutions = 4;
  random_starts.random_seed = 77;
  const Eigen::Isometry3d target = tool_pose(panda, q);
  const IkResult a = solver->solve(target, random_starts);
  const IkResult b = solver->solve(target, random_starts);
  ASSERT_EQ(a.solutions.size(), b.solutions.size());
  for (std::size_t i = 0; i < a.solutions.size(); ++i) EXPECT_EQ(a.solutions[i].q, b.solutions[i].q);
  EXPECT_EQ(a.iterations, b.iterations);
  // The locked joint's sampled values too: 60 solutions need more than the
  // branches at the first lock value (0).
  const RobotModel pa10_7 = builtin_robot("pa10-7");
  const auto srs = make_ik_solver(pa10_7, "analytic");
  const Eigen::Isometry3d srs_target = tool_pose(pa10_7, builtin_robot_home("pa10-7"));
  IkOptions many;
  many.max_solutions = 60;
  many.random_seed = 5;
  const IkResult c = srs->solve(srs_target, many);
  const IkResult d = srs->solve(srs_target, many);
  ASSERT_EQ(c.solutions.size(), 60u);
  EXPECT_GT(c.attempts, 1);
  ASSERT_EQ(c.solutions.size(), d.solutions.size());
  for (std::size_t i = 0; i < c.solutions.size(); ++i) EXPECT_EQ(c.solutions[i].q, d.solutions[i].q);
  many.random_seed = 6;
  const IkResult e = srs->solve(srs_target, many);
  EXPECT_NE(e.solutions.back().q, c.solutions.back().q);
}

// One solver shared by two threads gives what it gives serially.
TEST(InverseKinematics, SolversAreSharedAcrossThreads) {
  for (const char* name : {"pa10", "panda"}) {
    const RobotModel model = builtin_robot(name);
    std::mt19937_64 random(21);
    std::vector<Eigen::Isometry3d> targets;
    for (int s = 0; s < 20; ++s) targets.push_back(tool_pose(model, test::random_configuration(model, random)));
    for (const std::string& id : ik_solver_ids()) {
      if (ik_solver_unavailable_reason(model, id)) continue;
      const auto solver = make_ik_solver(model, id);
      IkOptions options;
      options.max_solutions = 3;
      const auto run = [&](std::size_t from, std::size_t step, std::vector<IkResult>& out) {
        for (std::size_t i = from; i < targets.size(); i += step) out[i] = solver->solve(targets[i], options);
      };
      std::vector<IkResult> serial(targets.size()), parallel(targets.size());
      run(0, 1, serial);
      std::thread other([&] { run(1, 2, parallel); });
      run(0, 2, parallel);
      other.join();
      for (std::size_t i = 0; i < targets.size(); ++i) {
        ASSERT_EQ(serial[i].solutions.size(), parallel[i].solutions.size()) << name << " " << id;
        for (std::size_t k = 0; k < serial[i].solutions.size(); ++k)
          EXPECT_EQ(serial[i].solutions[k].q, parallel[i].solutions[k].q) << name << " " << id;
      }
    }
  }
}

TEST(InverseKinematics, RefusesBadInput) {
  const RobotModel pa10 = builtin_robot("pa10");
  const auto solver = make_ik_solver(pa10);
  Eigen::Isometry3d sheared = Eigen::Isometry3d::Identity();
  sheared.linear()(0, 1) = 0.1;
  EXPECT_THROW((void)solver->solve(sheared), InputError);
  IkOptions options;
  options.max_solutions = 0;
  EXPECT_THROW((void)solver->solve(Eigen::Isometry3d::Identity(), options), InputError);
  IkOptions short_seed;
  short_seed.seed = Eigen::VectorXd::Zero(3);
  EXPECT_THROW((void)solver->solve(Eigen::Isometry3d::Identity(), short_seed), InputError);
  EXPECT_THROW((void)make_ik_solver(pa10, "ikfast"), InputError);
  try {
    (void)make_ik_solver(builtin_robot("panda"), "analytic");
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("spherical wrist"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ik_solver_unavailable_reason(pa10, "analytic"), std::nullopt);
  EXPECT_EQ(ik_solver_unavailable_reason(builtin_robot("pa10-7"), "analytic"), std::nullopt);
}

}  // namespace
}  // namespace inertigrasp::robot
