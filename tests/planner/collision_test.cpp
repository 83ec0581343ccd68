// The collision filter and clearance on analytic cases: a 4 cm cube grasped
// by the paper's gripper, with every part's position known by hand, plus
// obstacles and a table at known gaps; pose validation; the backends against
// each other on random grasps; thread safety.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/ray_scene.hpp>
#include <inertigrasp/planner/collision.hpp>
#include <limits>
#include <numbers>
#include <random>
#include <thread>

#include "analytic_meshes.hpp"
#include "shared_meshes.hpp"

namespace inertigrasp::planner {
namespace {

constexpr double kHalf = 0.02;    // the object: the cube [-2 cm, 2 cm]^3
const GripperDescription kPaper;  // R_f 8 mm, R 22 mm, links 6 mm, L 70 mm, palm 9 x 9 x 3 cm

std::shared_ptr<const geometry::GraspObject> cube() {
  static const auto object =
      geometry::GraspObject::from_mesh(test::centered_box_mesh(Eigen::Vector3d::Constant(2 * kHalf)), {}, "cube");
  return object;
}

Eigen::Isometry3d frame(const Eigen::Matrix3d& R, const Eigen::Vector3d& origin) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = origin;
  return X;
}

// A paper-gripper grasp: double finger at x_G = -a (tips at y_G = +-R/2),
// opposing tip at x_G = +b, all in z_G = 0.
Grasp paper_grasp(const Eigen::Isometry3d& X_OG, double a, double b) {
  Grasp grasp;
  grasp.X_OG = X_OG;
  for (const Eigen::Vector3d& p_G : {Eigen::Vector3d(-a, 0.5 * kPaper.finger_spacing, 0),
                                     Eigen::Vector3d(-a, -0.5 * kPaper.finger_spacing, 0), Eigen::Vector3d(b, 0, 0)})
    grasp.fingertip_centers.push_back(X_OG * p_G);
  return grasp;
}

// The grasp across the x faces from above (Z_G = +Z_O): every fingertip
// touches its face, links and palm are clear.
Grasp top_grasp() {
  const double touch = kHalf + kPaper.fingertip_radius;
  return paper_grasp(Eigen::Isometry3d::Identity(), touch, touch);
}

Obstacle box_obstacle(const Eigen::Vector3d& min, const Eigen::Vector3d& max, std::string name = "box") {
  return {std::move(name), test::box_mesh(min, max), Eigen::Isometry3d::Identity()};
}

CollisionOptions all_hits(CollisionBackend backend = CollisionBackend::Fcl) {
  CollisionOptions options;
  options.first_hit_only = false;
  options.backend = backend;
  return options;
}

bool has_hit(const CollisionResult& r, GripperPartKind kind, int index, CollisionTarget target, int obstacle = -1) {
  return std::any_of(r.hits.begin(), r.hits.end(), [&](const CollisionHit& h) {
    return h.part == GripperPart{kind, index} && h.target == target && h.obstacle == obstacle;
  });
}

const CollisionBackend kBackends[] = {CollisionBackend::Fcl, CollisionBackend::EmbreeSpheres, CollisionBackend::Hybrid};

TEST(Collision, TouchingFingertipsAndAPalmAboveTheBoxAreFree) {
  const CollisionWorld world(cube(), {});
  for (const auto backend : kBackends) {
    const auto result = world.check(kPaper, top_grasp(), all_hits(backend));
    EXPECT_TRUE(result.collision_free()) << to_string(backend) << ": " << result.describe(world.environment());
  }
  // The palm's lower face is at z = 7 cm, 5 cm above the cube's top.
  const GripperBody body = gripper_body(kPaper, top_grasp());
  EXPECT_NEAR(body.palm.X_OB.translation().z() - body.palm.half_extents.z(), kPaper.finger_length, 1e-15);
}

TEST(Collision, APenetratingFingertipIsCaught) {
  const CollisionWorld world(cube(), {});
  const double touch = kHalf + kPaper.fingertip_radius;
  // The opposing tip 0.5 mm into the +x face: deeper than the 0.1 mm tolerance.
  const Grasp deep = paper_grasp(Eigen::Isometry3d::Identity(), touch, touch - 0.0005);
  // 0.05 mm into it: within the tolerance, accepted as touching.
  const Grasp shallow = paper_grasp(Eigen::Isometry3d::Identity(), touch, touch - 0.00005);
  for (const auto backend : kBackends) {
    const auto r = world.check(kPaper, deep, all_hits(backend));
    ASSERT_EQ(r.hits.size(), 1u) << to_string(backend) << ": " << r.describe(world.environment());
    EXPECT_TRUE(has_hit(r, GripperPartKind::Fingertip, 2, CollisionTarget::Object)) << to_string(backend);
    EXPECT_TRUE(world.check(kPaper, shallow, all_hits(backend)).collision_free()) << to_string(backend);
  }
}

TEST(Collision, LinksCrossingTheBoxCollideAndNothingElse) {
  // Z_G = +Y_O, X_G = +X_O (so Y_G = -Z_O); the fingertips sit 4 cm below the
  // cube in y with x = +-1 cm, so the links (up along +Y_O for 7 cm) pierce
  // it while the tips (y <= -3.2 cm) and the palm (y >= 3 cm) stay clear.
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitX();
  R.col(1) = -Eigen::Vector3d::UnitZ();
  R.col(2) = Eigen::Vector3d::UnitY();
  const Grasp grasp = paper_grasp(frame(R, {0, -0.04, 0}), 0.01, 0.01);
  const CollisionWorld world(cube(), {});
  for (const auto backend : kBackends) {
    const auto r = world.check(kPaper, grasp, all_hits(backend));
    EXPECT_EQ(r.hits.size(), 3u) << to_string(backend) << ": " << r.describe(world.environment());
    for (int i = 0; i < 3; ++i)
      EXPECT_TRUE(has_hit(r, GripperPartKind::Link, i, CollisionTarget::Object)) << to_string(backend);
  }
  // First-hit mode stops at one.
  EXPECT_EQ(world.check(kPaper, grasp).hits.size(), 1u);
}

TEST(Collision, APalmInsideABigObjectIsFoundOnlyByTheEnclosureTest) {
  // A 1 m cube: the whole gripper is inside it and crosses no triangle.
  const auto big = geometry::GraspObject::from_mesh(test::centered_box_mesh(Eigen::Vector3d::Constant(1.0)), {}, "big");
  const CollisionWorld world(big, {});
  const Grasp grasp = paper_grasp(Eigen::Isometry3d::Identity(), 0.03, 0.03);
  ASSERT_TRUE(big->rays().contains(grasp.fingertip_centers[0]));  // precondition: RayScene's inside test
  CollisionOptions surface_only = all_hits();
  surface_only.detect_enclosed = false;
  EXPECT_TRUE(world.check(kPaper, grasp, surface_only).collision_free());  // FCL meshes are surfaces
  // Every link reaches the palm, so the body is one piece and one inside
  // test (the palm centre) decides for all of it.
  for (const auto backend : kBackends) {
    const auto r = world.check(kPaper, grasp, all_hits(backend));
    EXPECT_EQ(r.hits.size(), 1u) << r.describe(world.environment());
    EXPECT_TRUE(has_hit(r, GripperPartKind::Palm, 0, CollisionTarget::Object));
  }
  // Opened wider than the palm (9 cm), the opposing finger's link ends
  // beside the palm: that finger is a piece of its own, tested by itself.
  const Grasp wide = paper_grasp(Eigen::Isometry3d::Identity(), 0.03, 0.09);
  const auto r = world.check(kPaper, wide, all_hits());
  EXPECT_EQ(r.hits.size(), 2u) << r.describe(world.environment());
  EXPECT_TRUE(has_hit(r, GripperPartKind::Fingertip, 2, CollisionTarget::Object));
  EXPECT_TRUE(has_hit(r, GripperPartKind::Palm, 0, CollisionTarget::Object));
}

TEST(Collision, AnObstacleOnThePalmCollidesWithThePalm) {
  // Palm of the top grasp: centred on the tips' mean x = -0.028 / 3, so
  // x in [-0.0543, 0.0357], y in +-0.045, z in [0.07, 0.10].
  Environment environment;
  environment.obstacles.push_back(box_obstacle({-0.01, -0.01, 0.09}, {0.01, 0.01, 0.2}, "lamp"));
  const CollisionWorld world(cube(), environment);
  for (const auto backend : kBackends) {
    const auto r = world.check(kPaper, top_grasp(), all_hits(backend));
    ASSERT_EQ(r.hits.size(), 1u) << to_string(backend) << ": " << r.describe(world.environment());
    EXPECT_TRUE(has_hit(r, GripperPartKind::Palm, 0, CollisionTarget::Obstacle, 0));
    EXPECT_EQ(r.describe(world.environment()), "palm hits the obstacle 0 'lamp'");
  }
  // Moved 1 cm above the palm it is free, at clearance 1 cm.
  Environment above;
  above.obstacles.push_back(box_obstacle({-0.01, -0.01, 0.11}, {0.01, 0.01, 0.2}));
  const CollisionWorld free_world(cube(), above);
  EXPECT_TRUE(free_world.check(kPaper, top_grasp(), all_hits()).collision_free());
  const auto c = free_world.clearance(kPaper, top_grasp());
  EXPECT_NEAR(c.distance, 0.01, 1e-9);
  EXPECT_EQ(c.part, (GripperPart{GripperPartKind::Palm, 0}));
  EXPECT_EQ(c.target, CollisionTarget::Obstacle);
}

TEST(Collision, AnObstacleEnclosingTheGripperIsFound) {
  Environment environment;
  environment.obstacles.push_back(box_obstacle({-0.5, -0.5, 0.05}, {0.5, 0.5, 0.5}, "ceiling"));
  const CollisionWorld world(cube(), environment);
  EXPECT_TRUE(world.obstacle_is_closed(0));
  const auto r = world.check(kPaper, top_grasp(), all_hits());
  // The palm is wholly inside; the links cross the obstacle's lower face.
  EXPECT_TRUE(has_hit(r, GripperPartKind::Palm, 0, CollisionTarget::Obstacle, 0)) << r.describe(environment);
  EXPECT_TRUE(has_hit(r, GripperPartKind::Link, 2, CollisionTarget::Obstacle, 0));
  EXPECT_EQ(world.clearance(kPaper, top_grasp()).distance, 0.0);
  // A room around everything: no part crosses its walls, all are inside.
  Environment room;
  room.obstacles.push_back(box_obstacle(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5), "room"));
  const CollisionWorld inside(cube(), room);
  const auto r_room = inside.check(kPaper, top_grasp(), all_hits());
  EXPECT_TRUE(has_hit(r_room, GripperPartKind::Palm, 0, CollisionTarget::Obstacle, 0)) << r_room.describe(room);
  EXPECT_EQ(inside.clearance(kPaper, top_grasp()).distance, 0.0);
  // Only the room's floor (its first 2 of 12 triangles, z = -0.5): an open
  // mesh encloses nothing, the clearance is the distance down to it.
  room.obstacles[0].mesh.triangles.resize(2);
  const CollisionWorld open(cube(), room);
  EXPECT_FALSE(open.obstacle_is_closed(0));
  EXPECT_NEAR(open.clearance(kPaper, top_grasp()).distance, 0.5 - kPaper.fingertip_radius, 1e-9);
}

