// mass_properties(): both methods against the closed forms of docs/algorithms.md
// section 1 on analytic solids under random rigid motions up to 1e4 away,
// against each other on real meshes, and the input errors.
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/mass_properties.hpp>

#include "analytic_meshes.hpp"
#include "shared_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace inertigrasp::geometry {
namespace {

using test::box_mesh;

constexpr MassMethod kMethods[] = {MassMethod::Mirtich, MassMethod::SignedTetrahedra};

// A solid in its body frame with its closed-form unit-density properties.
struct AnalyticSolid {
  std::string name;
  TriangleMesh mesh;
  double volume;
  Eigen::Vector3d center;
  Eigen::Matrix3d inertia;  // about the CM, unit density
};

AnalyticSolid prism_solid(int sides, double radius, double height, int layers = 1) {
  const double phi = 2.0 * std::numbers::pi / sides;
  const double volume = 0.5 * sides * radius * radius * std::sin(phi) * height;
  const double radial = radius * radius * (2.0 + std::cos(phi));
  const double ixx = volume * (height * height / 12.0 + radial / 12.0);
  const double izz = volume * radial / 6.0;
  return {"prism" + std::to_string(sides) + "x" + std::to_string(layers),
          test::prism_mesh(sides, radius, height, layers), volume, Eigen::Vector3d::Zero(),
          Eigen::Vector3d(ixx, ixx, izz).asDiagonal()};
}

std::vector<AnalyticSolid> analytic_solids() {
  std::vector<AnalyticSolid> solids;
  solids.push_back({"unit cube", box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()), 1.0,
                    Eigen::Vector3d::Constant(0.5), Eigen::Matrix3d::Identity() / 6.0});
  solids.push_back({"box 1x2x3", test::centered_box_mesh(Eigen::Vector3d(1, 2, 3)), 6.0, Eigen::Vector3d::Zero(),
                    Eigen::Vector3d(6.5, 5.0, 2.5).asDiagonal()});
  Eigen::Matrix3d corner = Eigen::Matrix3d::Constant(1.0 / 480.0);
  corner.diagonal().setConstant(1.0 / 80.0);
  solids.push_back({"corner tetrahedron", test::corner_tetrahedron_mesh(), 1.0 / 6.0,
                    Eigen::Vector3d::Constant(0.25), corner});
  const double edge = 1.7;
  const double tet_volume = edge * edge * edge / (6.0 * std::numbers::sqrt2);
  solids.push_back({"regular tetrahedron", test::regular_tetrahedron_mesh(edge), tet_volume,
                    Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * tet_volume * edge * edge / 20.0});
  solids.push_back(prism_solid(3, 0.8, 1.3));
  solids.push_back(prism_solid(5, 0.8, 0.4, 2));
  solids.push_back(prism_solid(6, 1.1, 2.5, 3));
  solids.push_back(prism_solid(17, 0.6, 0.9));
  // A thin disc of 400 sides: long sliver triangles in the sides and caps.
  solids.push_back(prism_solid(400, 0.5, 0.02));
  return solids;
}

double relative_error(const Eigen::Matrix3d& actual, const Eigen::Matrix3d& expected) {
  return (actual - expected).norm() / expected.norm();
}

