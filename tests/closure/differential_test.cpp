// Differential tests: random grasps (tests/closure/random_grasps.hpp) through
// every applicable registered test, with the exact tests as referees
// (docs/design.md). Stated boundary margin: a floating test may disagree
// with lp-exact only when the exact LP's |t*| < 1e-7, i.e. on grasps within
// 1e-7 (in LP-A units) of the FC boundary. Exact tests must agree exactly.
#include "random_grasps.hpp"
#include "shared_meshes.hpp"

#include <inertigrasp/geometry/import.hpp>

#include <inertigrasp/closure/force_closure.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

namespace inertigrasp::closure {
namespace {

constexpr double kBoundaryMargin = 1e-7;

const ForceClosureTest& by_id(std::string_view id) {
  const ForceClosureTest* test = find_force_closure_test(id);
  if (test == nullptr) throw std::runtime_error("missing test " + std::string(id));
  return *test;
}

struct Tally {
  int compared = 0, disagreements = 0, fc = 0;
};

/// Runs `ids` on `count` grasps against lp-exact; hull-qhull only on every
/// `hull_stride`-th grasp (it costs milliseconds).
void sweep(std::uint64_t seed, int count, test::RandomGraspOptions grasp_options, const std::vector<std::string>& ids,
           int hull_stride, std::map<std::string, Tally>& tallies) {
  test::RandomGraspGenerator generator(seed, grasp_options);
  const ForceClosureTest& referee = by_id("lp-exact");
  int referee_fc = 0;
  for (int g = 0; g < count; ++g) {
    const test::RandomGrasp grasp = generator.next();
    const ClosureOptions options = test::RandomGraspGenerator::options_for(grasp);
    const ClosureResult exact = referee.test(grasp.contacts, options);
    ASSERT_EQ(exact.status, ClosureStatus::Decided) << "grasp " << g << ": " << exact.reason;
    referee_fc += exact.force_closure;
    for (const std::string& id : ids) {
      if (id == "hull-qhull" && g % hull_stride != 0) continue;
      const ForceClosureTest& test = by_id(id);
      if (test.why_not_applicable(grasp.contacts)) continue;
      const ClosureResult result = test.test(grasp.contacts, options);
      ASSERT_EQ(result.status, ClosureStatus::Decided) << id << " grasp " << g << ": " << result.reason;
      Tally& tally = tallies[id];
      ++tally.compared;
      tally.fc += result.force_closure;
      if (result.force_closure != exact.force_closure) {
        ++tally.disagreements;
        ASSERT_TRUE(exact.margin.has_value()) << id << " grasp " << g;
        EXPECT_LT(std::abs(*exact.margin), kBoundaryMargin)
            << id << " disagrees with lp-exact on grasp " << g << " far from the boundary: exact t* = "
            << *exact.margin << ", " << id << " says " << result.force_closure << " (" << result.reason << ")";
      }
    }
  }
  // Both answers must occur, or the sweep proves nothing.
  EXPECT_GT(referee_fc, count / 10) << "too few FC grasps";
  EXPECT_LT(referee_fc, count - count / 10) << "too few non-FC grasps";
  for (const auto& [id, tally] : tallies)
    ::testing::Test::RecordProperty(id + "_compared_disagreed",
                                    std::to_string(tally.compared) + "/" + std::to_string(tally.disagreements));
}

TEST(Differential, HardFingerGraspsAgreeWithTheExactLp) {
  test::RandomGraspOptions options;  // 3-6 hard contacts, mu in [0.1, 1], tilt up to 0.6 rad
  std::map<std::string, Tally> tallies;
  sweep(20261214, 3000, options, {"li-geometric", "lp-margin", "hull-qhull"}, 10, tallies);
  EXPECT_GE(tallies.at("li-geometric").compared, 500);
  EXPECT_GE(tallies.at("lp-margin").compared, 3000);
  EXPECT_GE(tallies.at("hull-qhull").compared, 250);
}

TEST(Differential, SoftFingerGraspsAgreeWithTheExactLp) {
  test::RandomGraspOptions options;
  options.min_contacts = 3;
  options.max_contacts = 4;
  options.model = wrench::ContactModel::SoftFinger;
  options.max_tilt = 0.9;
  std::map<std::string, Tally> tallies;
  sweep(7, 600, options, {"lp-margin", "hull-qhull"}, 10, tallies);
  EXPECT_GE(tallies.at("lp-margin").compared, 600);
}

TEST(Differential, FrictionlessGraspsAgreeWithTheExactLp) {
  // Frictionless needs >= 7 contacts; mixed answers appear from about 10.
  test::RandomGraspOptions options;
  options.min_contacts = 8;
  options.max_contacts = 14;
  options.model = wrench::ContactModel::Frictionless;
  options.max_tilt = 0.2;
  test::RandomGraspGenerator generator(99, options);
  const ForceClosureTest& referee = by_id("lp-exact");
  const ForceClosureTest& floating = by_id("lp-margin");
  int fc = 0;
  for (int g = 0; g < 400; ++g) {
    const auto grasp = generator.next();
    const auto o = test::RandomGraspGenerator::options_for(grasp);
    const ClosureResult exact = referee.test(grasp.contacts, o);
    const ClosureResult result = floating.test(grasp.contacts, o);
    ASSERT_EQ(exact.status, ClosureStatus::Decided);
    ASSERT_EQ(result.status, ClosureStatus::Decided);
    fc += exact.force_closure;
    if (result.force_closure != exact.force_closure) {
      ASSERT_TRUE(exact.margin.has_value());
      EXPECT_LT(std::abs(*exact.margin), kBoundaryMargin) << "grasp " << g;
    }
  }
  EXPECT_GT(fc, 20);
  EXPECT_LT(fc, 380);
}

/// Random contacts on a real mesh: faces picked by area, uniform barycentric
/// points, the inward face normal tilted by up to 0.4 rad; torque reference
/// at the vertex mean, rho the largest vertex distance from it.
void mesh_sweep(const std::filesystem::path& path, std::uint64_t seed, int count) {
  const geometry::TriangleMesh mesh = geometry::import_mesh(path);
  ASSERT_FALSE(mesh.empty());
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) center += v;
  center /= static_cast<double>(mesh.vertices.size());
  double rho = 0.0;
  for (const auto& v : mesh.vertices) rho = std::max(rho, (v - center).norm());
  std::vector<double> cumulative_area;
  double area = 0.0;
  for (std::size_t f = 0; f < mesh.num_triangles(); ++f) {
    area += 0.5 * (mesh.corner(f, 1) - mesh.corner(f, 0)).cross(mesh.corner(f, 2) - mesh.corner(f, 0)).norm();
    cumulative_area.push_back(area);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss;
  ClosureOptions options;
  options.conventions.rho = wrench::given_torque_scale(rho);
  options.conventions.reference_point = center;
  const ForceClosureTest& referee = by_id("lp-exact");
  int fc = 0, compared = 0;
  for (int g = 0; g < count; ++g) {
    std::vector<wrench::Contact> contacts;
    const int n = 3 + g % 3;
    while (static_cast<int>(contacts.size()) < n) {
      const auto f = static_cast<std::size_t>(
          std::lower_bound(cumulative_area.begin(), cumulative_area.end(), uniform(rng) * area) -
          cumulative_area.begin());
      const Eigen::Vector3d a = mesh.corner(f, 0), b = mesh.corner(f, 1), c = mesh.corner(f, 2);
      const Eigen::Vector3d outward = (b - a).cross(c - a);
      if (outward.norm() < 1e-300) continue;  // zero-area face
      double u = uniform(rng), v = uniform(rng);
      if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
      const Eigen::Vector3d axis =
          outward.cross(Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng))).normalized();
      wrench::Contact contact;
      contact.position = a + u * (b - a) + v * (c - a);
      contact.normal = Eigen::AngleAxisd(0.4 * uniform(rng), axis) * (-outward.normalized());
      contact.mu = 0.1 + 0.9 * uniform(rng);
      contacts.push_back(contact);
    }
    const ClosureResult exact = referee.test(contacts, options);
    if (exact.status != ClosureStatus::Decided) {
      EXPECT_EQ(exact.status, ClosureStatus::DegenerateInput) << exact.reason;  // e.g. two samples coincide
      continue;
    }
    fc += exact.force_closure;
    for (const char* id : {"li-geometric", "lp-margin", "hull-qhull"}) {
      if (std::string_view(id) == "hull-qhull" && g % 10 != 0) continue;
      const ForceClosureTest& test = by_id(id);
      if (test.why_not_applicable(contacts)) continue;
      const ClosureResult result = test.test(contacts, options);
      ASSERT_EQ(result.status, ClosureStatus::Decided) << id << ": " << result.reason;
      ++compared;
      if (result.force_closure != exact.force_closure) {
        ASSERT_TRUE(exact.margin.has_value());
        EXPECT_LT(std::abs(*exact.margin), kBoundaryMargin) << id << " on " << path.filename() << " grasp " << g;
      }
    }
  }
  EXPECT_GT(fc, count / 20) << path.filename();
  EXPECT_GT(compared, count);
}

