// One conformance suite run over every registered force-closure test
// (docs/design.md: Drake's shared problems with known answers, TEST_P): canonical
// grasps from docs/algorithms.md sections 2-4 with known decisions, degenerate
// sets, and the registry's own contract.
#include "../wrench/canonical_grasps.hpp"

#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/core/error.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <string>

namespace inertigrasp::closure {
namespace {

using wrench::Contact;
using wrench::ContactModel;

enum class Expect { FC, NotFC, Degenerate };

struct Case {
  std::string name;
  std::vector<Contact> contacts;
  Expect expect;
};

Contact hard(Eigen::Vector3d p, Eigen::Vector3d n, double mu = 0.5) {
  return {p, n, mu, ContactModel::HardFinger, 0.0};
}

/// The equator grasp with every normal rotated by `angle` out of the contact
/// plane (about the contact's tangent along the equator).
std::vector<Contact> tilted_equator(double angle, double mu = 0.5) {
  auto contacts = test::equator_grasp(1.0, mu);
  for (auto& c : contacts) {
    const Eigen::Vector3d tangent = Eigen::Vector3d::UnitZ().cross(c.normal).normalized();
    c.normal = Eigen::AngleAxisd(angle, tangent) * c.normal;
  }
  return contacts;
}

/// Two soft fingers at +-x, each normal rotated by `angle` in the xy-plane.
std::vector<Contact> soft_pair(double angle, double mu = 0.5, double torsional_mu = 0.1) {
  auto contacts = test::antipodal_pair(1.0, mu);
  for (auto& c : contacts) {
    c.model = ContactModel::SoftFinger;
    c.torsional_mu = torsional_mu;
    c.normal = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) * c.normal;
  }
  return contacts;
}

/// Frictionless form closure of the cube [-1,1]^3: two contacts per face,
/// staggered so that every torque axis gets both signs (12 contacts).
std::vector<Contact> frictionless_cube_12() {
  std::vector<Contact> contacts;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0})
      for (double offset : {-0.5, 0.5}) {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        p(axis) = side;
        p((axis + 1) % 3) = offset;
        contacts.push_back({p, -side * Eigen::Vector3d::Unit(axis), 0.0, ContactModel::Frictionless, 0.0});
      }
  return contacts;
}

/// Four contacts at the vertices of a regular tetrahedron on the unit sphere.
std::vector<Contact> tetrahedral_grasp(double mu, ContactModel model = ContactModel::HardFinger) {
  std::vector<Contact> contacts;
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, -1, -1), Eigen::Vector3d(-1, 1, -1),
                                  Eigen::Vector3d(-1, -1, 1)}) {
    const Eigen::Vector3d p = v.normalized();
    contacts.push_back({p, -p, mu, model, 0.0});
  }
  return contacts;
}