TEST(Collision, ClearanceIsTheSphereToBoxGap) {
  // Obstacle box from x = 5 cm; the opposing tip's centre is at x = 2.8 cm,
  // so its sphere (R_f 8 mm) is 1.4 cm away; links are 1.6 cm away, the palm
  // (x <= 3.57 cm, z >= 7 cm against z <= 5 cm) 2.46 cm.
  Environment environment;
  environment.obstacles.push_back(box_obstacle({0.05, -0.05, -0.05}, {0.15, 0.05, 0.05}));
  const CollisionWorld world(cube(), environment);
  EXPECT_TRUE(world.check(kPaper, top_grasp(), all_hits()).collision_free());
  const auto c = world.clearance(kPaper, top_grasp());
  EXPECT_NEAR(c.distance, 0.05 - (kHalf + 2 * kPaper.fingertip_radius), 1e-9);
  EXPECT_EQ(c.part, (GripperPart{GripperPartKind::Fingertip, 2}));
  EXPECT_EQ(c.obstacle, 0);
}

TEST(Collision, ClearanceIsTheCapsuleToBoxGap) {
  // An obstacle above the tips' height (z in [3, 5] cm) from x = 5 cm: the
  // link of the opposing finger (axis x = 2.8 cm, radius 6 mm) is 1.6 cm away;
  // the tip 2.9 cm, the palm 2.46 cm.
  Environment environment;
  environment.obstacles.push_back(box_obstacle({0.05, -0.05, 0.03}, {0.15, 0.05, 0.05}));
  const CollisionWorld world(cube(), environment);
  const auto c = world.clearance(kPaper, top_grasp());
  EXPECT_NEAR(c.distance, 0.05 - (kHalf + kPaper.fingertip_radius) - kPaper.finger_radius, 1e-7);
  EXPECT_EQ(c.part, (GripperPart{GripperPartKind::Link, 2}));
}

