// One object of `inertigrasp batch`: load it as the manifest says, plan with
// the batch's options, and write DIR/<name>.h5 (hdf5_grasp_file.hpp) through
// a temporary DIR/<name>.h5.partial renamed when complete, so an interrupted
// run never leaves a half file under the final name. An object whose
// <name>.h5 exists is skipped (resume); an object that fails (unreadable or
// unrepairable mesh, a planning error) writes DIR/<name>.error.txt, one line,
// and is retried by the next run (a success removes the error file).
#pragma once

#include "batch_manifest.hpp"
#include "plan_settings.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace inertigrasp::apps {

/// The planning options of a batch (the subset of `plan`'s that make sense
/// for a dataset: no obstacles, no pictures). Defaults as `plan`'s, except
/// `grasps` (0: keep every force-closure grasp).
struct BatchPlanSettings : PlanSettings {
  /// The best K grasps of each object executed in MuJoCo (--simulate K;
  /// 0: none), at the manifest's density or mass, else 1000 kg/m^3.
  std::size_t simulate_grasps = 0;
  BatchPlanSettings() {
    grasps = 0;   // a dataset keeps every force-closure grasp
    threads = 1;  // per object (--threads-per-object); results do not depend on it
  }
};

/// Checks every id and value once, before any object is planned, and
/// canonicalises metric aliases (InputError on anything unknown), so that a
/// bad option stops the batch instead of failing every object.
void validate_batch_settings(BatchPlanSettings& settings);

struct ObjectOutcome {
  enum class Status { Planned, Skipped, Failed };
  std::size_t index = 0;
  std::string name;
  Status status = Status::Failed;
  std::optional<std::uint64_t> facets, grasps;
  std::optional<double> best_quality;  ///< the ranking metric of the best grasp
  double seconds = 0.0;                ///< wall clock of this object (0 when skipped)
  std::string error;                   ///< why it failed
};

[[nodiscard]] const char* to_string(ObjectOutcome::Status status);

/// DIR/<name>.h5, DIR/<name>.error.txt.
[[nodiscard]] std::filesystem::path grasp_file_path(const std::filesystem::path& out_dir, const ManifestEntry& entry);
[[nodiscard]] std::filesystem::path error_file_path(const std::filesystem::path& out_dir, const ManifestEntry& entry);

/// Plans one object (or skips it when its file exists). Never throws for
/// a problem of the object: that is a Failed outcome with the message.
[[nodiscard]] ObjectOutcome run_object_job(const ManifestEntry& entry, const BatchPlanSettings& settings,
                                           const std::filesystem::path& out_dir);

}  // namespace inertigrasp::apps
