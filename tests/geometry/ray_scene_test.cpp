// RayScene (Embree + double refinement) against closed forms on a box and a
// sphere, and against the independent CGAL AABB reference on random rays and
// points, analytic meshes and the real bunny of ../shared/meshes.
#include <inertigrasp/geometry/aabb_reference.hpp>
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/ray_scene.hpp>
#include <inertigrasp/geometry/simplify.hpp>

#include <shared_meshes.hpp>

#include "analytic_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace inertigrasp::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Axis-aligned box [lo, hi], 12 triangles, counter-clockwise from outside.
using test::box_mesh;  // tests/support/analytic_meshes.hpp

using test::icosphere;  // tests/support/analytic_meshes.hpp

// The shared files exactly as stored (no vertex joining), through the
// project's importer.
TriangleMesh read_raw(const std::filesystem::path& path) {
  ImportOptions options;
  options.join_identical_vertices = false;
  return import_mesh(path, options);
}

Eigen::Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Eigen::Vector3d d;
  do d = Eigen::Vector3d(g(rng), g(rng), g(rng));
  while (d.norm() < 1e-6);
  return d.normalized();
}

// ---------------------------------------------------------------- closed forms

TEST(RayScene, BoxHitFromOutsideAndInside) {
  const RayScene scene(box_mesh({0, 0, 0}, {1, 2, 3}));
  // Straight down onto the top face z = 3 from z = 5.
  auto hit = scene.first_hit({{0.25, 0.5, 5.0}, {0, 0, -1}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 2.0, 1e-15);
  EXPECT_NEAR(hit->distance, 2.0, 1e-15);
  EXPECT_NEAR((hit->point - Eigen::Vector3d(0.25, 0.5, 3.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((hit->normal - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(hit->triangle == 2 || hit->triangle == 3);
  // From inside, along +x with a non-unit direction: x = 1 at t = 0.3 / 2.
  hit = scene.first_hit({{0.7, 1.0, 1.5}, {2, 0, 0}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 0.15, 1e-15);
  EXPECT_NEAR(hit->distance, 0.3, 1e-15);
  EXPECT_NEAR((hit->normal - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-15);  // outward, not facing the ray
  // Oblique ray, checked against the plane intersection by hand: from
  // (-1, 0.5, 1) towards (1, 0.7, 1.3), the entry is x = 0 at t = 1/2.
  hit = scene.first_hit({{-1, 0.5, 1}, {2, 0.2, 0.3}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 0.5, 1e-15);
  EXPECT_NEAR((hit->point - Eigen::Vector3d(0, 0.6, 1.15)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((hit->normal - Eigen::Vector3d(-1, 0, 0)).norm(), 0.0, 1e-15);
}

TEST(RayScene, DirectionLengthOnlyScalesT) {
  // Directions far outside float range must still work: t scales by 1/|d|.
  const RayScene scene(box_mesh({0, 0, 0}, {1, 1, 1}));
  for (double length : {1e-60, 1e-3, 1.0, 1e40, 1e200}) {
    const auto hit = scene.first_hit({{0.5, 0.5, -1.0}, {0, 0, length}, 0.0, 1.5 / length});
    ASSERT_TRUE(hit) << length;
    EXPECT_NEAR(hit->t * length, 1.0, 1e-15) << length;
    EXPECT_NEAR(hit->distance, 1.0, 1e-15) << length;
    EXPECT_FALSE(scene.first_hit({{0.5, 0.5, -1.0}, {0, 0, length}, 0.0, 0.9 / length})) << length;
  }
}

TEST(RayScene, TminTmaxSelectAlongTheRay) {
  const RayScene scene(box_mesh({0, 0, 0}, {1, 1, 1}));
  const Eigen::Vector3d o(0.5, 0.5, -1.0), d(0, 0, 1);
  EXPECT_NEAR(scene.first_hit({o, d})->t, 1.0, 1e-15);            // entry z = 0
  EXPECT_NEAR(scene.first_hit({o, d, 1.5})->t, 2.0, 1e-15);       // exit z = 1
  EXPECT_FALSE(scene.first_hit({o, d, 0.0, 0.999}));              // stops short
  EXPECT_FALSE(scene.first_hit({o, d, 2.001}));                   // past the box
  EXPECT_TRUE(scene.first_hit({o, d, 0.0, 1.0}));                 // tmax inclusive
  EXPECT_FALSE(scene.first_hit({o, -d}));                         // points away
  EXPECT_FALSE(scene.first_hit({{5, 5, 5}, {1, 0, 0}}));          // misses
}

TEST(RayScene, SphereHitsFromTheCentreLieBetweenInradiusAndRadius) {
  const double r = 2.5;
  const TriangleMesh mesh = icosphere(r, 3);
  const RayScene scene(mesh);
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d d = random_unit(rng);
    const auto hit = scene.first_hit({Eigen::Vector3d::Zero(), d});
    ASSERT_TRUE(hit);
    EXPECT_LE(hit->distance, r + 1e-12);
    EXPECT_GE(hit->distance, 0.99 * r);  // 1280 triangles: inradius > 0.99 r
    // The hit lies on the plane of its triangle, and the normal points outward.
    EXPECT_NEAR(hit->normal.dot(hit->point - mesh.corner(hit->triangle, 0)), 0.0, 1e-14);
    EXPECT_GT(hit->normal.dot(d), 0.0);
  }
}

TEST(RayScene, ClosestPointOnBoxMatchesClosedForm) {
  const RayScene scene(box_mesh({0, 0, 0}, {1, 2, 3}));
  ClosestPoint c = scene.closest_point({0.5, 1.0, 3.4});  // above the top face
  EXPECT_NEAR(c.distance, 0.4, 1e-15);
  EXPECT_NEAR((c.point - Eigen::Vector3d(0.5, 1.0, 3.0)).norm(), 0.0, 1e-15);
  c = scene.closest_point({-1, -1, -1});  // beyond the corner at the origin
  EXPECT_NEAR(c.distance, std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(c.point.norm(), 0.0, 1e-15);
  c = scene.closest_point({1.5, 1.0, 4.0});  // beyond the edge x = 1, z = 3
  EXPECT_NEAR(c.distance, std::sqrt(0.25 + 1.0), 1e-15);
  c = scene.closest_point({0.9, 1.0, 1.5});  // inside, nearest face x = 1
  EXPECT_NEAR(c.distance, 0.1, 1e-15);
  EXPECT_FALSE(scene.closest_point_within({0.5, 1.0, 3.4}, 0.39));
  EXPECT_TRUE(scene.closest_point_within({0.5, 1.0, 3.4}, 0.41));
}

TEST(RayScene, ContainsOnBoxAndSphere) {
  const RayScene box(box_mesh({0, 0, 0}, {1, 2, 3}));
  EXPECT_TRUE(box.contains({0.5, 1.0, 1.5}));
  EXPECT_TRUE(box.contains({0.01, 0.01, 2.99}));
  EXPECT_FALSE(box.contains({1.5, 1.0, 1.5}));
  EXPECT_FALSE(box.contains({-0.01, 1.0, 1.5}));
  const RayScene sphere(icosphere(1.0, 2));
  std::mt19937_64 rng(3);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d d = random_unit(rng);
    EXPECT_TRUE(sphere.contains(0.9 * d));
    EXPECT_FALSE(sphere.contains(1.05 * d));
  }
}

// ------------------------------------------------------------------ bad input

TEST(RayScene, RejectsBadRaysAndMeshes) {
  const RayScene scene(box_mesh({0, 0, 0}, {1, 1, 1}));
  EXPECT_THROW((void)scene.first_hit({{kNaN, 0, 0}, {1, 0, 0}}), InputError);
  EXPECT_THROW((void)scene.first_hit({{1e19, 0, 0}, {1, 0, 0}}), InputError);  // beyond float range
  EXPECT_THROW((void)scene.closest_point({0, -1e30, 0}), InputError);
  EXPECT_FALSE(scene.first_hit({{0.5, 0.5, -1}, {0, 0, 1}, 1e300}));  // tmin past anything
  EXPECT_THROW((void)scene.first_hit({{0, 0, 0}, {0, 0, 0}}), InputError);
  EXPECT_THROW((void)scene.first_hit({{0, 0, 0}, {kInf, 0, 0}}), InputError);
  EXPECT_THROW((void)scene.first_hit({{0, 0, 0}, {1, 0, 0}, -1.0}), InputError);
  EXPECT_THROW((void)scene.first_hit({{0, 0, 0}, {1, 0, 0}, 2.0, 1.0}), InputError);
  EXPECT_THROW((void)scene.first_hit({{0, 0, 0}, {1, 0, 0}, 0.0, kNaN}), InputError);
  EXPECT_THROW((void)scene.closest_point({kNaN, 0, 0}), InputError);
  EXPECT_THROW((void)scene.closest_point_within({0, 0, 0}, -1.0), InputError);
  EXPECT_THROW((void)scene.contains({0, kInf, 0}), InputError);
  std::vector<Ray> rays(2);
  std::vector<std::optional<RayHit>> hits(1);
  EXPECT_THROW(scene.first_hits(rays, hits), InputError);

  EXPECT_THROW(RayScene(TriangleMesh{}), InputError);
  TriangleMesh bad = box_mesh({0, 0, 0}, {1, 1, 1});
  bad.vertices[3].y() = kNaN;
  EXPECT_THROW(RayScene{bad}, InputError);
  EXPECT_THROW(AabbReference{bad}, InputError);
  bad = box_mesh({0, 0, 0}, {1, 1, 1});
  bad.triangles[0][1] = 99;
  EXPECT_THROW(RayScene{bad}, InputError);
}

TEST(RayScene, DegenerateTrianglesAreNeverHitButKeepTheirIds) {
  TriangleMesh m = box_mesh({0, 0, 0}, {1, 1, 1});
  m.triangles.insert(m.triangles.begin(), Triangle{0, 0, 1});  // zero area, id 0
  const RayScene scene(m);
  const AabbReference reference(m);
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200; ++i) {
    const Ray ray{Eigen::Vector3d(0.5, 0.5, 0.5), random_unit(rng)};
    const auto a = scene.first_hit(ray);
    const auto b = reference.first_hit(ray);
    ASSERT_TRUE(a && b);
    EXPECT_NE(a->triangle, 0u);
    EXPECT_NEAR((a->point - b->point).norm(), 0.0, 1e-12);
  }
  // The zero-area triangle lies on the edge y = z = 0; its closest point is
  // legitimately the same as that of the faces sharing that edge.
  EXPECT_NEAR(scene.closest_point({0.5, -1, -1}).distance, std::sqrt(2.0), 1e-15);
}

// --------------------------------------------------- against the CGAL reference

// Compares Embree and CGAL on `n` rays: from outside aimed near the object,
// from inside the bounding box, and aimed at random surface points. A hit
// agrees when both report the same triangle, or (a ray through an edge or
// vertex) points within `tol`; t always within `tol`.
int expect_rays_agree(const TriangleMesh& mesh, int n, double tol, std::uint64_t seed, int allowed = 0) {
  const RayScene scene(mesh);
  const AabbReference reference(mesh);
  const Box3 box = bounding_box(mesh);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, mesh.num_triangles() - 1);
  auto in_box = [&](double grow) {
    const Eigen::Vector3d e = box.extent() * grow;
    const Eigen::Vector3d lo = box.center() - 0.5 * e;
    return Eigen::Vector3d(lo.x() + u01(rng) * e.x(), lo.y() + u01(rng) * e.y(), lo.z() + u01(rng) * e.z());
  };
  int hits = 0, misses = 0, same_triangle = 0, disagreements = 0;
  for (int i = 0; i < n; ++i) {
    Ray ray;
    switch (i % 3) {
      case 0:  // from outside, towards a random point of the box
        ray.origin = box.center() + 2.0 * box.diagonal() * random_unit(rng);
        ray.direction = in_box(1.2) - ray.origin;
        break;
      case 1:  // from inside the box (inside or outside the object)
        ray.origin = in_box(0.8);
        ray.direction = random_unit(rng);
        break;
      default: {  // at a random point of a random triangle
        std::size_t f = pick(rng);
        // A zero-area triangle has no interior to aim at (only an edge).
        while (area_vector(mesh, f).norm() <= 1e-12 * box.diagonal() * box.diagonal()) f = pick(rng);
        double a = u01(rng), b = u01(rng);
        if (a + b > 1) a = 1 - a, b = 1 - b;
        const Eigen::Vector3d target = mesh.corner(f, 0) + a * (mesh.corner(f, 1) - mesh.corner(f, 0)) +
                                       b * (mesh.corner(f, 2) - mesh.corner(f, 0));
        ray.origin = in_box(3.0);
        ray.direction = target - ray.origin;
      }
    }
    const auto fast = scene.first_hit(ray);
    const auto slow = reference.first_hit(ray);
    // `allowed` disagreements are tolerated on dirty meshes (the sweep
    // below): a float ray can slip past a silhouette or boundary edge the
    // double ray grazes within float rounding. Each one is printed.
    const bool disagree = fast.has_value() != slow.has_value() ||
                          (fast && ((fast->point - slow->point).norm() > tol || std::abs(fast->t - slow->t) > tol * (1 + slow->t)));
    if (disagree) {
      ++disagreements;
      const RayHit& h = fast ? *fast : *slow;
      std::cout << "  disagreement, ray " << i << ": embree " << (fast ? "hit" : "miss") << ", cgal "
                << (slow ? "hit" : "miss") << ", triangle " << h.triangle << " (u, v) = (" << h.u << ", " << h.v
                << "), cos(normal, ray) = " << h.normal.dot(ray.direction.normalized()) << "\n";
      if (allowed > 0) continue;
    }
    EXPECT_EQ(fast.has_value(), slow.has_value()) << "ray " << i;
    if (fast.has_value() != slow.has_value()) continue;
    if (!fast) {
      ++misses;
      continue;
    }
    ++hits;
    if (fast->triangle == slow->triangle) ++same_triangle;
    EXPECT_NEAR(fast->t, slow->t, tol * (1.0 + slow->t)) << "ray " << i;
    EXPECT_NEAR((fast->point - slow->point).norm(), 0.0, tol)
        << "ray " << i << ": triangles " << fast->triangle << " vs " << slow->triangle;
    EXPECT_NEAR((fast->normal - unit_normal(mesh, fast->triangle)).norm(), 0.0, 1e-15);
  }
  EXPECT_LE(disagreements, allowed);
  // Guard against a vacuous comparison: both outcomes occurred.
  EXPECT_GT(hits, n / 4);
  EXPECT_GT(misses, 0);
  EXPECT_GT(same_triangle, hits * 9 / 10);
  return disagreements;
}

void expect_closest_points_agree(const TriangleMesh& mesh, int n, double tol, std::uint64_t seed) {
  const RayScene scene(mesh);
  const AabbReference reference(mesh);
  const Box3 box = bounding_box(mesh);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.75, 0.75);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = box.center() + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(box.extent()) *
                                                 (i % 2 == 0 ? 1.0 : 3.0);
    const ClosestPoint fast = scene.closest_point(p);
    const ClosestPoint slow = reference.closest_point(p);
    EXPECT_NEAR(fast.distance, slow.distance, tol) << "point " << i;
    EXPECT_NEAR((fast.point - slow.point).norm(), 0.0, tol) << "point " << i;
    EXPECT_NEAR((fast.point - p).norm(), fast.distance, 1e-15 * (1 + fast.distance));
    // A bounded query agrees with the unbounded one on either side of the distance.
    EXPECT_TRUE(scene.closest_point_within(p, fast.distance * 1.001 + 1e-12));
    EXPECT_FALSE(scene.closest_point_within(p, fast.distance * 0.999));
  }
}

// The planner's queries: points a fingertip radius or less above the surface
// of a fine mesh, where the patch bounds (patch_tree.hpp)
// cull hardest, plain, bounded and seeded with a hint (a random triangle
// near or far: the answer must not depend on it).
void expect_near_surface_closest_points_agree(const TriangleMesh& mesh, int n, std::uint64_t seed) {
  const RayScene scene(mesh);
  const AabbReference reference(mesh);
  const double diagonal = bounding_box(mesh).diagonal();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, mesh.num_triangles() - 1);
  const std::array<double, 4> heights{1e-7, 1e-4, 1e-2, 8e-2};  // times the diagonal
  int outside = 0;
  for (int i = 0; i < n; ++i) {
    const std::size_t f = pick(rng);
    const Eigen::Vector3d area = area_vector(mesh, f);
    if (!(area.norm() > 0.0)) continue;
    double a = u01(rng), b = u01(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Eigen::Vector3d q = mesh.corner(f, 0) + a * (mesh.corner(f, 1) - mesh.corner(f, 0)) +
                              b * (mesh.corner(f, 2) - mesh.corner(f, 0));
    const double height = heights[static_cast<std::size_t>(i) % heights.size()] * diagonal * (i % 8 < 4 ? 1 : -1);
    const Eigen::Vector3d p = q + height * area.normalized() + 1e-3 * diagonal * random_unit(rng);
    const ClosestPoint slow = reference.closest_point(p);
    const ClosestPoint plain = scene.closest_point(p);
    const auto bounded = scene.closest_point_within(p, 2.0 * slow.distance + 1e-12);
    const auto hinted = scene.closest_point_within(p, 2.0 * slow.distance + 1e-12,
                                                   static_cast<std::uint32_t>(i % 2 ? f : pick(rng)));
    ASSERT_TRUE(bounded && hinted) << "point " << i;
    // Distances agree to the rounding of the coordinates (the points may
    // differ where two are equally near, on a concave mesh).
    const double rounding = 64 * std::numeric_limits<double>::epsilon() * p.cwiseAbs().maxCoeff();
    for (const ClosestPoint& fast : {plain, *bounded, *hinted}) {
      EXPECT_NEAR(fast.distance, slow.distance, rounding) << "point " << i;
      EXPECT_NEAR((fast.point - p).norm(), fast.distance, rounding) << "point " << i;
    }
    EXPECT_TRUE(scene.any_within(p, slow.distance + rounding)) << "point " << i;
    if (slow.distance > rounding) {
      EXPECT_FALSE(scene.any_within(p, slow.distance - rounding)) << "point " << i;
    }
    outside += height > 0;
  }
  EXPECT_GT(outside, n / 3);
}

TEST(RaySceneVsCgal, NearSurfaceClosestPointsOnFineMeshes) {
  expect_near_surface_closest_points_agree(icosphere(0.05, 5), 3000, 11);
  // Far from the origin the float bounds round by 6e-5, more than the
  // triangles' size (about 2 mm): they must stay lower bounds.
  TriangleMesh far = icosphere(0.05, 5);
  for (Eigen::Vector3d& v : far.vertices) v += Eigen::Vector3d(1000.0, -2000.0, 500.0);
  expect_near_surface_closest_points_agree(far, 3000, 12);
}

TEST(RaySceneVsCgal, NearSurfaceClosestPointsOnTheHorse) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "horse_gatech.ply");
  expect_near_surface_closest_points_agree(import_mesh(path), 2000, 13);
}

TEST(RaySceneVsCgal, RandomRaysOnSphere) { expect_rays_agree(icosphere(0.3, 4), 3000, 1e-9, 1); }

TEST(RaySceneVsCgal, RandomRaysOnBoxFarFromOrigin) {
  // Float rounding of coordinates near 1000 is 6e-5: the double refinement
  // must still give 1e-9.
  expect_rays_agree(box_mesh({1000, 1000, 1000}, {1001, 1002, 1003}), 3000, 1e-9, 2);
}

TEST(RaySceneVsCgal, ClosestPointsOnSphereAndBox) {
  expect_closest_points_agree(icosphere(0.3, 4), 2000, 1e-9, 3);
  expect_closest_points_agree(box_mesh({1000, 1000, 1000}, {1001, 1002, 1003}), 2000, 1e-9, 4);
}

TEST(RaySceneVsCgal, BunnyRaysAndClosestPoints) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "bunny_decimated.off");
  const TriangleMesh bunny = read_raw(path);
  ASSERT_EQ(bunny.num_triangles(), 6966u);
  expect_rays_agree(bunny, 6000, 1e-9, 5);
  expect_closest_points_agree(bunny, 3000, 1e-9, 6);
}

TEST(RaySceneVsCgal, HorseThroughTheImporter) {
  // 97k triangles, binary PLY, globally inward (normals then point inward:
  // the scene reports the mesh's own winding, it does not repair).
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "horse_gatech.ply");
  const TriangleMesh horse = import_mesh(path);
  ASSERT_GT(horse.num_triangles(), 90000u);
  expect_rays_agree(horse, 3000, 1e-9, 7);
  expect_closest_points_agree(horse, 500, 1e-9, 8);
}

// Generalised winding number (sum of signed solid angles, Van Oosterom &
// Strackee 1983): about 1 inside a closed outward mesh, 0 outside.
double winding_number(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double total = 0.0;
  for (std::size_t f = 0; f < mesh.num_triangles(); ++f) {
    const Eigen::Vector3d a = mesh.corner(f, 0) - p, b = mesh.corner(f, 1) - p, c = mesh.corner(f, 2) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(num, den);
  }
  return total / (4.0 * M_PI);
}

TEST(RayScene, ContainsAgreesWithWindingNumberOnBunny) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "bunny_decimated.off");
  const TriangleMesh bunny = read_raw(path);
  const RayScene scene(bunny);
  const Box3 box = bounding_box(bunny);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int inside = 0, checked = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d p = box.min + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(box.extent());
    const double w = winding_number(bunny, p);
    if (std::abs(w - std::round(w)) > 1e-6) continue;  // near the surface: undecided
    ++checked;
    const bool expected = std::round(w) == 1.0;
    inside += expected ? 1 : 0;
    EXPECT_EQ(scene.contains(p), expected) << "point " << i << " winding " << w;
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(checked - inside, 50);
}

