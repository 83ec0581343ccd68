// One conformance suite run over every registered metric (docs/design.md):
// identity and registry, the bookkeeping of every result, known values on
// the unit-sphere equator grasp (docs/algorithms.md sections 4 and 7), and
// degenerate input giving a status — never an exception, a crash or text on
// stderr.
#include "quality_test_objects.hpp"

#include "captured_stderr.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <unistd.h>

namespace inertigrasp::quality {
namespace {

std::vector<std::string> all_ids() {
  std::vector<std::string> ids;
  for (const QualityMetric* m : quality_metrics()) ids.emplace_back(m->id());
  return ids;
}

bool wrench_space_metric(std::string_view id) {
  return id.starts_with("epsilon") || id.starts_with("gws") || id.starts_with("tws");
}

/// A unit sphere as the object: mesh, CM at the origin, size 2 (diameter), and
/// a feature distance (to the equator plane's opposite, a made-up feature:
/// the distance to the plane x = -2) so every metric applies.
struct SphereObject {
  geometry::TriangleMesh mesh = test::uv_sphere_mesh(1.0, 24, 48);
  ObjectContext context;
  SphereObject() {
    context.mesh = &mesh;
    context.size = 2.0;
    context.mass = 1.0;
    context.distance_to_feature = [](const Eigen::Vector3d& p) { return p.x() + 2.0; };
  }
};

QualityOptions equator_options(const ObjectContext* object) {
  QualityOptions options;
  options.conventions.cone.edges = 8;
  options.conventions.rho = wrench::given_torque_scale(1.0);
  options.object = object;
  return options;
}

class EveryMetric : public ::testing::TestWithParam<std::string> {
 protected:
  const QualityMetric& metric() const { return *find_quality_metric(GetParam()); }
};

TEST_P(EveryMetric, IsRegisteredUnderItsId) {
  const QualityMetric* m = find_quality_metric(GetParam());
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->id(), GetParam());
  EXPECT_FALSE(m->units().empty());
  EXPECT_FALSE(m->capabilities().summary.empty());
  EXPECT_GE(m->capabilities().min_contacts, 1);
  EXPECT_LE(m->capabilities().min_contacts, m->capabilities().max_contacts);
}

TEST_P(EveryMetric, DecidesTheEquatorGraspAndRecordsWhatItUsed) {
  const SphereObject object;
  const auto contacts = test::equator_grasp();
  const QualityResult r = metric().evaluate(contacts, equator_options(&object.context));
  ASSERT_EQ(r.status, QualityStatus::Decided) << r.reason;
  EXPECT_TRUE(std::isfinite(r.value));
  EXPECT_GE(r.value, 0.0);
  EXPECT_EQ(r.metric, metric().id());
  EXPECT_EQ(r.direction, metric().direction());
  EXPECT_FALSE(r.units.empty());
  EXPECT_EQ(r.conventions.cone.edges, 8);
  EXPECT_EQ(r.conventions.rho.value, 1.0);
  EXPECT_GE(r.seconds, 0.0);
  EXPECT_LT(r.seconds, 60.0);
}

TEST_P(EveryMetric, MatchesClosedFormsOnTheEquatorGrasp) {
  // docs/algorithms.md section 4 (mu = 0.5, m = 8, rho = 1) and section 7.
  const std::map<std::string, double> known = {
      {"epsilon-l1/fast", 0.275925},     {"epsilon-l1/qhull", 0.275925}, {"epsilon-l1/exact", 0.275925},
      {"epsilon-linf", 0.670820},        {"gm-min-singular-value", 1.224745},
      {"gm-isotropy", 0.707107},         {"gm-ellipsoid-volume", 13.5},
      {"cm-distance", 0.0},              {"grasp-polygon-area", 3.0 * std::sqrt(3.0) / 4.0},
      {"grasp-polygon-shape", 0.0},
  };
  const auto it = known.find(GetParam());
  if (it == known.end()) GTEST_SKIP() << "no closed form on the equator grasp for " << GetParam();
  const auto contacts = test::equator_grasp();
  const QualityResult r = metric().evaluate(contacts, equator_options(nullptr));
  ASSERT_EQ(r.status, QualityStatus::Decided) << r.reason;
  EXPECT_NEAR(r.value, it->second, 1e-6);
}

TEST_P(EveryMetric, NeedsOnlyWhatItsCapabilitiesSay) {
  const auto contacts = test::equator_grasp();
  const QualityResult r = metric().evaluate(contacts, equator_options(nullptr));
  const QualityCapabilities caps = metric().capabilities();
  if (caps.needs_object_mesh || caps.needs_feature_distance) {
    EXPECT_EQ(r.status, QualityStatus::NotApplicable);
    EXPECT_NE(r.reason.find("needs the object"), std::string::npos) << r.reason;
    EXPECT_TRUE(metric().why_not_applicable(contacts, equator_options(nullptr)).has_value());
  } else {
    EXPECT_EQ(r.status, QualityStatus::Decided) << r.reason;
    EXPECT_FALSE(metric().why_not_applicable(contacts, equator_options(nullptr)).has_value());
  }
}

TEST_P(EveryMetric, ContactCountOutsideCapabilitiesIsNotApplicable) {
  const SphereObject object;
  const std::vector<wrench::Contact> none;
  const QualityResult r = metric().evaluate(none, equator_options(&object.context));
  EXPECT_EQ(r.status, QualityStatus::NotApplicable);
  EXPECT_NE(r.reason.find("0 contacts"), std::string::npos) << r.reason;
}

TEST_P(EveryMetric, UnusableContactsGiveDegenerateInputNotExceptions) {
  const SphereObject object;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int defect = 0; defect < 5; ++defect) {
    auto contacts = test::equator_grasp();
    switch (defect) {
      case 0: contacts[1].position.x() = nan; break;
      case 1: contacts[2].normal = Eigen::Vector3d::Zero(); break;
      case 2: contacts[0].normal.y() = std::numeric_limits<double>::infinity(); break;
      case 3: contacts[0].mu = -0.1; break;
      case 4: contacts[2].mu = nan; break;
    }
    QualityResult r;
    ASSERT_NO_THROW(r = metric().evaluate(contacts, equator_options(&object.context))) << "defect " << defect;
    EXPECT_EQ(r.status, QualityStatus::DegenerateInput) << "defect " << defect;
    EXPECT_FALSE(r.reason.empty());
    EXPECT_TRUE(r.value == 0.0 || std::isnan(r.value)) << r.value;
  }
}

