// The random baselines, borst-random and surface-random: every grasp valid
// for every gripper on a box, a faceted cylinder and a sphere; determinism
// (same seed -> same candidates in any order of k, different seeds differ);
// the sampling distributions (Borst's interior points average to the
// centroid, surface points are area-uniform over a box's faces); bad input.
#include "analytic_meshes.hpp"
#include "generator_test_checks.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/generator.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <thread>

namespace inertigrasp::planner {
namespace {

using Eigen::Vector3d;

const GraspGenerator& generator(std::string_view id) {
  const GraspGenerator* g = find_grasp_generator(id);
  if (!g) throw std::logic_error("generator not registered");
  return *g;
}

constexpr std::array<std::string_view, 2> kRandom{"borst-random", "surface-random"};
constexpr std::array<GripperKind, 3> kKinds{GripperKind::TwoFingerThreeContact, GripperKind::ParallelJaw,
                                             GripperKind::ThreeFinger};

void expect_same(const Candidate& a, const Candidate& b, const std::string& where) {
  ASSERT_EQ(a.grasp.has_value(), b.grasp.has_value()) << where;
  EXPECT_EQ(a.failure, b.failure) << where;
  if (!a.grasp) return;
  EXPECT_EQ(a.grasp->X_OG.matrix(), b.grasp->X_OG.matrix()) << where;
  ASSERT_EQ(a.grasp->contacts.size(), b.grasp->contacts.size()) << where;
  for (std::size_t i = 0; i < a.grasp->contacts.size(); ++i) {
    EXPECT_EQ(a.grasp->contacts[i].position, b.grasp->contacts[i].position) << where;
    EXPECT_EQ(a.grasp->contacts[i].normal, b.grasp->contacts[i].normal) << where;
  }
}

TEST(RandomGenerators, UnboundedSequences) {
  const auto object = test::object_from(inertigrasp::test::centered_box_mesh({0.05, 0.05, 0.05}), "cube");
  for (std::string_view id : kRandom)
    EXPECT_FALSE(generator(id).size(*object, test::gripper_of(GripperKind::ParallelJaw), {}).has_value()) << id;
}

TEST(RandomGenerators, EveryGraspIsValidOnBoxCylinderAndSphere) {
  const std::vector<std::pair<std::string, geometry::TriangleMesh>> solids{
      {"box", inertigrasp::test::centered_box_mesh({0.06, 0.10, 0.08})},
      {"cylinder", inertigrasp::test::prism_mesh(64, 0.03, 0.1)},
      {"sphere", test::uv_sphere_mesh(0.035, 24, 48)}};
  for (const auto& [name, mesh] : solids) {
    const auto object = test::object_from(mesh, name);
    for (std::string_view id : kRandom)
      for (GripperKind kind : kKinds) {
        GripperDescription g = test::gripper_of(kind);
        if (kind == GripperKind::ThreeFinger) g.max_opening = 0.2;
        GeneratorOptions options;
        options.seed = 7;
        const GenerationSetup setup(*object, g, options);
        int successes = 0;
        std::map<std::string_view, int> failures;
        for (std::uint64_t k = 0; k < 300; ++k) {
          const Candidate c = generator(id).generate(setup, k);
          const std::string where = name + " " + std::string(id) + " " + to_string(kind) + " k=" + std::to_string(k);
          if (!c.grasp) {
            EXPECT_FALSE(c.failure.empty()) << where;
            ++failures[c.failure];
            continue;
          }
          ++successes;
          EXPECT_EQ(c.grasp->origin.generator, id);
          EXPECT_EQ(c.grasp->origin.sample, k);
          test::expect_valid_grasp(*c.grasp, *object, g, where);
          if (::testing::Test::HasFailure()) return;
        }
        EXPECT_GT(successes, 60) << name << " " << id << " " << to_string(kind);
        std::cout << name << " " << id << " " << to_string(kind) << ": " << successes << "/300 ok";
        for (const auto& [why, n] : failures) std::cout << ", " << n << " " << why;
        std::cout << "\n";
      }
  }
}

TEST(RandomGenerators, SameSeedSameCandidatesInAnyOrder) {
  const auto object = test::object_from(inertigrasp::test::prism_mesh(32, 0.03, 0.08), "cylinder");
  for (std::string_view id : kRandom)
    for (GripperKind kind : kKinds) {
      GeneratorOptions options;
      options.seed = 12345;
      const GenerationSetup setup(*object, test::gripper_of(kind), options);
      std::vector<Candidate> forward;
      for (std::uint64_t k = 0; k < 100; ++k) forward.push_back(generator(id).generate(setup, k));
      for (std::uint64_t k = 100; k-- > 0;)
        expect_same(generator(id).generate(setup, k), forward[k], std::string(id) + " k=" + std::to_string(k));
      // A second setup (as another plan() call or thread would build) agrees.
      expect_same(generator(id).generate(*object, test::gripper_of(kind), options, 42), forward[42],
                  std::string(id) + " convenience overload");
      // Another seed gives other candidates.
      options.seed = 54321;
      const GenerationSetup other(*object, test::gripper_of(kind), options);
      int differ = 0, compared = 0;
      for (std::uint64_t k = 0; k < 100; ++k) {
        const Candidate c = generator(id).generate(other, k);
        if (!c.grasp || !forward[k].grasp) continue;
        ++compared;
        if ((c.grasp->X_OG.matrix() - forward[k].grasp->X_OG.matrix()).norm() > 1e-6) ++differ;
      }
      EXPECT_GT(compared, 10) << id;
      EXPECT_EQ(differ, compared) << id << " " << to_string(kind);
    }
}

TEST(RandomGenerators, ThreadsGetTheSequentialCandidates) {
  // The planner evaluates candidates on many threads: four threads taking
  // interleaved k from one shared setup must reproduce the sequential run.
  const auto object = test::object_from(test::uv_sphere_mesh(0.03, 16, 32), "sphere");
  for (const GraspGenerator* g : grasp_generators()) {
    GeneratorOptions options;
    options.seed = 99;
    const GenerationSetup setup(*object, test::gripper_of(GripperKind::TwoFingerThreeContact), options);
    constexpr std::uint64_t n = 400;
    std::vector<Candidate> sequential, parallel(n);
    for (std::uint64_t k = 0; k < n; ++k) sequential.push_back(g->generate(setup, k));
    std::vector<std::thread> threads;
    for (std::uint64_t t = 0; t < 4; ++t)
      threads.emplace_back([&, t] {
        for (std::uint64_t k = t; k < n; k += 4) parallel[k] = g->generate(setup, k);
      });
    for (std::thread& t : threads) t.join();
    for (std::uint64_t k = 0; k < n; ++k)
      expect_same(parallel[k], sequential[k], std::string(g->id()) + " k=" + std::to_string(k));
  }
}

TEST(BorstRandom, FrameOriginsAreUniformInside) {
  // Three-finger grasps keep the sampled interior point as their origin.
  const auto object = test::object_from(inertigrasp::test::box_mesh({0, 0, 0}, {0.04, 0.06, 0.02}), "box");
  GripperDescription g = test::gripper_of(GripperKind::ThreeFinger);
  g.max_opening = 0.3;
  const GenerationSetup setup(*object, g, {});
  Vector3d sum = Vector3d::Zero();
  Vector3d sum_sq = Vector3d::Zero();
  int n = 0;
  for (std::uint64_t k = 0; k < 3000; ++k) {
    const Candidate c = generator("borst-random").generate(setup, k);
    if (!c.grasp) continue;
    const Vector3d o = c.grasp->X_OG.translation();
    EXPECT_TRUE(object->rays().contains(o));
    sum += o;
    sum_sq += o.cwiseProduct(o);
    ++n;
  }
  ASSERT_GT(n, 2000);
  // Uniform on [0, a]: mean a/2, variance a^2/12 (tolerances ~5 standard errors).
  const Vector3d a(0.04, 0.06, 0.02);
  const Vector3d mean = sum / n, var = sum_sq / n - mean.cwiseProduct(mean);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mean[i], a[i] / 2, 5 * a[i] / std::sqrt(12.0 * n)) << i;
    EXPECT_NEAR(var[i], a[i] * a[i] / 12, 0.1 * a[i] * a[i] / 12) << i;
  }
}

