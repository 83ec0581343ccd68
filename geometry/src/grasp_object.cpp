#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/grasp_object.hpp>

#include <chrono>
#include <cmath>
#include <sstream>

namespace inertigrasp::geometry {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The factor that makes the longest bounding-box side `length`.
double longest_side_factor(const TriangleMesh& mesh, double length, const std::string& name) {
  if (!std::isfinite(length) || length <= 0.0) {
    std::ostringstream out;
    out << name << ": longest side " << length << " (accepted: a finite length > 0)";
    throw InputError(out.str());
  }
  const double side = bounding_box(mesh).extent().maxCoeff();
  if (!(side > 0.0)) throw InputError(name + ": the mesh has zero extent; it cannot be scaled to a size");
  return length / side;
}

}  // namespace

std::shared_ptr<const GraspObject> GraspObject::load(const std::filesystem::path& file,
                                                     const GraspObjectOptions& options) {
  const auto start = Clock::now();
  const TriangleMesh mesh = import_mesh(file, options.import);
  PreprocessingTimes times;
  times.import = seconds_since(start);
  return create(mesh, options, file.string(), options.import.scale, times, start);
}

std::shared_ptr<const GraspObject> GraspObject::from_mesh(const TriangleMesh& mesh,
                                                          const GraspObjectOptions& options, std::string name) {
  return create(mesh, options, std::move(name), 1.0, {}, Clock::now());
}

std::shared_ptr<const GraspObject> GraspObject::create(const TriangleMesh& input, const GraspObjectOptions& options,
                                                       std::string name, double scale, PreprocessingTimes times,
                                                       std::chrono::steady_clock::time_point start) {
  const TriangleMesh* to_repair = &input;
  TriangleMesh scaled;
  if (options.longest_side) {
    validate(input, name.c_str());
    const double factor = longest_side_factor(input, *options.longest_side, name);
    scale *= factor;
    scaled = input;
    for (Eigen::Vector3d& v : scaled.vertices) v *= factor;
    to_repair = &scaled;
  }

  const auto stage = Clock::now();
  RepairedMesh repaired;
  try {
    repaired = repair_mesh(*to_repair, options.repair);
  } catch (const InputError& e) {
    throw InputError(name + ": " + e.what());
  }
  times.repair = seconds_since(stage);

  auto object = std::make_shared<GraspObject>(Private{}, std::move(name), scale, std::move(repaired), options, times);
  object->times_.total = seconds_since(start);
  return object;
}

GraspObject::GraspObject(Private, std::string name, double scale, RepairedMesh repaired,
                         const GraspObjectOptions& options, PreprocessingTimes times)
    : name_(std::move(name)), scale_(scale), repair_(std::move(repaired.report)), times_(times) {
  auto stage = Clock::now();
  if (repair_.volume_valid) {
    try {
      mass_ = mass_properties(repaired.mesh, options.mass);
    } catch (const InputError& e) {
      throw InputError(name_ + ": " + e.what());
    }
  }
  times_.mass = seconds_since(stage);

  bounds_ = bounding_box(repaired.mesh);
  stage = Clock::now();
  rays_ = std::make_unique<RayScene>(std::move(repaired.mesh));
  times_.rays = seconds_since(stage);

  stage = Clock::now();
  features_ = std::make_unique<SurfaceFeatures>(rays_->mesh(), options.features);
  times_.features = seconds_since(stage);
}

const MassProperties& GraspObject::mass() const {
  if (!mass_)
    throw InputError(name_ + ": the surface does not bound a volume (open or self-intersecting), so it has no "
                             "mass properties; repair it with hole filling or alpha wrapping");
  return *mass_;
}

}  // namespace inertigrasp::geometry
