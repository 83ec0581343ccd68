// Tests of repair_mesh(): generated meshes with known defects and closed-form
// volumes (cubes: inward, per-face vertices, a flipped face, duplicate and
// degenerate faces, an open box, nested, overlapping and edge-touching cubes),
// bad input, and the dirty meshes of ../shared/meshes with the counts their
// MANIFEST.tsv gives.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/repair.hpp>

#include <shared_meshes.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <string>

namespace ig = inertigrasp::geometry;
using ig::RepairOptions;
using ig::WrapPolicy;

namespace {

// Axis-aligned cube [o, o + s]^3, 12 outward triangles, appended to `mesh`.
void add_cube(ig::TriangleMesh& mesh, const Eigen::Vector3d& o, double s) {
  const auto base = static_cast<ig::Index>(mesh.vertices.size());
  for (int i = 0; i < 8; ++i)
    mesh.vertices.push_back(o + s * Eigen::Vector3d((i & 1) ? 1 : 0, (i & 2) ? 1 : 0, (i & 4) ? 1 : 0));
  // Quads counter-clockwise seen from outside, on the bit-coded corners.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {1, 3, 7, 5}, {0, 4, 6, 2}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({base + q[0], base + q[1], base + q[2]});
    mesh.triangles.push_back({base + q[0], base + q[2], base + q[3]});
  }
}

ig::TriangleMesh cube(double s = 1.0, const Eigen::Vector3d& o = Eigen::Vector3d::Zero()) {
  ig::TriangleMesh m;
  add_cube(m, o, s);
  return m;
}

// Every triangle with its own three vertices, as STL stores them.
ig::TriangleMesh unindexed(const ig::TriangleMesh& in) {
  ig::TriangleMesh out;
  for (std::size_t f = 0; f < in.triangles.size(); ++f) {
    const auto base = static_cast<ig::Index>(out.vertices.size());
    for (int k = 0; k < 3; ++k) out.vertices.push_back(in.corner(f, k));
    out.triangles.push_back({base, base + 1, base + 2});
  }
  return out;
}

void flip(ig::Triangle& t) { std::swap(t[1], t[2]); }

RepairOptions never_wrap(bool require_closed = true) {
  RepairOptions o;
  o.wrap = WrapPolicy::Never;
  o.require_closed = require_closed;
  return o;
}

}  // namespace

TEST(Repair, CleanCubeIsLeftAlone) {
  const ig::RepairedMesh r = ig::repair_mesh(cube());
  EXPECT_TRUE(r.report.closed);
  EXPECT_TRUE(r.report.outward);
  EXPECT_TRUE(r.report.volume_valid);
  EXPECT_FALSE(r.report.wrapped);
  EXPECT_FALSE(r.report.orientation_reversed);
  EXPECT_EQ(r.report.components, 1u);
  EXPECT_EQ(r.report.boundary_edges + r.report.non_manifold_edges + r.report.misoriented_edges, 0u);
  EXPECT_TRUE(r.report.self_intersections_checked);
  EXPECT_EQ(r.report.self_intersections, 0u);
  EXPECT_EQ(r.mesh.num_triangles(), 12u);
  EXPECT_NEAR(r.report.signed_volume_after, 1.0, 1e-14);
}

TEST(Repair, InwardCubeIsReversed) {
  ig::TriangleMesh m = cube(2.0);
  for (ig::Triangle& t : m.triangles) flip(t);
  const ig::RepairedMesh r = ig::repair_mesh(m);
  EXPECT_NEAR(r.report.signed_volume_before, -8.0, 1e-13);
  EXPECT_TRUE(r.report.orientation_reversed);
  EXPECT_EQ(r.report.faces_reversed_to_bound_volume, 12u);
  EXPECT_EQ(r.report.misoriented_edges, 0u);  // consistent, only globally inward
  EXPECT_NEAR(r.report.signed_volume_after, 8.0, 1e-13);
  EXPECT_NEAR(ig::signed_volume(r.mesh), 8.0, 1e-13);
}

