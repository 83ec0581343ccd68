// inertigrasp-bench: runs one experiment config (bench/experiments/*.json,
// format in config.hpp) into an SQLite results database (schema.sql).
//
//   inertigrasp-bench CONFIG.json --db OUT.sqlite [--size paper|full|tiny] [--threads N] [--max-runs N]
//
// Exit status: 0 when every run was written (runs that failed inside the
// planner are recorded with status 'error' and counted on stderr), 2 for a
// bad config or command line (one line on stderr), 1 for anything else
// (e.g. the database could not be written).
#include "config.hpp"
#include "database.hpp"
#include "runner.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  using namespace inertigrasp;
  CLI::App app{"Runs a grasp-planning experiment into an SQLite results database", "inertigrasp-bench"};
  std::string config, db, size = "paper";
  int threads = 1;
  std::uint64_t max_runs = 0;
  app.add_option("config", config, "experiment config (JSON)")->required();
  app.add_option("--db", db, "results database (created when missing)")->required();
  app.add_option("--size", size, "tiny (tests), paper (./scripts/paper), full")
      ->check(CLI::IsMember({"tiny", "paper", "full"}));
  app.add_option("--threads", threads, "planner threads (0: all hardware threads)")->check(CLI::NonNegativeNumber);
  app.add_option("--max-runs", max_runs, "write at most this many new runs, then stop (0: no limit)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "inertigrasp-bench: " << e.what() << "\n";
    return 2;
  }
  try {
    const bench::Experiment experiment = bench::load_experiment(config, size);
    bench::Database database(db);
    bench::RunnerOptions options;
    options.threads = threads;
    if (max_runs > 0) options.max_runs = max_runs;
    std::cerr << "inertigrasp-bench: " << experiment.name << " (" << size << "): "
              << experiment.configurations.size() << " configurations x " << experiment.seeds.size()
              << " seeds -> " << db << "\n";
    const bench::RunnerSummary summary = bench::run_experiment(experiment, database, options);
    std::cerr << "inertigrasp-bench: " << experiment.name << " (" << size << "): " << summary.runs_written
              << " runs written (" << summary.runs_failed << " with errors), " << summary.runs_skipped
              << " already in the database, " << summary.configurations_skipped << " configurations skipped"
              << (summary.stopped_early ? "; stopped at --max-runs, rerun to continue" : "") << "\n";
    return 0;
  } catch (const InputError& e) {
    std::cerr << "inertigrasp-bench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "inertigrasp-bench: failed: " << e.what() << "\n";
    return 1;
  }
}
