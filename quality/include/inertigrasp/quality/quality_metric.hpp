// Grasp quality metrics behind one interface and one registry
// (docs/design.md, after Coal's request/result queries and Drake's solver
// registry), so that the CLI, the Python bindings and the benchmarks
// iterate over every metric without a hand-kept list.
//
// A metric takes the contacts and a QualityOptions (the wrench conventions:
// pinned friction cone, m edges, torque scale rho, reference point = the
// object's centre of mass; docs/algorithms.md section 4) and, for the metrics that
// need the object, an ObjectContext. It returns a QualityResult: the value,
// its units and direction, a status with a human-readable reason when it
// could not decide, the time it took and the conventions it used.
//
// The families follow the seed paper (section V: Ferrari-Canny epsilon of the
// L1 grasp wrench space, Borst's task wrench space, "stable" contacts away
// from facet borders) and Roa & Suarez 2015 (docs/algorithms.md section 7).
//
// Error tiers (geometry/error.hpp): invalid OPTIONS (m < 3, rho <= 0,
// non-finite reference point) throw InputError, since they are the caller's
// settings; degenerate CONTACTS (NaN, zero normals, too few contacts, rank
// < 6 wrench sets, ...) never throw: they give a status other than Decided
// with the value documented by the metric (0 unless it says NaN).
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>
#include <inertigrasp/wrench/contact.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace inertigrasp::quality {

enum class Direction { HigherIsBetter, LowerIsBetter };

enum class QualityStatus {
  Decided,          ///< `value` is the metric of these contacts
  DegenerateInput,  ///< unusable contacts (NaN, zero normal, rank < 6, ...): see `reason`
  NotApplicable,    ///< outside the metric's capabilities (contact count, no object, ...)
  Failed,           ///< the computation broke down (a library error, an iteration cap)
};

[[nodiscard]] const char* to_string(Direction direction);
[[nodiscard]] const char* to_string(QualityStatus status);

/// What a metric may need to know about the object, beyond the contacts.
/// Plain, non-owning and immutable during evaluation (one context can serve
/// many threads). Every field is optional; a metric that needs one it does
/// not find reports NotApplicable and names it.
struct ObjectContext {
  /// The (repaired, outward) surface; tws-ellipsoid samples it. Not owned.
  const geometry::TriangleMesh* mesh = nullptr;
  /// Informational: metrics take torques about QualityOptions::conventions.
  /// reference_point; quality_options() below sets that to this CM.
  Eigen::Vector3d center_of_mass{Eigen::Vector3d::Zero()};
  double mass = 0.0;                                         ///< 0: unknown
  Eigen::Matrix3d inertia{Eigen::Matrix3d::Zero()};          ///< about the CM
  /// Distance (mesh units) from a surface point to the nearest feature edge
  /// or facet-region border (seed paper, section V.B); stability-border.
  std::function<double(const Eigen::Vector3d&)> distance_to_feature;
  /// A length that stands for the object's size (e.g. the bounding-box
  /// diagonal); metrics measured in lengths are divided by it when > 0.
  double size = 0.0;
  /// The object-wrench-space second moment of tws-ellipsoid
  /// (object_wrench_second_moment(), tws_ellipsoid.hpp), precomputed once
  /// per object. It must have been computed with the same centre of mass and
  /// rho as the options used; when absent it is recomputed from `mesh` on
  /// every evaluation (O(#triangles)).
  std::optional<Eigen::Matrix<double, 6, 6>> ows_second_moment;
};

struct QualityOptions {
  /// Cone (m edges, inscribed/circumscribed), rho, and the reference point
  /// of the torques, which must be the object's centre of mass.
  wrench::WrenchConventions conventions;
  const ObjectContext* object = nullptr;  ///< not owned; nullptr: no object known
};

/// Options for grasps of `object`: its CM as the torque reference point, the
/// given cone and rho, and the context pointer (which must outlive the options).
[[nodiscard]] QualityOptions quality_options(const ObjectContext& object, const wrench::ConeOptions& cone,
                                             const wrench::TorqueScale& rho);

struct QualityResult {
  double value = 0.0;
  std::string_view units;  ///< e.g. "wrench (N, N m / rho)", "m", "1"
  Direction direction = Direction::HigherIsBetter;
  QualityStatus status = QualityStatus::Failed;
  std::string reason;      ///< why not Decided; empty when Decided (or a "note: ...")
  double seconds = 0.0;    ///< wall time of evaluate(), steady_clock
  std::string_view metric;  ///< the metric's id
  wrench::WrenchConventions conventions;  ///< what the value was computed with

  [[nodiscard]] bool decided() const { return status == QualityStatus::Decided; }
};

struct QualityCapabilities {
  int min_contacts = 1;
  int max_contacts = 1 << 20;
  bool needs_object_mesh = false;
  bool needs_feature_distance = false;
  bool uses_wrench_conventions = true;  ///< false: the value ignores cone and rho
  bool exact = false;                   ///< decisions made with exact arithmetic
  std::string_view summary;
};

/// One quality metric. evaluate() is the public entry (it validates the
/// options, times the call and fills the bookkeeping fields); implementations
/// override compute().
class QualityMetric {
 public:
  virtual ~QualityMetric() = default;

  [[nodiscard]] virtual std::string_view id() const = 0;
  [[nodiscard]] virtual QualityCapabilities capabilities() const = 0;
  [[nodiscard]] virtual Direction direction() const = 0;
  [[nodiscard]] virtual std::string_view units() const = 0;

  /// Why this metric cannot evaluate these contacts with these options
  /// (contact count, missing object data), or nothing. Degenerate contact
  /// VALUES are not checked here: compute() reports them.
  [[nodiscard]] virtual std::optional<std::string> why_not_applicable(std::span<const wrench::Contact> contacts,
                                                                      const QualityOptions& options) const;

  /// Throws InputError for invalid options; never for degenerate contacts.
  [[nodiscard]] QualityResult evaluate(std::span<const wrench::Contact> contacts,
                                       const QualityOptions& options) const;

 protected:
  /// Fills value, status and reason (and may override units); called only
  /// when why_not_applicable() is empty. Must not throw for any contacts.
  virtual void compute(std::span<const wrench::Contact> contacts, const QualityOptions& options,
                       QualityResult& result) const = 0;
};

/// Every registered metric, in a stable order; ids are stable strings.
[[nodiscard]] std::span<const QualityMetric* const> quality_metrics();

/// The metric with this id (or alias: "epsilon-l1" is "epsilon-l1/fast"),
/// nullptr when unknown.
[[nodiscard]] const QualityMetric* find_quality_metric(std::string_view id);

/// The registered metric with this id ("epsilon-l1" names epsilon-l1/fast);
/// InputError "unknown quality metric 'x' (known: ...)" otherwise.
[[nodiscard]] const QualityMetric& quality_metric(std::string_view id);

/// find_quality_metric(id)->evaluate(...); throws InputError for an unknown
/// id, listing the known ones.
[[nodiscard]] QualityResult evaluate_quality(std::string_view id, std::span<const wrench::Contact> contacts,
                                             const QualityOptions& options);

}  // namespace inertigrasp::quality