TEST(Differential, RealMeshGraspsAgreeWithTheExactLp) {
  for (const char* name : {"bunny_decimated.off", "decimated-knight.off", "ycb_011_banana_google16k.obj"}) {
    INERTIGRASP_SHARED_MESH_OR_SKIP(path, name);
    SCOPED_TRACE(name);
    mesh_sweep(path, 11, 300);
  }
}

/// Two soft fingers nearly opposite each other on a sphere, so that the
/// segment condition goes both ways.
std::vector<wrench::Contact> near_antipodal_soft_pair(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const auto unit = [&] { return Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized(); };
  const auto turn = [&](const Eigen::Vector3d& v, double max_angle) {
    return Eigen::Vector3d(Eigen::AngleAxisd(max_angle * uniform(rng), v.cross(unit()).normalized()) * v);
  };
  const Eigen::Vector3d u = unit();
  const Eigen::Vector3d v = turn(-u, 0.5);
  std::vector<wrench::Contact> contacts;
  for (const Eigen::Vector3d& p : {u, v}) {
    wrench::Contact c;
    c.position = p;
    c.normal = turn(-p, 0.5);
    c.mu = 0.1 + 0.9 * uniform(rng);
    c.model = wrench::ContactModel::SoftFinger;
    c.torsional_mu = 0.01 + 0.2 * uniform(rng);
    contacts.push_back(c);
  }
  return contacts;
}

