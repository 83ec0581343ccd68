// The object as the simulator needs it, built once per object and shared by
// every trial on it (the Model side of the Model/Data split, docs/design.md):
// its convex decomposition (convex_decomposition.hpp) with the decomposition's
// Hausdorff distance (hausdorff.hpp), and its mass properties at the simulated
// density, computed by the library (geometry/mass_properties.hpp) on the
// closed solid and given to MuJoCo as they are (MuJoCo's own mesh inertia is
// not used).
//
// Frames: the object frame O of the planner (the mesh file's frame after
// scaling), metres; mass in kg, density in kg/m^3.
#pragma once

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/geometry/mass_properties.hpp>
#include <inertigrasp/geometry/triangle_mesh.hpp>
#include <inertigrasp/simulation/convex_decomposition.hpp>
#include <inertigrasp/simulation/hausdorff.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace inertigrasp::simulation {

/// Density used when neither a density nor a mass is given (water).
inline constexpr double default_density = 1000.0;

struct ObjectPhysicsOptions {
  /// At most one of the two (each finite and > 0); neither: default_density.
  std::optional<double> density;
  std::optional<double> mass;
  DecompositionOptions decomposition;
  /// Measure the decomposition's Hausdorff distance (costs about as much as
  /// the decomposition on fine meshes).
  bool measure_hausdorff = true;
  HausdorffOptions hausdorff;
  /// When set, the decomposition (and the Hausdorff result) is read from
  /// and written to this folder, one file per solid and options, so that
  /// later runs on the same object skip the decomposition; a file that does
  /// not parse or belongs to another key is recomputed and rewritten.
  std::filesystem::path cache_directory;
};

class PreparedObject {
  struct Private {};

 public:
  /// The object's closed solid, decomposed and weighed. Throws InputError
  /// for bad options or a solid without a volume.
  [[nodiscard]] static std::shared_ptr<const PreparedObject> prepare(const geometry::GraspObject& object,
                                                                    const ObjectPhysicsOptions& options = {});

  /// The same from a closed solid directly; `name` for reports.
  [[nodiscard]] static std::shared_ptr<const PreparedObject> from_solid(const geometry::TriangleMesh& solid,
                                                                       std::string name,
                                                                       const ObjectPhysicsOptions& options = {});

  [[nodiscard]] const std::string& name() const { return name_; }
  /// At the simulated density: mass, centre of mass and inertia about it, in O.
  [[nodiscard]] const geometry::MassProperties& mass() const { return mass_; }
  [[nodiscard]] const ConvexDecomposition& decomposition() const { return decomposition_; }
  /// Empty when measure_hausdorff was off.
  [[nodiscard]] const std::optional<HausdorffResult>& hausdorff() const { return hausdorff_; }
  /// True when the decomposition came from ObjectPhysicsOptions::cache_directory.
  [[nodiscard]] bool from_cache() const { return from_cache_; }
  /// Longest side of the solid's bounding box (the "object size"), m.
  [[nodiscard]] double size() const { return size_; }
  [[nodiscard]] const ObjectPhysicsOptions& options() const { return options_; }

  PreparedObject(Private, std::string name, geometry::MassProperties mass, ConvexDecomposition decomposition,
                 std::optional<HausdorffResult> hausdorff, double size, ObjectPhysicsOptions options, bool from_cache);

 private:
  std::string name_;
  geometry::MassProperties mass_;
  ConvexDecomposition decomposition_;
  std::optional<HausdorffResult> hausdorff_;
  double size_ = 0.0;
  ObjectPhysicsOptions options_;
  bool from_cache_ = false;
};

}  // namespace inertigrasp::simulation
