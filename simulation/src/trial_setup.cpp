// set_up_trial() (trial_runner.hpp): the grasp written into a model copy.
#include "trial_runner.hpp"

#include <Eigen/Geometry>

namespace inertigrasp::simulation::detail {
namespace {

/// A geom placed by a trial: MuJoCo skips geom_pos for a geom the compiler
/// found in its body's frame, so that shortcut is turned off.
void place_geom(mjModel* m, int geom) { m->geom_sameframe[geom] = 0; }

void set_pose(mjtNum* pos, mjtNum* quat, const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  for (int i = 0; i < 3; ++i) pos[i] = X.translation()[i];
  quat[0] = q.w();
  quat[1] = q.x();
  quat[2] = q.y();
  quat[3] = q.z();
}

void set_position(mjtNum* pos, const Eigen::Vector3d& p) {
  for (int i = 0; i < 3; ++i) pos[i] = p[i];
}

/// A fingertip pair's condim and friction (tangent1, tangent2, spin, roll1,
/// roll2) from the grasp's contact model.
void set_contact_model(mjModel* m, int pair, const wrench::Contact& contact) {
  mjtNum* friction = m->pair_friction + 5 * pair;
  friction[0] = friction[1] = contact.mu;
  friction[2] = contact.model == wrench::ContactModel::SoftFinger ? contact.torsional_mu : 0.0;
  friction[3] = friction[4] = 0.0;
  switch (contact.model) {
    case wrench::ContactModel::Frictionless: m->pair_dim[pair] = 1; break;
    case wrench::ContactModel::HardFinger: m->pair_dim[pair] = 3; break;
    case wrench::ContactModel::SoftFinger: m->pair_dim[pair] = 4; break;
  }
}

}  // namespace

void set_up_trial(mjModel* m, mjData* d, const ModelIds& ids, const HandLayout& layout, const planner::Grasp& grasp,
                  const SimulationOptions& options) {
  // The object starts at X_GO: W is the grasp frame at time 0.
  {
    mjtNum* q = m->qpos0 + ids.object_qpos;
    set_pose(q, q + 3, layout.X_HO);
  }
  set_pose(m->geom_pos + 3 * ids.palm_geom, m->geom_quat + 4 * ids.palm_geom, layout.X_HP);
  place_geom(m, ids.palm_geom);

  const HandSettings& hand = options.hand;
  const double clearance = hand.opening_clearance;
  for (std::size_t f = 0; f < ids.fingers.size(); ++f) {
    const FingerIds& finger = ids.fingers[f];
    const FingerLayout& place = layout.fingers[f];
    set_pose(m->body_pos + 3 * finger.body, m->body_quat + 4 * finger.body, place.X_HF);
    for (std::size_t k = 0; k < finger.tip_geoms.size(); ++k) {
      set_position(m->geom_pos + 3 * finger.tip_geoms[k], place.tips_F[k]);
      place_geom(m, finger.tip_geoms[k]);
      // The link rises from the tip's centre to the palm along Z_G (the
      // finger frame's z), as in planner/gripper_body.hpp.
      set_position(m->geom_pos + 3 * finger.link_geoms[k],
                   place.tips_F[k] + 0.5 * layout.finger_length * Eigen::Vector3d::UnitZ());
      place_geom(m, finger.link_geoms[k]);
    }
    // The joint's 0 (MuJoCo's qpos0, its reference) is the planned centre;
    // the range stops a little short of fully open and travel_past_contact
    // beyond the planned centre.
    m->jnt_range[2 * finger.joint] = -clearance - 0.001;
    m->jnt_range[2 * finger.joint + 1] = hand.travel_past_contact;
  }
  for (std::size_t p = 0; p < ids.pairs.size(); ++p)
    if (const int tip = ids.pairs[p].tip; tip >= 0)
      set_contact_model(m, static_cast<int>(p), grasp.contacts[static_cast<std::size_t>(tip)]);

  mj_setConst(m, d);
  mj_resetData(m, d);
  // Opened back by the clearance.
  for (const FingerIds& finger : ids.fingers) d->qpos[finger.qpos] = -clearance;
  // Poses of bodies and geoms at the start (for ContactPruning); this also
  // normalises the quaternions in qpos, whether or not pruning is on.
  mj_kinematics(m, d);
}

}  // namespace inertigrasp::simulation::detail
