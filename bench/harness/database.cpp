#include "database.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <sqlite3.h>

#include <chrono>
#include <ctime>
#include <stdexcept>
#include <utility>

namespace inertigrasp::bench {

extern const char* const kSchemaSql;  // harness_schema.cpp, generated from schema.sql

namespace {

/// A prepared statement with positional binding; finalised on destruction.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string("sqlite prepare: ") + sqlite3_errmsg(db) + " in: " + sql);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, std::int64_t v) { return check(sqlite3_bind_int64(stmt_, i, v)); }
  Statement& bind(int i, double v) { return check(sqlite3_bind_double(stmt_, i, v)); }
  Statement& bind(int i, const std::string& v) {
    return check(sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  Statement& bind_null(int i) { return check(sqlite3_bind_null(stmt_, i)); }
  template <typename T>
  Statement& bind(int i, const std::optional<T>& v) {
    if (!v) return bind_null(i);
    if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, int>) return bind(i, static_cast<std::int64_t>(*v));
    else return bind(i, *v);
  }

  /// true when a row is available, false when done.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(std::string("sqlite step: ") + sqlite3_errmsg(db_));
  }
  void run_and_reset() {
    (void)step();
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  [[nodiscard]] std::int64_t column_int(int i) const { return sqlite3_column_int64(stmt_, i); }

 private:
  Statement& check(int rc) {
    if (rc != SQLITE_OK) throw std::runtime_error(std::string("sqlite bind: ") + sqlite3_errmsg(db_));
    return *this;
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// Rolls back unless committed, so that an exception leaves no half-written run.
class Transaction {
 public:
  explicit Transaction(sqlite3* db) : db_(db) { exec("BEGIN IMMEDIATE"); }
  ~Transaction() {
    if (!committed_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  void commit() {
    exec("COMMIT");
    committed_ = true;
  }

 private:
  void exec(const char* sql) {
    char* message = nullptr;
    if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
      std::string text = message ? message : "unknown error";
      sqlite3_free(message);
      throw std::runtime_error(std::string("sqlite ") + sql + ": " + text);
    }
  }
  sqlite3* db_;
  bool committed_ = false;
};

}  // namespace

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

const char* Database::schema() { return kSchemaSql; }

Database::Database(const std::filesystem::path& file) : file_(file) {
  if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(file.string() + ": cannot open the database (" + message + ")");
  }
  sqlite3_busy_timeout(db_, 10000);
  try {
    exec(kSchemaSql);
    // A database of another schema: CREATE IF NOT EXISTS kept its tables.
    Statement check(db_, "SELECT count(*) FROM pragma_table_info('runs') WHERE name IN ('seed', 'configuration_id')");
    check.step();
    if (check.column_int(0) != 2) throw std::runtime_error("its runs table has another layout");
    add_missing_columns();
  } catch (const std::exception& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(file.string() + ": not an inertigrasp-bench database (" + e.what() + ")");
  }
}

Database::~Database() { sqlite3_close(db_); }

void Database::exec(const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    std::string text = message ? message : "unknown error";
    sqlite3_free(message);
    throw std::runtime_error("sqlite: " + text);
  }
}

std::int64_t Database::begin_experiment(const std::string& name, const std::string& size,
                                        const std::string& config_json, const SystemInfo& system) {
  Transaction transaction(db_);
  Statement upsert(db_,
                   "INSERT INTO experiments (name, size, config_json, host, cpu, cores, compiler, build_type, "
                   "git_commit, library_version, started_at) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11) "
                   "ON CONFLICT(name, size) DO UPDATE SET config_json = excluded.config_json, host = excluded.host, "
                   "cpu = excluded.cpu, cores = excluded.cores, compiler = excluded.compiler, "
                   "build_type = excluded.build_type, git_commit = excluded.git_commit, "
                   "library_version = excluded.library_version");
  upsert.bind(1, name).bind(2, size).bind(3, config_json).bind(4, system.host).bind(5, system.cpu);
  upsert.bind(6, static_cast<std::int64_t>(system.cores)).bind(7, system.compiler).bind(8, system.build_type);
  upsert.bind(9, system.git_commit).bind(10, system.library_version).bind(11, utc_now());
  upsert.run_and_reset();
  Statement select(db_, "SELECT id FROM experiments WHERE name = ?1 AND size = ?2");
  select.bind(1, name).bind(2, size);
  select.step();
  const std::int64_t id = select.column_int(0);
  transaction.commit();
  return id;
}

std::optional<std::int64_t> Database::find_experiment(const std::string& name, const std::string& size) {
  Statement select(db_, "SELECT id FROM experiments WHERE name = ?1 AND size = ?2");
  select.bind(1, name).bind(2, size);
  if (!select.step()) return std::nullopt;
  return select.column_int(0);
}

bool Database::experiment_finished(const std::string& name, const std::string& size) {
  Statement select(db_, "SELECT count(*) FROM experiments WHERE name = ?1 AND size = ?2 AND finished_at IS NOT NULL");
  select.bind(1, name).bind(2, size);
  select.step();
  return select.column_int(0) > 0;
}

void Database::replace_stress_decisions(std::int64_t experiment_id, const std::vector<StressDecisionRow>& rows) {
  Transaction transaction(db_);
  Statement clear(db_, "DELETE FROM stress_decisions WHERE experiment_id = ?1");
  clear.bind(1, experiment_id);
  clear.run_and_reset();
  Statement insert(db_,
                   "INSERT INTO stress_decisions (experiment_id, family, grasp, contacts, test, decision, known, margin, "
                   "seconds) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)");
  for (const StressDecisionRow& r : rows) {
    insert.bind(1, experiment_id).bind(2, r.family).bind(3, r.grasp).bind(4, static_cast<std::int64_t>(r.contacts));
    insert.bind(5, r.test).bind(6, r.decision).bind(7, r.known).bind(8, r.margin).bind(9, r.seconds);
    insert.run_and_reset();
  }
  transaction.commit();
}

void Database::finish_experiment(std::int64_t experiment_id) {
  Statement update(db_, "UPDATE experiments SET finished_at = ?1 WHERE id = ?2");
  update.bind(1, utc_now()).bind(2, experiment_id);
  update.run_and_reset();
}

std::optional<std::int64_t> Database::find_configuration(std::int64_t experiment_id, const std::string& key) {
  Statement select(db_, "SELECT id FROM configurations WHERE experiment_id = ?1 AND key = ?2");
  select.bind(1, experiment_id).bind(2, key);
  if (!select.step()) return std::nullopt;
  return select.column_int(0);
}

std::int64_t Database::upsert_configuration(const ConfigurationRow& r) {
  Transaction transaction(db_);
  Statement upsert(db_,
                   "INSERT INTO configurations (experiment_id, key, object_name, object_file, longest_side, "
                   "decimate_to, facets, gripper, generator, closure, metric, budget, stop_after, obstacle, refine, "
                   "params_json, status, skip_reason, preprocessing_seconds, subdivide) VALUES (?1, ?2, ?3, ?4, ?5, "
                   "?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20) "
                   "ON CONFLICT(experiment_id, key) DO UPDATE SET object_file = excluded.object_file, "
                   "facets = excluded.facets, status = excluded.status, skip_reason = excluded.skip_reason, "
                   "preprocessing_seconds = excluded.preprocessing_seconds, params_json = excluded.params_json");
  upsert.bind(1, r.experiment_id).bind(2, r.key).bind(3, r.object_name).bind(4, r.object_file);
  upsert.bind(5, r.longest_side).bind(6, r.decimate_to).bind(7, r.facets).bind(8, r.gripper).bind(9, r.generator);
  upsert.bind(10, r.closure).bind(11, r.metric).bind(12, r.budget).bind(13, r.stop_after).bind(14, r.obstacle);
  upsert.bind(15, r.refine).bind(16, r.params_json).bind(17, r.status).bind(18, r.skip_reason);
  upsert.bind(19, r.preprocessing_seconds).bind(20, static_cast<std::int64_t>(r.subdivide));
  upsert.run_and_reset();
  Statement select(db_, "SELECT id FROM configurations WHERE experiment_id = ?1 AND key = ?2");
  select.bind(1, r.experiment_id).bind(2, r.key);
  select.step();
  const std::int64_t id = select.column_int(0);
  transaction.commit();
  return id;
}

std::set<std::uint64_t> Database::finished_seeds(std::int64_t configuration_id) {
  std::set<std::uint64_t> seeds;
  Statement select(db_, "SELECT seed FROM runs WHERE configuration_id = ?1");
  select.bind(1, configuration_id);
  while (select.step()) seeds.insert(static_cast<std::uint64_t>(select.column_int(0)));
  return seeds;
}

void Database::add_missing_columns() {
  // Columns added to schema.sql after databases were written with it:
  // CREATE TABLE IF NOT EXISTS keeps an old table as it is, so a resumed
  // database gets them here (NULL in its earlier rows).
  static const char* const kAdded[][3] = {{"runs", "cpu_seconds", "REAL"}, {"runs", "load_average", "REAL"}};
  for (const auto& [table, column, type] : kAdded) {
    Statement present(db_, (std::string("SELECT count(*) FROM pragma_table_info('") + table + "') WHERE name = ?1").c_str());
    present.bind(1, std::string(column));
    present.step();
    if (present.column_int(0) == 0) exec((std::string("ALTER TABLE ") + table + " ADD COLUMN " + column + " " + type).c_str());
  }
}

std::int64_t Database::write_run(const RunRecord& run) {
  // The real-valued columns of RunRecord::seconds.
  static const char* const kRealColumns[] = {"total_seconds",   "planning_seconds",  "generate_seconds",
                                                "reachability_seconds", "collision_seconds", "closure_seconds",
                                                "quality_seconds", "refine_seconds",    "setup_seconds",
                                                "cpu_seconds",     "load_average"};
  static const char* const kCountColumns[] = {"candidates",          "generation_failures", "rejected_reachability",
                                              "rejected_collision",  "rejected_closure",    "rejected_quality",
                                              "force_closure_grasps", "refine_evaluations"};
  std::string columns = "configuration_id, seed, threads, status, error, first_force_closure_candidate, best_quality, "
                        "finished_at, host, git_commit, started_at, generation_failure_reasons";
  std::string values = "?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12";
  int next = 13;
  for (const char* c : kRealColumns) {
    columns += std::string(", ") + c;
    values += ", ?" + std::to_string(next++);
  }
  for (const char* c : kCountColumns) {
    columns += std::string(", ") + c;
    values += ", ?" + std::to_string(next++);
  }
  const std::string insert_run = "INSERT INTO runs (" + columns + ") VALUES (" + values + ")";

  Transaction transaction(db_);
  Statement insert(db_, insert_run.c_str());
  insert.bind(1, run.configuration_id).bind(2, static_cast<std::int64_t>(run.seed));
  insert.bind(3, static_cast<std::int64_t>(run.threads)).bind(4, run.status).bind(5, run.error);
  insert.bind(6, run.first_force_closure_candidate).bind(7, run.best_quality).bind(8, utc_now());
  insert.bind(9, run.host).bind(10, run.git_commit).bind(11, run.started_at).bind(12, run.generation_failure_reasons);
  int i = 13;
  for (const char* c : kRealColumns) {
    const auto it = run.seconds.find(c);
    if (it == run.seconds.end()) insert.bind_null(i++);
    else insert.bind(i++, it->second);
  }
  for (const char* c : kCountColumns) {
    const auto it = run.counts.find(c);
    if (it == run.counts.end()) insert.bind_null(i++);
    else insert.bind(i++, it->second);
  }
  insert.run_and_reset();
  const std::int64_t run_id = sqlite3_last_insert_rowid(db_);

  Statement candidate(db_,
                      "INSERT INTO candidates (run_id, idx, stage, reason, score, origin_axis, origin_tilt_x, "
                      "origin_tilt_y, origin_roll, origin_offset) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)");
  for (const CandidateRow& c : run.candidates) {
    candidate.bind(1, run_id).bind(2, c.idx).bind(3, c.stage);
    if (c.reason.empty()) candidate.bind_null(4);
    else candidate.bind(4, c.reason);
    candidate.bind(5, c.score).bind(6, c.origin_axis).bind(7, c.origin_tilt_x).bind(8, c.origin_tilt_y);
    candidate.bind(9, c.origin_roll).bind(10, c.origin_offset);
    candidate.run_and_reset();
  }
  Statement decision(db_,
                     "INSERT INTO closure_decisions (run_id, idx, test, decision, seconds, status) "
                     "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  for (const ClosureDecisionRow& d : run.closure_decisions) {
    decision.bind(1, run_id).bind(2, d.idx).bind(3, d.test).bind(4, d.decision).bind(5, d.seconds).bind(6, d.status);
    decision.run_and_reset();
  }
  Statement metric(db_, "INSERT INTO metric_values (run_id, idx, metric, value, seconds) VALUES (?1, ?2, ?3, ?4, ?5)");
  for (const MetricValueRow& m : run.metric_values) {
    metric.bind(1, run_id).bind(2, m.idx).bind(3, m.metric).bind(4, m.value).bind(5, m.seconds);
    metric.run_and_reset();
  }
  Statement refinement(db_,
                       "INSERT INTO refinements (run_id, idx, method, quality_before, quality_after, evaluations, "
                       "seconds, improved, infeasible, stop_reason) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)");
  for (const RefinementRow& r : run.refinements) {
    refinement.bind(1, run_id).bind(2, r.idx).bind(3, r.method).bind(4, r.quality_before).bind(5, r.quality_after);
    refinement.bind(6, static_cast<std::int64_t>(r.evaluations)).bind(7, r.seconds);
    refinement.bind(8, static_cast<std::int64_t>(r.improved)).bind(9, static_cast<std::int64_t>(r.infeasible));
    refinement.bind(10, r.stop_reason);
    refinement.run_and_reset();
  }
  Statement physics(db_,
                    "INSERT INTO physics (run_id, idx, success, status, slip_translation, slip_rotation, grip_force, "
                    "shake_acceleration, mass, sim_seconds, seconds) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)");
  for (const PhysicsRow& p : run.physics) {
    physics.bind(1, run_id).bind(2, p.idx).bind(3, static_cast<std::int64_t>(p.success)).bind(4, p.status);
    physics.bind(5, p.slip_translation).bind(6, p.slip_rotation).bind(7, p.grip_force);
    physics.bind(8, p.shake_acceleration).bind(9, p.mass).bind(10, p.sim_seconds).bind(11, p.seconds);
    physics.run_and_reset();
  }
  transaction.commit();
  return run_id;
}

}  // namespace inertigrasp::bench