void expect_input_error_containing(const TriangleMesh& mesh, const MassOptions& options, const std::string& text) {
  try {
    (void)mass_properties(mesh, options);
    ADD_FAILURE() << "no InputError; expected one containing \"" << text << "\"";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(MassProperties, ClosedFormsUnderRigidMotionsBothMethods) {
  std::mt19937_64 rng(20261214);
  for (const AnalyticSolid& solid : analytic_solids()) {
    const double size = bounding_box(solid.mesh).diagonal();
    for (const double offset : {0.0, 1.0, 100.0, 1e4}) {
      for (int trial = 0; trial < 4; ++trial) {
        const Eigen::Isometry3d X = offset == 0.0 && trial == 0 ? Eigen::Isometry3d::Identity()
                                                                : test::random_rigid_transform(rng, offset);
        const TriangleMesh moved = test::transformed(solid.mesh, X);
        const Eigen::Matrix3d R = X.linear();
        const Eigen::Matrix3d expected_inertia = R * solid.inertia * R.transpose();
        for (const MassMethod method : kMethods) {
          SCOPED_TRACE(solid.name + ", " + to_string(method) + ", offset " + std::to_string(offset));
          MassOptions options;
          options.method = method;
          const MassProperties props = mass_properties(moved, options);
          EXPECT_EQ(props.method, method);
          EXPECT_FALSE(props.inverted);
          EXPECT_LE(std::abs(props.volume - solid.volume) / solid.volume, 1e-10);
          EXPECT_EQ(props.signed_volume, props.volume);
          EXPECT_DOUBLE_EQ(props.density, 1.0);
          EXPECT_DOUBLE_EQ(props.mass, props.volume);
          // Positions cannot be better than |offset| * eps in absolute terms;
          // relative to the solid's size that is still ~1e-12.
          EXPECT_LE((props.center_of_mass - X * solid.center).norm() / size, 1e-10);
          EXPECT_LE(relative_error(props.inertia, expected_inertia), 1e-10);
          EXPECT_LT(props.closure_error, 1e-12);
        }
      }
    }
  }
}

TEST(MassProperties, RecentringKeepsFarSolidsAccurate) {
  // The trap of docs/algorithms.md section 1: integrating about the world origin and
  // shifting to the CM loses digits far away. Our result must stay at the
  // ~1e-12 level while the naive shift from the origin visibly does not.
  const TriangleMesh box = test::centered_box_mesh(Eigen::Vector3d(1, 2, 3));
  std::mt19937_64 rng(7);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = test::random_rotation(rng);
  X.translation() = Eigen::Vector3d(1e4, -7e3, 4e3);
  const TriangleMesh moved = test::transformed(box, X);
  const Eigen::Matrix3d expected = X.linear() * Eigen::Vector3d(6.5, 5.0, 2.5).asDiagonal() * X.linear().transpose();
  for (const MassMethod method : kMethods) {
    SCOPED_TRACE(to_string(method));
    MassOptions options;
    options.method = method;
    EXPECT_LE(relative_error(mass_properties(moved, options).inertia, expected), 1e-11);

    const VolumeIntegrals naive = volume_integrals(moved, method, Eigen::Vector3d::Zero());
    const Eigen::Vector3d c = naive.first / naive.volume;
    const Eigen::Matrix3d s = naive.second - naive.volume * c * c.transpose();
    const Eigen::Matrix3d naive_inertia = s.trace() * Eigen::Matrix3d::Identity() - s;
    EXPECT_GT(relative_error(naive_inertia, expected), 1e-8);
  }
}

TEST(MassProperties, RawIntegralsOfUnitCubeAboutChosenOrigins) {
  // int over [0,1]^3 of x = 1/2, x^2 = 1/3, xy = 1/4; about o = (1,2,3) the
  // cube is [-1,0] x [-2,-1] x [-3,-2].
  const TriangleMesh cube = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  for (const MassMethod method : kMethods) {
    SCOPED_TRACE(to_string(method));
    const VolumeIntegrals at_origin = volume_integrals(cube, method, Eigen::Vector3d::Zero());
    EXPECT_NEAR(at_origin.volume, 1.0, 1e-15);
    EXPECT_TRUE(at_origin.first.isApprox(Eigen::Vector3d::Constant(0.5), 1e-14));
    Eigen::Matrix3d second = Eigen::Matrix3d::Constant(0.25);
    second.diagonal().setConstant(1.0 / 3.0);
    EXPECT_TRUE(at_origin.second.isApprox(second, 1e-14));
    EXPECT_LT(at_origin.vector_area.norm(), 1e-15);

    const VolumeIntegrals shifted = volume_integrals(cube, method, Eigen::Vector3d(1, 2, 3));
    const Eigen::Vector3d mid(-0.5, -1.5, -2.5);  // the cube's centre about o
    EXPECT_NEAR(shifted.volume, 1.0, 1e-14);
    EXPECT_TRUE(shifted.first.isApprox(mid, 1e-14));
    const Eigen::Matrix3d expected = mid * mid.transpose() + Eigen::Matrix3d::Identity() / 12.0;
    EXPECT_TRUE(shifted.second.isApprox(expected, 1e-14));
  }
}

TEST(MassProperties, InvertedMeshIsAnErrorUnlessAllowed) {
  const TriangleMesh box = test::centered_box_mesh(Eigen::Vector3d(1, 2, 3));
  const TriangleMesh flipped = test::inverted(box);
  for (const MassMethod method : kMethods) {
    SCOPED_TRACE(to_string(method));
    MassOptions options;
    options.method = method;
    try {
      (void)mass_properties(flipped, options);
      ADD_FAILURE() << "an inverted mesh was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("inverted (inward-facing) mesh"), std::string::npos) << e.what();
    }
    options.allow_inverted = true;
    const MassProperties props = mass_properties(flipped, options);
    EXPECT_TRUE(props.inverted);
    EXPECT_NEAR(props.volume, 6.0, 1e-13);
    EXPECT_NEAR(props.signed_volume, -6.0, 1e-13);
    EXPECT_LE(relative_error(props.inertia, Eigen::Vector3d(6.5, 5.0, 2.5).asDiagonal()), 1e-14);
  }
}

TEST(MassProperties, DensityOrMassScalesEverything) {
  const TriangleMesh box = test::centered_box_mesh(Eigen::Vector3d(1, 2, 3));
  const Eigen::Matrix3d unit_inertia = Eigen::Vector3d(6.5, 5.0, 2.5).asDiagonal();
  MassOptions options;
  options.density = 2.5;
  MassProperties props = mass_properties(box, options);
  EXPECT_DOUBLE_EQ(props.density, 2.5);
  EXPECT_NEAR(props.mass, 15.0, 1e-13);
  EXPECT_LE(relative_error(props.inertia, 2.5 * unit_inertia), 1e-14);

  options.density.reset();
  options.mass = 3.0;
  props = mass_properties(box, options);
  EXPECT_DOUBLE_EQ(props.mass, 3.0);
  EXPECT_NEAR(props.density, 0.5, 1e-15);
  EXPECT_LE(relative_error(props.inertia, 0.5 * unit_inertia), 1e-14);
  EXPECT_NEAR(props.volume, 6.0, 1e-14);

  // Finite inputs whose product leaves double range.
  MassOptions huge;
  huge.density = 1e308;  // mass 6e308 overflows
  expect_input_error_containing(box, huge, "leaves double range");
  MassOptions tiny;
  tiny.mass = 1e-320;  // density = mass / 1e30 underflows to zero
  EXPECT_THROW((void)mass_properties(test::centered_box_mesh(Eigen::Vector3d::Constant(1e10)), tiny), InputError);

  options.density = 1.0;  // both set
  EXPECT_THROW((void)mass_properties(box, options), InputError);
  for (const double bad : {-1.0, 0.0, std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()}) {
    MassOptions by_density;
    by_density.density = bad;
    EXPECT_THROW((void)mass_properties(box, by_density), InputError) << "density " << bad;
    MassOptions by_mass;
    by_mass.mass = bad;
    EXPECT_THROW((void)mass_properties(box, by_mass), InputError) << "mass " << bad;
  }
}

TEST(MassProperties, FlatCollapsedAndEmptyMeshesAreErrors) {
  for (const MassMethod method : kMethods) {
    SCOPED_TRACE(to_string(method));
    MassOptions options;
    options.method = method;
    // A closed but flat box: every triangle lies in z = 0 or pairs up.
    expect_input_error_containing(box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 0)), options,
                                  "volume is zero");
    // Nearly flat: 1e-13 thick against a unit diagonal.
    expect_input_error_containing(box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 1e-13)), options,
                                  "volume is zero");
    TriangleMesh collapsed = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
    for (Eigen::Vector3d& v : collapsed.vertices) v = Eigen::Vector3d(3, 4, 5);
    expect_input_error_containing(collapsed, options, "volume is zero");
    expect_input_error_containing(TriangleMesh{}, options, "no triangles");
  }
  // Thin but real: 1e-5 thick is accepted and exact.
  const MassProperties thin = mass_properties(box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 1e-5)));
  EXPECT_NEAR(thin.volume, 1e-5, 1e-18);
}