/// Nguyen's condition is exact for soft fingers in the limit of small
/// torsional friction. wrench/ models a soft finger linearly (torsion up to
/// torsional_mu times the normal force, on every cone edge), and with that
/// model torsion can also balance a slightly off-line squeeze: the exact LP
/// then finds FC that the segment condition misses. Asserted here: Nguyen
/// never claims FC that the exact LP refutes (beyond the boundary margin),
/// and what it misses has an exact margin t* that shrinks with the torsion
/// (t* < 0.05 max torsional_mu, measured worst 0.018; no misses at torsional_mu <= 1e-8).
void nguyen_sweep(double torsion_lo, double torsion_hi, int count, double& worst_ratio, int& missed, int& fc) {
  std::mt19937_64 rng(5);
  const ForceClosureTest& referee = by_id("lp-exact");
  const ForceClosureTest& nguyen = by_id("nguyen-antipodal");
  const ClosureOptions options;
  std::uniform_real_distribution<double> torsion(torsion_lo, torsion_hi);
  worst_ratio = 0.0;
  missed = fc = 0;
  for (int g = 0; g < count; ++g) {
    auto contacts = near_antipodal_soft_pair(rng);
    for (auto& c : contacts) c.torsional_mu = torsion(rng);
    const ClosureResult exact = referee.test(contacts, options);
    const ClosureResult result = nguyen.test(contacts, options);
    ASSERT_EQ(exact.status, ClosureStatus::Decided) << exact.reason;
    ASSERT_EQ(result.status, ClosureStatus::Decided) << result.reason;
    fc += exact.force_closure;
    if (result.force_closure == exact.force_closure) continue;
    ASSERT_TRUE(exact.margin.has_value());
    if (result.force_closure) {
      EXPECT_GT(*exact.margin, -kBoundaryMargin) << "pair " << g << ": Nguyen FC, exact LP t* = " << *exact.margin;
      continue;
    }
    ++missed;
    const double torsion_max = std::max(contacts[0].torsional_mu, contacts[1].torsional_mu);
    worst_ratio = std::max(worst_ratio, *exact.margin / torsion_max);
    EXPECT_LT(*exact.margin, std::max(0.05 * torsion_max, kBoundaryMargin))
        << "pair " << g << ": exact t* = " << *exact.margin << " with torsional mu " << torsion_max;
  }
}

