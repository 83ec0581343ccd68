// Leaving far (piece, hand geom) pairs out of MuJoCo's collision detection
// (private). MuJoCo 2.2 runs its convex narrow phase on every pair whose
// bounding spheres meet, and the palm's sphere is large: collision
// detection was three quarters of a step on a 42-piece object, 72 narrow
// phases a step. The scene's contacts come from explicit pairs only
// (scene_xml.hpp); before each step, the pairs whose piece's bounding
// sphere is further than `reach` from the hand geom's actual shape (the
// palm's box, a fingertip sphere, a link capsule) are left out: the others
// are packed, in their order, at the front of the model's pair arrays and
// npair is set to their count. `reach` is a fixed slack plus twice the
// largest motion of the last step, so no pair left out can touch before
// the next update. Contacts arise only between touching geoms, so the
// contacts, in the same order, and the trial are exactly those of the full
// pair list.
#pragma once

#include "mujoco_support.hpp"

#include <inertigrasp/simulation/prepared_object.hpp>

#include <Eigen/Geometry>

#include <vector>

namespace inertigrasp::simulation::detail {

/// A piece's bounding sphere in the object frame, and its geom.
struct PieceSphere {
  int geom = -1;
  Eigen::Vector3d center_O = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// One per piece, in the order of the decomposition; `geoms[k]` is piece k's geom.
[[nodiscard]] std::vector<PieceSphere> piece_spheres(const PreparedObject& object, const std::vector<int>& geoms);

/// A contact pair of the model: the piece (index into the PieceSphere
/// list) and the hand geom.
struct PairRef {
  int piece = -1;
  int hand_geom = -1;
};

class ContactPruning {
 public:
  /// Takes the model's full pair list (as set up for the trial: friction
  /// and condim included) as the list to choose from. `pairs[p]` describes
  /// the model's pair p; `object_body` carries the pieces.
  ContactPruning(const mjModel* m, const std::vector<PieceSphere>& pieces, const std::vector<PairRef>& pairs,
                 int object_body);

  /// Writes the pairs that may touch in the next step into `m`, from the
  /// poses in `d` (after mj_kinematics or a step).
  void update(mjModel* m, const mjData* d);

  /// Pairs left out by the last update.
  [[nodiscard]] std::size_t left_out() const { return left_out_; }

 private:
  /// One pair's full record, as compiled.
  struct Pair {
    PairRef ref;
    int dim, geom1, geom2, signature;
    mjtNum solref[mjNREF], solimp[mjNIMP], margin, gap, friction[5];
  };
  std::vector<PieceSphere> pieces_;
  std::vector<Pair> pairs_;
  std::vector<int> hand_geoms_;  ///< distinct, in first-seen order
  int object_body_;
  double object_extent_ = 0.0;  ///< furthest piece point from the object's origin
  /// Last update's frames: the object's, then each hand geom's.
  std::vector<Eigen::Vector3d> previous_;
  std::vector<Eigen::Matrix3d> previous_rotation_;
  std::vector<double> distance_;  ///< scratch: per (piece, hand geom)
  std::size_t left_out_ = 0;
};

}  // namespace inertigrasp::simulation::detail
