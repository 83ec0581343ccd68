#include "allowed_collisions.hpp"

#include "sampling.hpp"

#include <inertigrasp/robot/kinematics.hpp>
#include <inertigrasp/robot/self_collision.hpp>

#include <numeric>

namespace inertigrasp::robot::detail {

namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

}  // namespace

AllowedCollisionMatrix structural_allowed_collisions(const RobotModelImpl& impl) {
  const int n = static_cast<int>(impl.links.size());
  std::vector<int> group(static_cast<std::size_t>(n));
  std::iota(group.begin(), group.end(), 0);
  for (const Joint& joint : impl.joints)
    if (joint.q_index < 0) group[static_cast<std::size_t>(find_root(group, joint.child_link))] = find_root(group, joint.parent_link);
  for (int i = 0; i < n; ++i) group[static_cast<std::size_t>(i)] = find_root(group, i);

  AllowedCollisionMatrix acm(n);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (group[static_cast<std::size_t>(a)] == group[static_cast<std::size_t>(b)]) acm.allow(a, b, AllowedReason::Rigid);
  for (const Joint& joint : impl.joints) {
    if (joint.q_index < 0) continue;
    const int ga = group[static_cast<std::size_t>(joint.parent_link)];
    const int gb = group[static_cast<std::size_t>(joint.child_link)];
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        if (group[static_cast<std::size_t>(a)] == ga && group[static_cast<std::size_t>(b)] == gb)
          acm.allow(a, b, AllowedReason::Adjacent);
  }
  return acm;
}

std::vector<LinkPair> checked_pairs(const RobotModelImpl& impl) {
  std::vector<LinkPair> pairs;
  const int n = static_cast<int>(impl.links.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (!impl.links[static_cast<std::size_t>(a)].shapes.empty() && !impl.links[static_cast<std::size_t>(b)].shapes.empty() &&
          !impl.acm.allowed(a, b))
        pairs.push_back({a, b});
  return pairs;
}

void add_always_colliding_pairs(const std::shared_ptr<RobotModelImpl>& impl, int samples, std::uint64_t seed) {
  if (impl->checked_pairs.empty()) return;
  const RobotModel model(impl);
  std::mt19937_64 random(seed);
  KinematicsData data(model);
  std::vector<int> hits(impl->checked_pairs.size(), 0);
  for (int s = 0; s < samples; ++s) {
    forward_kinematics(model, random_configuration(model, random), data);
    const SelfCollisionResult result = check_self_collision(model, data, /*first_hit_only=*/false);
    for (const LinkPair& pair : result.pairs)
      for (std::size_t k = 0; k < impl->checked_pairs.size(); ++k)
        if (impl->checked_pairs[k] == pair) ++hits[k];
  }
  for (std::size_t k = 0; k < impl->checked_pairs.size(); ++k)
    if (hits[k] == samples)
      impl->acm.allow(impl->checked_pairs[k].link_a, impl->checked_pairs[k].link_b, AllowedReason::AlwaysInCollision);
}

}  // namespace inertigrasp::robot::detail
