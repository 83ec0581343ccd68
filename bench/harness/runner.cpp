#include "runner.hpp"

#include "obstacles.hpp"
#include "prepared_object.hpp"
#include "system_info.hpp"

#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/generator_options_json.hpp>
#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/quality/object_context.hpp>
#include <inertigrasp/quality/quality_metric.hpp>
#include <inertigrasp/simulation/simulator.hpp>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <string_view>

namespace inertigrasp::bench {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

double seconds_of(Clock::duration d) {
  return static_cast<double>(std::chrono::duration_cast<std::chrono::nanoseconds>(d).count()) * 1e-9;
}

planner::GeneratorOptions generator_options(const json& j, std::uint64_t seed) {
  planner::GeneratorOptions base;
  base.seed = seed;
  // A comparison of generators records why each candidate failed: every
  // candidate gets its full contact search before the collision test (the
  // early link test only exists for the inertia generator, and would move
  // some of its failures to "collision"). A config may turn it back on.
  base.early_link_rejection = false;
  return planner::generator_options_from_json(j.dump(), "generator_options", base);
}

bool simulates_reached(const Configuration& c) {
  return c.simulate && c.simulate->select == SimulateSpec::Select::Reached;
}

/// The candidates of `result` that reached the closure stage (their grasp
/// recorded), in index order.
std::vector<const planner::CandidateRecord*> reached_candidates(const planner::PlanResult& result) {
  std::vector<const planner::CandidateRecord*> reached;
  for (const planner::CandidateRecord& r : result.candidates)
    if (r.grasp) reached.push_back(&r);
  return reached;
}

planner::PlanOptions plan_options(const Configuration& c, std::uint64_t seed, int threads) {
  planner::PlanOptions o;
  o.generator = c.generator;
  o.generation = generator_options(c.generator_options, seed);
  o.budget = c.budget;
  o.closure = c.closure;
  o.metric = c.metric;
  if (c.stop_after) {
    o.max_grasps = *c.stop_after;
    o.stop_when_found = true;
  }
  if (c.refine) {
    o.refine.enabled = true;
    o.refine.method = planner::parse_refine_method(c.refine->method);
    o.refine.max_evaluations = c.refine->evaluations;
    o.refine.grasps = c.refine->grasps;
  }
  o.threads = threads;
  o.record_candidates = true;
  o.record_candidate_grasps = !c.compare_closures.empty() || !c.compare_metrics.empty() || simulates_reached(c);
  return o;
}

/// A one-line description of the configuration for progress messages.
std::string describe(const Configuration& c) {
  std::ostringstream s;
  s << c.object.name;
  if (c.object.decimate_to) s << "/" << *c.object.decimate_to;
  if (c.object.subdivide > 0) s << "x4^" << c.object.subdivide << (c.object.flat_subdivision ? " flat" : "");
  s << " " << c.gripper << " " << c.generator << " " << c.closure << " " << c.metric
    << " budget=" << c.budget;
  if (c.stop_after) s << " stop=" << *c.stop_after;
  if (c.obstacle) s << " obstacle=" << c.obstacle->name;
  if (c.refine) s << " refine=" << c.refine->method;
  if (!c.generator_options_name.empty()) s << " options=" << c.generator_options_name;
  return s.str();
}

void record_plan(const planner::PlanResult& result, RunRecord& run) {
  const planner::PlanStats& s = result.stats;
  run.seconds["planning_seconds"] = s.planning_seconds;
  run.seconds["generate_seconds"] = s.generate_seconds;
  run.seconds["reachability_seconds"] = s.reachability_seconds;
  run.seconds["collision_seconds"] = s.collision_seconds;
  run.seconds["closure_seconds"] = s.closure_seconds;
  run.seconds["quality_seconds"] = s.quality_seconds;
  run.seconds["refine_seconds"] = s.refine_seconds;
  run.seconds["setup_seconds"] = s.setup_seconds;
  run.seconds["total_seconds"] = s.setup_seconds + s.planning_seconds;
  auto count = [&](const char* column, std::uint64_t v) { run.counts[column] = static_cast<std::int64_t>(v); };
  count("candidates", s.candidates);
  count("generation_failures", s.generation_failures);
  count("rejected_reachability", s.rejected_reachability);
  count("rejected_collision", s.rejected_collision);
  count("rejected_closure", s.rejected_closure);
  count("rejected_quality", s.rejected_quality);
  count("force_closure_grasps", s.force_closure_grasps);
  count("refine_evaluations", s.refine_evaluations);
  if (s.first_force_closure_candidate)
    run.first_force_closure_candidate = static_cast<std::int64_t>(*s.first_force_closure_candidate);
  if (!result.grasps.empty()) run.best_quality = result.grasps.front().score;
  json reasons = json::object();
  for (const auto& [reason, n] : s.generation_failure_reasons) reasons[reason] = n;
  run.generation_failure_reasons = reasons.dump();

  run.candidates.reserve(result.candidates.size());
  for (const planner::CandidateRecord& r : result.candidates) {
    CandidateRow row;
    row.idx = static_cast<std::int64_t>(r.index);
    row.stage = planner::to_string(r.stage);
    row.reason = r.reason;
    row.score = r.score;
    if (r.origin) {
      if (r.origin->axis >= 0) row.origin_axis = r.origin->axis;
      row.origin_tilt_x = r.origin->tilt_x;
      row.origin_tilt_y = r.origin->tilt_y;
      row.origin_roll = r.origin->roll;
      row.origin_offset = r.origin->offset;
    }
    run.candidates.push_back(std::move(row));
  }
  for (const planner::PlannedGrasp& g : result.grasps) {
    if (!g.refinement) continue;
    const planner::RefinementReport& r = *g.refinement;
    run.refinements.push_back({static_cast<std::int64_t>(g.candidate), planner::to_string(r.method), r.quality_before,
                               r.quality_after, r.evaluations, r.infeasible, r.seconds, r.improved, r.stop_reason});
  }
}

/// The planner's robust estimates (robust_quality.hpp) as metric rows; one
/// estimate gives all three, each row carrying its whole time.
class RobustRows {
 public:
  RobustRows(const Configuration& c, const geometry::GraspObject& object, const planner::Planner& planner,
             const planner::PlanResult& result, const quality::QualityOptions& quality_options)
      : quality_options_(quality_options) {
    for (const std::string& id : c.compare_metrics)
      if (std::find(planner::robust_metric_ids.begin(), planner::robust_metric_ids.end(), id) !=
          planner::robust_metric_ids.end())
        ids_.push_back(id);
    if (ids_.empty()) return;
    setup_.emplace(object, planner.gripper(), result.generation);
    test_ = &closure::force_closure_test(c.closure);
    epsilon_ = &quality::quality_metric("epsilon-l1/fast");
  }
  /// The rows of the ids `within_limit` accepts, from one estimate (none
  /// when it accepts none).
  template <class WithinLimit>
  void append(const planner::CandidateRecord& r, WithinLimit within_limit, std::vector<MetricValueRow>& rows) const {
    std::vector<std::string> ids;
    for (const std::string& id : ids_)
      if (within_limit(id)) ids.push_back(id);
    if (ids.empty()) return;
    const planner::RobustQuality q = planner::robust_quality(*setup_, *r.grasp, *test_, *epsilon_,
                                                             quality_options_.conventions, quality_options_.object,
                                                             options_, r.index);
    for (const std::string& id : ids) {
      const double value = id == planner::robust_force_closure_id ? q.force_closure_probability
                           : id == planner::robust_epsilon_id     ? q.expected_epsilon
                                                                  : q.epsilon_q05;
      rows.push_back({static_cast<std::int64_t>(r.index), id, value, q.seconds});
    }
  }

