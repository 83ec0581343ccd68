// The "analytic" solver: closed-form IK in the product-of-exponentials form
// X_BT(q) = exp(xi_1 q_1) ... exp(xi_6 q_6) M, for 6 revolute joints with
// axes 1 and 2 meeting at a shoulder point S and axes 4, 5, 6 meeting at a
// wrist point W (Paden-Kahan subproblems, as in Murray, Li and Sastry, "A
// Mathematical Introduction to Robotic Manipulation", 1994, section 3.3):
//   g = X_BT M^-1 moves W to W_t = g W, and rotations about axes through S
//   keep |p - S|, so |exp(xi_3 q_3) W - S| = |W_t - S| gives q_3
//   (subproblem 3, up to 2);
//   exp(xi_1 q_1) exp(xi_2 q_2) exp(xi_3 q_3) W = W_t gives q_1, q_2
//   (subproblem 2, up to 2);
//   h = (e1 e2 e3)^-1 g fixes W; a point on axis 6 gives q_4, q_5
//   (subproblem 2), a point off it q_6 (subproblem 1).
// A 7-joint arm is solved with one joint locked at a value: its twist then
// moves the later axes, exp(xi_L c) exp(xi_k q) = exp(Ad xi_k q) exp(xi_L c).
#include "ik_common.hpp"
#include "ik_solvers.hpp"
#include "sampling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

namespace inertigrasp::robot::detail {

namespace {

constexpr double kTurn = 2.0 * std::numbers::pi;
// Geometry tolerances: axes closer than this (metres) meet; directions with
// a cross product below it are parallel.
constexpr double kMeet = 1e-9;

struct Axis {
  Eigen::Vector3d w{Eigen::Vector3d::UnitZ()};  ///< unit direction
  Eigen::Vector3d r{Eigen::Vector3d::Zero()};   ///< a point on it
};

Eigen::Isometry3d twist(const Axis& a, double theta) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(theta, a.w).toRotationMatrix();
  X.translation() = a.r - X.linear() * a.r;
  return X;
}

double line_distance(const Axis& a, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p - a.r;
  return (d - a.w * a.w.dot(d)).norm();
}

// The point where two non-parallel lines meet, if they do.
std::optional<Eigen::Vector3d> meet(const Axis& a, const Axis& b) {
  const Eigen::Vector3d n = a.w.cross(b.w);
  if (n.norm() < kMeet) return std::nullopt;
  // Closest points: a.r + s a.w and b.r + t b.w.
  const Eigen::Vector3d d = b.r - a.r;
  const double s = d.cross(b.w).dot(n) / n.squaredNorm();
  const double t = d.cross(a.w).dot(n) / n.squaredNorm();
  const Eigen::Vector3d pa = a.r + s * a.w;
  const Eigen::Vector3d pb = b.r + t * b.w;
  if ((pa - pb).norm() > kMeet) return std::nullopt;
  return 0.5 * (pa + pb);
}

// Subproblem 1: the angle about `a` that takes p to q (in projection on the
// plane normal to the axis; 0 when p lies on the axis).
double subproblem1(const Axis& a, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const Eigen::Vector3d u = p - a.r;
  const Eigen::Vector3d v = q - a.r;
  const Eigen::Vector3d up = u - a.w * a.w.dot(u);
  const Eigen::Vector3d vp = v - a.w * a.w.dot(v);
  return std::atan2(a.w.dot(up.cross(vp)), up.dot(vp));
}

// Subproblem 2: exp(w1 t1) exp(w2 t2) p = q for axes meeting at c; up to 2.
int subproblem2(const Eigen::Vector3d& w1, const Eigen::Vector3d& w2, const Eigen::Vector3d& c, const Eigen::Vector3d& p,
                const Eigen::Vector3d& q, std::array<std::array<double, 2>, 2>& out) {
  const Eigen::Vector3d u = p - c;
  const Eigen::Vector3d v = q - c;
  const double k = w1.dot(w2);
  const double denominator = k * k - 1.0;
  const double alpha = (k * w2.dot(u) - w1.dot(v)) / denominator;
  const double beta = (k * w1.dot(v) - w2.dot(u)) / denominator;
  const Eigen::Vector3d n = w1.cross(w2);
  const double gamma2 = (u.squaredNorm() - alpha * alpha - beta * beta - 2.0 * alpha * beta * k) / n.squaredNorm();
  // Rounding near the boundary of the reachable set: a slightly negative
  // gamma^2 is a double root (the FK check judges the result).
  const double scale = std::max(1.0, u.squaredNorm());
  if (gamma2 < -1e-9 * scale) return 0;
  const double gamma = gamma2 > 1e-14 * scale ? std::sqrt(gamma2) : 0.0;
  const int count = gamma > 0.0 ? 2 : 1;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d z = alpha * w1 + beta * w2 + (i == 0 ? gamma : -gamma) * n;
    out[static_cast<std::size_t>(i)][1] = subproblem1({w2, c}, c + u, c + z);
    out[static_cast<std::size_t>(i)][0] = subproblem1({w1, c}, c + z, c + v);
  }
  return count;
}