// Slow sweep over every importable shared mesh (run with
// --gtest_also_run_disabled_tests): dirty meshes included, since the scene
// must agree with CGAL on any triangle soup.
TEST(RaySceneVsCgal, DISABLED_EverySharedMesh) {
  for (const auto& path : test::all_shared_meshes()) {
    TriangleMesh mesh;
    try {
      mesh = import_mesh(path);
    } catch (const InputError& e) {
      std::cout << "skip " << path.filename() << ": " << e.what() << "\n";
      continue;
    }
    SCOPED_TRACE(path.filename().string());
    std::cout << path.filename() << " " << mesh.num_triangles() << " triangles\n";
    const double tol = 1e-9 * std::max(1.0, bounding_box(mesh).diagonal());
    const int disagreements = expect_rays_agree(mesh, 20000, tol, 100, 20);  // <= 1e-3 of the rays
    std::cout << "  " << disagreements << " ray disagreements in 20000\n";
    expect_closest_points_agree(mesh, 2000, tol, 101);
  }
}

TEST(RayScene, BatchedAndParallelMatchSingleRays) {
  const TriangleMesh mesh = icosphere(1.0, 4);
  const RayScene scene(mesh);
  const RayScene high(mesh, BuildQuality::high);
  std::mt19937_64 rng(9);
  std::vector<Ray> rays(5000);
  for (Ray& r : rays) r = Ray{1.5 * random_unit(rng), random_unit(rng)};
  std::vector<std::optional<RayHit>> serial(rays.size()), parallel(rays.size());
  scene.first_hits(rays, serial, false);
  scene.first_hits(rays, parallel, true);
  int hits = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const auto single = high.first_hit(rays[i]);
    ASSERT_EQ(serial[i].has_value(), parallel[i].has_value());
    ASSERT_EQ(serial[i].has_value(), single.has_value());
    if (!serial[i]) continue;
    ++hits;
    EXPECT_EQ(serial[i]->triangle, parallel[i]->triangle);
    EXPECT_EQ(serial[i]->t, parallel[i]->t);
    EXPECT_NEAR(serial[i]->t, single->t, 1e-12);
  }
  EXPECT_GT(hits, 400);  // about 12.7% of these rays hit a unit sphere seen from 1.5
  // A bad ray inside the batch surfaces as InputError from the parallel path.
  rays[1234].direction.setZero();
  EXPECT_THROW(scene.first_hits(rays, parallel, true), InputError);
}

