// Import and repair cost on the shared meshes (skipped when absent):
//   horse_gatech.ply, 97k triangles, closed but globally inward: the fast
//     path (already an oriented manifold), with and without the
//     self-intersection count, and import with and without assimp's vertex
//     joining;
//   boeing.off, 2.6k triangles, duplicated positions and flipped faces: the
//     full CGAL orientation path;
//   bunny_decimated.off, 7k triangles: alpha-wrap cost at the default alpha.
//   Preprocess/horse: the whole GraspObject::load of the horse (import,
//     repair with the self-intersection count, mass properties, ray scene,
//     features) on one thread, with the stages as counters (milliseconds);
//     goal: at most 0.5 s (docs/performance.md).
//   build/bench/import_repair_bench [--benchmark_min_time=1]
#include "shared_meshes.hpp"

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/repair.hpp>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <map>
#include <string>

namespace {

using namespace inertigrasp::geometry;

const TriangleMesh* cached(const std::string& name) {
  static std::map<std::string, TriangleMesh> meshes;
  auto it = meshes.find(name);
  if (it == meshes.end()) {
    const auto path = inertigrasp::test::shared_mesh(name);
    if (path.empty()) return nullptr;
    it = meshes.emplace(name, import_mesh(path)).first;
  }
  return &it->second;
}

void BM_ImportHorse(benchmark::State& state) {
  const auto path = inertigrasp::test::shared_mesh("horse_gatech.ply");
  if (path.empty()) return state.SkipWithError("horse_gatech.ply not in ../shared/meshes");
  ImportOptions options;
  options.join_identical_vertices = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(import_mesh(path, options));
  state.SetLabel(options.join_identical_vertices ? "join identical vertices" : "no vertex joining");
}
BENCHMARK(BM_ImportHorse)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_RepairHorse(benchmark::State& state) {
  const TriangleMesh* mesh = cached("horse_gatech.ply");
  if (mesh == nullptr) return state.SkipWithError("horse_gatech.ply not in ../shared/meshes");
  RepairOptions options;
  options.check_self_intersections = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(repair_mesh(*mesh, options));
  state.SetLabel(options.check_self_intersections ? "with self-intersection count" : "no self-intersection count");
}
BENCHMARK(BM_RepairHorse)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_RepairBoeing(benchmark::State& state) {
  const auto path = inertigrasp::test::shared_mesh("boeing.off");
  if (path.empty()) return state.SkipWithError("boeing.off not in ../shared/meshes");
  const TriangleMesh mesh = import_mesh(path, {.join_identical_vertices = false});  // keep its duplicated positions
  for (auto _ : state) benchmark::DoNotOptimize(repair_mesh(mesh));
}
BENCHMARK(BM_RepairBoeing)->Unit(benchmark::kMillisecond);

void BM_WrapBunny(benchmark::State& state) {
  const TriangleMesh* mesh = cached("bunny_decimated.off");
  if (mesh == nullptr) return state.SkipWithError("bunny_decimated.off not in ../shared/meshes");
  RepairOptions options;
  options.wrap = WrapPolicy::Always;
  std::size_t triangles = 0;
  for (auto _ : state) triangles = repair_mesh(*mesh, options).solid_mesh().num_triangles();
  state.counters["envelope_triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_WrapBunny)->Unit(benchmark::kMillisecond);

void BM_PreprocessHorse(benchmark::State& state) {
  const auto path = inertigrasp::test::shared_mesh("horse_gatech.ply");
  if (path.empty()) return state.SkipWithError("horse_gatech.ply not in ../shared/meshes");
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  PreprocessingTimes sum;
  for (auto _ : state) {
    const PreprocessingTimes t = GraspObject::load(path)->times();
    sum.import += t.import;
    sum.repair += t.repair;
    sum.mass += t.mass;
    sum.rays += t.rays;
    sum.features += t.features;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["import_ms"] = 1e3 * sum.import / n;
  state.counters["repair_ms"] = 1e3 * sum.repair / n;
  state.counters["mass_ms"] = 1e3 * sum.mass / n;
  state.counters["rays_ms"] = 1e3 * sum.rays / n;
  state.counters["features_ms"] = 1e3 * sum.features / n;
}
BENCHMARK(BM_PreprocessHorse)->Name("Preprocess/horse")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
