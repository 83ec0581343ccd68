// Speed of mass_properties() on a 100k-triangle closed mesh (the paper's horse
// has ~97k): a regular 1000-gon prism in 49 stacked rings, 98000 side + 2000
// cap triangles, moved off the origin. Goal: < 2 ms per call. "integrals_only"
// times one integrator pass alone; "full" adds the checking bbox pass, the
// shift to the CM and the principal frame.
#include <inertigrasp/geometry/mass_properties.hpp>

#include "analytic_meshes.hpp"

#include <benchmark/benchmark.h>

namespace {

using inertigrasp::geometry::MassMethod;
using inertigrasp::geometry::TriangleMesh;

const TriangleMesh& bench_mesh() {
  static const TriangleMesh mesh = [] {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    X.translation() = Eigen::Vector3d(12.0, -3.0, 40.0);
    return inertigrasp::test::transformed(inertigrasp::test::prism_mesh(1000, 0.05, 0.2, 49), X);
  }();
  return mesh;
}

void full(benchmark::State& state, MassMethod method) {
  const TriangleMesh& mesh = bench_mesh();
  inertigrasp::geometry::MassOptions options;
  options.method = method;
  for (auto _ : state) benchmark::DoNotOptimize(inertigrasp::geometry::mass_properties(mesh, options));
  state.counters["triangles"] = static_cast<double>(mesh.num_triangles());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mesh.num_triangles()));
}

void integrals_only(benchmark::State& state, MassMethod method) {
  const TriangleMesh& mesh = bench_mesh();
  const Eigen::Vector3d origin = inertigrasp::geometry::bounding_box(mesh).center();
  for (auto _ : state) {
    benchmark::DoNotOptimize(method == MassMethod::Mirtich
                                 ? inertigrasp::geometry::detail::mirtich_volume_integrals(mesh, origin)
                                 : inertigrasp::geometry::detail::tetrahedra_volume_integrals(mesh, origin));
  }
  state.counters["triangles"] = static_cast<double>(mesh.num_triangles());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mesh.num_triangles()));
}

BENCHMARK_CAPTURE(full, mirtich, MassMethod::Mirtich)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(full, signed_tetrahedra, MassMethod::SignedTetrahedra)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(integrals_only, mirtich, MassMethod::Mirtich)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(integrals_only, signed_tetrahedra, MassMethod::SignedTetrahedra)->Unit(benchmark::kMillisecond);

}  // namespace
