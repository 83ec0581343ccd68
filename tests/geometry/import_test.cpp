// Tests of import_mesh(): files written by the test in a temporary folder (one
// per format, a Collada scene with nested node transforms, broken files), and
// the shared third-party meshes. Volumes are checked with the divergence sum
// against closed forms: unit cube 1, corner tetrahedron 1/6.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/repair.hpp>

#include <shared_meshes.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <string>

namespace ig = inertigrasp::geometry;
namespace fs = std::filesystem;

namespace {

class ImportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("inertigrasp_import_" + std::string(info->name()) + "_" +
                                        std::to_string(std::random_device{}()));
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

// Unit cube [0,1]^3 as 6 outward quads (counter-clockwise seen from outside).
const char* kCubeVertices = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
const int kCubeQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};

std::string cube_obj() {
  std::string s = "# unit cube, quads\n";
  std::string verts = kCubeVertices;
  std::size_t start = 0;
  while (start < verts.size()) {
    const std::size_t end = verts.find('\n', start);
    s += "v " + verts.substr(start, end - start) + "\n";
    start = end + 1;
  }
  for (const auto& q : kCubeQuads)
    s += "f " + std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " + std::to_string(q[2] + 1) + " " +
         std::to_string(q[3] + 1) + "\n";
  return s;
}

// Corner tetrahedron (0, e_x, e_y, e_z), outward.
const double kTetVertices[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const int kTetFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string tet_ascii_stl() {
  std::string s = "solid tet\n";
  for (const auto& f : kTetFaces) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k : f)
      s += "   vertex " + std::to_string(kTetVertices[k][0]) + " " + std::to_string(kTetVertices[k][1]) + " " +
           std::to_string(kTetVertices[k][2]) + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid tet\n";
}

// Binary STL: 80-byte header, uint32 count, then per facet 12 floats + uint16.
std::string tet_binary_stl(std::uint32_t declared_facets = 4) {
  std::string s(80, ' ');
  s.replace(0, 9, "binarytet");  // must not start with "solid"
  auto put = [&s](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  put(&declared_facets, 4);
  for (const auto& f : kTetFaces) {
    const float normal[3] = {0, 0, 0};
    put(normal, sizeof normal);
    for (int k : f) {
      const float v[3] = {static_cast<float>(kTetVertices[k][0]), static_cast<float>(kTetVertices[k][1]),
                          static_cast<float>(kTetVertices[k][2])};
      put(v, sizeof v);
    }
    const std::uint16_t attr = 0;
    put(&attr, 2);
  }
  return s;
}

std::string cube_ply() {
  std::string s = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
  s += kCubeVertices;
  for (const auto& q : kCubeQuads)
    s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
         std::to_string(q[3]) + "\n";
  return s;
}

std::string tet_off() {
  std::string s = "OFF\n4 4 0\n";
  for (const auto& v : kTetVertices)
    s += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
  for (const auto& f : kTetFaces)
    s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  return s;
}

// A Collada scene: geometry "tetA" instanced under a node translated by
// (10, 0, 0); geometry "tetB" (the same tetrahedron) under a node scaled by 2
// whose child is translated by (0, 0, -3) in the parent's (scaled) frame, so
// tetB lands at z in [-6, -4] with 8 x the volume.
std::string two_mesh_dae() {
  auto geometry = [](const std::string& id) {
    return "<geometry id=\"" + id + "\" name=\"" + id + "\"><mesh>"
           "<source id=\"" + id + "-pos\"><float_array id=\"" + id + "-arr\" count=\"12\">0 0 0 1 0 0 0 1 0 0 0 1</float_array>"
           "<technique_common><accessor source=\"#" + id + "-arr\" count=\"4\" stride=\"3\">"
           "<param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/>"
           "</accessor></technique_common></source>"
           "<vertices id=\"" + id + "-vtx\"><input semantic=\"POSITION\" source=\"#" + id + "-pos\"/></vertices>"
           "<triangles count=\"4\"><input semantic=\"VERTEX\" source=\"#" + id + "-vtx\" offset=\"0\"/>"
           "<p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles></mesh></geometry>\n";
  };
  return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
         "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
         "<asset><unit name=\"meter\" meter=\"1\"/><up_axis>Y_UP</up_axis></asset>\n"
         "<library_geometries>\n" + geometry("tetA") + geometry("tetB") + "</library_geometries>\n"
         "<library_visual_scenes><visual_scene id=\"Scene\" name=\"Scene\">\n"
         "<node id=\"A\" name=\"A\"><matrix>1 0 0 10 0 1 0 0 0 0 1 0 0 0 0 1</matrix><instance_geometry url=\"#tetA\"/></node>\n"
         "<node id=\"B\" name=\"B\"><scale>2 2 2</scale>"
         "<node id=\"C\" name=\"C\"><translate>0 0 -3</translate><instance_geometry url=\"#tetB\"/></node></node>\n"
         "</visual_scene></library_visual_scenes>\n"
         "<scene><instance_visual_scene url=\"#Scene\"/></scene>\n</COLLADA>\n";
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int k = 3; k >= 0; --k) out += table[(n >> (6 * k)) & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += table[(n >> 6) & 63];
    out += '=';
  }
  return out;
}

