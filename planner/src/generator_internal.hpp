// Pieces shared by the generator implementations (not installed): the
// per-candidate random numbers, the validation of options, the registry's
// instances and the "first exit" ray query.
#pragma once

#include <inertigrasp/geometry/ray_scene.hpp>
#include <inertigrasp/planner/fingertip_placement.hpp>
#include <inertigrasp/planner/generator.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>

namespace inertigrasp::planner::detail {

/// splitmix64's output function (Steele, Lea & Flood, OOPSLA 2014): a
/// bijective 64-bit mixer.
[[nodiscard]] constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// The private random stream of candidate k: splitmix64 seeded from
/// (seed, k), so candidates never share state and any order of k gives the
/// same numbers. Uniform doubles from the top 53 bits; normals by
/// Box-Muller (written out so results do not depend on the standard
/// library's distributions).
class CandidateRng {
 public:
  CandidateRng(std::uint64_t seed, std::uint64_t k) : state_(mix64(seed ^ mix64(k + 0x9E3779B97F4A7C15ULL))) {}

  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ULL;
    return mix64(state_);
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [-1, 1).
  double symmetric() { return 2.0 * uniform() - 1.0; }
  /// Uniform integer in [0, n), n >= 1, without modulo bias: draws below
  /// 2^64 mod n are rejected, leaving a whole number of copies of [0, n).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t rejected = (0 - n) % n;
    std::uint64_t r = next();
    while (r < rejected) r = next();
    return r % n;
  }
  /// Standard normal.
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  /// Uniform rotation (normalised Gaussian quaternion; Shoemake's method is
  /// equivalent).
  Eigen::Matrix3d rotation() {
    Eigen::Quaterniond q(normal(), normal(), normal(), normal());
    if (q.norm() < 1e-12) return Eigen::Matrix3d::Identity();
    q.normalize();
    return q.toRotationMatrix();
  }

 private:
  std::uint64_t state_;
};

/// Length of the inertia generator's sequence: 3 axes x signs x rolls x
/// tilt pairs x offsets (options not validated).
[[nodiscard]] inline std::uint64_t inertia_sequence_size(const InertiaGridOptions& o) {
  const auto tilt_side = static_cast<std::uint64_t>(2 * o.tilt_steps + 1);
  return 3ULL * (o.both_z_signs ? 2ULL : 1ULL) * static_cast<std::uint64_t>(o.roll_steps) * tilt_side * tilt_side *
         static_cast<std::uint64_t>(2 * o.offset_steps + 1);
}

/// Throws InputError naming the first unusable option.
void validate_generator_options(const GeneratorOptions& options);
/// Throws InputError naming the first unusable gripper number the
/// generators rely on (fingertip radius, finger spacing, openings).
void validate_gripper_for_generation(const GripperDescription& gripper);

/// The first point where the ray origin + t dir (t >= tmin, dir unit)
/// leaves the object: the first hit whose outward normal has n.dir > 0.
/// Entry hits (the origin is outside) are stepped over.
[[nodiscard]] std::optional<geometry::RayHit> first_exit(const geometry::RayScene& scene,
                                                        const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                                        double tmin, double step_over);

/// place_fingertips (fingertip_placement.hpp) calling `early` (when not
/// null and not empty) after each fingertip centre is fixed; stops with
/// Candidate::early set when it returns a verdict.
[[nodiscard]] Candidate place_fingertips(const GenerationSetup& setup, const PlacementFrame& frame,
                                         const GraspOrigin& origin, const EarlyReject* early);

const GraspGenerator& inertia_generator();
const GraspGenerator& borst_random_generator();
const GraspGenerator& surface_random_generator();

}  // namespace inertigrasp::planner::detail
