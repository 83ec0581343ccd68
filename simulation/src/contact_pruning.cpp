// ContactPruning (contact_pruning.hpp).
#include "contact_pruning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace inertigrasp::simulation::detail {
namespace {

/// Slack on top of twice the last step's motion (m).
constexpr double slack = 0.0005;

Eigen::Map<const Eigen::Vector3d> position(const mjtNum* p) { return Eigen::Map<const Eigen::Vector3d>(p); }

/// MuJoCo's row-major 3x3 as an Eigen matrix.
Eigen::Matrix3d rotation(const mjtNum* xmat) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(xmat);
}

/// Distance from p to the surface-bounded solid of a hand geom (0 inside).
double distance_to_geom(const mjModel* m, const mjData* d, int g, const Eigen::Vector3d& p) {
  const Eigen::Vector3d x = position(d->geom_xpos + 3 * g);
  const mjtNum* size = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: return std::max(0.0, (p - x).norm() - size[0]);
    case mjGEOM_CAPSULE: {
      const Eigen::Vector3d axis = rotation(d->geom_xmat + 9 * g).col(2);
      const double t = std::clamp((p - x).dot(axis), -size[1], size[1]);
      return std::max(0.0, (p - (x + t * axis)).norm() - size[0]);
    }
    case mjGEOM_BOX: {
      const Eigen::Vector3d local = rotation(d->geom_xmat + 9 * g).transpose() * (p - x);
      const Eigen::Vector3d half(size[0], size[1], size[2]);
      return (local - local.cwiseMax(-half).cwiseMin(half)).norm();
    }
    default: return 0.0;  // unknown shape: never prune against it
  }
}

double rotation_angle(const Eigen::Matrix3d& R) {
  return std::acos(std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0));
}

}  // namespace

std::vector<PieceSphere> piece_spheres(const PreparedObject& object, const std::vector<int>& geoms) {
  std::vector<PieceSphere> spheres;
  const auto& pieces = object.decomposition().pieces;
  for (std::size_t k = 0; k < pieces.size() && k < geoms.size(); ++k) {
    const geometry::Box3 box = bounding_box(pieces[k].hull);
    PieceSphere s;
    s.geom = geoms[k];
    s.center_O = box.center();
    for (const Eigen::Vector3d& v : pieces[k].hull.vertices) s.radius = std::max(s.radius, (v - s.center_O).norm());
    spheres.push_back(s);
  }
  return spheres;
}

ContactPruning::ContactPruning(const mjModel* m, const std::vector<PieceSphere>& pieces,
                               const std::vector<PairRef>& pairs, int object_body)
    : pieces_(pieces), object_body_(object_body) {
  for (const PieceSphere& s : pieces_) object_extent_ = std::max(object_extent_, s.center_O.norm() + s.radius);
  for (int p = 0; p < m->npair; ++p) {
    Pair pair{};
    pair.ref = pairs[static_cast<std::size_t>(p)];
    pair.dim = m->pair_dim[p];
    pair.geom1 = m->pair_geom1[p];
    pair.geom2 = m->pair_geom2[p];
    pair.signature = m->pair_signature[p];
    std::copy_n(m->pair_solref + mjNREF * p, mjNREF, pair.solref);
    std::copy_n(m->pair_solimp + mjNIMP * p, mjNIMP, pair.solimp);
    pair.margin = m->pair_margin[p];
    pair.gap = m->pair_gap[p];
    std::copy_n(m->pair_friction + 5 * p, 5, pair.friction);
    pairs_.push_back(pair);
    if (std::find(hand_geoms_.begin(), hand_geoms_.end(), pair.ref.hand_geom) == hand_geoms_.end())
      hand_geoms_.push_back(pair.ref.hand_geom);
  }
  // Pair p's (piece, hand geom) distance lives at piece * hand geoms + slot.
  for (Pair& pair : pairs_) {
    const auto slot = std::find(hand_geoms_.begin(), hand_geoms_.end(), pair.ref.hand_geom) - hand_geoms_.begin();
    pair.ref.hand_geom = static_cast<int>(slot);
  }
  distance_.resize(pieces_.size() * hand_geoms_.size());
}

void ContactPruning::update(mjModel* m, const mjData* d) {
  // How far any point of the object, and of any hand geom, moved in the
  // last step; the next step is assumed to move at most twice as far.
  const Eigen::Vector3d x_object = position(d->xpos + 3 * object_body_);
  const Eigen::Matrix3d R_object = rotation(d->xmat + 9 * object_body_);
  double step = 0.0;
  if (!previous_.empty()) {
    const double object_motion = (x_object - previous_[0]).norm() +
                                 rotation_angle(R_object * previous_rotation_.front().transpose()) * object_extent_;
    double hand_motion = 0.0;
    for (std::size_t i = 0; i < hand_geoms_.size(); ++i) {
      const int g = hand_geoms_[i];
      hand_motion = std::max(hand_motion, (position(d->geom_xpos + 3 * g) - previous_[i + 1]).norm() +
                                              rotation_angle(rotation(d->geom_xmat + 9 * g) *
                                                             previous_rotation_[i + 1].transpose()) *
                                                  m->geom_rbound[g]);
    }
    step = object_motion + hand_motion;
  }
  previous_.assign(1, x_object);
  previous_rotation_.assign(1, R_object);
  for (const int g : hand_geoms_) {
    previous_.push_back(position(d->geom_xpos + 3 * g));
    previous_rotation_.push_back(rotation(d->geom_xmat + 9 * g));
  }
  const double reach = slack + 2.0 * step;

  // Gap between each piece's sphere and each hand geom, with the cheap
  // sphere-sphere bound first.
  const std::size_t n = hand_geoms_.size();
  for (std::size_t k = 0; k < pieces_.size(); ++k) {
    const Eigen::Vector3d c = x_object + R_object * pieces_[k].center_O;
    for (std::size_t i = 0; i < n; ++i) {
      const int g = hand_geoms_[i];
      const double spheres = (c - position(d->geom_xpos + 3 * g)).norm() - m->geom_rbound[g] - pieces_[k].radius;
      distance_[k * n + i] = spheres > reach ? spheres : distance_to_geom(m, d, g, c) - pieces_[k].radius;
    }
  }
  int kept = 0;
  for (const Pair& pair : pairs_) {
    const double gap = distance_[static_cast<std::size_t>(pair.ref.piece) * n + static_cast<std::size_t>(pair.ref.hand_geom)];
    if (gap - pair.margin > reach) continue;
    m->pair_dim[kept] = pair.dim;
    m->pair_geom1[kept] = pair.geom1;
    m->pair_geom2[kept] = pair.geom2;
    m->pair_signature[kept] = pair.signature;
    std::copy_n(pair.solref, mjNREF, m->pair_solref + mjNREF * kept);
    std::copy_n(pair.solimp, mjNIMP, m->pair_solimp + mjNIMP * kept);
    m->pair_margin[kept] = pair.margin;
    m->pair_gap[kept] = pair.gap;
    std::copy_n(pair.friction, 5, m->pair_friction + 5 * kept);
    ++kept;
  }
  m->npair = kept;
  left_out_ = pairs_.size() - static_cast<std::size_t>(kept);
}

}  // namespace inertigrasp::simulation::detail
