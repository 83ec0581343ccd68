// The MJCF text of a simulation scene (private): the object's convex pieces
// and inertial, the hand's palm and finger bodies with their joints,
// couplings and motors, and every solver setting. Positions that depend on
// the grasp are left neutral here; each trial writes them into its model
// copy (trial_setup.cpp). Names the other sources look up are below.
#pragma once

#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/simulation/prepared_object.hpp>
#include <inertigrasp/simulation/simulation_options.hpp>

#include <string>

namespace inertigrasp::simulation::detail {

inline constexpr const char* object_name = "object";
inline constexpr const char* palm_name = "palm";

/// "finger<f>" (body, joint and motor), "finger<f>_tip<k>", "finger<f>_link<k>" (geoms).
[[nodiscard]] std::string finger_name(std::size_t f);
[[nodiscard]] std::string tip_name(std::size_t f, std::size_t k);
[[nodiscard]] std::string link_name(std::size_t f, std::size_t k);

[[nodiscard]] std::string scene_xml(const PreparedObject& object, const planner::GripperDescription& gripper,
                                    const SimulationOptions& options);

}  // namespace inertigrasp::simulation::detail
