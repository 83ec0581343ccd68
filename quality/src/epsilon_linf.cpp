// Q_inf by support points over qhull hulls, and by full enumeration; see
// epsilon_linf.hpp. Also the 'epsilon-linf' metric.
#include "metric_support.hpp"

#include <inertigrasp/quality/epsilon.hpp>
#include <inertigrasp/quality/epsilon_linf.hpp>
#include <inertigrasp/wrench/wrench_hull.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <vector>

namespace inertigrasp::quality {

const char* to_string(LinfMethod method) {
  switch (method) {
    case LinfMethod::Auto: return "auto";
    case LinfMethod::EnumerateFast: return "enumerate-fast";
    case LinfMethod::SupportPoints: return "support-points";
    case LinfMethod::EnumerateQhull: return "enumerate-qhull";
  }
  return "unknown";
}

const char* to_string(LinfStatus status) {
  switch (status) {
    case LinfStatus::Ok: return "ok";
    case LinfStatus::RankDeficient: return "rank-deficient";
    case LinfStatus::TooLarge: return "too-large";
    case LinfStatus::Failed: return "failed";
  }
  return "unknown";
}

namespace {

using wrench::Wrench;
constexpr std::size_t kFastPointLimit = 65535;  // epsilon_l1_fast handles K < 65536
using Choice = std::vector<int>;  // per contact: a column of the wrench matrix, or -1 for the zero term

/// The Minkowski summands: the wrench-matrix columns of each contact.
struct Summands {
  const wrench::WrenchMatrix* w = nullptr;
  std::vector<std::vector<int>> columns;

