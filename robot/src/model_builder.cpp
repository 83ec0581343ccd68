#include "model_builder.hpp"

#include "allowed_collisions.hpp"
#include "fcl_geometry.hpp"
#include "robot_model_impl.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <sstream>

namespace inertigrasp::robot::detail {

namespace {

std::string quoted_list(const std::vector<std::string>& names, std::size_t at_most = 6) {
  std::string text;
  for (std::size_t i = 0; i < names.size() && i < at_most; ++i) text += (i ? ", '" : "'") + names[i] + "'";
  if (names.size() > at_most) text += ", ...";
  return text;
}

bool movable(JointType type) { return type != JointType::Fixed; }

struct Builder {
  RawRobot raw;
  const RobotLoadOptions& options;

  [[noreturn]] void refuse(const std::string& problem) const { throw InputError(raw.source + ": " + problem); }

  std::shared_ptr<RobotModelImpl> build() {
    if (raw.links.empty()) refuse("the robot has no links");
    auto impl = std::make_shared<RobotModelImpl>();
    impl->name = raw.name;
    impl->source = raw.source;

    std::unordered_map<std::string, int> raw_link;
    for (std::size_t i = 0; i < raw.links.size(); ++i)
      if (!raw_link.emplace(raw.links[i].name, static_cast<int>(i)).second)
        refuse("link '" + raw.links[i].name + "' is defined twice");

    // Parent joint of each raw link, and the children of each.
    std::vector<int> parent_joint(raw.links.size(), -1);
    std::vector<std::vector<int>> child_joints(raw.links.size());
    std::unordered_map<std::string, int> joint_names;
    for (std::size_t j = 0; j < raw.joints.size(); ++j) {
      const RawJoint& joint = raw.joints[j];
      if (!joint_names.emplace(joint.name, static_cast<int>(j)).second) refuse("joint '" + joint.name + "' is defined twice");
      const auto parent = raw_link.find(joint.parent);
      const auto child = raw_link.find(joint.child);
      if (parent == raw_link.end()) refuse("joint '" + joint.name + "' names parent link '" + joint.parent + "', which does not exist");
      if (child == raw_link.end()) refuse("joint '" + joint.name + "' names child link '" + joint.child + "', which does not exist");
      if (parent->second == child->second) refuse("joint '" + joint.name + "' joins link '" + joint.parent + "' to itself");
      int& slot = parent_joint[static_cast<std::size_t>(child->second)];
      if (slot >= 0)
        refuse("link '" + joint.child + "' is the child of two joints ('" + raw.joints[static_cast<std::size_t>(slot)].name +
               "' and '" + joint.name + "'): not a tree");
      slot = static_cast<int>(j);
      child_joints[static_cast<std::size_t>(parent->second)].push_back(static_cast<int>(j));
    }

    std::vector<std::string> roots;
    int root = -1;
    for (std::size_t i = 0; i < raw.links.size(); ++i)
      if (parent_joint[i] < 0) {
        roots.push_back(raw.links[i].name);
        root = static_cast<int>(i);
      }
    if (roots.empty()) refuse("every link has a parent joint, so the joints form a cycle and there is no root link");
    if (roots.size() > 1) refuse("several root links (" + quoted_list(roots) + "): the links must form one tree");

    // Breadth-first from the root: the model's link order (parents first).
    std::vector<int> order;  // raw link indices
    std::vector<int> new_index(raw.links.size(), -1);
    std::deque<int> queue{root};
    while (!queue.empty()) {
      const int link = queue.front();
      queue.pop_front();
      new_index[static_cast<std::size_t>(link)] = static_cast<int>(order.size());
      order.push_back(link);
      for (const int j : child_joints[static_cast<std::size_t>(link)])
        queue.push_back(raw_link.at(raw.joints[static_cast<std::size_t>(j)].child));
    }
    if (order.size() != raw.links.size()) {
      std::vector<std::string> unreached;
      for (std::size_t i = 0; i < raw.links.size(); ++i)
        if (new_index[i] < 0) unreached.push_back(raw.links[i].name);
      refuse("links " + quoted_list(unreached) + " are not connected to the root link '" + roots.front() +
             "' (their joints form a cycle)");
    }

    // Joints in the order of their child links, so joint i - 1 is link i's parent joint.
    impl->links.resize(order.size());
    impl->joints.resize(raw.joints.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      const RawLink& from = raw.links[static_cast<std::size_t>(order[i])];
      Link& link = impl->links[i];
      link.name = from.name;
      link.shapes = from.shapes;
      impl->link_by_name.emplace(link.name, static_cast<int>(i));
      if (i == 0) continue;
      const RawJoint& rj = raw.joints[static_cast<std::size_t>(parent_joint[static_cast<std::size_t>(order[i])])];
      Joint& joint = impl->joints[i - 1];
      joint.name = rj.name;
      joint.type = rj.type;
      joint.parent_link = new_index[static_cast<std::size_t>(raw_link.at(rj.parent))];
      joint.child_link = static_cast<int>(i);
      joint.X_PJ = rj.X_PJ;
      joint.axis = rj.axis;
      joint.max_velocity = rj.max_velocity;
      if (rj.type == JointType::Continuous) {
        joint.lower = -std::numeric_limits<double>::infinity();
        joint.upper = std::numeric_limits<double>::infinity();
      } else if (rj.type != JointType::Fixed) {
        joint.lower = rj.lower;
        joint.upper = rj.upper;
      }
      joint.frozen_value = movable(rj.type) ? std::clamp(0.0, joint.lower, joint.upper) : 0.0;
      link.parent_joint = static_cast<int>(i - 1);
      impl->joint_by_name.emplace(joint.name, static_cast<int>(i - 1));
    }
    for (std::size_t j = 0; j < impl->joints.size(); ++j)
      impl->links[static_cast<std::size_t>(impl->joints[j].parent_link)].child_joints.push_back(static_cast<int>(j));

    find_tool(*impl);
    build_chain(*impl);
    impl->fcl = make_fcl_geometry(impl->links);
    impl->acm = structural_allowed_collisions(*impl);
    for (const auto& [a, b] : options.allowed_link_pairs) {
      const auto ia = impl->link_by_name.find(a);
      const auto ib = impl->link_by_name.find(b);
      if (ia == impl->link_by_name.end()) refuse("allowed link pair names link '" + a + "', which does not exist");
      if (ib == impl->link_by_name.end()) refuse("allowed link pair names link '" + b + "', which does not exist");
      if (ia->second != ib->second && !impl->acm.allowed(ia->second, ib->second))
        impl->acm.allow(ia->second, ib->second, AllowedReason::User);
    }
    impl->checked_pairs = checked_pairs(*impl);
    if (options.acm_samples > 0) {
      add_always_colliding_pairs(impl, options.acm_samples, options.acm_seed);
      impl->checked_pairs = checked_pairs(*impl);
    }
    return impl;
  }

