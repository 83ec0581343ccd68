// The generator registry, the shared per-object setup and the validation of
// options (generator.hpp).
#include <inertigrasp/planner/generator.hpp>

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/registry.hpp>

#include "generator_internal.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace inertigrasp::planner {

namespace detail {

namespace {

// The message is built only on failure: generate() validates the options
// of every candidate (through size()), and formatting ten numbers each time
// cost a tenth of a candidate on a small mesh.
template <class Message>
void require(bool ok, const Message& what) {
  if (!ok) throw InputError(what());
}

std::string number(double value) { return std::to_string(value); }

}  // namespace

void validate_generator_options(const GeneratorOptions& o) {
  if (o.mu)
    require(std::isfinite(*o.mu) && *o.mu >= 0.0,
            [&] { return "generator option mu = " + number(*o.mu) + ": must be finite and >= 0"; });
  require(std::isfinite(o.inertia.tilt_step),
          [&] { return "generator option tilt_step = " + number(o.inertia.tilt_step) + ": must be finite (radians)"; });
  require(o.inertia.tilt_steps >= 0 && o.inertia.tilt_steps <= 90, [&] {
    return "generator option tilt_steps = " + std::to_string(o.inertia.tilt_steps) + ": must be in [0, 90]";
  });
  require(o.inertia.roll_steps >= 1 && o.inertia.roll_steps <= 360, [&] {
    return "generator option roll_steps = " + std::to_string(o.inertia.roll_steps) + ": must be in [1, 360]";
  });
  require(o.inertia.offset_steps >= 0 && o.inertia.offset_steps <= 100, [&] {
    return "generator option offset_steps = " + std::to_string(o.inertia.offset_steps) + ": must be in [0, 100]";
  });
  require(std::isfinite(o.inertia.offset_step) && o.inertia.offset_step >= 0.0, [&] {
    return "generator option offset_step = " + number(o.inertia.offset_step) + ": must be finite and >= 0";
  });
  require(std::isfinite(o.inertia.jitter) && o.inertia.jitter >= 0.0 && o.inertia.jitter < 1.0, [&] {
    return "generator option jitter = " + number(o.inertia.jitter) + ": must be in [0, 1) (a fraction of a step)";
  });
  if (o.inertia.order == InertiaOrder::Shuffled)
    require(inertia_sequence_size(o.inertia) <= max_shuffled_candidates, [&] {
      return "generator option order = shuffled: the sequence has " +
             std::to_string(inertia_sequence_size(o.inertia)) + " candidates, more than the " +
             std::to_string(max_shuffled_candidates) +
             " a permutation is kept for; reduce tilt_steps, roll_steps or offset_steps";
    });
  require(o.borst.interior_attempts >= 1 && o.borst.interior_attempts <= 10000, [&] {
    return "generator option interior_attempts = " + std::to_string(o.borst.interior_attempts) +
           ": must be in [1, 10000]";
  });
  if (o.surface.approach_cone_half_angle)
    require(std::isfinite(*o.surface.approach_cone_half_angle) && *o.surface.approach_cone_half_angle >= 0.0 &&
                *o.surface.approach_cone_half_angle < std::numbers::pi / 2.0,
            [&] {
              return "generator option approach_cone_half_angle = " + number(*o.surface.approach_cone_half_angle) +
                     ": must be in [0, pi/2) radians";
            });
  require(o.touch_tolerance > 0.0 && o.touch_tolerance <= 1e-3,
          [&] { return "generator option touch_tolerance = " + number(o.touch_tolerance) + ": must be in (0, 1e-3]"; });
}

void validate_gripper_for_generation(const GripperDescription& g) {
  const std::string who = "gripper '" + g.name + "': ";
  require(std::isfinite(g.fingertip_radius) && g.fingertip_radius > 0.0,
          [&] { return who + "fingertip_radius = " + number(g.fingertip_radius) + ": must be finite and > 0"; });
  if (g.kind == GripperKind::TwoFingerThreeContact)
    require(std::isfinite(g.finger_spacing) && g.finger_spacing > 0.0,
            [&] { return who + "finger_spacing = " + number(g.finger_spacing) + ": must be finite and > 0"; });
  require(std::isfinite(g.mu) && g.mu >= 0.0,
          [&] { return who + "mu = " + number(g.mu) + ": must be finite and >= 0"; });
  require(std::isfinite(g.max_opening) && g.max_opening > 0.0,
          [&] { return who + "max_opening = " + number(g.max_opening) + ": must be finite and > 0"; });
  require(std::isfinite(g.min_opening) && g.min_opening >= 0.0 && g.min_opening <= g.max_opening,
          [&] { return who + "min_opening = " + number(g.min_opening) + ": must be finite and in [0, max_opening]"; });
}

}  // namespace detail

