// Q_inf, the Ferrari-Canny quality of the L_inf grasp wrench space (ICRA 1992;
// docs/algorithms.md section 4): every contact may push with up to unit normal
// force at once, so the wrench space is the Minkowski sum over contacts of
// P_i = conv({0} u {w_ij}_j), and Q_inf = min_{|u|=1} sum_i max(0, max_j w_ij . u)
// is the distance from the origin to its boundary (0 when the origin is not
// interior, i.e. not force closure: P contains W1 and lies in n W1 u {0}'s hull).
//
// The sum has up to prod_i (m_i + 1) points ((m+1)^n: 729 for 3 x 8, 4.3e7
// for 6 x 16), and a 6-D hull of all of them is slow or fails. Methods:
//  - EnumerateFast: list the sum points and give them to epsilon_l1_fast
//    (quality/epsilon.hpp, Zheng-style support points): it never builds the
//    full hull, only facets near the minimum, and costs O(#points) per
//    support query. Limited to 65535 points (epsilon_l1_fast's bound).
//  - SupportPoints (for larger sums), in the spirit of Zheng 2013 with an
//    implicit support map: start from the points w_ij (so conv(V) contains
//    W1) and the support points of the 12 axis directions; repeatedly hull V
//    with qhull (wrench/wrench_hull.hpp), evaluate the support function
//    H(u) = sum_i max(0, max_j w_ij . u) on the facet normals, stop when the
//    smallest offset d_min and U = min_f H(n_f) agree (U - d_min <= 1e-12 x
//    the point scale; d_min <= Q_inf <= U always), else add the support
//    points of the few nearest facets they lie beyond, and repeat. The
//    support map costs O(sum m_i); qhull dominates (tens of ms per hull).
//    Terminates: each added point is a new sum point.
//  - EnumerateQhull: the hull of all sum points by qhull; refused above
//    max_enumerated_points (default 2e5). The independent check in tests.
//  - Auto (default): EnumerateFast up to 65535 points, else SupportPoints.
#pragma once

#include <inertigrasp/wrench/primitive_wrenches.hpp>

#include <cstddef>
#include <string>

namespace inertigrasp::quality {

enum class LinfMethod { Auto, EnumerateFast, SupportPoints, EnumerateQhull };

enum class LinfStatus {
  Ok,             ///< value is Q_inf (0 when the origin is not interior)
  RankDeficient,  ///< the wrenches do not span R^6: value 0
  TooLarge,       ///< Enumerate*: more sum points than allowed; SupportPoints: iteration cap
  Failed,         ///< non-finite input or a qhull failure (reason)
};

[[nodiscard]] const char* to_string(LinfMethod method);
[[nodiscard]] const char* to_string(LinfStatus status);

struct LinfOptions {
  LinfMethod method = LinfMethod::Auto;  ///< the method used is reported in EpsilonLinfResult::method
  std::size_t max_enumerated_points = 200000;
  int max_iterations = 200;
  /// SupportPoints: new points per hull, taken from the nearest facets.
  std::size_t refine_per_iteration = 8;
};

struct EpsilonLinfResult {
  double value = 0.0;
  LinfMethod method = LinfMethod::Auto;  ///< the method that produced the value
  LinfStatus status = LinfStatus::Failed;
  std::string reason;
  bool origin_interior = false;
  int iterations = 0;          ///< qhull calls (SupportPoints, EnumerateQhull) or support queries (EnumerateFast)
  std::size_t points = 0;      ///< points handed to the last hull / to epsilon_l1_fast
  double upper_bound = 0.0;    ///< U = min_f H(n_f) at the end (SupportPoints); value otherwise
  wrench::Wrench direction = wrench::Wrench::Zero();  ///< unit normal of the minimising facet
};

/// Q_inf of a wrench set; the columns of each contact (set.contact_index)
/// form one Minkowski summand. Never throws; never prints.
[[nodiscard]] EpsilonLinfResult epsilon_linf(const wrench::WrenchSet& set, const LinfOptions& options = {});

}  // namespace inertigrasp::quality