// The scene is shared read-only by several threads (no per-call state
// outside the stack): results must be identical to the serial ones.
void expect_concurrent_closest_points_match_serial(const TriangleMesh& mesh, double reach) {
  const RayScene scene(mesh);
  std::mt19937_64 rng(13);
  std::vector<Eigen::Vector3d> points(4000);
  for (auto& p : points) p = reach * std::uniform_real_distribution<double>(0, 1)(rng) * random_unit(rng);
  std::vector<ClosestPoint> serial, threaded(points.size());
  std::vector<char> within_serial, within_threaded(points.size());
  for (const auto& p : points) {
    serial.push_back(scene.closest_point(p));
    within_serial.push_back(scene.any_within(p, 0.9 * serial.back().distance + 0.01));
  }
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t i = t; i < points.size(); i += 4) {
        threaded[i] = scene.closest_point(points[i]);
        within_threaded[i] = scene.any_within(points[i], 0.9 * threaded[i].distance + 0.01);
      }
    });
  for (auto& th : threads) th.join();
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(serial[i].triangle, threaded[i].triangle);
    EXPECT_EQ(serial[i].distance, threaded[i].distance);
    EXPECT_EQ(within_serial[i], within_threaded[i]);
  }
}

TEST(RayScene, ConcurrentClosestPointsMatchSerial) {
  // Both closest-point searches (docs/geometry.md): a sphere's patches are
  // a triangle or two (Embree's search), a subdivided box's faces are
  // patches of 512 triangles (the patch tree).
  expect_concurrent_closest_points_match_serial(icosphere(1.0, 4), 1.7);
  expect_concurrent_closest_points_match_serial(subdivide_midpoint(box_mesh({-1, -1, -1}, {1, 1, 1}), 4), 2.5);
}

