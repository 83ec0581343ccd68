// run_protocol() (trial_runner.hpp): close, settle, then gravity, lift,
// shake and twist, watching the object's pose in the hand.
#include "trial_runner.hpp"

#include <inertigrasp/simulation/protocol.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace inertigrasp::simulation::detail {
namespace {

Eigen::Isometry3d body_pose(const mjData* d, int body) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const mjtNum* q = d->xquat + 4 * body;
  X.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  X.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
  return X;
}

double rotation_angle(const Eigen::Matrix3d& R) {
  return Eigen::AngleAxisd(R).angle();
}

/// The first MuJoCo warning that makes a trial meaningless, or empty.
std::string fatal_warning(const mjModel* m, const mjData* d) {
  if (d->warning[mjWARN_BADQACC].number > 0) return "the simulation diverged (MuJoCo: bad acceleration)";
  if (d->warning[mjWARN_BADQPOS].number > 0) return "the simulation diverged (MuJoCo: bad position)";
  if (d->warning[mjWARN_BADQVEL].number > 0) return "the simulation diverged (MuJoCo: bad velocity)";
  if (d->warning[mjWARN_CONTACTFULL].number > 0)
    return "more contacts than solver.max_contacts = " + std::to_string(m->nconmax);
  if (d->warning[mjWARN_CNSTRFULL].number > 0)
    return "more constraint rows than solver.max_constraint_rows = " + std::to_string(m->njmax);
  return {};
}

class ProtocolRun {
 public:
  ProtocolRun(mjModel* m, mjData* d, const ModelIds& ids, const PreparedObject& object,
              const SimulationOptions& options, ContactPruning* pruning)
      : m_(m), d_(d), ids_(ids), options_(options), pruning_(pruning), mass_(object.mass().mass),
        cm_O_(object.mass().center_of_mass), command_(static_cast<std::size_t>(m->nv), 0.0),
        force_(static_cast<std::size_t>(m->nv), 0.0) {
    const double w = 2.0 * std::numbers::pi * options.hand.drive_frequency;
    kp_ = w * w;
    kd_ = 2.0 * options.hand.drive_damping_ratio * w;
    finger_of_body_.assign(static_cast<std::size_t>(m->nbody), -1);
    for (std::size_t f = 0; f < ids.fingers.size(); ++f) finger_of_body_[ids.fingers[f].body] = static_cast<int>(f);
  }

  Trial run() {
    const ProtocolOptions& p = options_.protocol;
    trial_.mass = mass_;
    trial_.grip_force = p.grip_force;
    trial_.shake_acceleration = peak_linear_acceleration(p);
    for (const FingerIds& finger : ids_.fingers) d_->ctrl[finger.actuator] = p.grip_force;

    // Close until every finger stalls, then settle: the hand at rest, the
    // object weightless.
    const HandTarget rest = hand_target(p, -1.0);
    const double dt = m_->opt.timestep;
    double stalled_for = 0.0;
    while (d_->time < p.close_time) {
      if (!step(rest, 0.0)) return finish();
      const bool slow = std::all_of(ids_.fingers.begin(), ids_.fingers.end(), [&](const FingerIds& f) {
        return std::abs(d_->qvel[f.dof]) < p.stall_speed;
      });
      stalled_for = slow ? stalled_for + dt : 0.0;
      if (stalled_for >= p.stall_time) {
        trial_.fingers_stalled = true;
        break;
      }
    }
    trial_.close_seconds = d_->time;
    const double settle_end = d_->time + p.settle_time;
    while (d_->time < settle_end)
      if (!step(rest, 0.0)) return finish();

    // The reference: the object's pose in the hand now.
    const double t_ref = d_->time;
    const Eigen::Isometry3d X_HO_ref = hand_from_object();
    const Eigen::Vector3d p_HC_ref = X_HO_ref * cm_O_;
    trial_.finger_normal_forces = finger_normal_forces();

    const double end = duration_after_reference(p);
    while (d_->time - t_ref < end) {
      const HandTarget target = hand_target(p, d_->time - t_ref);
      if (!step(target, target.gravity_scale)) return finish();
      const Eigen::Isometry3d X_HO = hand_from_object();
      const double moved = (X_HO * cm_O_ - p_HC_ref).norm();
      const double turned = rotation_angle(X_HO.linear() * X_HO_ref.linear().transpose());
      trial_.slip_translation = std::max(trial_.slip_translation, moved);
      trial_.slip_rotation = std::max(trial_.slip_rotation, turned);
      if (moved > p.max_translation || turned > p.max_rotation) {
        trial_.time_of_loss = pose_time_;
        trial_.phase_of_loss = target.phase;
        return finish();
      }
    }
    trial_.success = true;
    return finish();
  }

