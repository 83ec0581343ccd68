// Shared plumbing of every force-closure test (private): option validation,
// the degenerate-input screen that every test applies first, the common
// timing/exception envelope, and the rank check of the wrench-based tests.
#pragma once

#include <inertigrasp/closure/force_closure.hpp>

#include <chrono>
#include <exception>
#include <optional>
#include <span>
#include <string>

namespace inertigrasp::closure::detail {

/// Throws InputError for invalid cone edges, rho, reference point or tolerance.
void validate_options(const ClosureOptions& options);

/// Why the contacts cannot be used at all: fewer than two, an unusable
/// contact (wrench::contacts_problem), or two coincident positions (closer
/// than tolerance * max(extent of the contacts, rho)).
[[nodiscard]] std::optional<std::string> degenerate_contacts(std::span<const wrench::Contact> contacts,
                                                             const ClosureOptions& options);

/// Count and model checks against the capabilities (the default
/// why_not_applicable()).
[[nodiscard]] std::optional<std::string> capability_mismatch(const ClosureCapabilities& capabilities,
                                                             std::span<const wrench::Contact> contacts);

[[nodiscard]] ClosureResult decided(bool force_closure, std::optional<double> margin, std::string reason = {});
[[nodiscard]] ClosureResult undecided(ClosureStatus status, std::string reason);

/// The envelope every test() runs in: validates the options (throws), screens
/// degenerate input, asks why_not_applicable(), then runs `decide` (which sees
/// only usable, applicable contacts); a std::exception escaping `decide`
/// becomes status Failed. Stamps method and seconds.
template <class Decide>
ClosureResult run_screened(const ForceClosureTest& test, std::span<const wrench::Contact> contacts,
                           const ClosureOptions& options, Decide&& decide) {
  const auto start = std::chrono::steady_clock::now();
  validate_options(options);
  ClosureResult result;
  if (auto problem = degenerate_contacts(contacts, options)) {
    result = undecided(ClosureStatus::DegenerateInput, std::move(*problem));
  } else if (auto why = test.why_not_applicable(contacts)) {
    result = undecided(ClosureStatus::NotApplicable, std::move(*why));
  } else {
    try {
      result = decide();
    } catch (const std::exception& error) {
      result = undecided(ClosureStatus::Failed, std::string("solver error: ") + error.what());
    }
  }
  result.method = test.id();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

/// Rank of the primitive wrenches; Decided-not-FC when below 6 (the rank check
/// LP-A and the hull need, docs/algorithms.md section 3), nothing otherwise.
[[nodiscard]] std::optional<ClosureResult> rank_deficiency(const wrench::WrenchMatrix& wrenches,
                                                           double relative_tolerance);

}  // namespace inertigrasp::closure::detail
