// Input validation at every public entry point (docs/reliability.md): out-of-range,
// NaN and inf values, empty or inconsistent inputs and unknown ids throw
// inertigrasp::InputError with a message that names the input and says what
// is accepted; nothing crashes or returns a silent wrong number. One
// table-driven test per module: each row runs one bad call and lists words
// its message must contain. The regressions of crashes found by the
// hostile-mesh corpus (tests/reliability/hostile_corpus_test.py) are here too,
// as calls on the library.
#include "analytic_meshes.hpp"

#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/mass_properties.hpp>
#include <inertigrasp/geometry/ray_scene.hpp>
#include <inertigrasp/geometry/repair.hpp>
#include <inertigrasp/planner/collision.hpp>
#include <inertigrasp/planner/environment.hpp>
#include <inertigrasp/planner/generator.hpp>
#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/planner/reachability.hpp>
#include <inertigrasp/quality/object_context.hpp>
#include <inertigrasp/quality/quality_metric.hpp>
#include <inertigrasp/wrench/friction_cone.hpp>
#include <inertigrasp/wrench/grasp_matrix.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>
#include <inertigrasp/wrench/torque_scale.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace inertigrasp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Case {
  std::string name;
  std::function<void()> call;
  std::vector<std::string> message_contains;  ///< case-insensitive
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

void expect_all_refused(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    try {
      c.call();
      ADD_FAILURE() << c.name << ": accepted, expected an InputError";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
      for (const std::string& word : c.message_contains)
        EXPECT_NE(lower(message).find(lower(word)), std::string::npos)
            << c.name << ": message lacks '" << word << "': " << message;
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.name << ": threw a non-InputError: " << e.what();
    }
  }
}

geometry::TriangleMesh box() { return test::centered_box_mesh({0.06, 0.10, 0.08}); }

