// One object of a batch: load, plan, write atomically (batch_job.hpp).
#include "batch_job.hpp"

#include "hdf5_grasp_file.hpp"

#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/registry.hpp>
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/quality/quality_metric.hpp>
#include <inertigrasp/simulation/simulator.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <system_error>

#ifndef INERTIGRASP_VERSION
#define INERTIGRASP_VERSION "unknown"
#endif

namespace inertigrasp::apps {
namespace {

// The planner's own report metrics (plan.hpp), not registry ids.
bool planner_report_metric(const std::string& id) {
  return id == "clearance" || id == "robust-force-closure" || id == "robust-epsilon" || id == "robust-epsilon-q05";
}

std::string canonical_metric(const std::string& id) { return std::string(quality::quality_metric(id).id()); }

/// The options used, as root attributes of the grasp file. Only what makes
/// the result: no thread counts, paths or times.
std::vector<std::pair<std::string, Hdf5Scalar>> option_attributes(const BatchPlanSettings& s,
                                                                  const planner::Planner& planner,
                                                                  const planner::PlanResult& result) {
  using I = std::int64_t;
  std::string report;
  for (const auto& id : s.report_metrics) report += (report.empty() ? "" : ",") + id;
  std::vector<std::pair<std::string, Hdf5Scalar>> a = {
      {"format", std::string("inertigrasp-grasps")},
      {"format_version", I{1}},
      {"inertigrasp_version", std::string(INERTIGRASP_VERSION)},
      {"gripper", planner.gripper().name},
      {"gripper_kind", std::string(planner::to_string(planner.gripper().kind))},
      {"generator", result.generator},
      {"closure", result.closure},
      {"metric", result.metric},
      {"report_metrics", report},
      {"budget", static_cast<I>(s.budget)},
      {"max_grasps", static_cast<I>(s.grasps)},
      {"stop_when_found", I{s.stop_when_found ? 1 : 0}},
      {"early_link_rejection", I{s.late_collision ? 0 : 1}},
      {"seed", static_cast<I>(s.seed)},
      {"edges", I{result.conventions.cone.edges}},
      {"cone", std::string(wrench::to_string(result.conventions.cone.approximation))},
      {"rho", result.conventions.rho.value},
      {"rho_policy", std::string(wrench::to_string(result.conventions.rho.policy))},
      {"normals", std::string("inward")},
      {"frame", std::string("object (mesh file after scaling), metres")},
      {"refine", I{s.refine ? 1 : 0}},
  };
  if (s.mu) a.emplace_back("mu", *s.mu);
  if (s.table_height) a.emplace_back("table_height", *s.table_height);
  if (s.simulate_grasps > 0) a.emplace_back("simulate_grasps", static_cast<I>(s.simulate_grasps));
  if (s.refine) {
    a.emplace_back("refine_method", s.refine_method);
    a.emplace_back("refine_evaluations", I{s.refine_evaluations});
    a.emplace_back("refine_grasps", static_cast<I>(s.refine_grasps));
  }
  return a;
}

/// Text written to a temporary name then renamed, so readers never see half.
void write_text_atomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path partial = file.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw std::runtime_error(partial.string() + ": cannot write");
  }
  std::filesystem::rename(partial, file);
}

}  // namespace

void validate_batch_settings(BatchPlanSettings& s) {
  (void)planner::gripper_by_name_or_file(s.gripper);
  (void)find_or_throw(planner::grasp_generators(), s.generator, "generator");
  if (!s.closure.empty()) (void)closure::force_closure_test(s.closure);
  s.metric = canonical_metric(s.metric);
  for (auto& id : s.report_metrics)
    if (!planner_report_metric(id)) id = canonical_metric(id);
  if (s.threads < 0) throw InputError("--threads-per-object must be >= 0");
  if (s.table_height && !std::isfinite(*s.table_height)) throw InputError("--table-height must be finite");
  const planner::PlanOptions o = to_plan_options(s);  // --rho and --refine-method
  wrench::validate(o.cone);
  if (o.refine.enabled) planner::validate(o.refine);
}

