// repair_mesh(): the policy that strings the repair stages together and the
// report they fill (see repair.hpp). No CGAL here; each stage lives in its own
// translation unit (repair_internal.hpp).
#include "repair_internal.hpp"

#include <Eigen/Eigenvalues>

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/repair.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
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

std::string defects_summary(const RepairReport& r, double signed_volume_of_surface) {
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
  if (r.closed && !(signed_volume_of_surface > 0.0)) s << sep << "signed volume " << signed_volume_of_surface << " <= 0";
  return s.str();
}

// Thickness of the soup across its thinnest direction (the smallest
// principal direction of its vertices): zero for a sheet lying in one plane,
// which no solid of its shape has.
double thickness(const TriangleMesh& soup) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : soup.vertices) mean += v;
  mean /= static_cast<double>(soup.vertices.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& v : soup.vertices) scatter += (v - mean) * (v - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  const Eigen::Vector3d normal = eigen.eigenvectors().col(0);
  double lo = 0.0, hi = 0.0;
  for (const Eigen::Vector3d& v : soup.vertices) {
    lo = std::min(lo, normal.dot(v - mean));
    hi = std::max(hi, normal.dot(v - mean));
  }
  return hi - lo;
}

// Steps 3 and 4 on one soup: what a candidate for the contact surface or the
// solid is once oriented, and whether it bounds a volume.
struct Oriented {
  TriangleMesh mesh;
  OrientedMesh orientation;  // counts (left zero when the soup needed no CGAL work)
  bool cgal_oriented = false;
  bool closed = false;
  std::size_t faces_reversed = 0;
  std::optional<SelfIntersections> self_intersections;
  double self_intersecting_area_fraction = 0.0;
  bool spoiled = false;  // self-intersections spoil the volume
  double volume = 0.0;
  [[nodiscard]] bool solid() const { return closed && volume > 0.0 && !spoiled; }
};

Oriented orient_and_check(const TriangleMesh& soup, const SoupDiagnostics& d, bool duplicates_removed,
                          std::size_t components, const RepairOptions& options) {
  Oriented out;
  // A soup that is already a consistently oriented, closed 2-manifold
  // without zero-area faces needs none of CGAL's orientation work (the
  // common case, and the costly half of the repair time on 100k triangles).
  const bool already_oriented_manifold = !duplicates_removed && d.boundary_edges == 0 && d.non_manifold_edges == 0 &&
                                         d.non_manifold_vertices == 0 && d.misoriented_edges == 0 &&
                                         d.zero_area_faces == 0;
  if (already_oriented_manifold) {
    out.mesh = soup;
    out.closed = true;
  } else {
    out.orientation = cgal_stage("orientation", [&] { return orient_soup(soup); });
    out.cgal_oriented = true;
    out.mesh = std::move(out.orientation.mesh);
    out.closed = out.orientation.closed;
    // Collapsing zero-area faces can leave nothing (every vertex on one
    // line): an empty mesh counts as closed, and orient_to_bound_a_volume
    // crashed on it.
    if (out.mesh.empty())
      throw InputError("repair_mesh: every triangle has zero area (the vertices are collinear); nothing bounds a volume");
  }
  if (out.closed) {
    if (already_oriented_manifold && components == 1) {
      // One closed shell: orient_to_bound_a_volume would reverse it iff its
      // volume is negative; the divergence sum decides the same, cheaper.
      if (signed_volume(out.mesh) < 0.0) {
        for (Triangle& t : out.mesh.triangles) std::swap(t[1], t[2]);
        out.faces_reversed = out.mesh.num_triangles();
      }
    } else {
      out.faces_reversed = cgal_stage("orient_to_bound_a_volume", [&] { return orient_to_bound_volume(out.mesh); });
    }
  }
  if (options.check_self_intersections) {
    out.self_intersections = cgal_stage("self-intersection count", [&] { return count_self_intersections(out.mesh); });
    const double area = surface_area(out.mesh);
    out.self_intersecting_area_fraction = area > 0.0 ? out.self_intersections->intersecting_area / area : 0.0;
    out.spoiled = out.self_intersections->between_components > 0 ||
                  out.self_intersecting_area_fraction > options.max_self_intersection_area_fraction;
  }
  out.volume = signed_volume(out.mesh);
  return out;
}

