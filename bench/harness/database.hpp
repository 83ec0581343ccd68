// The results database of inertigrasp-bench: SQLite (Debian's libsqlite3),
// created from bench/harness/schema.sql (compiled in), after OMPL's
// benchmark database. Each run (configuration x seed) is written in one
// transaction when it finishes, so an interrupted benchmark loses nothing
// already written, and a rerun finds the finished (configuration, seed)
// rows and skips them.
//
// Not thread safe: one Database per thread (the runner writes from its
// calling thread only).
#pragma once

#include "system_info.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

struct sqlite3;

namespace inertigrasp::bench {

/// The configurations row (see schema.sql for each column's meaning).
struct ConfigurationRow {
  std::int64_t experiment_id = 0;
  std::string key, object_name, object_file;
  std::optional<double> longest_side;
  std::optional<std::int64_t> decimate_to, facets, stop_after;
  int subdivide = 0;
  std::string gripper, generator, closure, metric;
  std::int64_t budget = 0;
  std::optional<std::string> obstacle, refine;
  std::string params_json;
  std::string status;  ///< "ok" | "skipped"
  std::optional<std::string> skip_reason;
  std::optional<double> preprocessing_seconds;
};

struct CandidateRow {
  std::int64_t idx = 0;
  std::string stage, reason;
  std::optional<double> score;
  std::optional<int> origin_axis;
  std::optional<double> origin_tilt_x, origin_tilt_y, origin_roll, origin_offset;
};

struct ClosureDecisionRow {
  std::int64_t idx = 0;
  std::string test;
  std::optional<bool> decision;
  double seconds = 0.0;
  std::string status;
};

struct MetricValueRow {
  std::int64_t idx = 0;
  std::string metric;
  std::optional<double> value;
  double seconds = 0.0;
};

struct RefinementRow {
  std::int64_t idx = 0;
  std::string method;
  double quality_before = 0.0, quality_after = 0.0;
  int evaluations = 0, infeasible = 0;
  double seconds = 0.0;
  bool improved = false;
  std::string stop_reason;
};

struct PhysicsRow {
  std::int64_t idx = 0;  ///< the grasp's candidate index
  bool success = false;
  std::string status;  ///< simulation::TrialStatus
  double slip_translation = 0.0, slip_rotation = 0.0, grip_force = 0.0, shake_acceleration = 0.0, mass = 0.0;
  double sim_seconds = 0.0, seconds = 0.0;
};

/// One decision of the closure stress set (stress_decisions).
struct StressDecisionRow {
  std::string family;
  std::int64_t grasp = 0;
  int contacts = 0;
  std::string test;
  std::optional<bool> decision, known;
  std::optional<double> margin;
  double seconds = 0.0;
};

/// One run and everything recorded with it.
struct RunRecord {
  std::int64_t configuration_id = 0;
  std::uint64_t seed = 0;
  int threads = 1;
  std::string status = "ok";  ///< "ok" | "error"
  std::optional<std::string> error;
  std::map<std::string, double> seconds;          ///< real column (e.g. "planning_seconds", "load_average") -> value
  std::map<std::string, std::int64_t> counts;     ///< column (e.g. "candidates") -> value
  std::optional<std::int64_t> first_force_closure_candidate;
  std::optional<double> best_quality;
  std::string generation_failure_reasons = "{}";  ///< JSON object
  std::string host, git_commit, started_at;
  std::vector<CandidateRow> candidates;
  std::vector<ClosureDecisionRow> closure_decisions;
  std::vector<MetricValueRow> metric_values;
  std::vector<RefinementRow> refinements;
  std::vector<PhysicsRow> physics;
};

class Database {
 public:
  /// Opens or creates the file and applies the schema (idempotent).
  /// Throws InputError naming the file when it cannot be opened or is not a
  /// database of this schema.
  explicit Database(const std::filesystem::path& file);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// The experiments row for (name, size): created, or reused with its
  /// config and system info updated.
  std::int64_t begin_experiment(const std::string& name, const std::string& size, const std::string& config_json,
                                const SystemInfo& system);
  void finish_experiment(std::int64_t experiment_id);

  /// The configuration's id, when a row with this key exists.
  [[nodiscard]] std::optional<std::int64_t> find_configuration(std::int64_t experiment_id, const std::string& key);
  /// Inserts the row, or updates the existing one with the same key (its id kept).
  std::int64_t upsert_configuration(const ConfigurationRow& row);
  /// Seeds of the configuration's finished runs.
  [[nodiscard]] std::set<std::uint64_t> finished_seeds(std::int64_t configuration_id);

  /// Writes the run and its rows in one transaction; returns the run's id.
  std::int64_t write_run(const RunRecord& run);

  /// The experiments row for (name, size), when there is one.
  [[nodiscard]] std::optional<std::int64_t> find_experiment(const std::string& name, const std::string& size);
  /// Whether the experiment (name, size) exists with a finished_at.
  [[nodiscard]] bool experiment_finished(const std::string& name, const std::string& size);
  /// Replaces the experiment's stress decisions by `rows`, in one transaction.
  void replace_stress_decisions(std::int64_t experiment_id, const std::vector<StressDecisionRow>& rows);

  /// The schema as compiled in (schema.sql).
  [[nodiscard]] static const char* schema();

 private:
  void exec(const char* sql);
  void add_missing_columns();
  sqlite3* db_ = nullptr;
  std::filesystem::path file_;
};

/// Now as ISO 8601 UTC, e.g. "2026-12-14T20:15:03Z".
[[nodiscard]] std::string utc_now();

}  // namespace inertigrasp::bench
