// The Dex-Net-style baseline: an area-uniform random surface point and a
// random closing direction about its inward normal, then the gripper's
// placement (fingertip_placement.cpp) with the first contact there.
//
// Sampling (candidate k, its own RNG from (seed, k)): a triangle with
// probability proportional to its area (binary search in the setup's
// cumulative areas), a uniform point in it (barycentrics (1 - sqrt r1,
// sqrt r1 (1 - r2), sqrt r1 r2)); a closing direction d uniform on the
// spherical cap of half-angle options.approach_cone_half_angle (default
// atan(mu), the friction cone as in Dex-Net) about the inward normal; a
// grasp-plane normal Z uniform among the directions perpendicular to d.
// The frame origin is the middle of the chord from p along d to where that
// line leaves the object, and X = -d points back at p, so the placement's
// first ray finds p (P1 = p) and the other fingertips follow from the
// gripper's geometry.
#include <inertigrasp/planner/fingertip_placement.hpp>
#include <inertigrasp/planner/generator.hpp>

#include "generator_internal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace inertigrasp::planner {

namespace {

class SurfaceRandomGenerator final : public GraspGenerator {
 public:
  [[nodiscard]] std::string_view id() const override { return "surface-random"; }
  [[nodiscard]] std::string_view summary() const override {
    return "Dex-Net style: area-uniform surface point, closing direction in the friction cone about its normal";
  }

  [[nodiscard]] Candidate make(const GenerationSetup& setup, std::uint64_t k, const EarlyReject&) const override {
    const GeneratorOptions& o = setup.options();
    const geometry::TriangleMesh& mesh = setup.object().mesh();
    const std::vector<double>& cumulative = setup.cumulative_area();
    detail::CandidateRng rng(o.seed, k);
    // Area-uniform point.
    const double target = rng.uniform() * cumulative.back();
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), target);
    const auto f = static_cast<std::size_t>(std::min<std::ptrdiff_t>(it - cumulative.begin(),
                                                                      static_cast<std::ptrdiff_t>(cumulative.size()) - 1));
    const double r1 = std::sqrt(rng.uniform()), r2 = rng.uniform();
    const Eigen::Vector3d p =
        (1.0 - r1) * mesh.corner(f, 0) + r1 * (1.0 - r2) * mesh.corner(f, 1) + r1 * r2 * mesh.corner(f, 2);
    const Eigen::Vector3d inward = -geometry::unit_normal(mesh, f);
    // Closing direction on the cap about the inward normal.
    const double half_angle = o.surface.approach_cone_half_angle.value_or(std::atan(setup.mu()));
    const double cos_theta = 1.0 - rng.uniform() * (1.0 - std::cos(half_angle));
    const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
    const double phi = 2.0 * std::numbers::pi * rng.uniform();
    const Eigen::Vector3d e1 = inward.unitOrthogonal(), e2 = inward.cross(e1);
    const Eigen::Vector3d d =
        (cos_theta * inward + sin_theta * (std::cos(phi) * e1 + std::sin(phi) * e2)).normalized();
    // Grasp-plane normal perpendicular to d.
    const double psi = 2.0 * std::numbers::pi * rng.uniform();
    const Eigen::Vector3d g1 = d.unitOrthogonal(), g2 = d.cross(g1);
    const Eigen::Vector3d Z = std::cos(psi) * g1 + std::sin(psi) * g2;
    // The chord through p along d.
    const double step = 1e-9 * setup.scale();
    const std::optional<geometry::RayHit> exit = detail::first_exit(setup.object().rays(), p, d, 1e3 * step, step);
    if (!exit) return Candidate{std::nullopt, failure::no_chord};
    PlacementFrame frame;
    frame.origin = 0.5 * (p + exit->point);
    const Eigen::Vector3d X = -d;
    frame.axes.col(0) = X;
    frame.axes.col(1) = Z.cross(X);
    frame.axes.col(2) = Z;
    GraspOrigin origin;
    origin.generator = std::string(id());
    origin.sample = k;
    return place_fingertips(setup, frame, origin);
  }
};

}  // namespace

const GraspGenerator& detail::surface_random_generator() {
  static const SurfaceRandomGenerator generator;
  return generator;
}

}  // namespace inertigrasp::planner
