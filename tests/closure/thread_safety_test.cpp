// Thread safety: every registered test is stateless, so two threads must
// give exactly the decisions (and margins) of one thread. For lp-margin this
// also checks GLPK: each call owns its glp_prob, and Debian's GLPK 5.0 keeps
// its environment thread-local; a shared environment would corrupt results
// or crash here.
#include "random_grasps.hpp"

#include <inertigrasp/closure/force_closure.hpp>

#include <gtest/gtest.h>

#include <optional>
#include <thread>
#include <vector>

namespace inertigrasp::closure {
namespace {

struct Decision {
  ClosureStatus status;
  bool force_closure;
  std::optional<double> margin;
  bool operator==(const Decision&) const = default;
};

std::vector<Decision> decide_all(const ForceClosureTest& test, const std::vector<test::RandomGrasp>& grasps) {
  std::vector<Decision> decisions;
  decisions.reserve(grasps.size());
  for (const auto& grasp : grasps) {
    const ClosureResult r = test.test(grasp.contacts, test::RandomGraspGenerator::options_for(grasp));
    decisions.push_back({r.status, r.force_closure, r.margin});
  }
  return decisions;
}

TEST(ThreadSafety, TwoThreadsDecideLikeOne) {
  test::RandomGraspOptions options;
  options.min_contacts = 3;
  options.max_contacts = 4;
  test::RandomGraspGenerator generator(42, options);
  std::vector<test::RandomGrasp> grasps;
  for (int i = 0; i < 300; ++i) grasps.push_back(generator.next());
  std::vector<test::RandomGrasp> few(grasps.begin(), grasps.begin() + 40);

  for (const ForceClosureTest* test : force_closure_tests()) {
    if (test->id() == "hull-exact") continue;  // 0.1 s a grasp; it has no shared state either
    SCOPED_TRACE(std::string(test->id()));
    const auto& set = test->id() == "hull-qhull" ? few : grasps;
    const std::vector<Decision> serial = decide_all(*test, set);
    std::vector<Decision> a, b;
    std::thread first([&] { a = decide_all(*test, set); });
    std::thread second([&] { b = decide_all(*test, set); });
    first.join();
    second.join();
    EXPECT_TRUE(a == serial);
    EXPECT_TRUE(b == serial);
  }
}

TEST(ThreadSafety, GlpkUnderSustainedConcurrency) {
  test::RandomGraspGenerator generator(43);
  std::vector<test::RandomGrasp> grasps;
  for (int i = 0; i < 1000; ++i) grasps.push_back(generator.next());
  const ForceClosureTest& lp = *find_force_closure_test("lp-margin");
  const std::vector<Decision> serial = decide_all(lp, grasps);
  std::vector<std::vector<Decision>> results(2);
  std::vector<std::thread> threads;
  for (auto& r : results) threads.emplace_back([&r, &lp, &grasps] { r = decide_all(lp, grasps); });
  for (auto& t : threads) t.join();
  for (const auto& r : results) EXPECT_TRUE(r == serial);
}

}  // namespace
}  // namespace inertigrasp::closure
