// The planning options that `plan` and `batch` share: the fields, their
// command-line options with one set of checks (cli_checks.hpp), and the
// planner::PlanOptions they make. Each command adds its own options (files,
// threads, outputs) beside these.
#pragma once

#include <inertigrasp/planner/plan.hpp>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace inertigrasp::apps {

struct PlanSettings {
  std::string gripper = "two-finger-three-contact";
  std::string generator = "inertia";
  std::string generator_options;  ///< --generator-options: JSON text or a file; empty: the defaults
  std::string closure;  ///< empty: the planner's default for the gripper
  std::string metric = "epsilon-l1/fast";
  std::vector<std::string> report_metrics;
  std::optional<double> table_height;
  std::optional<double> mu;
  int edges = 8;
  std::string rho = "max-radius";
  std::size_t grasps = 10;
  std::uint64_t budget = 0;
  bool stop_when_found = false;
  bool late_collision = false;  ///< --late-collision: no early link rejection
  std::uint64_t seed = 0;
  int threads = 0;  ///< planner threads; 0: all
  bool refine = false;
  std::string refine_method = "cobyla";
  int refine_evaluations = 60;
  std::size_t refine_grasps = 1;
};

/// --gripper ... --refine-grasps on `cmd`, bound to `s` (not --threads: the
/// commands name it differently).
void add_plan_settings_options(CLI::App& cmd, PlanSettings& s);

/// Throws InputError for a bad --rho or --refine-method.
[[nodiscard]] planner::PlanOptions to_plan_options(const PlanSettings& s);

}  // namespace inertigrasp::apps
