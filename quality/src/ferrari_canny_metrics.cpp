// Metrics 'epsilon-l1/qhull', 'epsilon-l1/exact' and 'epsilon-l1/fast'
// ('epsilon-l1' is an alias of the fast one): the Ferrari-Canny Q1 of the L1
// grasp wrench space, adapters over quality/epsilon.hpp (the hull helper's
// three implementations, which must agree). Higher is better, units of the
// wrenches. 0 and Decided when the grasp is not force closure (for the
// float implementations also within wrench::kForceClosureMargin of the
// boundary, where the float closure tests say so too); 0 and
// DegenerateInput when the wrenches have rank < 6 (e.g. two hard contacts);
// Failed with the reason on a library failure.
#include "metric_support.hpp"

#include <inertigrasp/quality/epsilon.hpp>

#include <array>

namespace inertigrasp::quality::detail {
namespace {

using EpsilonFn = EpsilonResult (*)(const wrench::WrenchMatrix&);

EpsilonResult fast_with_defaults(const wrench::WrenchMatrix& w) { return epsilon_l1_fast(w); }

class EpsilonL1Metric final : public QualityMetric {
 public:
  EpsilonL1Metric(std::string_view id, bool exact, std::string_view summary, EpsilonFn fn)
      : id_(id), exact_(exact), summary_(summary), fn_(fn) {}

  [[nodiscard]] std::string_view id() const override { return id_; }
  [[nodiscard]] QualityCapabilities capabilities() const override {
    QualityCapabilities caps;
    caps.min_contacts = 1;  // fewer than 2 hard contacts: rank < 6, reported as a status
    caps.exact = exact_;
    caps.summary = summary_;
    return caps;
  }
  [[nodiscard]] Direction direction() const override { return Direction::HigherIsBetter; }
  [[nodiscard]] std::string_view units() const override { return kWrenchUnits; }

 protected:
  void compute(std::span<const wrench::Contact> contacts, const QualityOptions& options,
               QualityResult& result) const override {
    const auto set = wrenches_or_status(contacts, options, result);
    if (!set) return;
    const EpsilonResult epsilon = fn_(set->wrenches);
    switch (epsilon.status) {
      case EpsilonStatus::Ok:
        result.value = epsilon.value;
        if (epsilon.fell_back) result.reason = "note: " + epsilon.reason;
        if (!exact_) snap_to_boundary(result, "Q1");
        break;
      case EpsilonStatus::RankDeficient:
        set_status(result, QualityStatus::DegenerateInput, "the wrenches span no 6-D volume: " + epsilon.reason);
        break;
      case EpsilonStatus::Failed: set_status(result, QualityStatus::Failed, epsilon.reason); break;
    }
  }

 private:
  std::string_view id_;
  bool exact_;
  std::string_view summary_;
  EpsilonFn fn_;
};

}  // namespace

std::span<const QualityMetric* const> epsilon_l1_metrics() {
  static const EpsilonL1Metric fast("epsilon-l1/fast", false,
                                    "Ferrari-Canny Q1, incremental support points (Zheng 2013)", fast_with_defaults);
  static const EpsilonL1Metric qhull("epsilon-l1/qhull", false, "Ferrari-Canny Q1, smallest facet offset of qhull's hull",
                                     epsilon_l1_qhull);
  static const EpsilonL1Metric exact("epsilon-l1/exact", true,
                                     "Ferrari-Canny Q1 from CGAL's exact Epeck_d hull (the referee; slow)",
                                     epsilon_l1_exact);
  static const std::array<const QualityMetric*, 3> all{&fast, &qhull, &exact};
  return all;
}

}  // namespace inertigrasp::quality::detail
