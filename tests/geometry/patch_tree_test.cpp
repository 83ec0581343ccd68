// The patch tree (geometry/src/patch_tree.hpp), the ray scene's closest-point
// search, against two independent searches of the same minimum of (squared
// distance, triangle index): a loop over every triangle on small meshes, and
// the former Embree point query (closest_points_embree.hpp) on large ones,
// with answers compared bit for bit. Queries cover the planner's regime
// (points a fingertip radius above the surface, seeded with a nearby
// triangle) and the edges of it: on the surface, inside, far away, bounded
// searches that must miss, meshes far from the origin, flat patches made of
// many coplanar triangles, degenerate triangles.
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/simplify.hpp>

#include "../../geometry/src/closest_points.hpp"
#include "../../geometry/src/closest_points_embree.hpp"
#include "../../geometry/src/patch_tree.hpp"
#include "analytic_meshes.hpp"
#include "shared_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace inertigrasp::geometry {
namespace {

using detail::ClosestCandidate;
using detail::EmbreeClosestPoints;
using detail::PatchTree;

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Indexed {
  std::vector<std::uint32_t> start, faces;
  explicit Indexed(const TriangleMesh& mesh) { detail::vertex_faces(mesh, start, faces); }
};

ClosestCandidate brute_force(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  ClosestCandidate best;
  for (std::uint32_t f = 0; f < mesh.num_triangles(); ++f) {
    const Eigen::Vector3d c = detail::closest_on_triangle(p, mesh.corner(f, 0), mesh.corner(f, 1), mesh.corner(f, 2));
    const double d2 = (c - p).squaredNorm();
    if (d2 < best.d2 || (d2 == best.d2 && f < best.triangle)) best = {d2, f, c};
  }
  return best;
}

ClosestCandidate seeded(const TriangleMesh& mesh, const Eigen::Vector3d& p, std::uint32_t seed) {
  const Eigen::Vector3d c = detail::closest_on_triangle(p, mesh.corner(seed, 0), mesh.corner(seed, 1), mesh.corner(seed, 2));
  return {(c - p).squaredNorm(), seed, c};
}

// Points about the surface: above and below random triangles at heights
// from 1e-9 to 0.5 of the diagonal, moved sideways a little, and a few far
// away.
std::vector<Eigen::Vector3d> query_points(const TriangleMesh& mesh, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::uint32_t> pick(0, static_cast<std::uint32_t>(mesh.num_triangles() - 1));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> g;
  const double diagonal = bounding_box(mesh).diagonal();
  const std::array<double, 6> heights{0.0, 1e-9, 1e-4, 1e-2, 0.07, 0.5};
  std::vector<Eigen::Vector3d> points;
  while (static_cast<int>(points.size()) < n) {
    const std::uint32_t f = pick(rng);
    const Eigen::Vector3d area = area_vector(mesh, f);
    const Eigen::Vector3d normal = area.norm() > 0.0 ? Eigen::Vector3d(area.normalized()) : Eigen::Vector3d::UnitZ();
    double a = u01(rng), b = u01(rng);
    if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
    const Eigen::Vector3d on = mesh.corner(f, 0) + a * (mesh.corner(f, 1) - mesh.corner(f, 0)) +
                               b * (mesh.corner(f, 2) - mesh.corner(f, 0));
    const std::size_t k = points.size();
    const double height = heights[k % heights.size()] * diagonal * (k % 12 < 8 ? 1.0 : -1.0);
    const Eigen::Vector3d sideways(g(rng), g(rng), g(rng));
    points.push_back(on + height * normal + (k % 3 == 0 ? 0.0 : 1e-3 * diagonal) * sideways);
  }
  for (int i = 0; i < n / 50; ++i)
    points.push_back(bounding_box(mesh).max + 3.0 * diagonal * Eigen::Vector3d(g(rng), g(rng), g(rng)));
  return points;
}

void expect_same(const ClosestCandidate& a, const ClosestCandidate& b, const std::string& what) {
  EXPECT_EQ(a.d2, b.d2) << what;
  EXPECT_EQ(a.triangle, b.triangle) << what;
  EXPECT_EQ(a.point, b.point) << what;
}

// Every query four ways: unseeded and unbounded, seeded with a random
// triangle, bounded just above the answer, bounded just below it (where
// nothing may be found within reach); and the within test either side.
template <class Reference>
void expect_agreement(const TriangleMesh& mesh, const Reference& reference, int n, std::uint64_t seed,
                      const std::string& name) {
  const Indexed index(mesh);
  const PatchTree tree(mesh, detail::group_into_patches(mesh, index.start, index.faces));
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::uint32_t> pick(0, static_cast<std::uint32_t>(mesh.num_triangles() - 1));
  const std::vector<Eigen::Vector3d> points = query_points(mesh, n, seed);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& p = points[i];
    const std::string what = name + " point " + std::to_string(i);
    const ClosestCandidate expected = reference(p);
    ClosestCandidate open;
    tree.closest(p, kInf, open);
    expect_same(open, expected, what + " unseeded");
    ClosestCandidate from_seed = seeded(mesh, p, pick(rng));
    tree.closest(p, kInf, from_seed);
    expect_same(from_seed, expected, what + " seeded");
    const double d = std::sqrt(expected.d2);
    ClosestCandidate above;
    tree.closest(p, d * (1.0 + 1e-12) + 1e-300, above);
    expect_same(above, expected, what + " bounded above");
    if (d > 0.0) {
      // What a bounded search leaves may be a triangle beyond its bound
      // (the ray scene then reports none), never one within it.
      ClosestCandidate below;
      tree.closest(p, d * (1.0 - 1e-9), below);
      EXPECT_GE(below.d2, expected.d2) << what << " bounded below";
      EXPECT_FALSE(tree.any_within(p, d * (1.0 - 1e-9))) << what;
    }
    EXPECT_TRUE(tree.any_within(p, d)) << what;
  }
}