void report_orientation(RepairReport& r, const Oriented& o) {
  r.vertices_split_to_orient = o.orientation.vertices_split;
  r.faces_flipped_for_consistency = o.orientation.faces_flipped;
  r.stitched_edges = o.orientation.stitched_edges;
  r.zero_area_faces_removed = o.orientation.zero_area_faces_before - o.orientation.zero_area_faces_after;
  note_if(r, r.vertices_split_to_orient, "vertices split at non-manifold spots to orient the surface");
  note_if(r, r.faces_flipped_for_consistency, "faces flipped for a consistent orientation");
  note_if(r, r.stitched_edges, "border edge pairs stitched");
  note_if(r, r.zero_area_faces_removed, "zero-area faces collapsed");
  note_if(r, o.orientation.zero_area_faces_after, "zero-area faces could not be removed");
  r.open_boundary_cycles = o.orientation.boundary_cycles;
  r.closed = o.closed;
  r.faces_reversed_to_bound_volume = o.faces_reversed;
  r.orientation_reversed = o.faces_reversed > 0;
  note_if(r, r.faces_reversed_to_bound_volume, "faces reversed to bound a volume (mesh or shell was inward)");
  if (!o.self_intersections) return;
  const SelfIntersections& si = *o.self_intersections;
  r.self_intersections_checked = true;
  r.self_intersections = si.intersecting_pairs;
  r.self_intersections_between_components = si.between_components;
  r.self_intersecting_area_fraction = o.self_intersecting_area_fraction;
  r.self_intersections_spoil_volume = o.spoiled;
  if (si.intersecting_pairs > 0) {
    std::ostringstream msg;
    msg << si.intersecting_pairs << " self-intersecting face pairs (" << si.between_components
        << " between components, faces involved cover " << r.self_intersecting_area_fraction
        << " of the area): " << (o.spoiled ? "the volume is not reliable" : "local, volume kept");
    r.notes.push_back(msg.str());
  }
  note_if(r, si.touching_pairs, "face pairs touching at a split vertex or edge (not counted as intersecting)");
}

void report_holes(RepairReport& r, const HoleFilling& filled, const char* into) {
  r.holes_filled = filled.filled;
  r.hole_faces_added = filled.faces_added;
  r.hole_area_added = filled.area_added;
  r.largest_hole_diagonal = filled.largest_diagonal;
  if (filled.filled > 0) {
    std::ostringstream msg;
    msg << filled.filled << " holes filled in the " << into << " with " << filled.faces_added << " triangles (area "
        << filled.area_added << ", largest hole diagonal " << filled.largest_diagonal << ")";
    r.notes.push_back(msg.str());
  }
  if (filled.filled < filled.holes)
    r.notes.push_back(std::to_string(filled.holes - filled.filled) +
                      " holes left open (larger than max_hole_fraction or not triangulable)");
}