// The same two-tetrahedron scene as glTF 2.0 with an embedded buffer; node A
// is also rotated by 90 degrees about z (glTF applies T * R * S), so tetA
// lands in x in [9, 10], y in [0, 1].
std::string two_mesh_gltf() {
  std::string buffer;
  for (const auto& v : kTetVertices)
    for (double c : v) {
      const float f = static_cast<float>(c);
      buffer.append(reinterpret_cast<const char*>(&f), sizeof f);
    }
  for (const auto& face : kTetFaces)
    for (int k : face) {
      const std::uint16_t i = static_cast<std::uint16_t>(k);
      buffer.append(reinterpret_cast<const char*>(&i), sizeof i);
    }
  const std::string primitive = R"({"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":4}]})";
  return std::string(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1]}],)") +
         R"("nodes":[{"mesh":0,"translation":[10,0,0],"rotation":[0,0,0.70710678,0.70710678]},)" +
         R"({"scale":[2,2,2],"children":[2]},{"mesh":1,"translation":[0,0,-3]}],)" +
         R"("meshes":[)" + primitive + "," + primitive + "]," +
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},)" +
         R"({"bufferView":1,"componentType":5123,"count":12,"type":"SCALAR"}],)" +
         R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48,"target":34962},)" +
         R"({"buffer":0,"byteOffset":48,"byteLength":24,"target":34963}],)" +
         R"("buffers":[{"byteLength":72,"uri":"data:application/octet-stream;base64,)" + base64(buffer) + R"("}]})";
}

void expect_input_error_naming(const fs::path& path, const std::string& fragment) {
  try {
    (void)ig::import_mesh(path);
    ADD_FAILURE() << "no InputError for " << path;
  } catch (const inertigrasp::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.filename().string()), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << "expected '" << fragment << "' in: " << what;
  }
}

}  // namespace

TEST_F(ImportTest, ObjQuadsAreTriangulated) {
  const ig::ImportedMesh in = ig::import_mesh_detailed(write("cube.obj", cube_obj()));
  EXPECT_EQ(in.mesh.num_triangles(), 12u);
  EXPECT_EQ(in.source_meshes, 1u);
  EXPECT_EQ(in.format, "obj");
  EXPECT_NEAR(ig::signed_volume(in.mesh), 1.0, 1e-12);
  const ig::Box3 box = ig::bounding_box(in.mesh);
  EXPECT_TRUE(box.min.isApprox(Eigen::Vector3d::Zero()));
  EXPECT_TRUE(box.max.isApprox(Eigen::Vector3d::Ones()));
}

TEST_F(ImportTest, AsciiAndBinaryStlGiveTheSameTetrahedron) {
  for (const auto& [name, bytes] : {std::pair{std::string("ascii.stl"), tet_ascii_stl()},
                                    std::pair{std::string("binary.stl"), tet_binary_stl()}}) {
    const ig::TriangleMesh mesh = ig::import_mesh(write(name, bytes));
    EXPECT_EQ(mesh.num_triangles(), 4u) << name;
    EXPECT_NEAR(ig::signed_volume(mesh), 1.0 / 6.0, 1e-7) << name;
  }
}

TEST_F(ImportTest, PlyAndOff) {
  const ig::TriangleMesh cube = ig::import_mesh(write("cube.ply", cube_ply()));
  EXPECT_EQ(cube.num_triangles(), 12u);
  EXPECT_NEAR(ig::signed_volume(cube), 1.0, 1e-12);
  const ig::TriangleMesh tet = ig::import_mesh(write("tet.off", tet_off()));
  EXPECT_EQ(tet.num_triangles(), 4u);
  EXPECT_EQ(tet.num_vertices(), 4u);
  EXPECT_NEAR(ig::signed_volume(tet), 1.0 / 6.0, 1e-12);
}

