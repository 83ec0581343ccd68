// Per-grasp time of the three Ferrari-Canny Q1 implementations
// (quality/epsilon.hpp): the equator grasp (3 contacts x 8 edges) and pools of
// random grasps as the number of contacts and cone edges grow. Each benchmark
// cycles through a fixed-seed pool of 64 grasps (force closure or not, as
// they come), so one iteration is one grasp; wrenches are built beforehand.
//   build/bench/epsilon_bench --benchmark_min_time=0.2
// Counters: interior = fraction of the pool that is force closure, iterations
// and facets = the fast algorithm's work per grasp.
// The symmetric grasps are the fast algorithm's slow case: on the 3 x 8
// equator grasp no proper subset of the 24 wrenches certifies Q1 (dropping
// any one lowers it; tests/quality/epsilon_fast_symmetric_test.cpp), so the
// incremental hull ends as the full hull (416 simplices on 176 distinct
// hyperplanes, 72 of them at Q1) after building 685 facets. Instruction
// counts, which do not depend on the machine's load (recorded figures in
// docs/performance.md):
//   valgrind --tool=callgrind --toggle-collect='*epsilon_l1_fast*' PROGRAM
#include <inertigrasp/quality/epsilon.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

namespace {

using inertigrasp::quality::EpsilonResult;
using inertigrasp::wrench::Contact;
using inertigrasp::wrench::WrenchMatrix;

WrenchMatrix wrenches(const std::vector<Contact>& contacts, int edges) {
  inertigrasp::wrench::WrenchConventions conventions;
  conventions.cone.edges = edges;
  return inertigrasp::wrench::primitive_wrenches(contacts, conventions).wrenches;
}

// Contacts at the given directions on the unit sphere, inward normals.
std::vector<Contact> inward(const std::vector<Eigen::Vector3d>& directions, double mu) {
  std::vector<Contact> contacts;
  for (const Eigen::Vector3d& d : directions) {
    const Eigen::Vector3d p = d.normalized();
    contacts.push_back({p, -p, mu, inertigrasp::wrench::ContactModel::HardFinger, 0.0});
  }
  return contacts;
}

std::vector<Contact> equator_grasp() {
  std::vector<Contact> contacts;
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 3.0;
    const Eigen::Vector3d p(std::cos(a), std::sin(a), 0.0);
    contacts.push_back({p, -p, 0.5, inertigrasp::wrench::ContactModel::HardFinger, 0.0});
  }
  return contacts;
}

// Contacts on the unit sphere, inward normals with noise, mu in [0.1, 1]
// (the distribution of tests/quality/epsilon_test.cpp).
std::vector<Contact> random_grasp(std::mt19937& rng, int count) {
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> mu(0.1, 1.0);
  std::vector<Contact> contacts;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d p = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Eigen::Vector3d noise(gauss(rng), gauss(rng), gauss(rng));
    contacts.push_back({p, (-p + 0.6 * noise).normalized(), mu(rng), inertigrasp::wrench::ContactModel::HardFinger,
                        0.0});
  }
  return contacts;
}

std::vector<WrenchMatrix> pool(int contacts, int edges, int size = 64) {
  std::mt19937 rng(1000u * static_cast<unsigned>(contacts) + static_cast<unsigned>(edges));
  std::vector<WrenchMatrix> grasps;
  for (int i = 0; i < size; ++i) grasps.push_back(wrenches(random_grasp(rng, contacts), edges));
  return grasps;
}

template <typename Function>
void run(benchmark::State& state, const std::vector<WrenchMatrix>& grasps, Function epsilon) {
  std::size_t i = 0;
  double interior = 0, iterations = 0, facets = 0, count = 0;
  for (auto _ : state) {
    const EpsilonResult r = epsilon(grasps[i]);
    benchmark::DoNotOptimize(r.value);
    interior += r.origin_interior;
    iterations += r.iterations;
    facets += r.facets;
    count += 1;
    i = (i + 1) % grasps.size();
  }
  state.counters["interior"] = interior / count;
  state.counters["iterations"] = iterations / count;
  state.counters["facets"] = facets / count;
  state.counters["points"] = static_cast<double>(grasps[0].cols());
}