 private:
  std::vector<std::string> ids_;
  std::optional<planner::GenerationSetup> setup_;
  const closure::ForceClosureTest* test_ = nullptr;
  const quality::QualityMetric* epsilon_ = nullptr;
  quality::QualityOptions quality_options_;
  planner::RobustOptions options_;  // the defaults, as recorded in Configuration::parameters()
};

/// Every compare_closures test on each candidate that reached the closure
/// stage; every compare_metrics metric on each accepted one and, with
/// simulate.select "reached", on each candidate that will be simulated;
/// results in candidate order whatever the thread count.
void record_comparisons(const Configuration& c, const geometry::GraspObject& object, const planner::Planner& planner,
                        const planner::PlanResult& result, tbb::task_arena& arena, RunRecord& run) {
  if (c.compare_closures.empty() && c.compare_metrics.empty()) return;
  const std::vector<const planner::CandidateRecord*> reached = reached_candidates(result);

  std::vector<const closure::ForceClosureTest*> tests;
  for (const std::string& id : c.compare_closures) tests.push_back(closure::find_force_closure_test(id));
  std::vector<const quality::QualityMetric*> metrics;
  for (const std::string& id : c.compare_metrics)
    if (const quality::QualityMetric* m = quality::find_quality_metric(id)) metrics.push_back(m);
  auto limit_of = [&](std::string_view id) {
    const auto it = c.compare_limits.find(std::string(id));
    return it == c.compare_limits.end() ? std::numeric_limits<std::uint64_t>::max() : it->second;
  };
  // Which reached candidates the metrics see, and the ordinal of each among
  // them (for the metrics' limits), fixed before the parallel loop so that
  // the limited evaluations are the first ones in index order for any
  // thread count.
  const std::uint64_t simulated = simulates_reached(c) ? c.simulate->grasps : 0;
  constexpr std::uint64_t kNotScored = std::numeric_limits<std::uint64_t>::max();
  std::vector<std::uint64_t> metric_ordinal(reached.size(), kNotScored);
  for (std::uint64_t i = 0, n = 0; i < reached.size(); ++i)
    if (reached[i]->stage == planner::CandidateStage::Accepted || i < simulated) metric_ordinal[i] = n++;

  closure::ClosureOptions closure_options;
  closure_options.conventions = result.conventions;
  std::optional<quality::ObjectContext> context;
  if (!c.compare_metrics.empty()) context = quality::make_object_context(object, result.conventions);
  const quality::QualityOptions quality_options{result.conventions, context ? &*context : nullptr};
  const RobustRows robust(c, object, planner, result, quality_options);

  std::vector<std::vector<ClosureDecisionRow>> decisions(reached.size());
  std::vector<std::vector<MetricValueRow>> values(reached.size());
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, reached.size(), [&](std::size_t i) {
      const planner::CandidateRecord& r = *reached[i];
      const auto idx = static_cast<std::int64_t>(r.index);
      for (const closure::ForceClosureTest* test : tests) {
        if (i >= limit_of(test->id())) continue;
        const auto start = Clock::now();
        const closure::ClosureResult closed = test->test(r.grasp->contacts, closure_options);
        const double seconds = seconds_of(Clock::now() - start);
        std::optional<bool> decision;
        if (closed.status == closure::ClosureStatus::Decided) decision = closed.force_closure;
        decisions[i].push_back({idx, std::string(test->id()), decision, seconds, closure::to_string(closed.status)});
      }
      if (metric_ordinal[i] == kNotScored) return;
      for (const quality::QualityMetric* metric : metrics) {
        if (metric_ordinal[i] >= limit_of(metric->id())) continue;
        const auto start = Clock::now();
        const quality::QualityResult q = metric->evaluate(r.grasp->contacts, quality_options);
        const double seconds = seconds_of(Clock::now() - start);
        values[i].push_back({idx, std::string(metric->id()), q.decided() ? std::optional<double>(q.value) : std::nullopt,
                             seconds});
      }
      robust.append(r, [&](const std::string& id) { return metric_ordinal[i] < limit_of(id); }, values[i]);
    });
  });
  for (auto& d : decisions) run.closure_decisions.insert(run.closure_decisions.end(), d.begin(), d.end());
  for (auto& v : values) run.metric_values.insert(run.metric_values.end(), v.begin(), v.end());
}