  [[nodiscard]] Wrench point(const Choice& choice) const {
    Wrench sum = Wrench::Zero();
    for (int c : choice)
      if (c >= 0) sum += w->col(c);
    return sum;
  }
  /// Support function H(u) and a maximiser (ties: the first column; 0 wins
  /// ties with the zero term, which keeps the sum points few).
  double support(const Wrench& u, Choice& choice) const {
    choice.assign(columns.size(), -1);
    double h = 0.0;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      double best = 0.0;
      for (int c : columns[i]) {
        const double value = w->col(c).dot(u);
        if (value > best) {
          best = value;
          choice[i] = c;
        }
      }
      h += best;
    }
    return h;
  }
};

Summands summands_of(const wrench::WrenchSet& set) {
  Summands s;
  s.w = &set.wrenches;
  int contacts = 0;
  for (int i : set.contact_index) contacts = std::max(contacts, i + 1);
  s.columns.resize(static_cast<std::size_t>(contacts));
  for (std::size_t k = 0; k < set.contact_index.size(); ++k)
    s.columns[static_cast<std::size_t>(set.contact_index[k])].push_back(static_cast<int>(k));
  return s;
}

wrench::WrenchMatrix matrix_of(const Summands& s, const std::set<Choice>& choices) {
  wrench::WrenchMatrix points(6, static_cast<Eigen::Index>(choices.size()));
  Eigen::Index k = 0;
  for (const Choice& choice : choices) points.col(k++) = s.point(choice);
  return points;
}

/// Copies a hull failure into the result; true when the hull is usable.
bool hull_usable(const wrench::WrenchHull& hull, EpsilonLinfResult& result) {
  if (hull.status == wrench::HullStatus::Ok) return true;
  result.status = hull.status == wrench::HullStatus::RankDeficient ? LinfStatus::RankDeficient : LinfStatus::Failed;
  result.reason = hull.reason;
  result.value = 0.0;
  return false;
}

void take_min_facet(const wrench::WrenchHull& hull, EpsilonLinfResult& result) {
  const auto nearest = std::min_element(hull.facets.begin(), hull.facets.end(),
                                        [](const auto& a, const auto& b) { return a.offset < b.offset; });
  result.value = nearest->offset;
  result.direction = nearest->normal;
}

double sum_point_count(const Summands& s) {
  double count = 1.0;
  for (const auto& c : s.columns) count *= static_cast<double>(c.size() + 1);
  return count;
}

/// Every sum point, or nothing with TooLarge set.
std::optional<wrench::WrenchMatrix> sum_points(const wrench::WrenchSet& set, const Summands& s, std::size_t limit,
                                               EpsilonLinfResult& result) {
  const double count = sum_point_count(s);
  if (count > static_cast<double>(limit)) {
    result.status = LinfStatus::TooLarge;
    result.reason = "the Minkowski sum has " + std::to_string(static_cast<long long>(count)) +
                    " points (allowed: " + std::to_string(limit) + ")";
    return std::nullopt;
  }
  const auto n = static_cast<Eigen::Index>(count);
  wrench::WrenchMatrix points = wrench::WrenchMatrix::Zero(6, n);
  Eigen::Index stride = 1;
  for (const auto& cols : s.columns) {  // mixed-radix digits: digit 0 = the zero term
    const auto radix = static_cast<Eigen::Index>(cols.size() + 1);
    for (Eigen::Index k = 0; k < n; ++k) {
      const Eigen::Index digit = (k / stride) % radix;
      if (digit > 0) points.col(k) += set.wrenches.col(cols[static_cast<std::size_t>(digit - 1)]);
    }
    stride *= radix;
  }
  result.points = static_cast<std::size_t>(n);
  return points;
}

EpsilonLinfResult enumerate_qhull(const wrench::WrenchSet& set, const Summands& s, const LinfOptions& options) {
  EpsilonLinfResult result;
  const auto points = sum_points(set, s, options.max_enumerated_points, result);
  if (!points) return result;
  const wrench::WrenchHull hull = wrench::wrench_hull_qhull(*points);
  result.iterations = 1;
  if (!hull_usable(hull, result)) return result;
  result.status = LinfStatus::Ok;
  result.origin_interior = hull.origin_strictly_inside;
  if (!result.origin_interior) return result;
  take_min_facet(hull, result);
  result.upper_bound = result.value;
  return result;
}

EpsilonLinfResult enumerate_fast(const wrench::WrenchSet& set, const Summands& s) {
  EpsilonLinfResult result;
  const auto points = sum_points(set, s, kFastPointLimit, result);
  if (!points) return result;
  const EpsilonResult q = epsilon_l1_fast(*points);
  result.iterations = q.iterations;
  switch (q.status) {
    case EpsilonStatus::Ok: result.status = LinfStatus::Ok; break;
    case EpsilonStatus::RankDeficient: result.status = LinfStatus::RankDeficient; break;
    case EpsilonStatus::Failed: result.status = LinfStatus::Failed; break;
  }
  result.reason = q.reason;
  result.origin_interior = q.origin_interior;
  result.value = q.value;
  result.upper_bound = q.value;
  result.direction = q.direction;
  return result;
}

EpsilonLinfResult support_points(const wrench::WrenchSet& set, const Summands& s, const LinfOptions& options) {
  EpsilonLinfResult result;
  std::set<Choice> chosen;
  Choice choice(s.columns.size(), -1);
  for (std::size_t i = 0; i < s.columns.size(); ++i)
    for (int c : s.columns[i]) {
      choice[i] = c;
      chosen.insert(choice);
      choice[i] = -1;
    }
  for (int axis = 0; axis < 6; ++axis)
    for (double sign : {1.0, -1.0}) {
      s.support(sign * Wrench::Unit(axis), choice);
      chosen.insert(choice);
    }

  double scale = set.wrenches.colwise().norm().maxCoeff() * static_cast<double>(s.columns.size());
  const double tolerance = 1e-12 * std::max(scale, std::numeric_limits<double>::min());
  while (true) {
    const wrench::WrenchHull hull = wrench::wrench_hull_qhull(matrix_of(s, chosen));
    ++result.iterations;
    result.points = chosen.size();
    if (!hull_usable(hull, result)) return result;
    if (!hull.origin_strictly_inside) {  // conv(V) contains W1, so the grasp is not force closure
      result.status = LinfStatus::Ok;
      result.value = 0.0;
      return result;
    }
    result.origin_interior = true;
    take_min_facet(hull, result);
    std::vector<double> h(hull.facets.size());
    std::vector<Choice> supports(hull.facets.size());
    double upper = std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < hull.facets.size(); ++f) {
      h[f] = s.support(hull.facets[f].normal, supports[f]);
      upper = std::min(upper, h[f]);
    }
    result.upper_bound = upper;
    if (upper - result.value <= tolerance) {
      result.status = LinfStatus::Ok;
      return result;
    }
    if (result.iterations >= options.max_iterations) {
      result.status = LinfStatus::TooLarge;
      result.reason = "no convergence in " + std::to_string(options.max_iterations) + " hulls (bounds " +
                      std::to_string(result.value) + " .. " + std::to_string(upper) + ")";
      return result;
    }
    // Refine only near the minimum: the support points beyond the few
    // nearest facets (facets at least as far as U cannot hold the minimum).
    // Adding every violated facet's point grows the hull, and qhull's cost
    // with it, far faster than it moves the bound.
    std::vector<std::size_t> by_offset(hull.facets.size());
    for (std::size_t f = 0; f < by_offset.size(); ++f) by_offset[f] = f;
    std::sort(by_offset.begin(), by_offset.end(),
              [&](std::size_t a, std::size_t b) { return hull.facets[a].offset < hull.facets[b].offset; });
    std::size_t added = 0;
    for (std::size_t f : by_offset) {
      if (added >= options.refine_per_iteration || hull.facets[f].offset >= upper) break;
      if (h[f] - hull.facets[f].offset > tolerance) added += chosen.insert(supports[f]).second ? 1 : 0;
    }
    if (added == 0) {  // round-off: the support points are all in V already
      result.status = LinfStatus::Ok;
      return result;
    }
  }
}

}  // namespace