std::vector<Case> canonical_cases() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double alpha = std::atan(0.5);
  // Inside the inscribed 8-gon in every direction: its inradius angle.
  const double inscribed = std::atan(0.5 * std::cos(std::numbers::pi / 8));
  std::vector<Case> cases;
  cases.push_back({"equator_mu_0_5", test::equator_grasp(1.0, 0.5), Expect::FC});
  cases.push_back({"equator_radius_3", test::equator_grasp(3.0, 0.5), Expect::FC});
  cases.push_back({"equator_mu_0", test::equator_grasp(1.0, 0.0), Expect::NotFC});
  {
    auto contacts = test::equator_grasp(1.0, 0.5);
    for (auto& c : contacts) c.model = ContactModel::Frictionless;
    cases.push_back({"equator_frictionless", contacts, Expect::NotFC});
  }
  cases.push_back({"equator_tilted_inside_cone", tilted_equator(0.8 * inscribed), Expect::FC});
  cases.push_back({"equator_tilted_beyond_cone", tilted_equator(1.2 * alpha), Expect::NotFC});
  {
    // Normals turned 90 degrees in the plane: all forces tangent, no squeeze.
    auto contacts = test::equator_grasp(1.0, 0.5);
    for (auto& c : contacts) c.normal = Eigen::Vector3d::UnitZ().cross(c.normal);
    cases.push_back({"equator_tangent_normals", contacts, Expect::NotFC});
  }
  {
    // Outward normals: three fingers pushing outward from inside a ring (an
    // internal grasp) balance each other just as well.
    auto contacts = test::equator_grasp(1.0, 0.5);
    for (auto& c : contacts) c.normal = -c.normal;
    cases.push_back({"internal_grasp_outward_normals", contacts, Expect::FC});
  }
  {
    // Three contacts within a 60 degree arc: forces cannot balance.
    std::vector<Contact> contacts;
    for (double deg : {0.0, 30.0, 60.0}) {
      const double a = deg * std::numbers::pi / 180.0;
      const Eigen::Vector3d p(std::cos(a), std::sin(a), 0.0);
      contacts.push_back(hard(p, -p, 0.3));
    }
    cases.push_back({"three_on_an_arc", contacts, Expect::NotFC});
  }
  cases.push_back({"antipodal_hard_pair", test::antipodal_pair(1.0, 0.5), Expect::NotFC});
  cases.push_back({"antipodal_soft_pair", soft_pair(0.0), Expect::FC});
  cases.push_back({"soft_pair_tilted_inside", soft_pair(0.8 * inscribed), Expect::FC});
  cases.push_back({"soft_pair_tilted_beyond", soft_pair(1.2 * alpha), Expect::NotFC});
  {
    auto contacts = soft_pair(0.0);
    contacts[0].normal = -contacts[0].normal;  // one finger pulls
    cases.push_back({"soft_pair_one_outward", contacts, Expect::NotFC});
  }
  {
    auto contacts = soft_pair(0.0);
    for (auto& c : contacts) c.torsional_mu = 0.0;  // soft without torsion = hard
    cases.push_back({"soft_pair_without_torsion", contacts, Expect::NotFC});
  }
  {
    // Collinear hard contacts: no moment about their line (rank 5).
    std::vector<Contact> contacts{hard({-1, 0, 0}, {1, 0, 0}), hard({0, 0, 0}, {0, 1, 0}),
                                  hard({1, 0, 0}, {-1, 0, 0})};
    cases.push_back({"collinear_hard_three", contacts, Expect::NotFC});
  }
  cases.push_back({"tetrahedral_mu_0_5", tetrahedral_grasp(0.5), Expect::FC});
  cases.push_back({"tetrahedral_frictionless", tetrahedral_grasp(0.5, ContactModel::Frictionless), Expect::NotFC});
  cases.push_back({"frictionless_cube_12", frictionless_cube_12(), Expect::FC});
  {
    auto contacts = frictionless_cube_12();
    contacts.resize(11);  // dropping one contact loses a torque sign
    cases.push_back({"frictionless_cube_11", contacts, Expect::NotFC});
  }

  // Degenerate sets: a status with a reason from every test.
  cases.push_back({"no_contacts", {}, Expect::Degenerate});
  cases.push_back({"one_contact", {hard({1, 0, 0}, {-1, 0, 0})}, Expect::Degenerate});
  {
    auto contacts = test::equator_grasp();
    contacts[1].normal = Eigen::Vector3d(nan, 0, 0);
    cases.push_back({"nan_normal", contacts, Expect::Degenerate});
  }
  {
    auto contacts = test::equator_grasp();
    contacts[2].normal = Eigen::Vector3d::Zero();
    cases.push_back({"zero_normal", contacts, Expect::Degenerate});
  }
  {
    auto contacts = test::equator_grasp();
    contacts[0].position = Eigen::Vector3d(0, nan, 0);
    cases.push_back({"nan_position", contacts, Expect::Degenerate});
  }
  {
    auto contacts = test::equator_grasp();
    contacts[0].mu = -0.1;
    cases.push_back({"negative_mu", contacts, Expect::Degenerate});
  }
  {
    auto contacts = test::equator_grasp();
    contacts[0].mu = nan;
    cases.push_back({"nan_mu", contacts, Expect::Degenerate});
  }
  {
    auto contacts = test::equator_grasp();
    contacts[2].position = contacts[0].position;
    cases.push_back({"coincident_contacts", contacts, Expect::Degenerate});
  }
  {
    auto contacts = test::antipodal_pair();
    contacts[1].position = contacts[0].position;
    cases.push_back({"coincident_pair", contacts, Expect::Degenerate});
  }
  return cases;
}

