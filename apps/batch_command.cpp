// `inertigrasp batch MANIFEST --out DIR`: plans every object of a manifest
// (batch_manifest.hpp) or of one shard of it, one HDF5 file per object
// (hdf5_grasp_file.hpp), K objects at a time, each planned with one thread
// by default so that the files do not depend on K, and each in its own
// child process (batch_isolation.hpp; --in-process to not). Progress goes to
// stderr, one line per object; a summary table to stdout at the end. Exit
// status 0 when every object is planned or skipped, 1 when any failed,
// 2 for bad options or manifest.
#include "batch_isolation.hpp"
#include "batch_job.hpp"
#include "batch_manifest.hpp"
#include "cli_checks.hpp"
#include "commands.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

namespace inertigrasp::apps {
namespace {

struct BatchArgs {
  std::string manifest;
  std::string out_dir;
  std::string shard = "0/1";
  std::optional<std::size_t> only;
  std::size_t jobs = 1;
  bool list = false;
  bool in_process = false;
  std::string summary_json;
  BatchPlanSettings settings;
};

std::string best_text(const ObjectOutcome& o) {
  if (!o.best_quality) return "-";
  std::ostringstream s;
  s << std::setprecision(6) << *o.best_quality;
  return s.str();
}

template <class T>
std::string optional_text(const std::optional<T>& v) {
  return v ? std::to_string(*v) : "-";
}

/// The table the Dask driver (python/batch/dask_batch.py) prints too.
void print_summary(const std::vector<ObjectOutcome>& outcomes) {
  std::cout << std::left << std::setw(28) << "object" << std::right << std::setw(10) << "facets" << std::setw(10)
            << "grasps" << std::setw(14) << "quality" << std::setw(10) << "seconds" << "  status\n";
  std::size_t planned = 0, skipped = 0, failed = 0;
  for (const auto& o : outcomes) {
    std::ostringstream seconds;
    seconds << std::fixed << std::setprecision(2) << o.seconds;
    std::cout << std::left << std::setw(28) << o.name << std::right << std::setw(10) << optional_text(o.facets)
              << std::setw(10) << optional_text(o.grasps) << std::setw(14) << best_text(o) << std::setw(10)
              << seconds.str() << "  " << to_string(o.status) << "\n";
    planned += o.status == ObjectOutcome::Status::Planned;
    skipped += o.status == ObjectOutcome::Status::Skipped;
    failed += o.status == ObjectOutcome::Status::Failed;
  }
  std::cout << outcomes.size() << " objects: " << planned << " planned, " << skipped << " skipped (already done), "
            << failed << " failed\n";
  for (const auto& o : outcomes)
    if (o.status == ObjectOutcome::Status::Failed) std::cout << "failed " << o.name << ": " << o.error << "\n";
}

nlohmann::json to_json(const ObjectOutcome& o) {
  nlohmann::json row = {{"index", o.index}, {"name", o.name}, {"status", to_string(o.status)},
                        {"seconds", o.seconds}};
  row["facets"] = o.facets ? nlohmann::json(*o.facets) : nlohmann::json();
  row["grasps"] = o.grasps ? nlohmann::json(*o.grasps) : nlohmann::json();
  row["best_quality"] = o.best_quality ? nlohmann::json(*o.best_quality) : nlohmann::json();
  row["error"] = o.error;
  return row;
}

std::vector<ObjectOutcome> run_objects(const std::vector<ManifestEntry>& objects, const BatchArgs& a) {
  std::vector<ObjectOutcome> outcomes(objects.size());
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::mutex progress_mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < objects.size(); i = next++) {
      outcomes[i] = a.in_process ? run_object_job(objects[i], a.settings, a.out_dir)
                                 : run_object_job_isolated(objects[i], a.settings, a.out_dir);
      const ObjectOutcome& o = outcomes[i];
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++finished;
      std::ostringstream line;
      line << "batch: [" << finished << "/" << objects.size() << "] " << o.name << " " << to_string(o.status);
      if (o.status == ObjectOutcome::Status::Failed)
        line << ": " << o.error;
      else
        line << ": " << optional_text(o.grasps) << " grasps, best " << best_text(o) << std::fixed
             << std::setprecision(2) << ", " << o.seconds << " s";
      std::cerr << line.str() << std::endl;
    }
  };
  const std::size_t threads = std::min(a.jobs, objects.size());
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return outcomes;
}

