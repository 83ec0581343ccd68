// PreparedObject (prepared_object.hpp): decomposition, Hausdorff distance
// and mass properties of one object's closed solid.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/simulation/prepared_object.hpp>

#include "decomposition_cache.hpp"

#include <cmath>
#include <string>

namespace inertigrasp::simulation {
namespace {

/// The one place that knows which of the GraspObject's meshes is the closed
/// solid the simulation weighs and decomposes.
const geometry::TriangleMesh& closed_solid(const geometry::GraspObject& object) { return object.solid(); }

void check_positive(const std::optional<double>& value, const char* what) {
  if (value && !(std::isfinite(*value) && *value > 0.0))
    throw InputError(std::string(what) + " " + std::to_string(*value) + " (accepted: a finite number > 0)");
}

}  // namespace

PreparedObject::PreparedObject(Private, std::string name, geometry::MassProperties mass,
                               ConvexDecomposition decomposition, std::optional<HausdorffResult> hausdorff,
                               double size, ObjectPhysicsOptions options, bool from_cache)
    : name_(std::move(name)),
      mass_(std::move(mass)),
      decomposition_(std::move(decomposition)),
      hausdorff_(std::move(hausdorff)),
      size_(size),
      options_(std::move(options)),
      from_cache_(from_cache) {}

std::shared_ptr<const PreparedObject> PreparedObject::prepare(const geometry::GraspObject& object,
                                                             const ObjectPhysicsOptions& options) {
  return from_solid(closed_solid(object), object.name(), options);
}

std::shared_ptr<const PreparedObject> PreparedObject::from_solid(const geometry::TriangleMesh& solid,
                                                                std::string name,
                                                                const ObjectPhysicsOptions& options) {
  if (options.density && options.mass)
    throw InputError("object physics: give a density or a mass, not both");
  check_positive(options.density, "object density");
  check_positive(options.mass, "object mass");
  geometry::MassOptions mass_options;
  mass_options.density = options.mass ? std::nullopt : std::optional<double>(options.density.value_or(default_density));
  mass_options.mass = options.mass;
  geometry::MassProperties mass = geometry::mass_properties(solid, mass_options);
  const bool cached = !options.cache_directory.empty();
  const std::string key = cached ? detail::cache_key(solid, options.decomposition) : std::string();
  std::optional<detail::CachedDecomposition> entry;
  if (cached) entry = detail::read_cache(options.cache_directory, key, options.hausdorff);
  const bool from_cache = entry.has_value();
  const bool complete = entry && (entry->hausdorff || !options.measure_hausdorff);
  if (!entry) entry = detail::CachedDecomposition{decompose(solid, options.decomposition), std::nullopt};
  if (options.measure_hausdorff && !entry->hausdorff)
    entry->hausdorff = hausdorff_distance(solid, entry->decomposition.pieces, options.hausdorff);
  if (cached && !complete) detail::write_cache(options.cache_directory, key, *entry, options.hausdorff);
  ConvexDecomposition decomposition = std::move(entry->decomposition);
  std::optional<HausdorffResult> hausdorff;
  if (options.measure_hausdorff) hausdorff = std::move(entry->hausdorff);
  const double size = bounding_box(solid).extent().maxCoeff();
  return std::make_shared<const PreparedObject>(Private{}, std::move(name), std::move(mass), std::move(decomposition),
                                                std::move(hausdorff), size, options, from_cache);
}

}  // namespace inertigrasp::simulation
