// Quality under uncertainty by sampling (robust_quality.hpp).
#include <inertigrasp/planner/robust_quality.hpp>

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/fingertip_placement.hpp>
#include <inertigrasp/planner/refinement.hpp>

#include "generator_internal.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace inertigrasp::planner {

void validate(const RobustOptions& o) {
  if (o.samples < 1 || o.samples > 100000)
    throw InputError("robust samples = " + std::to_string(o.samples) + ": must be in [1, 100000]");
  const auto sigma = [](double value, const char* name) {
    if (!(std::isfinite(value) && value >= 0.0))
      throw InputError(std::string("robust ") + name + " = " + std::to_string(value) + ": must be finite and >= 0");
  };
  sigma(o.sigma_translation, "sigma_translation");
  sigma(o.sigma_rotation, "sigma_rotation");
  sigma(o.sigma_mu, "sigma_mu");
  sigma(o.sigma_center_of_mass, "sigma_center_of_mass");
}

RobustQuality robust_quality(const GenerationSetup& setup, const Grasp& grasp, const closure::ForceClosureTest& test,
                             const quality::QualityMetric& epsilon, const wrench::WrenchConventions& conventions,
                             const quality::ObjectContext* context, const RobustOptions& options,
                             std::uint64_t stream) {
  validate(options);
  const auto start = std::chrono::steady_clock::now();
  const PlacementFrame frame = refinement_start_frame(setup, grasp);
  detail::CandidateRng random(options.seed, stream);
  const auto gaussian3 = [&](double sigma) {
    const double x = random.normal(), y = random.normal(), z = random.normal();
    return Eigen::Vector3d(sigma * x, sigma * y, sigma * z);
  };

  RobustQuality result;
  result.samples = options.samples;
  std::vector<double> epsilons;
  epsilons.reserve(static_cast<std::size_t>(options.samples));
  int closed = 0;
  for (int s = 0; s < options.samples; ++s) {
    // Every sample draws the same count of normals, so sample s sees the
    // same errors whatever happened to the samples before it.
    const Eigen::Vector3d translation = gaussian3(options.sigma_translation);
    const Eigen::Vector3d rotation = gaussian3(options.sigma_rotation);
    const double mu_factor = 1.0 + options.sigma_mu * random.normal();
    const Eigen::Vector3d center_shift = gaussian3(options.sigma_center_of_mass);

    PlacementFrame perturbed = frame;
    const double angle = rotation.norm();
    if (angle > 0.0) perturbed.axes = Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix() * frame.axes;
    perturbed.origin = frame.origin + translation;
    Candidate candidate = place_fingertips(setup, perturbed, grasp.origin);
    if (!candidate.grasp) {
      ++result.placement_failures;
      epsilons.push_back(0.0);
      continue;
    }
    std::vector<wrench::Contact> contacts = candidate.grasp->contacts;
    for (wrench::Contact& c : contacts) c.mu = std::max(0.0, c.mu * mu_factor);
    wrench::WrenchConventions shifted = conventions;
    shifted.reference_point += center_shift;
    closure::ClosureOptions closure_options;
    closure_options.conventions = shifted;
    const closure::ClosureResult fc = test.test(contacts, closure_options);
    if (fc.status != closure::ClosureStatus::Decided || !fc.force_closure) {
      epsilons.push_back(0.0);
      continue;
    }
    ++closed;
    const quality::QualityResult q = epsilon.evaluate(contacts, quality::QualityOptions{shifted, context});
    epsilons.push_back(q.decided() ? std::max(0.0, q.value) : 0.0);
  }

  const double n = options.samples;
  const double p = closed / n;
  result.force_closure_probability = p;
  result.force_closure_standard_error = std::sqrt(p * (1.0 - p) / n);
  double sum = 0.0;
  for (double e : epsilons) sum += e;
  const double mean = sum / n;
  double squares = 0.0;
  for (double e : epsilons) squares += (e - mean) * (e - mean);
  result.expected_epsilon = mean;
  result.epsilon_standard_error = options.samples > 1 ? std::sqrt(squares / (n - 1.0) / n) : 0.0;
  // Nearest rank: the smallest value with at least 5 % of the samples at or below it.
  std::vector<double> sorted = epsilons;
  std::sort(sorted.begin(), sorted.end());
  const auto rank = static_cast<std::size_t>(std::max(1.0, std::ceil(0.05 * n)));
  result.epsilon_q05 = sorted[rank - 1];
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace inertigrasp::planner
