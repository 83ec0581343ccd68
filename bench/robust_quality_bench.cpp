// Quality under uncertainty (planner/robust_quality.hpp), the default 100
// samples per grasp, one thread, on the best grasps of the paper's gripper
// on a 4 x 6 x 8 cm box (bench/experiments/meshes) and on the horse at 12 cm
// (../shared/meshes, skipped when absent). Time per grasp; goal: at most 2 ms
// (docs/performance.md).
//   build/bench/robust_quality_bench
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/planner/robust_quality.hpp>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace inertigrasp::planner {
namespace {

void run(benchmark::State& state, const std::filesystem::path& file, std::optional<double> longest_side) {
  if (!std::filesystem::exists(file)) return state.SkipWithError(("skipped: " + file.string() + " not found").c_str());
  geometry::GraspObjectOptions object_options;
  object_options.longest_side = longest_side;
  const auto object = geometry::GraspObject::load(file, object_options);
  const GripperDescription gripper = builtin_gripper("two-finger-three-contact");
  PlanOptions options;
  options.threads = 1;
  options.max_grasps = 10;
  const PlanResult plan = Planner(object, gripper, Environment{}).plan(options);
  if (plan.grasps.empty()) return state.SkipWithError("no grasp planned");
  const GenerationSetup setup(*object, gripper, GeneratorOptions{});
  const closure::ForceClosureTest& test = closure::force_closure_test("li-geometric");
  const quality::QualityMetric& epsilon = quality::quality_metric("epsilon-l1/fast");
  const RobustOptions robust;  // the defaults: 100 samples
  std::size_t i = 0;
  double probability = 0.0;
  for (auto _ : state) {
    const PlannedGrasp& g = plan.grasps[i++ % plan.grasps.size()];
    const RobustQuality r = robust_quality(setup, g.grasp, test, epsilon, plan.conventions, nullptr, robust, g.candidate);
    probability += r.force_closure_probability;
    benchmark::DoNotOptimize(r);
  }
  state.counters["samples"] = robust.samples;
  state.counters["mean_fc_probability"] = probability / static_cast<double>(state.iterations());
}

std::filesystem::path shared(const std::string& name) {
  const char* env = std::getenv("INERTIGRASP_SHARED_MESHES");
  return std::filesystem::path(env ? env : INERTIGRASP_SHARED_MESHES) / name;
}

void BM_Box(benchmark::State& state) {
  run(state, std::filesystem::path(INERTIGRASP_SOURCE_DIR) / "bench/experiments/meshes/box_4x6x8cm.off", std::nullopt);
}
BENCHMARK(BM_Box)->Name("Robust/box")->Unit(benchmark::kMillisecond);

void BM_Horse(benchmark::State& state) { run(state, shared("horse_gatech.ply"), 0.12); }
BENCHMARK(BM_Horse)->Name("Robust/horse")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace inertigrasp::planner

BENCHMARK_MAIN();