TEST_F(ImportTest, ColladaSceneMergesMeshesWithNestedNodeTransforms) {
  const ig::ImportedMesh in = ig::import_mesh_detailed(write("scene.dae", two_mesh_dae()));
  EXPECT_EQ(in.source_meshes, 2u);
  EXPECT_EQ(in.mesh_instances, 2u);
  ASSERT_EQ(in.mesh.num_triangles(), 8u);
  // tetA in [10,11]x[0,1]x[0,1]; tetB scaled by 2 and moved to z in [-6,-4].
  const ig::Box3 box = ig::bounding_box(in.mesh);
  EXPECT_NEAR(box.min.x(), 0.0, 1e-6);
  EXPECT_NEAR(box.max.x(), 11.0, 1e-6);
  EXPECT_NEAR(box.min.z(), -6.0, 1e-6);
  EXPECT_NEAR(box.max.z(), 1.0, 1e-6);
  // Two disjoint closed pieces: volume 1/6 + 8/6, whatever the centre.
  EXPECT_NEAR(ig::signed_volume(in.mesh), 1.5, 1e-6);
}

TEST_F(ImportTest, GltfSceneMergesMeshesWithNodeTransforms) {
  const ig::ImportedMesh in = ig::import_mesh_detailed(write("scene.gltf", two_mesh_gltf()));
  EXPECT_EQ(in.source_meshes, 2u);
  ASSERT_EQ(in.mesh.num_triangles(), 8u);
  const ig::Box3 box = ig::bounding_box(in.mesh);
  EXPECT_NEAR(box.min.x(), 0.0, 1e-6);
  EXPECT_NEAR(box.max.x(), 10.0, 1e-6);
  EXPECT_NEAR(box.max.y(), 2.0, 1e-6);  // tetB, scaled by 2
  EXPECT_NEAR(box.min.z(), -6.0, 1e-6);
  EXPECT_NEAR(box.max.z(), 1.0, 1e-6);
  EXPECT_NEAR(ig::signed_volume(in.mesh), 1.5, 1e-6);  // rotation keeps the orientation
}