TEST_P(EveryMetric, RankDeficientWrenchesAreAStatusForWrenchSpaceMetrics) {
  const SphereObject object;
  // Two antipodal hard contacts: rank 5 (no moment about their line); the
  // frictionless equator grasp: rank 3.
  for (const auto& contacts : {test::antipodal_pair(), test::equator_grasp(1.0, 0.0)}) {
    QualityResult r;
    ASSERT_NO_THROW(r = metric().evaluate(contacts, equator_options(&object.context)));
    if (wrench_space_metric(GetParam())) {
      EXPECT_EQ(r.status, QualityStatus::DegenerateInput) << r.reason;
      EXPECT_EQ(r.value, 0.0);
    }
  }
  // The grasp matrix ignores friction, but two hard contacts still have rank 5.
  if (GetParam().starts_with("gm-")) {
    const QualityResult r = metric().evaluate(test::antipodal_pair(), equator_options(&object.context));
    EXPECT_EQ(r.status, QualityStatus::DegenerateInput) << r.reason;
    EXPECT_EQ(r.value, 0.0);
  }
}

TEST_P(EveryMetric, InvalidOptionsThrowInputError) {
  const auto contacts = test::equator_grasp();
  QualityOptions bad_edges = equator_options(nullptr);
  bad_edges.conventions.cone.edges = 2;
  EXPECT_THROW((void)metric().evaluate(contacts, bad_edges), InputError);
  QualityOptions bad_rho = equator_options(nullptr);
  bad_rho.conventions.rho.value = 0.0;
  EXPECT_THROW((void)metric().evaluate(contacts, bad_rho), InputError);
  QualityOptions bad_cm = equator_options(nullptr);
  bad_cm.conventions.reference_point.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)metric().evaluate(contacts, bad_cm), InputError);
}