TEST(Collision, TableBelowThePalmRejectsAndGivesClearance) {
  Environment environment;
  environment.table_height = -kHalf;  // the cube stands on the table
  const CollisionWorld world(cube(), environment);
  // From above: free; the fingertips are the lowest parts, 1.2 cm above the table.
  EXPECT_TRUE(world.check(kPaper, top_grasp(), all_hits()).collision_free());
  const auto c = world.clearance(kPaper, top_grasp());
  EXPECT_NEAR(c.distance, kHalf - kPaper.fingertip_radius, 1e-15);
  EXPECT_EQ(c.target, CollisionTarget::Table);
  // From below (Z_G = -Z_O, X_G = +X_O, Y_G = -Y_O): the palm and the links
  // are under the table.
  const Eigen::Matrix3d flip = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Grasp below = paper_grasp(frame(flip, Eigen::Vector3d::Zero()), kHalf + kPaper.fingertip_radius,
                                  kHalf + kPaper.fingertip_radius);
  const auto r = world.check(kPaper, below, all_hits());
  EXPECT_TRUE(has_hit(r, GripperPartKind::Palm, 0, CollisionTarget::Table)) << r.describe(environment);
  EXPECT_TRUE(has_hit(r, GripperPartKind::Link, 0, CollisionTarget::Table));
  EXPECT_FALSE(has_hit(r, GripperPartKind::Fingertip, 0, CollisionTarget::Table));
  EXPECT_EQ(world.clearance(kPaper, below).distance, 0.0);
}

