// Building the allowed-collision matrix: the pairs the tree's structure
// makes pointless to check (rigidly joined, adjacent), then the pairs found
// in collision in every sampled configuration.
#pragma once

#include "robot_model_impl.hpp"

#include <cstdint>
#include <memory>

namespace inertigrasp::robot::detail {

/// Rigid: links joined by fixed joints or frozen ones (movable joints off
/// the chain), which never move relative to each other. Adjacent: links of
/// the two rigid groups one chain joint joins.
[[nodiscard]] AllowedCollisionMatrix structural_allowed_collisions(const RobotModelImpl& impl);

/// Pairs with shapes on both links that `impl.acm` does not skip.
[[nodiscard]] std::vector<LinkPair> checked_pairs(const RobotModelImpl& impl);

/// Samples `samples` configurations uniformly within the limits and marks
/// AlwaysInCollision every checked pair that collides in all of them.
void add_always_colliding_pairs(const std::shared_ptr<RobotModelImpl>& impl, int samples, std::uint64_t seed);

}  // namespace inertigrasp::robot::detail