// Subproblem 3: the angles about `a` that put p at distance delta from q;
// up to 2.
int subproblem3(const Axis& a, const Eigen::Vector3d& p, const Eigen::Vector3d& q, double delta, std::array<double, 2>& out) {
  const Eigen::Vector3d u = p - a.r;
  const Eigen::Vector3d v = q - a.r;
  const Eigen::Vector3d up = u - a.w * a.w.dot(u);
  const Eigen::Vector3d vp = v - a.w * a.w.dot(v);
  const double axial = a.w.dot(p - q);
  const double delta_p2 = delta * delta - axial * axial;
  const double nu = up.norm();
  const double nv = vp.norm();
  if (nu * nv < kMeet) return 0;  // excluded by the structure check
  const double theta0 = std::atan2(a.w.dot(up.cross(vp)), up.dot(vp));
  const double c = (nu * nu + nv * nv - delta_p2) / (2.0 * nu * nv);
  if (c > 1.0 + 1e-9 || c < -1.0 - 1e-9) return 0;
  const double phi = std::acos(std::clamp(c, -1.0, 1.0));
  out[0] = theta0 + phi;
  out[1] = theta0 - phi;
  return phi > 1e-12 ? 2 : 1;
}

// The six axes (reference configuration) and M of a 6R chain.
struct SixAxes {
  std::array<Axis, 6> axes;
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  Eigen::Vector3d S{Eigen::Vector3d::Zero()};
  Eigen::Vector3d W{Eigen::Vector3d::Zero()};
};

// Why these axes do not fit the closed form, or nothing (S and W filled).
std::optional<std::string> structure(SixAxes& six) {
  const auto& a = six.axes;
  const auto s = meet(a[0], a[1]);
  if (!s) return "the first two joint axes do not intersect";
  const auto w = meet(a[3], a[4]);
  if (!w) return "the last three joint axes do not meet in one point (no spherical wrist)";
  if (line_distance(a[5], *w) > kMeet || a[4].w.cross(a[5].w).norm() < kMeet)
    return "the last three joint axes do not meet in one point (no spherical wrist)";
  if (line_distance(a[2], *s) < 1e-6) return "the third joint axis passes through the shoulder point, so it cannot set the elbow";
  if (line_distance(a[2], *w) < 1e-6) return "the wrist centre lies on the third joint axis";
  six.S = *s;
  six.W = *w;
  return std::nullopt;
}

