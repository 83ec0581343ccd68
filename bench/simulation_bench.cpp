// Simulated grasp trials (simulation/simulator.hpp): trials per second of
// the default protocol on shared YCB objects scaled to 12 cm, with the
// planner's best grasps for the paper's gripper and the parallel jaw; the
// cost of compiling the MuJoCo scene; and the convex decomposition with
// its piece count and Hausdorff distance per object. One thread; items per
// second = trials per second. Objects missing from ../shared/meshes skip.
//
//   build/bench/simulation_bench --benchmark_min_time=1
//   build/bench/simulation_bench --benchmark_filter=Decompose
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/simulation/simulator.hpp>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace inertigrasp::simulation {
namespace {

constexpr double kSize = 0.12;       // longest side, m
constexpr std::size_t kGrasps = 10;  // planned grasps a trial benchmark cycles through

std::shared_ptr<const geometry::GraspObject> shared_object(const std::string& name) {
  const auto path = std::filesystem::path(INERTIGRASP_SHARED_MESHES) / name;
  if (!std::filesystem::exists(path)) return nullptr;
  geometry::GraspObjectOptions options;
  options.longest_side = kSize;
  return geometry::GraspObject::load(path, options);
}

/// An object, prepared once per process, with the planner's best grasps
/// for one gripper.
struct Workload {
  std::shared_ptr<const PreparedObject> prepared;
  planner::GripperDescription gripper;
  std::vector<planner::Grasp> grasps;
};

const Workload* workload(const std::string& mesh, const std::string& gripper_name) {
  static std::map<std::string, std::shared_ptr<const PreparedObject>> prepared;
  static std::map<std::pair<std::string, std::string>, std::unique_ptr<Workload>> workloads;
  auto& slot = workloads[{mesh, gripper_name}];
  if (slot) return slot.get();
  const auto object = shared_object(mesh);
  if (!object) return nullptr;
  auto& p = prepared[mesh];
  if (!p) p = PreparedObject::prepare(*object);
  auto w = std::make_unique<Workload>();
  w->prepared = p;
  w->gripper = planner::builtin_gripper(gripper_name);
  planner::PlanOptions options;
  options.max_grasps = kGrasps;
  options.threads = 1;
  for (const auto& g : planner::plan(object, w->gripper, {}, options).grasps) w->grasps.push_back(g.grasp);
  if (w->grasps.empty()) return nullptr;
  slot = std::move(w);
  return slot.get();
}

void trials(benchmark::State& state, const std::string& mesh, const std::string& gripper) {
  const Workload* w = workload(mesh, gripper);
  if (!w) {
    state.SkipWithError(("no " + mesh + " in the shared meshes, or no grasp planned").c_str());
    return;
  }
  const Simulator simulator(w->prepared, w->gripper);
  Workspace workspace;
  std::size_t next = 0, held = 0, steps = 0, count = 0;
  double pairs = 0.0;
  for (auto _ : state) {
    const Trial trial = simulator.run(w->grasps[next], workspace);
    next = (next + 1) % w->grasps.size();
    held += trial.success ? 1 : 0;
    steps += static_cast<std::size_t>(trial.steps);
    pairs += trial.pairs_per_step;
    ++count;
    benchmark::DoNotOptimize(trial.slip_translation);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(count));
  state.counters["pieces"] = static_cast<double>(w->prepared->decomposition().pieces.size());
  state.counters["held"] = static_cast<double>(held) / static_cast<double>(count);
  state.counters["steps"] = static_cast<double>(steps) / static_cast<double>(count);
  state.counters["pairs"] = pairs / static_cast<double>(count);
  // Steps per second; 1e6 / this = microseconds per step.
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

void compile(benchmark::State& state, const std::string& mesh) {
  const Workload* w = workload(mesh, "two-finger-three-contact");
  if (!w) {
    state.SkipWithError(("no " + mesh + " in the shared meshes").c_str());
    return;
  }
  for (auto _ : state) {
    const Simulator simulator(w->prepared, w->gripper);
    benchmark::DoNotOptimize(simulator.model_error().size());
  }
}

void decompose_object(benchmark::State& state, const std::string& mesh) {
  const auto object = shared_object(mesh);
  if (!object) {
    state.SkipWithError(("no " + mesh + " in the shared meshes").c_str());
    return;
  }
  ObjectPhysicsOptions options;
  options.measure_hausdorff = false;
  std::shared_ptr<const PreparedObject> prepared;
  for (auto _ : state) prepared = PreparedObject::prepare(*object, options);
  const HausdorffResult h = hausdorff_distance(object->mesh(), prepared->decomposition().pieces);
  state.counters["pieces"] = static_cast<double>(prepared->decomposition().pieces.size());
  state.counters["splits"] = static_cast<double>(prepared->decomposition().splits);
  state.counters["hausdorff_mm"] = h.upper * 1e3;
  state.counters["uncovered_mm"] = h.uncovered.upper * 1e3;
  state.counters["excess_mm"] = h.excess.upper * 1e3;
  state.counters["hausdorff_pct"] = 100.0 * h.upper / prepared->size();
  state.counters["hausdorff_s"] = h.seconds;
}

const std::vector<std::string> kTrialMeshes = {"ycb_006_mustard_bottle_google16k.obj",
                                                "ycb_035_power_drill_google16k.obj"};
const std::vector<std::string> kDecomposedMeshes = {
    "ycb_003_cracker_box_google16k.obj", "ycb_005_tomato_soup_can_google16k.obj",
    "ycb_006_mustard_bottle_google16k.obj", "ycb_011_banana_google16k.obj",
    "ycb_019_pitcher_base_google16k.obj", "ycb_025_mug_google16k.obj",
    "ycb_035_power_drill_google16k.obj",   "ycb_037_scissors_google16k.obj",
    "ycb_048_hammer_google16k.obj",         "bunny_decimated.off"};

std::string stem(const std::string& file) { return std::filesystem::path(file).stem().string(); }

[[maybe_unused]] const bool registered = [] {
  for (const std::string& mesh : kTrialMeshes)
    for (const char* gripper : {"two-finger-three-contact", "parallel-jaw"})
      benchmark::RegisterBenchmark(("Trial/" + stem(mesh) + "/" + gripper).c_str(),
                                   [mesh, g = std::string(gripper)](benchmark::State& s) { trials(s, mesh, g); })
          ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("Compile/" + stem(kTrialMeshes[0])).c_str(),
                               [](benchmark::State& s) { compile(s, kTrialMeshes[0]); })
      ->Unit(benchmark::kMillisecond);
  for (const std::string& mesh : kDecomposedMeshes)
    benchmark::RegisterBenchmark(("Decompose/" + stem(mesh)).c_str(),
                                 [mesh](benchmark::State& s) { decompose_object(s, mesh); })
        ->Unit(benchmark::kSecond)
        ->Iterations(1);
  return true;
}();

}  // namespace
}  // namespace inertigrasp::simulation

BENCHMARK_MAIN();
