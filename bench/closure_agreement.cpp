// Agreement experiment for the force-closure tests: random grasps
// (tests/closure/random_grasps.hpp: 3-6 hard contacts on spheres and boxes,
// random mu in [0.1, 1], inward normals tilted up to 0.6 rad) through every
// floating test and the exact LP (the referee), the exact hull on a
// subsample, plus near-antipodal soft pairs for nguyen-antipodal. Prints one
// JSON document: the setup, per-test counts, the pairwise agreement matrix
// and every disagreement with the referee's margin t* (its distance from
// the FC boundary in LP-A units).
//
//   closure_agreement [--grasps N=100000] [--edges M=8] [--qhull-stride S=1]
//                     [--exact-hull-stride S=2000] [--pairs N=20000] [--seed S]
#include "random_grasps.hpp"

#include <inertigrasp/closure/force_closure.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace inertigrasp;

struct Disagreement {
  std::string test;
  long grasp;
  int contacts;
  bool test_fc, exact_fc;
  double exact_margin, test_margin;
};

long arg(int argc, char** argv, const char* name, long fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], name) == 0) return std::stol(argv[i + 1]);
  return fallback;
}

double or_nan(const std::optional<double>& v) { return v ? *v : std::nan(""); }

void print_number(double v) {
  if (std::isfinite(v)) std::printf("%.17g", v);
  else std::printf("null");
}

}  // namespace

