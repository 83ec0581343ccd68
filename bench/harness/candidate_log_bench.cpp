// What the planner's candidate log (PlanOptions::record_candidates) costs:
// the inertia generator's whole sequence (3000 candidates) on the
// 1000-facet knight from the shared meshes, one thread, with the log off,
// on, and on with the grasps of the candidates that reached the closure
// stage (what the harness's comparisons need). Skips when the mesh is absent.
//
//   build/bench/candidate_log_bench --benchmark_min_time=1
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/plan.hpp>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

namespace {

using namespace inertigrasp;

const planner::Planner* knight_planner() {
  static const std::unique_ptr<planner::Planner> planner = []() -> std::unique_ptr<planner::Planner> {
    const char* env = std::getenv("SHARED_MESHES");
    const std::filesystem::path file =
        std::filesystem::path(env && *env ? env : INERTIGRASP_SHARED_MESHES) / "decimated-knight.off";
    if (!std::filesystem::exists(file)) return nullptr;
    geometry::GraspObjectOptions options;
    options.longest_side = 0.12;
    return std::make_unique<planner::Planner>(geometry::GraspObject::load(file, options),
                                              planner::builtin_gripper("two-finger-three-contact"),
                                              planner::Environment{});
  }();
  return planner.get();
}

void BM_InertiaSequence(benchmark::State& state) {
  const planner::Planner* planner = knight_planner();
  if (!planner) {
    state.SkipWithError("decimated-knight.off not in the shared meshes");
    return;
  }
  planner::PlanOptions options;
  options.threads = 1;
  options.record_candidates = state.range(0) > 0;
  options.record_candidate_grasps = state.range(0) > 1;
  std::uint64_t candidates = 0;
  for (auto _ : state) {
    const planner::PlanResult result = planner->plan(options);
    candidates += result.stats.candidates;
    benchmark::DoNotOptimize(result.candidates.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(candidates));
}
// 0: log off, 1: log on, 2: log with the grasps.
BENCHMARK(BM_InertiaSequence)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
