// Gripper descriptions (built-ins, JSON files, validation) and the gripper
// body at a grasp, against hand-computed positions.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/planner/gripper_body.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

namespace inertigrasp::planner {
namespace {

const std::filesystem::path kGrippersDir = INERTIGRASP_GRIPPERS_DIR;

// Runs f, expects an InputError whose message contains every `needle`.
void expect_input_error(const std::function<void()>& f, std::initializer_list<std::string> needles) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& error) {
    const std::string message = error.what();
    for (const auto& needle : needles) EXPECT_NE(message.find(needle), std::string::npos) << message;
  }
}

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("inertigrasp_gripper_test_" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(GripperDescription, BuiltinsAreValidAndHaveTheirKinds) {
  ASSERT_EQ(builtin_gripper_names().size(), 3u);
  for (const auto& name : builtin_gripper_names()) {
    const GripperDescription g = builtin_gripper(name);
    EXPECT_EQ(g.name, name);
    EXPECT_EQ(to_string(g.kind), name);  // the built-ins are named after their kinds
    EXPECT_NO_THROW(validate(g)) << name;
  }
  EXPECT_EQ(builtin_gripper("two-finger-three-contact").fingertips(), 3);
  EXPECT_EQ(builtin_gripper("parallel-jaw").fingertips(), 2);
  EXPECT_EQ(builtin_gripper("three-finger").fingertips(), 3);
  EXPECT_EQ(builtin_gripper("parallel-jaw").contact_model, wrench::ContactModel::SoftFinger);
  // The struct's defaults are the paper's gripper.
  EXPECT_EQ(builtin_gripper("two-finger-three-contact").fingertip_radius, GripperDescription{}.fingertip_radius);
  expect_input_error([] { (void)builtin_gripper("four-finger"); }, {"four-finger", "parallel-jaw"});
}

TEST(GripperDescription, JsonRoundTripOfEveryBuiltin) {
  for (const auto& name : builtin_gripper_names()) {
    const GripperDescription g = builtin_gripper(name);
    const GripperDescription back = parse_gripper_json(to_json(g), "round trip", "unused");
    EXPECT_EQ(back, g) << name;
    // And through a file.
    const auto path = std::filesystem::temp_directory_path() / ("inertigrasp_rt_" + name + ".json");
    save_gripper(g, path);
    EXPECT_EQ(load_gripper(path), g) << name;
    std::filesystem::remove(path);
  }
  // A non-default value survives too (17 significant digits).
  GripperDescription odd = builtin_gripper("three-finger");
  odd.fingertip_radius = 0.1 / 3.0;
  odd.finger_radius = 0.01;
  odd.palm_size = {0.123456789012345, 0.2, 0.3};
  EXPECT_EQ(parse_gripper_json(to_json(odd), "odd", "x"), odd);
}

TEST(GripperDescription, ShippedFilesEqualTheBuiltins) {
  for (const auto& name : builtin_gripper_names()) {
    const auto path = kGrippersDir / (name + ".json");
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_EQ(load_gripper(path), builtin_gripper(name)) << name;
    EXPECT_EQ(gripper_by_name_or_file(path.string()), builtin_gripper(name));
    EXPECT_EQ(gripper_by_name_or_file(name), builtin_gripper(name));
  }
  expect_input_error([] { (void)gripper_by_name_or_file("/no/such/gripper.json"); },
                     {"/no/such/gripper.json", "neither", "two-finger-three-contact"});
}

TEST(GripperDescription, NameDefaultsToTheFileStem) {
  const auto path = write_temp("stem.json", R"({"kind": "parallel-jaw", "fingertip_radius": 0.01,
    "max_opening": 0.1, "finger_length": 0.05, "finger_radius": 0.005, "palm_size": [0.1, 0.05, 0.04]})");
  const GripperDescription g = load_gripper(path);
  EXPECT_EQ(g.name, path.stem().string());
  EXPECT_EQ(g.kind, GripperKind::ParallelJaw);
  EXPECT_EQ(g.min_opening, 0.0);
  EXPECT_EQ(g.contact_model, wrench::ContactModel::HardFinger);
  std::filesystem::remove(path);
}