TEST(SurfaceRandom, FirstContactsAreAreaUniform) {
  // Faces of a 2 x 4 x 8 cm box: areas 32, 16 and 8 cm^2 per pair, so the
  // first contacts fall on the x, y and z faces with 4/7, 2/7 and 1/7.
  const Vector3d half(0.01, 0.02, 0.04);
  const auto object = test::object_from(inertigrasp::test::box_mesh(-half, half), "box");
  GripperDescription g = test::gripper_of(GripperKind::ParallelJaw);
  g.max_opening = 0.5;
  GeneratorOptions options;
  options.seed = 3;
  const GenerationSetup setup(*object, g, options);
  std::array<int, 3> on_face{};
  int n = 0;
  for (std::uint64_t k = 0; k < 4000; ++k) {
    const Candidate c = generator("surface-random").generate(setup, k);
    if (!c.grasp) continue;
    const Vector3d p = c.grasp->contacts[0].position.cwiseQuotient(half).cwiseAbs();
    int face = 0;
    p.maxCoeff(&face);
    ++on_face[static_cast<std::size_t>(face)];
    ++n;
  }
  // Some samples fail (a jaw line grazing past an edge); they are few
  // enough not to bias the face fractions beyond the tolerance.
  ASSERT_GT(n, 3500);
  const std::array<double, 3> expected{4.0 / 7, 2.0 / 7, 1.0 / 7};
  for (std::size_t i = 0; i < 3; ++i)
    std::cout << "face " << i << ": " << static_cast<double>(on_face[i]) / n << " expected " << expected[i] << "\n";
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(static_cast<double>(on_face[i]) / n, expected[i], 0.03) << "face " << i;
}