TEST_F(ImportTest, ScaleMultipliesCoordinates) {
  const fs::path path = write("cube.obj", cube_obj());
  const ig::TriangleMesh mm = ig::import_mesh(path, {.scale = 0.001});
  EXPECT_NEAR(ig::bounding_box(mm).diagonal(), 0.001 * std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(ig::signed_volume(mm), 1e-9, 1e-20);
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    EXPECT_THROW((void)ig::import_mesh(path, {.scale = bad}), inertigrasp::InputError) << bad;
}

TEST_F(ImportTest, PointsAndLinesAreDropped) {
  const ig::ImportedMesh in =
      ig::import_mesh_detailed(write("mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nf 1 2 3\nl 1 4\np 4\n"));
  EXPECT_EQ(in.mesh.num_triangles(), 1u);
  EXPECT_GE(in.dropped_primitives, 2u);
  expect_input_error_naming(write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n"), "no ");
}

TEST_F(ImportTest, MissingEmptyAndGarbageFilesAreRefused) {
  expect_input_error_naming(dir_ / "absent.obj", "does not exist");
  expect_input_error_naming(write("empty.stl", ""), "empty");
  std::mt19937 rng(7);
  std::string garbage(4096, '\0');
  for (char& c : garbage) c = static_cast<char>(rng());
  expect_input_error_naming(write("garbage.bin", garbage), "assimp");  // no reader of ours: assimp says why
  expect_input_error_naming(write("garbage.ply", "ply\n" + garbage), "PLY header");
  expect_input_error_naming(write("garbage.stl", garbage), "truncated or corrupt");
  expect_input_error_naming(write("garbage.off", garbage), "OFF keyword");
  expect_input_error_naming(write("garbage.obj", "v 1 2 3\n" + garbage), "line ");
}

TEST_F(ImportTest, TruncatedBinaryStlIsRefused) {
  std::string stl = tet_binary_stl(/*declared_facets=*/40);  // claims 40 facets, holds 4
  expect_input_error_naming(write("truncated.stl", stl), "declares 40 facets");
  std::string cut = tet_binary_stl();
  cut.resize(cut.size() - 30);  // last facet cut short
  expect_input_error_naming(write("cut.stl", cut), "truncated or corrupt");
}

TEST_F(ImportTest, NonFiniteCoordinatesAreRefused) {
  expect_input_error_naming(write("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"), "non-finite");
}

TEST_F(ImportTest, OutOfRangeIndicesAreRefused) {
  expect_input_error_naming(write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "out of range");
  // assimp's OFF reader only logs this and clamps the index: caught from its log.
  expect_input_error_naming(write("bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"), "out of range");
}

TEST_F(ImportTest, OpenInventorIsRefusedWithAHint) {
  expect_input_error_naming(write("mug.iv", "#Inventor V2.1 ascii\n\nSeparator { }\n"), "Open Inventor");
}

TEST(ImportShared, MeshesFromTheManifest) {
  struct Expect {
    const char* name;
    std::size_t triangles;
  };
  // Triangle counts from MANIFEST.tsv (cylinder: 200 quads + two 20-gon caps
  // -> 400 + 2 x 18 triangles).
  const Expect expected[] = {{"cube.off", 12},           {"horse_gatech.ply", 96966}, {"boeing.off", 2564},
                             {"cylinder.obj", 436},      {"spider_binary.stl", 1368}, {"sphereWithHole.stl", 285},
                             {"wuson.off", 3732},        {"armadillo.off", 52000},    {"gl117_fighter_gl-29.3ds", 953},
                             {"ycb_025_mug_vhacd.stl", 1436}};
  int checked = 0;
  for (const Expect& e : expected) {
    const fs::path path = inertigrasp::test::shared_mesh(e.name);
    if (path.empty()) continue;
    const ig::ImportedMesh in = ig::import_mesh_detailed(path);
    EXPECT_EQ(in.mesh.num_triangles(), e.triangles) << e.name;
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "no shared meshes under " << inertigrasp::test::shared_meshes_dir();
}

TEST(ImportShared, OpenInventorFileIsRefused) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "mug_graspit.iv");
  EXPECT_THROW((void)ig::import_mesh(path), inertigrasp::InputError);
}

TEST(ImportShared, EveryOtherFileImports) {
  if (!inertigrasp::test::have_shared_meshes()) GTEST_SKIP() << "no shared meshes";
  for (const fs::path& path : inertigrasp::test::all_shared_meshes()) {
    if (path.extension() == ".iv") continue;
    ig::ImportedMesh in;
    ASSERT_NO_THROW(in = ig::import_mesh_detailed(path)) << path;
    EXPECT_GT(in.mesh.num_triangles(), 0u) << path;
    EXPECT_TRUE(ig::all_finite(in.mesh)) << path;
  }
}

// The library's readers against assimp on every shared file both read: the
// same triangles (count, bounding box, signed volume) to assimp's single
// precision. Polygons may be split along other diagonals, which changes
// neither the count nor the volume.
TEST(ImportShared, OwnReadersAgreeWithAssimp) {
  if (!inertigrasp::test::have_shared_meshes()) GTEST_SKIP() << "no shared meshes";
  int compared = 0;
  for (const fs::path& path : inertigrasp::test::all_shared_meshes()) {
    if (path.extension() == ".iv") continue;
    const ig::ImportedMesh own = ig::import_mesh_detailed(path, {});
    if (own.reader == "assimp") continue;
    ig::ImportOptions via_assimp;
    via_assimp.reader = ig::MeshReader::Assimp;
    const ig::ImportedMesh theirs = ig::import_mesh_detailed(path, via_assimp);
    EXPECT_EQ(own.mesh.num_triangles(), theirs.mesh.num_triangles()) << path;
    const ig::Box3 a = ig::bounding_box(own.mesh), b = ig::bounding_box(theirs.mesh);
    const double size = a.diagonal();
    EXPECT_LT((a.min - b.min).norm(), 1e-6 * size) << path;
    EXPECT_LT((a.max - b.max).norm(), 1e-6 * size) << path;
    const double va = ig::signed_volume(own.mesh), vb = ig::signed_volume(theirs.mesh);
    EXPECT_NEAR(va, vb, 1e-5 * std::pow(size, 3)) << path;
    ++compared;
  }
  EXPECT_GE(compared, 20);
}
