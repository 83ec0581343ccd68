#include "json_conversions.hpp"

namespace inertigrasp::apps {

nlohmann::json to_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json to_json(const Eigen::Matrix3d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}

nlohmann::json to_json(const geometry::RepairReport& r) {
  return {
      {"input_vertices", r.input_vertices},
      {"input_triangles", r.input_triangles},
      {"signed_volume_before", r.signed_volume_before},
      {"merged_vertices", r.merged_vertices},
      {"unreferenced_vertices", r.unreferenced_vertices},
      {"degenerate_faces_removed", r.degenerate_faces_removed},
      {"duplicate_faces_removed", r.duplicate_faces_removed},
      {"back_to_back_pairs_removed", r.back_to_back_pairs_removed},
      {"components", r.components},
      {"boundary_edges", r.boundary_edges},
      {"non_manifold_edges", r.non_manifold_edges},
      {"non_manifold_vertices", r.non_manifold_vertices},
      {"misoriented_edges", r.misoriented_edges},
      {"zero_area_faces", r.zero_area_faces},
      {"vertices_split_to_orient", r.vertices_split_to_orient},
      {"faces_flipped_for_consistency", r.faces_flipped_for_consistency},
      {"stitched_edges", r.stitched_edges},
      {"zero_area_faces_removed", r.zero_area_faces_removed},
      {"holes", r.holes},
      {"holes_filled", r.holes_filled},
      {"open_boundary_cycles", r.open_boundary_cycles},
      {"hole_faces_added", r.hole_faces_added},
      {"hole_area_added", r.hole_area_added},
      {"largest_hole_diagonal", r.largest_hole_diagonal},
      {"faces_reversed_to_bound_volume", r.faces_reversed_to_bound_volume},
      {"orientation_reversed", r.orientation_reversed},
      {"self_intersections_checked", r.self_intersections_checked},
      {"self_intersections", r.self_intersections},
      {"self_intersections_between_components", r.self_intersections_between_components},
      {"self_intersecting_area_fraction", r.self_intersecting_area_fraction},
      {"self_intersections_spoil_volume", r.self_intersections_spoil_volume},
      {"closed", r.closed},
      {"outward", r.outward},
      {"solid_source", geometry::to_string(r.solid_source)},
      {"solid_triangles", r.solid_triangles},
      {"mass_approximate", r.mass_approximate},
      {"volume_uncertainty", r.volume_uncertainty},
      {"components_reoriented", r.components_reoriented},
      {"wrapped", r.wrapped},
      {"wrap_alpha", r.wrap_alpha},
      {"wrap_offset", r.wrap_offset},
      {"wrap_is_thin_shell", r.wrap_is_thin_shell},
      {"volume_valid", r.volume_valid},
      {"signed_volume_after", r.signed_volume_after},
      {"output_vertices", r.output_vertices},
      {"output_triangles", r.output_triangles},
      {"notes", r.notes},
  };
}

nlohmann::json to_json(const geometry::ImportReport& r) {
  return {
      {"format", r.format},
      {"reader", r.reader},
      {"precision", geometry::to_string(r.precision)},
      {"source_meshes", r.source_meshes},
      {"mesh_instances", r.mesh_instances},
      {"dropped_primitives", r.dropped_primitives},
      {"polygons_fanned", r.polygons_fanned},
      {"warnings", r.warnings},
  };
}

nlohmann::json to_json(const geometry::MassProperties& m) {
  return {
      {"method", geometry::to_string(m.method)},
      {"volume", m.volume},
      {"density", m.density},
      {"mass", m.mass},
      {"center_of_mass", to_json(m.center_of_mass)},
      {"inertia", to_json(m.inertia)},
      {"principal_moments", to_json(m.principal.moments)},
      {"principal_axes", to_json(m.principal.axes)},
      {"distinct_principal_moments", m.principal.distinct_moments},
  };
}

nlohmann::json to_json(const geometry::PreprocessingTimes& t) {
  return {{"import", t.import}, {"repair", t.repair},     {"mass", t.mass},
          {"rays", t.rays},     {"features", t.features}, {"total", t.total}};
}

}  // namespace inertigrasp::apps
