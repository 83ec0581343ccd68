// Per-grasp time of every registered quality metric (docs/performance.md):
// at 3 contacts x 8 edges on random force-closure grasps of the unit sphere
// (cycling through 64 of them), and, for the wrench-space metrics, as the
// number of contacts and of cone edges grow. The object-based metrics get a
// sphere mesh context with the OWS moment precomputed (as a planner would
// cache it per object); the moment itself is timed separately.
//
//   build/bench/metrics_bench --benchmark_min_time=0.2
//   build/bench/metrics_bench --benchmark_filter='3x8' --benchmark_format=json
#include "quality_test_objects.hpp"

#include <inertigrasp/quality/epsilon.hpp>
#include <inertigrasp/quality/epsilon_linf.hpp>
#include <inertigrasp/quality/quality_metric.hpp>
#include <inertigrasp/quality/tws_ellipsoid.hpp>

#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

namespace {

using namespace inertigrasp;

/// Random sphere grasps that are force closure (checked with the qhull epsilon).
std::vector<std::vector<wrench::Contact>> closure_grasps(int contacts, int edges, int count) {
  std::mt19937 rng(static_cast<unsigned>(1000 * contacts + edges));
  wrench::WrenchConventions conventions;
  conventions.cone.edges = edges;
  std::vector<std::vector<wrench::Contact>> grasps;
  while (static_cast<int>(grasps.size()) < count) {
    auto grasp = test::random_sphere_grasp(rng, contacts, 0.2);
    if (quality::epsilon_l1_qhull(wrench::primitive_wrenches(grasp, conventions).wrenches).origin_interior)
      grasps.push_back(std::move(grasp));
  }
  return grasps;
}

struct SphereObject {
  geometry::TriangleMesh mesh = test::uv_sphere_mesh(1.0, 24, 48);
  quality::ObjectContext context;
  SphereObject() {
    context.mesh = &mesh;
    context.size = 2.0;
    context.distance_to_feature = [](const Eigen::Vector3d& p) { return std::abs(p.z()); };
    context.ows_second_moment = quality::object_wrench_second_moment(mesh, Eigen::Vector3d::Zero(), 1.0);
  }
};

const SphereObject& sphere() {
  static const SphereObject object;
  return object;
}

void time_metric(benchmark::State& state, const quality::QualityMetric* metric, int contacts, int edges) {
  const auto grasps = closure_grasps(contacts, edges, 64);
  quality::QualityOptions options;
  options.conventions.cone.edges = edges;
  options.object = &sphere().context;
  std::size_t k = 0;
  int undecided = 0;
  for (auto _ : state) {
    const quality::QualityResult r = metric->evaluate(grasps[k++ % grasps.size()], options);
    undecided += r.decided() ? 0 : 1;
    benchmark::DoNotOptimize(r.value);
  }
  state.counters["undecided"] = undecided;
  state.counters["contacts"] = contacts;
  state.counters["edges"] = edges;
}

void time_ows_moment(benchmark::State& state) {
  const auto& mesh = sphere().mesh;
  for (auto _ : state) benchmark::DoNotOptimize(quality::object_wrench_second_moment(mesh, Eigen::Vector3d::Zero(), 1.0));
  state.counters["triangles"] = static_cast<double>(mesh.num_triangles());
}

}  // namespace

int main(int argc, char** argv) {
  for (const quality::QualityMetric* metric : quality::quality_metrics()) {
    auto* b = benchmark::RegisterBenchmark(("metric/" + std::string(metric->id()) + "/3x8").c_str(), time_metric,
                                           metric, 3, 8);
    b->Unit(benchmark::kMicrosecond);
    if (metric->capabilities().exact) b->Iterations(10);  // ~0.1-0.3 s a grasp
  }
  // Growth: contacts x edges, for the metrics whose cost depends on them.
  for (const char* id : {"epsilon-l1/fast", "epsilon-l1/qhull", "epsilon-linf", "gws-volume", "tws-ellipsoid"})
    for (auto [n, m] : std::vector<std::pair<int, int>>{{3, 4}, {3, 16}, {4, 8}, {5, 8}, {6, 8}, {4, 16}})
      benchmark::RegisterBenchmark(("growth/" + std::string(id) + "/" + std::to_string(n) + "x" + std::to_string(m)).c_str(),
                                   time_metric, quality::find_quality_metric(id), n, m)
          ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("ows-moment/uv-sphere-24x48", time_ows_moment)->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
