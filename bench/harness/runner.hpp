// Runs an experiment into the database: for every configuration (objects
// outermost, each object prepared once) and every seed not already in the
// database, one plan() with the candidate log on, then, when the
// configuration asks for them, every compare_closures test on each candidate
// that reached the closure stage and every compare_metrics metric on each
// force-closure grasp, each evaluation timed with steady_clock. Each run is
// one transaction (database.hpp). Progress goes to stderr, one line per run;
// a skipped object is announced loudly there and recorded with its reason.
//
// Run columns: total_seconds = Planner setup (collision world) +
// planning_seconds (plan() wall clock, refinement included); the stage
// seconds are CPU seconds summed over threads (planner/plan.hpp PlanStats);
// best_quality = the best returned grasp's ranking score (after refinement
// when refine is on); object preprocessing is configurations.
// preprocessing_seconds.
#pragma once

#include "config.hpp"
#include "database.hpp"

#include <cstdint>
#include <optional>

namespace inertigrasp::bench {

struct RunnerOptions {
  int threads = 1;  ///< planner threads (and comparison threads)
  /// Stop after writing this many new runs (then the next invocation resumes).
  std::optional<std::uint64_t> max_runs;
};

struct RunnerSummary {
  std::uint64_t runs_written = 0, runs_skipped = 0, runs_failed = 0;
  std::uint64_t configurations_skipped = 0;
  bool stopped_early = false;  ///< max_runs reached with work left
};

[[nodiscard]] RunnerSummary run_experiment(const Experiment& experiment, Database& database,
                                           const RunnerOptions& options);

}  // namespace inertigrasp::bench
