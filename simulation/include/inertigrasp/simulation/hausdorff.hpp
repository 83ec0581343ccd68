// How far a convex decomposition (convex_decomposition.hpp) is from the
// solid it stands for: the Hausdorff distance between the solid A and the
// union B of the pieces, H(A, B) = max(sup_{a in A} d(a, B), sup_{b in B} d(b, A)).
//
// Both suprema are attained on boundaries (d(., B) grows along its gradient
// outside B, so its largest value over A lies on A's surface S; likewise for
// d(., A) over B), which gives the two one-sided terms reported:
// - uncovered: sup over S of d(x, B), how far the object's surface lies
//   outside every piece (where a finger could sink into the object);
// - excess: sup over the pieces' boundaries of d(y, A), how far the pieces
//   bulge out of the object (where a finger would stop short of it).
// Each term is maximised by branch and bound over the triangles of its
// surface: on a triangle the distance is bounded from its corners, because
// it is 1-Lipschitz, because a corner inside the target at clearance r
// covers the ball of radius r about it, and because the distance to one
// convex part of the target (a piece, a triangle of the solid) is convex
// and so largest at a corner; a triangle whose bound is within `tolerance`
// of the best value found so far is discarded, the others are split in
// four (docs/simulation.md, "The object"). The result is an interval
// [lower, upper] that contains H, upper - lower <= tolerance unless the
// evaluation budget ran out (then upper is the largest bound left).
// Distances come from Embree closest-point queries (geometry/ray_scene.hpp);
// inside A is the scene's crossing-parity vote, inside a piece its face
// planes.
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>
#include <inertigrasp/simulation/convex_decomposition.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <span>

namespace inertigrasp::simulation {

struct HausdorffOptions {
  /// Width of the reported interval, as a fraction of the solid's longest
  /// bounding-box side.
  double tolerance = 1e-3;
  /// Distance evaluations at most (both terms together).
  std::size_t max_evaluations = 4'000'000;
};

/// One side's supremum, bracketed.
struct DistanceBracket {
  double lower = 0.0;  ///< attained at an evaluated point
  double upper = 0.0;  ///< no point of the surface exceeds it
  Eigen::Vector3d where = Eigen::Vector3d::Zero();  ///< the point attaining `lower`
  std::size_t evaluations = 0;
};

struct HausdorffResult {
  DistanceBracket uncovered;  ///< sup over the solid's surface of the distance to the pieces
  DistanceBracket excess;     ///< sup over the pieces' surfaces of the distance to the solid
  double lower = 0.0, upper = 0.0;  ///< H(A, B) lies in [lower, upper]
  std::size_t evaluations = 0;  ///< both terms
  bool budget_exhausted = false;
  double seconds = 0.0;
};

/// H(solid, union of pieces), lengths in the mesh's units. Throws
/// InputError for an empty solid or piece list, or options out of range
/// (tolerance finite and > 0, max_evaluations >= 1).
[[nodiscard]] HausdorffResult hausdorff_distance(const geometry::TriangleMesh& solid,
                                                 std::span<const ConvexPiece> pieces,
                                                 const HausdorffOptions& options = {});

}  // namespace inertigrasp::simulation
