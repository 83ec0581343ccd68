// Mesh repair before mass properties: find what is wrong with a triangle
// mesh, fix what can be fixed, and say so.
//
// The planner's inertial frame (seed paper, section 3: centre of mass and
// principal axes) is only meaningful for a closed, outward-oriented surface
// without self-intersections. Real files rarely are one: CAD exports with
// duplicated vertices and flipped faces, scans with holes, inward meshes,
// furniture made of touching or overlapping shells. repair_mesh():
//   1. welds exactly coincident vertices (bitwise-equal positions; no
//      tolerance), drops unreferenced vertices and faces with a repeated
//      vertex;
//   2. counts, on that welded soup (duplicate faces still in, so a file's
//      doubled faces show up): components (faces joined through shared
//      edges), boundary edges, non-manifold edges (> 2 faces) and vertices
//      (more than one fan of faces), mis-oriented edges (two faces using an
//      edge in the same direction), zero-area faces; then removes duplicate
//      faces (same vertex set: one is kept, or a face and its reversed twin
//      both go when that leaves fewer open or non-manifold edges, as for the
//      fin that welding a pinched vertex leaves);
//   3. optionally fills small holes (triangulate_hole_polyline on each
//      simple boundary loop, loops split where the rim touches itself),
//      orients the soup (CGAL PMP orient_polygon_soup, which splits
//      non-manifold vertices and edges), builds a halfedge mesh, stitches
//      borders, collapses zero-area faces, and when the result is closed
//      orients it to bound a volume (orient_to_bound_a_volume: outward,
//      nested shells inverted). A soup that is already a consistently
//      oriented closed 2-manifold skips the CGAL work (only its sign is
//      checked);
//   4. counts self-intersecting face pairs (optional; pairs that only touch
//      at a shared vertex position or edge are not counted). Intersections
//      between different components (overlapping shells: volume counted
//      twice) or over more than max_self_intersection_area_fraction of the
//      area spoil the volume; a few local folds (a scan's crumpled patch) do
//      not and are only reported;
//   5. when the result is not a valid solid (not closed, inward, or its
//      self-intersections spoil the volume), and the policy says so,
//      replaces it with CGAL's alpha_wrap_3 envelope (watertight, outward,
//      slightly larger: the offset), or refuses with an InputError saying
//      what is wrong. An envelope whose mean thickness 2V/A is below
//      6 x offset is a thin shell around open sheets (the wrap went in
//      through an opening wider than alpha): its volume is not the object's
//      and it is refused or flagged like an open mesh.
// The volume is never silently wrong: RepairReport::volume_valid is true only
// for a closed, outward output whose self-intersections do not spoil it.
//
// Input: any TriangleMesh with finite coordinates and valid indices
// (InputError otherwise). Output triangles are counter-clockwise seen from
// outside. Units are the input's.
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace inertigrasp::geometry {

/// When to replace the repaired mesh by an alpha-wrap envelope.
enum class WrapPolicy {
  Never,          ///< never wrap
  WhenNotClosed,  ///< wrap when repair does not give a valid solid (closed, outward, self-intersections harmless)
  Always,         ///< always wrap (e.g. to compare against the repaired volume)
};

struct RepairOptions {
  /// Fill holes whose boundary's bounding-box diagonal is at most
  /// max_hole_fraction x the mesh's bounding-box diagonal.
  bool fill_holes = false;
  double max_hole_fraction = 0.05;
  /// Counting self-intersections is the slowest step: on the 97k-triangle
  /// horse about 0.15 of 0.2 s CPU (import_repair_bench). Without it a
  /// closed, outward mesh is trusted (overlapping shells go unnoticed).
  bool check_self_intersections = true;
  /// Self-intersections within one component are tolerated when the faces
  /// involved cover at most this fraction of the surface area.
  double max_self_intersection_area_fraction = 1e-3;
  WrapPolicy wrap = WrapPolicy::WhenNotClosed;
  /// alpha_wrap_3 parameters, as fractions of the bounding-box diagonal
  /// (accepted: alpha >= 1e-3, offset >= 1e-6). The defaults keep features
  /// down to about 2 % of the object's size; the envelope lies about offset
  /// outside the surface (volume over-estimated by about offset x area).
  /// Openings wider than alpha let the wrap inside (see thin shells above).
  double wrap_alpha = 1.0 / 50;
  double wrap_offset = 1.0 / 600;
  /// When the output is not a valid solid (and not wrapped): true throws
  /// InputError naming the defects; false returns it with volume_valid=false.
  bool require_closed = true;
};

/// What was found and done. Plain fields so that JSON serialisation is
/// trivial. Counts "found" refer to the welded input soup (step 2 above).
struct RepairReport {
  // Input as given.
  std::size_t input_vertices = 0;
  std::size_t input_triangles = 0;
  double signed_volume_before = 0.0;  ///< divergence sum about the bbox centre, input as given

  // Soup cleaning (steps 1 and 2).
  std::size_t merged_vertices = 0;           ///< vertices welded onto an earlier one at the same position
  std::size_t unreferenced_vertices = 0;     ///< vertices no triangle used (removed)
  std::size_t degenerate_faces_removed = 0;  ///< faces with a repeated vertex after welding
  std::size_t duplicate_faces_removed = 0;   ///< faces with the vertex set of another face
  std::size_t back_to_back_pairs_removed = 0;  ///< of those: face + reversed twin both removed (fins)

  // Found on the welded soup (step 2), duplicate faces still in (so a file's
  // doubled faces show up as non-manifold or mis-oriented edges).
  std::size_t components = 0;  ///< face components connected through shared edges
  std::size_t boundary_edges = 0;
  std::size_t non_manifold_edges = 0;
  std::size_t non_manifold_vertices = 0;
  std::size_t misoriented_edges = 0;
  std::size_t zero_area_faces = 0;

  // Actions (step 3).
  std::size_t vertices_split_to_orient = 0;    ///< added by orient_polygon_soup at non-manifold spots
  std::size_t faces_flipped_for_consistency = 0;
  std::size_t stitched_edges = 0;
  std::size_t zero_area_faces_removed = 0;
  std::size_t holes = 0;  ///< simple boundary loops of the welded soup, before filling
  std::size_t holes_filled = 0;
  std::size_t hole_faces_added = 0;
  std::size_t open_boundary_cycles = 0;  ///< boundary cycles left after orientation (0 when closed)
  std::size_t faces_reversed_to_bound_volume = 0;
  bool orientation_reversed = false;  ///< orient_to_bound_a_volume flipped faces (e.g. a globally inward mesh)

  // Step 4.
  bool self_intersections_checked = false;
  std::size_t self_intersections = 0;  ///< intersecting face pairs (0 when not checked)
  std::size_t self_intersections_between_components = 0;  ///< of those, pairs from two different shells
  double self_intersecting_area_fraction = 0.0;  ///< area of the faces involved / surface area
  bool self_intersections_spoil_volume = false;

  // Result.
  bool closed = false;   ///< repaired mesh (before any wrap) has no boundary edges
  bool outward = false;  ///< closed and its signed volume is > 0
  bool wrapped = false;  ///< output is the alpha-wrap envelope
  bool wrap_is_thin_shell = false;  ///< the envelope enclosed sheets, not a solid (volume not valid)
  double wrap_alpha = 0.0;   ///< absolute alpha used (0 when not wrapped)
  double wrap_offset = 0.0;  ///< absolute offset used
  bool volume_valid = false;  ///< output bounds a volume: use it for mass properties
  double signed_volume_after = 0.0;  ///< of the output mesh
  std::size_t output_vertices = 0;
  std::size_t output_triangles = 0;
  std::vector<std::string> notes;  ///< one line per defect found or action taken
};

struct RepairedMesh {
  TriangleMesh mesh;
  RepairReport report;
};

/// Repairs `mesh` as described above. Throws InputError on an empty mesh,
/// invalid indices, non-finite coordinates, invalid options, or (with
/// require_closed and no wrap) when the result does not bound a volume.
[[nodiscard]] RepairedMesh repair_mesh(const TriangleMesh& mesh, const RepairOptions& options = {});

/// Signed volume of `mesh` by the divergence theorem, sum of a.(b x c)/6 with
/// coordinates taken about the bounding-box centre (so that far-from-origin
/// meshes keep their digits). Positive for a closed outward mesh; for an open
/// mesh the value depends on the centre and means little.
[[nodiscard]] double signed_volume(const TriangleMesh& mesh);

/// Human-readable multi-line report (one "key: value" line per field that
/// matters, then the notes).
[[nodiscard]] std::string to_text(const RepairReport& report);

}  // namespace inertigrasp::geometry