// Every branch for target g = X_BT M^-1, as 6 angles in (-pi, pi].
void branches(const SixAxes& six, const Eigen::Isometry3d& X_BT, std::vector<std::array<double, 6>>& out, int& elbow_failures,
              int& shoulder_failures) {
  out.clear();
  const auto& a = six.axes;
  const Eigen::Isometry3d g = X_BT * six.M.inverse();
  const Eigen::Vector3d W_t = g * six.W;
  std::array<double, 2> q3;
  const int n3 = subproblem3(a[2], six.W, six.S, (W_t - six.S).norm(), q3);
  if (n3 == 0) ++elbow_failures;
  for (int i3 = 0; i3 < n3; ++i3) {
    const Eigen::Isometry3d e3 = twist(a[2], q3[static_cast<std::size_t>(i3)]);
    std::array<std::array<double, 2>, 2> q12;
    const int n12 = subproblem2(a[0].w, a[1].w, six.S, e3 * six.W, W_t, q12);
    if (n12 == 0) ++shoulder_failures;
    for (int i12 = 0; i12 < n12; ++i12) {
      const auto& [q1, q2] = q12[static_cast<std::size_t>(i12)];
      const Eigen::Isometry3d h = (twist(a[0], q1) * twist(a[1], q2) * e3).inverse() * g;
      const Eigen::Vector3d on_axis6 = six.W + a[5].w;
      std::array<std::array<double, 2>, 2> q45;
      const int n45 = subproblem2(a[3].w, a[4].w, six.W, on_axis6, h * on_axis6, q45);
      for (int i45 = 0; i45 < n45; ++i45) {
        const auto& [q4, q5] = q45[static_cast<std::size_t>(i45)];
        const Eigen::Vector3d off_axis6 = six.W + a[5].w.unitOrthogonal();
        const Eigen::Isometry3d rest = (twist(a[3], q4) * twist(a[4], q5)).inverse() * h;
        const double q6 = subproblem1({a[5].w, six.W}, off_axis6, rest * off_axis6);
        out.push_back({q1, q2, q3[static_cast<std::size_t>(i3)], q4, q5, q6});
      }
    }
  }
}

// All copies of q shifted by whole turns per joint that fit the limits
// (continuous joints keep their value).
void turn_copies(const RobotModel& model, const Eigen::VectorXd& q, std::vector<Eigen::VectorXd>& out) {
  out.assign(1, q);
  for (int i = 0; i < model.dof(); ++i) {
    if (model.continuous()[static_cast<std::size_t>(i)]) continue;
    const double lo = model.lower_limits()[i] - 1e-9;
    const double hi = model.upper_limits()[i] + 1e-9;
    std::vector<Eigen::VectorXd> next;
    for (const Eigen::VectorXd& base : out)
      for (int k = -2; k <= 2; ++k) {
        const double value = base[i] + k * kTurn;
        if (value < lo || value > hi) continue;
        Eigen::VectorXd copy = base;
        copy[i] = value;
        next.push_back(std::move(copy));
      }
    out = std::move(next);
    if (out.empty()) return;
  }
}

class AnalyticSolver final : public IkSolver {
 public:
  AnalyticSolver(const RobotModel& model, int locked) : IkSolver(model), locked_(locked) {
    const Chain& chain = model.impl().chain;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    for (const ChainStep& step : chain.steps) {
      X = X * step.fixed;
      all_axes_.push_back({X.linear() * step.axis, X.translation()});
    }
    M_ = X * chain.tail;
  }

  [[nodiscard]] std::string_view id() const override { return "analytic"; }

  /// The six free axes and M with joint `locked` at `value` (all six when
  /// nothing is locked).
  [[nodiscard]] SixAxes six_axes(double value) const {
    SixAxes six;
    Eigen::Isometry3d lock = Eigen::Isometry3d::Identity();
    if (locked_ >= 0) lock = twist(all_axes_[static_cast<std::size_t>(locked_)], value);
    std::size_t k = 0;
    for (int i = 0; i < static_cast<int>(all_axes_.size()); ++i) {
      if (i == locked_) continue;
      Axis axis = all_axes_[static_cast<std::size_t>(i)];
      if (locked_ >= 0 && i > locked_) {
        axis.w = lock.linear() * axis.w;
        axis.r = lock * axis.r;
      }
      six.axes[k++] = axis;
    }
    six.M = lock * M_;
    (void)structure(six);
    return six;
  }

