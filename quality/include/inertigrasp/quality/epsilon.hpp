// The Ferrari-Canny epsilon Q1 of the L1 grasp wrench space (Ferrari & Canny,
// ICRA 1992; docs/algorithms.md sections 4 and 5): the radius of the largest ball
// about the origin inside W1 = conv{w_k},
//   Q1 = min over unit u of h(u),  h(u) = max_k w_k . u   (origin interior),
// and 0 when the origin is not strictly inside W1 (no force closure).
// Q1 has the units of the wrenches (force, with torques divided by rho); the
// wrench conventions (cone, m, rho) are those of the WrenchSet the matrix came
// from (wrench/primitive_wrenches.hpp).
//
// Three implementations that agree (tests/quality/epsilon_test.cpp,
// bench/epsilon_agreement.cpp):
//  - epsilon_l1_qhull: smallest facet offset of qhull's full hull;
//  - epsilon_l1_exact: the same from CGAL's exact Epeck_d hull, the referee
//    (far slower: for tests and agreement experiments);
//  - epsilon_l1_fast: the incremental support-point algorithm in the spirit
//    of Zheng (IEEE T-RO 29(2), 2013; docs/algorithms.md section 5) that
//    builds only the part of the hull it needs, exact to round-off, and is
//    the planner's default; its slow case is a symmetric grasp, whose
//    certificate is the full hull (bench/epsilon_bench.cpp; the figures are
//    in docs/performance.md).
//
// Input: a 6 x K matrix of wrenches, one per column. None of them throws or
// prints; undecidable input is a status with a one-line reason.
#pragma once

#include <inertigrasp/wrench/primitive_wrenches.hpp>
#include <inertigrasp/wrench/wrench_hull.hpp>

#include <string>

namespace inertigrasp::quality {

enum class EpsilonStatus {
  Ok,             ///< decided: value and origin_interior are valid
  RankDeficient,  ///< the wrenches do not span a 6-D hull: value 0, not interior (a decided "no")
  Failed,         ///< non-finite input or an internal failure: value 0, see reason
};

[[nodiscard]] const char* to_string(EpsilonStatus status);

struct EpsilonResult {
  double value = 0.0;            ///< Q1 >= 0 (0 unless origin_interior)
  bool origin_interior = false;  ///< origin strictly inside W1 (force closure)
  EpsilonStatus status = EpsilonStatus::Failed;
  std::string reason;  ///< why not decided (empty when Ok), or a note (fast: fell back to qhull)
  /// fast: support-point queries made; qhull / exact: 0.
  int iterations = 0;
  /// fast: facets built in total; qhull / exact: facets of the hull.
  int facets = 0;
  /// Unit u attaining the minimum of h (the outward normal of the nearest
  /// facet); zero when not interior.
  wrench::Wrench direction = wrench::Wrench::Zero();
  /// fast only: true when its incremental hull hit a numerical inconsistency
  /// and the answer was computed by epsilon_l1_qhull instead.
  bool fell_back = false;
};

/// Q1 from an already built hull (qhull's or the exact one).
[[nodiscard]] EpsilonResult epsilon_from_hull(const wrench::WrenchHull& hull);

/// Q1 as the smallest facet offset of wrench_hull_qhull(w).
[[nodiscard]] EpsilonResult epsilon_l1_qhull(const wrench::WrenchMatrix& w);

/// Q1 from wrench_hull_exact(w); origin_interior is decided exactly.
[[nodiscard]] EpsilonResult epsilon_l1_exact(const wrench::WrenchMatrix& w);

struct FastEpsilonOptions {
  /// Stop when h(n) - d <= relative_tolerance * max_k |w_k| for the nearest
  /// facet (n, d); the answer d then lies within that much below Q1.
  double relative_tolerance = 1e-12;
  /// On a numerical inconsistency of the incremental hull, answer with
  /// epsilon_l1_qhull (fell_back = true) instead of status Failed.
  bool fall_back_to_qhull = true;
};

/// Q1 by the incremental support-point algorithm: a full-dimensional initial
/// simplex of input points, then repeatedly the facet of conv(V) nearest the
/// origin (n, d), the support point s(n) = argmax_k w_k . n added by
/// beneath-beyond (visible facets removed, horizon ridges coned to the new
/// point) until h(n) - d <= tolerance. The origin is decided interior once
/// every facet of conv(V) has d > 0, and not interior once some h(n) <= 0
/// (or d <= 0 < h within round-off: the origin on the boundary).
/// Thread-safe: the workspace is per thread and keeps the largest facet
/// store it needed (about 120 bytes a facet). K must be below 65536.
[[nodiscard]] EpsilonResult epsilon_l1_fast(const wrench::WrenchMatrix& w, const FastEpsilonOptions& options = {});

}  // namespace inertigrasp::quality