TEST(Repair, PerFaceVerticesAreWeldedAndAFlippedFaceFixed) {
  ig::TriangleMesh m = unindexed(cube());
  flip(m.triangles[7]);
  const ig::RepairedMesh r = ig::repair_mesh(m);
  EXPECT_EQ(r.report.input_vertices, 36u);
  EXPECT_EQ(r.report.merged_vertices, 28u);
  EXPECT_EQ(r.report.misoriented_edges, 3u);
  // orient_polygon_soup keeps either orientation; if it flipped the 11
  // others, orient_to_bound_a_volume reverses all 12 afterwards.
  const std::size_t flipped = r.report.faces_flipped_for_consistency;
  EXPECT_TRUE(flipped == 1 || (flipped == 11 && r.report.faces_reversed_to_bound_volume == 12)) << ig::to_text(r.report);
  EXPECT_EQ(r.mesh.num_vertices(), 8u);
  EXPECT_TRUE(r.report.volume_valid);
  EXPECT_NEAR(r.report.signed_volume_after, 1.0, 1e-14);
}

TEST(Repair, DuplicateDegenerateAndUnreferencedAreRemoved) {
  ig::TriangleMesh m = cube();
  m.triangles.push_back(m.triangles[3]);            // exact duplicate
  m.triangles.push_back({m.triangles[5][2], m.triangles[5][1], m.triangles[5][0]});  // reversed duplicate
  m.triangles.push_back({0, 0, 6});                 // repeated vertex
  m.vertices.emplace_back(5.0, 5.0, 5.0);           // used by nobody
  const ig::RepairedMesh r = ig::repair_mesh(m);
  EXPECT_EQ(r.report.duplicate_faces_removed, 2u);
  EXPECT_EQ(r.report.degenerate_faces_removed, 1u);
  EXPECT_EQ(r.report.unreferenced_vertices, 1u);
  EXPECT_EQ(r.mesh.num_triangles(), 12u);
  EXPECT_NEAR(r.report.signed_volume_after, 1.0, 1e-14);
}