TEST(Collision, NoObstaclesNoTableMeansInfiniteClearance) {
  const CollisionWorld world(cube(), {});
  EXPECT_EQ(world.clearance(kPaper, top_grasp()).distance, std::numeric_limits<double>::infinity());
}

TEST(Collision, PosesAndOptionsAreValidated) {
  Environment scaled;
  scaled.obstacles.push_back(box_obstacle({0, 0, 0}, {1, 1, 1}));
  scaled.obstacles[0].X_OB.linear() *= 1.01;
  EXPECT_THROW(CollisionWorld(cube(), scaled), InputError);
  try {
    validate(scaled);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a rigid pose"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("obstacle 0 'box'"), std::string::npos) << e.what();
  }
  Environment mirrored = scaled;
  mirrored.obstacles[0].X_OB = Eigen::Isometry3d::Identity();
  mirrored.obstacles[0].X_OB.linear() = Eigen::Vector3d(1, 1, -1).asDiagonal();
  EXPECT_THROW(validate(mirrored), InputError);
  Environment nan_pose = scaled;
  nan_pose.obstacles[0].X_OB = Eigen::Isometry3d::Identity();
  nan_pose.obstacles[0].X_OB.translation().x() = std::nan("");
  EXPECT_THROW(validate(nan_pose), InputError);
  Environment rotated = scaled;
  rotated.obstacles[0].X_OB =
      frame(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(), {1, 2, 3});
  EXPECT_NO_THROW(validate(rotated));
  Eigen::Matrix4d m = rotated.obstacles[0].X_OB.matrix();
  EXPECT_TRUE(rigid_pose_from_matrix(m, "m").isApprox(rotated.obstacles[0].X_OB));
  m(3, 0) = 0.5;
  EXPECT_THROW((void)rigid_pose_from_matrix(m, "m"), InputError);

  Environment empty_mesh;
  empty_mesh.obstacles.push_back({"empty", {}, Eigen::Isometry3d::Identity()});
  EXPECT_THROW(validate(empty_mesh), InputError);
  Environment bad_table;
  bad_table.table_height = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validate(bad_table), InputError);
  Environment bad_cone;
  bad_cone.approach_cone = ApproachCone{Eigen::Vector3d::Zero(), 0.5};
  EXPECT_THROW(validate(bad_cone), InputError);
  bad_cone.approach_cone = ApproachCone{Eigen::Vector3d::UnitZ(), 4.0};
  EXPECT_THROW(validate(bad_cone), InputError);
  EXPECT_THROW(CollisionWorld(nullptr, {}), InputError);

  const CollisionWorld world(cube(), {});
  CollisionOptions options;
  options.fingertip_tolerance = kPaper.fingertip_radius;
  EXPECT_THROW((void)world.check(kPaper, top_grasp(), options), InputError);
  options.fingertip_tolerance = std::nan("");
  EXPECT_THROW((void)world.check(kPaper, top_grasp(), options), InputError);
  GripperBody body = gripper_body(kPaper, top_grasp());
  body.links[1].b.z() = std::nan("");
  EXPECT_THROW((void)world.check(body), InputError);
  Grasp tilted = top_grasp();
  tilted.X_OG(0, 0) = std::nan("");
  EXPECT_THROW((void)world.check(kPaper, tilted), InputError);
  EXPECT_THROW((void)world.clearance(kPaper, tilted), InputError);
}

