// Precision of the mesh readers (import.hpp): a CAD part far from the origin
// keeps its digits through every double-precision reader, bit for bit, and
// its mass properties match the closed forms; the single-precision paths
// (binary STL, float PLY properties, assimp) are reported as such and are
// measurably worse. Closed forms: a 1 x 2 x 3 box (mass 6 at density 1,
// principal moments 2.5, 5, 6.5), and Tonon's tetrahedron (J. Math. Stat.
// 2005, the worked example: inertia to the 5 decimals printed there;
// docs/algorithms.md section 1).
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/mass_properties.hpp>
#include <inertigrasp/geometry/repair.hpp>

#include <analytic_meshes.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <string>

namespace ig = inertigrasp::geometry;
namespace fs = std::filesystem;

namespace {

std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string off_text(const ig::TriangleMesh& m) {
  std::string s = "OFF\n" + std::to_string(m.num_vertices()) + " " + std::to_string(m.num_triangles()) + " 0\n";
  for (const auto& v : m.vertices) s += number(v.x()) + " " + number(v.y()) + " " + number(v.z()) + "\n";
  for (const auto& t : m.triangles)
    s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return s;
}

std::string obj_text(const ig::TriangleMesh& m) {
  std::string s = "# written by import_precision_test\no part\n";
  for (const auto& v : m.vertices) s += "v " + number(v.x()) + " " + number(v.y()) + " " + number(v.z()) + "\n";
  for (const auto& t : m.triangles)
    s += "f " + std::to_string(t[0] + 1) + "//1 " + std::to_string(t[1] + 1) + "//1 " + std::to_string(t[2] + 1) + "//1\n";
  return s;
}

std::string ply_ascii_text(const ig::TriangleMesh& m) {
  std::string s = "ply\nformat ascii 1.0\ncomment double vertices\nelement vertex " + std::to_string(m.num_vertices()) +
                  "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                  std::to_string(m.num_triangles()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : m.vertices) s += number(v.x()) + " " + number(v.y()) + " " + number(v.z()) + "\n";
  for (const auto& t : m.triangles)
    s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return s;
}

template <class T>
void put(std::string& s, T value, bool big_endian) {
  auto bytes = std::bit_cast<std::array<char, sizeof(T)>>(value);
  if (big_endian != (std::endian::native == std::endian::big)) std::reverse(bytes.begin(), bytes.end());
  s.append(bytes.data(), bytes.size());
}

// Binary PLY with double (or float) coordinates, an unused per-vertex uchar
// colour and float normal, and a uint8-counted uint32 index list.
std::string ply_binary_text(const ig::TriangleMesh& m, bool big_endian, bool float_coordinates = false) {
  const char* type = float_coordinates ? "float" : "double";
  std::string s = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex " + std::to_string(m.num_vertices()) + "\nproperty " + type + " x\nproperty " +
                  type + " y\nproperty " + type + " z\nproperty uchar red\nproperty float nx\nelement face " +
                  std::to_string(m.num_triangles()) + "\nproperty list uint8 uint32 vertex_indices\nend_header\n";
  for (const auto& v : m.vertices) {
    for (int k = 0; k < 3; ++k) {
      if (float_coordinates) put(s, static_cast<float>(v[k]), big_endian);
      else put(s, v[k], big_endian);
    }
    put(s, std::uint8_t{200}, big_endian);
    put(s, 0.5f, big_endian);
  }
  for (const auto& t : m.triangles) {
    put(s, std::uint8_t{3}, big_endian);
    for (ig::Index i : t) put(s, std::uint32_t{i}, big_endian);
  }
  return s;
}

std::string stl_ascii_text(const ig::TriangleMesh& m) {
  std::string s = "solid part\n";
  for (const auto& t : m.triangles) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (ig::Index i : t)
      s += "      vertex " + number(m.vertices[i].x()) + " " + number(m.vertices[i].y()) + " " +
           number(m.vertices[i].z()) + "\n";
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid part\n";
}

std::string stl_binary_text(const ig::TriangleMesh& m) {
  std::string s(80, ' ');
  put(s, static_cast<std::uint32_t>(m.num_triangles()), false);
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) put(s, 0.0f, false);
    for (ig::Index i : t)
      for (int k = 0; k < 3; ++k) put(s, static_cast<float>(m.vertices[i][k]), false);
    put(s, std::uint16_t{0}, false);
  }
  return s;
}

