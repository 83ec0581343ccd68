// Grasp generators: candidates per second per generator, one thread, on a
// 16k-triangle YCB mesh (the mustard bottle) and the 97k-triangle horse of
// ../shared/meshes (each skipped when absent), for the three gripper kinds.
// The planner's goal is >= 20 000 complete candidate evaluations per second
// per core, so generation should stay well under 25 us per candidate.
// Counters: us_per_candidate (wall time / candidates) and success (the
// fraction of candidates that yield a grasp; failures are cheaper).
//
//   build/bench/generator_bench --benchmark_min_time=1
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/generator.hpp>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>

namespace inertigrasp::planner {
namespace {

std::shared_ptr<const geometry::GraspObject> shared_object(const std::string& file) {
  static std::map<std::string, std::shared_ptr<const geometry::GraspObject>> cache;
  auto it = cache.find(file);
  if (it != cache.end()) return it->second;
  const std::filesystem::path path = std::filesystem::path(INERTIGRASP_SHARED_MESHES) / file;
  std::shared_ptr<const geometry::GraspObject> object;
  if (std::filesystem::exists(path)) object = geometry::GraspObject::load(path);
  cache[file] = object;
  return object;
}

void generate_candidates(benchmark::State& state, const std::string& file, std::string_view generator_id,
                         GripperKind kind) {
  const auto object = shared_object(file);
  if (!object) {
    state.SkipWithError(("shared mesh " + file + " not found").c_str());
    return;
  }
  const GraspGenerator* generator = find_grasp_generator(generator_id);
  GripperDescription gripper;
  gripper.kind = kind;
  gripper.name = to_string(kind);
  const GeneratorOptions options;
  const GenerationSetup setup(*object, gripper, options);
  const std::uint64_t size = generator->size(*object, gripper, options).value_or(~std::uint64_t{0});
  std::uint64_t k = 0, successes = 0, candidates = 0;
  for (auto _ : state) {
    const Candidate c = generator->generate(setup, k);
    benchmark::DoNotOptimize(c);
    successes += c.grasp ? 1 : 0;
    ++candidates;
    k = (k + 1) % size;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(candidates));
  state.counters["us_per_candidate"] =
      benchmark::Counter(static_cast<double>(candidates) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["success"] = static_cast<double>(successes) / static_cast<double>(std::max<std::uint64_t>(candidates, 1));
  state.counters["triangles"] = static_cast<double>(object->mesh().num_triangles());
}

void register_all() {
  for (const char* file : {"ycb_006_mustard_bottle_google16k.obj", "horse_gatech.ply"})
    for (const GraspGenerator* generator : grasp_generators())
      for (GripperKind kind : {GripperKind::TwoFingerThreeContact, GripperKind::ParallelJaw, GripperKind::ThreeFinger}) {
        const std::string name = std::string("generate/") + file + "/" + std::string(generator->id()) + "/" + to_string(kind);
        const std::string id(generator->id());
        benchmark::RegisterBenchmark(name.c_str(), [file, id, kind](benchmark::State& state) {
          generate_candidates(state, file, id, kind);
        })->Unit(benchmark::kMicrosecond);
      }
}

}  // namespace
}  // namespace inertigrasp::planner

int main(int argc, char** argv) {
  inertigrasp::planner::register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