  void find_tool(RobotModelImpl& impl) const {
    if (!options.tool_link.empty()) {
      const auto it = impl.link_by_name.find(options.tool_link);
      if (it == impl.link_by_name.end())
        refuse("tool link '" + options.tool_link + "' is not a link of the robot");
      if (it->second == 0) refuse("tool link '" + options.tool_link + "' is the root link: there is no chain to it");
      impl.tool_link = it->second;
      return;
    }
    std::vector<std::string> leaves;
    int leaf = -1;
    for (std::size_t i = 1; i < impl.links.size(); ++i)
      if (impl.links[i].child_joints.empty()) {
        leaves.push_back(impl.links[i].name);
        leaf = static_cast<int>(i);
      }
    if (leaves.empty()) refuse("the robot is a single link: there is no chain to a tool");
    if (leaves.size() > 1)
      refuse("the chain from the base to the tool is ambiguous: the tree has several leaf links (" + quoted_list(leaves) +
             "); name the tool link");
    impl.tool_link = leaf;
  }

  void build_chain(RobotModelImpl& impl) const {
    for (int link = impl.tool_link; link >= 0;) {
      impl.chain_links.push_back(link);
      const int joint = impl.links[static_cast<std::size_t>(link)].parent_joint;
      link = joint < 0 ? -1 : impl.joints[static_cast<std::size_t>(joint)].parent_link;
    }
    std::reverse(impl.chain_links.begin(), impl.chain_links.end());

    Eigen::Isometry3d fixed = Eigen::Isometry3d::Identity();
    double reach = 0.0;
    for (std::size_t k = 1; k < impl.chain_links.size(); ++k) {
      const int j = impl.links[static_cast<std::size_t>(impl.chain_links[k])].parent_joint;
      Joint& joint = impl.joints[static_cast<std::size_t>(j)];
      fixed = fixed * joint.X_PJ;
      if (!movable(joint.type)) continue;
      joint.q_index = static_cast<int>(impl.chain_joints.size());
      impl.chain_joints.push_back(j);
      // Distances from the first movable joint's origin: every later fixed
      // transform's offset and every prismatic travel add at most their length.
      if (!impl.chain.steps.empty()) reach += fixed.translation().norm();
      if (joint.type == JointType::Prismatic) reach += std::max(std::abs(joint.lower), std::abs(joint.upper));
      impl.chain.steps.push_back({fixed, joint.axis, joint.type == JointType::Prismatic});
      fixed = Eigen::Isometry3d::Identity();
    }
    impl.chain.tail = fixed;
    reach += fixed.translation().norm();
    if (impl.chain_joints.empty())
      refuse("the chain from '" + impl.links[0].name + "' to the tool link '" +
             impl.links[static_cast<std::size_t>(impl.tool_link)].name + "' has no movable joint");
    impl.reach = reach;

    const auto n = static_cast<Eigen::Index>(impl.chain_joints.size());
    impl.lower.resize(n);
    impl.upper.resize(n);
    impl.continuous.assign(impl.chain_joints.size(), false);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Joint& joint = impl.joints[static_cast<std::size_t>(impl.chain_joints[static_cast<std::size_t>(i)])];
      impl.lower[i] = joint.lower;
      impl.upper[i] = joint.upper;
      impl.continuous[static_cast<std::size_t>(i)] = joint.type == JointType::Continuous;
    }
  }
};

}  // namespace

RobotModel build_robot_model(RawRobot raw, const RobotLoadOptions& options) {
  if (options.acm_samples < 0) throw InputError(raw.source + ": acm_samples must be >= 0, got " + std::to_string(options.acm_samples));
  Builder builder{std::move(raw), options};
  return RobotModel(builder.build());
}

}  // namespace inertigrasp::robot::detail