/// c.simulate->grasps grasps of the run executed in MuJoCo: the best ones
/// in rank order, or the first reached candidates in index order;
/// `physical` is the object's decomposition and mass at the configured
/// density, prepared on first use and kept for the object.
void record_physics(const Configuration& c, const geometry::GraspObject& object, const planner::Planner& planner,
                    const planner::PlanResult& result, int threads,
                    std::shared_ptr<const simulation::PreparedObject>& physical, RunRecord& run) {
  if (!c.simulate) return;
  std::vector<planner::Grasp> grasps;
  std::vector<std::uint64_t> indices;
  if (simulates_reached(c)) {
    for (const planner::CandidateRecord* r : reached_candidates(result)) {
      if (grasps.size() == c.simulate->grasps) break;
      grasps.push_back(*r->grasp);
      indices.push_back(r->index);
    }
  } else {
    for (std::size_t i = 0; i < result.grasps.size() && i < c.simulate->grasps; ++i) {
      grasps.push_back(result.grasps[i].grasp);
      indices.push_back(result.grasps[i].candidate);
    }
  }
  if (grasps.empty()) return;
  if (!physical) {
    simulation::ObjectPhysicsOptions physics;
    physics.density = c.simulate->density;
    physics.mass = c.simulate->mass;
    physical = simulation::PreparedObject::prepare(object, physics);
  }
  const simulation::Simulator simulator(physical, planner.gripper(), {});
  const std::vector<simulation::Trial> trials = simulator.run(grasps, threads);
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const simulation::Trial& t = trials[i];
    run.physics.push_back({static_cast<std::int64_t>(indices[i]), t.success, simulation::to_string(t.status),
                           t.slip_translation, t.slip_rotation, t.grip_force, t.shake_acceleration, t.mass,
                           t.sim_seconds, t.seconds});
  }
}

