// The GraspObject: everything the planner needs to know about one object,
// built once and then immutable (STYLE.md, the Model/Data split): the
// repaired, outward surface, its mass properties (seed paper, section III.2),
// the Embree ray scene, and the feature edges and planar facet regions
// (section V.B). It is shared between threads and plan() calls through
// std::shared_ptr<const GraspObject>; anything mutable lives elsewhere.
//
// When repair wraps a mesh (alpha wrapping, see repair.hpp), the wrap is the
// object: its surface is what the fingers touch and what bounds the mass.
#pragma once

#include <inertigrasp/geometry/features.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/mass_properties.hpp>
#include <inertigrasp/geometry/ray_scene.hpp>
#include <inertigrasp/geometry/repair.hpp>
#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace inertigrasp::geometry {

struct GraspObjectOptions {
  /// `scale` multiplies the file's coordinates. Vertex joining at import is
  /// off by default: repair welds coincident vertices exactly anyway.
  ImportOptions import = [] {
    ImportOptions o;
    o.join_identical_vertices = false;
    return o;
  }();
  /// When set, the mesh is scaled after import (on top of import.scale) so
  /// that the longest side of its bounding box is this length.
  std::optional<double> longest_side;
  RepairOptions repair;
  MassOptions mass;
  FeatureOptions features;
};

/// Wall-clock seconds of each preprocessing stage.
struct PreprocessingTimes {
  double import = 0.0, repair = 0.0, mass = 0.0, rays = 0.0, features = 0.0, total = 0.0;
};

class GraspObject {
  struct Private {};

 public:
  /// Reads, scales, repairs and analyses a mesh file. Throws InputError
  /// naming the file for anything that cannot be used.
  [[nodiscard]] static std::shared_ptr<const GraspObject> load(const std::filesystem::path& file,
                                                              const GraspObjectOptions& options = {});

  /// The same from an in-memory mesh; `name` stands in for the file name in
  /// messages and reports.
  [[nodiscard]] static std::shared_ptr<const GraspObject> from_mesh(const TriangleMesh& mesh,
                                                                   const GraspObjectOptions& options,
                                                                   std::string name);

  [[nodiscard]] const std::string& name() const { return name_; }
  /// The repaired (or wrapped) surface; triangles counter-clockwise from outside.
  [[nodiscard]] const TriangleMesh& mesh() const { return rays_->mesh(); }
  [[nodiscard]] const RepairReport& repair_report() const { return repair_; }
  /// Invalid (volume_valid false in the report) only when the options
  /// accepted an open mesh; then mass() throws.
  [[nodiscard]] bool has_mass_properties() const { return mass_.has_value(); }
  /// Throws InputError when the surface does not bound a volume.
  [[nodiscard]] const MassProperties& mass() const;
  [[nodiscard]] const RayScene& rays() const { return *rays_; }
  [[nodiscard]] const SurfaceFeatures& features() const { return *features_; }
  [[nodiscard]] const Box3& bounds() const { return bounds_; }
  /// File units to object units: import.scale times the longest_side factor.
  [[nodiscard]] double scale() const { return scale_; }
  /// Triangles of the file as imported (before repair).
  [[nodiscard]] std::size_t imported_triangles() const { return repair_.input_triangles; }
  [[nodiscard]] const PreprocessingTimes& times() const { return times_; }

  GraspObject(Private, std::string name, double scale, RepairedMesh repaired, const GraspObjectOptions& options,
              PreprocessingTimes times);

 private:
  static std::shared_ptr<const GraspObject> create(const TriangleMesh& mesh, const GraspObjectOptions& options,
                                                   std::string name, double scale, PreprocessingTimes times,
                                                   std::chrono::steady_clock::time_point start);

  std::string name_;
  double scale_ = 1.0;
  RepairReport repair_;
  std::optional<MassProperties> mass_;
  std::unique_ptr<RayScene> rays_;
  std::unique_ptr<SurfaceFeatures> features_;
  Box3 bounds_;
  PreprocessingTimes times_;
};

}  // namespace inertigrasp::geometry