TEST(Repair, OpenBoxIsRefusedAcceptedFlaggedFilledOrWrapped) {
  ig::TriangleMesh open = cube();
  open.triangles.resize(10);  // drop the +x face: one square hole
  try {
    (void)ig::repair_mesh(open, never_wrap());
    ADD_FAILURE() << "open box accepted";
  } catch (const inertigrasp::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("not closed"), std::string::npos) << what;
    EXPECT_NE(what.find("alpha-wrap"), std::string::npos) << what;
  }

  const ig::RepairedMesh flagged = ig::repair_mesh(open, never_wrap(/*require_closed=*/false));
  EXPECT_FALSE(flagged.report.volume_valid);
  EXPECT_FALSE(flagged.report.closed);
  EXPECT_EQ(flagged.report.boundary_edges, 4u);
  EXPECT_EQ(flagged.report.holes, 1u);

  RepairOptions fill = never_wrap();
  fill.fill_holes = true;
  fill.max_hole_fraction = 0.01;  // hole diagonal sqrt(2) vs box sqrt(3): too big
  EXPECT_THROW((void)ig::repair_mesh(open, fill), inertigrasp::InputError);
  fill.max_hole_fraction = 0.9;
  // The solid is the box with its hole filled; the contact surface keeps
  // the file's ten triangles (a patch is not the object's surface).
  const ig::RepairedMesh filled = ig::repair_mesh(open, fill);
  EXPECT_EQ(filled.report.holes_filled, 1u);
  EXPECT_EQ(filled.report.hole_faces_added, 2u);
  EXPECT_NEAR(filled.report.hole_area_added, 1.0, 1e-14);
  EXPECT_NEAR(filled.report.largest_hole_diagonal, std::sqrt(2.0), 1e-14);
  EXPECT_EQ(filled.report.solid_source, ig::SolidSource::HoleFilled);
  EXPECT_FALSE(filled.report.closed);
  EXPECT_FALSE(filled.report.mass_approximate);
  EXPECT_TRUE(filled.report.volume_valid);
  EXPECT_EQ(filled.mesh.num_triangles(), 10u);
  ASSERT_TRUE(filled.solid.has_value());
  EXPECT_EQ(filled.solid->num_triangles(), 12u);
  EXPECT_NEAR(filled.report.signed_volume_after, 1.0, 1e-14);  // the planar square is refilled exactly
  EXPECT_NEAR(ig::signed_volume(*filled.solid), 1.0, 1e-14);
  // The contact surface faces out of the solid: its faces are the cube's own.
  for (std::size_t f = 0; f < filled.mesh.num_triangles(); ++f) {
    const Eigen::Vector3d centroid =
        (filled.mesh.corner(f, 0) + filled.mesh.corner(f, 1) + filled.mesh.corner(f, 2)) / 3.0;
    EXPECT_GT(ig::unit_normal(filled.mesh, f).dot(centroid - Eigen::Vector3d::Constant(0.5)), 0.0) << f;
  }
  // With the patches in the contact surface too, it is the solid.
  fill.fill_holes_in_contact_surface = true;
  const ig::RepairedMesh patched = ig::repair_mesh(open, fill);
  EXPECT_EQ(patched.report.solid_source, ig::SolidSource::ContactSurface);
  EXPECT_TRUE(patched.report.closed);
  EXPECT_FALSE(patched.solid.has_value());
  EXPECT_EQ(patched.mesh.num_triangles(), 12u);

  // Default policy (WhenNotClosed) with the default alpha (diagonal / 50):
  // the hole is too big to fill (82 % of the diagonal), the wrap enters
  // through it and wraps the five sheets from both sides: a thin shell, kept
  // as the solid of a sheet object with all of its volume uncertain. The
  // contact surface is still the five sheets.
  const ig::RepairedMesh shell = ig::repair_mesh(open);
  EXPECT_TRUE(shell.report.wrapped);
  EXPECT_TRUE(shell.report.wrap_is_thin_shell);
  EXPECT_TRUE(shell.report.volume_valid);
  EXPECT_TRUE(shell.report.mass_approximate);
  EXPECT_EQ(shell.report.solid_source, ig::SolidSource::AlphaWrap);
  EXPECT_LT(shell.report.signed_volume_after, 0.1);  // about area x 2 offset = 5 x 2 x 0.0029
  EXPECT_DOUBLE_EQ(shell.report.volume_uncertainty, shell.report.signed_volume_after);
  EXPECT_EQ(shell.mesh.num_triangles(), 10u);
  EXPECT_NE(ig::to_text(shell.report).find("THIN SHELL"), std::string::npos);

  // An alpha wider than the hole keeps the wrap outside: a solid envelope
  // about offset outside the cube (plus chord slack), its excess bounded by
  // offset x area.
  RepairOptions wide;
  wide.wrap_alpha = 1.0;
  wide.fill_holes = false;
  const ig::RepairedMesh wrapped = ig::repair_mesh(open, wide);
  EXPECT_TRUE(wrapped.report.wrapped);
  EXPECT_FALSE(wrapped.report.wrap_is_thin_shell);
  EXPECT_TRUE(wrapped.report.volume_valid);
  EXPECT_TRUE(wrapped.report.mass_approximate);
  EXPECT_FALSE(wrapped.report.closed);  // the contact surface is not; the envelope is
  EXPECT_EQ(wrapped.mesh.num_triangles(), 10u);
  const double d = wrapped.report.wrap_offset;
  EXPECT_NEAR(d, std::sqrt(3.0) / 600.0, 1e-15);
  EXPECT_GT(wrapped.report.signed_volume_after, 0.97);
  EXPECT_LT(wrapped.report.signed_volume_after, std::pow(1.0 + 2.0 * d, 3) * 1.01);
  EXPECT_GT(wrapped.report.volume_uncertainty, 5.9 * d);  // offset x the envelope's area (about 6)
  EXPECT_LT(wrapped.report.volume_uncertainty, 6.5 * d);
}

TEST(Repair, BackToBackFinIsRemovedBothFaces) {
  // Welding a pinch can leave a zero-volume fin: a face and its reversed twin
  // hanging on an edge of a closed surface. Keeping one of them would leave
  // the surface open; removing both closes it.
  ig::TriangleMesh m = cube();
  m.vertices.emplace_back(0.5, -1.0, 0.0);
  const ig::Index x = 8;
  m.triangles.push_back({0, 1, x});
  m.triangles.push_back({0, x, 1});
  const ig::RepairedMesh r = ig::repair_mesh(m, never_wrap());
  EXPECT_EQ(r.report.non_manifold_edges, 1u);
  EXPECT_EQ(r.report.duplicate_faces_removed, 2u);
  EXPECT_EQ(r.report.back_to_back_pairs_removed, 1u);
  EXPECT_TRUE(r.report.closed);
  EXPECT_EQ(r.mesh.num_vertices(), 8u);
  EXPECT_NEAR(r.report.signed_volume_after, 1.0, 1e-14);
}