EpsilonResult fast(const WrenchMatrix& w) { return inertigrasp::quality::epsilon_l1_fast(w); }
EpsilonResult qhull(const WrenchMatrix& w) { return inertigrasp::quality::epsilon_l1_qhull(w); }
EpsilonResult exact(const WrenchMatrix& w) { return inertigrasp::quality::epsilon_l1_exact(w); }

void BM_EquatorFast(benchmark::State& state) {
  run(state, {wrenches(equator_grasp(), static_cast<int>(state.range(0)))}, fast);
}
void BM_EquatorQhull(benchmark::State& state) {
  run(state, {wrenches(equator_grasp(), static_cast<int>(state.range(0)))}, qhull);
}
void BM_EquatorExact(benchmark::State& state) {
  run(state, {wrenches(equator_grasp(), static_cast<int>(state.range(0)))}, exact);
}
BENCHMARK(BM_EquatorFast)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EquatorQhull)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EquatorExact)->Arg(8)->Unit(benchmark::kMillisecond)->Iterations(5);

// More symmetric grasps (degenerate hulls): four contacts at the vertices of
// a regular tetrahedron (mu 0.4), six at those of an octahedron (mu 0.3).
void BM_TetrahedralFast(benchmark::State& state) {
  const auto contacts = inward({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, 0.4);
  run(state, {wrenches(contacts, static_cast<int>(state.range(0)))}, fast);
}
void BM_OctahedralFast(benchmark::State& state) {
  const auto contacts = inward({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}, 0.3);
  run(state, {wrenches(contacts, static_cast<int>(state.range(0)))}, fast);
}
BENCHMARK(BM_TetrahedralFast)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OctahedralFast)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

// Random pools: (contacts, edges).
void sizes(benchmark::internal::Benchmark* b) {
  for (auto [n, m] : {std::pair{3, 4}, {3, 8}, {3, 16}, {3, 32}, {4, 8}, {6, 8}, {8, 8}, {10, 8}, {6, 16}, {10, 16}})
    b->Args({n, m});
}
// Force-closure grasps only (qhull says interior), where the fast algorithm
// must run to convergence instead of stopping at a separating direction.
std::vector<WrenchMatrix> closed_pool(int contacts, int edges, int size = 64) {
  std::mt19937 rng(7000u * static_cast<unsigned>(contacts) + static_cast<unsigned>(edges));
  std::vector<WrenchMatrix> grasps;
  while (static_cast<int>(grasps.size()) < size) {
    WrenchMatrix w = wrenches(random_grasp(rng, contacts), edges);
    if (inertigrasp::quality::epsilon_l1_qhull(w).value > 1e-9) grasps.push_back(std::move(w));
  }
  return grasps;
}
void BM_ClosedFast(benchmark::State& state) {
  run(state, closed_pool(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 32), fast);
}
void BM_ClosedQhull(benchmark::State& state) {
  run(state, closed_pool(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 32), qhull);
}
BENCHMARK(BM_ClosedFast)->Args({3, 8})->Args({4, 8})->Args({6, 8})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ClosedQhull)->Args({3, 8})->Args({4, 8})->Args({6, 8})->Unit(benchmark::kMicrosecond);

void BM_RandomFast(benchmark::State& state) {
  run(state, pool(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))), fast);
}
void BM_RandomQhull(benchmark::State& state) {
  run(state, pool(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))), qhull);
}
void BM_RandomExact(benchmark::State& state) {
  run(state, pool(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 8), exact);
}
BENCHMARK(BM_RandomFast)->Apply(sizes)->Args({10, 32})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RandomQhull)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RandomExact)->Args({3, 8})->Args({4, 8})->Unit(benchmark::kMillisecond)->Iterations(8);

}  // namespace

BENCHMARK_MAIN();
