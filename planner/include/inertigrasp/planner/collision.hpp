// The collision filter of the seed paper (section IV.B) and the clearance it
// proposes as a third criterion: is the gripper body (gripper_body.hpp) at a
// grasp free of the object, the obstacles and the table, and how far is it
// from the obstacles and the table.
//
// A CollisionWorld is built once per (GraspObject, Environment) and is then
// immutable (the Model/Data split, docs/design.md): each query builds its own FCL
// request/result and shapes on the stack, so check() and clearance() may be
// called from many threads at once.
//
// Rules of check():
// - fingertips against the object: they touch it by construction, so each
//   is tested with the shrunk radius R_f - fingertip_tolerance; a fingertip
//   that penetrates the object (deeper than the tolerance) is caught;
// - links and palm against the object with their full size;
// - every part against every obstacle and the table (a part whose lowest
//   point is below z_O = table_height) with its full size.
// FCL tests solid shapes against the triangles of a mesh (a surface), so a
// part lying wholly inside a closed mesh touches no triangle; with
// `detect_enclosed` a point of each connected piece (fingertip centres, the
// palm centre) is also tested for inside-ness with Embree's crossing-parity
// vote (RayScene::contains), for the object and for every closed obstacle.
//
// Backends (bench/collision_bench.cpp measures them):
// - EmbreeSpheres, the default: Embree closest-point queries
//   (RayScene::closest_point_within) on the object's and each obstacle's
//   scene. Exact for the fingertips; the links are covered by a chain of
//   spheres and the palm by an adaptive subdivision into cells tested by
//   their circumscribed spheres, so it is conservative: it never misses a
//   collision and may report one when the surface passes within
//   cover_excess x (link radius, or the palm's smallest half-extent) of a
//   part (0.3 mm and 0.75 mm for the paper's gripper). Worst case: a surface
//   parallel to a palm face within that margin makes the subdivision visit
//   many cells (up to area / margin^2).
// - Fcl: FCL 0.7 BVHModel<OBBRSS> of the object and of each obstacle (in O),
//   spheres, capsules and a box against it; exact up to FCL's GJK tolerance.
// - Hybrid: fingertips by Embree, links and palm by FCL.
// Why EmbreeSpheres: a fingertip touching a finely tessellated surface
// overlaps the bounding volumes of hundreds of triangles, and FCL tests each
// one, while the closest-point query prunes by distance: on a 97k-triangle
// scan the sphere covers are about two orders of magnitude faster per check,
// and on a 12-triangle box no slower (bench/collision_bench.cpp; figures in
// docs/performance.md). The price of the margin: of the same grasps, the
// covers pass slightly fewer than Fcl (about a percentage point on the scan,
// two on the box); cover_excess trades that against speed. Fcl stays for
// exact answers (and checks the covers in the tests).
// clearance() always uses FCL distances (and the plane distance for the table).
#pragma once

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/environment.hpp>
#include <inertigrasp/planner/grasp.hpp>
#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/planner/gripper_body.hpp>
#include <inertigrasp/robot/collision_shapes.hpp>
#include <inertigrasp/robot/robot_model.hpp>

#include <optional>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace inertigrasp::planner {

enum class CollisionBackend { Fcl, EmbreeSpheres, Hybrid };
[[nodiscard]] const char* to_string(CollisionBackend backend);

struct CollisionOptions {
  /// Fingertips are tested against the object with radius R_f - this
  /// (metres); must be in [0, R_f).
  double fingertip_tolerance = 1e-4;
  /// Stop at the first collision found (the filter's use); false lists every
  /// (part, target) pair in collision (diagnostics, pictures).
  bool first_hit_only = true;
  /// Also catch parts lying wholly inside the object or a closed obstacle.
  bool detect_enclosed = true;
  CollisionBackend backend = CollisionBackend::EmbreeSpheres;
  /// EmbreeSpheres: how far (relative to the capsule radius, or to the
  /// palm's smallest half-extent) the sphere cover may bulge out of a part.
  double cover_excess = 0.05;
  /// Test the body against the object too; false tests only the obstacles
  /// and the table (the gripper approaching a grasp it will touch).
  bool include_object = true;
};