class ConformanceTest : public ::testing::TestWithParam<const ForceClosureTest*> {};

TEST_P(ConformanceTest, CanonicalGraspsGiveTheKnownAnswer) {
  const ForceClosureTest& test = *GetParam();
  const ClosureOptions options;  // m = 8 inscribed, rho = 1, reference point at the origin
  int decided = 0;
  for (const Case& c : canonical_cases()) {
    SCOPED_TRACE(c.name);
    ClosureResult result;
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    ASSERT_NO_THROW(result = test.test(c.contacts, options));
    const std::string out = testing::internal::GetCapturedStdout();
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(out, "") << "the test printed to stdout";
    EXPECT_EQ(err, "") << "the test printed to stderr";
    EXPECT_EQ(result.method, test.id());
    EXPECT_GE(result.seconds, 0.0);
    if (c.expect == Expect::Degenerate) {
      EXPECT_EQ(result.status, ClosureStatus::DegenerateInput) << result.reason;
      EXPECT_FALSE(result.force_closure);
      EXPECT_FALSE(result.reason.empty());
      continue;
    }
    if (auto why = test.why_not_applicable(c.contacts)) {
      EXPECT_EQ(result.status, ClosureStatus::NotApplicable) << result.reason;
      EXPECT_FALSE(result.reason.empty());
      EXPECT_FALSE(result.force_closure);
      continue;
    }
    ++decided;
    ASSERT_EQ(result.status, ClosureStatus::Decided) << result.reason;
    EXPECT_EQ(result.force_closure, c.expect == Expect::FC) << result.reason;
    if (result.force_closure) {
      ASSERT_TRUE(result.margin.has_value());
      EXPECT_GT(*result.margin, 0.0);
      EXPECT_TRUE(result.reason.empty()) << result.reason;
    } else {
      EXPECT_FALSE(result.reason.empty());
    }
  }
  EXPECT_GE(decided, 3) << "the suite must exercise every test on some grasps it decides";
}

TEST_P(ConformanceTest, ApplicabilityFollowsTheCapabilities) {
  const ForceClosureTest& test = *GetParam();
  const ClosureCapabilities caps = test.capabilities();
  EXPECT_FALSE(caps.summary.empty());
  EXPECT_LE(caps.min_contacts, caps.max_contacts);
  EXPECT_GE(caps.min_contacts, 2);
  auto too_few = test::equator_grasp();
  too_few.resize(2);
  // Two equator contacts are usable: only the count can make them inapplicable.
  EXPECT_EQ(test.why_not_applicable(too_few).has_value(), caps.min_contacts > 2);
  std::vector<Contact> many = frictionless_cube_12();
  for (auto& c : many) c.model = ContactModel::HardFinger;
  EXPECT_EQ(test.why_not_applicable(many).has_value(), caps.max_contacts < 12);
  auto soft = test::equator_grasp();
  for (auto& c : soft) {
    c.model = ContactModel::SoftFinger;
    c.torsional_mu = 0.1;
  }
  if (!caps.soft_finger && caps.min_contacts <= 3 && caps.max_contacts >= 3) {
    EXPECT_TRUE(test.why_not_applicable(soft).has_value());
  }
}

TEST_P(ConformanceTest, ScalingTheObjectWithRhoKeepsTheDecision) {
  const ForceClosureTest& test = *GetParam();
  for (double r : {1e-3, 1.0, 1e3}) {
    SCOPED_TRACE(r);
    ClosureOptions options;
    options.conventions.rho = wrench::given_torque_scale(r);
    for (const auto& [contacts, fc] : {std::pair{test::equator_grasp(r, 0.5), true},
                                       std::pair{test::equator_grasp(r, 0.0), false},
                                       std::pair{soft_pair(0.0), true}}) {
      auto scaled = contacts;
      if (contacts.size() == 2)
        for (auto& c : scaled) c.position *= r;
      if (test.why_not_applicable(scaled)) continue;
      const ClosureResult result = test.test(scaled, options);
      ASSERT_EQ(result.status, ClosureStatus::Decided) << result.reason;
      EXPECT_EQ(result.force_closure, fc);
    }
  }
}

