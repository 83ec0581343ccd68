// find_ids() (trial_runner.hpp).
#include "scene_xml.hpp"
#include "trial_runner.hpp"

#include <cassert>
#include <utility>

namespace inertigrasp::simulation::detail {
namespace {

int id(const mjModel* m, mjtObj type, const std::string& name) {
  const int i = mj_name2id(m, type, name.c_str());
  assert(i >= 0 && "scene_xml() names every element the simulator looks up");
  return i;
}

}  // namespace

ModelIds find_ids(const mjModel* m, planner::GripperKind kind, HandDrive drive) {
  ModelIds ids;
  ids.object_body = id(m, mjOBJ_BODY, object_name);
  const int object_joint = id(m, mjOBJ_JOINT, object_name);
  ids.object_qpos = m->jnt_qposadr[object_joint];
  ids.object_dof = m->jnt_dofadr[object_joint];
  ids.palm_body = id(m, mjOBJ_BODY, palm_name);
  ids.palm_geom = id(m, mjOBJ_GEOM, palm_name);
  if (drive == HandDrive::FreeJoint) {
    const int palm_joint = id(m, mjOBJ_JOINT, palm_name);
    ids.palm_qpos = m->jnt_qposadr[palm_joint];
    ids.palm_dof = m->jnt_dofadr[palm_joint];
  } else {
    ids.palm_mocap = m->body_mocapid[ids.palm_body];
  }
  for (int k = 0;; ++k) {
    const int geom = mj_name2id(m, mjOBJ_GEOM, ("piece" + std::to_string(k)).c_str());
    if (geom < 0) break;
    ids.piece_geoms.push_back(geom);
  }
  const auto groups = finger_tips(kind);
  std::size_t tips = 0;
  for (const auto& g : groups) tips += g.size();
  ids.tip_geom.assign(tips, -1);
  for (std::size_t f = 0; f < groups.size(); ++f) {
    FingerIds finger;
    finger.body = id(m, mjOBJ_BODY, finger_name(f));
    finger.joint = id(m, mjOBJ_JOINT, finger_name(f));
    finger.qpos = m->jnt_qposadr[finger.joint];
    finger.dof = m->jnt_dofadr[finger.joint];
    finger.actuator = id(m, mjOBJ_ACTUATOR, finger_name(f));
    for (std::size_t k = 0; k < groups[f].size(); ++k) {
      finger.tip_geoms.push_back(id(m, mjOBJ_GEOM, tip_name(f, k)));
      finger.link_geoms.push_back(id(m, mjOBJ_GEOM, link_name(f, k)));
      ids.tip_geom[static_cast<std::size_t>(groups[f][k])] = finger.tip_geoms.back();
    }
    ids.fingers.push_back(std::move(finger));
  }
  std::vector<int> piece_of_geom(static_cast<std::size_t>(m->ngeom), -1), tip_of_geom(static_cast<std::size_t>(m->ngeom), -1);
  for (std::size_t k = 0; k < ids.piece_geoms.size(); ++k) piece_of_geom[static_cast<std::size_t>(ids.piece_geoms[k])] = static_cast<int>(k);
  for (std::size_t i = 0; i < ids.tip_geom.size(); ++i) tip_of_geom[static_cast<std::size_t>(ids.tip_geom[i])] = static_cast<int>(i);
  for (int p = 0; p < m->npair; ++p) {
    int piece = m->pair_geom1[p], hand = m->pair_geom2[p];
    if (piece_of_geom[static_cast<std::size_t>(piece)] < 0) std::swap(piece, hand);
    assert(piece_of_geom[static_cast<std::size_t>(piece)] >= 0 && "every pair joins a piece and a hand geom");
    ids.pairs.push_back({piece_of_geom[static_cast<std::size_t>(piece)], hand, tip_of_geom[static_cast<std::size_t>(hand)]});
  }
  return ids;
}

}  // namespace inertigrasp::simulation::detail
