// Cost against mesh resolution with the surface held fixed: CGAL's elephant
// (libcgal-dev's demo data, 5,558 facets) and its flat midpoint
// subdivisions 4x, 16x, 64x and 256x (geometry/simplify.hpp; generated
// here, not stored), at a longest side of 0.12 m, one thread:
// - Preprocess/xN: GraspObject::load of the subdivision written as a
//   temporary OFF file (import, repair with the self-intersection count,
//   mass properties, ray scene, features); counters: each stage in ms,
//   ns_per_facet of the whole, and peak_bytes_per_facet, the peak resident
//   memory of a child process that does only that load, above the child's
//   own baseline.
// - Preprocess2T/xN: the same load allowed two TBB threads (the Embree
//   build and the self-intersection count run in parallel); wall time, no
//   memory counter.
// - Plan/xN: the inertia generator's whole sequence with the paper's
//   gripper (setup excluded, as in plan_bench); counters: CPU microseconds
//   per candidate (us_per_candidate), per stage, and the best quality
//   (the same surface gives the same plan at every resolution).
// - Closest/{embree,patch}/xN/Hmm: the fingertip march's query alone, 2000
//   points H mm above the original facets, each seeded with the answer for
//   a point 0.5 mm away, by the two closest-point searches of the ray scene
//   (geometry/src/closest_points_embree.hpp, patch_tree.hpp), whichever
//   one the scene itself would pick.
// Goals (issue 18, docs/performance.md): preprocessing of x256 at most 2 s
// and 300 bytes per facet; per-candidate time at most 2x from x1 to x256.
//   build/bench/resolution_bench [--benchmark_filter=Plan]
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/simplify.hpp>
#include <inertigrasp/planner/plan.hpp>

#include "closest_points_embree.hpp"  // geometry/src: the two closest-point searches
#include "patch_tree.hpp"