const char* to_string(ObjectOutcome::Status status) {
  switch (status) {
    case ObjectOutcome::Status::Planned: return "planned";
    case ObjectOutcome::Status::Skipped: return "skipped";
    case ObjectOutcome::Status::Failed: return "failed";
  }
  return "?";
}

std::filesystem::path grasp_file_path(const std::filesystem::path& out_dir, const ManifestEntry& entry) {
  return out_dir / (entry.name + ".h5");
}

std::filesystem::path error_file_path(const std::filesystem::path& out_dir, const ManifestEntry& entry) {
  return out_dir / (entry.name + ".error.txt");
}

ObjectOutcome run_object_job(const ManifestEntry& entry, const BatchPlanSettings& settings,
                             const std::filesystem::path& out_dir) {
  ObjectOutcome outcome;
  outcome.index = entry.index;
  outcome.name = entry.name;
  const std::filesystem::path final_file = grasp_file_path(out_dir, entry);
  const std::filesystem::path error_file = error_file_path(out_dir, entry);

  std::error_code ec;
  if (std::filesystem::exists(final_file, ec)) {
    outcome.status = ObjectOutcome::Status::Skipped;
    // The file is authoritative: an error file beside it is stale (a process
    // killed between the rename and its report).
    std::filesystem::remove(error_file, ec);
    try {
      const Hdf5GraspFileSummary done = read_grasp_file_summary(final_file);
      outcome.facets = done.facets;
      outcome.grasps = done.grasps;
      if (done.grasps > 0) outcome.best_quality = done.best_quality;
    } catch (const std::exception& e) {
      // A file under the final name is complete by construction (rename);
      // one that does not read was put there by something else.
      outcome.status = ObjectOutcome::Status::Failed;
      outcome.error = std::string(e.what()) + " (remove it to plan the object again)";
    }
    return outcome;
  }

  const auto start = std::chrono::steady_clock::now();
  try {
    geometry::GraspObjectOptions object_options;
    object_options.import.scale = entry.scale.value_or(1.0);
    object_options.longest_side = entry.longest_side;
    object_options.mass.mass = entry.mass;
    object_options.mass.density = entry.density;
    const auto object = geometry::GraspObject::load(entry.path, object_options);
    outcome.facets = object->mesh().num_triangles();

    planner::Environment environment;
    environment.table_height = settings.table_height;
    const planner::Planner planner(object, planner::gripper_by_name_or_file(settings.gripper), environment);
    const planner::PlanResult result = planner.plan(to_plan_options(settings));
    outcome.grasps = result.grasps.size();
    if (!result.grasps.empty()) outcome.best_quality = result.grasps.front().score;

    GraspFileMetadata metadata;
    metadata.name = entry.name;
    metadata.file = entry.file;
    metadata.attributes = option_attributes(settings, planner, result);
    metadata.report_metrics = settings.report_metrics;
    if (settings.simulate_grasps > 0 && !result.grasps.empty()) {
      simulation::ObjectPhysicsOptions physics;
      physics.density = entry.density;
      physics.mass = entry.mass;
      const simulation::Simulator simulator(simulation::PreparedObject::prepare(*object, physics), planner.gripper(),
                                            {});
      std::vector<planner::Grasp> grasps;
      for (std::size_t i = 0; i < result.grasps.size() && i < settings.simulate_grasps; ++i)
        grasps.push_back(result.grasps[i].grasp);
      for (const simulation::Trial& t : simulator.run(grasps, settings.threads))
        metadata.physics.push_back({t.success, t.slip_translation, t.slip_rotation});
    }
    const std::filesystem::path partial = final_file.string() + ".partial";
    write_grasp_file(partial, planner, result, metadata);
    std::filesystem::rename(partial, final_file);
    std::filesystem::remove(error_file, ec);
    outcome.status = ObjectOutcome::Status::Planned;
  } catch (const std::exception& e) {
    outcome.status = ObjectOutcome::Status::Failed;
    outcome.error = e.what();
    try {
      write_text_atomically(error_file, entry.file + ": " + outcome.error + "\n");
    } catch (const std::exception& write_error) {
      outcome.error += std::string("; and the error file could not be written: ") + write_error.what();
    }
  }
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace inertigrasp::apps