enum class CollisionTarget { Object, Obstacle, Table };
[[nodiscard]] const char* to_string(CollisionTarget target);

struct CollisionHit {
  GripperPart part;
  CollisionTarget target = CollisionTarget::Object;
  int obstacle = -1;  ///< index into Environment::obstacles when target is Obstacle
};

struct CollisionResult {
  std::vector<CollisionHit> hits;  ///< empty when collision-free
  [[nodiscard]] bool collision_free() const { return hits.empty(); }
  /// "link 1 hits the object; palm hits obstacle 0 'wall'", or "collision-free".
  [[nodiscard]] std::string describe(const Environment& environment) const;
};

/// An arm link in collision (check_arm).
struct ArmCollision {
  int link = -1;  ///< index into the robot model's links()
  CollisionTarget target = CollisionTarget::Object;
  int obstacle = -1;  ///< index into Environment::obstacles when target is Obstacle
  /// "link 'forearm' hits the table", "... obstacle 0 'wall'".
  [[nodiscard]] std::string describe(const robot::RobotModel& model, const Environment& environment) const;
};

struct ClearanceResult {
  /// Minimum distance (metres) from the gripper body to the obstacles and
  /// the table; 0 when a part touches or penetrates one; +inf when the
  /// environment has neither.
  double distance = std::numeric_limits<double>::infinity();
  GripperPart part;                              ///< the closest part (when finite)
  CollisionTarget target = CollisionTarget::Table;  ///< Obstacle or Table (when finite)
  int obstacle = -1;
};

class CollisionWorld {
 public:
  /// Builds each obstacle's BVHs in O (FCL and Embree); the object's FCL BVH
  /// is built on the first Fcl or Hybrid query (a noticeable cost on large
  /// meshes, which the default backend never pays), its Embree scene is the
  /// GraspObject's. Throws InputError for a null object or an invalid
  /// environment (validate()).
  CollisionWorld(std::shared_ptr<const geometry::GraspObject> object, Environment environment);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Which parts of the gripper collide with what. InputError for a grasp
  /// that does not fit the gripper (gripper_body()) or bad options.
  [[nodiscard]] CollisionResult check(const GripperDescription& gripper, const Grasp& grasp,
                                      const CollisionOptions& options = {}) const;
  /// The same on a body already built; `fingertip_radius_shrink` is taken
  /// from options.fingertip_tolerance.
  [[nodiscard]] CollisionResult check(const GripperBody& body, const CollisionOptions& options = {}) const;

  /// The first of an arm's posed shapes (robot/collision_shapes.hpp, in the
  /// robot's base frame, the base at X_OB in the object frame) that hits the
  /// object, an obstacle or the table, or nullopt. Exact: FCL for each shape
  /// near a target (a bounding-sphere test skips the others), plus an inside
  /// test of each shape's centre against the object's solid and the closed
  /// obstacles; below the table is a hit. Thread-safe.
  [[nodiscard]] std::optional<ArmCollision> check_arm(const robot::RobotModel& model,
                                                      const std::vector<robot::PosedShape>& shapes,
                                                      const Eigen::Isometry3d& X_OB) const;

  [[nodiscard]] ClearanceResult clearance(const GripperDescription& gripper, const Grasp& grasp) const;
  [[nodiscard]] ClearanceResult clearance(const GripperBody& body) const;

  [[nodiscard]] const geometry::GraspObject& object() const;
  [[nodiscard]] const Environment& environment() const;
  /// True when obstacle i is a closed surface (every edge shared by exactly
  /// two triangles), so that parts inside it can be detected.
  [[nodiscard]] bool obstacle_is_closed(std::size_t i) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inertigrasp::planner