std::shared_ptr<const geometry::GraspObject> box_object() {
  static const auto object = geometry::GraspObject::from_mesh(box(), {}, "box");
  return object;
}

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("inertigrasp_validation_" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// ---------------------------------------------------------------- geometry
TEST(InputValidation, Geometry) {
  const geometry::TriangleMesh good = box();
  geometry::TriangleMesh nan_vertex = good;
  nan_vertex.vertices[2].x() = kNaN;
  geometry::TriangleMesh bad_index = good;
  bad_index.triangles[3][1] = 99;
  geometry::TriangleMesh collinear = good;  // every vertex on one line: all triangles have zero area
  for (std::size_t i = 0; i < collinear.vertices.size(); ++i)
    collinear.vertices[i] = Eigen::Vector3d(0.01 * static_cast<double>(i), 0.0, 0.0);
  const auto from = [](const geometry::TriangleMesh& m, const geometry::GraspObjectOptions& o = {}) {
    (void)geometry::GraspObject::from_mesh(m, o, "m");
  };
  auto with = [](auto change) {
    geometry::GraspObjectOptions o;
    change(o);
    return o;
  };
  // A cube cut off in its face list and a binary PLY cut off in its faces:
  // assimp's triangulation aborted (an assertion) and read out of bounds on
  // these before import validated the raw scene.
  const std::string cube_off =
      "OFF\n8 12 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
      "3 0 2 1\n3 1 2 3\n3 4 5 6\n3 5 7 6\n3 0 1 4\n3 1 5 4\n3 2 6 3\n3 3 6 7\n3 0 4 2\n3 2 4 6\n3 1 3 5\n3 3 7 5\n";
  const auto truncated_off = write_file("truncated.off", cube_off.substr(0, cube_off.size() - 40));
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  ply += std::string(36, '\0');
  ply += std::string("\x03\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00\x03", 14);
  const auto truncated_ply = write_file("truncated.ply", ply);
  const auto empty = write_file("empty.off", "");
  // 60 bytes claiming 5e8 vertices: assimp reserved 5.9 GB before reading.
  const auto negative_index = write_file("negative.off", cube_off.substr(0, cube_off.size() - 8) + "3 3 7 -1\n");
  std::string polygon_obj;  // a 5000-gon: triangulation is quadratic (a 20000-gon took 66 s, 1.2 GB)
  for (int k = 0; k < 5000; ++k)
    polygon_obj += "v " + std::to_string(std::cos(k * 2e-3 * std::numbers::pi)) + " " +
                   std::to_string(std::sin(k * 2e-3 * std::numbers::pi)) + " 0\n";
  polygon_obj += "f";
  for (int k = 1; k <= 5000; ++k) polygon_obj += " " + std::to_string(k);
  const auto polygon = write_file("polygon.obj", polygon_obj + "\n");
  const auto claims = write_file("claims.off", "OFF\n500000000 12 0\n0 0 0\n1 0 0\n0 1 0\n");

  expect_all_refused({
      {"import: missing file", [] { (void)geometry::import_mesh("/nonexistent/x.off"); }, {"x.off", "does not exist"}},
      {"import: empty file", [&] { (void)geometry::import_mesh(empty); }, {"empty.off", "empty"}},
      {"import: truncated OFF (assimp abort)", [&] { (void)geometry::import_mesh(truncated_off); }, {"truncated.off"}},
      {"import: truncated binary PLY (assimp segfault)", [&] { (void)geometry::import_mesh(truncated_ply); },
       {"truncated.ply"}},
      {"import: header claims 5e8 vertices", [&] { (void)geometry::import_mesh(claims); },
       {"claims.off", "500000000 vertices", "truncated"}},
      {"import: negative OFF face index (assimp read it as 0)",
       [&] { (void)geometry::import_mesh(negative_index); }, {"negative.off", "index -1"}},
      {"import: a 5000-vertex polygon", [&] { (void)geometry::import_mesh(polygon); },
       {"polygon.obj", "5000 vertices", "4096"}},
      {"import: NaN scale",
       [] {
         geometry::ImportOptions o;
         o.scale = kNaN;
         (void)geometry::import_mesh("/nonexistent/x.off", o);
       },
       {"scale", "finite"}},
      {"import: negative scale",
       [] {
         geometry::ImportOptions o;
         o.scale = -1.0;
         (void)geometry::import_mesh("/nonexistent/x.off", o);
       },
       {"scale", "> 0"}},
      {"object: empty mesh", [&] { from(geometry::TriangleMesh{}); }, {"no triangles"}},
      {"object: NaN vertex", [&] { from(nan_vertex); }, {"finite"}},
      {"object: index out of range", [&] { from(bad_index); }, {"99"}},
      {"object: collinear vertices (segfaulted in orient_to_bound_a_volume)", [&] { from(collinear); },
       {"zero area"}},
      {"object: longest_side NaN", [&] { from(good, with([](auto& o) { o.longest_side = kNaN; })); },
       {"longest side", "accepted"}},
      {"object: longest_side 0", [&] { from(good, with([](auto& o) { o.longest_side = 0.0; })); }, {"longest side", "accepted"}},
      {"object: longest_side inf", [&] { from(good, with([](auto& o) { o.longest_side = kInf; })); },
       {"longest side", "accepted"}},
      {"object: density NaN", [&] { from(good, with([](auto& o) { o.mass.density = kNaN; })); }, {"density"}},
      {"object: density -1", [&] { from(good, with([](auto& o) { o.mass.density = -1.0; })); }, {"density"}},
      {"object: mass 0", [&] { from(good, with([](auto& o) { o.mass.mass = 0.0; })); }, {"mass"}},
      {"object: density and mass", [&] {
         from(good, with([](auto& o) {
           o.mass.density = 2.0;
           o.mass.mass = 1.0;
         }));
       }, {"density", "mass"}},
      {"object: max_hole_fraction NaN", [&] { from(good, with([](auto& o) { o.repair.max_hole_fraction = kNaN; })); },
       {"max_hole_fraction"}},
      {"object: wrap_alpha 0", [&] { from(good, with([](auto& o) { o.repair.wrap_alpha = 0.0; })); }, {"wrap_alpha"}},
      {"object: wrap_offset -1", [&] { from(good, with([](auto& o) { o.repair.wrap_offset = -1.0; })); },
       {"wrap_offset"}},
      {"object: sharp angle 180", [&] { from(good, with([](auto& o) { o.features.sharp_angle_deg = 180.0; })); },
       {"sharp_angle"}},
      {"object: coplanar angle NaN", [&] { from(good, with([](auto& o) { o.features.coplanar_angle_deg = kNaN; })); },
       {"coplanar_angle"}},
      {"mass: NaN density",
       [&] {
         geometry::MassOptions o;
         o.density = kNaN;
         (void)geometry::mass_properties(good, o);
       },
       {"density"}},
      {"mass: repeated_moment_tolerance -1",
       [&] {
         geometry::MassOptions o;
         o.repeated_moment_tolerance = -1.0;
         (void)geometry::mass_properties(good, o);
       },
       {"repeated_moment_tolerance"}},
      {"mass: inward mesh", [&] { (void)geometry::mass_properties(test::inverted(good)); }, {"volume"}},
      {"principal frame: NaN inertia",
       [] { (void)geometry::principal_frame(Eigen::Matrix3d::Constant(kNaN)); }, {"inertia"}},
      {"principal frame: negative tolerance",
       [] { (void)geometry::principal_frame(Eigen::Matrix3d::Identity(), -1.0); }, {"tolerance"}},
      {"rays: NaN origin",
       [] {
         geometry::Ray ray;
         ray.origin = Eigen::Vector3d(kNaN, 0, 0);
         (void)box_object()->rays().first_hit(ray);
       },
       {"origin"}},
      {"rays: zero direction",
       [] {
         geometry::Ray ray;
         ray.direction = Eigen::Vector3d::Zero();
         (void)box_object()->rays().first_hit(ray);
       },
       {"direction"}},
      {"rays: tmax < tmin",
       [] {
         geometry::Ray ray;
         ray.tmin = 1.0;
         ray.tmax = 0.5;
         (void)box_object()->rays().first_hit(ray);
       },
       {"tmax"}},
      {"rays: NaN closest-point query",
       [] { (void)box_object()->rays().closest_point(Eigen::Vector3d(0, kNaN, 0)); }, {"finite"}},
      {"rays: negative max_distance",
       [] { (void)box_object()->rays().closest_point_within(Eigen::Vector3d::Zero(), -1.0); }, {"max_distance"}},
      {"rays: NaN max_distance",
       [] { (void)box_object()->rays().closest_point_within(Eigen::Vector3d::Zero(), kNaN); }, {"max_distance"}},
      {"rays: hint out of range",
       [] { (void)box_object()->rays().closest_point_within(Eigen::Vector3d::Zero(), 0.1, 1000u); }, {"1000"}},
      {"rays: any_within NaN point",
       [] { (void)box_object()->rays().any_within(Eigen::Vector3d(kNaN, 0, 0), 0.1); }, {"finite"}},
      {"rays: any_within negative distance",
       [] { (void)box_object()->rays().any_within(Eigen::Vector3d::Zero(), -0.1); }, {"max_distance"}},
      {"rays: contains NaN point", [] { (void)box_object()->rays().contains(Eigen::Vector3d(0, 0, kNaN)); },
       {"finite"}},
      {"rays: batch spans of different lengths",
       [] {
         std::vector<geometry::Ray> rays(3);
         std::vector<std::optional<geometry::RayHit>> hits(2);
         box_object()->rays().first_hits(rays, hits);
       },
       {"3", "2"}},
      {"features: distance from a NaN point",
       [] { (void)box_object()->features().distance_to_feature_edge(Eigen::Vector3d(kNaN, 0, 0)); }, {"finite"}},
      {"features: region of a triangle out of range", [] { (void)box_object()->features().region_of(1000); },
       {"1000"}},
  });
  std::filesystem::remove(truncated_off);
  std::filesystem::remove(truncated_ply);
  std::filesystem::remove(empty);
  std::filesystem::remove(claims);
  std::filesystem::remove(polygon);
  std::filesystem::remove(negative_index);
}

// ---------------------------------------------------------------- wrench
std::vector<wrench::Contact> three_contacts() {
  std::vector<wrench::Contact> c(3);
  c[0].position = {0.03, 0.0, 0.0};
  c[0].normal = {-1.0, 0.0, 0.0};
  c[1].position = {-0.03, 0.01, 0.0};
  c[1].normal = {1.0, 0.0, 0.0};
  c[2].position = {-0.03, -0.01, 0.0};
  c[2].normal = {1.0, 0.0, 0.0};
  return c;
}

wrench::WrenchConventions conventions() {
  wrench::WrenchConventions c;
  c.rho = wrench::given_torque_scale(0.05);
  return c;
}

TEST(InputValidation, Wrench) {
  auto contacts_with = [](auto change) {
    auto c = three_contacts();
    change(c[1]);
    return c;
  };
  auto wrenches = [](const std::vector<wrench::Contact>& c, wrench::WrenchConventions conv = conventions()) {
    (void)wrench::primitive_wrenches(c, conv);
  };
  expect_all_refused({
      {"cone: 2 edges",
       [] {
         wrench::ConeOptions o;
         o.edges = 2;
         wrench::validate(o);
       },
       {"edges", "3"}},
      {"cone: 5000 edges",
       [] {
         wrench::ConeOptions o;
         o.edges = 5000;
         wrench::validate(o);
       },
       {"edges", "4096"}},
      {"rho 0", [] { (void)wrench::given_torque_scale(0.0); }, {"rho"}},
      {"rho NaN", [] { (void)wrench::given_torque_scale(kNaN); }, {"rho"}},
      {"rho -1", [] { (void)wrench::given_torque_scale(-1.0); }, {"rho"}},
      {"torque scale: mass 0",
       [] {
         const auto& m = box_object()->mass();
         (void)wrench::torque_scale(wrench::TorqueScalePolicy::Gyration, box_object()->mesh(), m.center_of_mass,
                                    m.inertia, 0.0);
       },
       {"mass"}},
      {"torque scale: NaN centre of mass",
       [] {
         const auto& m = box_object()->mass();
         (void)wrench::torque_scale(wrench::TorqueScalePolicy::MaxRadius, box_object()->mesh(),
                                    Eigen::Vector3d(kNaN, 0, 0), m.inertia, m.mass);
       },
       {"finite"}},
      {"wrenches: NaN contact position",
       [&] { wrenches(contacts_with([](wrench::Contact& c) { c.position.x() = kNaN; })); }, {"contact 1", "position"}},
      {"wrenches: zero normal", [&] { wrenches(contacts_with([](wrench::Contact& c) { c.normal.setZero(); })); },
       {"contact 1", "normal"}},
      {"wrenches: inf normal", [&] { wrenches(contacts_with([](wrench::Contact& c) { c.normal.y() = kInf; })); },
       {"contact 1", "normal"}},
      {"wrenches: negative mu", [&] { wrenches(contacts_with([](wrench::Contact& c) { c.mu = -0.1; })); },
       {"contact 1", "mu"}},
      {"wrenches: NaN mu", [&] { wrenches(contacts_with([](wrench::Contact& c) { c.mu = kNaN; })); },
       {"contact 1", "mu"}},
      {"wrenches: soft finger, negative torsional mu",
       [&] {
         wrenches(contacts_with([](wrench::Contact& c) {
           c.model = wrench::ContactModel::SoftFinger;
           c.torsional_mu = -1.0;
         }));
       },
       {"contact 1", "torsional"}},
      {"wrenches: NaN reference point",
       [&] {
         auto conv = conventions();
         conv.reference_point = Eigen::Vector3d(0, 0, kNaN);
         wrenches(three_contacts(), conv);
       },
       {"reference"}},
      {"wrenches: 2 cone edges",
       [&] {
         auto conv = conventions();
         conv.cone.edges = 2;
         wrenches(three_contacts(), conv);
       },
       {"edges"}},
      {"grasp matrix: zero normal",
       [&] {
         (void)wrench::grasp_matrix(contacts_with([](wrench::Contact& c) { c.normal.setZero(); }),
                                    Eigen::Vector3d::Zero(), 0.05);
       },
       {"normal"}},
      {"grasp matrix: rho 0", [&] { (void)wrench::grasp_matrix(three_contacts(), Eigen::Vector3d::Zero(), 0.0); },
       {"rho"}},
  });
}

// ------------------------------------------------------ closure and quality
// Both registries take the wrench conventions in options.conventions, and
// every entry must refuse the same bad conventions: one table of them, run
// over every force-closure test and every quality metric.

/// One bad setting of an entry's options and a word its refusal must name.
template <class Options>
struct BadOption {
  std::string what;
  std::function<void(Options&)> spoil;
  std::string word;
};

/// The bad wrench conventions (cone edges, rho, reference point) for any
/// options type with a `conventions` member.
template <class Options>
std::vector<BadOption<Options>> bad_conventions() {
  return {
      {"2 cone edges", [](Options& o) { o.conventions.cone.edges = 2; }, "edges"},
      {"rho 0", [](Options& o) { o.conventions.rho.value = 0.0; }, "rho"},
      {"rho NaN", [](Options& o) { o.conventions.rho.value = kNaN; }, "rho"},
      {"NaN reference point x", [](Options& o) { o.conventions.reference_point.x() = kNaN; }, "reference"},
      {"NaN reference point z", [](Options& o) { o.conventions.reference_point.z() = kNaN; }, "reference"},
  };
}

/// A refusal row for each registry entry and each bad option: run(id, the
/// good options() spoiled by the row) must throw an InputError naming the
/// row's word.
template <class Registry, class Options>
void add_rows_per_entry(std::vector<Case>& cases, const Registry& registry, const std::function<Options()>& options,
                        const std::function<void(std::string_view, const Options&)>& run,
                        const std::vector<BadOption<Options>>& bad) {
  for (const auto* entry : registry) {
    const std::string id(entry->id());
    for (const BadOption<Options>& row : bad)
      cases.push_back({id + ": " + row.what,
                       [=] {
                         Options o = options();
                         row.spoil(o);
                         run(id, o);
                       },
                       {row.word}});
  }
}

TEST(InputValidation, Closure) {
  const std::function<void(std::string_view, const closure::ClosureOptions&)> run =
      [](std::string_view id, const closure::ClosureOptions& o) {
        (void)closure::test_force_closure(id, three_contacts(), o);
      };
  const std::function<closure::ClosureOptions()> options = [] {
    closure::ClosureOptions o;
    o.conventions = conventions();
    return o;
  };
  std::vector<Case> cases = {{"unknown id", [&] { run("no-such-test", options()); }, {"no-such-test", "lp-margin"}}};
  std::vector<BadOption<closure::ClosureOptions>> bad = {
      {"NaN tolerance", [](closure::ClosureOptions& o) { o.tolerance = kNaN; }, "tolerance"},
      {"negative tolerance", [](closure::ClosureOptions& o) { o.tolerance = -1.0; }, "tolerance"},
  };
  for (auto& row : bad_conventions<closure::ClosureOptions>())
    bad.push_back(std::move(row));
  add_rows_per_entry(cases, closure::force_closure_tests(), options, run, bad);
  expect_all_refused(cases);

  // Degenerate contacts are not bad options: a status with a reason, never
  // a throw, a crash or "force closure".
  auto degenerate = three_contacts();
  degenerate[0].normal.setZero();
  degenerate[2].position.y() = kNaN;
  for (const closure::ForceClosureTest* t : closure::force_closure_tests()) {
    SCOPED_TRACE(std::string(t->id()));
    const closure::ClosureResult r = t->test(degenerate, options());
    EXPECT_FALSE(r.force_closure);
    EXPECT_NE(r.status, closure::ClosureStatus::Decided);
    EXPECT_FALSE(r.reason.empty());
  }
}

TEST(InputValidation, Quality) {
  const auto object = box_object();
  const wrench::WrenchConventions conv = conventions();
  const quality::ObjectContext context = quality::make_object_context(*object, conv);
  const std::function<quality::QualityOptions()> options = [&] {
    return quality::quality_options(context, conv.cone, conv.rho);
  };
  const std::function<void(std::string_view, const quality::QualityOptions&)> run =
      [](std::string_view id, const quality::QualityOptions& o) {
        (void)quality::evaluate_quality(id, three_contacts(), o);
      };
  std::vector<Case> cases = {
      {"unknown id", [&] { run("no-such-metric", options()); }, {"no-such-metric", "epsilon-l1/fast"}},
      {"object context: object without mass properties",
       [&] {
         geometry::GraspObjectOptions o;
         o.repair.require_closed = false;
         geometry::TriangleMesh open = box();
         open.triangles.pop_back();
         open.triangles.pop_back();
         o.repair.wrap = geometry::WrapPolicy::Never;
         const auto sheet = geometry::GraspObject::from_mesh(open, o, "open box");
         (void)quality::make_object_context(*sheet, conv);
       },
       {"open box"}},
  };
  add_rows_per_entry(cases, quality::quality_metrics(), options, run, bad_conventions<quality::QualityOptions>());
  expect_all_refused(cases);

  // Degenerate contacts: a status and a reason, never a number.
  auto degenerate = three_contacts();
  degenerate[1].normal.setZero();
  for (const quality::QualityMetric* m : quality::quality_metrics()) {
    SCOPED_TRACE(std::string(m->id()));
    const quality::QualityResult r = m->evaluate(degenerate, options());
    EXPECT_FALSE(r.decided());
    EXPECT_FALSE(r.reason.empty());
  }
}

// ---------------------------------------------------------------- planner
TEST(InputValidation, Planner) {
  const auto object = box_object();
  const planner::GripperDescription paper = planner::builtin_gripper("two-finger-three-contact");
  auto gripper_with = [&](auto change) {
    planner::GripperDescription g = paper;
    change(g);
    return g;
  };
  auto check_gripper = [](const planner::GripperDescription& g) { planner::validate(g); };
  auto plan_with = [&](auto change) {
    planner::PlanOptions o;
    o.budget = 10;
    change(o);
    (void)planner::Planner(object, paper, {}).plan(o);
  };
  auto refine_with = [&](auto change) {  // a plan with refinement on and change(refinement options)
    plan_with([&](planner::PlanOptions& o) {
      o.refine.enabled = true;
      change(o.refine);
    });
  };
  auto env_with = [](auto change) {
    planner::Environment e;
    planner::Obstacle obstacle;
    obstacle.name = "block";
    obstacle.mesh = test::centered_box_mesh({0.02, 0.02, 0.02});
    obstacle.X_OB.translation() = Eigen::Vector3d(0.0, 0.0, 0.2);
    e.obstacles.push_back(obstacle);
    change(e);
    planner::validate(e);
  };
  auto setup_with = [&](auto change) {
    planner::GeneratorOptions o;
    change(o);
    const planner::GenerationSetup setup(*object, paper, o);
  };
  expect_all_refused({
      {"gripper: unknown name", [] { (void)planner::builtin_gripper("no-such-gripper"); },
       {"no-such-gripper", "parallel-jaw"}},
      {"gripper: missing file", [] { (void)planner::gripper_by_name_or_file("/nonexistent/g.json"); }, {"g.json"}},
      {"gripper: R_f 0", [&] { check_gripper(gripper_with([](auto& g) { g.fingertip_radius = 0.0; })); },
       {"fingertip_radius"}},
      {"gripper: R_f NaN", [&] { check_gripper(gripper_with([](auto& g) { g.fingertip_radius = kNaN; })); },
       {"fingertip_radius"}},
      {"gripper: too small for its own fingertips",
       [&] { check_gripper(gripper_with([](auto& g) { g.max_opening = 1.5 * g.fingertip_radius; })); },
       {"max_opening", "fingertip_radius"}},
      {"gripper: min_opening > max_opening",
       [&] { check_gripper(gripper_with([](auto& g) { g.min_opening = 2.0 * g.max_opening; })); }, {"min_opening"}},
      {"gripper: negative mu", [&] { check_gripper(gripper_with([](auto& g) { g.mu = -0.5; })); }, {"mu"}},
      {"gripper: NaN finger length", [&] { check_gripper(gripper_with([](auto& g) { g.finger_length = kNaN; })); },
       {"finger_length"}},
      {"gripper: finger wider than the fingertip",
       [&] { check_gripper(gripper_with([](auto& g) { g.finger_radius = 2.0 * g.fingertip_radius; })); },
       {"finger_radius"}},
      {"gripper: double finger's tips overlap",
       [&] { check_gripper(gripper_with([](auto& g) { g.finger_spacing = g.fingertip_radius; })); },
       {"finger_spacing"}},
      {"gripper JSON: not JSON", [] { (void)planner::parse_gripper_json("{oops", "g.json", "g"); }, {"g.json"}},
      {"environment: non-rigid pose (scaled)",
       [&] { env_with([](auto& e) { e.obstacles[0].X_OB.linear() *= 2.0; }); }, {"block", "rigid"}},
      {"environment: reflection",
       [&] { env_with([](auto& e) { e.obstacles[0].X_OB.linear() = Eigen::Vector3d(1, 1, -1).asDiagonal(); }); },
       {"block", "rigid"}},
      {"environment: NaN pose", [&] { env_with([](auto& e) { e.obstacles[0].X_OB.translation().x() = kNaN; }); },
       {"block"}},
      {"environment: obstacle without triangles",
       [&] { env_with([](auto& e) { e.obstacles[0].mesh = geometry::TriangleMesh{}; }); }, {"block"}},
      {"environment: NaN table height", [&] { env_with([](auto& e) { e.table_height = kNaN; }); }, {"table"}},
      {"environment: zero approach direction",
       [&] { env_with([](auto& e) { e.approach_cone = planner::ApproachCone{Eigen::Vector3d::Zero(), 0.5}; }); },
       {"direction"}},
      {"environment: approach half-angle 4",
       [&] { env_with([](auto& e) { e.approach_cone = planner::ApproachCone{Eigen::Vector3d::UnitZ(), 4.0}; }); },
       {"half_angle"}},
      {"rigid pose from a shear matrix",
       [] {
         Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
         m(0, 1) = 0.5;
         (void)planner::rigid_pose_from_matrix(m, "pose");
       },
       {"pose", "rigid"}},
      {"generator: mu -1", [&] { setup_with([](auto& o) { o.mu = -1.0; }); }, {"mu"}},
      {"generator: mu NaN", [&] { setup_with([](auto& o) { o.mu = kNaN; }); }, {"mu"}},
      {"generator: tilt_steps 91", [&] { setup_with([](auto& o) { o.inertia.tilt_steps = 91; }); }, {"tilt_steps"}},
      {"generator: roll_steps 0", [&] { setup_with([](auto& o) { o.inertia.roll_steps = 0; }); }, {"roll_steps"}},
      {"generator: offset_steps -1", [&] { setup_with([](auto& o) { o.inertia.offset_steps = -1; }); }, {"offset_steps"}},
      {"generator: offset_step NaN", [&] { setup_with([](auto& o) { o.inertia.offset_step = kNaN; }); }, {"offset_step"}},
      {"generator: tilt_step inf", [&] { setup_with([](auto& o) { o.inertia.tilt_step = kInf; }); }, {"tilt_step"}},
      {"generator: interior_attempts 0", [&] { setup_with([](auto& o) { o.borst.interior_attempts = 0; }); },
       {"interior_attempts"}},
      {"generator: cone half-angle pi/2",
       [&] { setup_with([](auto& o) { o.surface.approach_cone_half_angle = std::numbers::pi / 2; }); },
       {"approach_cone_half_angle"}},
      {"generator: touch_tolerance 0", [&] { setup_with([](auto& o) { o.touch_tolerance = 0.0; }); },
       {"touch_tolerance"}},
      {"generator: inertia candidate past the end",
       [&] {
         const planner::GenerationSetup setup(*object, paper, {});
         const planner::GraspGenerator* g = planner::find_grasp_generator("inertia");
         (void)g->generate(setup, *g->size(*object, paper, {}));
       },
       {"inertia"}},
      {"collision: grasp with a NaN pose",
       [&] {
         const planner::Planner p(object, paper, {});
         planner::Grasp g = planner::Planner(object, paper, {}).plan({}).grasps.at(0).grasp;
         g.X_OG.translation().x() = kNaN;
         (void)p.collision_world().check(paper, g);
       },
       {"finite"}},
      {"collision: grasp with fewer contacts than fingertips",
       [&] {
         const planner::Planner p(object, paper, {});
         planner::Grasp g = p.plan({}).grasps.at(0).grasp;
         g.contacts.pop_back();
         g.fingertip_centers.pop_back();
         (void)p.collision_world().check(paper, g);
       },
       {"fingertip"}},
      {"reachability: NaN pose",
       [&] {
         planner::Environment e;
         e.approach_cone = planner::ApproachCone{};
         Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
         X.linear()(0, 2) = kNaN;  // Z_G, the approach axis
         (void)planner::within_approach_cone(X, e);
       },
       {"finite"}},
      {"plan: no object", [&] { (void)planner::Planner(nullptr, paper, {}); }, {"object"}},
      {"plan: unknown generator", [&] { plan_with([](auto& o) { o.generator = "nope"; }); }, {"nope", "inertia"}},
      {"plan: unknown closure", [&] { plan_with([](auto& o) { o.closure = "nope"; }); }, {"nope", "lp-margin"}},
      {"plan: unknown metric", [&] { plan_with([](auto& o) { o.metric = "nope"; }); }, {"nope", "epsilon"}},
      {"plan: unknown report metric", [&] { plan_with([](auto& o) { o.report_metrics = {"nope"}; }); }, {"nope"}},
      {"plan: threads -1", [&] { plan_with([](auto& o) { o.threads = -1; }); }, {"threads"}},
      {"plan: cone edges 2", [&] { plan_with([](auto& o) { o.cone.edges = 2; }); }, {"edges"}},
      {"plan: rho NaN", [&] { plan_with([](auto& o) { o.rho = kNaN; }); }, {"rho"}},
      {"plan: rho 0", [&] { plan_with([](auto& o) { o.rho = 0.0; }); }, {"rho"}},
      {"plan: generation mu NaN", [&] { plan_with([](auto& o) { o.generation.mu = kNaN; }); }, {"mu"}},
      {"plan: refine evaluations 0", [&] { refine_with([](auto& r) { r.max_evaluations = 0; }); }, {"max_evaluations"}},
      {"plan: refine grasps 0", [&] { refine_with([](auto& r) { r.grasps = 0; }); }, {"grasps"}},
      {"plan: refine offset range NaN", [&] { refine_with([](auto& r) { r.offset_range = kNaN; }); }, {"offset_range"}},
      {"plan: unknown refine method", [] { (void)planner::parse_refine_method("simplex"); }, {"simplex", "cobyla"}},
      {"plan: collision fingertip_tolerance NaN",
       [&] { plan_with([](auto& o) { o.collision.fingertip_tolerance = kNaN; }); }, {"fingertip_tolerance"}},
      {"plan: collision cover_excess -1", [&] { plan_with([](auto& o) { o.collision.cover_excess = -1.0; }); },
       {"cover_excess"}},
  });
}

}  // namespace
}  // namespace inertigrasp