TEST(MassProperties, NonFiniteVertexAndBadIndexAreErrors) {
  TriangleMesh mesh = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  mesh.vertices[5].y() = std::numeric_limits<double>::quiet_NaN();
  expect_input_error_containing(mesh, {}, "non-finite");
  mesh.vertices[5].y() = std::numeric_limits<double>::infinity();
  expect_input_error_containing(mesh, {}, "non-finite");
  mesh = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  mesh.triangles[3][1] = 8;
  expect_input_error_containing(mesh, {}, "refers to vertex 8");
  EXPECT_THROW((void)volume_integrals(mesh, MassMethod::Mirtich, Eigen::Vector3d::Zero()), InputError);
}

TEST(MassProperties, CoordinatesOutOfRangeAreErrors) {
  expect_input_error_containing(box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(1e70)), {},
                                "out of range");
  expect_input_error_containing(box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(1e-70)), {},
                                "out of range");
  // Large and small but representable: exact relative results.
  for (const double s : {1e-20, 1e20}) {
    const MassProperties props = mass_properties(box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(s)));
    EXPECT_NEAR(props.volume / (s * s * s), 1.0, 1e-14) << s;
    EXPECT_LE(relative_error(props.inertia, Eigen::Matrix3d::Identity() * std::pow(s, 5) / 6.0), 1e-14) << s;
  }
}