TEST(Repair, PinchedHoleIsSplitIntoSimpleLoopsBeforeFilling) {
  // A 2 x 2 x 1 box whose top is a 2 x 2 grid of unit squares with the two
  // diagonal squares (0,0) and (1,1) missing: their rims touch at the centre
  // vertex, one figure-eight boundary that must be filled as two squares.
  ig::TriangleMesh m;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) m.vertices.emplace_back(x, y, z);
  auto v = [](int x, int y, int z) { return static_cast<ig::Index>(x + 3 * y + 9 * z); };
  auto quad = [&m](ig::Index a, ig::Index b, ig::Index c, ig::Index d) {  // outward, counter-clockwise
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
  };
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) quad(v(i, j, 0), v(i, j + 1, 0), v(i + 1, j + 1, 0), v(i + 1, j, 0));  // bottom
  quad(v(1, 0, 1), v(2, 0, 1), v(2, 1, 1), v(1, 1, 1));  // top square (1,0)
  quad(v(0, 1, 1), v(1, 1, 1), v(1, 2, 1), v(0, 2, 1));  // top square (0,1)
  for (int i = 0; i < 2; ++i) {
    quad(v(i, 0, 0), v(i + 1, 0, 0), v(i + 1, 0, 1), v(i, 0, 1));  // y = 0
    quad(v(i, 2, 0), v(i, 2, 1), v(i + 1, 2, 1), v(i + 1, 2, 0));  // y = 2
    quad(v(0, i, 0), v(0, i, 1), v(0, i + 1, 1), v(0, i + 1, 0));  // x = 0
    quad(v(2, i, 0), v(2, i + 1, 0), v(2, i + 1, 1), v(2, i, 1));  // x = 2
  }
  RepairOptions fill = never_wrap();
  fill.fill_holes = true;
  fill.max_hole_fraction = 1.0;
  const ig::RepairedMesh r = ig::repair_mesh(m, fill);
  EXPECT_EQ(r.report.boundary_edges, 8u);
  EXPECT_EQ(r.report.non_manifold_vertices, 1u);
  EXPECT_EQ(r.report.holes, 2u);
  EXPECT_EQ(r.report.holes_filled, 2u);
  EXPECT_EQ(r.report.hole_faces_added, 4u);
  EXPECT_EQ(r.report.solid_source, ig::SolidSource::HoleFilled);
  EXPECT_FALSE(r.report.closed);  // the contact surface keeps its holes
  EXPECT_EQ(r.report.self_intersections, 0u);
  EXPECT_NEAR(r.report.signed_volume_after, 4.0, 1e-13);
  ASSERT_TRUE(r.solid.has_value());
  EXPECT_NEAR(ig::signed_volume(*r.solid), 4.0, 1e-13);
}

TEST(Repair, NestedCubesBoundTheShellBetweenThem) {
  ig::TriangleMesh m = cube(3.0);
  add_cube(m, Eigen::Vector3d::Constant(1.0), 1.0);  // inside, but outward: must be reversed
  const ig::RepairedMesh r = ig::repair_mesh(m);
  EXPECT_EQ(r.report.components, 2u);
  EXPECT_EQ(r.report.faces_reversed_to_bound_volume, 12u);
  EXPECT_NEAR(r.report.signed_volume_after, 27.0 - 1.0, 1e-12);
  EXPECT_TRUE(r.report.volume_valid);
}

TEST(Repair, OverlappingCubesAreSelfIntersecting) {
  ig::TriangleMesh m = cube();
  add_cube(m, Eigen::Vector3d::Constant(0.5), 1.0);  // union volume 2 - 1/8
  EXPECT_THROW((void)ig::repair_mesh(m, never_wrap()), inertigrasp::InputError);
  const ig::RepairedMesh flagged = ig::repair_mesh(m, never_wrap(false));
  EXPECT_TRUE(flagged.report.closed);
  EXPECT_GT(flagged.report.self_intersections, 0u);
  EXPECT_FALSE(flagged.report.volume_valid);
  EXPECT_NEAR(flagged.report.signed_volume_after, 2.0, 1e-12);  // the double-counted, wrong volume

  const ig::RepairedMesh wrapped = ig::repair_mesh(m);
  EXPECT_TRUE(wrapped.report.wrapped);
  EXPECT_GT(wrapped.report.signed_volume_after, 1.875);
  EXPECT_LT(wrapped.report.signed_volume_after, 1.875 * 1.03);

  RepairOptions unchecked = never_wrap();
  unchecked.check_self_intersections = false;  // then a closed mesh is trusted
  const ig::RepairedMesh trusted = ig::repair_mesh(m, unchecked);
  EXPECT_FALSE(trusted.report.self_intersections_checked);
  EXPECT_TRUE(trusted.report.volume_valid);
}