int run_batch(BatchArgs& a) {
  const std::vector<ManifestEntry> manifest = read_manifest(a.manifest);
  const Shard shard = parse_shard(a.shard);
  std::vector<ManifestEntry> objects;
  if (a.only) {
    if (a.shard != "0/1") throw InputError("--only and --shard together (accepted: one of them)");
    if (*a.only >= manifest.size())
      throw InputError("--only " + std::to_string(*a.only) + " (accepted: 0 to " +
                       std::to_string(manifest.size() - 1) + ", the manifest's object indices)");
    objects.push_back(manifest[*a.only]);
  } else {
    for (const auto& e : manifest)
      if (shard.holds(e.index)) objects.push_back(e);
  }

  // Before --list too, so that a driver listing the objects first learns
  // about a bad option before it starts any job.
  validate_batch_settings(a.settings);
  if (a.list) {
    for (const auto& e : objects)
      std::cout << nlohmann::json{{"index", e.index}, {"name", e.name}, {"file", e.file}}.dump() << "\n";
    return 0;
  }
  if (a.out_dir.empty()) throw InputError("--out DIR is required (the folder of the per-object files)");
  std::error_code ec;
  std::filesystem::create_directories(a.out_dir, ec);
  if (!std::filesystem::is_directory(a.out_dir)) throw InputError("--out " + a.out_dir + ": cannot create the folder");

  std::cerr << "batch: " << objects.size() << " of " << manifest.size() << " objects"
            << (a.only ? " (--only " + std::to_string(*a.only) + ")" : " in shard " + a.shard) << ", " << a.jobs
            << " at a time, into " << a.out_dir << std::endl;
  const std::vector<ObjectOutcome> outcomes = run_objects(objects, a);

  print_summary(outcomes);
  if (!a.summary_json.empty()) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& o : outcomes) rows.push_back(to_json(o));
    std::ofstream out(a.summary_json);
    out << rows.dump(1) << "\n";
    if (!out) throw InputError(a.summary_json + ": cannot write the summary");
  }
  for (const auto& o : outcomes)
    if (o.status == ObjectOutcome::Status::Failed) return 1;
  return 0;
}

}  // namespace

CommandRun add_batch_command(CLI::App& app) {
  auto a = std::make_shared<BatchArgs>();
  BatchPlanSettings& s = a->settings;
  CLI::App* cmd = app.add_subcommand("batch", "Plan every object of a manifest into one HDF5 file per object");
  cmd->add_option("MANIFEST", a->manifest, "TSV or JSON-lines list of objects (docs/cli.md, 'batch')")
      ->required();
  cmd->add_option("--out", a->out_dir, "Folder of the per-object files <name>.h5 (created)");
  cmd->add_option("--shard", a->shard, "I/N: only the objects with index % N == I (0 <= I < N)");
  cmd->add_option("--only", a->only, "Only the object with this manifest index (0-based)");
  cmd->add_option("--jobs", a->jobs, "Objects planned at the same time")->check(CLI::Range(1, 1024));
  cmd->add_flag("--list", a->list, "Check the options, print the selected objects as JSON lines (index, name, file) and exit");
  cmd->add_flag("--in-process", a->in_process,
                "Plan in this process instead of one child process per object (a crash then ends the batch)");
  cmd->add_option("--summary-json", a->summary_json, "Also write the summary rows as a JSON list");
  add_plan_settings_options(*cmd, s);
  cmd->add_option("--threads-per-object", s.threads, "Planner threads per object (0: all)")
      ->check(integer_between(0, 1024));
  cmd->add_option("--simulate", s.simulate_grasps,
                  "Execute the best K grasps of each object in MuJoCo: grasps/qualities/physics_success "
                  "and grasps/physics/slip_* (0: none)")
      ->check(integer_between(0, 1000000));
  return [a] { return run_batch(*a); };
}

}  // namespace inertigrasp::apps
