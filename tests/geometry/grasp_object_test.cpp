// GraspObject: the preprocessing bundle on analytic solids and on every mesh
// of the shared corpus (the two mass-property methods against each other on
// every mesh that repairs or wraps to a closed surface).
#include "analytic_meshes.hpp"
#include "shared_meshes.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/grasp_object.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace inertigrasp::geometry {
namespace {

TEST(GraspObject, BoxFromMeshHasMassRaysAndFeatures) {
  const TriangleMesh box = test::box_mesh({0, 0, 0}, {1, 2, 3});
  GraspObjectOptions options;
  options.mass.density = 2.0;
  const auto object = GraspObject::from_mesh(box, options, "box");
  EXPECT_EQ(object->name(), "box");
  EXPECT_NEAR(object->mass().volume, 6.0, 1e-12);
  EXPECT_NEAR(object->mass().mass, 12.0, 1e-12);
  EXPECT_TRUE(object->mass().center_of_mass.isApprox(Eigen::Vector3d(0.5, 1.0, 1.5), 1e-12));
  const auto hit = object->rays().first_hit({{0.5, 1.0, -1.0}, {0, 0, 1}});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 1.0, 1e-12);
  EXPECT_TRUE(hit->normal.isApprox(Eigen::Vector3d(0, 0, -1)));  // outward
  EXPECT_EQ(object->features().count(EdgeKind::sharp_convex), 12u);
  EXPECT_EQ(object->features().regions().size(), 6u);
  EXPECT_TRUE(object->repair_report().volume_valid);
}

TEST(GraspObject, LongestSideScalesTheObject) {
  GraspObjectOptions options;
  options.longest_side = 0.12;
  const auto object = GraspObject::from_mesh(test::box_mesh({0, 0, 0}, {1, 2, 3}), options, "box");
  EXPECT_NEAR(object->scale(), 0.04, 1e-15);
  EXPECT_NEAR(object->bounds().extent().maxCoeff(), 0.12, 1e-15);
  EXPECT_NEAR(object->mass().volume, 6.0 * std::pow(0.04, 3), 1e-18);
  options.longest_side = -1.0;
  EXPECT_THROW((void)GraspObject::from_mesh(test::box_mesh({0, 0, 0}, {1, 1, 1}), options, "box"), InputError);
}

TEST(GraspObject, InvertedInputIsOrientedOutward) {
  const auto object = GraspObject::from_mesh(test::inverted(test::box_mesh({0, 0, 0}, {1, 1, 1})), {}, "inv");
  EXPECT_TRUE(object->repair_report().orientation_reversed);
  EXPECT_NEAR(object->mass().volume, 1.0, 1e-12);
}

TEST(GraspObject, OpenMeshRefusedOrFlaggedAsTheCallerChooses) {
  TriangleMesh open = test::box_mesh({0, 0, 0}, {1, 1, 1});
  open.triangles.pop_back();
  GraspObjectOptions options;
  options.repair.wrap = WrapPolicy::Never;
  try {
    (void)GraspObject::from_mesh(open, options, "open-box");
    ADD_FAILURE() << "an open box was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("open-box"), std::string::npos) << e.what();
  }
  options.repair.require_closed = false;
  const auto flagged = GraspObject::from_mesh(open, options, "open-box");
  EXPECT_FALSE(flagged->has_mass_properties());
  EXPECT_THROW((void)flagged->mass(), InputError);
}

// Two surfaces (docs/geometry.md): a prism with one small side quad
// missing plans on its own triangles and weighs as the closed prism.
TEST(GraspObject, SmallHoleClosesTheSolidButNotTheContactSurface) {
  const TriangleMesh closed = test::prism_mesh(32, 1.0, 1.0, 8);
  TriangleMesh holed = closed;
  holed.triangles.erase(holed.triangles.begin() + 2 * (4 * 32), holed.triangles.begin() + 2 * (4 * 32) + 2);
  const auto whole = GraspObject::from_mesh(closed, {}, "prism");
  const auto object = GraspObject::from_mesh(holed, {}, "holed prism");
  EXPECT_EQ(object->repair_report().solid_source, SolidSource::HoleFilled);
  EXPECT_FALSE(object->solid_is_contact_surface());
  EXPECT_FALSE(object->mass_is_approximate());
  EXPECT_EQ(object->mesh().num_triangles(), closed.num_triangles() - 2);
  EXPECT_EQ(object->solid().num_triangles(), closed.num_triangles());
  EXPECT_EQ(object->import_report().reader, "in-memory");
  // The hole's planar quad is refilled exactly: the same mass properties.
  EXPECT_NEAR(object->mass().volume, whole->mass().volume, 1e-12 * whole->mass().volume);
  EXPECT_LT((object->mass().inertia - whole->mass().inertia).norm(), 1e-12 * whole->mass().inertia.norm());
  // Inside tests use the solid, so the hole does not open it ...
  EXPECT_TRUE(object->contains({0.0, 0.0, 0.06}));
  EXPECT_TRUE(object->contains({0.97, 0.05, 0.06}));  // just inside the hole
  EXPECT_FALSE(object->contains({1.5, 0.0, 0.0}));
  // ... while a ray out through the hole meets nothing of the object's own.
  const Eigen::Vector3d through_hole(std::cos(0.1), std::sin(0.1), 0.0);
  EXPECT_FALSE(object->rays().first_hit({{0.0, 0.0, 0.06}, through_hole}).has_value());
  EXPECT_TRUE(object->solid_rays().first_hit({{0.0, 0.0, 0.06}, through_hole}).has_value());
  EXPECT_TRUE(whole->solid_is_contact_surface());
  EXPECT_EQ(&whole->solid(), &whole->mesh());
}

