// lp-exact: the margin LP of lp-margin (docs/algorithms.md section 3, LP-A, same
// substitution lambda = mu + t 1) solved exactly by CGAL's linear programming
// solver with the Gmpzf exact number type, plus an exact rank. The double
// wrenches are taken as exact inputs, so the decision "rank 6 and t* > 0" is
// exact for them, once the double-precision rank screen (1e-9 relative, as
// hull-exact's) has passed; the tolerance option is not used. This is the referee of
// the differential tests.
//
// Caveat (bench/closure_agreement counts it; docs/performance.md,
// "Agreement figures"): random grasps lie exactly on the FC boundary in real
// arithmetic with positive probability (t* = 0, e.g. an equilibrium that
// only a two-contact squeeze provides); for those the exact t* of the
// rounded double wrenches is round-off noise of either sign, so lp-exact may
// call them FC where every floating test (t* <= tolerance) says not FC.
#include "exact_rank.hpp"
#include "registered_tests.hpp"
#include "screening.hpp"

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <sstream>

namespace inertigrasp::closure::detail {
namespace {

using wrench::Contact;

class LpExact final : public ForceClosureTest {
 public:
  std::string_view id() const override { return "lp-exact"; }

  ClosureCapabilities capabilities() const override {
    ClosureCapabilities caps;
    caps.min_contacts = 2;
    caps.max_contacts = 64;
    caps.frictionless = caps.hard_finger = caps.soft_finger = true;
    caps.exact = true;
    caps.summary = "LP-A margin LP solved exactly (CGAL QP solver, Gmpzf) with an exact rank";
    return caps;
  }

 private:
  ClosureResult decide(std::span<const Contact> contacts, const ClosureOptions& options) const override {
    const wrench::WrenchSet set = wrench::primitive_wrenches(contacts, options.conventions);
    const wrench::WrenchMatrix& w = set.wrenches;
    // Rank-deficient sets are decided not FC (force_closure.hpp) on the
    // double-precision rank first, with hull-exact's precheck tolerance
    // (wrench_rank, 1e-9 relative), so that the two exact tests agree.
    // Rounding the wrenches turns a set of rank 5 in real arithmetic into an
    // exactly rank-6 one, and its exact t* is then not small: a frictionless
    // radial contact with two frictional ones in one plane gave t* = 0.0128
    // (tests/fuzz/regressions/closure_fuzz/lp_exact_fc_on_rounded_rank5.bin).
    if (auto deficient = rank_deficiency(w, 1e-9)) return *deficient;
    const int rank = exact_wrench_rank(w);
    if (rank < 6)
      return decided(false, 0.0,
                     "wrench rank " + std::to_string(rank) + " < 6 (exact): some wrench direction cannot be resisted");

    const int k = static_cast<int>(w.cols());
    // Variables 0..k-1: mu >= 0 (the default bound); k: t, free. Minimise -t.
    CGAL::Quadratic_program<double> lp(CGAL::EQUAL, true, 0.0, false, 0.0);
    const wrench::Wrench row_sums = w.rowwise().sum();
    for (int j = 0; j < k; ++j) {
      for (int r = 0; r < 6; ++r) lp.set_a(j, r, w(r, j));
      lp.set_a(j, 6, 1.0);
    }
    for (int r = 0; r < 6; ++r) {
      lp.set_a(k, r, row_sums(r));
      lp.set_b(r, 0.0);
    }
    lp.set_a(k, 6, static_cast<double>(k));
    lp.set_b(6, 1.0);
    lp.set_l(k, false);
    lp.set_c(k, -1.0);

    // Pricing: CGAL's default (partial filtered Dantzig) stalls for minutes on
    // some grasps (e.g. three contacts on one box face); full filtered
    // Dantzig solves the same LPs in about a millisecond.
    CGAL::Quadratic_program_options solver_options;
    solver_options.set_pricing_strategy(CGAL::QP_FILTERED_DANTZIG);
    const CGAL::Quadratic_program_solution<CGAL::Gmpzf> solution =
        CGAL::solve_linear_program(lp, CGAL::Gmpzf(), solver_options);
    if (solution.is_infeasible())
      return decided(false, std::nullopt, "the origin is not in the affine hull of the primitive wrenches");
    if (!solution.is_optimal()) return undecided(ClosureStatus::Failed, "CGAL LP solver: no optimum (unbounded?)");
    // Objective = -t*; its sign is exact.
    const auto objective = solution.objective_value();
    const double t = -CGAL::to_double(objective);
    if (CGAL::is_negative(objective)) return decided(true, t);
    std::ostringstream out;
    out << "margin LP optimum t* = " << t << " <= 0 (exact): no strictly positive combination of the "
        << "primitive wrenches is zero";
    return decided(false, t, out.str());
  }
};

}  // namespace

const ForceClosureTest& lp_exact_test() {
  static const LpExact test;
  return test;
}

}  // namespace inertigrasp::closure::detail