 private:
  /// One MuJoCo step with the hand driven towards `target` and the object's
  /// weight scaled by `weight`. False when the trial must stop (status set).
  bool step(const HandTarget& target, double weight) {
    const Eigen::Vector3d force = weight * mass_ * options_.protocol.gravity_G;
    for (int i = 0; i < 3; ++i) d_->xfrc_applied[6 * ids_.object_body + i] = force[i];
    // mj_step computes the bodies' poses (xpos, xquat) from the state it
    // starts from and then integrates: after the step they are the poses
    // at the step's start, while d->time is already its end.
    pose_time_ = d_->time;
    try {
      if (ids_.palm_mocap >= 0) {
        const Eigen::Quaterniond q(target.X_WH.linear());
        for (int i = 0; i < 3; ++i) d_->mocap_pos[3 * ids_.palm_mocap + i] = target.X_WH.translation()[i];
        mjtNum* mq = d_->mocap_quat + 4 * ids_.palm_mocap;
        mq[0] = q.w(), mq[1] = q.x(), mq[2] = q.y(), mq[3] = q.z();
        mj_step(m_, d_);
      } else {
        mj_step1(m_, d_);
        drive_palm(target);
        mj_step2(m_, d_);
      }
    } catch (const MujocoError& e) {
      trial_.status = TrialStatus::Unstable;
      trial_.reason = std::string("MuJoCo: ") + e.what();
      return false;
    }
    ++trial_.steps;
    if (const std::string warning = fatal_warning(m_, d_); !warning.empty()) {
      trial_.status = TrialStatus::Unstable;
      trial_.reason = warning + " at t = " + std::to_string(d_->time) + " s";
      return false;
    }
    pairs_ += m_->npair;
    if (pruning_) pruning_->update(m_, d_);
    const Eigen::Isometry3d X_WH = body_pose(d_, ids_.palm_body);
    trial_.hand_tracking_error =
        std::max(trial_.hand_tracking_error, (X_WH.translation() - target.X_WH.translation()).norm());
    if (options_.trajectory_every > 0 && trial_.steps % options_.trajectory_every == 0) record_pose();
    return true;
  }

  /// Computed-force control of the palm's free joint: the trajectory's
  /// acceleration plus a PD on the pose error, through MuJoCo's mass matrix
  /// (fingers held at their current travel), plus the bias forces.
  void drive_palm(const HandTarget& target) {
    const int qa = ids_.palm_qpos, da = ids_.palm_dof;
    const Eigen::Vector3d p(d_->qpos[qa], d_->qpos[qa + 1], d_->qpos[qa + 2]);
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(d_->qpos[qa + 3], d_->qpos[qa + 4], d_->qpos[qa + 5], d_->qpos[qa + 6]).normalized()
            .toRotationMatrix();
    // MuJoCo's free joint: linear velocity in W, angular velocity in the body frame.
    const Eigen::Vector3d v(d_->qvel[da], d_->qvel[da + 1], d_->qvel[da + 2]);
    const Eigen::Vector3d w = R * Eigen::Vector3d(d_->qvel[da + 3], d_->qvel[da + 4], d_->qvel[da + 5]);
    const Eigen::AngleAxisd error(target.X_WH.linear() * R.transpose());
    const Eigen::Vector3d a =
        target.acceleration + kd_ * (target.velocity - v) + kp_ * (target.X_WH.translation() - p);
    const Eigen::Vector3d alpha = R.transpose() * (target.angular_acceleration +
                                                   kd_ * (target.angular_velocity - w) +
                                                   kp_ * error.angle() * error.axis());
    std::fill(command_.begin(), command_.end(), 0.0);
    for (int i = 0; i < 3; ++i) {
      command_[static_cast<std::size_t>(da + i)] = a[i];
      command_[static_cast<std::size_t>(da + 3 + i)] = alpha[i];
    }
    mj_mulM(m_, d_, force_.data(), command_.data());
    for (int i = 0; i < 6; ++i) d_->qfrc_applied[da + i] = force_[static_cast<std::size_t>(da + i)] + d_->qfrc_bias[da + i];
  }

  Eigen::Isometry3d hand_from_object() const {
    return body_pose(d_, ids_.palm_body).inverse(Eigen::Isometry) * body_pose(d_, ids_.object_body);
  }

  void record_pose() {
    const Eigen::Isometry3d X_HO = hand_from_object();
    trial_.trajectory.push_back({pose_time_, X_HO.translation(), Eigen::Quaterniond(X_HO.linear())});
  }

  /// The finger a contact's hand geom belongs to, or -1 (the palm).
  int finger_of_contact(const mjContact& c) const {
    const int b1 = m_->geom_bodyid[c.geom1], b2 = m_->geom_bodyid[c.geom2];
    const int hand_body = b1 == ids_.object_body ? b2 : b1;
    return finger_of_body_[static_cast<std::size_t>(hand_body)];
  }

  std::vector<double> finger_normal_forces() const {
    std::vector<double> forces(ids_.fingers.size(), 0.0);
    for (int i = 0; i < d_->ncon; ++i) {
      const int f = finger_of_contact(d_->contact[i]);
      if (f < 0) continue;
      mjtNum wrench[6];
      mj_contactForce(m_, d_, i, wrench);
      forces[static_cast<std::size_t>(f)] += wrench[0];
    }
    return forces;
  }

  Trial finish() {
    trial_.pairs_per_step = trial_.steps > 0 ? static_cast<double>(pairs_) / trial_.steps : 0.0;
    trial_.sim_seconds = d_->time;
    trial_.contacts_at_end = d_->ncon;
    trial_.finger_contacts_at_end.assign(ids_.fingers.size(), 0);
    for (int i = 0; i < d_->ncon; ++i)
      if (const int f = finger_of_contact(d_->contact[i]); f >= 0) ++trial_.finger_contacts_at_end[static_cast<std::size_t>(f)];
    if (trial_.status != TrialStatus::Completed) trial_.success = false;
    return std::move(trial_);
  }

  mjModel* m_;
  mjData* d_;
  const ModelIds& ids_;
  const SimulationOptions& options_;
  ContactPruning* pruning_;
  double mass_;
  Eigen::Vector3d cm_O_;
  double kp_ = 0.0, kd_ = 0.0;
  std::vector<mjtNum> command_, force_;
  std::vector<int> finger_of_body_;
  Trial trial_;
  std::int64_t pairs_ = 0;
  double pose_time_ = 0.0;  ///< the time of the body poses in d_ (see step())
};

}  // namespace

Trial run_protocol(mjModel* m, mjData* d, const ModelIds& ids, const PreparedObject& object,
                   const SimulationOptions& options, ContactPruning* pruning) {
  return ProtocolRun(m, d, ids, object, options, pruning).run();
}

}  // namespace inertigrasp::simulation::detail
