// The "kdl-lma" solver: KDL 1.5's ChainIkSolverPos_LMA on a KDL chain built
// from the model's chain (a fixed segment per F_k, a joint segment per
// movable joint), with equal weights on position and rotation, under the
// same restarts as "lm". KDL solvers keep state, so each solve builds its
// own, on its own copy of the chain: KDL 1.5.1 (Debian 12) caches the last
// joint rotation in mutable members of KDL::Joint, so two threads posing
// one chain race (fixed upstream in 1.5.2, "(Joint) make thread safe"),
// which showed as solutions differing in their last bits between a serial
// and a two-thread run. Copying 15 segments is small next to a solve.
#include "ik_common.hpp"
#include "ik_solvers.hpp"
#include "sampling.hpp"

#include <kdl/chain.hpp>
#include <kdl/chainiksolverpos_lma.hpp>

#include <random>
#include <sstream>

namespace inertigrasp::robot::detail {

namespace {

KDL::Frame to_kdl(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}

KDL::Chain to_kdl(const Chain& chain) {
  KDL::Chain result;
  for (const ChainStep& step : chain.steps) {
    result.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), to_kdl(step.fixed)));
    const KDL::Vector axis(step.axis.x(), step.axis.y(), step.axis.z());
    result.addSegment(KDL::Segment(
        KDL::Joint(KDL::Vector::Zero(), axis, step.prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis), KDL::Frame::Identity()));
  }
  result.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), to_kdl(chain.tail)));
  return result;
}

class KdlLmaSolver final : public IkSolver {
 public:
  explicit KdlLmaSolver(const RobotModel& model) : IkSolver(model), chain_(to_kdl(model.impl().chain)) {}
  [[nodiscard]] std::string_view id() const override { return "kdl-lma"; }

  [[nodiscard]] IkResult solve(const Eigen::Isometry3d& X_BT, const IkOptions& options) const override {
    validate_ik_request(model(), X_BT, options);
    SolutionCollector collector(model(), X_BT, options);
    if (auto reason = beyond_reach(model(), X_BT)) return collector.finish(IkStatus::Unreachable, *reason, 0, 0);
    Eigen::Matrix<double, 6, 1> weights = Eigen::Matrix<double, 6, 1>::Ones();
    const KDL::Chain chain = chain_;  // the solver keeps a reference to it
    KDL::ChainIkSolverPos_LMA solver(chain, weights, 1e-11, options.max_iterations, 1e-15);
    const KDL::Frame target = to_kdl(X_BT);
    std::mt19937_64 random(options.random_seed);
    const auto n = static_cast<unsigned>(model().dof());
    KDL::JntArray start(n), out(n);
    int attempts = 0;
    int iterations = 0;
    while (attempts < options.max_attempts && !collector.full()) {
      const Eigen::VectorXd q0 = attempts == 0 && options.seed ? *options.seed : random_configuration(model(), random);
      ++attempts;
      start.data = q0;
      // Whatever KDL returns (converged or not) goes to the collector, whose
      // FK check decides.
      (void)solver.CartToJnt(start, target, out);
      iterations += solver.lastNrOfIter;
      Eigen::VectorXd q = out.data;
      shift_into_limits(model(), q);  // LMA ignores limits
      (void)collector.offer(std::move(q));
    }
    std::ostringstream reason;
    reason << "no solution found from " << attempts << " starts (" << collector.rejected_out_of_limits()
           << " outside the joint limits, " << collector.rejected_inaccurate() << " failed the FK check)";
    return collector.finish(IkStatus::NotFound, reason.str(), attempts, iterations);
  }

 private:
  KDL::Chain chain_;
};

}  // namespace

std::unique_ptr<IkSolver> make_kdl_lma_solver(const RobotModel& model) { return std::make_unique<KdlLmaSolver>(model); }

}  // namespace inertigrasp::robot::detail