TEST(Repair, CubesTouchingAlongAnEdgeAreAValidSolid) {
  ig::TriangleMesh m = cube();
  add_cube(m, Eigen::Vector3d(1.0, 1.0, 0.0), 1.0);  // shares the edge x = y = 1
  const ig::RepairedMesh r = ig::repair_mesh(m);
  EXPECT_EQ(r.report.merged_vertices, 2u);
  EXPECT_EQ(r.report.non_manifold_edges, 1u);
  EXPECT_GE(r.report.vertices_split_to_orient, 2u);
  EXPECT_EQ(r.report.self_intersections, 0u);
  EXPECT_TRUE(r.report.volume_valid);
  EXPECT_FALSE(r.report.wrapped);
  EXPECT_NEAR(r.report.signed_volume_after, 2.0, 1e-13);
}

TEST(Repair, FarFromTheOriginKeepsItsDigits) {
  // Welding is exact and the volume is summed about the bbox centre: a cube
  // 1e6 away, given per-face vertices and inward, repairs to volume 1.
  ig::TriangleMesh m = unindexed(cube(1.0, Eigen::Vector3d(1e6, -2e6, 3e6)));
  for (ig::Triangle& t : m.triangles) flip(t);
  const ig::RepairedMesh r = ig::repair_mesh(m);
  EXPECT_EQ(r.report.merged_vertices, 28u);
  EXPECT_TRUE(r.report.orientation_reversed);
  EXPECT_NEAR(r.report.signed_volume_after, 1.0, 1e-6);
}

TEST(Repair, AlwaysWrapReplacesEvenAValidMesh) {
  RepairOptions o;
  o.wrap = WrapPolicy::Always;
  o.wrap_alpha = 0.1;
  o.wrap_offset = 0.01;
  const ig::RepairedMesh r = ig::repair_mesh(cube(), o);
  EXPECT_TRUE(r.report.wrapped);
  EXPECT_TRUE(r.report.closed);
  EXPECT_NEAR(r.report.wrap_alpha, 0.1 * std::sqrt(3.0), 1e-15);
  EXPECT_GT(r.report.signed_volume_after, 1.0);
  EXPECT_LT(r.report.signed_volume_after, std::pow(1.0 + 2.0 * r.report.wrap_offset, 3) * 1.01);
}

TEST(Repair, BadInputIsRefused) {
  EXPECT_THROW((void)ig::repair_mesh(ig::TriangleMesh{}), inertigrasp::InputError);
  ig::TriangleMesh nan = cube();
  nan.vertices[3].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)ig::repair_mesh(nan), inertigrasp::InputError);
  ig::TriangleMesh out_of_range = cube();
  out_of_range.triangles[0][1] = 99;
  EXPECT_THROW((void)ig::repair_mesh(out_of_range), inertigrasp::InputError);
  ig::TriangleMesh point;
  point.vertices.assign(3, Eigen::Vector3d(1, 2, 3));
  point.triangles.push_back({0, 1, 2});
  EXPECT_THROW((void)ig::repair_mesh(point), inertigrasp::InputError);
  ig::TriangleMesh all_degenerate = cube();
  for (ig::Triangle& t : all_degenerate.triangles) t[1] = t[0];
  EXPECT_THROW((void)ig::repair_mesh(all_degenerate), inertigrasp::InputError);
  RepairOptions bad;
  bad.wrap_alpha = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)ig::repair_mesh(cube(), bad), inertigrasp::InputError);
  bad = {};
  bad.max_hole_fraction = -1.0;
  EXPECT_THROW((void)ig::repair_mesh(cube(), bad), inertigrasp::InputError);
}

TEST(Repair, TextReportNamesTheDefects) {
  ig::TriangleMesh m = unindexed(cube());
  for (ig::Triangle& t : m.triangles) flip(t);
  const std::string text = ig::to_text(ig::repair_mesh(m).report);
  EXPECT_NE(text.find("28 vertices welded"), std::string::npos) << text;
  EXPECT_NE(text.find("orientation reversed: yes"), std::string::npos) << text;
  EXPECT_NE(text.find("volume valid: yes"), std::string::npos) << text;
}

// ---- shared meshes (MANIFEST.tsv) -------------------------------------------

