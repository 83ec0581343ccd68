// Private to the repair translation units: the stages of repair_mesh(), each
// taking and returning plain TriangleMesh so that no CGAL type crosses a
// translation-unit boundary (each CGAL facility compiles in its own .cpp).
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace inertigrasp::geometry::repair_detail {

// repair_soup.cpp -------------------------------------------------------------
struct CleanSoup {
  TriangleMesh mesh;  ///< only referenced vertices, exact duplicates welded
  std::size_t merged_vertices = 0;
  std::size_t unreferenced_vertices = 0;
  std::size_t degenerate_faces_removed = 0;
};
/// Welds vertices with bitwise-equal positions (after -0 -> +0), drops
/// unreferenced vertices and faces with a repeated index.
CleanSoup clean_soup(const TriangleMesh& mesh);

struct DuplicateRemoval {
  std::size_t removed = 0;                    ///< faces removed in all
  std::size_t back_to_back_pairs_removed = 0;  ///< face + reversed twin, both removed
};
/// Removes faces with the vertex set of another face, either keeping one per
/// set or cancelling face/reversed-twin pairs, whichever leaves fewer
/// boundary and non-manifold edges; then drops the vertices left unused.
DuplicateRemoval remove_duplicate_faces(TriangleMesh& mesh);

// repair_diagnostics.cpp ------------------------------------------------------
struct SoupDiagnostics {
  std::size_t components = 0;
  std::size_t boundary_edges = 0;
  std::size_t non_manifold_edges = 0;
  std::size_t non_manifold_vertices = 0;
  std::size_t misoriented_edges = 0;
  std::size_t zero_area_faces = 0;
};
/// Topological counts on an indexed soup (see repair.hpp for definitions).
SoupDiagnostics diagnose_soup(const TriangleMesh& mesh);

/// Component id per face, faces joined through edges they share by vertex
/// index; ids are 0 .. (components - 1) in order of first face.
std::vector<std::uint32_t> face_components(const TriangleMesh& mesh);

// repair_pmp.cpp --------------------------------------------------------------
struct OrientedMesh {
  TriangleMesh mesh;
  std::size_t vertices_split = 0;
  std::size_t faces_flipped = 0;
  std::size_t stitched_edges = 0;
  std::size_t zero_area_faces_before = 0;
  std::size_t zero_area_faces_after = 0;
  std::size_t boundary_cycles = 0;
  bool closed = false;
};
/// orient_polygon_soup -> Surface_mesh -> stitch_borders ->
/// remove_degenerate_faces. Input: the output of clean_soup.
OrientedMesh orient_soup(const TriangleMesh& clean);

/// orient_to_bound_a_volume on a closed, oriented mesh; returns how many faces
/// it reversed.
std::size_t orient_to_bound_volume(TriangleMesh& closed_mesh);

// repair_holes.cpp ------------------------------------------------------------
struct HoleFilling {
  std::size_t holes = 0;
  std::size_t filled = 0;
  std::size_t faces_added = 0;
  double area_added = 0.0;
  double largest_diagonal = 0.0;  ///< of the filled holes' bounding boxes
};
/// Simple boundary loops of a soup (vertex cycles along edges used by one
/// face), split where a loop visits a vertex twice.
std::vector<std::vector<Index>> boundary_loops(const TriangleMesh& soup);

/// Triangulates every boundary loop whose vertices' bounding-box diagonal is
/// <= max_hole_diagonal (absolute length), adding faces to the soup (their
/// orientation is left to orient_soup).
HoleFilling fill_small_holes(TriangleMesh& soup, double max_hole_diagonal);

// repair_self_intersections.cpp -----------------------------------------------
struct SelfIntersections {
  std::size_t intersecting_pairs = 0;  ///< counted: the pair shares no vertex position
  std::size_t touching_pairs = 0;      ///< not counted: pairs that share a vertex position only
  std::size_t between_components = 0;  ///< counted pairs whose faces lie in different components
  double intersecting_area = 0.0;      ///< total area of the faces in counted pairs
};
/// How a candidate pair of the broad phase is decided: the 2-D projection
/// test first (the default), or the exact 3-D predicates alone (the
/// reference the differential test compares against).
enum class NarrowPhase { ProjectionFirst, ExactOnly };
/// How the pairs of faces whose boxes overlap are found: the Morton tree of
/// box_overlap_pairs.hpp (the default), or CGAL's box_self_intersection_d
/// (the reference). Either finds the same pairs, so the count is the same.
enum class BroadPhase { MortonTree, CgalBoxes };
SelfIntersections count_self_intersections(const TriangleMesh& oriented,
                                           NarrowPhase narrow_phase = NarrowPhase::ProjectionFirst,
                                           BroadPhase broad_phase = BroadPhase::MortonTree);

// repair_solid_agreement.cpp --------------------------------------------------
/// Step 6: turns every component of `surface` whose largest faces have the
/// solid on their front side and not behind them (side probes at distance
/// `probe` from the face centroids, up to 32 faces, majority) so that its
/// normals point out of `solid`. Returns how many components were turned.
std::size_t orient_components_by_solid(TriangleMesh& surface, const TriangleMesh& solid, double probe);

// repair_alpha_wrap.cpp -------------------------------------------------------
/// CGAL::alpha_wrap_3 of the triangle soup, alpha and offset absolute.
TriangleMesh alpha_wrap(const TriangleMesh& soup, double alpha, double offset);

}  // namespace inertigrasp::geometry::repair_detail
