// Validation of the environment and obstacle poses (environment.hpp).
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/environment.hpp>

#include <cmath>
#include <numbers>
#include <sstream>

namespace inertigrasp::planner {
namespace {

// Loose enough for poses printed with 7 significant digits, tight enough to
// refuse any scale or shear that would change distances measurably.
constexpr double kRigidTolerance = 1e-6;

void check_rigid(const Eigen::Matrix4d& m, const std::string& what) {
  if (!m.allFinite()) throw InputError(what + ": not a rigid pose (a coefficient is not finite)");
  const Eigen::RowVector4d last = m.row(3);
  if ((last - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > kRigidTolerance)
    throw InputError(what + ": not a rigid pose (the last row must be 0 0 0 1)");
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  const double orthonormality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthonormality > kRigidTolerance) {
    std::ostringstream message;
    message << what << ": not a rigid pose (the rotation is not orthonormal: max |R^T R - I| = " << orthonormality
            << ", accepted <= " << kRigidTolerance << ")";
    throw InputError(message.str());
  }
  if (R.determinant() < 0.0)
    throw InputError(what + ": not a rigid pose (the rotation has determinant -1, a reflection; +1 is required)");
}

}  // namespace

void validate_rigid_pose(const Eigen::Isometry3d& pose, const std::string& what) { check_rigid(pose.matrix(), what); }

Eigen::Isometry3d rigid_pose_from_matrix(const Eigen::Matrix4d& matrix, const std::string& what) {
  check_rigid(matrix, what);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = matrix.topLeftCorner<3, 3>();
  pose.translation() = matrix.topRightCorner<3, 1>();
  return pose;
}

void validate(const Environment& environment) {
  for (std::size_t i = 0; i < environment.obstacles.size(); ++i) {
    const Obstacle& obstacle = environment.obstacles[i];
    const std::string what = "obstacle " + std::to_string(i) + (obstacle.name.empty() ? "" : " '" + obstacle.name + "'");
    if (obstacle.mesh.empty()) throw InputError(what + ": the mesh has no triangles");
    geometry::validate(obstacle.mesh, what.c_str());
    validate_rigid_pose(obstacle.X_OB, what + " X_OB");
  }
  if (environment.table_height && !std::isfinite(*environment.table_height))
    throw InputError("table height: not finite; a finite z_O in metres is required");
  if (environment.approach_cone) {
    const ApproachCone& cone = *environment.approach_cone;
    if (!cone.direction.allFinite() || cone.direction.norm() == 0.0)
      throw InputError("approach cone: the direction must be finite and non-zero");
    if (!std::isfinite(cone.half_angle) || cone.half_angle < 0.0 || cone.half_angle > std::numbers::pi)
      throw InputError("approach cone: half_angle = " + std::to_string(cone.half_angle) +
                       " is not accepted; radians in [0, pi] are");
  }
}

geometry::TriangleMesh mesh_in_object_frame(const Obstacle& obstacle) {
  geometry::TriangleMesh mesh = obstacle.mesh;
  for (auto& v : mesh.vertices) v = obstacle.X_OB * v;
  return mesh;
}

}  // namespace inertigrasp::planner