// An obstacle posed by a rotation and a translation is where X_OB puts it.
TEST(Collision, ObstaclePoseIsApplied) {
  Environment environment;
  Obstacle slab = box_obstacle({-0.01, -0.01, -0.001}, {0.01, 0.01, 0.001}, "slab");
  // Rotate the thin slab to stand in a vertical plane and place it on the palm.
  slab.X_OB =
      frame(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(), {0.0, 0.0, 0.085});
  environment.obstacles.push_back(slab);
  const CollisionWorld hit(cube(), environment);
  EXPECT_FALSE(hit.check(kPaper, top_grasp()).collision_free());
  // Standing, the slab spans z +- 1 cm about its centre: at z = 12 cm its
  // lower edge is 1 cm above the palm's top (z = 10 cm); lying flat it would be 1.9 cm.
  environment.obstacles[0].X_OB.translation() = Eigen::Vector3d(0.0, 0.0, 0.12);
  const CollisionWorld miss(cube(), environment);
  EXPECT_TRUE(miss.check(kPaper, top_grasp()).collision_free());
  EXPECT_NEAR(miss.clearance(kPaper, top_grasp()).distance, 0.12 - 0.01 - 0.10, 1e-9);
}

// Random grasps near the cube: random frames, random tip offsets.
std::vector<Grasp> random_grasps(int count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Grasp> grasps;
  for (int i = 0; i < count; ++i) {
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(unit(random), unit(random), unit(random), unit(random)).normalized();
    const Eigen::Vector3d origin(0.03 * unit(random), 0.03 * unit(random), 0.03 * unit(random));
    grasps.push_back(
        paper_grasp(frame(q.toRotationMatrix(), origin), 0.028 + 0.02 * unit(random), 0.028 + 0.02 * unit(random)));
  }
  return grasps;
}

std::vector<std::vector<CollisionHit>> check_all(const CollisionWorld& world, const std::vector<Grasp>& grasps,
                                                 const CollisionOptions& options) {
  std::vector<std::vector<CollisionHit>> hits;
  for (const auto& g : grasps) hits.push_back(world.check(kPaper, g, options).hits);
  return hits;
}

TEST(Collision, EmbreeSpheresIsConservativeAndHybridAgreesWithFcl) {
  Environment environment;
  environment.obstacles.push_back(box_obstacle({0.03, -0.1, -0.1}, {0.1, 0.1, 0.1}));
  const CollisionWorld world(cube(), environment);
  const auto grasps = random_grasps(300, 7);
  const auto fcl = check_all(world, grasps, all_hits(CollisionBackend::Fcl));
  const auto embree = check_all(world, grasps, all_hits(CollisionBackend::EmbreeSpheres));
  const auto hybrid = check_all(world, grasps, all_hits(CollisionBackend::Hybrid));
  int fcl_collisions = 0, extra = 0;
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    fcl_collisions += !fcl[g].empty();
    const auto contains = [](const std::vector<CollisionHit>& set, const CollisionHit& h) {
      return std::any_of(set.begin(), set.end(), [&](const CollisionHit& o) {
        return o.part == h.part && o.target == h.target && o.obstacle == h.obstacle;
      });
    };
    for (const auto& h : fcl[g]) EXPECT_TRUE(contains(embree[g], h)) << "grasp " << g << " " << to_string(h.part);
    for (const auto& h : embree[g]) extra += !contains(fcl[g], h);
    ASSERT_EQ(hybrid[g].size(), fcl[g].size()) << "grasp " << g;
    for (const auto& h : fcl[g]) EXPECT_TRUE(contains(hybrid[g], h));
  }
  // The sample must exercise both outcomes; the covers' extra hits are rare.
  EXPECT_GT(fcl_collisions, 30);
  EXPECT_LT(fcl_collisions, 290);
  EXPECT_LE(extra, 15);
}

