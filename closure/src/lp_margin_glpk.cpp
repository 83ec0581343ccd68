// lp-margin: force closure by the margin LP (docs/algorithms.md section 3, LP-A)
//   max t  s.t.  W lambda = 0,  1^T lambda = 1,  lambda_k >= t,
// solved with GLPK's primal simplex after substituting lambda = mu + t 1
// (mu >= 0, t free): 7 equality rows, K + 1 columns. FC iff t* > tolerance AND
// rank W = 6 — the rank check is mandatory (two antipodal hard contacts give
// t* > 0 with rank 5). t* is qualitative only: it depends on the wrench
// normalisation (unit normal force, rho).
//
// GLPK notes: every call builds and frees its own glp_prob, so calls share
// no problem state; GLPK 5.0 keeps its environment (terminal hook, memory
// accounting) in thread-local storage (Debian's libglpk.so.40 has a TLS
// segment, .tbss of 0x448 bytes), which makes concurrent calls from
// different threads safe (checked by tests/closure/thread_safety_test.cpp).
// Terminal output is switched off in each thread before the first call, and
// the simplex message level is GLP_MSG_OFF, so nothing reaches stdout.
#include "registered_tests.hpp"
#include "screening.hpp"

#include <glpk.h>

#include <memory>
#include <sstream>
#include <vector>

namespace inertigrasp::closure::detail {
namespace {

using wrench::Contact;

struct GlpkProblemDeleter {
  void operator()(glp_prob* problem) const { glp_delete_prob(problem); }
};

// GLPK creates its environment for each thread on first use (about 4 kB,
// thread-local) and frees it only in glp_free_env(): without this guard
// every worker thread that decided a grasp leaked it when it ended
// (LeakSanitizer, tests/closure/thread_safety_test.cpp under ASan).
struct GlpkThreadEnvironment {
  GlpkThreadEnvironment() { glp_term_out(GLP_OFF); }
  ~GlpkThreadEnvironment() { glp_free_env(); }
  GlpkThreadEnvironment(const GlpkThreadEnvironment&) = delete;
  GlpkThreadEnvironment& operator=(const GlpkThreadEnvironment&) = delete;
};

/// Silences GLPK in this thread, and frees its environment when the thread ends.
void silence_glpk_in_this_thread() {
  thread_local const GlpkThreadEnvironment environment;
  (void)environment;
}

class LpMargin final : public ForceClosureTest {
 public:
  std::string_view id() const override { return "lp-margin"; }

  ClosureCapabilities capabilities() const override {
    ClosureCapabilities caps;
    caps.min_contacts = 2;
    caps.max_contacts = 256;
    caps.frictionless = caps.hard_finger = caps.soft_finger = true;
    caps.exact = false;
    caps.summary = "LP-A margin LP (GLPK simplex) with the rank check";
    return caps;
  }

 private:
  ClosureResult decide(std::span<const Contact> contacts, const ClosureOptions& options) const override {
    const wrench::WrenchSet set = wrench::primitive_wrenches(contacts, options.conventions);
    if (auto deficient = rank_deficiency(set.wrenches, options.tolerance)) return *deficient;
    silence_glpk_in_this_thread();

    const wrench::WrenchMatrix& w = set.wrenches;
    const int k = static_cast<int>(w.cols());
    std::unique_ptr<glp_prob, GlpkProblemDeleter> lp(glp_create_prob());
    glp_set_obj_dir(lp.get(), GLP_MAX);
    glp_add_rows(lp.get(), 7);
    for (int r = 1; r <= 6; ++r) glp_set_row_bnds(lp.get(), r, GLP_FX, 0.0, 0.0);
    glp_set_row_bnds(lp.get(), 7, GLP_FX, 1.0, 1.0);
    glp_add_cols(lp.get(), k + 1);
    for (int j = 1; j <= k; ++j) glp_set_col_bnds(lp.get(), j, GLP_LO, 0.0, 0.0);
    glp_set_col_bnds(lp.get(), k + 1, GLP_FR, 0.0, 0.0);
    glp_set_obj_coef(lp.get(), k + 1, 1.0);

    // Triplets, 1-based as GLPK wants (index 0 unused).
    std::vector<int> rows(1), cols(1);
    std::vector<double> values(1);
    const auto add = [&](int r, int c, double v) {
      if (v == 0.0) return;
      rows.push_back(r);
      cols.push_back(c);
      values.push_back(v);
    };
    const wrench::Wrench row_sums = w.rowwise().sum();
    for (int j = 0; j < k; ++j) {
      for (int r = 0; r < 6; ++r) add(r + 1, j + 1, w(r, j));
      add(7, j + 1, 1.0);
    }
    for (int r = 0; r < 6; ++r) add(r + 1, k + 1, row_sums(r));
    add(7, k + 1, static_cast<double>(k));
    glp_load_matrix(lp.get(), static_cast<int>(rows.size()) - 1, rows.data(), cols.data(), values.data());

    glp_smcp parameters;
    glp_init_smcp(&parameters);
    parameters.msg_lev = GLP_MSG_OFF;
    parameters.it_lim = 100000;
    const int code = glp_simplex(lp.get(), &parameters);
    const int status = glp_get_status(lp.get());
    if (status == GLP_NOFEAS)
      return decided(false, std::nullopt, "the origin is not in the affine hull of the primitive wrenches");
    if (code != 0 || status != GLP_OPT) {
      std::ostringstream out;
      out << "GLPK simplex did not reach an optimum (return code " << code << ", status " << status << ")";
      return undecided(ClosureStatus::Failed, out.str());
    }
    const double t = glp_get_obj_val(lp.get());
    if (t > options.tolerance) return decided(true, t);
    std::ostringstream out;
    out << "margin LP optimum t* = " << t << " <= tolerance " << options.tolerance
        << ": no strictly positive combination of the primitive wrenches is zero";
    return decided(false, t, out.str());
  }
};

}  // namespace

const ForceClosureTest& lp_margin_test() {
  static const LpMargin test;
  return test;
}

}  // namespace inertigrasp::closure::detail
