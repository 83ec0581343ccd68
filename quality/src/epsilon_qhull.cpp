// Q1 as the smallest facet offset of qhull's wrench hull (docs/algorithms.md
// section 4), and the hull-to-Q1 mapping shared with the exact referee.
#include <inertigrasp/quality/epsilon.hpp>

#include <cstddef>

namespace inertigrasp::quality {

const char* to_string(EpsilonStatus status) {
  switch (status) {
    case EpsilonStatus::Ok: return "ok";
    case EpsilonStatus::RankDeficient: return "rank-deficient";
    case EpsilonStatus::Failed: return "failed";
  }
  return "unknown";
}

EpsilonResult epsilon_from_hull(const wrench::WrenchHull& hull) {
  EpsilonResult result;
  result.facets = static_cast<int>(hull.facets.size());
  switch (hull.status) {
    case wrench::HullStatus::RankDeficient:
      result.status = EpsilonStatus::RankDeficient;
      result.reason = hull.reason;
      return result;
    case wrench::HullStatus::Failed:
      result.status = EpsilonStatus::Failed;
      result.reason = hull.reason;
      return result;
    case wrench::HullStatus::Ok: break;
  }
  result.status = EpsilonStatus::Ok;
  result.origin_interior = hull.origin_strictly_inside;
  if (!result.origin_interior) return result;  // Q1 = 0 by definition
  std::size_t nearest = 0;
  for (std::size_t i = 1; i < hull.facets.size(); ++i)
    if (hull.facets[i].offset < hull.facets[nearest].offset) nearest = i;
  result.value = hull.facets[nearest].offset;
  result.direction = hull.facets[nearest].normal;
  return result;
}

EpsilonResult epsilon_l1_qhull(const wrench::WrenchMatrix& w) { return epsilon_from_hull(wrench::wrench_hull_qhull(w)); }

}  // namespace inertigrasp::quality