TEST_P(ConformanceTest, InvalidOptionsThrowInputError) {
  const ForceClosureTest& test = *GetParam();
  const auto contacts = test::equator_grasp();
  ClosureOptions bad_edges;
  bad_edges.conventions.cone.edges = 2;
  EXPECT_THROW((void)test.test(contacts, bad_edges), InputError);
  ClosureOptions bad_rho;
  bad_rho.conventions.rho.value = 0.0;
  EXPECT_THROW((void)test.test(contacts, bad_rho), InputError);
  ClosureOptions bad_tolerance;
  bad_tolerance.tolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)test.test(contacts, bad_tolerance), InputError);
}

std::string test_name(const ::testing::TestParamInfo<const ForceClosureTest*>& info) {
  std::string name(info.param->id());
  for (char& ch : name)
    if (ch == '-') ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(EveryRegisteredTest, ConformanceTest, ::testing::ValuesIn(force_closure_tests().begin(),
                                                                                   force_closure_tests().end()),
                         test_name);

TEST(Registry, IdsAreStableUniqueAndFindable) {
  std::set<std::string> ids;
  for (const ForceClosureTest* test : force_closure_tests()) {
    EXPECT_TRUE(ids.insert(std::string(test->id())).second) << "duplicate id " << test->id();
    EXPECT_EQ(find_force_closure_test(test->id()), test);
  }
  for (const char* id : {"li-geometric", "li-geometric-coulomb", "nguyen-antipodal", "lp-margin", "lp-exact",
                         "hull-qhull", "hull-exact"})
    EXPECT_TRUE(ids.count(id)) << id;
  EXPECT_EQ(find_force_closure_test("no-such-test"), nullptr);
}

TEST(Registry, UnknownIdThrowsListingTheKnownOnes) {
  try {
    (void)test_force_closure("simplex-magic", test::equator_grasp());
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("simplex-magic"), std::string::npos) << message;
    EXPECT_NE(message.find("lp-margin"), std::string::npos) << message;
    EXPECT_NE(message.find("li-geometric"), std::string::npos) << message;
  }
  EXPECT_TRUE(test_force_closure("lp-margin", test::equator_grasp()).force_closure);
}

TEST(KnownMargins, HullMarginIsFerrariCannyQ1OfTheEquatorGrasp) {
  // docs/algorithms.md section 4: unit sphere, equator, mu = 0.5, m = 8, rho = 1.
  for (const char* id : {"hull-qhull", "hull-exact"}) {
    const ClosureResult result = test_force_closure(id, test::equator_grasp(1.0, 0.5));
    ASSERT_EQ(result.status, ClosureStatus::Decided) << id << ": " << result.reason;
    ASSERT_TRUE(result.margin.has_value());
    EXPECT_NEAR(*result.margin, 0.275925, 2e-6) << id;
  }
}

TEST(KnownMargins, ExactAndFloatingLpAgreeOnTheOptimum) {
  for (const auto& contacts : {test::equator_grasp(1.0, 0.5), tetrahedral_grasp(0.3), frictionless_cube_12()}) {
    const ClosureResult floating = test_force_closure("lp-margin", contacts);
    const ClosureResult exact = test_force_closure("lp-exact", contacts);
    ASSERT_TRUE(floating.margin && exact.margin);
    EXPECT_NEAR(*floating.margin, *exact.margin, 1e-12);
    // Every lambda_k >= t* and they sum to 1, so 0 < t* <= 1/K <= 1/12 here.
    EXPECT_GT(*exact.margin, 0.0);
    EXPECT_LE(*exact.margin, 1.0 / 12 + 1e-15);
  }
}

}  // namespace
}  // namespace inertigrasp::closure
