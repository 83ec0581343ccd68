// Combining metrics (Roa & Suarez 2015, docs/algorithms.md section 7: "normalise
// first, the units differ"): a weighted sum of normalised metric values, or a
// lexicographic order in which the first metric decides and the next one
// only breaks ties.
//
// Normalisation of a term with value v and scale s > 0 (s in the metric's
// units):
//   higher-is-better metric:  v / s        (s = a typical good value)
//   lower-is-better metric:   1 - v / s    (s = the worst tolerable value)
// so every normalised term grows with quality and is about 1 for a grasp at
// the reference value and 0 for a poor one; score = sum_k weight_k x term_k.
// Lexicographic mode compares the normalised terms in order; two terms
// within tie_tolerance of each other are a tie and the next term decides.
#pragma once

#include <inertigrasp/quality/quality_metric.hpp>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace inertigrasp::quality {

struct CombinedTerm {
  std::string metric;   ///< a registered metric id (or alias)
  double weight = 1.0;  ///< finite, >= 0 (ignored in lexicographic mode)
  double scale = 1.0;   ///< finite, > 0, in the metric's units
};

struct CombinedScore {
  std::vector<CombinedTerm> terms;
  bool lexicographic = false;
  double tie_tolerance = 1e-9;  ///< on the normalised scale, >= 0
};

struct CombinedEvaluation {
  std::vector<QualityResult> results;  ///< one per term, in order
  std::vector<double> normalised;      ///< one per term; NaN where a result is not Decided
  double score = 0.0;                  ///< weighted sum; NaN unless every term is Decided
  QualityStatus status = QualityStatus::Failed;  ///< Decided, or the first undecided term's status
  std::string reason;                  ///< "<metric>: <reason>" of the first undecided term

  [[nodiscard]] bool decided() const { return status == QualityStatus::Decided; }
};

/// Throws InputError: no terms, an unknown metric, a scale <= 0 or a weight
/// < 0 or non-finite, a negative tie tolerance.
void validate(const CombinedScore& score);

/// Evaluates every term (validate() first; options errors throw as evaluate()).
[[nodiscard]] CombinedEvaluation evaluate_combined(const CombinedScore& score,
                                                   std::span<const wrench::Contact> contacts,
                                                   const QualityOptions& options);

/// Normalised value of one result (formula above); NaN unless Decided.
[[nodiscard]] double normalise(const QualityResult& result, double scale);

/// Strictly better under the score's rule. An undecided evaluation is never
/// better than anything; a decided one beats an undecided one.
[[nodiscard]] bool better(const CombinedEvaluation& a, const CombinedEvaluation& b, const CombinedScore& score);

/// Indices of the evaluations, best first (stable for equal ones).
[[nodiscard]] std::vector<std::size_t> rank_by_combined(std::span<const CombinedEvaluation> evaluations,
                                                        const CombinedScore& score);

}  // namespace inertigrasp::quality