void expect_agrees_with_brute_force(const TriangleMesh& mesh, int n, std::uint64_t seed, const std::string& name) {
  expect_agreement(mesh, [&](const Eigen::Vector3d& p) { return brute_force(mesh, p); }, n, seed, name);
}

void expect_agrees_with_embree(const TriangleMesh& mesh, int n, std::uint64_t seed, const std::string& name) {
  const EmbreeClosestPoints embree(mesh);
  expect_agreement(
      mesh,
      [&](const Eigen::Vector3d& p) {
        ClosestCandidate best;
        embree.closest(p, kInf, best);
        return best;
      },
      n, seed, name);
}

TriangleMesh translated(TriangleMesh mesh, const Eigen::Vector3d& by) {
  for (Eigen::Vector3d& v : mesh.vertices) v += by;
  return mesh;
}

TEST(PatchTree, MatchesBruteForceOnAnalyticMeshes) {
  const TriangleMesh box = test::box_mesh({-0.02, -0.03, -0.04}, {0.02, 0.03, 0.04});
  expect_agrees_with_brute_force(box, 600, 1, "box");
  // Flat patches of many coplanar triangles: the case the hull bound is for.
  expect_agrees_with_brute_force(subdivide_midpoint(box, 3), 600, 2, "box x64");
  expect_agrees_with_brute_force(test::icosphere(0.05, 2), 600, 3, "icosphere");
  // Far from the origin the float boxes round by more than the triangles'
  // size: they must stay conservative.
  expect_agrees_with_brute_force(translated(test::icosphere(0.05, 2), {1000.0, -2000.0, 500.0}), 600, 4,
                                 "far icosphere");
}