TEST(GripperDescription, BadFilesNameTheFileAndTheKey) {
  const std::string good = R"("kind": "two-finger-three-contact", "fingertip_radius": 0.008,
    "finger_spacing": 0.022, "max_opening": 0.11, "finger_length": 0.07, "finger_radius": 0.006,
    "palm_size": [0.09, 0.09, 0.03])";
  {
    const auto path = write_temp("unknown.json", "{" + good + R"(, "finger_lenght": 0.07})");
    expect_input_error([&] { (void)load_gripper(path); }, {path.string(), "unknown key", "finger_lenght"});
  }
  {  // finger_spacing is required for the paper's gripper
    const auto path = write_temp("missing.json", R"({"kind": "two-finger-three-contact", "fingertip_radius": 0.008,
      "max_opening": 0.11, "finger_length": 0.07, "finger_radius": 0.006, "palm_size": [0.09, 0.09, 0.03]})");
    expect_input_error([&] { (void)load_gripper(path); }, {path.string(), "finger_spacing", "missing"});
  }
  {
    const auto path = write_temp("nokind.json", R"({"fingertip_radius": 0.008})");
    expect_input_error([&] { (void)load_gripper(path); }, {path.string(), "\"kind\"", "missing"});
  }
  {
    const auto path = write_temp("type.json", "{" + good + R"(, "mu": "high"})");
    expect_input_error([&] { (void)load_gripper(path); }, {path.string(), "\"mu\"", "number"});
  }
  {
    const auto path = write_temp("palm.json", R"({"kind": "parallel-jaw", "fingertip_radius": 0.01,
      "max_opening": 0.1, "finger_length": 0.05, "finger_radius": 0.005, "palm_size": [0.1, 0.05]})");
    expect_input_error([&] { (void)load_gripper(path); }, {path.string(), "palm_size", "3 numbers"});
  }
  {
    const auto path = write_temp("kind.json", R"({"kind": "hand"})");
    expect_input_error([&] { (void)load_gripper(path); }, {path.string(), "kind", "hand", "parallel-jaw"});
  }
  {
    const auto path = write_temp("syntax.json", "{" + good);
    expect_input_error([&] { (void)load_gripper(path); }, {path.string(), "not valid JSON"});
  }
  {  // valid JSON, invalid gripper: the validation message carries the file name
    const auto path = write_temp("invalid.json", "{" + good + R"(, "min_opening": 0.2})");
    expect_input_error([&] { (void)load_gripper(path); }, {path.string(), "max_opening", "min_opening"});
  }
  {
    const auto path = write_temp("array.json", "[1, 2]");
    expect_input_error([&] { (void)load_gripper(path); }, {path.string(), "JSON object"});
  }
  expect_input_error([] { (void)load_gripper("/no/such/file.json"); }, {"/no/such/file.json", "cannot read"});
}

TEST(GripperDescription, ValidationRefusesEachBadField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::string field;
    std::function<void(GripperDescription&)> spoil;
  };
  const std::vector<Case> cases = {
      {"fingertip_radius", [](GripperDescription& g) { g.fingertip_radius = 0.0; }},
      {"fingertip_radius", [](GripperDescription& g) { g.fingertip_radius = -0.01; }},
      {"fingertip_radius", [nan](GripperDescription& g) { g.fingertip_radius = nan; }},
      {"finger_spacing", [](GripperDescription& g) { g.finger_spacing = 0.015; }},  // < 2 R_f = 0.016: overlap
      {"finger_spacing", [inf](GripperDescription& g) { g.finger_spacing = inf; }},
      {"min_opening", [](GripperDescription& g) { g.min_opening = -0.001; }},
      {"max_opening", [](GripperDescription& g) { g.max_opening = 0.016; }},  // = 2 R_f
      {"max_opening", [](GripperDescription& g) { g.min_opening = 0.05, g.max_opening = 0.04; }},
      {"max_opening", [nan](GripperDescription& g) { g.max_opening = nan; }},
      {"finger_length", [](GripperDescription& g) { g.finger_length = 0.008; }},  // = R_f
      {"finger_radius", [](GripperDescription& g) { g.finger_radius = 0.0081; }},  // > R_f
      {"finger_radius", [](GripperDescription& g) { g.finger_radius = 0.0; }},
      {"palm_size[0]", [](GripperDescription& g) { g.palm_size.x() = 0.0; }},
      {"palm_size[2]", [](GripperDescription& g) { g.palm_size.z() = -1.0; }},
      {"palm_size[1]", [nan](GripperDescription& g) { g.palm_size.y() = nan; }},
      {"mu", [](GripperDescription& g) { g.mu = -0.1; }},
      {"torsional_mu", [inf](GripperDescription& g) { g.torsional_mu = inf; }},
  };
  for (const auto& c : cases) {
    GripperDescription g;
    c.spoil(g);
    expect_input_error([&] { validate(g); }, {c.field, "accepted"});
  }
  GripperDescription unnamed;
  unnamed.name.clear();
  EXPECT_THROW(validate(unnamed), InputError);
  // The tips-overlap rule is the paper gripper's only; equality is allowed.
  GripperDescription touching;
  touching.finger_spacing = 2.0 * touching.fingertip_radius;
  EXPECT_NO_THROW(validate(touching));
  GripperDescription jaw = builtin_gripper("parallel-jaw");
  jaw.finger_spacing = 0.0;
  EXPECT_NO_THROW(validate(jaw));
}

