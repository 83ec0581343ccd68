// The planner end to end (planner/plan.hpp) on the seed paper's objects
// (../shared/meshes: horse_gatech.ply, the couch sofa_sh3d.obj, the doll-like
// mannequin_sh3d.obj, the spaceship-like gl117_fighter_gl-29.3ds, cube.off;
// longest side 0.12 m) and a 16k-triangle YCB mesh (the mustard bottle, at
// its own metric scale), with the paper's gripper, one thread, preprocessing
// and Planner setup excluded (built once per object, outside the timing):
// - TableI/<object>: the paper's Table I workload, stop when its number of
//   force-closure grasps is found (horse 17, couch 26, spaceship 21, doll
//   20, cube 30) with the inertia generator; counters: planning ms,
//   candidates, grasps found (fewer than asked when the sequence runs out).
// - TableI/<object>/late, Sequence/<object>/inertia-late: the same without
//   GeneratorOptions::early_link_rejection (on by default: a candidate stops
//   as soon as a placed finger's link hits the object; same grasps).
// - FirstGrasp/<object>: time to the first force-closure grasp.
// - Sequence/<object>/<generator>: the inertia generator's whole sequence
//   (3000 frames), or 20000 surface-random candidates; items per second =
//   complete candidate evaluations (generate, reachability, collide, close,
//   epsilon) per second on one core, and CPU microseconds per candidate per
//   stage.
// Objects absent from the shared folder are skipped with a message. On a
// loaded machine compare CPU time (the rates use it): one thread runs
// everything on the calling thread, and the stage counters are wall clock.
//
// Planner::plan() reuses the per-object preprocessing (rho, the quality
// ObjectContext, the GenerationSetup) of the previous call with the same
// options, so from the second iteration on the timings are planning only.
//
//   build/bench/plan_bench --benchmark_min_time=0.5
//   build/bench/plan_bench --benchmark_min_time=0.2
//       --benchmark_filter='TableI|FirstGrasp|Sequence/.*/inertia'   (the speed goals,
//       one command line)
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/plan.hpp>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace inertigrasp::planner {
namespace {

std::filesystem::path shared_dir() {
  if (const char* env = std::getenv("INERTIGRASP_SHARED_MESHES")) return env;
  return INERTIGRASP_SHARED_MESHES;
}

struct BenchObject {
  std::string label, file;
  double longest_side;  ///< 0: the file's own scale
  std::size_t table_grasps;
};

const std::vector<BenchObject> kObjects = {
    {"horse", "horse_gatech.ply", 0.12, 17},         {"couch", "sofa_sh3d.obj", 0.12, 26},
    {"spaceship", "gl117_fighter_gl-29.3ds", 0.12, 21}, {"doll", "mannequin_sh3d.obj", 0.12, 20},
    {"cube", "cube.off", 0.12, 30},
    // A 12 cm cube is wider than the paper gripper's 11 cm opening across
    // its faces (only tilted frames near edges fit); the paper does not give
    // its cube's size, so a 6 cm one too.
    {"cube_6cm", "cube.off", 0.06, 30},
    {"ycb_mustard_16k", "ycb_006_mustard_bottle_google16k.obj", 0.0, 20},
};

/// Planner per object label, built on first use (nullptr when absent or unusable).
const Planner* planner_for(const BenchObject& o, std::string* why) {
  static std::map<std::string, std::unique_ptr<Planner>> planners;
  static std::map<std::string, std::string> errors;
  if (auto it = planners.find(o.label); it != planners.end()) {
    if (!it->second && why) *why = errors[o.label];
    return it->second.get();
  }
  std::unique_ptr<Planner>& slot = planners[o.label];
  const auto path = shared_dir() / o.file;
  try {
    if (!std::filesystem::exists(path)) throw std::runtime_error(path.string() + " not found");
    geometry::GraspObjectOptions options;
    if (o.longest_side > 0) options.longest_side = o.longest_side;
    slot = std::make_unique<Planner>(geometry::GraspObject::load(path, options),
                                     builtin_gripper("two-finger-three-contact"), Environment{});
  } catch (const std::exception& e) {
    errors[o.label] = e.what();
  }
  if (!slot && why) *why = errors[o.label];
  return slot.get();
}

void report(benchmark::State& state, const PlanResult& r, double facets) {
  const PlanStats& s = r.stats;
  const double n = s.candidates > 0 ? static_cast<double>(s.candidates) : 1.0;
  state.counters["planning_ms"] = s.planning_seconds * 1e3;
  state.counters["candidates"] = static_cast<double>(s.candidates);
  state.counters["fc_grasps"] = static_cast<double>(s.force_closure_grasps);
  state.counters["best_quality"] = r.grasps.empty() ? 0.0 : r.grasps.front().score;
  state.counters["facets"] = facets;
  state.counters["us_generate"] = 1e6 * s.generate_seconds / n;
  state.counters["us_collision"] = 1e6 * s.collision_seconds / n;
  state.counters["us_closure"] = 1e6 * s.closure_seconds / n;
  state.counters["us_quality"] = 1e6 * s.quality_seconds / n;
}

void run(benchmark::State& state, const BenchObject& o, PlanOptions options) {
  std::string why;
  const Planner* planner = planner_for(o, &why);
  if (!planner) {
    state.SkipWithError(("skipped: " + why).c_str());
    return;
  }
  options.threads = 1;
  PlanResult last;
  std::uint64_t candidates = 0;
  for (auto _ : state) {
    last = planner->plan(options);
    candidates += last.stats.candidates;
    benchmark::DoNotOptimize(last.grasps.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(candidates));
  report(state, last, static_cast<double>(planner->object().mesh().num_triangles()));
}

void register_all() {
  for (const BenchObject& o : kObjects) {
    PlanOptions table;
    table.max_grasps = o.table_grasps;
    table.stop_when_found = true;
    benchmark::RegisterBenchmark(("TableI/" + o.label).c_str(), [o, table](benchmark::State& s) { run(s, o, table); })
        ->Unit(benchmark::kMillisecond);
    PlanOptions table_late = table;  // the same without the early link test (same grasps)
    table_late.generation.early_link_rejection = false;
    benchmark::RegisterBenchmark(("TableI/" + o.label + "/late").c_str(),
                                 [o, table_late](benchmark::State& s) { run(s, o, table_late); })
        ->Unit(benchmark::kMillisecond);
    PlanOptions first;
    first.max_grasps = 1;
    first.stop_when_found = true;
    benchmark::RegisterBenchmark(("FirstGrasp/" + o.label).c_str(),
                                 [o, first](benchmark::State& s) { run(s, o, first); })
        ->Unit(benchmark::kMillisecond);
    PlanOptions inertia;  // the whole sequence
    benchmark::RegisterBenchmark(("Sequence/" + o.label + "/inertia").c_str(),
                                 [o, inertia](benchmark::State& s) { run(s, o, inertia); })
        ->Unit(benchmark::kMillisecond);
    PlanOptions inertia_late;
    inertia_late.generation.early_link_rejection = false;
    benchmark::RegisterBenchmark(("Sequence/" + o.label + "/inertia-late").c_str(),
                                 [o, inertia_late](benchmark::State& s) { run(s, o, inertia_late); })
        ->Unit(benchmark::kMillisecond);
    PlanOptions random;
    random.generator = "surface-random";
    random.budget = 20000;
    benchmark::RegisterBenchmark(("Sequence/" + o.label + "/surface-random").c_str(),
                                 [o, random](benchmark::State& s) { run(s, o, random); })
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace
}  // namespace inertigrasp::planner

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  inertigrasp::planner::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