struct Writer {
  const char* name;
  const char* extension;
  std::function<std::string(const ig::TriangleMesh&)> write;
  const char* reader;
};

const std::vector<Writer>& double_writers() {
  static const std::vector<Writer> writers = {
      {"OFF", "off", off_text, "inertigrasp-off"},
      {"OBJ", "obj", obj_text, "inertigrasp-obj"},
      {"PLY ascii", "ply", ply_ascii_text, "inertigrasp-ply"},
      {"PLY binary little endian", "ply", [](const ig::TriangleMesh& m) { return ply_binary_text(m, false); },
       "inertigrasp-ply"},
      {"PLY binary big endian", "ply", [](const ig::TriangleMesh& m) { return ply_binary_text(m, true); },
       "inertigrasp-ply"},
      {"STL ascii", "stl", stl_ascii_text, "inertigrasp-stl"},
  };
  return writers;
}

class ImportPrecisionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("inertigrasp_precision_" + std::string(info->name()) + "_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path write(const std::string& name, const std::string& bytes) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  fs::path dir_;
};

/// The 1 x 2 x 3 box, rotated about a generic axis and centred 1e4 from the
/// origin: a millimetre CAD part placed in a world frame.
ig::TriangleMesh far_rotated_box() {
  const Eigen::Isometry3d X = Eigen::Translation3d(6000.0, -4800.0, 6400.0) *
                              Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized());
  return inertigrasp::test::transformed(inertigrasp::test::centered_box_mesh({1.0, 2.0, 3.0}), X);
}

/// Tonon's worked example (vertex coordinates as printed).
ig::TriangleMesh tonon_tetrahedron() {
  ig::TriangleMesh m;
  m.vertices = {{8.33220, -11.86875, 0.93355}, {0.75523, 5.00000, 16.37072}, {52.61236, 5.00000, -5.38580},
                {2.00000, 5.00000, 3.00000}};
  m.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  if (ig::signed_volume(m) < 0.0)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

ig::MassProperties mass_of(const ig::TriangleMesh& mesh) {
  ig::MassOptions o;
  o.density = 1.0;
  return ig::mass_properties(ig::repair_mesh(mesh).mesh, o);
}

/// Every triangle corner of `read` is bitwise the corresponding corner of
/// `written` (readers keep the triangle order; unindexed STL duplicates
/// vertices, so corners are compared rather than vertex lists).
void expect_same_corners(const ig::TriangleMesh& read, const ig::TriangleMesh& written, const char* name) {
  ASSERT_EQ(read.num_triangles(), written.num_triangles()) << name;
  std::size_t differing = 0;
  for (std::size_t f = 0; f < read.num_triangles(); ++f)
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
        if (std::bit_cast<std::uint64_t>(read.corner(f, k)[c]) != std::bit_cast<std::uint64_t>(written.corner(f, k)[c]))
          ++differing;
  EXPECT_EQ(differing, 0u) << name << ": coordinates changed between the file and the mesh";
}

}  // namespace

TEST_F(ImportPrecisionTest, FarRotatedBoxKeepsEveryDigitThroughEveryDoubleReader) {
  const ig::TriangleMesh box = far_rotated_box();
  for (const Writer& w : double_writers()) {
    const ig::ImportedMesh in = ig::import_mesh_detailed(write(std::string("box.") + w.extension, w.write(box)),
                                                         {.join_identical_vertices = false});
    EXPECT_EQ(in.reader, w.reader) << w.name;
    EXPECT_EQ(in.precision, ig::CoordinatePrecision::Double) << w.name;
    expect_same_corners(in.mesh, box, w.name);
    const ig::MassProperties m = mass_of(in.mesh);
    EXPECT_NEAR(m.volume, 6.0, 6.0 * 1e-12) << w.name;
    EXPECT_NEAR(m.principal.moments[0], 2.5, 2.5 * 1e-10) << w.name;
    EXPECT_NEAR(m.principal.moments[1], 5.0, 5.0 * 1e-10) << w.name;
    EXPECT_NEAR(m.principal.moments[2], 6.5, 6.5 * 1e-10) << w.name;
  }
}

