// The object's convex decomposition (simulation/convex_decomposition.hpp)
// and its Hausdorff distance (simulation/hausdorff.hpp): closed forms for
// boxes against grown, shrunk and shifted boxes; a box is one piece; an L
// needs at least two and is covered to the tolerance; on shared YCB meshes
// at 12 cm the goal of docs/simulation.md (at most 64 pieces, at most 1 % of the size);
// PreparedObject's mass at the asked density; the on-disk cache gives back
// the same pieces and survives a damaged file; InputError for bad options.
#include "analytic_meshes.hpp"
#include "cell_solids.hpp"
#include "shared_meshes.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/simulation/convex_decomposition.hpp>
#include <inertigrasp/simulation/hausdorff.hpp>
#include <inertigrasp/simulation/prepared_object.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace inertigrasp::simulation {
namespace {

ConvexPiece box_piece(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  ConvexPiece piece{test::box_mesh(min, max), (max - min).prod()};
  return piece;
}

TEST(Hausdorff, ClosedFormsForBoxesGrownShrunkAndShifted) {
  const geometry::TriangleMesh solid = test::centered_box_mesh(Eigen::Vector3d::Constant(0.1));
  const double e = 0.002;
  HausdorffOptions options;
  options.tolerance = 1e-4;
  const double width = options.tolerance * 0.1;
  struct Case {
    const char* name;
    ConvexPiece piece;
    double excess, uncovered;
  };
  const Case cases[] = {
      {"grown", box_piece(Eigen::Vector3d::Constant(-0.05 - e), Eigen::Vector3d::Constant(0.05 + e)),
       e * std::sqrt(3.0), 0.0},
      {"shrunk", box_piece(Eigen::Vector3d::Constant(-0.05 + e), Eigen::Vector3d::Constant(0.05 - e)), 0.0,
       e * std::sqrt(3.0)},
      {"shifted", box_piece(Eigen::Vector3d(-0.05 + e, -0.05, -0.05), Eigen::Vector3d(0.05 + e, 0.05, 0.05)), e, e},
  };
  for (const Case& c : cases) {
    const HausdorffResult h = hausdorff_distance(solid, std::span(&c.piece, 1), options);
    EXPECT_FALSE(h.budget_exhausted) << c.name;
    EXPECT_LE(h.excess.lower, c.excess + 1e-12) << c.name;
    EXPECT_GE(h.excess.upper, c.excess - 1e-12) << c.name;
    EXPECT_LE(h.excess.upper - h.excess.lower, width + 1e-12) << c.name;
    EXPECT_LE(h.uncovered.lower, c.uncovered + 1e-12) << c.name;
    EXPECT_GE(h.uncovered.upper, c.uncovered - 1e-12) << c.name;
    EXPECT_NEAR(h.lower, std::max(c.excess, c.uncovered), width) << c.name;
  }
}

TEST(ConvexDecomposition, BoxIsOnePieceThatIsTheBox) {
  const geometry::TriangleMesh box = test::centered_box_mesh({0.04, 0.06, 0.08});
  const ConvexDecomposition d = decompose(box);
  ASSERT_EQ(d.pieces.size(), 1u);
  EXPECT_NEAR(d.pieces[0].volume, 0.04 * 0.06 * 0.08, 1e-15);
  const HausdorffResult h = hausdorff_distance(box, d.pieces);
  EXPECT_LT(h.upper, 1e-3 * 0.08 + 1e-12);
  EXPECT_LT(h.lower, 1e-12);
}

TEST(ConvexDecomposition, LShapeNeedsTwoPiecesAndIsCoveredCloselyByThem) {
  const geometry::TriangleMesh l = test::l_shape(0.005);
  ASSERT_TRUE(geometry::mass_properties(l).volume > 0.0);
  const ConvexDecomposition d = decompose(l);
  EXPECT_GE(d.pieces.size(), 2u);
  EXPECT_LE(d.pieces.size(), 64u);
  const HausdorffResult h = hausdorff_distance(l, d.pieces);
  EXPECT_FALSE(h.budget_exhausted);
  // One hull of the whole L would reach 4 cm / sqrt(2) = 28 mm into its
  // notch; the goal is 1 % of the 6 cm size.
  EXPECT_LT(h.upper, 0.01 * 0.06) << "pieces " << d.pieces.size();
  std::cout << "L: " << d.pieces.size() << " pieces, H in [" << h.lower << ", " << h.upper << "] m, "
            << d.seconds << " s\n";
  double volume = 0.0;
  for (const ConvexPiece& p : d.pieces) volume += p.volume;
  EXPECT_GE(volume, 0.99 * geometry::mass_properties(l).volume);  // overlaps only add
}

TEST(ConvexDecomposition, SharedYcbMeshesAtTwelveCentimetresMeetTheGoal) {
  for (const char* name : {"ycb_011_banana_google16k.obj", "ycb_048_hammer_google16k.obj"}) {
    INERTIGRASP_SHARED_MESH_OR_SKIP(path, name);
    geometry::GraspObjectOptions options;
    options.longest_side = 0.12;
    const auto object = geometry::GraspObject::load(path, options);
    const auto prepared = PreparedObject::prepare(*object);
    const ConvexDecomposition& d = prepared->decomposition();
    ASSERT_TRUE(prepared->hausdorff().has_value());
    const HausdorffResult& h = *prepared->hausdorff();
    EXPECT_LE(d.pieces.size(), 64u) << name;
    EXPECT_GE(d.pieces.size(), 2u) << name;
    EXPECT_FALSE(h.budget_exhausted) << name;
    EXPECT_LE(h.upper, 0.01 * prepared->size()) << name << ": " << d.pieces.size() << " pieces";
    EXPECT_NEAR(prepared->size(), 0.12, 1e-9);
  }
}

TEST(PreparedObject, MassPropertiesAtTheSimulatedDensityAreTheLibrarys) {
  const auto object = geometry::GraspObject::from_mesh(test::centered_box_mesh({0.02, 0.04, 0.06}), {}, "box");
  const auto water = PreparedObject::prepare(*object);
  EXPECT_NEAR(water->mass().mass, default_density * 0.02 * 0.04 * 0.06, 1e-12);
  EXPECT_NEAR(water->mass().inertia(0, 0), water->mass().mass * (0.04 * 0.04 + 0.06 * 0.06) / 12.0, 1e-15);
  ObjectPhysicsOptions heavy;
  heavy.mass = 2.0;
  heavy.measure_hausdorff = false;
  const auto two_kg = PreparedObject::prepare(*object, heavy);
  EXPECT_DOUBLE_EQ(two_kg->mass().mass, 2.0);
  EXPECT_FALSE(two_kg->hausdorff().has_value());
  EXPECT_TRUE(two_kg->mass().center_of_mass.isApprox(object->mass().center_of_mass, 1e-12) ||
              two_kg->mass().center_of_mass.norm() < 1e-15);
}

TEST(PreparedObject, DecompositionCacheGivesBackTheSamePiecesAndSurvivesCorruption) {
  const auto l = geometry::GraspObject::from_mesh(test::l_shape(0.01), {}, "L");
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() / ("inertigrasp_cache_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(directory);
  ObjectPhysicsOptions options;
  options.cache_directory = directory;
  const auto first = PreparedObject::prepare(*l, options);
  EXPECT_FALSE(first->from_cache());
  const auto second = PreparedObject::prepare(*l, options);
  EXPECT_TRUE(second->from_cache());
  const auto& a = first->decomposition().pieces;
  const auto& b = second->decomposition().pieces;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].hull.vertices, b[k].hull.vertices) << k;  // 17 digits: the same doubles
    EXPECT_EQ(a[k].hull.triangles, b[k].hull.triangles) << k;
    EXPECT_EQ(a[k].volume, b[k].volume) << k;
  }
  ASSERT_TRUE(first->hausdorff() && second->hausdorff());
  EXPECT_EQ(first->hausdorff()->upper, second->hausdorff()->upper);
  EXPECT_EQ(first->hausdorff()->excess.where, second->hausdorff()->excess.where);
  // Other options: another entry.
  ObjectPhysicsOptions coarser = options;
  coarser.decomposition.max_pieces = 2;
  EXPECT_FALSE(PreparedObject::prepare(*l, coarser)->from_cache());
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(directory), std::filesystem::directory_iterator{}), 2);
  // A damaged entry is recomputed and rewritten.
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    std::ofstream damaged(entry.path(), std::ios::trunc);
    damaged << "inertigrasp-decomposition 1\nkey 0\n";
  }
  const auto recomputed = PreparedObject::prepare(*l, options);
  EXPECT_FALSE(recomputed->from_cache());
  EXPECT_EQ(recomputed->decomposition().pieces.size(), a.size());
  EXPECT_TRUE(PreparedObject::prepare(*l, options)->from_cache());
  std::filesystem::remove_all(directory);
}

TEST(ConvexDecomposition, BadOptionsAndSolidsAreInputErrors) {
  const geometry::TriangleMesh box = test::centered_box_mesh({0.04, 0.06, 0.08});
  DecompositionOptions bad;
  bad.concavity = -1.0;
  EXPECT_THROW((void)decompose(box, bad), InputError);
  bad = {};
  bad.max_pieces = 0;
  EXPECT_THROW((void)decompose(box, bad), InputError);
  bad = {};
  bad.max_excess = std::nan("");
  EXPECT_THROW((void)decompose(box, bad), InputError);
  geometry::TriangleMesh open = box;
  open.triangles.pop_back();
  EXPECT_THROW((void)decompose(open), InputError);
  ObjectPhysicsOptions both;
  both.density = 1.0;
  both.mass = 1.0;
  const auto object = geometry::GraspObject::from_mesh(box, {}, "box");
  EXPECT_THROW((void)PreparedObject::prepare(*object, both), InputError);
  ObjectPhysicsOptions negative;
  negative.density = -3.0;
  EXPECT_THROW((void)PreparedObject::prepare(*object, negative), InputError);
}

}  // namespace
}  // namespace inertigrasp::simulation