/// The soup with its small holes filled, oriented and checked, when that is
/// a valid solid.
std::optional<Oriented> hole_filled_solid(const TriangleMesh& soup, double max_hole_diagonal,
                                          const RepairOptions& options, HoleFilling& filled) {
  TriangleMesh patched = soup;
  filled = cgal_stage("hole filling", [&] { return fill_small_holes(patched, max_hole_diagonal); });
  if (filled.filled == 0) return std::nullopt;
  const SoupDiagnostics d = diagnose_soup(patched);
  Oriented o = orient_and_check(patched, d, false, d.components, options);
  if (!o.solid()) return std::nullopt;
  return o;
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
  if (d.boundary_edges > 0) r.holes = boundary_loops(clean.mesh).size();
  const double max_hole_diagonal = options.max_hole_fraction * diagonal;

  // 3-4. the contact surface (with its holes filled only when asked).
  SoupDiagnostics contact_d = d;
  std::size_t contact_components = r.components;
  bool contact_patched = false;
  if (r.holes > 0 && options.fill_holes_in_contact_surface) {
    const HoleFilling filled =
        cgal_stage("hole filling", [&] { return fill_small_holes(clean.mesh, max_hole_diagonal); });
    report_holes(r, filled, "contact surface");
    contact_patched = filled.filled > 0;
    if (contact_patched) {
      contact_d = diagnose_soup(clean.mesh);
      contact_components = contact_d.components;
    }
  }
  Oriented contact = orient_and_check(clean.mesh, contact_d, r.duplicate_faces_removed > 0 || contact_patched,
                                      contact_components, options);
  report_orientation(r, contact);
  r.outward = contact.closed && contact.volume > 0.0;

  // 5. the solid: the contact surface, its hole-filled copy, or an envelope.
  std::string why_not_solid = contact.solid() ? std::string() : defects_summary(r, contact.volume);
  std::optional<Oriented> filled_solid;
  const bool try_filling = !contact.solid() && options.fill_holes && !options.fill_holes_in_contact_surface &&
                           r.holes > 0 && options.wrap != WrapPolicy::Always;
  if (try_filling) {
    HoleFilling filled;
    filled_solid = hole_filled_solid(clean.mesh, max_hole_diagonal, options, filled);
    if (filled_solid) report_holes(r, filled, "solid");
    else if (filled.filled > 0)
      r.notes.push_back("filling " + std::to_string(filled.filled) + " of " + std::to_string(filled.holes) +
                        " holes did not give a valid solid");
    else
      r.notes.push_back("no hole is small enough to fill (max_hole_fraction " +
                        std::to_string(options.max_hole_fraction) + ")");
  }
  // A sheet lying in one plane has no solid of its shape: its envelope would
  // be a plate as thick as the wrap's offset, all of it invented.
  const bool flat = !contact.solid() && !filled_solid && thickness(clean.mesh) <= 1e-9 * diagonal;
  const bool wrap = !flat && (options.wrap == WrapPolicy::Always ||
                              (options.wrap == WrapPolicy::WhenNotClosed && !contact.solid() && !filled_solid));
  TriangleMesh surface = std::move(contact.mesh);
  if (contact.solid() && !wrap) {
    r.solid_source = SolidSource::ContactSurface;
    r.signed_volume_after = contact.volume;
  } else if (filled_solid) {
    r.solid_source = SolidSource::HoleFilled;
    r.signed_volume_after = filled_solid->volume;
    out.solid = std::move(filled_solid->mesh);
  } else if (wrap) {
    r.wrap_alpha = options.wrap_alpha * diagonal;
    r.wrap_offset = options.wrap_offset * diagonal;
    TriangleMesh envelope = cgal_stage("alpha wrap", [&] { return alpha_wrap(clean.mesh, r.wrap_alpha, r.wrap_offset); });
    const SoupDiagnostics wd = diagnose_soup(envelope);
    if (envelope.empty() || wd.boundary_edges > 0 || wd.non_manifold_edges > 0)
      throw InputError("repair_mesh: no closed solid of this shape could be made: the alpha-wrap envelope is not "
                       "closed (alpha " + std::to_string(r.wrap_alpha) + "); try a smaller wrap_alpha");
    if (signed_volume(envelope) < 0.0)
      for (Triangle& t : envelope.triangles) std::swap(t[1], t[2]);
    r.wrapped = true;
    r.solid_source = SolidSource::AlphaWrap;
    r.mass_approximate = true;
    const double volume = signed_volume(envelope);
    const double area = surface_area(envelope);
    r.signed_volume_after = volume;
    // A thin shell around sheets has 2V/A of about 2 x offset; a solid much
    // more. A sheet has no volume of its own: all of the envelope's is
    // uncertain. Otherwise the envelope adds about offset x area.
    r.wrap_is_thin_shell = 2.0 * volume < 6.0 * r.wrap_offset * area;
    r.volume_uncertainty = r.wrap_is_thin_shell ? volume : std::min(volume, r.wrap_offset * area);
    std::ostringstream msg;
    msg << "solid: an alpha-wrap envelope (alpha " << r.wrap_alpha << ", offset " << r.wrap_offset
        << "), mass properties approximate: volume over-estimated by up to " << r.volume_uncertainty;
    if (!why_not_solid.empty()) msg << "; the contact surface is not a valid solid: " << why_not_solid;
    r.notes.push_back(msg.str());
    if (r.wrap_is_thin_shell) {
      std::ostringstream thin;
      thin << "the envelope is a thin shell (mean thickness " << 2.0 * volume / area << " < 6 x offset) around open "
           << "sheets: the mass properties are those of sheets " << 2.0 * r.wrap_offset << " thick";
      r.notes.push_back(thin.str());
    }
    out.solid = std::move(envelope);
  }
  r.volume_valid = r.solid_source != SolidSource::None;
  if (!r.volume_valid) {
    if (flat) why_not_solid = "flat: every triangle lies in one plane, so no solid of its shape exists";
    if (options.require_closed && flat)
      throw InputError("repair_mesh: no closed solid could be made: the mesh is " + why_not_solid +
                       "; require_closed=false accepts it without mass properties");
    if (options.require_closed)
      throw InputError("repair_mesh: no closed solid could be made: the mesh is not a valid solid (" + why_not_solid + ")" +
                       (options.fill_holes ? std::string() : std::string(" and hole filling is off")) +
                       "; WrapPolicy::WhenNotClosed builds a watertight alpha-wrap envelope, or require_closed=false "
                       "accepts it flagged volume_valid=false");
    r.notes.push_back("volume NOT valid: " + why_not_solid);
    r.signed_volume_after = contact.volume;
  }

  // 6. the contact surface faces out of the solid.
  if (out.solid) {
    // Probes beyond the envelope's offset (it lies that far outside the
    // surface on both sides of a wall); a hole-filled solid contains the
    // surface's own faces, so a short probe suffices.
    const double probe = r.wrapped ? 2.0 * r.wrap_offset : 1e-4 * diagonal;
    r.components_reoriented = cgal_stage("orientation by the solid", [&] {
      return orient_components_by_solid(surface, *out.solid, probe);
    });
    note_if(r, r.components_reoriented, "contact-surface components turned to face out of the solid");
    r.solid_triangles = out.solid->num_triangles();
  } else {
    r.solid_triangles = r.volume_valid ? surface.num_triangles() : 0;
  }
  r.output_vertices = surface.num_vertices();
  r.output_triangles = surface.num_triangles();
  out.mesh = std::move(surface);
  return out;
}

