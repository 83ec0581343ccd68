// Ray-scene and feature-distance throughput: Embree (with the double
// refinement) against the CGAL AABB reference, on the horse of
// ../shared/meshes (97k triangles) or, when it is absent, a generated
// 100k-triangle sphere. Rays are incoherent: random origins in the bounding
// box, random directions. Items per second = rays or queries per second.
//
//   build/bench/ray_scene_bench --benchmark_min_time=1
#include <inertigrasp/geometry/aabb_reference.hpp>
#include <inertigrasp/geometry/features.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/ray_scene.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <random>
#include <thread>
#include <vector>

namespace inertigrasp::geometry {
namespace {

// UV sphere with `rings` x `segments` quads (2 triangles each): 100k
// triangles for 224 x 224.
TriangleMesh uv_sphere(int rings, int segments) {
  TriangleMesh m;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
      m.vertices.emplace_back(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    }
  auto id = [&](int i, int j) { return static_cast<Index>(i * segments + (j % segments)); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

const TriangleMesh& bench_mesh() {
  static const TriangleMesh mesh = [] {
    const std::filesystem::path horse = std::filesystem::path(INERTIGRASP_SHARED_MESHES) / "horse_gatech.ply";
    if (std::filesystem::exists(horse)) return import_mesh(horse);
    return uv_sphere(224, 224);
  }();
  return mesh;
}

const std::vector<Ray>& bench_rays() {
  static const std::vector<Ray> rays = [] {
    const Box3 box = bounding_box(bench_mesh());
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> g;
    std::vector<Ray> r(1 << 20);
    for (Ray& ray : r) {
      ray.origin = box.min + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(box.extent());
      ray.direction = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    }
    return r;
  }();
  return rays;
}

const std::vector<Eigen::Vector3d>& bench_points() {
  static const std::vector<Eigen::Vector3d> points = [] {
    const Box3 box = bounding_box(bench_mesh());
    std::mt19937_64 rng(43);
    std::uniform_real_distribution<double> u(-0.25, 1.25);
    std::vector<Eigen::Vector3d> p(1 << 16);
    for (auto& q : p) q = box.min + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(box.extent());
    return p;
  }();
  return points;
}

// Rays from random points of the box aimed at random points of random
// triangles: nearly all hit, so every ray pays the double refinement.
const std::vector<Ray>& aimed_rays() {
  static const std::vector<Ray> rays = [] {
    const TriangleMesh& m = bench_mesh();
    const Box3 box = bounding_box(m);
    std::mt19937_64 rng(44);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::uniform_int_distribution<std::size_t> pick(0, m.num_triangles() - 1);
    std::vector<Ray> r(1 << 20);
    for (Ray& ray : r) {
      const std::size_t f = pick(rng);
      double a = u(rng), b = u(rng);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      const Eigen::Vector3d target =
          m.corner(f, 0) + a * (m.corner(f, 1) - m.corner(f, 0)) + b * (m.corner(f, 2) - m.corner(f, 0));
      ray.origin = box.min + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(box.extent());
      ray.direction = (target - ray.origin).normalized();
    }
    return r;
  }();
  return rays;
}

// Points 1% of the diagonal off the surface along random directions (where
// the fingertip-centre queries of docs/algorithms.md section 8 are made).
const std::vector<Eigen::Vector3d>& near_points();

const RayScene& scene() {
  static const RayScene s(bench_mesh());  // default quality
  return s;
}

void BM_BuildEmbree(benchmark::State& state) {
  const auto quality = state.range(0) ? BuildQuality::high : BuildQuality::medium;
  for (auto _ : state) {
    RayScene s(bench_mesh(), quality);
    benchmark::DoNotOptimize(&s);
  }
  state.counters["triangles"] = static_cast<double>(bench_mesh().num_triangles());
}
BENCHMARK(BM_BuildEmbree)->Arg(0)->Arg(1)->ArgName("high")->Unit(benchmark::kMillisecond);

void BM_BuildCgal(benchmark::State& state) {
  for (auto _ : state) {
    AabbReference s(bench_mesh());
    benchmark::DoNotOptimize(&s);
  }
}
BENCHMARK(BM_BuildCgal)->Unit(benchmark::kMillisecond);

void BM_RaysEmbree(benchmark::State& state) {
  const RayScene local(bench_mesh(), state.range(0) ? BuildQuality::high : BuildQuality::medium);
  const auto& rays = bench_rays();
  std::size_t i = 0, hits = 0, n = 0;
  for (auto _ : state) {
    const auto hit = local.first_hit(rays[i]);
    hits += hit ? 1 : 0;
    ++n;
    i = (i + 1) & (rays.size() - 1);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
  state.counters["hit_fraction"] = n ? static_cast<double>(hits) / static_cast<double>(n) : 0.0;
}
BENCHMARK(BM_RaysEmbree)->Arg(0)->Arg(1)->ArgName("high");

void BM_RaysEmbreeAimed(benchmark::State& state) {
  const RayScene& s = scene();
  const auto& rays = aimed_rays();
  std::size_t i = 0, hits = 0, n = 0;
  for (auto _ : state) {
    const auto hit = s.first_hit(rays[i]);
    hits += hit ? 1 : 0;
    ++n;
    i = (i + 1) & (rays.size() - 1);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
  state.counters["hit_fraction"] = n ? static_cast<double>(hits) / static_cast<double>(n) : 0.0;
}
BENCHMARK(BM_RaysEmbreeAimed);

// Two std::threads, each tracing half of a 64k-ray batch into its own slots.
void BM_RaysEmbreeTwoThreads(benchmark::State& state) {
  const RayScene& s = scene();
  const std::span<const Ray> rays(bench_rays().data(), 1 << 16);
  std::vector<std::optional<RayHit>> hits(rays.size());
  const std::size_t half = rays.size() / 2;
  for (auto _ : state) {
    std::thread other([&] { s.first_hits(rays.subspan(half), std::span(hits).subspan(half)); });
    s.first_hits(rays.first(half), std::span(hits).first(half));
    other.join();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(rays.size()));
}
BENCHMARK(BM_RaysEmbreeTwoThreads)->UseRealTime();

// The batched call with parallel = true (TBB, all cores of the machine).
void BM_RaysEmbreeBatchTbb(benchmark::State& state) {
  const RayScene& s = scene();
  const std::span<const Ray> rays(bench_rays().data(), 1 << 16);
  std::vector<std::optional<RayHit>> hits(rays.size());
  for (auto _ : state) s.first_hits(rays, hits, true);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(rays.size()));
}
BENCHMARK(BM_RaysEmbreeBatchTbb)->UseRealTime();

void BM_RaysCgal(benchmark::State& state) {
  static const AabbReference reference(bench_mesh());
  const auto& rays = bench_rays();
  std::size_t i = 0, n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(reference.first_hit(rays[i]));
    ++n;
    i = (i + 1) & (rays.size() - 1);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
}
BENCHMARK(BM_RaysCgal);

const std::vector<Eigen::Vector3d>& near_points() {
  static const std::vector<Eigen::Vector3d> points = [] {
    std::mt19937_64 rng(45);
    std::normal_distribution<double> g;
    const double offset = 0.01 * bounding_box(bench_mesh()).diagonal();
    std::vector<Eigen::Vector3d> p;
    for (const auto& q : bench_points())
      p.push_back(scene().closest_point(q).point + offset * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
    return p;
  }();
  return points;
}

const std::vector<Eigen::Vector3d>& query_points(std::int64_t near) { return near ? near_points() : bench_points(); }

void BM_ClosestEmbree(benchmark::State& state) {
  const RayScene& s = scene();
  const auto& points = query_points(state.range(0));
  std::size_t i = 0, n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.closest_point(points[i]));
    ++n;
    i = (i + 1) & (points.size() - 1);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
}
BENCHMARK(BM_ClosestEmbree)->Arg(0)->Arg(1)->ArgName("near");

void BM_ClosestCgal(benchmark::State& state) {
  static const AabbReference reference(bench_mesh());
  const auto& points = query_points(state.range(0));
  std::size_t i = 0, n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(reference.closest_point(points[i]));
    ++n;
    i = (i + 1) & (points.size() - 1);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
}
BENCHMARK(BM_ClosestCgal)->Arg(0)->Arg(1)->ArgName("near");

// Surface features of the bench mesh: build (edge table, feature edges,
// regions, two segment BVHs), then nearest-feature-edge queries from points
// on the surface (closest points of random points), as the planner asks.
void BM_FeaturesBuild(benchmark::State& state) {
  for (auto _ : state) {
    SurfaceFeatures f(bench_mesh());
    benchmark::DoNotOptimize(&f);
  }
}
BENCHMARK(BM_FeaturesBuild)->Unit(benchmark::kMillisecond);

const SurfaceFeatures& bench_features() {
  static const SurfaceFeatures features(bench_mesh());
  return features;
}

// Closest surface points of the random points, with their triangles.
const std::vector<ClosestPoint>& surface_points() {
  static const std::vector<ClosestPoint> surface = [] {
    std::vector<ClosestPoint> s;
    for (const auto& p : bench_points()) s.push_back(scene().closest_point(p));
    return s;
  }();
  return surface;
}

void BM_NearestFeatureEdge(benchmark::State& state) {
  const SurfaceFeatures& features = bench_features();
  std::vector<Eigen::Vector3d> surface;
  for (const auto& c : surface_points()) surface.push_back(c.point);
  std::size_t i = 0, n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(features.distance_to_feature_edge(surface[i]));
    ++n;
    i = (i + 1) & (surface.size() - 1);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
  state.counters["feature_edges"] = static_cast<double>(features.edges().size());
  state.counters["regions"] = static_cast<double>(features.regions().size());
}
BENCHMARK(BM_NearestFeatureEdge);

// The alternative the segment BVH replaces: a loop over every feature edge.
void BM_NearestFeatureEdgeBruteForce(benchmark::State& state) {
  const SurfaceFeatures& features = bench_features();
  const auto& surface = surface_points();
  std::size_t i = 0, n = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& p = surface[i].point;
    double best = std::numeric_limits<double>::infinity();
    for (const FeatureEdge& e : features.edges()) {
      const Eigen::Vector3d ab = e.points[1] - e.points[0];
      const double s = std::clamp((p - e.points[0]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (e.points[0] + s * ab - p).squaredNorm());
    }
    benchmark::DoNotOptimize(best);
    ++n;
    i = (i + 1) & (surface.size() - 1);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
}
BENCHMARK(BM_NearestFeatureEdgeBruteForce);

// Distance to the border of the region a surface point lies on (range 1) or
// to any region border (range 0).
void BM_RegionBorderDistance(benchmark::State& state) {
  const SurfaceFeatures& features = bench_features();
  const auto& surface = surface_points();
  const bool own_region = state.range(0) != 0;
  std::size_t i = 0, n = 0;
  for (auto _ : state) {
    const ClosestPoint& c = surface[i];
    benchmark::DoNotOptimize(own_region ? features.distance_to_region_border(c.point, features.region_of(c.triangle))
                                        : features.distance_to_region_border(c.point));
    ++n;
    i = (i + 1) & (surface.size() - 1);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
  state.counters["border_edges"] = static_cast<double>(features.region_borders().size());
}
BENCHMARK(BM_RegionBorderDistance)->Arg(0)->Arg(1)->ArgName("own_region");

}  // namespace
}  // namespace inertigrasp::geometry
