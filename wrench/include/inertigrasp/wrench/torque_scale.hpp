// The torque-scaling length rho of wrenches w = (f, tau / rho)
// (docs/algorithms.md, section 4). Its choice changes every wrench-space metric,
// so it is a named policy and every result records the policy and value.
// With a size-tied rho, Q1 is invariant to scaling the object.
#pragma once

#include <inertigrasp/core/triangle_mesh.hpp>

#include <Eigen/Core>

#include <optional>
#include <string>

namespace inertigrasp::wrench {

enum class TorqueScalePolicy {
  MaxRadius,          ///< largest distance from the CM to a vertex (GraspIt!; the default)
  BoundingBoxMedian,  ///< median of the bounding-box extents (Dex-Net)
  Gyration,           ///< radius of gyration sqrt(tr I_c / (2 m))
  Given,              ///< a length chosen by the caller
};

struct TorqueScale {
  TorqueScalePolicy policy = TorqueScalePolicy::Given;
  double value = 1.0;  ///< rho, a length (> 0)
};

[[nodiscard]] const char* to_string(TorqueScalePolicy policy);
/// Parses "max-radius", "bbox-median", "gyration" (not "given": use given_torque_scale).
[[nodiscard]] std::optional<TorqueScalePolicy> parse_torque_scale_policy(const std::string& text);

/// A caller-chosen rho; throws InputError unless finite and > 0.
[[nodiscard]] TorqueScale given_torque_scale(double rho);

/// rho by a size-tied policy for a mesh with the given mass properties
/// (inertia about the CM, mass > 0). Throws InputError for Given (no value),
/// an empty mesh or a non-positive result.
[[nodiscard]] TorqueScale torque_scale(TorqueScalePolicy policy, const geometry::TriangleMesh& mesh,
                                       const Eigen::Vector3d& center_of_mass,
                                       const Eigen::Matrix3d& inertia_about_cm, double mass);

}  // namespace inertigrasp::wrench
