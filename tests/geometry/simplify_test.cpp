// Tests of geometry/simplify.hpp: edge-collapse decimation and Loop
// subdivision keep a closed, outward mesh; counts, volumes and, for Loop on
// the octahedron, every vertex position against hand-derived values.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/simplify.hpp>

#include "analytic_meshes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace inertigrasp::geometry {
namespace {

/// Signed volume by the divergence theorem (sum of signed tetrahedra from
/// the origin); positive for a closed outward mesh.
double signed_volume(const TriangleMesh& mesh) {
  double six_v = 0.0;
  for (const Triangle& t : mesh.triangles)
    six_v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return six_v / 6.0;
}

/// Closed and consistently oriented: every directed edge appears once and
/// its reverse appears once.
bool closed_and_oriented(const TriangleMesh& mesh) {
  std::map<std::pair<Index, Index>, int> directed;
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end() || reverse->second != 1) return false;
  }
  return true;
}

/// The icosahedron subdivided `levels` times (each triangle into four) with
/// every vertex pushed onto the unit sphere: 20 * 4^levels triangles.
TriangleMesh icosphere(int levels) {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh mesh;
  mesh.vertices = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
                   {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                    {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& v : mesh.vertices) v.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<Index, Index>, Index> midpoints;
    auto midpoint = [&](Index a, Index b) {
      const auto key = std::minmax(a, b);
      if (auto it = midpoints.find(key); it != midpoints.end()) return it->second;
      mesh.vertices.push_back((mesh.vertices[a] + mesh.vertices[b]).normalized());
      const auto index = static_cast<Index>(mesh.vertices.size() - 1);
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<Triangle> finer;
    for (const Triangle& t : mesh.triangles) {
      const Index ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    mesh.triangles = std::move(finer);
  }
  return mesh;
}

/// The octahedron with vertices +-e_x, +-e_y, +-e_z, outward.
TriangleMesh octahedron() {
  TriangleMesh mesh;
  mesh.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  mesh.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return mesh;
}

TEST(SimplifyEdgeCollapse, SphereKeepsClosedOutwardAndItsVolume) {
  const TriangleMesh sphere = icosphere(4);  // 5120 triangles
  ASSERT_EQ(sphere.num_triangles(), 5120u);
  ASSERT_TRUE(closed_and_oriented(sphere));
  const double volume = signed_volume(sphere);
  EXPECT_NEAR(volume, 4.0 / 3.0 * std::numbers::pi, 0.01 * 4.0 / 3.0 * std::numbers::pi);

  for (const std::size_t target : {2000u, 600u, 100u}) {
    const TriangleMesh decimated = simplify_edge_collapse(sphere, target);
    SCOPED_TRACE(target);
    // Each collapse removes two triangles; the stop is on the edge count.
    EXPECT_LE(decimated.num_triangles(), target);
    EXPECT_GE(decimated.num_triangles() + 2, target);
    EXPECT_TRUE(closed_and_oriented(decimated));
    // Lindstrom-Turk placement preserves volume: within 3% even at 100 triangles.
    EXPECT_NEAR(signed_volume(decimated), volume, 0.03 * volume);
    // Euler characteristic of a sphere: V - E + F = 2 with E = 3F/2.
    EXPECT_EQ(2 * decimated.num_vertices(), decimated.num_triangles() + 4);
  }
}

TEST(SimplifyEdgeCollapse, AtOrBelowTheTargetIsUnchanged) {
  const TriangleMesh box = test::centered_box_mesh({1, 2, 3});
  const TriangleMesh same = simplify_edge_collapse(box, 12);
  EXPECT_EQ(same.triangles, box.triangles);
  EXPECT_EQ(same.vertices, box.vertices);
}

TEST(SubdivideLoop, OctahedronMatchesLoopsMasksByHand) {
  // Loop (1987) as CGAL implements it: an edge point is 3/8 of its ends plus
  // 1/8 of the two opposite vertices; a vertex of valence n moves to
  // (1 - a_n) v + (a_n / n) sum(neighbours), a_n = 5/8 - (3/8 + cos(2 pi/n)/4)^2.
  // On the octahedron n = 4, a_4 = 5/8 - 9/64 = 31/64, and each vertex's four
  // neighbours sum to zero, so e_x goes to 33/64 e_x. The edge (e_x, e_y) has
  // the opposite vertices +-e_z, which cancel: its point is 3/8 (e_x + e_y).
  const TriangleMesh once = subdivide_loop(octahedron(), 1);
  EXPECT_EQ(once.num_triangles(), 32u);
  ASSERT_EQ(once.num_vertices(), 18u);
  EXPECT_TRUE(closed_and_oriented(once));
  int corners = 0, edge_points = 0;
  for (const Eigen::Vector3d& v : once.vertices) {
    Eigen::Vector3d a = v.cwiseAbs();
    std::sort(a.data(), a.data() + 3);
    if (std::abs(a[2] - 33.0 / 64.0) < 1e-12 && a[1] < 1e-12) ++corners;
    if (std::abs(a[2] - 3.0 / 8.0) < 1e-12 && std::abs(a[1] - 3.0 / 8.0) < 1e-12 && a[0] < 1e-12) ++edge_points;
  }
  EXPECT_EQ(corners, 6);
  EXPECT_EQ(edge_points, 12);
  EXPECT_GT(signed_volume(once), 0.0);
}

TEST(SubdivideLoop, FacetsQuadrupleAndFinerSpheresShrinkQuadraticallyLess) {
  const TriangleMesh sphere = icosphere(2);  // 320 triangles
  const double volume = signed_volume(sphere);
  for (int steps = 1; steps <= 3; ++steps) {
    const TriangleMesh finer = subdivide_loop(sphere, steps);
    SCOPED_TRACE(steps);
    EXPECT_EQ(finer.num_triangles(), sphere.num_triangles() << (2 * steps));
    EXPECT_TRUE(closed_and_oriented(finer));
    // Loop's masks are convex combinations that pull every vertex of a
    // convex polyhedron inwards: the volume drops at every step.
    EXPECT_LT(signed_volume(finer), volume);
  }
  // The shrinkage is a second-order effect of the edge length h: the smooth
  // limit deviates from a sphere sampled with spacing h by O(h^2), so halving
  // h (one icosphere level) should cut the relative volume loss about four
  // times. Asserted with slack (< 0.4x per level) and as a bound at 1280
  // triangles.
  std::vector<double> loss;
  for (int level = 1; level <= 3; ++level) {
    const TriangleMesh control = icosphere(level);
    const double before = signed_volume(control);
    loss.push_back((before - signed_volume(subdivide_loop(control, 2))) / before);
  }
  EXPECT_GT(loss[2], 0.0);
  EXPECT_LT(loss[1], 0.4 * loss[0]);
  EXPECT_LT(loss[2], 0.4 * loss[1]);
  EXPECT_LT(loss[2], 0.015);
  // A cube is far from its smooth limit: Loop shrinks it a lot, never flips it.
  const TriangleMesh cube = test::centered_box_mesh({2, 2, 2});
  const double cube_after = signed_volume(subdivide_loop(cube, 2));
  EXPECT_LT(cube_after, 8.0 * 0.9);
  EXPECT_GT(cube_after, 0.0);
}

TEST(Simplify, BadInputGivesInputError) {
  TriangleMesh open = icosphere(1);
  open.triangles.pop_back();
  EXPECT_THROW((void)simplify_edge_collapse(open, 20), InputError);
  EXPECT_THROW((void)subdivide_loop(open, 1), InputError);
  EXPECT_THROW((void)simplify_edge_collapse(icosphere(1), 3), InputError);
  EXPECT_THROW((void)subdivide_loop(icosphere(1), 9), InputError);
  EXPECT_THROW((void)subdivide_loop(icosphere(1), -1), InputError);
  EXPECT_THROW((void)simplify_edge_collapse(TriangleMesh{}, 100), InputError);
  TriangleMesh nan = octahedron();
  nan.vertices[0].x() = std::nan("");
  EXPECT_THROW((void)subdivide_loop(nan, 1), InputError);
  // Inconsistent orientation (one face flipped) is not a manifold Surface_mesh.
  TriangleMesh flipped = octahedron();
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_THROW((void)simplify_edge_collapse(flipped, 4), InputError);
}

}  // namespace
}  // namespace inertigrasp::geometry
