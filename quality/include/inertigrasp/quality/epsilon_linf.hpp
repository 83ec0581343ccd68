// Q_inf, the Ferrari-Canny quality of the L_inf grasp wrench space (ICRA 1992;
// ALGORITHMS.md section 4): every contact may push with up to unit normal
// force at once, so the wrench space is the Minkowski sum over contacts of
// P_i = conv({0} u {w_ij}_j), and Q_inf = min_{|u|=1} sum_i max(0, max_j w_ij . u)
// is the distance from the origin to its boundary (0 when the origin is not
// interior, i.e. not force closure: P contains W1 and lies in n W1 u {0}'s hull).
//
// The sum has up to prod_i (m_i + 1) points ((m+1)^n: 729 for 3 x 8, 4.3e7
// for 6 x 16) and a 6-D hull of all of them is slow or fails. Two methods:
//  - SupportPoints (default, in the spirit of Zheng 2013, section 5): start
//    from the points w_ij (so conv(V) contains W1) and the support points of
//    the 12 axis directions; repeatedly hull V with qhull
//    (wrench/wrench_hull.hpp), evaluate the support function H(n_f) of the
//    Minkowski sum on every facet normal, stop when the smallest facet offset
//    d_min and U = min_f H(n_f) agree (U - d_min <= 1e-12 x the point scale:
//    d_min <= Q_inf <= U always), else add the support points s(n_f) of every
//    facet with d_f < U that they lie beyond, and repeat. Only vertices near
//    the minimum are ever built; the support map costs O(sum m_i) per
//    direction. Exact to round-off: it terminates because each added point
//    is a new sum point (finitely many).
//  - Enumerate: the hull of all sum points; refused (TooLarge) above
//    max_enumerated_points (default 2e5). The independent check in tests.
#pragma once

#include <inertigrasp/wrench/primitive_wrenches.hpp>

#include <cstddef>
#include <string>

namespace inertigrasp::quality {

enum class LinfMethod { SupportPoints, Enumerate };

enum class LinfStatus {
  Ok,             ///< value is Q_inf (0 when the origin is not interior)
  RankDeficient,  ///< the wrenches do not span R^6: value 0
  TooLarge,       ///< Enumerate: more sum points than allowed; SupportPoints: iteration cap
  Failed,         ///< non-finite input or a qhull failure (reason)
};

[[nodiscard]] const char* to_string(LinfStatus status);

struct LinfOptions {
  LinfMethod method = LinfMethod::SupportPoints;
  std::size_t max_enumerated_points = 200000;
  int max_iterations = 200;
};

struct EpsilonLinfResult {
  double value = 0.0;
  LinfStatus status = LinfStatus::Failed;
  std::string reason;
  bool origin_interior = false;
  int iterations = 0;          ///< qhull calls
  std::size_t points = 0;      ///< points in the last hull
  double upper_bound = 0.0;    ///< U = min_f H(n_f) at the end (SupportPoints); value for Enumerate
  wrench::Wrench direction = wrench::Wrench::Zero();  ///< unit normal of the minimising facet
};

/// Q_inf of a wrench set; the columns of each contact (set.contact_index)
/// form one Minkowski summand. Never throws; never prints.
[[nodiscard]] EpsilonLinfResult epsilon_linf(const wrench::WrenchSet& set, const LinfOptions& options = {});

}  // namespace inertigrasp::quality
