// Approximate convex decomposition of a closed solid, for physics engines
// that collide a mesh by its convex hull (MuJoCo does: docs/simulation.md,
// "The object"). A non-convex object becomes a set of convex pieces whose
// union stands in for it in contact.
//
// Method: HACD, Mamou and Ghorbel's hierarchical approximate convex
// decomposition ("A simple and efficient approach for 3D mesh approximate
// convex decomposition", ICIP 2009), as shipped by Bullet (libHACD). HACD
// clusters the surface triangles bottom-up, merging the pair of adjacent
// clusters whose convex hull is least concave, and stops when the next
// merge would exceed a concavity bound or the piece count reaches a floor.
// Each piece is the convex hull of one cluster. HACD measures concavity at
// the cluster's points along their normals, which misses a hull spanning a
// gap no point faces (a flat arc of a mug's rim closing over its opening),
// so a refinement then checks each hull against the solid (the branch and
// bound of hausdorff.hpp) and splits those reaching out too far. HACD's cost grows faster
// than linearly with the triangle count, so a finer mesh is first simplified
// by edge collapse (geometry/simplify.hpp); the pieces are then hulls of the
// simplified surface, and the Hausdorff distance (hausdorff.hpp) is measured
// against the original solid.
//
// Lengths are the mesh's units (metres for the simulation). Pieces are
// closed convex polytopes: triangles counter-clockwise seen from outside.
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <cstddef>
#include <vector>

namespace inertigrasp::simulation {

struct DecompositionOptions {
  /// HACD's concavity bound, as a fraction of the solid's longest
  /// bounding-box side: merging stops before a piece's concavity (the
  /// deepest point of its hull off the surface it covers) would exceed it.
  double concavity = 0.004;
  /// At most this many pieces: when the concavity bound leaves more, the
  /// merging continues past it down to three quarters of this, the rest
  /// being left for the refinement.
  std::size_t max_pieces = 64;
  /// Refinement: a piece reaching further than this out of the solid
  /// (fraction of the longest side) is split in two by HACD on its own
  /// triangles, while fewer than max_pieces pieces exist.
  double max_excess = 0.008;
  /// Meshes with more triangles are simplified to about this many first
  /// (0: never simplify).
  std::size_t simplify_to = 3000;
  /// Vertices kept per hull (HACD keeps the hull's most significant ones);
  /// 0 keeps every vertex of the full hull.
  std::size_t max_hull_vertices = 64;
  /// Pieces whose volume is below this fraction of the solid's volume are
  /// dropped (slivers a physics engine cannot give a positive volume).
  double min_piece_volume = 1e-7;
};

/// A convex piece: the hull's vertices and its triangles (outward).
struct ConvexPiece {
  geometry::TriangleMesh hull;
  double volume = 0.0;
};

struct ConvexDecomposition {
  std::vector<ConvexPiece> pieces;
  std::size_t input_triangles = 0;       ///< of the solid given
  std::size_t decomposed_triangles = 0;  ///< HACD's input (after simplification)
  std::size_t dropped_pieces = 0;        ///< slivers below min_piece_volume
  std::size_t splits = 0;                ///< pieces the refinement split
  double seconds = 0.0;                  ///< wall clock, simplification included
  DecompositionOptions options;          ///< as used
};

/// Throws InputError for options out of range (concavity and max_excess
/// finite and > 0, max_pieces >= 1, min_piece_volume finite in [0, 1)) or a solid that is
/// empty, not closed or has no volume. Deterministic: the same mesh and
/// options give the same pieces. HACD keeps process-wide state, so calls
/// are serialised internally (safe from several threads, one at a time).
[[nodiscard]] ConvexDecomposition decompose(const geometry::TriangleMesh& solid,
                                            const DecompositionOptions& options = {});

}  // namespace inertigrasp::simulation
