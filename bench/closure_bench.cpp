// Decisions per second per core of every registered force-closure test
// (docs/performance.md), for 3, 4, 6 and 10 contacts (2 soft contacts for
// nguyen-antipodal) and m = 4, 8, 16 cone edges. Grasps come from a fixed
// pool of random grasps (tests/closure/random_grasps.hpp) cycled per
// iteration, so FC and non-FC cases are mixed as in the differential tests.
// The hulls are limited to sizes they finish in reasonable time (K = n m
// points: qhull K <= 64, exact K <= 32). Goals: li-geometric >= 1e6/s,
// lp-margin >= 2e4/s, hull-qhull >= 500/s (at 3 contacts, m = 8).
//
//   closure_bench --benchmark_counters_tabular=true [--benchmark_format=json]
#include "random_grasps.hpp"

#include <inertigrasp/closure/force_closure.hpp>

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace {

using namespace inertigrasp;

struct Pool {
  std::vector<test::RandomGrasp> grasps;
  std::vector<closure::ClosureOptions> options;
};

Pool make_pool(int contacts, int edges, bool soft) {
  test::RandomGraspOptions o;
  o.min_contacts = o.max_contacts = contacts;
  if (soft) {
    o.model = wrench::ContactModel::SoftFinger;
    o.max_tilt = 0.3;
  }
  test::RandomGraspGenerator generator(1234 + static_cast<std::uint64_t>(contacts), o);
  Pool pool;
  for (int i = 0; i < 64; ++i) {
    auto grasp = generator.next();
    if (soft) {
      // Make the pair near-antipodal so that the segment test does real work.
      grasp.contacts[1].position = 2.0 * grasp.center - grasp.contacts[0].position;
      grasp.contacts[1].normal = -grasp.contacts[0].normal;
    }
    pool.options.push_back(test::RandomGraspGenerator::options_for(grasp, edges));
    pool.grasps.push_back(std::move(grasp));
  }
  return pool;
}

void run(benchmark::State& state, const closure::ForceClosureTest* test, Pool pool) {
  std::size_t i = 0;
  int fc = 0;
  for (auto _ : state) {
    const closure::ClosureResult r = test->test(pool.grasps[i].contacts, pool.options[i]);
    benchmark::DoNotOptimize(r.force_closure);
    fc += r.force_closure;
    i = (i + 1) % pool.grasps.size();
  }
  state.counters["decisions_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                         benchmark::Counter::kIsRate);
  state.counters["fc_fraction"] = static_cast<double>(fc) / static_cast<double>(state.iterations());
}

}  // namespace

int main(int argc, char** argv) {
  for (const closure::ForceClosureTest* test : closure::force_closure_tests()) {
    const std::string id(test->id());
    for (int edges : {4, 8, 16}) {
      const bool nguyen = id == "nguyen-antipodal";
      for (int contacts : nguyen ? std::vector<int>{2} : std::vector<int>{3, 4, 6, 10}) {
        const int points = contacts * edges;
        if (id == "hull-qhull" && points > 64) continue;
        if (id == "hull-exact" && points > 32) continue;
        Pool pool = make_pool(contacts, edges, nguyen);
        if (test->why_not_applicable(pool.grasps.front().contacts)) continue;
        const std::string name = id + "/contacts:" + std::to_string(contacts) + "/m:" + std::to_string(edges);
        auto* b = benchmark::RegisterBenchmark(name.c_str(), run, test, std::move(pool));
        if (id == "hull-exact") b->Iterations(8)->Unit(benchmark::kMillisecond);
        else if (id == "hull-qhull" || id == "lp-exact") b->Unit(benchmark::kMillisecond);
        else b->Unit(benchmark::kMicrosecond);
      }
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
