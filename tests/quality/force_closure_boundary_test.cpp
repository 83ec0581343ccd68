// On the force-closure boundary the float tests and the float metrics agree
// (wrench::kForceClosureMargin), and so do the exact ones. The grasp: three
// hard contacts (mu 0.3) on the unit sphere, normals to the centre, found by
// a random search; its exact Q1 is 1.44e-17 > 0, which qhull computes as
// 2.8e-17 and the LP as a margin of -4.4e-18.
#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace inertigrasp {
namespace {

std::vector<wrench::Contact> boundary_grasp() {
  const double positions[3][3] = {{-0.32747975261183493, 0.9411529584363754, 0.08359497865153055},
                                  {0.21463031519159828, -0.7811810282345725, -0.5862508242443086},
                                  {0.7953472084655302, 0.53676002526227, -0.28162296296029504}};
  std::vector<wrench::Contact> contacts;
  for (const auto& p : positions) {
    wrench::Contact c;
    c.position = Eigen::Vector3d(p[0], p[1], p[2]);
    c.normal = -c.position;
    c.mu = 0.3;
    contacts.push_back(c);
  }
  return contacts;
}

TEST(ForceClosureBoundary, FloatTestsAndMetricsAgreeAndExactOnesAgree) {
  const std::vector<wrench::Contact> contacts = boundary_grasp();
  closure::ClosureOptions closure_options;
  quality::QualityOptions quality_options;
  for (const char* test : {"hull-qhull", "lp-margin", "li-geometric"}) {
    const closure::ClosureResult r = closure::test_force_closure(test, contacts, closure_options);
    ASSERT_EQ(r.status, closure::ClosureStatus::Decided) << test;
    EXPECT_FALSE(r.force_closure) << test;
  }
  for (const char* metric : {"epsilon-l1/fast", "epsilon-l1/qhull", "epsilon-linf"}) {
    const quality::QualityResult r = quality::evaluate_quality(metric, contacts, quality_options);
    ASSERT_TRUE(r.decided()) << metric;
    EXPECT_EQ(r.value, 0.0) << metric << ": " << r.reason;
  }
  // qhull's Q1 is 2.8e-17 > 0: reported as 0, saying why.
  const quality::QualityResult qhull = quality::evaluate_quality("epsilon-l1/qhull", contacts, quality_options);
  EXPECT_NE(qhull.reason.find("within 1e-09 of the force-closure boundary"), std::string::npos) << qhull.reason;
  // The exact referee and the exact hull test see the true, tiny margin.
  const closure::ClosureResult exact_test = closure::test_force_closure("hull-exact", contacts, closure_options);
  const quality::QualityResult exact_metric = quality::evaluate_quality("epsilon-l1/exact", contacts, quality_options);
  EXPECT_TRUE(exact_test.force_closure);
  EXPECT_GT(exact_metric.value, 0.0);
  EXPECT_LT(exact_metric.value, 1e-16);
}

}  // namespace
}  // namespace inertigrasp
