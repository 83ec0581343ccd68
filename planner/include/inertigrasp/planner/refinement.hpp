// Local refinement of a planned grasp (docs/algorithms.md section 10): a
// derivative-free optimiser moves the frame a grasp was placed from and
// re-runs the generator's fingertip placement (fingertip_placement.hpp, the
// seed paper's sub-algorithm 2) for every trial frame, maximising the
// ranking quality while the grasp stays reachable, collision-free and in
// force closure. The seed paper has no such step (it ranks the generated
// candidates only); this is the local search its section V suggests as
// future work, over the same parameters its sub-algorithm 1 samples.
//
// Parameters x = (offset, tilt_x, tilt_y, roll), relative to the start
// frame F0 = (o0, [X0 Y0 Z0]):
//   origin = o0 + offset Z0,  axes = [X0 Y0 Z0] Rz(roll) Rx(tilt_x) Ry(tilt_y)
// (the inertia generator's own composition, inertia_generator.cpp), offset in
// metres, angles in radians, each within +-range of 0. The start frame is
// the generator's frame when the grasp's GraspOrigin allows rebuilding it
// (generator "inertia": CM + offset a_k, the principal axes, tilts and roll),
// else one read off the grasp itself: origin at the grasp centre, Z0 = Z_G,
// X0 = -X_G (the first ray of sub-algorithm 2 points at the double finger).
// x = 0 then regenerates the start grasp for inertia grasps; either way the
// start grasp is kept unless a trial scores strictly better.
//
// Objective: the metric's value made "higher is better" (negated when the
// metric prefers low values); a trial frame whose placement fails or whose
// grasp a filter rejects scores start - (1 + |start|), below the start, so
// the optimisers (which do not take hidden constraints) move back. The best
// trial seen is returned, never one scoring lower than the start.
//
// Thread safety: refine_grasp is reentrant; it calls `score` from the
// calling thread only.
#pragma once

#include <inertigrasp/planner/fingertip_placement.hpp>
#include <inertigrasp/planner/generator.hpp>
#include <inertigrasp/planner/grasp.hpp>

#include <array>
#include <cstddef>
#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

namespace inertigrasp::planner {

/// NLopt's local derivative-free algorithms (Johnson, The NLopt
/// nonlinear-optimization package): COBYLA (Powell 1994), BOBYQA (Powell
/// 2009), Sbplx (Rowan 1990, subplex over Nelder-Mead).
enum class RefineMethod { Cobyla, Bobyqa, Sbplx };

/// "cobyla", "bobyqa", "sbplx".
[[nodiscard]] const char* to_string(RefineMethod method);
/// Parses the names above; throws InputError naming the accepted ones.
[[nodiscard]] RefineMethod parse_refine_method(std::string_view name);

struct RefineOptions {
  bool enabled = false;
  RefineMethod method = RefineMethod::Cobyla;
  int max_evaluations = 60;  ///< objective evaluations per grasp, in [1, 100000]
  std::size_t grasps = 1;    ///< the best this many grasps of a plan are refined (>= 1)
  /// Search box about the start frame: offset along Z0 within
  /// +-offset_range * (bounding-box diagonal), tilts within +-tilt_range,
  /// roll within +-roll_range (radians, in (0, pi]).
  double offset_range = 0.02;
  double tilt_range = std::numbers::pi / 24.0;  ///< 7.5 degrees: half the inertia generator's tilt step
  double roll_range = std::numbers::pi / 12.0;
  double relative_tolerance = 1e-4;  ///< stop when a step changes x by less (relative to the range)
};

/// Throws InputError naming the first unusable option.
void validate(const RefineOptions& options);

/// The grasp-frame parameters of a trial relative to the start frame.
struct RefineParameters {
  double offset = 0.0;  ///< metres along Z0
  double tilt_x = 0.0;  ///< radians
  double tilt_y = 0.0;
  double roll = 0.0;
};

struct RefinementReport {
  RefineMethod method = RefineMethod::Cobyla;
  double quality_before = 0.0;  ///< the metric's value of the start grasp
  double quality_after = 0.0;   ///< of the returned grasp (== before when nothing better was found)
  int evaluations = 0;          ///< objective evaluations (placement + filters + metric)
  int infeasible = 0;           ///< of those, trials without a feasible grasp
  double seconds = 0.0;         ///< wall clock
  bool improved = false;        ///< quality_after strictly better than quality_before
  bool generator_frame = false; ///< the start frame was rebuilt from the generator's parameters
  RefineParameters best;        ///< parameters of the returned grasp (zeros when not improved)
  std::string stop_reason;      ///< NLopt's return code, e.g. "maxeval reached"
};

/// The metric's value of a feasible grasp (reachable, collision-free, force
/// closure, metric decided), nullopt when a filter rejects it.
using GraspScorer = std::function<std::optional<double>(const Grasp&)>;

struct RefinedGrasp {
  Grasp grasp;  ///< the start grasp when nothing better was found
  RefinementReport report;
};

/// The frame refine_grasp starts from (see above); `generator_frame` tells
/// whether it was rebuilt from the generator's parameters.
[[nodiscard]] PlacementFrame refinement_start_frame(const GenerationSetup& setup, const Grasp& grasp,
                                                    bool* generator_frame = nullptr);

/// The frame of parameters x relative to `start`.
[[nodiscard]] PlacementFrame perturbed_frame(const PlacementFrame& start, const RefineParameters& x);

/// Refines `start` (a feasible grasp of quality `start_quality` for the
/// setup's object and gripper). higher_is_better: the metric's direction.
/// Throws InputError for invalid options or a non-finite start quality.
[[nodiscard]] RefinedGrasp refine_grasp(const GenerationSetup& setup, const Grasp& start, double start_quality,
                                        bool higher_is_better, const GraspScorer& score,
                                        const RefineOptions& options);

}  // namespace inertigrasp::planner
