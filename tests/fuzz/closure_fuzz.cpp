// Fuzz target: every registered force-closure test on arbitrary contact sets
// (docs/reliability.md). Input: one flags byte (bit 0: also run hull-exact, whose CGAL
// Epeck_d hull takes 0.1-0.2 s at 3 contacts x 8 edges, on sets of at most
// 32 primitive wrenches; every other test always runs), then contacts and
// options from fuzz_contacts.hpp: 0..64 contacts, NaN/inf/zero normals and
// positions, mu zero, negative or huge, coincident and antipodal points,
// invalid cone sizes, rho and tolerances.
//
// The contract checked (closure/force_closure.hpp, "Status semantics"):
//  - InputError only for invalid options, and always for them; nothing else
//    is ever thrown; why_not_applicable() never throws;
//  - a result that is not Decided is never force closure; a contact set with
//    a contact_problem() or a test's why_not_applicable() is never Decided;
//  - a margin, when given, is not NaN; result.method is the test's id;
//  - the exact tests (lp-exact, hull-exact) agree whenever both decide;
//  - the floating tests on the polygonal model (li-geometric, lp-margin,
//    hull-qhull) agree with lp-exact when the input is well scaled (grid
//    values only, fuzz_bytes.hpp), the tolerance is at most 1e-9 and
//    lp-exact's t* is at least 1e-6 away from 0 (the differential suite's
//    boundary margin is 1e-7; li-geometric-coulomb uses circular cones and
//    is not compared);
//  - nguyen-antipodal is only sufficient (closure/src/nguyen_antipodal.cpp:
//    it misses off-line squeezes with torsion, and internal grasps whose
//    fingers push apart, corpus/closure_fuzz/soft_internal2.bin): its FC
//    implies lp-exact's FC under the same conditions, not the converse.
#include "fuzz_check.hpp"
#include "fuzz_contacts.hpp"

#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/core/error.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

namespace {

using inertigrasp::closure::ClosureOptions;
using inertigrasp::closure::ClosureResult;
using inertigrasp::closure::ClosureStatus;

constexpr double kAgreementMargin = 1e-6;

bool compared_with_exact_lp(std::string_view id) {
  return id == "li-geometric" || id == "lp-margin" || id == "hull-qhull";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace inertigrasp;
  fuzz::FuzzBytes in(data, size);
  const bool run_exact_hull = in.byte() & 1;
  const fuzz::FuzzGrasp grasp = fuzz::decode_grasp(in);
  ClosureOptions options;
  options.conventions = grasp.conventions;
  options.tolerance = grasp.tolerance;
  const bool options_valid = grasp.conventions_valid && grasp.tolerance_valid;
  const bool unusable = wrench::contacts_problem(grasp.contacts).has_value();

  std::map<std::string_view, ClosureResult> results;
  for (const closure::ForceClosureTest* test : closure::force_closure_tests()) {
    if (test->id() == "hull-exact" &&
        !(run_exact_hull && fuzz::primitive_wrench_count(grasp) <= fuzz::kMaxExactHullWrenches))
      continue;
    const std::optional<std::string> why_not = test->why_not_applicable(grasp.contacts);
    ClosureResult result;
    try {
      result = test->test(grasp.contacts, options);
    } catch (const InputError& error) {
      FUZZ_CHECK(!options_valid, test->id() << " threw InputError on valid options: " << error.what());
      continue;
    }
    FUZZ_CHECK(options_valid, test->id() << " accepted invalid options (edges " << grasp.conventions.cone.edges
                                         << ", rho " << grasp.conventions.rho.value << ", tolerance "
                                         << grasp.tolerance << ")");
    FUZZ_CHECK(result.method == test->id(), "result.method '" << result.method << "' from " << test->id());
    if (result.status != ClosureStatus::Decided)
      FUZZ_CHECK(!result.force_closure, test->id() << ": FC with status " << to_string(result.status));
    if (unusable || grasp.contacts.size() < 2)
      FUZZ_CHECK(result.status == ClosureStatus::DegenerateInput || result.status == ClosureStatus::NotApplicable,
                 test->id() << " " << to_string(result.status) << " on unusable contacts: " << result.reason);
    if (why_not)
      FUZZ_CHECK(result.status != ClosureStatus::Decided,
                 test->id() << " decided although not applicable: " << *why_not);
    if (result.margin) FUZZ_CHECK(!std::isnan(*result.margin), test->id() << ": NaN margin");
    if (result.status == ClosureStatus::Decided) results.emplace(test->id(), result);
  }

  const auto exact_lp = results.find("lp-exact");
  const auto exact_hull = results.find("hull-exact");
  if (exact_lp != results.end() && exact_hull != results.end())
    FUZZ_CHECK(exact_lp->second.force_closure == exact_hull->second.force_closure,
               "lp-exact says " << exact_lp->second.force_closure << " (" << exact_lp->second.reason
                                << "), hull-exact says " << exact_hull->second.force_closure << " ("
                                << exact_hull->second.reason << ")");
  // Floating tests count a margin <= tolerance as not FC (ClosureOptions), so
  // they are compared only at tolerances at most the default.
  if (grasp.nice && grasp.tolerance <= 1e-9 && exact_lp != results.end() && exact_lp->second.margin &&
      std::abs(*exact_lp->second.margin) >= kAgreementMargin) {
    for (const auto& [id, result] : results)
      if (compared_with_exact_lp(id))
        FUZZ_CHECK(result.force_closure == exact_lp->second.force_closure,
                   id << " says " << result.force_closure << " (" << result.reason << "), lp-exact says "
                      << exact_lp->second.force_closure << " with t* = " << *exact_lp->second.margin);
    const auto nguyen = results.find("nguyen-antipodal");
    if (nguyen != results.end() && nguyen->second.force_closure)
      FUZZ_CHECK(exact_lp->second.force_closure,
                 "nguyen-antipodal says FC, lp-exact says not with t* = " << *exact_lp->second.margin);
  }
  return 0;
}
