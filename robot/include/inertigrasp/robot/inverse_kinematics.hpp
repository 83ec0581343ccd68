// Inverse kinematics: the configurations that put the tool frame at a pose
// X_BT, within the joint limits. The seed paper (section IV.B) places the
// gripper by the arm's IK; several solutions let the caller pick one whose
// arm posture is collision-free.
//
// Solvers, behind one interface, by id (docs/robot.md compares them):
// - "analytic": closed form for 6 revolute joints whose first two axes
//   intersect (a shoulder point S) and whose last three axes meet in one
//   point (a spherical wrist W), like the PA10 or a PUMA: the elbow from
//   |W - S| and the other joints from Paden-Kahan subproblems, up to 8
//   branches, plus their 2 pi copies within the limits. A 7-joint arm for
//   which locking one joint leaves such a chain (S-R-S arms: pa10-7) is
//   solved with that joint locked at sampled values (the redundancy). Each
//   branch is polished by a few Newton steps.
// - "lm": Levenberg-Marquardt on the pose error (position and rotation
//   vector, equal weights, damping = squared error + 1e-9), from the seed
//   and then from random configurations; any chain. Each descent runs
//   free of the limits, then revolute joints are shifted by whole turns
//   into them, and a solution still outside continues from its clamped
//   copy with every step clamped into the limits.
// - "kdl-lma": KDL's ChainIkSolverPos_LMA under the same restarts, limits
//   checked afterwards (revolute joints shifted by 2 pi into them when that
//   fits); for comparison.
// - "auto" (make_ik_solver's default): "analytic" when it applies, else "lm".
//
// Every solution returned has been checked by the model's forward
// kinematics: tool position within position_tolerance, orientation within
// orientation_tolerance of the target, every joint within its limits. A pose
// beyond the arm's reach is refused at once (status Unreachable, with the
// distances); "analytic" also proves when the geometry or the limits leave
// no branch; otherwise a solver that gives up says NotFound. Results are
// deterministic for a given IkOptions::random_seed. Solvers are immutable:
// solve() is const and may be called from many threads at once.
#pragma once

#include <inertigrasp/robot/robot_model.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace inertigrasp::robot {

struct IkOptions {
  /// First attempt starts here (lm, kdl-lma; the locked joint's first value
  /// for analytic on 7 joints); solutions are sorted by their distance to
  /// it (max-norm), and analytic keeps the nearest of all branches it
  /// computed. Must have dof() finite entries.
  std::optional<Eigen::VectorXd> seed;
  /// Stop once this many distinct solutions are found (>= 1).
  int max_solutions = 1;
  /// Starts tried (lm, kdl-lma: the seed, then random configurations;
  /// analytic on 7 joints: values of the locked joint). >= 1.
  int max_attempts = 100;
  /// Iterations per start (lm, kdl-lma). >= 1.
  int max_iterations = 100;
  /// Two solutions closer than this (max-norm, radians or metres) count as one.
  double min_separation = 0.1;
  std::uint64_t random_seed = 1;
  /// Checks every returned solution passes, by forward kinematics.
  double position_tolerance = 1e-6;     ///< metres
  double orientation_tolerance = 1e-6;  ///< radians
};

/// Throws InputError naming the field unless the options are usable for
/// the model (the seed's size and finiteness included).
void validate(const IkOptions& options, const RobotModel& model);

enum class IkStatus {
  Solved,       ///< at least one solution
  Unreachable,  ///< proven: beyond reach, or no branch within the geometry / limits
  NotFound,     ///< the solver gave up after max_attempts starts
};
[[nodiscard]] const char* to_string(IkStatus status);

struct IkSolution {
  Eigen::VectorXd q;
  double position_error = 0.0;     ///< metres, by forward kinematics
  double orientation_error = 0.0;  ///< radians
};

struct IkResult {
  IkStatus status = IkStatus::NotFound;
  std::string reason;  ///< empty when solved
  std::vector<IkSolution> solutions;
  int attempts = 0;    ///< starts (or locked-joint values) tried
  int iterations = 0;  ///< numeric iterations over all attempts (analytic: polishing steps)
  [[nodiscard]] bool solved() const { return status == IkStatus::Solved; }
};

class IkSolver {
 public:
  virtual ~IkSolver() = default;
  [[nodiscard]] virtual std::string_view id() const = 0;
  /// InputError for a target that is not a rigid pose or invalid options.
  [[nodiscard]] virtual IkResult solve(const Eigen::Isometry3d& X_BT, const IkOptions& options = {}) const = 0;
  [[nodiscard]] const RobotModel& model() const { return model_; }

 protected:
  explicit IkSolver(RobotModel model) : model_(std::move(model)) {}

 private:
  RobotModel model_;
};

/// "auto", "analytic", "lm", "kdl-lma".
[[nodiscard]] std::vector<std::string> ik_solver_ids();

/// Why `id` cannot solve this model ("analytic: joints 1 and 2 ... do not
/// intersect"), or nothing when it can. InputError for an unknown id.
[[nodiscard]] std::optional<std::string> ik_solver_unavailable_reason(const RobotModel& model, std::string_view id);

/// The solver `id` for the model; InputError for an unknown id or one that
/// cannot solve the model (with the reason).
[[nodiscard]] std::unique_ptr<IkSolver> make_ik_solver(const RobotModel& model, std::string_view id = "auto");

}  // namespace inertigrasp::robot
