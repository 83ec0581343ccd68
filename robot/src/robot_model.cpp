#include "robot_model_impl.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <cassert>
#include <cmath>
#include <sstream>

namespace inertigrasp::robot {

const char* to_string(JointType type) {
  switch (type) {
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
    case JointType::Fixed: return "fixed";
  }
  return "?";
}

const char* to_string(CollisionShape::Kind kind) {
  switch (kind) {
    case CollisionShape::Kind::Sphere: return "sphere";
    case CollisionShape::Kind::Box: return "box";
    case CollisionShape::Kind::Cylinder: return "cylinder";
    case CollisionShape::Kind::Mesh: return "mesh";
  }
  return "?";
}

const char* to_string(AllowedReason reason) {
  switch (reason) {
    case AllowedReason::NotAllowed: return "not-allowed";
    case AllowedReason::Rigid: return "rigid";
    case AllowedReason::Adjacent: return "adjacent";
    case AllowedReason::AlwaysInCollision: return "always-in-collision";
    case AllowedReason::User: return "user";
  }
  return "?";
}

AllowedCollisionMatrix::AllowedCollisionMatrix(int links)
    : links_(links), table_(static_cast<std::size_t>(links) * static_cast<std::size_t>(links), AllowedReason::NotAllowed) {}

void AllowedCollisionMatrix::allow(int a, int b, AllowedReason reason) {
  assert(a >= 0 && b >= 0 && a < links_ && b < links_);
  table_[static_cast<std::size_t>(a * links_ + b)] = reason;
  table_[static_cast<std::size_t>(b * links_ + a)] = reason;
}

AllowedReason AllowedCollisionMatrix::reason(int a, int b) const {
  assert(a >= 0 && b >= 0 && a < links_ && b < links_);
  return table_[static_cast<std::size_t>(a * links_ + b)];
}

std::vector<AllowedPair> AllowedCollisionMatrix::allowed_pairs() const {
  std::vector<AllowedPair> pairs;
  for (int a = 0; a < links_; ++a)
    for (int b = a + 1; b < links_; ++b)
      if (allowed(a, b)) pairs.push_back({a, b, reason(a, b)});
  return pairs;
}

RobotModel::RobotModel(std::shared_ptr<const detail::RobotModelImpl> impl) : impl_(std::move(impl)) {
  assert(impl_ != nullptr);
}

const std::string& RobotModel::name() const { return impl_->name; }
const std::string& RobotModel::source() const { return impl_->source; }
const std::vector<Link>& RobotModel::links() const { return impl_->links; }
const std::vector<Joint>& RobotModel::joints() const { return impl_->joints; }

std::optional<int> RobotModel::find_link(const std::string& name) const {
  const auto it = impl_->link_by_name.find(name);
  if (it == impl_->link_by_name.end()) return std::nullopt;
  return it->second;
}

std::optional<int> RobotModel::find_joint(const std::string& name) const {
  const auto it = impl_->joint_by_name.find(name);
  if (it == impl_->joint_by_name.end()) return std::nullopt;
  return it->second;
}

int RobotModel::tool_link() const { return impl_->tool_link; }
const std::vector<int>& RobotModel::chain_links() const { return impl_->chain_links; }
const std::vector<int>& RobotModel::chain_joints() const { return impl_->chain_joints; }
int RobotModel::dof() const { return static_cast<int>(impl_->chain_joints.size()); }
const Eigen::VectorXd& RobotModel::lower_limits() const { return impl_->lower; }
const Eigen::VectorXd& RobotModel::upper_limits() const { return impl_->upper; }
const std::vector<bool>& RobotModel::continuous() const { return impl_->continuous; }
double RobotModel::reach() const { return impl_->reach; }
const AllowedCollisionMatrix& RobotModel::allowed_collisions() const { return impl_->acm; }

bool RobotModel::within_limits(const Eigen::VectorXd& q, double tolerance) const {
  if (q.size() != dof() || !q.allFinite()) return false;
  for (int i = 0; i < dof(); ++i)
    if (q[i] < impl_->lower[i] - tolerance || q[i] > impl_->upper[i] + tolerance) return false;
  return true;
}

void RobotModel::validate_configuration(const Eigen::VectorXd& q, const std::string& what) const {
  if (q.size() != dof()) {
    std::ostringstream message;
    message << what << ": expected " << dof() << " joint values for robot '" << name() << "', got " << q.size();
    throw InputError(message.str());
  }
  for (int i = 0; i < dof(); ++i)
    if (!std::isfinite(q[i])) {
      std::ostringstream message;
      message << what << ": value " << i << " (joint '" << impl_->joints[static_cast<std::size_t>(impl_->chain_joints[static_cast<std::size_t>(i)])].name
              << "') is not finite";
      throw InputError(message.str());
    }
}

}  // namespace inertigrasp::robot