int main(int argc, char** argv) {
  const long grasps = arg(argc, argv, "--grasps", 100000);
  const int edges = static_cast<int>(arg(argc, argv, "--edges", 8));
  const long qhull_stride = arg(argc, argv, "--qhull-stride", 1);
  const long exact_hull_stride = arg(argc, argv, "--exact-hull-stride", 2000);
  const long pairs = arg(argc, argv, "--pairs", 20000);
  const auto seed = static_cast<std::uint64_t>(arg(argc, argv, "--seed", 20261214));

  const std::vector<std::string> ids{"li-geometric", "lp-margin", "hull-qhull", "lp-exact", "hull-exact"};
  std::map<std::string, std::map<std::string, std::pair<long, long>>> matrix;  // a -> b -> (both decided, agreed)
  std::map<std::string, long> decided, fc;
  std::map<std::string, double> seconds;
  std::vector<Disagreement> disagreements;
  const auto start = std::chrono::steady_clock::now();

  test::RandomGraspGenerator generator(seed);
  for (long g = 0; g < grasps; ++g) {
    const test::RandomGrasp grasp = generator.next();
    const closure::ClosureOptions options = test::RandomGraspGenerator::options_for(grasp, edges);
    std::map<std::string, closure::ClosureResult> results;
    for (const std::string& id : ids) {
      if (id == "hull-qhull" && g % qhull_stride != 0) continue;
      if (id == "hull-exact" && g % exact_hull_stride != 0) continue;
      const closure::ForceClosureTest* test = closure::find_force_closure_test(id);
      if (test->why_not_applicable(grasp.contacts)) continue;
      closure::ClosureResult r = test->test(grasp.contacts, options);
      seconds[id] += r.seconds;
      if (r.status != closure::ClosureStatus::Decided) continue;
      ++decided[id];
      fc[id] += r.force_closure;
      results.emplace(id, std::move(r));
    }
    for (const auto& [a, ra] : results)
      for (const auto& [b, rb] : results) {
        auto& cell = matrix[a][b];
        ++cell.first;
        cell.second += ra.force_closure == rb.force_closure;
      }
    const auto referee = results.find("lp-exact");
    if (referee == results.end()) continue;
    for (const auto& [id, r] : results)
      if (id != "lp-exact" && r.force_closure != referee->second.force_closure)
        disagreements.push_back({id, g, static_cast<int>(grasp.contacts.size()), r.force_closure,
                                 referee->second.force_closure, or_nan(referee->second.margin), or_nan(r.margin)});
  }

  // Soft-finger pairs for nguyen-antipodal against the exact LP.
  long pair_decided = 0, pair_agreed = 0, pair_fc = 0;
  std::mt19937_64 rng(seed + 1);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const auto unit = [&] { return Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized(); };
  const auto turn = [&](const Eigen::Vector3d& v, double max_angle) {
    return Eigen::Vector3d(Eigen::AngleAxisd(max_angle * uniform(rng), v.cross(unit()).normalized()) * v);
  };
  closure::ClosureOptions pair_options;
  pair_options.conventions.cone.edges = edges;
  for (long g = 0; g < pairs; ++g) {
    const Eigen::Vector3d u = unit();
    std::vector<wrench::Contact> contacts;
    for (const Eigen::Vector3d& p : {u, Eigen::Vector3d(turn(-u, 0.5))})
      contacts.push_back({p, turn(-p, 0.5), 0.1 + 0.9 * uniform(rng), wrench::ContactModel::SoftFinger,
                          0.01 + 0.2 * uniform(rng)});
    const auto nguyen = closure::test_force_closure("nguyen-antipodal", contacts, pair_options);
    const auto exact = closure::test_force_closure("lp-exact", contacts, pair_options);
    seconds["nguyen-antipodal"] += nguyen.seconds;
    if (nguyen.status != closure::ClosureStatus::Decided || exact.status != closure::ClosureStatus::Decided) continue;
    ++pair_decided;
    pair_fc += exact.force_closure;
    if (nguyen.force_closure == exact.force_closure) ++pair_agreed;
    else
      disagreements.push_back({"nguyen-antipodal", g, 2, nguyen.force_closure, exact.force_closure,
                               or_nan(exact.margin), or_nan(nguyen.margin)});
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  double worst = 0.0;
  for (const auto& d : disagreements) worst = std::max(worst, std::abs(d.exact_margin));
  std::printf("{\n  \"setup\": {\"grasps\": %ld, \"edges\": %d, \"seed\": %llu, \"qhull_stride\": %ld, "
              "\"exact_hull_stride\": %ld, \"soft_pairs\": %ld, \"contacts\": \"3-6 hard\", \"mu\": \"[0.1, 1]\", "
              "\"max_tilt_rad\": 0.6, \"referee\": \"lp-exact\", \"wall_seconds\": %.1f},\n",
              grasps, edges, static_cast<unsigned long long>(seed), qhull_stride, exact_hull_stride, pairs, total);
  std::printf("  \"tests\": {");
  bool first = true;
  for (const auto& [id, n] : decided) {
    std::printf("%s\n    \"%s\": {\"decided\": %ld, \"fc\": %ld, \"mean_seconds\": %.3g}", first ? "" : ",", id.c_str(),
                n, fc[id], seconds[id] / static_cast<double>(n));
    first = false;
  }
  std::printf(",\n    \"nguyen-antipodal\": {\"decided\": %ld, \"fc\": %ld, \"agreed_with_lp_exact\": %ld, "
              "\"mean_seconds\": %.3g}\n  },\n",
              pair_decided, pair_fc, pair_agreed, seconds["nguyen-antipodal"] / std::max(1L, pair_decided));
  std::printf("  \"agreement_matrix\": {");
  first = true;
  for (const auto& [a, row] : matrix) {
    std::printf("%s\n    \"%s\": {", first ? "" : ",", a.c_str());
    bool inner = true;
    for (const auto& [b, cell] : row) {
      std::printf("%s\"%s\": [%ld, %ld]", inner ? "" : ", ", b.c_str(), cell.second, cell.first);
      inner = false;
    }
    std::printf("}");
    first = false;
  }
  std::printf("\n  },\n  \"agreement_matrix_format\": \"[agreed, both decided]\",\n");
  std::printf("  \"disagreements_with_lp_exact\": %zu,\n  \"max_abs_referee_margin_of_a_disagreement\": ",
              disagreements.size());
  print_number(worst);
  std::printf(",\n  \"disagreements\": [");
  for (std::size_t i = 0; i < disagreements.size(); ++i) {
    const auto& d = disagreements[i];
    std::printf("%s\n    {\"test\": \"%s\", \"grasp\": %ld, \"contacts\": %d, \"test_fc\": %s, \"exact_fc\": %s, "
                "\"exact_margin\": ",
                i ? "," : "", d.test.c_str(), d.grasp, d.contacts, d.test_fc ? "true" : "false",
                d.exact_fc ? "true" : "false");
    print_number(d.exact_margin);
    std::printf(", \"test_margin\": ");
    print_number(d.test_margin);
    std::printf("}");
  }
  std::printf("\n  ]\n}\n");
  return 0;
}