const char* to_string(SolidSource source) {
  switch (source) {
    case SolidSource::ContactSurface: return "contact-surface";
    case SolidSource::HoleFilled: return "hole-filled";
    case SolidSource::AlphaWrap: return "alpha-wrap";
    case SolidSource::None: return "none";
  }
  return "?";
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
  s << "holes: " << r.holes << " found, " << r.holes_filled << " filled (" << r.hole_faces_added << " triangles, area "
    << r.hole_area_added << "), " << r.open_boundary_cycles << " boundary cycles left in the contact surface\n";
  s << "contact surface closed: " << (r.closed ? "yes" : "no") << ", outward: " << (r.outward ? "yes" : "no")
    << ", orientation reversed: " << (r.orientation_reversed ? "yes" : "no") << " (" << r.faces_reversed_to_bound_volume
    << " faces), components turned to face out of the solid: " << r.components_reoriented << "\n";
  s << "self-intersections: ";
  if (r.self_intersections_checked)
    s << r.self_intersections << " face pairs, " << r.self_intersections_between_components
      << " between components, area fraction " << r.self_intersecting_area_fraction
      << (r.self_intersections_spoil_volume ? " (volume not reliable)\n" : "\n");
  else
    s << "not checked\n";
  s << "solid: " << to_string(r.solid_source);
  if (r.wrapped)
    s << " (alpha " << r.wrap_alpha << ", offset " << r.wrap_offset << (r.wrap_is_thin_shell ? ", THIN SHELL)" : ")");
  s << ", " << r.solid_triangles << " triangles, signed volume " << r.signed_volume_after
    << ", volume valid: " << (r.volume_valid ? "yes" : "NO");
  if (r.mass_approximate) s << ", APPROXIMATE (volume uncertain by up to " << r.volume_uncertainty << ")";
  s << "\n";
  s << "contact surface: " << r.output_vertices << " vertices, " << r.output_triangles << " triangles\n";
  for (const std::string& n : r.notes) s << "note: " << n << "\n";
  return s.str();
}

}  // namespace inertigrasp::geometry