TEST(Collision, ConcurrentQueriesMatchSerialOnes) {
  Environment environment;
  environment.obstacles.push_back(box_obstacle({0.03, -0.1, -0.1}, {0.1, 0.1, 0.1}));
  environment.table_height = -0.03;
  const CollisionWorld world(cube(), environment);
  const auto grasps = random_grasps(400, 11);
  for (const auto backend : {CollisionBackend::Fcl, CollisionBackend::EmbreeSpheres}) {
    SCOPED_TRACE(to_string(backend));
    const auto serial = check_all(world, grasps, all_hits(backend));
    std::vector<double> serial_clearance;
    for (const auto& g : grasps) serial_clearance.push_back(world.clearance(kPaper, g).distance);

    std::vector<std::vector<CollisionHit>> parallel[2];
    std::vector<double> parallel_clearance[2];
    std::vector<std::thread> threads;
    for (int t = 0; t < 2; ++t)
      threads.emplace_back([&, t] {
        for (int round = 0; round < 3; ++round) {  // repeat so that the threads overlap
          parallel[t] = check_all(world, grasps, all_hits(backend));
          parallel_clearance[t].clear();
          for (const auto& g : grasps) parallel_clearance[t].push_back(world.clearance(kPaper, g).distance);
        }
      });
    for (auto& thread : threads) thread.join();
    for (int t = 0; t < 2; ++t) {
      ASSERT_EQ(parallel[t].size(), serial.size());
      for (std::size_t g = 0; g < grasps.size(); ++g) {
        ASSERT_EQ(parallel[t][g].size(), serial[g].size()) << "thread " << t << " grasp " << g;
        for (std::size_t h = 0; h < serial[g].size(); ++h) EXPECT_EQ(parallel[t][g][h].part, serial[g][h].part);
        EXPECT_EQ(parallel_clearance[t][g], serial_clearance[g]) << "thread " << t << " grasp " << g;
      }
    }
  }
}

// Distance from p to triangle abc (Ericson, Real-Time Collision Detection,
// 5.1.5: Voronoi regions of the vertices, edges and face), the brute-force
// reference for the fingertip tests.
double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

// On a real, non-convex mesh (the decimated bunny, 7k triangles, 12 cm):
// grasps whose fingertips touch the surface where rays from the centre of
// mass leave it. Fingertip verdicts of both backends must equal the brute
// force over all triangles; the Embree covers must include every FCL hit.
TEST(Collision, BunnyTouchingGraspsAgreeWithBruteForce) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "bunny_decimated.off");
  geometry::GraspObjectOptions options;
  options.longest_side = 0.12;
  const auto bunny = geometry::GraspObject::load(path, options);
  const CollisionWorld world(bunny, {});
  std::mt19937 random(3);
  std::normal_distribution<double> gauss;
  const Eigen::Vector3d cm = bunny->mass().center_of_mass;
  const geometry::TriangleMesh& mesh = bunny->mesh();
  const double shrunk = kPaper.fingertip_radius - CollisionOptions{}.fingertip_tolerance;
  int graded = 0, tip_hits = 0, free_grasps = 0;
  for (int g = 0; g < 150; ++g) {
    const Eigen::Vector3d x = Eigen::Vector3d(gauss(random), gauss(random), gauss(random)).normalized();
    const Eigen::Vector3d z = x.unitOrthogonal(), y = z.cross(x);
    Grasp grasp;
    grasp.X_OG.linear() << x, y, z;
    grasp.X_OG.translation() = cm;
    bool ok = true;
    const double half = 0.5 * kPaper.finger_spacing;
    using Ray = std::pair<Eigen::Vector3d, Eigen::Vector3d>;  // origin, direction
    for (const Ray& ray : {Ray(cm + half * y, -x), Ray(cm - half * y, -x), Ray(cm, x)}) {
      const auto hit = bunny->rays().first_hit({ray.first, ray.second});
      if (!hit) {
        ok = false;
        break;
      }
      grasp.fingertip_centers.push_back(hit->point + kPaper.fingertip_radius * hit->normal);
    }
    if (!ok) continue;
    ++graded;
    const auto fcl = world.check(kPaper, grasp, all_hits(CollisionBackend::Fcl));
    const auto embree = world.check(kPaper, grasp, all_hits(CollisionBackend::EmbreeSpheres));
    free_grasps += fcl.collision_free();
    for (int i = 0; i < 3; ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t f = 0; f < mesh.num_triangles(); ++f)
        nearest = std::min(nearest, point_triangle_distance(grasp.fingertip_centers[static_cast<std::size_t>(i)],
                                                            mesh.corner(f, 0), mesh.corner(f, 1), mesh.corner(f, 2)));
      if (std::abs(nearest - shrunk) < 1e-9) continue;  // on the boundary: either verdict is right
      const bool expected = nearest < shrunk;
      tip_hits += expected;
      EXPECT_EQ(has_hit(fcl, GripperPartKind::Fingertip, i, CollisionTarget::Object), expected) << g << " " << i;
      EXPECT_EQ(has_hit(embree, GripperPartKind::Fingertip, i, CollisionTarget::Object), expected) << g << " " << i;
    }
    for (const auto& h : fcl.hits)
      EXPECT_TRUE(has_hit(embree, h.part.kind, h.part.index, h.target, h.obstacle)) << g << " " << to_string(h.part);
  }
  EXPECT_GT(graded, 100);
  EXPECT_GT(tip_hits, 0);     // some fingertips penetrate elsewhere (the bunny is not convex)
  EXPECT_GT(free_grasps, 0);  // and some grasps are free
}

