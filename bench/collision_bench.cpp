// Collision-filter throughput: the three backends of CollisionWorld (FCL
// BVHModel<OBBRSS>; Embree closest-point sphere covers; the hybrid, Embree
// for the fingertips and FCL for links and palm) on grasps of the paper's
// gripper whose fingertips touch the surface, as a generator produces them.
// Objects: the horse of ../shared/meshes (97k triangles, scaled to 12 cm)
// when present, else a 16k-triangle faceted cylinder; and a 12-triangle box.
// Items per second = grasp checks per second (one thread).
//
//   build/bench/collision_bench --benchmark_min_time=1
#include "analytic_meshes.hpp"

#include <inertigrasp/planner/collision.hpp>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <vector>

namespace inertigrasp::planner {
namespace {

const GripperDescription kPaper;

std::shared_ptr<const geometry::GraspObject> load_object(int which) {
  if (which == 0) {
    const auto horse = std::filesystem::path(INERTIGRASP_SHARED_MESHES) / "horse_gatech.ply";
    geometry::GraspObjectOptions options;
    options.longest_side = 0.12;
    if (std::filesystem::exists(horse)) return geometry::GraspObject::load(horse, options);
    return geometry::GraspObject::from_mesh(test::prism_mesh(1000, 0.03, 0.1, 7), options, "cylinder");
  }
  return geometry::GraspObject::from_mesh(test::centered_box_mesh(Eigen::Vector3d::Constant(0.04)), {}, "box");
}

const geometry::GraspObject& object(int which) {
  static const std::shared_ptr<const geometry::GraspObject> objects[2] = {load_object(0), load_object(1)};
  return *objects[which];
}

std::shared_ptr<const geometry::GraspObject> object_ptr(int which) {
  static const std::shared_ptr<const geometry::GraspObject> objects[2] = {load_object(0), load_object(1)};
  return objects[which];
}

// Touching grasps: X_G a random direction through the centre of mass, the
// opposing fingertip on the hit along +X_G, the double finger's tips on the
// hits along -X_G from the centre shifted by +-R/2 along Y_G; each centre at
// R_f along the outward normal.
std::vector<Grasp> touching_grasps(const geometry::GraspObject& obj, int count) {
  std::mt19937_64 random(42);
  std::normal_distribution<double> gauss;
  const Eigen::Vector3d cm = obj.mass().center_of_mass;
  std::vector<Grasp> grasps;
  while (static_cast<int>(grasps.size()) < count) {
    const Eigen::Vector3d x = Eigen::Vector3d(gauss(random), gauss(random), gauss(random)).normalized();
    const Eigen::Vector3d z = x.unitOrthogonal();
    const Eigen::Vector3d y = z.cross(x);
    Grasp grasp;
    grasp.X_OG.linear() << x, y, z;
    grasp.X_OG.translation() = cm;
    bool ok = true;
    const auto tip = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& direction) {
      const auto hit = obj.rays().first_hit({from, direction});
      if (!hit) return (ok = false, Eigen::Vector3d(Eigen::Vector3d::Zero()));
      return Eigen::Vector3d(hit->point + kPaper.fingertip_radius * hit->normal);
    };
    const double half = 0.5 * kPaper.finger_spacing;
    grasp.fingertip_centers = {tip(cm + half * y, -x), tip(cm - half * y, -x), tip(cm, x)};
    if (ok) grasps.push_back(grasp);
  }
  return grasps;
}

void run(benchmark::State& state, CollisionBackend backend, bool enclosed) {
  const int which = static_cast<int>(state.range(0));
  const CollisionWorld world(object_ptr(which), {});
  const auto grasps = touching_grasps(object(which), 1024);
  CollisionOptions options;
  options.backend = backend;
  options.detect_enclosed = enclosed;
  benchmark::DoNotOptimize(world.check(kPaper, grasps[0], options));  // builds the lazy FCL BVH, untimed
  std::size_t i = 0, free = 0;
  for (auto _ : state) {
    const auto result = world.check(kPaper, grasps[i++ & 1023], options);
    free += result.collision_free();
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["free_fraction"] = static_cast<double>(free) / static_cast<double>(state.iterations());
  state.counters["triangles"] = static_cast<double>(object(which).mesh().num_triangles());
}

void BM_CheckFcl(benchmark::State& s) { run(s, CollisionBackend::Fcl, true); }
void BM_CheckFclSurfaceOnly(benchmark::State& s) { run(s, CollisionBackend::Fcl, false); }
void BM_CheckEmbreeSpheres(benchmark::State& s) { run(s, CollisionBackend::EmbreeSpheres, true); }
void BM_CheckEmbreeSpheresSurfaceOnly(benchmark::State& s) { run(s, CollisionBackend::EmbreeSpheres, false); }
void BM_CheckHybrid(benchmark::State& s) { run(s, CollisionBackend::Hybrid, true); }
void BM_CheckHybridSurfaceOnly(benchmark::State& s) { run(s, CollisionBackend::Hybrid, false); }
BENCHMARK(BM_CheckFcl)->Arg(0)->Arg(1);
BENCHMARK(BM_CheckFclSurfaceOnly)->Arg(0)->Arg(1);
BENCHMARK(BM_CheckEmbreeSpheres)->Arg(0)->Arg(1);
BENCHMARK(BM_CheckEmbreeSpheresSurfaceOnly)->Arg(0)->Arg(1);
BENCHMARK(BM_CheckHybrid)->Arg(0)->Arg(1);
BENCHMARK(BM_CheckHybridSurfaceOnly)->Arg(0)->Arg(1);

// Clearance against one obstacle (the box, moved next to the object).
void BM_Clearance(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  Environment environment;
  const geometry::Box3 box = object(which).bounds();
  Eigen::Vector3d min = box.min, max = box.max;
  min.x() = box.max.x() + 0.02;
  max.x() = min.x() + 0.05;
  environment.obstacles.push_back({"wall", test::box_mesh(min, max), Eigen::Isometry3d::Identity()});
  environment.table_height = box.min.z() - 0.01;  // 1 cm below the object
  const CollisionWorld world(object_ptr(which), environment);
  const auto grasps = touching_grasps(object(which), 1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(world.clearance(kPaper, grasps[i++ & 1023]));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_Clearance)->Arg(0)->Arg(1);

// Building the world and its object's FCL BVH (forced by one Fcl query);
// the object's Embree scene is built with the GraspObject and not counted.
void BM_BuildWorldWithFclObject(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const auto grasp = touching_grasps(object(which), 1).front();
  CollisionOptions options;
  options.backend = CollisionBackend::Fcl;
  for (auto _ : state) {
    const CollisionWorld world(object_ptr(which), {});
    benchmark::DoNotOptimize(world.check(kPaper, grasp, options));
  }
}
BENCHMARK(BM_BuildWorldWithFclObject)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace inertigrasp::planner

BENCHMARK_MAIN();
