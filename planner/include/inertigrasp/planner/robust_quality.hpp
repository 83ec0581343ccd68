// Grasp quality under uncertainty, by sampling (docs/algorithms.md section
// 11): the hand's pose relative to the object, the
// friction coefficient and the centre of mass are perturbed by Gaussian
// errors, the contacts are found again on the object by the planner's own
// fingertip placement from the perturbed frame (as Dex-Net 1.0 re-finds
// them, Mahler et al., ICRA 2016), and each sample is tested for force
// closure and scored by epsilon. A sample whose fingers no longer find the
// surface counts as not force closure, epsilon 0. Collision is not checked
// on the samples.
//
// These need the contact search, which lives in planner/, so they are the
// planner's report metrics (PlanOptions::report_metrics "robust-force-
// closure", "robust-epsilon", "robust-epsilon-q05", next to "clearance"),
// not members of the quality registry, which sees contacts only.
#pragma once

#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/planner/generator.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

#include <array>
#include <cstdint>
#include <string_view>

namespace inertigrasp::planner {

/// The report-metric ids of the three estimates of RobustQuality
/// (PlanOptions::report_metrics; the benchmark harness's compare_metrics).
inline constexpr std::string_view robust_force_closure_id = "robust-force-closure";  ///< force_closure_probability
inline constexpr std::string_view robust_epsilon_id = "robust-epsilon";              ///< expected_epsilon
inline constexpr std::string_view robust_epsilon_q05_id = "robust-epsilon-q05";      ///< epsilon_q05
inline constexpr std::array<std::string_view, 3> robust_metric_ids{robust_force_closure_id, robust_epsilon_id,
                                                                   robust_epsilon_q05_id};

struct RobustOptions {
  int samples = 100;                    ///< Monte Carlo samples per grasp, in [1, 100000]
  std::uint64_t seed = 0;               ///< with the candidate index: each grasp's stream
  double sigma_translation = 0.002;     ///< m, per axis, the hand relative to the object
  double sigma_rotation = 0.035;        ///< rad (about 2 degrees), per axis of a rotation vector
  double sigma_mu = 0.1;                ///< relative: mu (1 + sigma_mu N(0, 1)), clipped at 0
  double sigma_center_of_mass = 0.002;  ///< m, per axis
  friend bool operator==(const RobustOptions&, const RobustOptions&) = default;
};

/// Throws InputError naming the field for a sample count outside
/// [1, 100000] or a negative or non-finite sigma.
void validate(const RobustOptions& options);

struct RobustQuality {
  double force_closure_probability = 0.0;   ///< fraction of samples in force closure
  double force_closure_standard_error = 0.0;  ///< sqrt(p (1 - p) / N)
  double expected_epsilon = 0.0;            ///< mean epsilon, 0 for samples not in force closure
  double epsilon_standard_error = 0.0;      ///< sample standard deviation / sqrt(N)
  double epsilon_q05 = 0.0;                 ///< the lower 5 % quantile of epsilon (nearest rank)
  int samples = 0;
  int placement_failures = 0;  ///< samples whose fingertips found no surface
  double seconds = 0.0;        ///< wall clock of the whole estimate
};

/// The estimate for `grasp`, a grasp placed by `setup`'s gripper on its
/// object. `test` decides force closure and `epsilon` scores (an epsilon
/// metric: higher is better), both under `conventions` (whose reference
/// point, the centre of mass, is perturbed) and `context`. `stream`
/// selects the random stream (the planner passes the candidate index), so
/// that results do not depend on the thread that computes them.
[[nodiscard]] RobustQuality robust_quality(const GenerationSetup& setup, const Grasp& grasp,
                                           const closure::ForceClosureTest& test,
                                           const quality::QualityMetric& epsilon,
                                           const wrench::WrenchConventions& conventions,
                                           const quality::ObjectContext* context, const RobustOptions& options,
                                           std::uint64_t stream);

}  // namespace inertigrasp::planner
