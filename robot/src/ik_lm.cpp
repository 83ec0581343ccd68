// The "lm" solver: Levenberg-Marquardt descents (ik_common.cpp) from the
// seed and then from random configurations.
#include "ik_common.hpp"
#include "ik_solvers.hpp"
#include "sampling.hpp"

#include <random>
#include <sstream>

namespace inertigrasp::robot::detail {

namespace {

class LmSolver final : public IkSolver {
 public:
  explicit LmSolver(RobotModel model) : IkSolver(std::move(model)) {}
  [[nodiscard]] std::string_view id() const override { return "lm"; }

  [[nodiscard]] IkResult solve(const Eigen::Isometry3d& X_BT, const IkOptions& options) const override {
    validate_ik_request(model(), X_BT, options);
    SolutionCollector collector(model(), X_BT, options);
    if (auto reason = beyond_reach(model(), X_BT)) return collector.finish(IkStatus::Unreachable, *reason, 0, 0);
    std::mt19937_64 random(options.random_seed);
    int attempts = 0;
    int iterations = 0;
    int converged = 0;
    while (attempts < options.max_attempts && !collector.full()) {
      Eigen::VectorXd q = attempts == 0 && options.seed ? *options.seed : random_configuration(model(), random);
      ++attempts;
      // Unconstrained first: clamping every step stalls the descents that
      // must pass a limit (or wrap a turn) on the way, which costs restarts.
      const DescentResult descent = lm_descent(model(), X_BT, q, options.max_iterations, 1e-11, false);
      iterations += descent.iterations;
      if (!descent.converged) continue;
      ++converged;
      shift_into_limits(model(), q);
      if (!model().within_limits(q)) {
        // A solution outside the limits: continue from its clamped copy with
        // the limits enforced (solutions near a limit are found this way).
        clamp_into_limits(model(), q);
        const DescentResult inside = lm_descent(model(), X_BT, q, options.max_iterations, 1e-11, true);
        iterations += inside.iterations;
        if (!inside.converged) continue;
      }
      (void)collector.offer(std::move(q));
    }
    std::ostringstream reason;
    reason << "no solution found from " << attempts << " starts (" << converged << " converged, "
           << collector.rejected_inaccurate() << " failed the FK check)";
    return collector.finish(IkStatus::NotFound, reason.str(), attempts, iterations);
  }
};

}  // namespace

std::unique_ptr<IkSolver> make_lm_solver(const RobotModel& model) { return std::make_unique<LmSolver>(model); }

}  // namespace inertigrasp::robot::detail