  [[nodiscard]] IkResult solve(const Eigen::Isometry3d& X_BT, const IkOptions& options) const override {
    validate_ik_request(model(), X_BT, options);
    SolutionCollector collector(model(), X_BT, options);
    if (auto reason = beyond_reach(model(), X_BT)) return collector.finish(IkStatus::Unreachable, *reason, 0, 0);
    std::mt19937_64 random(options.random_seed);
    std::vector<std::array<double, 6>> found;
    std::vector<Eigen::VectorXd> copies;
    int attempts = 0;
    int iterations = 0;
    int elbow_failures = 0;
    int shoulder_failures = 0;
    int candidates = 0;
    const int lock_attempts = locked_ >= 0 ? options.max_attempts : 1;
    // With a seed every branch of a lock value is offered, so that the
    // nearest ones are kept (finish() sorts, then truncates).
    const bool stop_early = !options.seed;
    while (attempts < lock_attempts && !collector.full()) {
      double value = 0.0;
      if (locked_ >= 0) {
        const double lo = sampling_lower(model(), locked_);
        const double hi = sampling_upper(model(), locked_);
        value = attempts == 0 ? std::clamp(options.seed ? (*options.seed)[locked_] : 0.0, lo, hi)
                              : lo + (hi - lo) * uniform01(random);
      }
      ++attempts;
      branches(six_axes(value), X_BT, found, elbow_failures, shoulder_failures);
      for (const auto& branch : found) {
        Eigen::VectorXd q(model().dof());
        for (int i = 0, k = 0; i < model().dof(); ++i) q[i] = i == locked_ ? value : branch[static_cast<std::size_t>(k++)];
        turn_copies(model(), q, copies);
        for (Eigen::VectorXd& copy : copies) {
          ++candidates;
          // A few Newton steps take rounding near singular poses back to
          // full accuracy (the locked joint moves a little too).
          iterations += lm_descent(model(), X_BT, copy, 8, 1e-13).iterations;
          (void)collector.offer(std::move(copy));
          if (stop_early && collector.full()) break;
        }
        if (stop_early && collector.full()) break;
      }
    }
    std::ostringstream reason;
    if (locked_ < 0) {
      // One closed form: what it found is all there is, unless rounding
      // spoilt a branch (the FK check then says so).
      if (found.empty()) {
        reason << (elbow_failures ? "the wrist centre is out of the elbow's range"
                                  : "the shoulder cannot bring the wrist centre onto the target");
        return collector.finish(IkStatus::Unreachable, reason.str(), attempts, iterations);
      }
      if (collector.rejected_inaccurate() == 0) {
        reason << "all " << found.size() << " closed-form branches violate the joint limits";
        return collector.finish(IkStatus::Unreachable, reason.str(), attempts, iterations);
      }
    }
    reason << "no solution within the limits from " << attempts << (locked_ >= 0 ? " values of the locked joint" : " attempt")
           << " (" << candidates << " candidates within the limits, " << collector.rejected_inaccurate()
           << " failed the FK check)";
    return collector.finish(IkStatus::NotFound, reason.str(), attempts, iterations);
  }

 private:
  int locked_ = -1;
  std::vector<Axis> all_axes_;
  Eigen::Isometry3d M_ = Eigen::Isometry3d::Identity();
};

// The joint to lock for a 7-joint arm: the first, nearest the middle, that
// leaves a chain of the closed form (checked at two lock values).
struct Applicability {
  std::optional<std::string> reason;
  int locked = -1;
};

Applicability applicability(const RobotModel& model) {
  const int n = model.dof();
  if (n != 6 && n != 7) return {"the closed form needs 6 joints (or 7 with one locked), the chain has " + std::to_string(n), -1};
  for (int i = 0; i < n; ++i)
    if (model.impl().chain.steps[static_cast<std::size_t>(i)].prismatic)
      return {"the closed form needs revolute joints, joint " + std::to_string(i + 1) + " is prismatic", -1};
  if (n == 6) {
    const AnalyticSolver probe(model, -1);
    SixAxes six = probe.six_axes(0.0);
    if (auto why = structure(six)) return {*why, -1};
    return {std::nullopt, -1};
  }
  std::vector<int> order(7);
  for (int i = 0; i < 7; ++i) order[static_cast<std::size_t>(i)] = i;
  std::stable_sort(order.begin(), order.end(), [](int a, int b) { return std::abs(2 * a - 6) < std::abs(2 * b - 6); });
  for (const int lock : order) {
    const AnalyticSolver probe(model, lock);
    SixAxes at0 = probe.six_axes(0.0);
    SixAxes at1 = probe.six_axes(1.0);
    if (!structure(at0) && !structure(at1)) return {std::nullopt, lock};
  }
  return {"no joint can be locked to leave 6 joints with intersecting shoulder axes and a spherical wrist", -1};
}

}  // namespace

std::optional<std::string> analytic_unavailable_reason(const RobotModel& model) { return applicability(model).reason; }

std::unique_ptr<IkSolver> make_analytic_solver(const RobotModel& model) {
  return std::make_unique<AnalyticSolver>(model, applicability(model).locked);
}

}  // namespace inertigrasp::robot::detail
