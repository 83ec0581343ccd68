// The GraspObject: everything the planner needs to know about one object,
// built once and then immutable (the Model/Data split, docs/design.md): the
// contact surface (the object's own triangles, cleaned and oriented) with
// its Embree ray scene, feature edges and planar facet regions (seed paper,
// section V.B), and the closed solid with its mass properties (section
// III.2) and inside test. It is shared between threads and plan() calls
// through std::shared_ptr<const GraspObject>; anything mutable lives
// elsewhere.
//
// The two surfaces (repair.hpp, docs/geometry.md): fingers touch the contact
// surface, which may be open; the solid bounds the volume. They are one mesh
// for a clean closed file; for an open or broken one the solid is the
// hole-filled surface or an alpha-wrap envelope, whose mass properties are
// then flagged approximate.
#pragma once

#include <inertigrasp/geometry/aabb_reference.hpp>
#include <inertigrasp/geometry/features.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/mass_properties.hpp>
#include <inertigrasp/geometry/ray_scene.hpp>
#include <inertigrasp/geometry/repair.hpp>
#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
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
  /// The contact surface: the object's own triangles, counter-clockwise seen
  /// from outside (from outside the solid, for open sheets). May be open.
  [[nodiscard]] const TriangleMesh& mesh() const { return rays_->mesh(); }
  /// The closed solid (mesh() itself when that is closed). Meaningful only
  /// with has_mass_properties().
  [[nodiscard]] const TriangleMesh& solid() const { return solid_rays_ ? solid_rays_->mesh() : mesh(); }
  /// True when the solid is the contact surface itself (one mesh).
  [[nodiscard]] bool solid_is_contact_surface() const { return solid_rays_ == nullptr; }
  [[nodiscard]] const RepairReport& repair_report() const { return repair_; }
  [[nodiscard]] const ImportReport& import_report() const { return import_; }
  /// Invalid (volume_valid false in the report) only when the options
  /// accepted an open mesh; then mass() throws.
  [[nodiscard]] bool has_mass_properties() const { return mass_.has_value(); }
  /// Throws InputError when there is no closed solid.
  [[nodiscard]] const MassProperties& mass() const;
  /// The solid is an envelope (repair_report().volume_uncertainty bounds the
  /// volume error), not the object's own closed surface.
  [[nodiscard]] bool mass_is_approximate() const { return repair_.mass_approximate; }
  /// Ray and closest-point queries on the contact surface.
  [[nodiscard]] const RayScene& rays() const { return *rays_; }
  /// Ray queries on the solid (rays() itself when the solid is the contact
  /// surface); for inside tests.
  [[nodiscard]] const RayScene& solid_rays() const { return solid_rays_ ? *solid_rays_ : *rays_; }
  /// Inside test against the solid (RayScene::contains on it); false
  /// everywhere when there is none.
  [[nodiscard]] bool contains(const Eigen::Vector3d& p) const;
  /// Distance from p to the contact surface by CGAL's AABB tree
  /// (aabb_reference.hpp), independent of the Embree scene that rays() and
  /// the planner use: for checking results, not for planning. The tree is
  /// built on the first call (thread-safe).
  [[nodiscard]] double reference_distance(const Eigen::Vector3d& p) const;
  [[nodiscard]] const SurfaceFeatures& features() const { return *features_; }
  [[nodiscard]] const Box3& bounds() const { return bounds_; }
  /// File units to object units: import.scale times the longest_side factor.
  [[nodiscard]] double scale() const { return scale_; }
  /// Triangles of the file as imported (before repair).
  [[nodiscard]] std::size_t imported_triangles() const { return repair_.input_triangles; }
  [[nodiscard]] const PreprocessingTimes& times() const { return times_; }

  GraspObject(Private, std::string name, double scale, ImportReport import, RepairedMesh repaired,
              const GraspObjectOptions& options, PreprocessingTimes times);

 private:
  static std::shared_ptr<const GraspObject> create(const TriangleMesh& mesh, ImportReport import,
                                                   const GraspObjectOptions& options, std::string name, double scale,
                                                   PreprocessingTimes times,
                                                   std::chrono::steady_clock::time_point start);

  std::string name_;
  double scale_ = 1.0;
  ImportReport import_;
  RepairReport repair_;
  std::optional<MassProperties> mass_;
  std::unique_ptr<RayScene> rays_;
  std::unique_ptr<RayScene> solid_rays_;  ///< only when the solid is not the contact surface
  mutable std::once_flag reference_once_;
  mutable std::unique_ptr<AabbReference> reference_;
  std::unique_ptr<SurfaceFeatures> features_;
  Box3 bounds_;
  PreprocessingTimes times_;
};

}  // namespace inertigrasp::geometry