namespace {
// Imported without assimp's vertex joining, so that the file's own duplicated
// positions reach repair (MANIFEST counts them on the raw file).
ig::RepairedMesh repair_shared(const std::filesystem::path& path, const RepairOptions& o = {}) {
  return ig::repair_mesh(ig::import_mesh(path, {.join_identical_vertices = false}), o);
}
}  // namespace

TEST(RepairShared, BoeingDuplicatedPositionsAndFlippedFaces) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "boeing.off");
  const ig::RepairedMesh r = repair_shared(path, never_wrap());
  EXPECT_EQ(r.report.merged_vertices, 1477u);
  EXPECT_EQ(r.report.boundary_edges, 0u);  // closed after welding
  EXPECT_EQ(r.report.misoriented_edges, 978u);
  EXPECT_GT(r.report.faces_flipped_for_consistency, 0u);
  EXPECT_TRUE(r.report.closed);
  EXPECT_TRUE(r.report.volume_valid) << ig::to_text(r.report);
  EXPECT_GT(r.report.signed_volume_after, 0.0);
}

TEST(RepairShared, HorseIsGloballyInward) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "horse_gatech.ply");
  const ig::RepairedMesh r = repair_shared(path, never_wrap());
  EXPECT_LT(r.report.signed_volume_before, 0.0);
  EXPECT_TRUE(r.report.orientation_reversed);
  EXPECT_EQ(r.report.faces_reversed_to_bound_volume, 96966u);
  EXPECT_EQ(r.report.misoriented_edges, 0u);
  EXPECT_EQ(r.report.boundary_edges, 0u);
  EXPECT_TRUE(r.report.volume_valid) << ig::to_text(r.report);
  EXPECT_NEAR(r.report.signed_volume_after, -r.report.signed_volume_before, 1e-12 * std::abs(r.report.signed_volume_before) + 1e-15);
}

TEST(RepairShared, WusonInwardWithBoundaryIsRefusedOrWrapped) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "wuson.off");
  EXPECT_THROW((void)repair_shared(path, never_wrap()), inertigrasp::InputError);
  const ig::RepairedMesh r = repair_shared(path);
  EXPECT_EQ(r.report.merged_vertices, 1088u);
  EXPECT_EQ(r.report.components, 54u);
  EXPECT_EQ(r.report.boundary_edges, 412u);
  EXPECT_GT(r.report.non_manifold_vertices, 0u);
  EXPECT_LT(r.report.signed_volume_before, 0.0);
  EXPECT_TRUE(r.report.wrapped);
  EXPECT_TRUE(r.report.volume_valid);
  EXPECT_GT(r.report.signed_volume_after, 0.0);
}

TEST(RepairShared, SphereWithHoleIsClosedByHoleFilling) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "sphereWithHole.stl");
  RepairOptions unfilled = never_wrap();
  unfilled.fill_holes = false;
  EXPECT_THROW((void)repair_shared(path, unfilled), inertigrasp::InputError);
  const ig::RepairedMesh r = repair_shared(path, never_wrap());  // the default: holes up to 0.2 of the size
  EXPECT_EQ(r.report.boundary_edges, 9u);
  EXPECT_EQ(r.report.non_manifold_vertices, 2u);
  // MANIFEST's one hole: a 9-edge rim that touches itself at the two pinched
  // vertices, i.e. three triangular loops, each filled by one triangle.
  EXPECT_EQ(r.report.holes, 3u);
  EXPECT_EQ(r.report.holes_filled, 3u);
  EXPECT_EQ(r.report.hole_faces_added, 3u);
  EXPECT_EQ(r.report.self_intersections, 0u);
  EXPECT_EQ(r.report.solid_source, ig::SolidSource::HoleFilled);
  EXPECT_FALSE(r.report.closed);  // the contact surface keeps the hole
  EXPECT_TRUE(r.report.volume_valid) << ig::to_text(r.report);
  // A coarse polyhedral sphere of diameter 3 (bbox 3 x 3 x 3): inscribed, so a
  // little less than 4/3 pi 1.5^3.
  const double sphere = 4.0 / 3.0 * std::numbers::pi * 1.5 * 1.5 * 1.5;
  EXPECT_LT(r.report.signed_volume_after, sphere);
  EXPECT_GT(r.report.signed_volume_after, 0.85 * sphere);
}

