#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/quality/combined_score.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace inertigrasp::quality {

void validate(const CombinedScore& score) {
  if (score.terms.empty()) throw InputError("combined score: no terms (accepted: one or more metric ids)");
  for (const CombinedTerm& term : score.terms) {
    if (find_quality_metric(term.metric) == nullptr)
      throw InputError("combined score: unknown metric '" + term.metric + "'");
    if (!std::isfinite(term.scale) || term.scale <= 0.0) {
      std::ostringstream out;
      out << "combined score: scale " << term.scale << " for '" << term.metric << "' (accepted: finite, > 0)";
      throw InputError(out.str());
    }
    if (!std::isfinite(term.weight) || term.weight < 0.0) {
      std::ostringstream out;
      out << "combined score: weight " << term.weight << " for '" << term.metric << "' (accepted: finite, >= 0)";
      throw InputError(out.str());
    }
  }
  if (!(score.tie_tolerance >= 0.0)) throw InputError("combined score: tie tolerance must be >= 0");
}

double normalise(const QualityResult& result, double scale) {
  if (!result.decided()) return std::nan("");
  return result.direction == Direction::HigherIsBetter ? result.value / scale : 1.0 - result.value / scale;
}

CombinedEvaluation evaluate_combined(const CombinedScore& score, std::span<const wrench::Contact> contacts,
                                     const QualityOptions& options) {
  validate(score);
  CombinedEvaluation evaluation;
  evaluation.status = QualityStatus::Decided;
  for (const CombinedTerm& term : score.terms) {
    QualityResult result = find_quality_metric(term.metric)->evaluate(contacts, options);
    evaluation.normalised.push_back(normalise(result, term.scale));
    evaluation.score += term.weight * evaluation.normalised.back();
    if (!result.decided() && evaluation.decided()) {
      evaluation.status = result.status;
      evaluation.reason = term.metric + ": " + result.reason;
    }
    evaluation.results.push_back(std::move(result));
  }
  if (!evaluation.decided()) evaluation.score = std::nan("");
  return evaluation;
}

bool better(const CombinedEvaluation& a, const CombinedEvaluation& b, const CombinedScore& score) {
  if (!a.decided()) return false;
  if (!b.decided()) return true;
  if (!score.lexicographic) return a.score > b.score;
  const std::size_t n = std::min(a.normalised.size(), b.normalised.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (a.normalised[k] > b.normalised[k] + score.tie_tolerance) return true;
    if (b.normalised[k] > a.normalised[k] + score.tie_tolerance) return false;
  }
  return false;
}

std::vector<std::size_t> rank_by_combined(std::span<const CombinedEvaluation> evaluations,
                                          const CombinedScore& score) {
  std::vector<std::size_t> order(evaluations.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto is_better = [&](std::size_t i, std::size_t j) { return better(evaluations[i], evaluations[j], score); };
  if (!score.lexicographic) {
    // Weighted sums (undecided last) are a strict weak order: sort.
    std::stable_sort(order.begin(), order.end(), is_better);
    return order;
  }
  // The tie tolerance makes the lexicographic "better" non-transitive in
  // corner cases, which std::sort must not be given: a stable insertion sort
  // gives one consistent order (ties kept in input order) in O(n^2).
  for (std::size_t k = 1; k < order.size(); ++k)
    for (std::size_t j = k; j > 0 && is_better(order[j], order[j - 1]); --j) std::swap(order[j], order[j - 1]);
  return order;
}

}  // namespace inertigrasp::quality