EpsilonLinfResult epsilon_linf(const wrench::WrenchSet& set, const LinfOptions& options) {
  EpsilonLinfResult result;
  if (set.wrenches.cols() == 0 || set.contact_index.size() != static_cast<std::size_t>(set.wrenches.cols())) {
    result.reason = "empty wrench set, or contact_index does not match the columns";
    return result;
  }
  if (!set.wrenches.allFinite()) {
    result.reason = "a wrench is not finite";
    return result;
  }
  const Summands s = summands_of(set);
  LinfMethod method = options.method;
  if (method == LinfMethod::Auto)
    method = sum_point_count(s) <= static_cast<double>(kFastPointLimit) ? LinfMethod::EnumerateFast
                                                                        : LinfMethod::SupportPoints;
  switch (method) {
    case LinfMethod::EnumerateFast: result = enumerate_fast(set, s); break;
    case LinfMethod::EnumerateQhull: result = enumerate_qhull(set, s, options); break;
    default: result = support_points(set, s, options); break;
  }
  result.method = method;
  return result;
}

namespace detail {
namespace {

void compute_linf(std::span<const wrench::Contact> contacts, const QualityOptions& options, QualityResult& result) {
  const auto set = wrenches_or_status(contacts, options, result);
  if (!set) return;
  const EpsilonLinfResult linf = epsilon_linf(*set);
  switch (linf.status) {
    case LinfStatus::Ok:
      result.value = linf.value;
      snap_to_boundary(result, "Q_inf");
      break;
    case LinfStatus::RankDeficient:
      set_status(result, QualityStatus::DegenerateInput, "wrench set is rank deficient: " + linf.reason);
      break;
    case LinfStatus::TooLarge:
    case LinfStatus::Failed: set_status(result, QualityStatus::Failed, linf.reason); break;
  }
}

QualityCapabilities capabilities() {
  QualityCapabilities caps;
  caps.min_contacts = 1;  // fewer than 2 hard contacts: rank < 6, reported as a status
  caps.summary = "Ferrari-Canny Q_inf: distance from 0 to the boundary of the L_inf grasp wrench space";
  return caps;
}

}  // namespace

const QualityMetric& epsilon_linf_metric() {
  static const BasicMetric metric("epsilon-linf", kWrenchUnits, Direction::HigherIsBetter, capabilities(),
                                  compute_linf);
  return metric;
}

}  // namespace detail
}  // namespace inertigrasp::quality