// Where several triangles are equally near (a query above a shared corner
// or on a crease), the reported one is the smallest index among them,
// whatever the hint and the search bound.
TEST(RayScene, TiesGoToTheSmallestTriangleIndex) {
  const TriangleMesh mesh = box_mesh({0, 0, 0}, {1, 1, 1});
  const RayScene scene(mesh);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(2, 0.5, 2), Eigen::Vector3d(0.5, 0.5, 0.5),
                                   Eigen::Vector3d(1, 1, 1)}) {
    std::uint32_t smallest = std::numeric_limits<std::uint32_t>::max();
    double nearest = std::numeric_limits<double>::infinity();
    for (std::uint32_t f = 0; f < mesh.num_triangles(); ++f) {
      double a = 0, b = 0;
      double best = std::numeric_limits<double>::infinity();
      for (int i = 0; i <= 200; ++i)  // a fine barycentric grid: the corner, edge and face points are on it
        for (int j = 0; i + j <= 200; ++j) {
          a = i / 200.0, b = j / 200.0;
          const Eigen::Vector3d q = mesh.corner(f, 0) + a * (mesh.corner(f, 1) - mesh.corner(f, 0)) +
                                    b * (mesh.corner(f, 2) - mesh.corner(f, 0));
          best = std::min(best, (q - p).norm());
        }
      if (best < nearest - 1e-12) nearest = best, smallest = f;
    }
    for (std::uint32_t hint = 0; hint < mesh.num_triangles(); ++hint) {
      const auto c = scene.closest_point_within(p, 10.0, hint);
      ASSERT_TRUE(c);
      EXPECT_EQ(c->triangle, smallest) << p.transpose() << " hint " << hint;
      EXPECT_NEAR(c->distance, nearest, 1e-12);
    }
    EXPECT_EQ(scene.closest_point(p).triangle, smallest);
  }
}

TEST(RayScene, MovedSceneStillAnswers) {
  RayScene a(box_mesh({0, 0, 0}, {1, 1, 1}));
  RayScene b(std::move(a));
  EXPECT_NEAR(b.first_hit({{0.5, 0.5, -1}, {0, 0, 1}})->t, 1.0, 1e-15);
  EXPECT_EQ(b.mesh().num_triangles(), 12u);
}

}  // namespace
}  // namespace inertigrasp::geometry