// The queries the collision filter and the fingertip marches rely on
// (RayScene::any_within, hinted closest_point_within) against brute force
// over every triangle of a fine, rotated faceted cylinder: any_within is
// closest_point_within(...).has_value(), a hint never changes the distance.
TEST(Collision, AnyWithinAndHintedClosestPointsMatchBruteForce) {
  std::mt19937_64 rng(7);
  const geometry::TriangleMesh mesh =
      test::transformed(test::prism_mesh(48, 0.03, 0.08, 24), test::random_rigid_transform(rng, 0.05));
  const geometry::RayScene scene(mesh);
  const geometry::Box3 box = geometry::bounding_box(mesh);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<std::uint32_t> any_triangle(0, static_cast<std::uint32_t>(mesh.num_triangles() - 1));
  int near_misses = 0, near_hits = 0;
  for (int i = 0; i < 300; ++i) {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) p[k] = box.min[k] - 0.02 + (box.extent()[k] + 0.04) * unit(rng);
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < mesh.num_triangles(); ++f)
      nearest = std::min(nearest, point_triangle_distance(p, mesh.corner(f, 0), mesh.corner(f, 1), mesh.corner(f, 2)));
    const geometry::ClosestPoint plain = scene.closest_point(p);
    EXPECT_NEAR(plain.distance, nearest, 1e-12) << i;
    const auto hinted = scene.closest_point_within(p, std::numeric_limits<double>::infinity(), any_triangle(rng));
    ASSERT_TRUE(hinted.has_value()) << i;
    EXPECT_EQ(hinted->distance, plain.distance) << i;
    // Just inside and just outside the distance, and at random radii.
    EXPECT_TRUE(scene.any_within(p, nearest * (1.0 + 1e-9))) << i;
    near_hits += scene.any_within(p, nearest * (1.0 + 1e-9));
    EXPECT_FALSE(scene.any_within(p, nearest * (1.0 - 1e-9))) << i;
    near_misses += !scene.any_within(p, nearest * (1.0 - 1e-9));
    const double r = 0.03 * unit(rng);
    EXPECT_EQ(scene.any_within(p, r), scene.closest_point_within(p, r).has_value()) << i << " r " << r;
    const auto within = scene.closest_point_within(p, r, any_triangle(rng));
    EXPECT_EQ(within.has_value(), nearest <= r) << i;
    if (within) {
      EXPECT_EQ(within->distance, plain.distance) << i;
    }
  }
  EXPECT_EQ(near_hits, 300);
  EXPECT_EQ(near_misses, 300);
  EXPECT_THROW((void)scene.closest_point_within(Eigen::Vector3d::Zero(), 1.0,
                                                static_cast<std::uint32_t>(mesh.num_triangles())),
               InputError);
  EXPECT_THROW((void)scene.any_within(Eigen::Vector3d::Zero(), -1.0), InputError);
  EXPECT_THROW((void)scene.any_within(Eigen::Vector3d(NAN, 0, 0), 1.0), InputError);
}

}  // namespace
}  // namespace inertigrasp::planner