TEST(RepairShared, DirtyMeshesAreRefusedOrWrapped) {
  // Scans with holes, open seams, touching/overlapping pieces: no closed
  // solid by repair alone.
  for (const char* name : {"spider_binary.stl", "teapot_newell.obj", "sofa_sh3d.obj", "ycb_025_mug_vhacd.stl",
                           "dragon_vrip_res4.ply", "gl117_fighter_gl-29.3ds"}) {
    const std::filesystem::path path = inertigrasp::test::shared_mesh(name);
    if (path.empty()) continue;
    EXPECT_THROW((void)repair_shared(path, never_wrap()), inertigrasp::InputError) << name;
    const ig::RepairedMesh r = repair_shared(path);
    EXPECT_TRUE(r.report.wrapped) << name;
    EXPECT_TRUE(r.report.volume_valid) << name;
    EXPECT_GT(r.report.signed_volume_after, 0.0) << name;
  }
}

TEST(RepairShared, ManifestCountsOfDirtyMeshes) {
  struct Expect {
    const char* name;
    std::size_t boundary, non_manifold_edges, non_manifold_vertices, misoriented, components;
  };
  constexpr std::size_t any = std::numeric_limits<std::size_t>::max();
  // Counts MANIFEST.tsv gives that this tool reproduces (same definitions).
  // Not asserted: counts that come from another tool's definitions (dragon's
  // 1606 mis-oriented edges = 2 x its 803 non-manifold ones; spider's and
  // sofa2's non-manifold edges; half-edge counts, see below).
  const Expect expected[] = {
      {"dragon_vrip_res4.ply", any, 803, 7, any, 5},
      {"teapot_newell.obj", 160, any, any, any, 4},
      {"sofa_sh3d.obj", 274, any, 1, any, 5},
      {"spider_binary.stl", 72, any, any, any, 18},
      {"ycb_025_mug_vhacd.stl", any, 73, any, any, 19},
      {"mannequin_sh3d.obj", any, any, any, any, 29},  // MANIFEST's 14 boundary edges = our 7 x 2 (half-edges)
      {"gl117_fighter_gl-29.3ds", 128, 29, any, any, 11},  // its 58 mis-oriented = our 29 x 2
      {"stanford-bunny_scan.obj", 223, 0, 0, 0, 1},
  };
  for (const Expect& e : expected) {
    const std::filesystem::path path = inertigrasp::test::shared_mesh(e.name);
    if (path.empty()) continue;
    const ig::RepairReport r = repair_shared(path, never_wrap(false)).report;
    if (e.boundary != any) {
      EXPECT_EQ(r.boundary_edges, e.boundary) << e.name;
    }
    if (e.non_manifold_edges != any) {
      EXPECT_EQ(r.non_manifold_edges, e.non_manifold_edges) << e.name;
    }
    if (e.non_manifold_vertices != any) {
      EXPECT_EQ(r.non_manifold_vertices, e.non_manifold_vertices) << e.name;
    }
    if (e.misoriented != any) {
      EXPECT_EQ(r.misoriented_edges, e.misoriented) << e.name;
    }
    if (e.components != any) {
      EXPECT_EQ(r.components, e.components) << e.name;
    }
  }
}

