// Internal helpers shared by the metric implementations (not installed).
// Each metric lives in its own .cpp and exposes one accessor declared here;
// the registry (quality_registry.cpp) lists them.
#pragma once

#include <inertigrasp/quality/quality_metric.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>

#include <optional>
#include <span>
#include <string>

namespace inertigrasp::quality::detail {

/// Sets status and reason (value stays as the metric documents: 0 by default).
void set_status(QualityResult& result, QualityStatus status, std::string reason, double value = 0.0);

/// A floating-point epsilon within wrench::kForceClosureMargin of the
/// force-closure boundary is reported as 0, with a note saying so: the float
/// closure tests call such a grasp not force closure, and every family must
/// agree on the boundary. Exact values are kept as they are.
void snap_to_boundary(QualityResult& result, std::string_view symbol);

/// Reports DegenerateInput and returns false when a contact is unusable.
bool contacts_usable(std::span<const wrench::Contact> contacts, QualityResult& result);

/// The primitive wrenches, or nothing with DegenerateInput set (contacts are
/// checked first, so only option errors could throw, and those were
/// validated by evaluate()).
std::optional<wrench::WrenchSet> wrenches_or_status(std::span<const wrench::Contact> contacts,
                                                    const QualityOptions& options, QualityResult& result);

/// Contact count against capabilities, in words, or nothing.
std::optional<std::string> contact_count_problem(std::size_t count, const QualityCapabilities& caps);

/// A metric given by its constant description and a compute function; most
/// metrics need nothing more.
class BasicMetric final : public QualityMetric {
 public:
  using ComputeFn = void (*)(std::span<const wrench::Contact>, const QualityOptions&, QualityResult&);
  BasicMetric(std::string_view id, std::string_view units, Direction direction, QualityCapabilities capabilities,
              ComputeFn compute)
      : id_(id), units_(units), direction_(direction), capabilities_(capabilities), compute_(compute) {}

  [[nodiscard]] std::string_view id() const override { return id_; }
  [[nodiscard]] QualityCapabilities capabilities() const override { return capabilities_; }
  [[nodiscard]] Direction direction() const override { return direction_; }
  [[nodiscard]] std::string_view units() const override { return units_; }

 protected:
  void compute(std::span<const wrench::Contact> contacts, const QualityOptions& options,
               QualityResult& result) const override {
    compute_(contacts, options, result);
  }

 private:
  std::string_view id_, units_;
  Direction direction_;
  QualityCapabilities capabilities_;
  ComputeFn compute_;
};

/// Units strings shared by several metrics (string_views into these live forever).
inline constexpr std::string_view kWrenchUnits = "wrench (force, torque / rho)";
inline constexpr std::string_view kLengthUnits = "length (mesh units)";
inline constexpr std::string_view kSizeFractionUnits = "fraction of object size";

// The metrics, one per .cpp.
const QualityMetric& gws_volume_metric();
const QualityMetric& epsilon_linf_metric();
const QualityMetric& tws_ellipsoid_metric();
const QualityMetric& stability_border_metric();
const QualityMetric& cm_distance_metric();
const QualityMetric& grasp_polygon_area_metric();
const QualityMetric& grasp_polygon_shape_metric();
const QualityMetric& gm_min_singular_value_metric();
const QualityMetric& gm_ellipsoid_volume_metric();
const QualityMetric& gm_isotropy_metric();
/// epsilon-l1/qhull, /exact, /fast adapters (empty span until epsilon.hpp lands).
std::span<const QualityMetric* const> epsilon_l1_metrics();

}  // namespace inertigrasp::quality::detail
