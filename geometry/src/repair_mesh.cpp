// repair_mesh(): the policy that strings the repair stages together and the
// report they fill (see repair.hpp). No CGAL here; each stage lives in its own
// translation unit (repair_internal.hpp).
#include "repair_internal.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/repair.hpp>

#include <cmath>
#include <sstream>

namespace inertigrasp::geometry {
namespace {

using namespace repair_detail;

void check_options(const RepairOptions& o) {
  auto fail = [](const char* name, double value, const char* accepted) {
    std::ostringstream msg;
    msg << "RepairOptions::" << name << " = " << value << ": must be " << accepted;
    throw InputError(msg.str());
  };
  if (!std::isfinite(o.max_hole_fraction) || o.max_hole_fraction < 0.0)
    fail("max_hole_fraction", o.max_hole_fraction, "finite and >= 0");
  // Lower bounds: alpha_wrap_3's cost grows like (1 / alpha)^2; below these
  // a wrap takes minutes instead of seconds.
  if (!std::isfinite(o.wrap_alpha) || !(o.wrap_alpha >= 1e-3))
    fail("wrap_alpha", o.wrap_alpha, "finite and >= 1e-3 (a fraction of the bounding-box diagonal)");
  if (!std::isfinite(o.wrap_offset) || !(o.wrap_offset >= 1e-6))
    fail("wrap_offset", o.wrap_offset, "finite and >= 1e-6 (a fraction of the bounding-box diagonal)");
  if (!std::isfinite(o.max_self_intersection_area_fraction) || o.max_self_intersection_area_fraction < 0.0)
    fail("max_self_intersection_area_fraction", o.max_self_intersection_area_fraction, "finite and >= 0");
}

// CGAL reports failures it cannot recover from (a violated precondition on
// odd geometry) by exceptions; say which stage failed instead of letting an
// anonymous exception escape.
template <class F>
auto cgal_stage(const char* stage, F&& f) {
  try {
    return f();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(std::string("repair_mesh: CGAL failed during ") + stage + ": " + e.what());
  }
}

template <class T>
void note_if(RepairReport& r, T count, const std::string& text) {
  if (count > 0) r.notes.push_back(std::to_string(count) + " " + text);
}

std::string defects_summary(const RepairReport& r) {
  std::ostringstream s;
  const char* sep = "";
  if (!r.closed) {
    s << sep << "not closed (" << r.open_boundary_cycles << " boundary cycles left)";
    sep = ", ";
  }
  if (r.self_intersections_spoil_volume) {
    s << sep << r.self_intersections << " self-intersecting face pairs (" << r.self_intersections_between_components
      << " between components)";
    sep = ", ";
  }
  if (r.closed && !r.outward) s << sep << "signed volume " << r.signed_volume_after << " <= 0";
  return s.str();
}

}  // namespace

RepairedMesh repair_mesh(const TriangleMesh& input, const RepairOptions& options) {
  check_options(options);
  if (input.empty()) throw InputError("repair_mesh: the mesh has no triangles; a non-empty triangle mesh is required");
  validate(input, "repair_mesh input");

  RepairedMesh out;
  RepairReport& r = out.report;
  r.input_vertices = input.num_vertices();
  r.input_triangles = input.num_triangles();
  r.signed_volume_before = signed_volume(input);
  const double diagonal = bounding_box(input).diagonal();
  if (!(diagonal > 0.0)) throw InputError("repair_mesh: all vertices coincide (bounding-box diagonal 0)");

  // 1. weld; drop faces with a repeated vertex.
  CleanSoup clean = clean_soup(input);
  r.merged_vertices = clean.merged_vertices;
  r.unreferenced_vertices = clean.unreferenced_vertices;
  r.degenerate_faces_removed = clean.degenerate_faces_removed;
  note_if(r, r.merged_vertices, "vertices welded (duplicated positions)");
  note_if(r, r.unreferenced_vertices, "unreferenced vertices removed");
  note_if(r, r.degenerate_faces_removed, "faces with a repeated vertex removed");
  if (clean.mesh.empty())
    throw InputError("repair_mesh: every triangle is degenerate (repeated vertex after welding); nothing to repair");

  // 2. diagnose the welded soup, duplicate faces included, then drop those.
  const SoupDiagnostics d = diagnose_soup(clean.mesh);
  r.components = d.components;
  r.boundary_edges = d.boundary_edges;
  r.non_manifold_edges = d.non_manifold_edges;
  r.non_manifold_vertices = d.non_manifold_vertices;
  r.misoriented_edges = d.misoriented_edges;
  r.zero_area_faces = d.zero_area_faces;
  if (r.components > 1) r.notes.push_back(std::to_string(r.components) + " components");
  note_if(r, r.boundary_edges, "boundary edges (holes or open patches)");
  note_if(r, r.non_manifold_edges, "non-manifold edges (more than two faces)");
  note_if(r, r.non_manifold_vertices, "non-manifold (pinched) vertices");
  note_if(r, r.misoriented_edges, "mis-oriented edges (inconsistently oriented faces)");
  note_if(r, r.zero_area_faces, "zero-area faces");
  const DuplicateRemoval dup = remove_duplicate_faces(clean.mesh);
  r.duplicate_faces_removed = dup.removed;
  r.back_to_back_pairs_removed = dup.back_to_back_pairs_removed;
  note_if(r, r.duplicate_faces_removed, "duplicate faces removed");
  note_if(r, r.back_to_back_pairs_removed, "back-to-back face pairs (zero-volume fins) removed among them");

  // 3. fill small holes, orient, stitch, collapse degenerate faces, bound a
  // volume. A soup that is already a consistently oriented, closed 2-manifold
  // without zero-area faces needs none of CGAL's orientation work (the common
  // case, and the costly half of the repair time on 100k triangles).
  if (d.boundary_edges > 0) {
    r.holes = boundary_loops(clean.mesh).size();
    if (options.fill_holes) {
      const HoleFilling filled =
          cgal_stage("hole filling", [&] { return fill_small_holes(clean.mesh, options.max_hole_fraction * diagonal); });
      r.holes_filled = filled.filled;
      r.hole_faces_added = filled.faces_added;
      note_if(r, r.holes_filled, "holes filled with " + std::to_string(r.hole_faces_added) + " triangles");
      if (filled.filled < filled.holes)
        r.notes.push_back(std::to_string(filled.holes - filled.filled) +
                          " holes left open (larger than max_hole_fraction or not triangulable)");
    }
  }
  const bool already_oriented_manifold = r.duplicate_faces_removed == 0 && d.boundary_edges == 0 &&
                                         d.non_manifold_edges == 0 && d.non_manifold_vertices == 0 &&
                                         d.misoriented_edges == 0 && d.zero_area_faces == 0;
  TriangleMesh mesh;
  bool closed = false;
  if (already_oriented_manifold) {
    mesh = clean.mesh;
    closed = true;
  } else {
    OrientedMesh oriented = cgal_stage("orientation", [&] { return orient_soup(clean.mesh); });
    r.vertices_split_to_orient = oriented.vertices_split;
    r.faces_flipped_for_consistency = oriented.faces_flipped;
    r.stitched_edges = oriented.stitched_edges;
    r.zero_area_faces_removed = oriented.zero_area_faces_before - oriented.zero_area_faces_after;
    note_if(r, r.vertices_split_to_orient, "vertices split at non-manifold spots to orient the surface");
    note_if(r, r.faces_flipped_for_consistency, "faces flipped for a consistent orientation");
    note_if(r, r.stitched_edges, "border edge pairs stitched");
    note_if(r, r.zero_area_faces_removed, "zero-area faces collapsed");
    note_if(r, oriented.zero_area_faces_after, "zero-area faces could not be removed");
    r.open_boundary_cycles = oriented.boundary_cycles;
    mesh = std::move(oriented.mesh);
    closed = oriented.closed;
    // Collapsing zero-area faces can leave nothing (every vertex on one
    // line): an empty mesh counts as closed, and orient_to_bound_a_volume
    // crashed on it.
    if (mesh.empty())
      throw InputError("repair_mesh: every triangle has zero area (the vertices are collinear); nothing bounds a volume");
  }
  r.closed = closed;
  if (closed) {
    if (already_oriented_manifold && r.components == 1) {
      // One closed shell: orient_to_bound_a_volume would reverse it iff its
      // volume is negative; the divergence sum decides the same, cheaper.
      if (signed_volume(mesh) < 0.0) {
        for (Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
        r.faces_reversed_to_bound_volume = mesh.num_triangles();
      }
    } else {
      r.faces_reversed_to_bound_volume = cgal_stage("orient_to_bound_a_volume", [&] { return orient_to_bound_volume(mesh); });
    }
    r.orientation_reversed = r.faces_reversed_to_bound_volume > 0;
    note_if(r, r.faces_reversed_to_bound_volume, "faces reversed to bound a volume (mesh or shell was inward)");
  }

  // 4. self-intersections.
  if (options.check_self_intersections) {
    const SelfIntersections si = cgal_stage("self-intersection count", [&] { return count_self_intersections(mesh); });
    r.self_intersections_checked = true;
    r.self_intersections = si.intersecting_pairs;
    r.self_intersections_between_components = si.between_components;
    const double area = surface_area(mesh);
    r.self_intersecting_area_fraction = area > 0.0 ? si.intersecting_area / area : 0.0;
    r.self_intersections_spoil_volume =
        si.between_components > 0 || r.self_intersecting_area_fraction > options.max_self_intersection_area_fraction;
    if (si.intersecting_pairs > 0) {
      std::ostringstream msg;
      msg << si.intersecting_pairs << " self-intersecting face pairs (" << si.between_components
          << " between components, faces involved cover " << r.self_intersecting_area_fraction
          << " of the area): " << (r.self_intersections_spoil_volume ? "the volume is not reliable" : "local, volume kept");
      r.notes.push_back(msg.str());
    }
    note_if(r, si.touching_pairs, "face pairs touching at a split vertex or edge (not counted as intersecting)");
  }
  r.signed_volume_after = signed_volume(mesh);  // of the repaired mesh; replaced below if wrapped
  r.outward = closed && r.signed_volume_after > 0.0;
  const bool solid = r.outward && !r.self_intersections_spoil_volume;

  // 5. wrap, accept flagged, or refuse.
  const bool wrap = options.wrap == WrapPolicy::Always || (options.wrap == WrapPolicy::WhenNotClosed && !solid);
  std::string why_invalid = solid ? std::string() : defects_summary(r);
  if (wrap) {
    r.wrap_alpha = options.wrap_alpha * diagonal;
    r.wrap_offset = options.wrap_offset * diagonal;
    TriangleMesh envelope = cgal_stage("alpha wrap", [&] { return alpha_wrap(clean.mesh, r.wrap_alpha, r.wrap_offset); });
    const SoupDiagnostics wd = diagnose_soup(envelope);
    if (envelope.empty() || wd.boundary_edges > 0 || wd.non_manifold_edges > 0)
      throw InputError("repair_mesh: the alpha-wrap envelope is not closed (alpha " + std::to_string(r.wrap_alpha) +
                       "); try a smaller wrap_alpha");
    if (signed_volume(envelope) < 0.0)
      for (Triangle& t : envelope.triangles) std::swap(t[1], t[2]);
    r.wrapped = true;
    const double volume = signed_volume(envelope);
    const double area = surface_area(envelope);
    // A thin shell around sheets has 2V/A of about 2 x offset; a solid much more.
    r.wrap_is_thin_shell = 2.0 * volume < 6.0 * r.wrap_offset * area;
    std::ostringstream msg;
    msg << "replaced by an alpha-wrap envelope (alpha " << r.wrap_alpha << ", offset " << r.wrap_offset
        << "; volume over-estimated by about offset x area)";
    if (!solid) msg << " because the repaired mesh is " << why_invalid;
    r.notes.push_back(msg.str());
    mesh = std::move(envelope);
    if (r.wrap_is_thin_shell) {
      std::ostringstream thin;
      thin << "the envelope is a thin shell (mean thickness " << 2.0 * volume / area << " < 6 x offset): it wrapped open "
           << "sheets from both sides through an opening wider than alpha, so its volume is not the object's; "
           << "fill the holes (fill_holes, max_hole_fraction) or use a larger wrap_alpha";
      why_invalid = thin.str();
    }
  }
  r.volume_valid = wrap ? !r.wrap_is_thin_shell : solid;
  if (!r.volume_valid) {
    if (options.require_closed) {
      if (wrap) throw InputError("repair_mesh: no valid volume: " + why_invalid);
      throw InputError("repair_mesh: the mesh does not bound a volume after repair: " + why_invalid +
                       "; WrapPolicy::WhenNotClosed builds a watertight alpha-wrap envelope, or require_closed=false "
                       "accepts it flagged volume_valid=false");
    }
    r.notes.push_back("volume NOT valid: " + why_invalid);
  }
  r.signed_volume_after = signed_volume(mesh);
  r.output_vertices = mesh.num_vertices();
  r.output_triangles = mesh.num_triangles();
  out.mesh = std::move(mesh);
  return out;
}

std::string to_text(const RepairReport& r) {
  std::ostringstream s;
  s << "input: " << r.input_vertices << " vertices, " << r.input_triangles << " triangles, signed volume "
    << r.signed_volume_before << "\n";
  s << "cleaned: " << r.merged_vertices << " vertices welded, " << r.unreferenced_vertices << " unreferenced removed, "
    << r.degenerate_faces_removed << " degenerate and " << r.duplicate_faces_removed << " duplicate faces removed\n";
  s << "found: " << r.components << " components, " << r.boundary_edges << " boundary edges, " << r.non_manifold_edges
    << " non-manifold edges, " << r.non_manifold_vertices << " non-manifold vertices, " << r.misoriented_edges
    << " mis-oriented edges, " << r.zero_area_faces << " zero-area faces\n";
  s << "oriented: " << r.faces_flipped_for_consistency << " faces flipped, " << r.vertices_split_to_orient
    << " vertices split, " << r.stitched_edges << " edges stitched, " << r.zero_area_faces_removed
    << " zero-area faces collapsed\n";
  s << "holes: " << r.holes << " found, " << r.holes_filled << " filled (" << r.hole_faces_added << " triangles), "
    << r.open_boundary_cycles << " boundary cycles left\n";
  s << "closed: " << (r.closed ? "yes" : "no") << ", outward: " << (r.outward ? "yes" : "no")
    << ", orientation reversed: " << (r.orientation_reversed ? "yes" : "no") << " (" << r.faces_reversed_to_bound_volume
    << " faces)\n";
  s << "self-intersections: ";
  if (r.self_intersections_checked)
    s << r.self_intersections << " face pairs, " << r.self_intersections_between_components
      << " between components, area fraction " << r.self_intersecting_area_fraction
      << (r.self_intersections_spoil_volume ? " (volume not reliable)\n" : "\n");
  else
    s << "not checked\n";
  s << "wrapped: " << (r.wrapped ? "yes" : "no");
  if (r.wrapped)
    s << " (alpha " << r.wrap_alpha << ", offset " << r.wrap_offset << (r.wrap_is_thin_shell ? ", THIN SHELL)" : ")");
  s << "\n";
  s << "output: " << r.output_vertices << " vertices, " << r.output_triangles << " triangles, signed volume "
    << r.signed_volume_after << ", volume valid: " << (r.volume_valid ? "yes" : "NO") << "\n";
  for (const std::string& n : r.notes) s << "note: " << n << "\n";
  return s.str();
}

}  // namespace inertigrasp::geometry
