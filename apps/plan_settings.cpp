// The planning options shared by plan and batch (plan_settings.hpp).
#include "plan_settings.hpp"

#include "cli_checks.hpp"
#include "rho_option.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/generator_options_json.hpp>

#include <fstream>
#include <limits>
#include <sstream>
#include <variant>

namespace inertigrasp::apps {
namespace {

/// --generator-options: JSON text, or the name of a file holding it.
planner::GeneratorOptions read_generator_options(const std::string& value) {
  const bool inline_json = value.find('{') != std::string::npos;
  if (inline_json) return planner::generator_options_from_json(value, "--generator-options");
  std::ifstream in(value);
  if (!in) throw InputError("--generator-options: '" + value + "' is neither JSON text nor a readable file");
  std::ostringstream text;
  text << in.rdbuf();
  return planner::generator_options_from_json(text.str(), "--generator-options " + value);
}

}  // namespace

void add_plan_settings_options(CLI::App& cmd, PlanSettings& s) {
  cmd.add_option("--gripper", s.gripper, "Built-in gripper name or a gripper JSON file");
  cmd.add_option("--generator", s.generator, "inertia | borst-random | surface-random");
  cmd.add_option("--closure", s.closure, "Force-closure test id (default: li-geometric or lp-margin)");
  cmd.add_option("--metric", s.metric, "Ranking metric id");
  cmd.add_option("--report-metric", s.report_metrics, "Further metric ids to report (repeatable)");
  cmd.add_option("--table-height", s.table_height, "Support plane z = H in the object frame: no gripper part below")
      ->check(finite_real());
  cmd.add_option("--mu", s.mu, "Friction coefficient (default: the gripper's)")
      ->check(finite_real(RealBound::NonNegative));
  cmd.add_option("--edges", s.edges, "Friction-cone edges m")->check(integer_between(3, 4096));
  cmd.add_option("--rho", s.rho, "Torque scale: max-radius | bbox-median | gyration | a length");
  cmd.add_option("--grasps", s.grasps, "Grasps to keep, best first (0: all)")->check(integer_between(0, 1000000));
  cmd.add_option("--budget", s.budget, "Candidates to evaluate at most (0: the generator's default)")
      ->check(integer_between(0, 100000000));
  cmd.add_flag("--stop-when-found", s.stop_when_found, "Stop at the first --grasps force-closure grasps");
  cmd.add_flag("--late-collision", s.late_collision,
               "Search every candidate's contacts before its collision test (same grasps, slower; "
               "by default a candidate stops once a placed finger's link hits the object)");
  cmd.add_option("--generator-options", s.generator_options,
                 "Generator options as JSON text or a JSON file (docs/cli.md; --seed, --mu and "
                 "--late-collision apply on top)");
  cmd.add_option("--seed", s.seed, "Seed of the random generators")
      ->check(integer_between(0, std::numeric_limits<std::uint64_t>::max()));
  cmd.add_flag("--refine", s.refine, "Refine the best grasps with NLopt (offset, tilts, roll)");
  cmd.add_option("--refine-method", s.refine_method, "cobyla | bobyqa | sbplx");
  cmd.add_option("--refine-evaluations", s.refine_evaluations, "Objective evaluations per refined grasp")
      ->check(integer_between(1, 100000));
  cmd.add_option("--refine-grasps", s.refine_grasps, "How many of the best grasps to refine")
      ->check(integer_between(1, 1000));
}

planner::PlanOptions to_plan_options(const PlanSettings& s) {
  planner::PlanOptions o;
  o.generator = s.generator;
  if (!s.generator_options.empty()) o.generation = read_generator_options(s.generator_options);
  o.generation.seed = s.seed;
  o.generation.mu = s.mu;
  o.budget = s.budget;
  o.max_grasps = s.grasps;
  o.stop_when_found = s.stop_when_found;
  o.generation.early_link_rejection = !s.late_collision;
  o.closure = s.closure;
  o.metric = s.metric;
  o.report_metrics = s.report_metrics;
  o.cone.edges = s.edges;
  const auto rho = parse_rho_option(s.rho);
  if (const auto* policy = std::get_if<wrench::TorqueScalePolicy>(&rho))
    o.rho_policy = *policy;
  else
    o.rho = std::get<double>(rho);
  o.threads = s.threads;
  o.refine.enabled = s.refine;
  o.refine.method = planner::parse_refine_method(s.refine_method);
  o.refine.max_evaluations = s.refine_evaluations;
  o.refine.grasps = s.refine_grasps;
  return o;
}

}  // namespace inertigrasp::apps