TEST(MassProperties, OpenOrMisorientedMeshIsAnError) {
  TriangleMesh open = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  open.triangles.resize(10);  // drop the x = max face
  expect_input_error_containing(open, {}, "not closed");
  // Why: the volume of an open surface depends on the integration origin.
  for (const MassMethod method : kMethods) {
    const double v0 = volume_integrals(open, method, Eigen::Vector3d::Zero()).volume;
    const double v1 = volume_integrals(open, method, Eigen::Vector3d(2, 0, 0)).volume;
    EXPECT_GT(std::abs(v1 - v0), 0.1) << to_string(method);
  }
  TriangleMesh misoriented = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  std::swap(misoriented.triangles[4][1], misoriented.triangles[4][2]);
  expect_input_error_containing(misoriented, {}, "not closed");
  // The check can be switched off.
  MassOptions lenient;
  lenient.max_closure_error = std::numeric_limits<double>::infinity();
  EXPECT_GT(mass_properties(open, lenient).closure_error, 0.1);
  lenient.max_closure_error = -1.0;
  EXPECT_THROW((void)mass_properties(open, lenient), InputError);
}

TEST(MassProperties, BadOptionsAreErrors) {
  const TriangleMesh cube = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  for (const double bad : {-1e-3, 1.0, std::numeric_limits<double>::quiet_NaN()}) {
    MassOptions options;
    options.repeated_moment_tolerance = bad;
    expect_input_error_containing(cube, options, "repeated_moment_tolerance");
  }
  MassOptions options;
  options.max_closure_error = std::numeric_limits<double>::quiet_NaN();
  expect_input_error_containing(cube, options, "max_closure_error");
  options = {};
  options.method = static_cast<MassMethod>(7);
  expect_input_error_containing(cube, options, "unknown MassMethod");
  EXPECT_THROW((void)volume_integrals(cube, MassMethod::Mirtich, Eigen::Vector3d(0, std::nan(""), 0)), InputError);
}

TEST(MassProperties, ZeroAreaTrianglesContributeNothing) {
  // A repeated corner, a collinear triple whose cross product is only
  // rounding noise (a third of the way along the main diagonal), and a point
  // triangle: Mirtich has no usable normal for them and must not produce NaN.
  TriangleMesh mesh = test::centered_box_mesh(Eigen::Vector3d(1, 2, 3));
  const Index mid = static_cast<Index>(mesh.vertices.size());
  mesh.vertices.push_back(mesh.vertices[0] + (mesh.vertices[7] - mesh.vertices[0]) / 3.0);
  mesh.triangles.push_back({0, 0, 7});
  mesh.triangles.push_back({0, mid, 7});
  mesh.triangles.push_back({3, 3, 3});
  for (const MassMethod method : kMethods) {
    MassOptions options;
    options.method = method;
    const MassProperties props = mass_properties(mesh, options);
    EXPECT_NEAR(props.volume, 6.0, 1e-13) << to_string(method);
    EXPECT_LE(relative_error(props.inertia, Eigen::Vector3d(6.5, 5.0, 2.5).asDiagonal()), 1e-13)
        << to_string(method);
  }
}

TEST(MassProperties, MethodNames) {
  EXPECT_STREQ(to_string(MassMethod::Mirtich), "mirtich");
  EXPECT_STREQ(to_string(MassMethod::SignedTetrahedra), "signed-tetrahedra");
}

// The shared files exactly as stored (no vertex joining), through the
// project's importer.
TriangleMesh read_raw(const std::filesystem::path& path) {
  ImportOptions options;
  options.join_identical_vertices = false;
  return import_mesh(path, options);
}