/// Built once per (object, gripper, obstacle) and reused over seeds and
/// the other parameters.
struct PlannerSlot {
  std::string key;
  std::unique_ptr<planner::Planner> planner;
  std::optional<std::string> problem;
};

}  // namespace

RunnerSummary run_experiment(const Experiment& experiment, Database& database, const RunnerOptions& options) {
  RunnerSummary summary;
  const SystemInfo system = system_info();
  // A finished experiment's row is left as it is unless this run adds
  // runs to it: its stamps, config, system and commit stay those of the
  // binary that wrote its runs, not of a rerun that found nothing to do.
  const bool finished_before = database.experiment_finished(experiment.name, experiment.size);
  const auto begin = [&] {
    return database.begin_experiment(experiment.name, experiment.size, experiment.effective_config.dump(), system);
  };
  const std::int64_t experiment_id =
      finished_before ? *database.find_experiment(experiment.name, experiment.size) : begin();
  const std::string tag = "[" + experiment.name + "/" + experiment.size + "]";
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);

  std::string object_key;
  PreparedObject prepared;
  // The simulated object, per object and physics setting (decomposed once).
  std::shared_ptr<const simulation::PreparedObject> physical;
  PlannerSlot slot;
  const std::size_t total = experiment.configurations.size();
  for (std::size_t ci = 0; ci < total; ++ci) {
    const Configuration& c = experiment.configurations[ci];
    const json parameters = c.parameters();
    const std::string key = parameters.dump();
    const std::string progress = tag + " (" + std::to_string(ci + 1) + "/" + std::to_string(total) + ") " + describe(c);

    std::set<std::uint64_t> done;
    if (const auto id = database.find_configuration(experiment_id, key)) done = database.finished_seeds(*id);
    std::vector<std::uint64_t> todo;
    for (std::uint64_t seed : experiment.seeds)
      if (!done.contains(seed)) todo.push_back(seed);
    summary.runs_skipped += experiment.seeds.size() - todo.size();
    if (todo.empty()) {
      std::cerr << progress << ": all " << experiment.seeds.size() << " seeds already in the database\n";
      continue;
    }
    if (options.max_runs && summary.runs_written >= *options.max_runs) {
      summary.stopped_early = true;
      break;
    }

    const std::string this_object = parameters["object"].dump();
    if (this_object != object_key) {
      slot = PlannerSlot{};
      prepared = prepare_object(c.object);
      physical.reset();
      object_key = this_object;
    }
    ConfigurationRow row;
    row.experiment_id = experiment_id;
    row.key = key;
    row.object_name = c.object.name;
    row.object_file = c.object.file.string();
    row.longest_side = c.object.longest_side;
    if (c.object.decimate_to) row.decimate_to = static_cast<std::int64_t>(*c.object.decimate_to);
    row.subdivide = c.object.subdivide;
    row.gripper = c.gripper;
    row.generator = c.generator;
    row.closure = c.closure;
    row.metric = c.metric;
    row.budget = static_cast<std::int64_t>(c.budget);
    if (c.stop_after) row.stop_after = static_cast<std::int64_t>(*c.stop_after);
    if (c.obstacle) row.obstacle = c.obstacle->name;
    if (c.refine) row.refine = c.refine->method;
    row.params_json = key;
    if (prepared.skip_reason) {
      row.status = "skipped";
      row.skip_reason = prepared.skip_reason;
      (void)database.upsert_configuration(row);
      ++summary.configurations_skipped;
      std::cerr << progress << ": SKIPPED: " << *prepared.skip_reason << "\n";
      continue;
    }
    row.status = "ok";
    row.facets = static_cast<std::int64_t>(prepared.facets);
    row.preprocessing_seconds = prepared.preprocessing_seconds;
    const std::int64_t configuration_id = database.upsert_configuration(row);

    // A random-box environment is drawn from the run's seed: one planner per seed.
    const bool per_seed = c.obstacle && c.obstacle->kind == "random-box";
    const std::string planner_key = this_object + c.gripper + parameters["obstacle"].dump();
    auto use_planner = [&](std::uint64_t seed) {
      const std::string key = per_seed ? planner_key + "#" + std::to_string(seed) : planner_key;
      if (slot.key == key) return;
      slot = PlannerSlot{};
      slot.key = key;
      try {
        const planner::GripperDescription gripper = planner::gripper_by_name_or_file(c.gripper);
        ObstacleEnvironment env = make_environment(c.obstacle, prepared.object, gripper, seed);
        if (env.problem) slot.problem = env.problem;
        else slot.planner = std::make_unique<planner::Planner>(prepared.object, gripper, std::move(env.environment));
      } catch (const std::exception& e) {
        slot.problem = e.what();
      }
    };
    for (const std::uint64_t seed : todo) {
      if (options.max_runs && summary.runs_written >= *options.max_runs) {
        summary.stopped_early = true;
        break;
      }
      use_planner(seed);
      const std::string started_at = utc_now();
      auto fresh_run = [&] {
        RunRecord r;
        r.configuration_id = configuration_id;
        r.seed = seed;
        r.threads = options.threads;
        r.host = system.host;
        r.git_commit = system.git_commit;
        r.started_at = started_at;
        return r;
      };
      RunRecord run = fresh_run();
      std::string outcome;
      if (slot.problem) {
        run.status = "error";
        run.error = *slot.problem;
      } else {
        try {
          if (const auto load = load_average()) run.seconds["load_average"] = *load;
          const double cpu_start = process_cpu_seconds();
          const planner::PlanResult result = slot.planner->plan(plan_options(c, seed, options.threads));
          const double cpu_seconds = process_cpu_seconds() - cpu_start;
          record_plan(result, run);
          run.seconds["cpu_seconds"] = cpu_seconds;
          record_comparisons(c, *prepared.object, *slot.planner, result, arena, run);
          record_physics(c, *prepared.object, *slot.planner, result, options.threads, physical, run);
          std::ostringstream s;
          s << result.stats.candidates << " candidates, " << result.stats.force_closure_grasps << " FC";
          if (run.best_quality) s << ", best " << *run.best_quality;
          s << ", " << run.seconds["total_seconds"] << " s";
          outcome = s.str();
        } catch (const std::exception& e) {
          run = fresh_run();  // nothing half-recorded
          run.status = "error";
          run.error = e.what();
        }
      }
      if (run.status == "error") {
        ++summary.runs_failed;
        outcome = "ERROR: " + run.error.value_or("");
      }
      (void)database.write_run(run);
      ++summary.runs_written;
      std::cerr << progress << " seed=" << seed << ": " << outcome << "\n";
    }
    if (summary.stopped_early) break;
  }
  if (finished_before && summary.runs_written > 0) (void)begin();  // the binary that added runs
  if (!summary.stopped_early && (summary.runs_written > 0 || !finished_before))
    database.finish_experiment(experiment_id);
  return summary;
}

}  // namespace inertigrasp::bench
