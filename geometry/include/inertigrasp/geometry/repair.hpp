// Mesh repair: find what is wrong with a triangle mesh, fix what can be
// fixed, say so, and make the two surfaces the planner needs
// (docs/geometry.md, "Two surfaces").
//
// - The contact surface is the object's own triangles, cleaned: welded,
//   duplicates removed, consistently oriented, stitched. Fingers are placed
//   on it, rays and closest points are queried on it, the gripper is
//   collision-checked against it. It may be open (a scan with holes, a
//   single sheet).
// - The closed solid bounds a volume: mass, centre of mass, inertia (the
//   seed paper's inertial frame, section 3) and inside/outside tests use it.
//   It is the contact surface itself when that is a valid solid (the common
//   case: one mesh, no extra cost), else the contact surface with its small
//   holes filled, else CGAL's alpha-wrap envelope, whose mass properties are
//   flagged approximate with a bound on the volume error.
//
// repair_mesh():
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
//   3. the contact surface: orients the soup (CGAL PMP orient_polygon_soup,
//      which splits non-manifold vertices and edges), builds a halfedge mesh,
//      stitches borders, collapses zero-area faces, and when the result is
//      closed orients it to bound a volume (orient_to_bound_a_volume:
//      outward, nested shells inverted). A soup that is already a
//      consistently oriented closed 2-manifold skips the CGAL work (only its
//      sign is checked). With fill_holes_in_contact_surface its small holes
//      are filled first;
//   4. counts self-intersecting face pairs (optional; pairs that only touch
//      at a shared vertex position or edge are not counted). Intersections
//      between different components (overlapping shells: volume counted
//      twice) or over more than max_self_intersection_area_fraction of the
//      area spoil the volume; a few local folds (a scan's crumpled patch) do
//      not and are only reported;
//   5. the solid: the contact surface when it is closed, outward and its
//      self-intersections harmless; else (fill_holes) the soup with every
//      hole smaller than max_hole_fraction filled (triangulate_hole_polyline
//      on each simple boundary loop, loops split where the rim touches
//      itself), oriented and checked like step 3-4; else, as the policy
//      says, CGAL's alpha_wrap_3 envelope (watertight, outward, about
//      `offset` outside the surface: mass_approximate, volume_uncertainty =
//      offset x area). An envelope whose mean thickness 2V/A is below
//      6 x offset is a thin shell around open sheets (the wrap went in
//      through an opening wider than alpha): it is kept as the solid of a
//      sheet object, with the whole volume as its uncertainty;
//   6. when the solid is not the contact surface, turns each component of
//      the contact surface so that its normals point out of the solid (side
//      probes at both sides of its largest faces; components the solid lies
//      on neither side of, thin sheets inside the wrap's offset, keep their
//      orientation).
// The volume is never silently wrong: RepairReport::volume_valid is true only
// when a closed solid was made, and mass_approximate says when it is an
// envelope rather than the object's own surface.
//
// Input: any TriangleMesh with finite coordinates and valid indices
// (InputError otherwise). Output triangles are counter-clockwise seen from
// outside. Units are the input's.
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace inertigrasp::geometry {

/// When the solid is an alpha-wrap envelope.
enum class WrapPolicy {
  Never,          ///< never wrap
  WhenNotClosed,  ///< wrap when neither the contact surface nor its hole-filled version is a valid solid
  Always,         ///< the solid is always the envelope (e.g. to compare against the repaired volume)
};

/// Where the closed solid came from.
enum class SolidSource {
  ContactSurface,  ///< the contact surface is the solid (closed, outward, self-intersections harmless)
  HoleFilled,      ///< the contact surface with its small holes filled
  AlphaWrap,       ///< CGAL's alpha-wrap envelope of the soup
  None,            ///< no solid (only with require_closed = false)
};

/// "contact-surface", "hole-filled", "alpha-wrap", "none".
[[nodiscard]] const char* to_string(SolidSource source);

struct RepairOptions {
  /// Close an open contact surface into the solid by filling the holes whose
  /// boundary's bounding-box diagonal is at most max_hole_fraction x the
  /// mesh's bounding-box diagonal (the contact surface keeps its holes).
  bool fill_holes = true;
  double max_hole_fraction = 0.2;
  /// Put the hole patches into the contact surface too (fingers may then
  /// touch them: they are invented surface).
  bool fill_holes_in_contact_surface = false;
  /// Counting self-intersections is the slowest repair step on large meshes
  /// (import_repair_bench; docs/performance.md). Without it a closed,
  /// outward mesh is trusted (overlapping shells go unnoticed).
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
  /// When no closed solid can be made (wrap policy Never, or a failed
  /// wrap): true throws InputError naming the defects; false returns the
  /// contact surface with volume_valid=false.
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

  // Actions (steps 3 and 5).
  std::size_t vertices_split_to_orient = 0;    ///< added by orient_polygon_soup at non-manifold spots
  std::size_t faces_flipped_for_consistency = 0;
  std::size_t stitched_edges = 0;
  std::size_t zero_area_faces_removed = 0;
  std::size_t holes = 0;  ///< simple boundary loops of the welded soup, before filling
  std::size_t holes_filled = 0;      ///< holes the solid (or the contact surface) was closed with
  std::size_t hole_faces_added = 0;
  double hole_area_added = 0.0;      ///< total area of the patches
  double largest_hole_diagonal = 0.0;  ///< bounding-box diagonal of the largest filled hole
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
  bool closed = false;   ///< the contact surface has no boundary edges
  bool outward = false;  ///< the contact surface is closed and its signed volume is > 0
  SolidSource solid_source = SolidSource::None;
  bool wrapped = false;  ///< the solid is the alpha-wrap envelope
  bool wrap_is_thin_shell = false;  ///< the envelope encloses sheets (2V/A < 6 offset): a sheet object's solid
  double wrap_alpha = 0.0;   ///< absolute alpha used (0 when not wrapped)
  double wrap_offset = 0.0;  ///< absolute offset used
  bool volume_valid = false;  ///< a closed solid exists: mass properties can be computed
  /// The solid is an envelope, not the object's own closed surface: its
  /// volume over-estimates the object's by up to volume_uncertainty.
  bool mass_approximate = false;
  double volume_uncertainty = 0.0;  ///< absolute (offset x envelope area; the whole volume for a thin shell)
  double signed_volume_after = 0.0;  ///< of the solid (of the contact surface when there is none)
  std::size_t solid_triangles = 0;
  std::size_t components_reoriented = 0;  ///< contact-surface components turned to face out of the solid (step 6)
  std::size_t output_vertices = 0;   ///< of the contact surface
  std::size_t output_triangles = 0;  ///< of the contact surface
  std::vector<std::string> notes;  ///< one line per defect found or action taken
};

struct RepairedMesh {
  TriangleMesh mesh;                  ///< the contact surface
  std::optional<TriangleMesh> solid;  ///< the closed solid, when it is not `mesh` itself
  RepairReport report;

  /// The closed solid (`mesh` when the contact surface is one). Meaningful
  /// only when report.volume_valid.
  [[nodiscard]] const TriangleMesh& solid_mesh() const { return solid ? *solid : mesh; }
};

/// Repairs `mesh` as described above. Throws InputError on an empty mesh,
/// invalid indices, non-finite coordinates, invalid options, or (with
/// require_closed) when no closed solid can be made.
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
