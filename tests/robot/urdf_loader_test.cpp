// Reading URDF: every bad description gives one InputError line naming the
// input and the problem (never a crash, nothing printed); meshes resolve
// relative to the URDF file, with their scale.
#include "captured_stderr.hpp"
#include "robot_test_support.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/robot/builtin_robots.hpp>
#include <inertigrasp/robot/collision_shapes.hpp>
#include <inertigrasp/robot/urdf_loader.hpp>

#include <console_bridge/console.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace inertigrasp::robot {
namespace {

// A two-joint arm whose parts a case can replace.
std::string arm(const std::string& joint1_extra = "", const std::string& link2_body = "",
                const std::string& more = "") {
  return R"(<robot name="arm">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>)" +
         joint1_extra + R"(
  </joint>
  <link name="l1"/>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <link name="l2">)" +
         link2_body + R"(</link>)" + more + R"(
</robot>)";
}

// The InputError message of parsing `urdf`, with nothing on stderr.
std::string error_of(const std::string& urdf, const RobotLoadOptions& options = test::fast_load()) {
  std::string message = "(no error)";
  const std::string printed = inertigrasp::test::captured_stderr([&] {
    try {
      (void)parse_robot_urdf(urdf, "case.urdf", options);
    } catch (const InputError& e) {
      message = e.what();
    }
  });
  EXPECT_EQ(printed, "") << "printed while parsing";
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.rfind("case.urdf: ", 0), 0u) << message;
  return message;
}

void expect_error(const std::string& urdf, const std::string& expected, const RobotLoadOptions& options = test::fast_load()) {
  const std::string message = error_of(urdf, options);
  EXPECT_NE(message.find(expected), std::string::npos) << "message: " << message << "\nexpected: " << expected;
}

TEST(UrdfLoader, ReadsTheArm) {
  const RobotModel model = parse_robot_urdf(arm(), "case.urdf", test::fast_load());
  EXPECT_EQ(model.name(), "arm");
  EXPECT_EQ(model.dof(), 2);
  EXPECT_EQ(model.links()[static_cast<std::size_t>(model.tool_link())].name, "l2");
  EXPECT_EQ(model.lower_limits(), Eigen::Vector2d(-1, -2));
  EXPECT_EQ(model.upper_limits(), Eigen::Vector2d(1, 2));
  EXPECT_DOUBLE_EQ(model.reach(), 0.3);
}

TEST(UrdfLoader, Unparsable) {
  expect_error("<robot name=\"x\"><link name=\"a\">", "not a valid URDF");
  expect_error("not xml at all", "not a valid URDF");
  expect_error("<robt name=\"x\"/>", "Could not find the 'robot' element");
  expect_error("<robot name=\"x\"></robot>", "No link elements found");
}

TEST(UrdfLoader, MissingLinks) {
  expect_error(arm("", "", R"(<joint name="j3" type="fixed"><parent link="l2"/><child link="ghost"/></joint>)"),
               "child link [ghost] of joint [j3] not found");
  expect_error(arm("", "", R"(<link name="l3"/><joint name="j3" type="fixed"><parent link="nowhere"/><child link="l3"/></joint>)"),
               "parent link [nowhere] of joint [j3] not found");
}

TEST(UrdfLoader, NotOneTree) {
  expect_error(arm("", "", R"(<link name="loose"/>)"), "Two root links found");
  expect_error(arm("", "", R"(<link name="l3"/><joint name="j3" type="fixed"><parent link="l2"/><child link="l3"/></joint>
                  <joint name="j4" type="fixed"><parent link="base"/><child link="l3"/></joint>)"),
               "link 'l3' is the child of two joints ('j3' and 'j4'): not a tree");
  // A cycle beside the tree: a and b are each other's parent.
  expect_error(arm("", "", R"(<link name="a"/><link name="b"/>
                  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
                  <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>)"),
               "links 'a', 'b' are not connected to the root link 'base' (their joints form a cycle)");
  // A cycle through everything: no root at all.
  expect_error(R"(<robot name="ring"><link name="a"/><link name="b"/>
                  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
                  <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)",
               "No root link found");
}

TEST(UrdfLoader, NonFiniteValues) {
  expect_error(arm("<origin xyz=\"nan 0 0\"/>"), "Unable to parse component [nan]");
  std::string infinite_limit = arm();
  infinite_limit.replace(infinite_limit.find("lower=\"-1\""), 10, "lower=\"-inf\"");
  expect_error(infinite_limit, "lower value (-inf) is not a valid float");
  expect_error(arm("", R"(<collision><geometry><sphere radius="inf"/></geometry></collision>)"), "radius");
  expect_error(arm("", R"(<collision><origin rpy="0 1e999 0"/><geometry><sphere radius="0.1"/></geometry></collision>)"),
               "not a valid URDF");
}

