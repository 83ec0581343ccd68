// Preprocessing cost on the full-resolution horse (97k triangles, the seed
// paper's model before its simplification): import, repair, mass
// properties, BVH build, and the whole import-to-GraspObject chain.
// Goals (docs/performance.md): mass properties < 2 ms, the whole chain < 0.5 s.
//   build/bench/geometry_bench [--benchmark_min_time=2]
#include "shared_meshes.hpp"

#include <inertigrasp/geometry/grasp_object.hpp>

#include <benchmark/benchmark.h>

#include <iostream>

namespace {

using namespace inertigrasp::geometry;

std::filesystem::path horse() {
  const auto path = inertigrasp::test::shared_mesh("horse_gatech.ply");
  if (path.empty()) std::cerr << "geometry_bench: horse_gatech.ply not found in ../shared/meshes; skipping\n";
  return path;
}

void BM_Import(benchmark::State& state) {
  const auto path = horse();
  if (path.empty()) return state.SkipWithError("no horse mesh");
  for (auto _ : state) benchmark::DoNotOptimize(import_mesh(path));
}

void BM_Repair(benchmark::State& state) {
  const auto path = horse();
  if (path.empty()) return state.SkipWithError("no horse mesh");
  const TriangleMesh mesh = import_mesh(path);
  RepairOptions options;
  options.check_self_intersections = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(repair_mesh(mesh, options));
  state.SetLabel(options.check_self_intersections ? "with self-intersection count" : "no self-intersection count");
}

void BM_MassProperties(benchmark::State& state) {
  const auto path = horse();
  if (path.empty()) return state.SkipWithError("no horse mesh");
  const TriangleMesh mesh = repair_mesh(import_mesh(path)).mesh;
  MassOptions options;
  options.method = state.range(0) == 0 ? MassMethod::Mirtich : MassMethod::SignedTetrahedra;
  for (auto _ : state) benchmark::DoNotOptimize(mass_properties(mesh, options));
  state.SetLabel(to_string(options.method));
}

void BM_RaySceneBuild(benchmark::State& state) {
  const auto path = horse();
  if (path.empty()) return state.SkipWithError("no horse mesh");
  const TriangleMesh mesh = repair_mesh(import_mesh(path)).mesh;
  for (auto _ : state) benchmark::DoNotOptimize(RayScene(mesh));
}

void BM_SurfaceFeatures(benchmark::State& state) {
  const auto path = horse();
  if (path.empty()) return state.SkipWithError("no horse mesh");
  const TriangleMesh mesh = repair_mesh(import_mesh(path)).mesh;
  for (auto _ : state) benchmark::DoNotOptimize(SurfaceFeatures(mesh));
}

void BM_LoadGraspObject(benchmark::State& state) {
  const auto path = horse();
  if (path.empty()) return state.SkipWithError("no horse mesh");
  GraspObjectOptions options;
  options.repair.check_self_intersections = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(GraspObject::load(path, options));
  state.SetLabel(options.repair.check_self_intersections ? "with self-intersection count"
                                                         : "no self-intersection count");
}

BENCHMARK(BM_Import)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Repair)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MassProperties)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RaySceneBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SurfaceFeatures)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadGraspObject)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