TEST_F(ImportPrecisionTest, TononTetrahedronThroughEveryDoubleReader) {
  const ig::TriangleMesh tet = tonon_tetrahedron();
  // The worked example's values (inertia tensor [[a, -b', -c'], [-b', b,
  // -a'], [-c', -a', c]] about the centroid), printed to 5 decimals and
  // agreeing with the exact covariance formula to about 2e-8 relative.
  const double a = 43520.33257, b = 194711.28938, c = 191168.76173;
  const double a_prime = 4417.66150, b_prime = -46343.16662, c_prime = 11996.20119;
  const Eigen::Vector3d centroid(15.9249475, 0.7828125, 3.7296175);  // the vertices' mean, exactly
  // The exact covariance of a tetrahedron about its centroid (volume V,
  // corners q_i relative to the centroid): C = V/20 (sum q_i q_i^T), and
  // I = tr(C) E - C; an independent closed form to compare at 1e-12.
  const Eigen::Vector3d p0 = tet.vertices[0], p1 = tet.vertices[1], p2 = tet.vertices[2], p3 = tet.vertices[3];
  const double volume = std::abs((p1 - p0).dot((p2 - p0).cross(p3 - p0))) / 6.0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : tet.vertices) covariance += (p - centroid) * (p - centroid).transpose();
  covariance *= volume / 20.0;
  const Eigen::Matrix3d exact = covariance.trace() * Eigen::Matrix3d::Identity() - covariance;
  for (const Writer& w : double_writers()) {
    const ig::ImportedMesh in =
        ig::import_mesh_detailed(write(std::string("tet.") + w.extension, w.write(tet)), {.join_identical_vertices = false});
    expect_same_corners(in.mesh, tet, w.name);
    const ig::MassProperties m = mass_of(in.mesh);
    EXPECT_NEAR(m.volume, volume, 1e-12 * volume) << w.name;
    EXPECT_LT((m.center_of_mass - centroid).cwiseAbs().maxCoeff(), 1e-12 * 50.0) << w.name;
    EXPECT_LT((m.inertia - exact).cwiseAbs().maxCoeff(), 1e-12 * exact.norm()) << w.name;
    const double tol = 5e-8;
    EXPECT_NEAR(m.inertia(0, 0), a, tol * b) << w.name;
    EXPECT_NEAR(m.inertia(1, 1), b, tol * b) << w.name;
    EXPECT_NEAR(m.inertia(2, 2), c, tol * b) << w.name;
    EXPECT_NEAR(m.inertia(1, 2), -a_prime, tol * b) << w.name;
    EXPECT_NEAR(m.inertia(0, 2), -b_prime, tol * b) << w.name;
    EXPECT_NEAR(m.inertia(0, 1), -c_prime, tol * b) << w.name;
  }
}

// The float-vs-double cases (docs/geometry.md, "Import"): what each single
// precision path loses on the far box, and that it says so.
TEST_F(ImportPrecisionTest, SinglePrecisionPathsAreReportedAndMeasurablyWorse) {
  const ig::TriangleMesh box = far_rotated_box();
  struct Case {
    const char* name;
    fs::path file;
    ig::ImportOptions options;
    ig::CoordinatePrecision precision;
    const char* reader;
  };
  ig::ImportOptions via_assimp;
  via_assimp.reader = ig::MeshReader::Assimp;
  const Case cases[] = {
      {"binary STL (float32 in the file)", write("box_binary.stl", stl_binary_text(box)), {},
       ig::CoordinatePrecision::FileSingle, "inertigrasp-stl"},
      {"binary PLY with float properties", write("box_float.ply", ply_binary_text(box, false, true)), {},
       ig::CoordinatePrecision::FileSingle, "inertigrasp-ply"},
      {"17-digit OFF through assimp", write("box_assimp.off", off_text(box)), via_assimp,
       ig::CoordinatePrecision::ReaderSingle, "assimp"},
  };
  for (const Case& c : cases) {
    const ig::ImportedMesh in = ig::import_mesh_detailed(c.file, c.options);
    EXPECT_EQ(in.precision, c.precision) << c.name;
    EXPECT_EQ(in.reader, c.reader) << c.name;
    const double error = std::abs(mass_of(in.mesh).volume - 6.0) / 6.0;
    // float32 at 1e4 has a spacing of about 1e-3: the volume moves by about
    // 1e-4 of itself (3e-4 was measured through assimp), a million times the
    // double readers' error; far below would mean the path is not single.
    EXPECT_GT(error, 1e-7) << c.name;
    EXPECT_LT(error, 1e-2) << c.name;
  }
}