TEST(MassPropertiesSharedMeshes, HorseIsInwardFacing) {
  // MANIFEST.tsv: closed and consistently oriented but globally inward.
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "horse_gatech.ply");
  const TriangleMesh horse = read_raw(path);
  ASSERT_EQ(horse.num_triangles(), 96966u);
  expect_input_error_containing(horse, {}, "inverted (inward-facing) mesh");
  const MassProperties outward = mass_properties(test::inverted(horse));
  EXPECT_FALSE(outward.inverted);
  MassOptions options;
  options.allow_inverted = true;
  for (const MassMethod method : kMethods) {
    SCOPED_TRACE(to_string(method));
    options.method = method;
    const MassProperties flipped = mass_properties(horse, options);
    EXPECT_TRUE(flipped.inverted);
    EXPECT_LT(flipped.signed_volume, 0.0);
    EXPECT_LE(std::abs(flipped.volume - outward.volume) / outward.volume, 1e-12);
    EXPECT_LE(relative_error(flipped.inertia, outward.inertia), 1e-12);
    EXPECT_LE((flipped.center_of_mass - outward.center_of_mass).norm() / bounding_box(horse).diagonal(), 1e-12);
  }
  // The CM of a horse lies inside its bounding box.
  const Box3 box = bounding_box(horse);
  EXPECT_TRUE((outward.center_of_mass.array() > box.min.array()).all());
  EXPECT_TRUE((outward.center_of_mass.array() < box.max.array()).all());
}

void expect_methods_agree(const std::string& name) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, name);
  const TriangleMesh mesh = read_raw(path);
  MassOptions options;
  options.method = MassMethod::Mirtich;
  const MassProperties mirtich = mass_properties(mesh, options);
  options.method = MassMethod::SignedTetrahedra;
  const MassProperties tetra = mass_properties(mesh, options);
  const double size = bounding_box(mesh).diagonal();
  EXPECT_GT(mirtich.volume, 0.0);
  EXPECT_LE(std::abs(mirtich.volume - tetra.volume) / mirtich.volume, 1e-12);
  EXPECT_LE((mirtich.center_of_mass - tetra.center_of_mass).norm() / size, 1e-12);
  EXPECT_LE(relative_error(mirtich.inertia, tetra.inertia), 1e-12);
  // Closed: the volume does not depend on the integration origin.
  const double far_volume =
      volume_integrals(mesh, MassMethod::Mirtich, mirtich.center_of_mass + Eigen::Vector3d::Constant(size)).volume;
  EXPECT_LE(std::abs(far_volume - mirtich.volume) / mirtich.volume, 1e-10);
}

TEST(MassPropertiesSharedMeshes, IcosphereIsIsotropicOnlyUpToFileRounding) {
  // sphere.off: a 320-triangle icosphere of radius 0.5 centred on the origin,
  // stored with 4 significant digits. Its exact inertia would be isotropic;
  // the rounding splits the moments by ~2e-4, so the default tolerance (1e-9)
  // sees three distinct moments and a looser one sees one.
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "sphere.off");
  const TriangleMesh sphere = read_raw(path);
  const MassProperties props = mass_properties(sphere);
  EXPECT_LT(props.center_of_mass.norm(), 1e-6);
  const double inscribed = 4.0 / 3.0 * std::numbers::pi * 0.125;
  EXPECT_LT(props.volume, inscribed);
  EXPECT_GT(props.volume, 0.95 * inscribed);
  const Eigen::Vector3d& l = props.principal.moments;
  EXPECT_LT((l[2] - l[0]) / l[2], 1e-3);
  EXPECT_EQ(props.principal.distinct_moments, 3);
  MassOptions loose;
  loose.repeated_moment_tolerance = 1e-3;
  EXPECT_EQ(mass_properties(sphere, loose).principal.distinct_moments, 1);
}

TEST(MassPropertiesSharedMeshes, UnrepairedDirtyMeshesAreRefused) {
  // MANIFEST.tsv: boeing.off has flipped faces and unwelded parts, wuson.off
  // has boundary edges and is globally inward. Both must be refused, not
  // given a number that depends on the integration origin.
  for (const char* name : {"boeing.off", "wuson.off"}) {
    INERTIGRASP_SHARED_MESH_OR_SKIP(path, name);
    expect_input_error_containing(read_raw(path), {}, "not closed");
  }
}

TEST(MassPropertiesSharedMeshes, MethodsAgreeOnArmadillo) { expect_methods_agree("armadillo.off"); }
TEST(MassPropertiesSharedMeshes, MethodsAgreeOnBunny) { expect_methods_agree("bunny_decimated.off"); }
TEST(MassPropertiesSharedMeshes, MethodsAgreeOnCheburashka) { expect_methods_agree("cheburashka.off"); }
TEST(MassPropertiesSharedMeshes, MethodsAgreeOnKnight) { expect_methods_agree("decimated-knight.off"); }

}  // namespace
}  // namespace inertigrasp::geometry