TEST(SurfaceRandom, ClosingDirectionsStayInTheCone) {
  // Parallel jaw: jaw 0 sits at P1' = p + R_f n_out and the second jaw closes
  // along X_G = -X = d, the sampled direction: angle(d, inward normal at p)
  // <= the cone's half-angle, atan(mu) by default.
  const auto object = test::object_from(inertigrasp::test::centered_box_mesh({0.04, 0.05, 0.06}), "box");
  for (double mu : {0.2, 0.5, 1.0}) {
    GeneratorOptions options;
    options.mu = mu;
    const GenerationSetup setup(*object, test::gripper_of(GripperKind::ParallelJaw), options);
    double widest = 0.0;
    for (std::uint64_t k = 0; k < 500; ++k) {
      const Candidate c = generator("surface-random").generate(setup, k);
      if (!c.grasp) continue;
      EXPECT_DOUBLE_EQ(c.grasp->contacts[0].mu, mu);
      const double cos_angle = c.grasp->contacts[0].normal.dot(c.grasp->X_OG.linear().col(0));
      widest = std::max(widest, std::acos(std::clamp(cos_angle, -1.0, 1.0)));
    }
    EXPECT_LE(widest, std::atan(mu) + 1e-9) << mu;
    EXPECT_GT(widest, 0.8 * std::atan(mu)) << mu;  // the cone is really sampled
  }
}

TEST(RandomGenerators, BadOptionsThrow) {
  const auto object = test::object_from(inertigrasp::test::centered_box_mesh({0.05, 0.05, 0.05}), "cube");
  GeneratorOptions options;
  options.mu = std::nan("");
  for (std::string_view id : kRandom)
    EXPECT_THROW((void)generator(id).generate(*object, test::gripper_of(GripperKind::ParallelJaw), options, 0),
                 InputError);
  options = {};
  options.borst.interior_attempts = 0;
  EXPECT_THROW((void)generator("borst-random").generate(*object, test::gripper_of(GripperKind::ParallelJaw), options, 0),
               InputError);
}

}  // namespace
}  // namespace inertigrasp::planner