TEST(UrdfLoader, BadJoints) {
  std::string swapped = arm();
  swapped.replace(swapped.find("lower=\"-1\" upper=\"1\""), 20, "lower=\"1\" upper=\"-1\"");
  expect_error(swapped, "joint 'j1': lower limit 1 > upper limit -1");
  std::string zero_axis = arm();
  zero_axis.replace(zero_axis.find("<axis xyz=\"0 0 1\"/>"), 19, "<axis xyz=\"0 0 0\"/>");
  expect_error(zero_axis, "joint 'j1': the axis is zero");
  std::string no_limits = arm();
  no_limits.replace(no_limits.find("<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"), 52, "");
  expect_error(no_limits, "does not specify limits");
  std::string planar = arm();
  planar.replace(planar.find("type=\"revolute\""), 15, "type=\"planar\"");
  expect_error(planar, "joint 'j1': planar joints are not supported");
  expect_error(arm("<mimic joint=\"j2\"/>"), "joint 'j1': mimic joints are not supported");
  std::string bad_axis = arm();
  bad_axis.replace(bad_axis.find("<axis xyz=\"0 0 1\"/>"), 19, "<axis xyz=\"0 1\"/>");
  expect_error(bad_axis, "Malformed axis element for joint [j1]");
}

TEST(UrdfLoader, BadShapes) {
  expect_error(arm("", R"(<collision><geometry><sphere radius="-0.1"/></geometry></collision>)"),
               "link 'l2' collision 0 sphere radius must be finite and > 0, got -0.1");
  expect_error(arm("", R"(<collision><geometry><box size="0.1 0 0.1"/></geometry></collision>)"), "box size must be finite and > 0");
  expect_error(arm("", R"(<collision><geometry><cylinder radius="0.1" length="0"/></geometry></collision>)"),
               "cylinder length must be finite and > 0");
  expect_error(arm("", R"(<collision><geometry><capsule radius="0.1" length="0.2"/></geometry></collision>)"),
               "Unknown geometry type 'capsule'");
}

