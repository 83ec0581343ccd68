// The description of a robot arm: its links (rigid bodies with collision
// shapes) and joints, the serial chain from the base to a named tool frame,
// and the link pairs self-collision checks skip. The seed paper (section
// IV.B) places the gripper by the arm's inverse kinematics and checks that
// the arm's motion is collision-free; this is the arm those steps work on.
//
// A RobotModel is built once (urdf_loader.hpp, builtin_robots.hpp) and is
// then immutable: copies share one description, every query is const, so a
// model may be used from many threads at once. Mutable per-thread state
// lives in KinematicsData (kinematics.hpp), the Model/Data split of the rest
// of the library.
//
// Frames and conventions (docs/robot.md has the details):
// - the base frame B is the frame of the root link (links()[0]); every pose
//   the module returns is in B, in metres;
// - joint j's frame J sits at X_PJ (the URDF <origin>) in its parent link's
//   frame P; the child link's frame is J moved by the joint: rotated by q
//   about the unit axis (revolute, continuous) or translated by q along it
//   (prismatic), so X_PC = X_PJ * motion(q);
// - the configuration q holds one value per movable joint of the chain from
//   the base to the tool link, in chain order (chain_joints()); radians or
//   metres;
// - movable joints off that chain (the fingers of a hand, say) are frozen at
//   Joint::frozen_value: 0 clamped into their limits.
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace inertigrasp::robot {

enum class JointType { Revolute, Continuous, Prismatic, Fixed };
[[nodiscard]] const char* to_string(JointType type);

/// One collision shape of a link, in the shape frame S placed at X_LS in
/// the link frame L (the URDF <collision><origin>).
struct CollisionShape {
  enum class Kind { Sphere, Box, Cylinder, Mesh };
  Kind kind = Kind::Sphere;
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();
  double radius = 0.0;  ///< Sphere and Cylinder
  double length = 0.0;  ///< Cylinder: along z_S, centred on S's origin (URDF's convention)
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};  ///< Box: full extents along x_S, y_S, z_S, centred
  /// Mesh: the triangles in S, the URDF scale applied (a surface: FCL tests
  /// its triangles, so a shape wholly inside a closed mesh is not a hit).
  std::shared_ptr<const geometry::TriangleMesh> mesh;
  std::string mesh_file;  ///< Mesh: the file it was read from
};
[[nodiscard]] const char* to_string(CollisionShape::Kind kind);

struct Link {
  std::string name;
  int parent_joint = -1;  ///< index into RobotModel::joints(); -1 for the root
  std::vector<int> child_joints;
  std::vector<CollisionShape> shapes;
};

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1;  ///< indices into RobotModel::links()
  int child_link = -1;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint frame in the parent link frame
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};           ///< unit, in J (unused when Fixed)
  /// Position limits (radians or metres): -inf/+inf for continuous joints,
  /// 0/0 for fixed ones.
  double lower = 0.0;
  double upper = 0.0;
  double max_velocity = std::numeric_limits<double>::infinity();  ///< URDF's, informative only
  int q_index = -1;            ///< position in the configuration vector; -1 off the chain or fixed
  double frozen_value = 0.0;   ///< the value used for a movable joint off the chain
};

/// Why self-collision checks skip a link pair.
enum class AllowedReason {
  NotAllowed,         ///< the pair is checked
  Rigid,              ///< joined only by fixed joints: they never move relative to each other
  Adjacent,           ///< joined by one movable joint (through fixed joints), so they touch at it
  AlwaysInCollision,  ///< in collision in every sampled configuration (RobotLoadOptions::acm_samples)
  User,               ///< named by RobotLoadOptions::allowed_link_pairs
};
[[nodiscard]] const char* to_string(AllowedReason reason);

struct AllowedPair {
  int link_a = -1;  ///< link_a < link_b
  int link_b = -1;
  AllowedReason reason = AllowedReason::NotAllowed;
};

/// Symmetric link x link table of AllowedReason.
class AllowedCollisionMatrix {
 public:
  AllowedCollisionMatrix() = default;
  explicit AllowedCollisionMatrix(int links);
  void allow(int a, int b, AllowedReason reason);
  [[nodiscard]] bool allowed(int a, int b) const { return reason(a, b) != AllowedReason::NotAllowed; }
  [[nodiscard]] AllowedReason reason(int a, int b) const;
  /// Every allowed pair, link_a < link_b, in (link_a, link_b) order.
  [[nodiscard]] std::vector<AllowedPair> allowed_pairs() const;
  [[nodiscard]] int links() const { return links_; }

 private:
  int links_ = 0;
  std::vector<AllowedReason> table_;
};

namespace detail {
struct RobotModelImpl;
}

class RobotModel {
 public:
  /// Built by the loaders (urdf_loader.hpp, builtin_robots.hpp).
  explicit RobotModel(std::shared_ptr<const detail::RobotModelImpl> impl);

  [[nodiscard]] const std::string& name() const;
  /// The input it was read from, as messages name it (a file, "builtin robot 'pa10'").
  [[nodiscard]] const std::string& source() const;

  /// Links in topological order: the root (the base) first, every parent
  /// before its children.
  [[nodiscard]] const std::vector<Link>& links() const;
  [[nodiscard]] const std::vector<Joint>& joints() const;
  [[nodiscard]] std::optional<int> find_link(const std::string& name) const;
  [[nodiscard]] std::optional<int> find_joint(const std::string& name) const;

  [[nodiscard]] int base_link() const { return 0; }
  [[nodiscard]] int tool_link() const;
  /// Links from the base to the tool, both included.
  [[nodiscard]] const std::vector<int>& chain_links() const;
  /// The movable joints of the chain, base to tool: chain_joints()[i] is the
  /// joint whose value is q[i].
  [[nodiscard]] const std::vector<int>& chain_joints() const;
  /// Number of entries of a configuration.
  [[nodiscard]] int dof() const;

  [[nodiscard]] const Eigen::VectorXd& lower_limits() const;
  [[nodiscard]] const Eigen::VectorXd& upper_limits() const;
  /// True when q has dof() finite entries within [lower - tolerance, upper + tolerance].
  [[nodiscard]] bool within_limits(const Eigen::VectorXd& q, double tolerance = 0.0) const;
  /// True for each chain joint that wraps (continuous).
  [[nodiscard]] const std::vector<bool>& continuous() const;

  /// An upper bound of the distance from the first movable joint's axis
  /// point to the tool origin over all configurations (sum of the
  /// distances between consecutive joint frames and prismatic travel).
  [[nodiscard]] double reach() const;

  [[nodiscard]] const AllowedCollisionMatrix& allowed_collisions() const;

  /// Throws InputError ("<what>: expected <dof> joint values, got <n>" or
  /// "... is not finite") unless q fits the model.
  void validate_configuration(const Eigen::VectorXd& q, const std::string& what) const;

  /// The module's own view of the model (FCL shapes, chain tables); its
  /// type is private to robot/src.
  [[nodiscard]] const detail::RobotModelImpl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const detail::RobotModelImpl> impl_;
};

}  // namespace inertigrasp::robot