// Overlapping shells: the solid is an envelope and says so.
TEST(GraspObject, OverlappingShellsGetAnApproximateSolid) {
  TriangleMesh two = test::box_mesh({0, 0, 0}, {2, 1, 1});
  const TriangleMesh other = test::box_mesh({1, 0.25, 0.25}, {3, 0.75, 0.75});
  const auto base = static_cast<Index>(two.vertices.size());
  two.vertices.insert(two.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (Triangle t : other.triangles) two.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  const auto object = GraspObject::from_mesh(two, {}, "two boxes");
  EXPECT_EQ(object->repair_report().solid_source, SolidSource::AlphaWrap);
  EXPECT_TRUE(object->mass_is_approximate());
  EXPECT_EQ(object->mesh().num_triangles(), 24u);  // both boxes' own triangles
  // The union is 2 + 2 x 0.25 - 0.25 (the overlap) = 2.25; the envelope
  // exceeds it by at most its uncertainty.
  const double uncertainty = object->repair_report().volume_uncertainty;
  EXPECT_GT(uncertainty, 0.0);
  EXPECT_GT(object->mass().volume, 2.25 - 0.01);
  EXPECT_LT(object->mass().volume, 2.25 + 1.5 * uncertainty);
}

TEST(GraspObject, MissingFileNamesTheFile) {
  try {
    (void)GraspObject::load("/nonexistent/thing.obj");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("thing.obj"), std::string::npos) << e.what();
  }
}

TEST(GraspObject, HorseIsInwardInTheFileAndOutwardAfterRepair) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(horse, "horse_gatech.ply");
  const auto object = GraspObject::load(horse);
  EXPECT_LT(object->repair_report().signed_volume_before, 0.0);
  EXPECT_TRUE(object->repair_report().orientation_reversed);
  EXPECT_GT(object->mass().volume, 0.0);
  EXPECT_NEAR(object->mass().volume, -object->repair_report().signed_volume_before,
              1e-9 * object->mass().volume);
}

// Every mesh of the shared folder ends in a GraspObject with mass properties
// (repaired or wrapped), or in an InputError that names the file. Where there
// are mass properties, Mirtich and the signed tetrahedra agree.
TEST(GraspObject, SharedCorpusMassMethodsAgree) {
  if (!test::have_shared_meshes()) GTEST_SKIP() << "../shared/meshes not found: " << test::shared_meshes_dir();
  int with_mass = 0;
  for (const auto& path : test::all_shared_meshes()) {
    SCOPED_TRACE(path.filename().string());
    std::shared_ptr<const GraspObject> object;
    try {
      object = GraspObject::load(path);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path.filename().string()), std::string::npos) << e.what();
      continue;
    }
    ASSERT_TRUE(object->has_mass_properties());
    MassOptions tetrahedra;
    tetrahedra.method = MassMethod::SignedTetrahedra;
    const MassProperties a = object->mass();
    const MassProperties b = mass_properties(object->solid(), tetrahedra);
    const double size = object->bounds().diagonal();
    EXPECT_NEAR(a.volume, b.volume, 1e-9 * a.volume);
    EXPECT_LT((a.center_of_mass - b.center_of_mass).norm(), 1e-9 * size);
    EXPECT_LT((a.inertia - b.inertia).norm(), 1e-9 * a.inertia.norm());
    ++with_mass;
  }
  EXPECT_GT(with_mass, 20) << "most shared meshes should repair or wrap to a solid";
}

}  // namespace
}  // namespace inertigrasp::geometry
