#include "prepared_object.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/simplify.hpp>

#include <chrono>
#include <filesystem>

namespace inertigrasp::bench {

PreparedObject prepare_object(const ObjectSpec& spec) {
  PreparedObject prepared;
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  if (spec.unavailable) {
    prepared.skip_reason = *spec.unavailable;
    return prepared;
  }
  if (!std::filesystem::is_regular_file(spec.file, ec)) {
    prepared.skip_reason = "file not found: " + spec.file.string() + " (written as " + spec.file_as_written + ")";
    return prepared;
  }
  try {
    geometry::GraspObjectOptions options;
    options.longest_side = spec.longest_side;
    if (spec.scale) options.import.scale = *spec.scale;
    std::shared_ptr<const geometry::GraspObject> object = geometry::GraspObject::load(spec.file, options);
    if (spec.decimate_to || spec.subdivide > 0) {
      // Edge collapse needs a closed surface: an open contact surface (the
      // Sweet Home 3D and game models of Table I) is decimated through its
      // closed solid, the hole-filled surface or alpha wrap its mass comes
      // from, which is then the decimated object's surface.
      const bool decimate_solid = spec.decimate_to && !object->solid_is_contact_surface();
      geometry::TriangleMesh mesh = decimate_solid ? object->solid() : object->mesh();
      if (spec.decimate_to) mesh = geometry::simplify_edge_collapse(mesh, *spec.decimate_to);
      if (spec.subdivide > 0)
        mesh = spec.flat_subdivision ? geometry::subdivide_midpoint(mesh, spec.subdivide)
                                     : geometry::subdivide_loop(mesh, spec.subdivide);
      // Already scaled and repaired: analyse the new surface as it is. Edge
      // collapse keeps it closed, manifold and outward but may fold a few
      // faces through each other; with the self-intersection check on,
      // repair would alpha-wrap it again and undo the decimation (the couch
      // came back with 6200 triangles for a target of 1000: measured), so
      // the closed, outward result is trusted as it is.
      geometry::GraspObjectOptions again;
      again.import.scale = 1.0;
      // A flat subdivision of the repaired surface is that surface: its
      // repair (self-intersection count included) is timed as a file's.
      again.repair.check_self_intersections = spec.flat_subdivision && !spec.decimate_to;
      again.repair.wrap = geometry::WrapPolicy::Never;
      object = geometry::GraspObject::from_mesh(mesh, again, spec.name);
    }
    if (!object->has_mass_properties()) {
      prepared.skip_reason = spec.file.string() + ": the repaired surface bounds no volume";
      return prepared;
    }
    prepared.facets = object->mesh().num_triangles();
    prepared.object = std::move(object);
  } catch (const std::exception& e) {
    prepared.skip_reason = e.what();
  }
  prepared.preprocessing_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return prepared;
}

}  // namespace inertigrasp::bench
