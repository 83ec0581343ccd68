// Interchangeable force-closure tests (docs/algorithms.md, sections 2-3).
//
// A grasp is force closure (FC) when its contact wrenches positively span
// R^6: any external wrench can be resisted. The seed paper filters grasps
// with Li, Liu & Cai's three-finger geometric test; this module puts that
// test and the general ones (linear programs, hull containment) behind one
// request/result interface (after Coal's collide(request, result) and Drake's
// solver interface), so that callers, the CLI and the benchmarks iterate over
// the registry instead of a hand-kept list, and so that one conformance suite
// and one differential sweep run over every implementation.
//
// Conventions (pinned in wrench/): contact normals point INTO the object;
// friction cones are the m-edge polygons of options.conventions.cone (unit
// normal component, inscribed by default); wrenches are (f, (p - x_ref) x f /
// rho) with x_ref = options.conventions.reference_point (the CM) and rho =
// options.conventions.rho. Every test decides on that same polygonal model,
// except `li-geometric-coulomb`, which uses the true circular Coulomb cones of
// the paper.
//
// Status semantics shared by every test:
//  - DegenerateInput: the contacts cannot be used at all (fewer than two, a
//    zero or non-finite normal, a non-finite position, a negative or
//    non-finite mu, two coincident contacts). force_closure = false.
//  - NotApplicable: the contacts are usable but this method cannot decide
//    them (wrong contact count or model, collinear contacts for Li's test).
//    why_not_applicable() gives the same reason without running the test.
//  - Decided: force_closure is the answer. A rank-deficient wrench set
//    (antipodal hard pair, collinear hard contacts, mu = 0 with few
//    contacts) is Decided, not FC, with the rank in the reason.
//  - Failed: the solver itself gave up (reason says how).
// Invalid options (cone edges, rho, tolerance) are caller errors and throw
// inertigrasp::InputError. No test prints to stdout or stderr.
#pragma once

#include <inertigrasp/wrench/contact.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>
#include <inertigrasp/wrench/wrench_hull.hpp>

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace inertigrasp::closure {

enum class ClosureStatus { Decided, DegenerateInput, NotApplicable, Failed };

[[nodiscard]] const char* to_string(ClosureStatus status);

struct ClosureOptions {
  wrench::WrenchConventions conventions;  ///< cone edges, rho and reference point (CM)
  /// Floating tests: a margin must exceed this to count as FC; also the
  /// relative tolerance of the numerical rank and of the coincident-contact
  /// check. Exact tests decide exactly and ignore it for the decision.
  double tolerance = wrench::kForceClosureMargin;
};

struct ClosureResult {
  bool force_closure = false;
  ClosureStatus status = ClosureStatus::Failed;
  /// Why the test could not decide, or why a decided grasp is not FC (empty
  /// when FC was established).
  std::string reason;
  /// A method-specific distance from the FC boundary, > 0 inside: the LP's
  /// t* (lp-*), the hull's smallest facet offset Q1 (hull-*), the planar
  /// positive-span slack (li-*), the smallest cone-facet sine (nguyen).
  /// Comparable only within one method. Empty when the method has none.
  std::optional<double> margin;
  double seconds = 0.0;     ///< wall time of test(), std::chrono::steady_clock
  std::string_view method;  ///< the id of the test that produced it
};

struct ClosureCapabilities {
  int min_contacts = 2;
  int max_contacts = 2;
  bool frictionless = false;  ///< decides frictionless (or mu = 0) contacts
  bool hard_finger = false;
  bool soft_finger = false;
  bool exact = false;  ///< decisions made with exact arithmetic
  std::string_view summary;
};

/// One force-closure test. Implementations are stateless and thread safe:
/// test() may be called concurrently from any number of threads. The public
/// test() is the same envelope for every test (the pattern QualityMetric
/// follows too): it validates the options, screens degenerate contacts, asks
/// why_not_applicable(), times the call and turns a library exception into
/// status Failed; a test implements only decide().
class ForceClosureTest {
 public:
  virtual ~ForceClosureTest() = default;
  [[nodiscard]] virtual std::string_view id() const = 0;
  [[nodiscard]] virtual ClosureCapabilities capabilities() const = 0;
  /// Why this test cannot decide these contacts (count, models, geometry it
  /// needs), or nothing. The default checks the capabilities' contact count
  /// and models. Never throws; does not validate the contacts' numbers.
  [[nodiscard]] virtual std::optional<std::string> why_not_applicable(
      std::span<const wrench::Contact> contacts) const;
  /// Decides force closure. Throws InputError only for invalid options.
  [[nodiscard]] ClosureResult test(std::span<const wrench::Contact> contacts, const ClosureOptions& options) const;

 protected:
  /// Decides usable, applicable contacts (test() has screened them); may
  /// throw a std::exception for a solver breakdown (reported as Failed).
  [[nodiscard]] virtual ClosureResult decide(std::span<const wrench::Contact> contacts,
                                             const ClosureOptions& options) const = 0;
};

/// Every registered test, in a fixed order, with stable ids:
/// li-geometric, li-geometric-coulomb, nguyen-antipodal, lp-margin, lp-exact,
/// hull-qhull, hull-exact.
[[nodiscard]] std::span<const ForceClosureTest* const> force_closure_tests();

/// The registered test with this id, or nullptr.
[[nodiscard]] const ForceClosureTest* find_force_closure_test(std::string_view id);

/// The registered test with this id; InputError "unknown force-closure test
/// 'x' (known: ...)" otherwise.
[[nodiscard]] const ForceClosureTest& force_closure_test(std::string_view id);

/// Runs the test with this id; throws InputError for an unknown id (the
/// message lists the known ones) or invalid options.
[[nodiscard]] ClosureResult test_force_closure(std::string_view id, std::span<const wrench::Contact> contacts,
                                               const ClosureOptions& options = {});

}  // namespace inertigrasp::closure