TEST(UrdfLoader, Meshes) {
  const auto folder = std::filesystem::temp_directory_path() / "inertigrasp_urdf_loader_test";
  std::filesystem::create_directories(folder / "meshes");
  {
    std::ofstream cube(folder / "meshes" / "cube.obj");
    cube << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
            "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  }
  const std::string mesh_link = R"(<collision><origin xyz="0 0 0.1"/><geometry><mesh filename="meshes/cube.obj" scale="0.1 0.2 0.3"/></geometry></collision>)";
  {
    std::ofstream urdf(folder / "arm.urdf");
    urdf << arm("", mesh_link);
  }
  const RobotModel model = load_robot(folder / "arm.urdf", test::fast_load());
  const Link& l2 = model.links()[static_cast<std::size_t>(*model.find_link("l2"))];
  ASSERT_EQ(l2.shapes.size(), 1u);
  ASSERT_EQ(l2.shapes[0].kind, CollisionShape::Kind::Mesh);
  EXPECT_EQ(l2.shapes[0].mesh->num_triangles(), 12u);
  const geometry::Box3 box = geometry::bounding_box(*l2.shapes[0].mesh);
  EXPECT_LT((box.max - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-12);
  // Posed: the link frame is 0.3 above the base at q = 0, the shape 0.1 above that.
  const auto posed = posed_collision_shapes(model, Eigen::Vector2d::Zero());
  ASSERT_EQ(posed.size(), 1u);
  EXPECT_LT((posed[0].X_BS.translation() - Eigen::Vector3d(0, 0, 0.4)).norm(), 1e-12);

  // The same through file:// with an absolute path, from a string.
  const std::string absolute = "file://" + (folder / "meshes" / "cube.obj").string();
  EXPECT_EQ(parse_robot_urdf(arm("", "<collision><geometry><mesh filename=\"" + absolute + "\"/></geometry></collision>"),
                             "case.urdf", test::fast_load())
                .dof(),
            2);
  // Relative path from a string: needs mesh_directory.
  expect_error(arm("", mesh_link), "a relative mesh path needs the URDF's folder");
  RobotLoadOptions with_folder = test::fast_load();
  with_folder.mesh_directory = folder;
  EXPECT_EQ(parse_robot_urdf(arm("", mesh_link), "case.urdf", with_folder).dof(), 2);

  expect_error(arm("", R"(<collision><geometry><mesh filename="meshes/missing.stl"/></geometry></collision>)"),
               "mesh file '" + (folder / "meshes" / "missing.stl").string() + "' not found", with_folder);
  expect_error(arm("", R"(<collision><geometry><mesh filename="package://arm_description/meshes/l2.stl"/></geometry></collision>)"),
               "package:// URIs are not resolved");
  expect_error(arm("", R"(<collision><geometry><mesh filename="http://example.org/l2.stl"/></geometry></collision>)"),
               "only plain paths and file:// URIs are read");
  {
    std::ofstream junk(folder / "meshes" / "junk.stl");
    junk << "this is not a mesh";
  }
  expect_error(arm("", R"(<collision><geometry><mesh filename="meshes/junk.stl"/></geometry></collision>)"),
               "link 'l2' collision 0 mesh: ", with_folder);
  std::filesystem::remove_all(folder);
}

TEST(UrdfLoader, ToolLink) {
  RobotLoadOptions options = test::fast_load("hand");
  const RobotModel to_hand = parse_robot_urdf(test::branched_urdf(), "case.urdf", options);
  EXPECT_EQ(to_hand.links()[static_cast<std::size_t>(to_hand.tool_link())].name, "hand");
  expect_error(test::branched_urdf(), "the chain from the base to the tool is ambiguous: the tree has several leaf links");
  expect_error(test::branched_urdf(), "name the tool link");
  expect_error(test::branched_urdf(), "tool link 'palm' is not a link of the robot", test::fast_load("palm"));
  expect_error(test::branched_urdf(), "tool link 'base' is the root link", test::fast_load("base"));
  // The finger's chain has a prismatic joint; a chain of fixed joints only is refused.
  expect_error(R"(<robot name="r"><link name="a"/><link name="b"/>
                  <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>)",
               "has no movable joint");
}

TEST(UrdfLoader, Files) {
  try {
    (void)load_robot("/nonexistent/arm.urdf");
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/arm.urdf: no such URDF file");
  }
  RobotLoadOptions options;
  options.acm_samples = -1;
  EXPECT_THROW((void)parse_robot_urdf(arm(), "case.urdf", options), InputError);
  options = test::fast_load();
  options.allowed_link_pairs = {{"l1", "ghost"}};
  expect_error(arm(), "allowed link pair names link 'ghost', which does not exist", options);
}

// Mutated built-in descriptions (a byte deleted, replaced or duplicated):
// each either loads or gives an InputError naming the source; nothing else
// escapes and nothing crashes.
TEST(UrdfLoader, MutatedDescriptionsLoadOrRefuse) {
  const std::string original(builtin_robot_urdf("panda"));
  std::mt19937_64 random(3);
  const std::string alphabet = "<>/=\" -.e0123456789abcdefghijklmnopqrstuvwxyz";
  int loaded = 0, refused = 0;
  const std::string printed = inertigrasp::test::captured_stderr([&] {
    for (int m = 0; m < 600; ++m) {
      std::string text = original;
      for (int edits = 1 + static_cast<int>(random() % 3); edits > 0; --edits) {
        const std::size_t at = random() % text.size();
        switch (random() % 3) {
          case 0: text.erase(at, 1); break;
          case 1: text[at] = alphabet[random() % alphabet.size()]; break;
          default: text.insert(at, 1, text[at]); break;
        }
      }
      try {
        const RobotModel model = parse_robot_urdf(text, "mutant.urdf", test::fast_load());
        ++loaded;
        EXPECT_GE(model.dof(), 1);
      } catch (const InputError& e) {
        ++refused;
        EXPECT_EQ(std::string(e.what()).rfind("mutant.urdf: ", 0), 0u) << e.what();
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      }
    }
  });
  EXPECT_EQ(printed, "");
  EXPECT_EQ(loaded + refused, 600);
  std::printf("mutants: %d loaded, %d refused\n", loaded, refused);
}

TEST(UrdfLoader, ConsoleBridgeHandlerIsRestored) {
  // After a failing parse, console_bridge's messages go where they went
  // before: the default handler, which prints errors on stderr.
  (void)error_of("<robot name=\"x\"></robot>");
  const std::string printed = inertigrasp::test::captured_stderr(
      [] { console_bridge::log(__FILE__, __LINE__, console_bridge::CONSOLE_BRIDGE_LOG_ERROR, "probe %d", 42); });
  EXPECT_NE(printed.find("probe 42"), std::string::npos) << printed;
}

}  // namespace
}  // namespace inertigrasp::robot