namespace {

/// CM + sum_k a_k (lo_k + hi_k) / 2: the centre of the box the object's
/// extents along its principal axes span (InertiaCenter::BoundingBox).
Eigen::Vector3d principal_box_center(const geometry::MassProperties& mass,
                                     const std::array<std::pair<double, double>, 3>& extents) {
  Eigen::Vector3d center = mass.center_of_mass;
  for (int k = 0; k < 3; ++k) {
    const auto [lo, hi] = extents[static_cast<std::size_t>(k)];
    center += 0.5 * (lo + hi) * mass.principal.axes.col(k);
  }
  return center;
}

/// A uniformly random permutation of [0, n) (Fisher-Yates), drawn from the
/// seed alone so that every thread and every setup of the same options
/// sees the same order. Its stream is apart from the candidates' streams
/// (which mix in k) by a fixed tag.
std::vector<std::uint32_t> shuffled_sequence(std::uint64_t n, std::uint64_t seed) {
  std::vector<std::uint32_t> order(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
  constexpr std::uint64_t shuffle_tag = 0x73687566666C6564ULL;  // "shuffled"
  detail::CandidateRng rng(seed ^ shuffle_tag, ~0ULL);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  return order;
}

}  // namespace

GenerationSetup::GenerationSetup(const geometry::GraspObject& object, const GripperDescription& gripper,
                                 const GeneratorOptions& options)
    : object_(&object), gripper_(gripper), options_(options) {
  detail::validate_generator_options(options);
  detail::validate_gripper_for_generation(gripper);
  mu_ = options.mu.value_or(gripper.mu);
  const geometry::MassProperties& mass = object.mass();
  const geometry::TriangleMesh& mesh = object.mesh();
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = mass.principal.axes.col(k);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const geometry::Triangle& t : mesh.triangles)
      for (geometry::Index v : t) {
        const double s = (mesh.vertices[v] - mass.center_of_mass).dot(axis);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
    extents_[static_cast<std::size_t>(k)] = {lo, hi};
  }
  cumulative_area_.reserve(mesh.num_triangles());
  double total = 0.0;
  for (std::size_t f = 0; f < mesh.num_triangles(); ++f) {
    total += 0.5 * geometry::area_vector(mesh, f).norm();
    cumulative_area_.push_back(total);
  }
  inertia_center_ = options.inertia.center == InertiaCenter::BoundingBox ? principal_box_center(mass, extents_)
                                                                        : mass.center_of_mass;
  if (options.inertia.order == InertiaOrder::Shuffled)
    shuffled_ = shuffled_sequence(detail::inertia_sequence_size(options.inertia), options.seed);
  for (int i = -options.inertia.tilt_steps; i <= options.inertia.tilt_steps; ++i)
    for (int j = -options.inertia.tilt_steps; j <= options.inertia.tilt_steps; ++j) tilt_order_.emplace_back(i, j);
  std::stable_sort(tilt_order_.begin(), tilt_order_.end(), [](const auto& a, const auto& b) {
    const auto key = [](const std::pair<int, int>& t) {
      return std::array<int, 4>{std::abs(t.first) + std::abs(t.second), std::max(std::abs(t.first), std::abs(t.second)),
                                t.first, t.second};
    };
    return key(a) < key(b);
  });
  scale_ = object.bounds().diagonal();
  if (!(scale_ > 0.0)) scale_ = 1.0;
}

bool GraspGenerator::supports(GripperKind) const { return true; }

std::optional<std::uint64_t> GraspGenerator::size(const geometry::GraspObject&, const GripperDescription&,
                                                  const GeneratorOptions&) const {
  return std::nullopt;
}

Candidate GraspGenerator::generate(const GenerationSetup& setup, std::uint64_t k, const EarlyReject& early) const {
  if (const auto total = size(setup.object(), setup.gripper(), setup.options()); total && k >= *total)
    throw InputError(std::string(id()) + " generator: candidate " + std::to_string(k) + " out of range [0, " +
                     std::to_string(*total) + ")");
  return make(setup, k, early);
}

Candidate GraspGenerator::generate(const geometry::GraspObject& object, const GripperDescription& gripper,
                                   const GeneratorOptions& options, std::uint64_t k) const {
  const GenerationSetup setup(object, gripper, options);
  return generate(setup, k);
}

std::span<const GraspGenerator* const> grasp_generators() {
  static const std::array<const GraspGenerator*, 3> all{&detail::inertia_generator(), &detail::borst_random_generator(),
                                                       &detail::surface_random_generator()};
  return all;
}

const GraspGenerator* find_grasp_generator(std::string_view id) { return find_in_registry(grasp_generators(), id); }

const GraspGenerator& grasp_generator(std::string_view id) { return find_or_throw(grasp_generators(), id, "generator"); }

}  // namespace inertigrasp::planner
