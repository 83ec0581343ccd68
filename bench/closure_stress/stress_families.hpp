// The grasp families of the closure stress experiment (docs/experiments.md,
// "Closure stress set"): random grasps, and sets built to sit on or near the
// force-closure boundary, where floating-point tests are most likely to be
// wrong. Each family is a deterministic sequence for a seed.
#pragma once

#include "random_grasps.hpp"

#include <inertigrasp/closure/force_closure.hpp>

#include <optional>
#include <random>
#include <string>
#include <vector>

namespace inertigrasp::bench {

struct StressGrasp {
  std::vector<wrench::Contact> contacts;
  closure::ClosureOptions options;  ///< reference point, torque scale, cone
  /// The answer when the construction fixes it (rank-deficient sets are
  /// never force closure); empty otherwise.
  std::optional<bool> known_force_closure;
};

/// "random": 3-6 hard contacts on spheres and boxes (tests/closure/random_grasps.hpp).
/// "friction-boundary": a random grasp in force closure with every mu
///   scaled by s* (1 + delta), s* the scale where lp-margin's verdict
///   changes (bisection to 1e-13), delta = +-10^U(-12, -3), either sign:
///   grasps at every distance from the boundary down to rounding.
/// "collinear": 3-6 hard contacts on one line, random inward normals: no
///   force system applied on a line has a moment about it, so never FC.
/// "coincident": 3-6 hard contacts at one point: no moment at all, never FC.
/// "soft-pair-boundary": two soft contacts on a sphere (normals tilted up to
///   0.5 rad from the connecting line, torsional friction), brought to the
///   boundary as friction-boundary is: where Nguyen's antipodal test and
///   the LPs meet.
[[nodiscard]] const std::vector<std::string>& stress_families();

class StressFamily {
 public:
  StressFamily(std::string family, std::uint64_t seed, int cone_edges);
  [[nodiscard]] StressGrasp next();

 private:
  StressGrasp random();
  StressGrasp soft_pair();
  /// `source` grasps until one is FC at its mu and not without friction,
  /// then moved to its boundary (see friction-boundary).
  template <typename Source>
  StressGrasp at_the_boundary(Source source);
  StressGrasp on_a_line(bool coincident);
  double uniform(double lo, double hi);

  std::string family_;
  int cone_edges_;
  test::RandomGraspGenerator random_;
  std::mt19937_64 rng_;
};

}  // namespace inertigrasp::bench