#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace inertigrasp {
namespace {

constexpr std::array<int, 5> kLevels = {0, 1, 2, 3, 4};  // 4^k facets of the original

std::filesystem::path elephant_path() {
  if (const char* env = std::getenv("INERTIGRASP_CGAL_DATA")) return std::filesystem::path(env) / "meshes/elephant.off";
  return std::filesystem::path(INERTIGRASP_CGAL_DATA) / "meshes/elephant.off";
}

std::string label(int level) { return std::to_string(1 << (2 * level)).insert(0, 1, 'x'); }

/// The elephant at subdivision `level` as a temporary OFF file (written
/// once, with 17 significant digits: the file holds the doubles exactly),
/// or empty when the demo data is absent.
std::filesystem::path subdivided_file(int level) {
  static std::map<int, std::filesystem::path> files;
  if (auto it = files.find(level); it != files.end()) return it->second;
  if (!std::filesystem::exists(elephant_path())) return {};
  const geometry::TriangleMesh mesh = geometry::subdivide_midpoint(geometry::import_mesh(elephant_path()), level);
  const auto path = std::filesystem::temp_directory_path() /
                    ("inertigrasp-resolution-" + std::to_string(getpid()) + "-" + label(level) + ".off");
  std::ofstream out(path);
  out << std::setprecision(17) << "OFF\n" << mesh.vertices.size() << ' ' << mesh.triangles.size() << " 0\n";
  for (const Eigen::Vector3d& v : mesh.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const geometry::Triangle& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  if (!out) throw std::runtime_error("resolution_bench: cannot write " + path.string());
  return files[level] = path;
}

void remove_files() {
  for (int level : kLevels) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("inertigrasp-resolution-" + std::to_string(getpid()) + "-" + label(level) + ".off");
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
}

geometry::GraspObjectOptions object_options() {
  geometry::GraspObjectOptions options;
  options.longest_side = 0.12;
  return options;
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

long max_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

/// Child mode (`--load FILE`): the peak resident memory of one load above
/// the process's baseline, in kB, on stdout.
int load_and_report(const char* file) {
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  const long baseline = max_rss_kb();
  const auto object = geometry::GraspObject::load(file, object_options());
  std::printf("%ld\n", max_rss_kb() - baseline);
  return object->mesh().num_triangles() > 0 ? 0 : 1;
}

/// Runs this program in child mode on `file`; the kB it reports, or -1.
long peak_kb_of_load(const std::filesystem::path& file) {
  // Appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on a
  // chain of + starting from a literal.
  std::string command = "'";
  command += std::filesystem::read_symlink("/proc/self/exe").string();
  command += "' --load '";
  command += file.string();
  command += "'";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return -1;
  long kb = -1;
  if (std::fscanf(pipe, "%ld", &kb) != 1) kb = -1;
  return pclose(pipe) == 0 ? kb : -1;
}

void BM_Preprocess(benchmark::State& state, int level, int threads) {
  const std::filesystem::path file = subdivided_file(level);
  if (file.empty()) return state.SkipWithError(("skipped: " + elephant_path().string() + " not found").c_str());
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  geometry::PreprocessingTimes sum;
  std::size_t facets = 0;
  for (auto _ : state) {
    const auto object = geometry::GraspObject::load(file, object_options());
    const geometry::PreprocessingTimes& t = object->times();
    sum.import += t.import, sum.repair += t.repair, sum.mass += t.mass, sum.rays += t.rays, sum.features += t.features,
        sum.total += t.total;
    facets = object->mesh().num_triangles();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["facets"] = static_cast<double>(facets);
  state.counters["import_ms"] = 1e3 * sum.import / n;
  state.counters["repair_ms"] = 1e3 * sum.repair / n;
  state.counters["mass_ms"] = 1e3 * sum.mass / n;
  state.counters["rays_ms"] = 1e3 * sum.rays / n;
  state.counters["features_ms"] = 1e3 * sum.features / n;
  state.counters["ns_per_facet"] = 1e9 * sum.total / n / static_cast<double>(facets);
  if (threads > 1) return;  // the memory is the one-thread load's
  const long kb = peak_kb_of_load(file);
  state.counters["peak_bytes_per_facet"] =
      kb < 0 ? -1.0 : 1024.0 * static_cast<double>(kb) / static_cast<double>(facets);
}

void BM_Plan(benchmark::State& state, int level) {
  const std::filesystem::path file = subdivided_file(level);
  if (file.empty()) return state.SkipWithError(("skipped: " + elephant_path().string() + " not found").c_str());
  const planner::Planner planner(geometry::GraspObject::load(file, object_options()),
                                 planner::builtin_gripper("two-finger-three-contact"), planner::Environment{});
  planner::PlanOptions options;
  options.threads = 1;
  (void)planner.plan(options);  // the per-object setup and the reference tree, outside the timing
  planner::PlanResult last;
  std::uint64_t candidates = 0;
  double cpu_seconds = 0.0;  // of this thread, which runs the whole plan with threads = 1
  for (auto _ : state) {
    const double start = thread_cpu_seconds();
    last = planner.plan(options);
    cpu_seconds += thread_cpu_seconds() - start;
    candidates += last.stats.candidates;
  }
  const planner::PlanStats& s = last.stats;
  const double per = 1e6 / static_cast<double>(std::max<std::uint64_t>(s.candidates, 1));
  state.SetItemsProcessed(static_cast<std::int64_t>(candidates));
  state.counters["facets"] = static_cast<double>(planner.object().mesh().num_triangles());
  state.counters["candidates"] = static_cast<double>(s.candidates);
  state.counters["us_per_candidate"] =
      1e6 * cpu_seconds / static_cast<double>(std::max<std::uint64_t>(candidates, 1));
  state.counters["us_generate"] = per * s.generate_seconds;
  state.counters["us_collision"] = per * s.collision_seconds;
  state.counters["us_closure"] = per * s.closure_seconds;
  state.counters["us_quality"] = per * s.quality_seconds;
  state.counters["best_quality"] = last.grasps.empty() ? 0.0 : last.grasps.front().score;
}

/// The elephant at `level`, scaled as the planner sees it (longest side
/// 0.12 m), in memory; empty when the demo data is absent.
const geometry::TriangleMesh& scaled_mesh(int level) {
  static std::map<int, geometry::TriangleMesh> meshes;
  if (auto it = meshes.find(level); it != meshes.end()) return it->second;
  geometry::TriangleMesh mesh;
  if (std::filesystem::exists(elephant_path())) {
    mesh = geometry::subdivide_midpoint(geometry::import_mesh(elephant_path()), level);
    const geometry::Box3 box = geometry::bounding_box(mesh);
    const double factor = 0.12 / (box.max - box.min).maxCoeff();
    for (Eigen::Vector3d& v : mesh.vertices) v = factor * (v - box.min);
  }
  return meshes[level] = std::move(mesh);
}

/// A fingertip-like query: a point `height` above a surface point of the
/// original facets (the same points at every level), and the triangle that
/// answers the same query 0.5 mm away, as the march's hint.
struct FingertipQuery {
  Eigen::Vector3d p;
  std::uint32_t hint;
};

template <class Search>
std::vector<FingertipQuery> fingertip_queries(const Search& search, double height) {
  const geometry::TriangleMesh& original = scaled_mesh(0);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, original.num_triangles() - 1);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> g;
  std::vector<FingertipQuery> queries;
  while (queries.size() < 2000) {
    const std::size_t f = pick(rng);
    const Eigen::Vector3d n = geometry::area_vector(original, f).normalized();
    double a = u01(rng), b = u01(rng);
    if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
    const Eigen::Vector3d on = original.corner(f, 0) + a * (original.corner(f, 1) - original.corner(f, 0)) +
                               b * (original.corner(f, 2) - original.corner(f, 0));
    const Eigen::Vector3d p = on + height * n;
    const Eigen::Vector3d before = p + 5e-4 * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    geometry::detail::ClosestCandidate best{std::numeric_limits<double>::infinity(), 0, Eigen::Vector3d::Zero()};
    search.closest(before, std::numeric_limits<double>::infinity(), best);
    queries.push_back({p, best.triangle});
  }
  return queries;
}

/// Closest/<search>/xN/<height in mm>: the hinted closest-point query of
/// the fingertip march, by the Embree reference or the patch tree.
template <class Search>
void BM_Closest(benchmark::State& state, int level, double height) {
  const geometry::TriangleMesh& mesh = scaled_mesh(level);
  if (mesh.triangles.empty())
    return state.SkipWithError(("skipped: " + elephant_path().string() + " not found").c_str());
  std::vector<std::uint32_t> start, faces;
  geometry::detail::vertex_faces(mesh, start, faces);
  const Search search = [&] {
    if constexpr (std::is_same_v<Search, geometry::detail::PatchTree>)
      return Search(mesh, geometry::detail::group_into_patches(mesh, start, faces));
    else return Search(mesh);
  }();
  const std::vector<FingertipQuery> queries = fingertip_queries(search, height);
  double checksum = 0.0;
  for (auto _ : state) {
    for (const FingertipQuery& q : queries) {
      const Eigen::Vector3d c = mesh.corner(q.hint, 0);
      geometry::detail::ClosestCandidate best{(c - q.p).squaredNorm(), q.hint, c};
      search.closest(q.p, std::numeric_limits<double>::infinity(), best);
      checksum += best.d2;
    }
  }
  benchmark::DoNotOptimize(checksum);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(queries.size()));
  state.counters["facets"] = static_cast<double>(mesh.num_triangles());
}

}  // namespace
}  // namespace inertigrasp

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--load") return inertigrasp::load_and_report(argv[2]);
  benchmark::Initialize(&argc, argv);
  for (int threads : {1, 2}) {
    for (int level : inertigrasp::kLevels) {
      const std::string name = (threads == 1 ? "Preprocess/" : "Preprocess2T/") + inertigrasp::label(level);
      benchmark::RegisterBenchmark(name.c_str(), [level, threads](benchmark::State& s) {
        inertigrasp::BM_Preprocess(s, level, threads);
      })->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(level >= 3 ? 1 : 5);
    }
  }
  for (int level : inertigrasp::kLevels) {
    const std::string x = inertigrasp::label(level);
    benchmark::RegisterBenchmark(("Plan/" + x).c_str(),
                                 [level](benchmark::State& s) { inertigrasp::BM_Plan(s, level); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
  }
  for (int level : inertigrasp::kLevels) {
    for (double height : {1e-3, 8e-3, 16e-3}) {
      const std::string name = inertigrasp::label(level) + "/" + std::to_string(static_cast<int>(height * 1e3)) + "mm";
      benchmark::RegisterBenchmark(("Closest/embree/" + name).c_str(), [level, height](benchmark::State& s) {
        inertigrasp::BM_Closest<inertigrasp::geometry::detail::EmbreeClosestPoints>(s, level, height);
      })->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("Closest/patch/" + name).c_str(), [level, height](benchmark::State& s) {
        inertigrasp::BM_Closest<inertigrasp::geometry::detail::PatchTree>(s, level, height);
      })->Unit(benchmark::kMicrosecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  inertigrasp::remove_files();
  return 0;
}
