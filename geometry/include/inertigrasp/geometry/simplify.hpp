// Changing the resolution of a surface: fewer facets by edge collapse, more
// by Loop subdivision (smooth) or midpoint subdivision (flat). The seed
// paper ran its planner on models of 12 to 1000 facets (its Table I);
// today's scans have 10^4 to 10^6. The benchmark harness (bench/harness/)
// decimates the real objects to about the paper's facet counts to reproduce
// Table I, and subdivides them to measure how the planner scales with the
// facet count (experiments table1 and scaling, docs/experiments.md).
//
// Input of the two CGAL functions: a closed, consistently oriented
// 2-manifold triangle mesh, e.g. a GraspObject's repaired surface
// (geometry/grasp_object.hpp); both keep it closed, manifold and oriented
// as it was (outward stays outward). Units are unchanged. CGAL does their
// work (in the .cpp files only).
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <cstddef>

namespace inertigrasp::geometry {

/// Edge-collapse simplification (CGAL Surface_mesh_simplification with its
/// default Lindstrom-Turk cost and placement, which preserve volume to first
/// order: Lindstrom & Turk, "Fast and memory efficient polygonal
/// simplification", IEEE Visualization 1998) until the mesh has about
/// `target_triangles` triangles: the stop is on the edge count, E = 3F/2 on a
/// closed triangle mesh, and each collapse removes two triangles, so the
/// result has target_triangles or one or two fewer, unless collapses run out
/// first (a collapse that would break the topology is refused), when it has
/// more. A mesh already at or below the target is returned unchanged.
/// Throws InputError when target_triangles < 4 or the mesh is empty, not
/// closed, not manifold or not consistently oriented.
[[nodiscard]] TriangleMesh simplify_edge_collapse(const TriangleMesh& mesh, std::size_t target_triangles);

/// `iterations` steps of Loop subdivision (Loop, "Smooth subdivision
/// surfaces based on triangles", 1987; CGAL Subdivision_method_3): each step
/// splits every triangle into four (F -> 4F) and moves the vertices by Loop's
/// masks, so the surface shrinks towards its smooth limit (a cube loses
/// volume; a fine sphere-like mesh barely changes). Throws InputError when
/// iterations is outside [0, 8], the result would exceed 2^27 triangles, or
/// the mesh is empty, not closed, not manifold or not consistently oriented.
[[nodiscard]] TriangleMesh subdivide_loop(const TriangleMesh& mesh, int iterations);

/// `iterations` steps of flat midpoint subdivision: each step splits every
/// triangle into four at its edge midpoints (neighbours share them), and
/// nothing moves, so the surface, its volume and its features are those of
/// the input at 4^iterations times the facets: the resolution sweep of
/// bench/resolution_bench.cpp. Any triangle mesh is accepted (open, non-
/// manifold); the midpoints are rounded to double, so a triangle's four
/// children are coplanar to within that rounding. Throws InputError when
/// iterations is outside [0, 8], the result would exceed 2^27 triangles or
/// a triangle refers to a missing vertex.
[[nodiscard]] TriangleMesh subdivide_midpoint(const TriangleMesh& mesh, int iterations);

}  // namespace inertigrasp::geometry