// The paper's gripper on a canonical grasp: frame G rotated 90 degrees about
// X_O and shifted, fingertips at known G coordinates.
TEST(GripperBody, PartsSitWhereTheFrameSaysInTheObjectFrame) {
  const GripperDescription g;  // the paper's
  Grasp grasp;
  grasp.X_OG = Eigen::Isometry3d::Identity();
  grasp.X_OG.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  grasp.X_OG.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
  const std::vector<Eigen::Vector3d> tips_G = {{-0.03, 0.011, 0.0}, {-0.03, -0.011, 0.0}, {0.03, 0.0, 0.0}};
  for (const auto& p : tips_G) grasp.fingertip_centers.push_back(grasp.X_OG * p);

  const GripperBody body = gripper_body(g, grasp);
  ASSERT_EQ(body.fingertips.size(), 3u);
  ASSERT_EQ(body.links.size(), 3u);
  // Z_G = R_x(90) e_z = -e_y in O.
  const Eigen::Vector3d z_G(0, -1, 0);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(body.fingertips[i].center.isApprox(grasp.fingertip_centers[i]));
    EXPECT_EQ(body.fingertips[i].radius, g.fingertip_radius);
    EXPECT_TRUE(body.links[i].a.isApprox(grasp.fingertip_centers[i]));
    EXPECT_LT((body.links[i].b - (grasp.fingertip_centers[i] + g.finger_length * z_G)).norm(), 1e-15);
    EXPECT_EQ(body.links[i].radius, g.finger_radius);
  }
  // Palm centre in G: (mean x, mean y, L + h/2) = (-0.01, 0, 0.07 + 0.015).
  const Eigen::Vector3d palm_G(-0.01, 0.0, 0.085);
  EXPECT_LT((body.palm.X_OB.translation() - grasp.X_OG * palm_G).norm(), 1e-15);
  EXPECT_TRUE(body.palm.X_OB.linear().isApprox(grasp.X_OG.linear()));
  EXPECT_TRUE(body.palm.half_extents.isApprox(0.5 * g.palm_size));
  // Lowest point: Y_G = R_x(90) e_y = e_z, so the palm reaches down to
  // z_O = 0.3 + y_G; fingertips reach 0.3 + (-0.011) - R_f; the palm's
  // lowest is 0.3 - 0.045, the lowest of all.
  EXPECT_NEAR(lowest_point_z(body), 0.3 - 0.045, 1e-15);
  EXPECT_EQ(box_corners(body.palm).size(), 8u);
  EXPECT_EQ(to_string(GripperPart{GripperPartKind::Link, 2}), "link 2");
  EXPECT_EQ(to_string(GripperPart{GripperPartKind::Palm, 0}), "palm");
}

TEST(GripperBody, RefusesAGraspThatDoesNotFit) {
  const GripperDescription jaw = builtin_gripper("parallel-jaw");
  Grasp grasp;
  grasp.fingertip_centers = {{0, 0, 0}, {0.05, 0, 0}, {0, 0.05, 0}};
  expect_input_error([&] { (void)gripper_body(jaw, grasp); }, {"3 fingertip centres", "needs 2"});
  grasp.fingertip_centers = {{0, 0, 0}, {std::nan(""), 0, 0}};
  expect_input_error([&] { (void)gripper_body(jaw, grasp); }, {"fingertip centre 1", "not finite"});
  grasp.fingertip_centers = {{0, 0, 0}, {0.05, 0, 0}};
  grasp.X_OG.linear() *= 2.0;
  expect_input_error([&] { (void)gripper_body(jaw, grasp); }, {"not a rigid pose"});
}

}  // namespace
}  // namespace inertigrasp::planner
