// Combined scores: normalisation, weighted sums, lexicographic order with
// ties, undecided terms, and input validation.
#include "quality_test_objects.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/quality/combined_score.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace inertigrasp::quality {
namespace {

TEST(CombinedScore, WeightedSumOfNormalisedTerms) {
  CombinedScore score;
  score.terms = {{"gm-isotropy", 2.0, 0.5}, {"cm-distance", 1.0, 4.0}};
  QualityOptions options;
  options.conventions.reference_point = {1.0, 0.0, 0.0};  // centroid at 0: cm-distance 1
  const CombinedEvaluation e = evaluate_combined(score, test::equator_grasp(), options);
  ASSERT_TRUE(e.decided()) << e.reason;
  const double isotropy = e.results[0].value;
  EXPECT_NEAR(e.normalised[0], isotropy / 0.5, 1e-15);
  EXPECT_NEAR(e.normalised[1], 1.0 - 1.0 / 4.0, 1e-15);  // lower is better: 1 - v / s
  EXPECT_NEAR(e.score, 2.0 * isotropy / 0.5 + 0.75, 1e-14);
}

TEST(CombinedScore, UndecidedTermMakesTheScoreNaNAndRanksLast) {
  CombinedScore score;
  score.terms = {{"gm-isotropy", 1.0, 1.0}, {"grasp-polygon-area", 1.0, 1.0}};
  const CombinedEvaluation two = evaluate_combined(score, test::antipodal_pair(), {});
  EXPECT_FALSE(two.decided());
  EXPECT_TRUE(std::isnan(two.score));
  EXPECT_NE(two.reason.find("gm-isotropy"), std::string::npos) << two.reason;
  const CombinedEvaluation three = evaluate_combined(score, test::equator_grasp(), {});
  ASSERT_TRUE(three.decided());
  EXPECT_TRUE(better(three, two, score));
  EXPECT_FALSE(better(two, three, score));
  const std::vector<CombinedEvaluation> all{two, three};
  EXPECT_EQ(rank_by_combined(all, score), (std::vector<std::size_t>{1, 0}));
}

CombinedEvaluation fake(std::vector<double> normalised) {
  CombinedEvaluation e;
  e.status = QualityStatus::Decided;
  e.normalised = std::move(normalised);
  for (double v : e.normalised) e.score += v;
  return e;
}

TEST(CombinedScore, LexicographicOrderBreaksTiesWithTheNextTerm) {
  CombinedScore lex;
  lex.terms = {{"gm-isotropy", 1, 1}, {"cm-distance", 1, 1}};
  lex.lexicographic = true;
  lex.tie_tolerance = 1e-3;
  const std::vector<CombinedEvaluation> grasps{fake({0.5, 0.9}), fake({0.7, 0.0}), fake({0.5004, 0.95}),
                                               fake({0.2, 5.0})};
  // First term: 0.7 wins; 0.5 and 0.5004 tie, the second term prefers 0.95.
  EXPECT_EQ(rank_by_combined(grasps, lex), (std::vector<std::size_t>{1, 2, 0, 3}));
  CombinedScore sum = lex;
  sum.lexicographic = false;  // sums: 1.4, 0.7, 1.4504, 5.2
  EXPECT_EQ(rank_by_combined(grasps, sum), (std::vector<std::size_t>{3, 2, 0, 1}));
}

TEST(CombinedScore, ValidatesItsInput) {
  CombinedScore score;
  EXPECT_THROW(validate(score), InputError);
  score.terms = {{"no-such-metric", 1, 1}};
  EXPECT_THROW(validate(score), InputError);
  score.terms = {{"gm-isotropy", 1, 0}};
  EXPECT_THROW(validate(score), InputError);
  score.terms = {{"gm-isotropy", -1, 1}};
  EXPECT_THROW(validate(score), InputError);
  score.terms = {{"gm-isotropy", std::nan(""), 1}};
  EXPECT_THROW(validate(score), InputError);
  score.terms = {{"epsilon-l1", 1, 0.3}};  // alias accepted
  EXPECT_NO_THROW(validate(score));
}

}  // namespace
}  // namespace inertigrasp::quality