TEST_F(ImportPrecisionTest, ObjPolygonsWithNegativeAndSlashedIndices) {
  // Unit cube: six quads, some corners relative (negative), some v/vt/vn,
  // a tab between corners and a continued line.
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "vt 0 0\nvn 0 0 1\n"
      "f 1 4 3 2\n"
      "f -4/1/1 -3/1/1 -2/1/1 -1/1/1\n"
      "f 1//1\t2//1 6//1 5//1\n"
      "f 3/1 4/1 8/1 \\\n 7/1\n"
      "f 2 3 7 6\n"
      "f 1 5 8 4\n"
      "l 1 7\n";
  const ig::ImportedMesh in = ig::import_mesh_detailed(write("cube.obj", obj));
  EXPECT_EQ(in.mesh.num_triangles(), 12u);
  EXPECT_EQ(in.dropped_primitives, 1u);
  EXPECT_EQ(in.polygons_fanned, 0u);
  EXPECT_NEAR(ig::signed_volume(in.mesh), 1.0, 1e-15);

  // A non-convex pentagon (an arrow) keeps its area and winding; a fan from
  // corner 0 would put a triangle outside it.
  const std::string arrow = "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 1 0.5 0\nv 0 2 0\nf 1 2 3 4 5\n";
  const ig::TriangleMesh m = ig::import_mesh(write("arrow.obj", arrow));
  ASSERT_EQ(m.num_triangles(), 3u);
  double area = 0.0;
  for (std::size_t f = 0; f < m.num_triangles(); ++f) {
    const Eigen::Vector3d n = ig::area_vector(m, f);
    EXPECT_GT(n.z(), 0.0) << "triangle " << f << " reversed or degenerate";
    area += 0.5 * n.norm();
  }
  EXPECT_NEAR(area, 4.0 - 1.5, 1e-15);  // square minus the notch (0,2)-(1,0.5)-(2,2)
}

TEST_F(ImportPrecisionTest, PlyWithOtherElementsListsAndTristrips) {
  // An "edge" element and a per-face list before the index list must be read
  // past; a tristrips element with a -1 restart gives the same two squares.
  const std::string faces =
      "ply\nformat ascii 1.0\nobj_info made by hand\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar alpha\nelement face 2\nproperty list uchar float texcoord\n"
      "property list uchar int vertex_index\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n"
      "0 0 0 255\n1 0 0 255\n1 1 0 255\n0 1 0 255\n2 0.5 0.5 3 0 1 2\n0 3 0 2 3\n0 1\n";
  const ig::ImportedMesh in = ig::import_mesh_detailed(write("faces.ply", faces));
  EXPECT_EQ(in.mesh.num_triangles(), 2u);
  EXPECT_EQ(in.precision, ig::CoordinatePrecision::Double);  // ASCII: parsed as text, whatever the type says
  const std::string strips =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
      "element tristrips 1\nproperty list int int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n1 1 0\n5 0 1 2 -1 3\n";
  const ig::TriangleMesh s = ig::import_mesh(write("strips.ply", strips));
  EXPECT_EQ(s.num_triangles(), 1u);  // the strip after the restart has one vertex: no triangle
  EXPECT_GT(ig::area_vector(s, 0).z(), 0.0);
}
