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
  ImportedMesh imported = import_mesh_detailed(file, options.import);
  PreprocessingTimes times;
  times.import = seconds_since(start);
  const TriangleMesh mesh = std::move(imported.mesh);
  return create(mesh, std::move(imported), options, file.string(), options.import.scale, times, start);
}

std::shared_ptr<const GraspObject> GraspObject::from_mesh(const TriangleMesh& mesh,
                                                          const GraspObjectOptions& options, std::string name) {
  ImportReport in_memory;
  in_memory.format = "in-memory";
  in_memory.reader = "in-memory";
  in_memory.source_meshes = in_memory.mesh_instances = 1;
  return create(mesh, std::move(in_memory), options, std::move(name), 1.0, {}, Clock::now());
}

std::shared_ptr<const GraspObject> GraspObject::create(const TriangleMesh& input, ImportReport import,
                                                       const GraspObjectOptions& options, std::string name,
                                                       double scale, PreprocessingTimes times,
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

  auto object = std::make_shared<GraspObject>(Private{}, std::move(name), scale, std::move(import), std::move(repaired),
                                              options, times);
  object->times_.total = seconds_since(start);
  return object;
}

GraspObject::GraspObject(Private, std::string name, double scale, ImportReport import, RepairedMesh repaired,
                         const GraspObjectOptions& options, PreprocessingTimes times)
    : name_(std::move(name)), scale_(scale), import_(std::move(import)), repair_(std::move(repaired.report)),
      times_(times) {
  auto stage = Clock::now();
  if (repair_.volume_valid) {
    try {
      mass_ = mass_properties(repaired.solid_mesh(), options.mass);
    } catch (const InputError& e) {
      throw InputError(name_ + ": " + e.what());
    }
  }
  times_.mass = seconds_since(stage);

  bounds_ = bounding_box(repaired.mesh);
  stage = Clock::now();
  rays_ = std::make_unique<RayScene>(std::move(repaired.mesh));
  if (repaired.solid) solid_rays_ = std::make_unique<RayScene>(std::move(*repaired.solid));
  times_.rays = seconds_since(stage);

  stage = Clock::now();
  features_ = std::make_unique<SurfaceFeatures>(rays_->mesh(), options.features);
  times_.features = seconds_since(stage);
}

const MassProperties& GraspObject::mass() const {
  if (!mass_)
    throw InputError(name_ + ": no closed solid was made (open or self-intersecting, and hole filling and alpha "
                             "wrapping were off or failed), so it has no mass properties");
  return *mass_;
}

double GraspObject::reference_distance(const Eigen::Vector3d& p) const {
  std::call_once(reference_once_, [this] { reference_ = std::make_unique<AabbReference>(mesh()); });
  return reference_->closest_point(p).distance;
}

bool GraspObject::contains(const Eigen::Vector3d& p) const {
  if (!repair_.volume_valid) return false;
  return solid_rays_ ? solid_rays_->contains(p) : rays_->contains(p);
}

}  // namespace inertigrasp::geometry
