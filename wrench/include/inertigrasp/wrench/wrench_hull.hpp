// The convex hull of a grasp's primitive wrenches in R^6, the L1 grasp wrench
// space W1 = conv{w_k} of Ferrari & Canny (ICRA 1992; docs/algorithms.md sections
// 3 and 4). Force closure holds iff the origin is strictly inside W1, and the
// smallest facet offset is the Ferrari-Canny Q1 (quality/epsilon.hpp).
//
// Two implementations with one result type:
//  - wrench_hull_qhull: qhull's reentrant C API (libqhull_r), options
//    "Qt" (triangulated output), no joggle; milliseconds for 24 points.
//  - wrench_hull_exact: a CGAL dD triangulation on the exact kernel Epeck_d
//    (the referee, about a hundred times slower). Topology and the origin-inside
//    decision are exact; offsets and normals are converted to double.
//
// Input: a 6 x K matrix, one wrench (f, tau / rho) per column (any units; the
// hull is of the points as given). Both functions never throw and never print:
// rank-deficient input (linear rank < 6, or all points in a 5-D affine
// hyperplane) gives RankDeficient, non-finite input or a library failure gives
// Failed, each with a one-line reason. Thread-safe (no shared state).
#pragma once

#include <inertigrasp/wrench/primitive_wrenches.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace inertigrasp::wrench {

/// The margin at or below which the floating-point tests and metrics call a
/// grasp not force closure, so that they agree on the boundary: hull-qhull
/// and the other float closure tests need a margin above it
/// (ClosureOptions::tolerance), and the float epsilon metrics report a value
/// at or below it as 0. Wrenches have unit normal force components, so the
/// margin is relative to the contact forces.
inline constexpr double kForceClosureMargin = 1e-9;

enum class HullStatus {
  Ok,             ///< a full-dimensional hull was built; facets, volume and the origin test are valid
  RankDeficient,  ///< the points do not span a 6-D polytope: the origin cannot be interior
  Failed,         ///< non-finite input or a library error; see reason
};

[[nodiscard]] const char* to_string(HullStatus status);

/// One (simplicial) facet of the hull: the plane {x : normal . x = offset}
/// with the hull on the side normal . x <= offset. `normal` is unit and points
/// out of the hull; `offset` is the signed distance from the origin to the
/// plane, positive when the origin is on the inner side.
struct HullFacet {
  Eigen::Matrix<double, 6, 1> normal;
  double offset = 0.0;
};

struct WrenchHull {
  HullStatus status = HullStatus::Failed;
  std::string reason;  ///< empty when Ok
  int rank = 0;        ///< linear rank of the input columns (wrench_rank, 1e-9 relative)
  std::vector<HullFacet> facets;
  /// True iff every facet has the origin strictly on its inner side (force
  /// closure). The exact implementation decides this with exact predicates;
  /// qhull by min_offset > 0 in double.
  bool origin_strictly_inside = false;
  /// Smallest facet offset (Q1 when the origin is inside; <= 0 otherwise;
  /// 0 unless status is Ok).
  double min_offset = 0.0;
  double volume = 0.0;  ///< 6-D volume of the hull (0 unless Ok)
};

/// Hull by qhull (libqhull_r, "qhull Qt"). Error text qhull would print is
/// captured into `reason` instead.
[[nodiscard]] WrenchHull wrench_hull_qhull(const WrenchMatrix& w);

/// Hull by a CGAL triangulation on Epeck_d<6>: hull facets are the full cells
/// incident to the infinite vertex. Each facet's exact hyperplane a . x = b is
/// oriented with the input centroid inside; the normal is a / |a| rounded to
/// double and the offset is sign(b) sqrt(b^2 / |a|^2), the exact square
/// rounded once to double. Slow: the referee, for tests and experiments.
[[nodiscard]] WrenchHull wrench_hull_exact(const WrenchMatrix& w);

/// Why a wrench matrix cannot have a full-dimensional hull, or an empty string:
/// shared by the implementations so that they agree on what is degenerate.
/// Sets `status` to Failed (non-finite entries, no columns) or RankDeficient
/// (linear rank < 6, or affine dimension < 6) and fills `rank`.
/// Returns true when the hull can be built.
[[nodiscard]] bool wrench_hull_precheck(const WrenchMatrix& w, WrenchHull& result);

}  // namespace inertigrasp::wrench