TEST(PatchTree, MatchesBruteForceWithDegenerateTriangles) {
  TriangleMesh mesh = subdivide_midpoint(test::box_mesh({0, 0, 0}, {0.1, 0.1, 0.1}), 1);
  const Index a = mesh.triangles[0][0], b = mesh.triangles[0][1];
  mesh.vertices.push_back(0.5 * (mesh.vertices[a] + mesh.vertices[b]));  // on edge ab: a zero-area sliver
  const auto mid = static_cast<Index>(mesh.vertices.size() - 1);
  mesh.triangles.push_back({a, b, mid});
  mesh.triangles.push_back({a, a, a});  // a point
  expect_agrees_with_brute_force(mesh, 600, 5, "degenerate");
}

TEST(PatchTree, TiesGoToTheSmallestTriangleIndex) {
  // The centre of a cube is equally far from all six faces' centres, and a
  // face's centre lies on the shared diagonal of its two triangles.
  const TriangleMesh cube = test::box_mesh({-1, -1, -1}, {1, 1, 1});
  const Indexed index(cube);
  const PatchTree tree(cube, detail::group_into_patches(cube, index.start, index.faces));
  ClosestCandidate best;
  tree.closest(Eigen::Vector3d::Zero(), kInf, best);
  EXPECT_EQ(best.d2, 1.0);
  EXPECT_EQ(best.triangle, brute_force(cube, Eigen::Vector3d::Zero()).triangle);
}

TEST(PatchTree, MatchesTheEmbreeSearchOnRealMeshes) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(horse, "horse_gatech.ply");
  const TriangleMesh mesh = import_mesh(horse);
  expect_agrees_with_embree(mesh, 3000, 6, "horse");
  // The planner's resolution sweep in small: the same surface in 16 times
  // the triangles, each old facet a flat patch.
  expect_agrees_with_embree(subdivide_midpoint(mesh, 2), 1500, 7, "horse x16");
}

TEST(PatchTree, MatchesTheEmbreeSearchOnEverySharedMesh) {
  const std::vector<std::filesystem::path> files = test::all_shared_meshes();
  if (files.empty()) GTEST_SKIP() << "../shared/meshes is absent";
  for (const std::filesystem::path& file : files) {
    TriangleMesh mesh;
    try {
      mesh = import_mesh(file);
    } catch (const std::exception&) {
      continue;  // formats the importer refuses are its own tests' business
    }
    if (mesh.triangles.empty()) continue;
    expect_agrees_with_embree(mesh, 400, 8, file.filename().string());
  }
}

TEST(PatchTree, GroupsCoplanarTrianglesIntoOnePatch) {
  // A box subdivided 3 times: 6 faces of 128 coplanar triangles each.
  const TriangleMesh box = subdivide_midpoint(test::box_mesh({0, 0, 0}, {1, 2, 3}), 3);
  const Indexed index(box);
  const detail::PatchGrouping patches = detail::group_into_patches(box, index.start, index.faces);
  ASSERT_EQ(patches.begin.size(), 7u);
  EXPECT_DOUBLE_EQ(patches.mean_size(), 128.0);
  for (std::size_t k = 0; k < 6; ++k) {
    const Eigen::Vector3d n = area_vector(box, patches.triangles[patches.begin[k]]).normalized();
    for (std::uint32_t i = patches.begin[k]; i < patches.begin[k + 1]; ++i)
      EXPECT_NEAR(area_vector(box, patches.triangles[i]).normalized().dot(n), 1.0, 1e-12);
  }
}

TEST(PatchTree, RejectsImpossibleOptions) {
  const TriangleMesh box = test::box_mesh({0, 0, 0}, {1, 1, 1});
  const Indexed index(box);
  EXPECT_THROW((void)detail::group_into_patches(box, index.start, index.faces, 90.0), std::invalid_argument);
  detail::PatchTreeOptions options;
  options.leaf_triangles = 0;
  EXPECT_THROW(PatchTree(box, detail::group_into_patches(box, index.start, index.faces), options),
               std::invalid_argument);
  detail::PatchGrouping partial = detail::group_into_patches(box, index.start, index.faces);
  partial.triangles.pop_back();
  EXPECT_THROW(PatchTree(box, partial), std::invalid_argument);
}

}  // namespace
}  // namespace inertigrasp::geometry