TEST(Differential, NguyenIsConservativeWithinTheTorsionMargin) {
  const int count = 2000;
  double ratio = 0.0;
  int missed = 0, fc = 0;
  nguyen_sweep(0.01, 0.21, count, ratio, missed, fc);
  EXPECT_GT(fc, count / 10);
  EXPECT_LT(fc, count - count / 10);
  RecordProperty("missed_fc_pairs", missed);
  RecordProperty("worst_t_over_torsional_mu", std::to_string(ratio));
  std::printf("nguyen, torsional mu in [0.01, 0.21]: missed %d of %d FC pairs, worst t*/torsional_mu %.3g\n", missed,
              fc, ratio);
  nguyen_sweep(1e-9, 1e-8, count, ratio, missed, fc);
  std::printf("nguyen, torsional mu in [1e-9, 1e-8]: missed %d of %d FC pairs, worst t*/torsional_mu %.3g\n", missed,
              fc, ratio);
}

TEST(Differential, ExactHullAgreesExactlyWithTheExactLp) {
  test::RandomGraspOptions options;
  options.min_contacts = options.max_contacts = 3;
  test::RandomGraspGenerator generator(31, options);
  const ForceClosureTest& lp = by_id("lp-exact");
  const ForceClosureTest& hull = by_id("hull-exact");
  int fc = 0;
  for (int g = 0; g < 50; ++g) {
    const auto grasp = generator.next();
    const auto o = test::RandomGraspGenerator::options_for(grasp);
    const ClosureResult a = lp.test(grasp.contacts, o);
    const ClosureResult b = hull.test(grasp.contacts, o);
    ASSERT_EQ(a.status, ClosureStatus::Decided);
    ASSERT_EQ(b.status, ClosureStatus::Decided) << b.reason;
    EXPECT_EQ(a.force_closure, b.force_closure) << "grasp " << g << ": lp t* = " << a.margin.value_or(NAN)
                                                << ", hull Q1 = " << b.margin.value_or(NAN);
    fc += a.force_closure;
  }
  EXPECT_GT(fc, 5);
  EXPECT_LT(fc, 45);
}

TEST(Differential, CoulombLiIsBracketedByInscribedAndCircumscribedCones) {
  // Inscribed polygon <= true cone <= circumscribed polygon, so
  // FC(inscribed) => FC(Coulomb) => FC(circumscribed), up to the boundary
  // margin. m = 16 makes the bracket tight (mu / cos(pi/16) = 1.02 mu), so a
  // reduction without the cos(beta) factor falls outside it.
  test::RandomGraspOptions grasp_options;
  grasp_options.min_contacts = grasp_options.max_contacts = 3;
  test::RandomGraspGenerator generator(2003, grasp_options);
  const ForceClosureTest& lp = by_id("lp-exact");
  const ForceClosureTest& li = by_id("li-geometric-coulomb");
  int inscribed_fc = 0, circumscribed_only = 0, coulomb_in_gap = 0;
  for (int g = 0; g < 2000; ++g) {
    const auto grasp = generator.next();
    const auto in = test::RandomGraspGenerator::options_for(grasp, 16, wrench::ConeApproximation::Inscribed);
    const auto out = test::RandomGraspGenerator::options_for(grasp, 16, wrench::ConeApproximation::Circumscribed);
    const ClosureResult coulomb = li.test(grasp.contacts, in);
    const ClosureResult inner = lp.test(grasp.contacts, in);
    const ClosureResult outer = lp.test(grasp.contacts, out);
    ASSERT_EQ(coulomb.status, ClosureStatus::Decided) << coulomb.reason;
    inscribed_fc += inner.force_closure;
    if (inner.force_closure && !coulomb.force_closure) {
      EXPECT_LT(*inner.margin, kBoundaryMargin) << "grasp " << g << ": inscribed FC but Coulomb not";
    }
    if (coulomb.force_closure && !outer.force_closure) {
      EXPECT_GT(outer.margin.value_or(-1.0), -kBoundaryMargin) << "grasp " << g << ": Coulomb FC but circumscribed not";
    }
    if (!inner.force_closure && outer.force_closure) {
      ++circumscribed_only;
      coulomb_in_gap += coulomb.force_closure;
    }
  }
  EXPECT_GT(inscribed_fc, 100);
  EXPECT_GT(circumscribed_only, 5) << "the bracket was never exercised";
  RecordProperty("gap_grasps_coulomb_fc", std::to_string(circumscribed_only) + "/" + std::to_string(coulomb_in_gap));
}

}  // namespace
}  // namespace inertigrasp::closure