TEST(RepairShared, EveryFileGetsASolidByDefault) {
  if (!inertigrasp::test::have_shared_meshes()) GTEST_SKIP() << "no shared meshes";
  std::map<std::string, std::string> sources;
  for (const std::filesystem::path& path : inertigrasp::test::all_shared_meshes()) {
    if (path.extension() == ".iv") continue;
    const ig::TriangleMesh mesh = ig::import_mesh(path);
    const std::string name = path.filename().string();
    // Without wrapping: a closed outward solid (the surface, or the surface
    // with its small holes filled), or refused saying why.
    try {
      const ig::RepairedMesh strict = ig::repair_mesh(mesh, never_wrap());
      EXPECT_TRUE(strict.report.volume_valid) << name;
      EXPECT_NE(strict.report.solid_source, ig::SolidSource::AlphaWrap) << name;
      EXPECT_GT(ig::signed_volume(strict.solid_mesh()), 0.0) << name;
    } catch (const inertigrasp::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("no closed solid could be made"), std::string::npos) << name << ": " << e.what();
    }
    // Default policy: every file gets a solid, and the contact surface is
    // its own triangles (never more than the file had, after cleaning).
    const ig::RepairedMesh r = ig::repair_mesh(mesh);
    EXPECT_TRUE(r.report.volume_valid) << name;
    EXPECT_GT(ig::signed_volume(r.solid_mesh()), 0.0) << name;
    EXPECT_LE(r.mesh.num_triangles(), mesh.num_triangles()) << name;
    EXPECT_EQ(r.report.mass_approximate, r.report.solid_source == ig::SolidSource::AlphaWrap) << name;
    sources[name] = ig::to_string(r.report.solid_source);
  }
  // Which solid each kind of file gets (MANIFEST.tsv says why): clean closed
  // files their own surface; a sphere with one hole and a scan with holes in
  // its base their hole-filled surface; broken or overlapping pieces an
  // envelope.
  const std::map<std::string, std::string> hole_filled_or_wrapped = {
      {"boeing.off", "contact-surface"},        {"dragon_vrip_res4.ply", "alpha-wrap"},
      {"gl117_fighter_gl-29.3ds", "alpha-wrap"}, {"mannequin_sh3d.obj", "alpha-wrap"},
      {"sofa2_sh3d.obj", "alpha-wrap"},          {"sofa_sh3d.obj", "alpha-wrap"},
      {"sphereWithHole.stl", "hole-filled"},     {"spider_binary.stl", "alpha-wrap"},
      {"stanford-bunny_scan.obj", "hole-filled"}, {"teapot_newell.obj", "alpha-wrap"},
      {"wuson.off", "alpha-wrap"},               {"ycb_025_mug_vhacd.stl", "alpha-wrap"},
  };
  for (const auto& [name, source] : sources) {
    const auto expected = hole_filled_or_wrapped.find(name);
    EXPECT_EQ(source, expected == hole_filled_or_wrapped.end() ? "contact-surface" : expected->second) << name;
  }
}

TEST(RepairShared, ScanWithHolesIsClosedByHoleFilling) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "stanford-bunny_scan.obj");
  RepairOptions o = never_wrap();
  o.fill_holes = true;
  o.max_hole_fraction = 0.3;
  const ig::RepairedMesh r = repair_shared(path, o);
  EXPECT_EQ(r.report.boundary_edges, 223u);
  EXPECT_EQ(r.report.holes_filled, r.report.holes);
  EXPECT_TRUE(r.report.volume_valid) << ig::to_text(r.report);
  // Filling the base adds a little volume to the open scan's.
  EXPECT_GT(r.report.signed_volume_after, r.report.signed_volume_before);
  EXPECT_LT(r.report.signed_volume_after, 1.1 * r.report.signed_volume_before);
}

TEST(RepairShared, RepairedAndWrappedMeshesAreFixedPoints) {
  // Repairing a solid again must find nothing: closed, consistently
  // oriented, outward, no welds, same volume; repairing a contact surface
  // again gives it back (the vertices split at non-manifold spots are welded
  // and split again).
  int checked = 0;
  for (const char* name : {"boeing.off", "horse_gatech.ply", "wuson.off", "ycb_005_tomato_soup_can_google16k.obj",
                           "dragon_vrip_res4.ply"}) {
    const std::filesystem::path path = inertigrasp::test::shared_mesh(name);
    if (path.empty()) continue;
    const ig::RepairedMesh once = repair_shared(path);
    ASSERT_TRUE(once.report.volume_valid) << name;
    RepairOptions again = never_wrap();
    const ig::RepairReport twice = ig::repair_mesh(once.solid_mesh(), again).report;
    const ig::RepairedMesh surface_again = ig::repair_mesh(once.mesh, RepairOptions{});
    EXPECT_EQ(surface_again.mesh.num_triangles(), once.mesh.num_triangles()) << name;
    EXPECT_EQ(surface_again.report.misoriented_edges, 0u) << name;
    EXPECT_EQ(twice.merged_vertices, 0u) << name;
    EXPECT_EQ(twice.boundary_edges, 0u) << name;
    EXPECT_EQ(twice.non_manifold_edges, 0u) << name;
    EXPECT_EQ(twice.misoriented_edges, 0u) << name;
    EXPECT_EQ(twice.duplicate_faces_removed, 0u) << name;
    EXPECT_FALSE(twice.orientation_reversed) << name;
    EXPECT_TRUE(twice.volume_valid) << name;
    EXPECT_NEAR(twice.signed_volume_after, once.report.signed_volume_after, 1e-12 * once.report.signed_volume_after)
        << name;
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "no shared meshes";
}
