// Borst, Fischer & Hirzinger's random generator (ICRA 1999; docs/algorithms.md
// section 6): a random point inside the object and a random frame there,
// then the gripper's placement from that frame (fingertip_placement.cpp).
// For the three-finger gripper that is Borst's construction: three fingers
// closing along rays at 120 degrees in the frame's XY plane; for the paper's
// gripper and the parallel jaw it is the same ray-based placement as the
// inertia generator, so every generator yields the same grasp structure.
//
// The point is uniform in the object: the bounding box is sampled
// uniformly and the first sample that GraspObject::contains() (the solid) accepts is kept
// (at most options.interior_attempts tries). The frame is a uniformly
// random rotation (normalised Gaussian quaternion). Candidate k uses its
// own RNG seeded from (seed, k).
#include <inertigrasp/planner/fingertip_placement.hpp>
#include <inertigrasp/planner/generator.hpp>

#include "generator_internal.hpp"

#include <string>

namespace inertigrasp::planner {

namespace {

class BorstRandomGenerator final : public GraspGenerator {
 public:
  [[nodiscard]] std::string_view id() const override { return "borst-random"; }
  [[nodiscard]] std::string_view summary() const override {
    return "Borst 1999: uniform random interior point and random frame, fingers closing along its rays";
  }

  [[nodiscard]] Candidate make(const GenerationSetup& setup, std::uint64_t k, const EarlyReject&) const override {
    const GeneratorOptions& o = setup.options();
    detail::CandidateRng rng(o.seed, k);
    const geometry::Box3& box = setup.object().bounds();
    std::optional<Eigen::Vector3d> inside;
    for (int attempt = 0; attempt < o.borst.interior_attempts && !inside; ++attempt) {
      const Eigen::Vector3d u(rng.uniform(), rng.uniform(), rng.uniform());
      const Eigen::Vector3d p = box.min + u.cwiseProduct(box.extent());
      if (setup.object().contains(p)) inside = p;
    }
    if (!inside) return Candidate{std::nullopt, failure::no_interior_point};
    PlacementFrame frame;
    frame.origin = *inside;
    frame.axes = rng.rotation();
    GraspOrigin origin;
    origin.generator = std::string(id());
    origin.sample = k;
    return place_fingertips(setup, frame, origin);
  }
};

}  // namespace

const GraspGenerator& detail::borst_random_generator() {
  static const BorstRandomGenerator generator;
  return generator;
}

}  // namespace inertigrasp::planner