TEST_P(EveryMetric, DegenerateInputPrintsNothingOnStderr) {
  const SphereObject object;
  auto duplicated = test::equator_grasp();
  duplicated[1] = duplicated[0];
  auto collinear = test::equator_grasp();
  collinear[2].position = 0.5 * (collinear[0].position + collinear[1].position);
  const std::string text = test::captured_stderr([&] {
    for (const auto& contacts : {test::antipodal_pair(), test::equator_grasp(1.0, 0.0), duplicated, collinear})
      (void)metric().evaluate(contacts, equator_options(&object.context));
  });
  EXPECT_EQ(text, "") << "the metric wrote to stderr";
}

TEST_P(EveryMetric, SameValueFromTwoThreads) {
  const SphereObject object;
  std::mt19937 rng(7);
  std::vector<std::vector<wrench::Contact>> grasps;
  for (int i = 0; i < 4; ++i) grasps.push_back(test::random_sphere_grasp(rng, 3 + i % 2));
  std::vector<double> serial, parallel_a(grasps.size()), parallel_b(grasps.size());
  for (const auto& g : grasps) serial.push_back(metric().evaluate(g, equator_options(&object.context)).value);
  std::thread a([&] {
    for (std::size_t i = 0; i < grasps.size(); ++i)
      parallel_a[i] = metric().evaluate(grasps[i], equator_options(&object.context)).value;
  });
  std::thread b([&] {
    for (std::size_t i = 0; i < grasps.size(); ++i)
      parallel_b[i] = metric().evaluate(grasps[i], equator_options(&object.context)).value;
  });
  a.join();
  b.join();
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    if (std::isnan(serial[i])) continue;
    EXPECT_EQ(parallel_a[i], serial[i]);
    EXPECT_EQ(parallel_b[i], serial[i]);
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryMetric, ::testing::ValuesIn(all_ids()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(QualityRegistry, IdsAreUniqueAndTheIssueListIsComplete) {
  std::set<std::string> ids;
  for (const auto& id : all_ids()) EXPECT_TRUE(ids.insert(id).second) << "duplicate id " << id;
  for (const char* expected :
       {"epsilon-l1/qhull", "epsilon-l1/exact", "epsilon-l1/fast", "epsilon-linf", "gws-volume", "tws-ellipsoid",
        "stability-border", "cm-distance", "grasp-polygon-area", "grasp-polygon-shape", "gm-min-singular-value",
        "gm-ellipsoid-volume", "gm-isotropy"})
    EXPECT_TRUE(ids.count(expected)) << "missing " << expected;
}

TEST(QualityRegistry, EpsilonL1IsTheFastImplementation) {
  ASSERT_NE(find_quality_metric("epsilon-l1"), nullptr);
  EXPECT_EQ(find_quality_metric("epsilon-l1"), find_quality_metric("epsilon-l1/fast"));
  EXPECT_EQ(find_quality_metric("no-such-metric"), nullptr);
}

TEST(QualityRegistry, UnknownIdThrowsListingTheKnownOnes) {
  const auto contacts = test::equator_grasp();
  try {
    (void)evaluate_quality("no-such-metric", contacts, {});
    FAIL() << "no exception";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("gm-isotropy"), std::string::npos) << error.what();
  }
  EXPECT_NEAR(evaluate_quality("gm-isotropy", contacts, {}).value, 0.707107, 1e-6);
}

TEST(QualityOptions, ForAnObjectUseItsCentreOfMass) {
  ObjectContext object;
  object.center_of_mass = {0.1, 0.2, 0.3};
  wrench::ConeOptions cone;
  cone.edges = 12;
  const QualityOptions options = quality_options(object, cone, wrench::given_torque_scale(0.4));
  EXPECT_EQ(options.conventions.reference_point, object.center_of_mass);
  EXPECT_EQ(options.conventions.cone.edges, 12);
  EXPECT_EQ(options.conventions.rho.value, 0.4);
  EXPECT_EQ(options.object, &object);
  const QualityResult r = evaluate_quality("cm-distance", test::equator_grasp(), options);
  EXPECT_NEAR(r.value, object.center_of_mass.norm(), 1e-15);
  EXPECT_EQ(r.conventions.rho.value, 0.4);
  EXPECT_EQ(r.conventions.reference_point, object.center_of_mass);
}

TEST(QualityRegistry, OnlyTheExactEpsilonClaimsExactness) {
  for (const QualityMetric* m : quality_metrics())
    EXPECT_EQ(m->capabilities().exact, m->id() == "epsilon-l1/exact") << m->id();
}

}  // namespace
}  // namespace inertigrasp::quality
