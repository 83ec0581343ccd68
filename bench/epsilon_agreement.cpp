// The agreement experiment of the three Q1 implementations: N random grasps
// (default 100 000; 3-10 contacts, m in 4..32 with K = contacts x m capped so
// that qhull stays within milliseconds), fast against qhull on all of them and
// the exact referee on a subsample. Prints one JSON object: the parameters,
// the counts of each outcome, the relative differences where interior, the
// named boundary class (see below), the fast fall-backs, and total times.
//   epsilon_agreement [N] [SEED] [EXACT_SAMPLE] [MAX_POINTS]
//
// Boundary class: grasps whose true Q1 is exactly 0 (the origin on a facet,
// e.g. two contacts that squeeze each other while the rest twist one way about
// their axis) occur with positive probability; on the rounded input |Q1| is
// ~1e-17 and "interior" is decided by round-off. A grasp is counted there when
// some implementation says interior with a value <= 1e-12 max|w|.
#include <inertigrasp/quality/epsilon.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

using inertigrasp::quality::EpsilonResult;
using inertigrasp::quality::EpsilonStatus;
using inertigrasp::wrench::Contact;
using inertigrasp::wrench::WrenchMatrix;
using Clock = std::chrono::steady_clock;

std::vector<Contact> random_grasp(std::mt19937& rng, int count) {
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> mu(0.1, 1.0);
  std::vector<Contact> contacts;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d p = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Eigen::Vector3d noise(gauss(rng), gauss(rng), gauss(rng));
    contacts.push_back({p, (-p + 0.6 * noise).normalized(), mu(rng), inertigrasp::wrench::ContactModel::HardFinger,
                        0.0});
  }
  return contacts;
}

double relative_difference(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-12});
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Comparison {
  long compared = 0, both_interior = 0, both_not_interior = 0, boundary = 0, disagreements = 0;
  long within_1e9 = 0;
  std::vector<double> differences;
  void add(const WrenchMatrix& w, const EpsilonResult& reference, const EpsilonResult& other) {
    ++compared;
    const double limit = 1e-12 * w.colwise().norm().maxCoeff();
    const bool tiny = reference.value <= limit && other.value <= limit;
    if (tiny && (reference.origin_interior || other.origin_interior)) {
      ++boundary;
      return;
    }
    if (reference.origin_interior != other.origin_interior) {
      ++disagreements;
      return;
    }
    if (!reference.origin_interior) {
      ++both_not_interior;
      if (other.value != 0.0 || reference.value != 0.0) ++disagreements;
      return;
    }
    ++both_interior;
    const double d = relative_difference(other.value, reference.value);
    differences.push_back(d);
    if (d <= 1e-9) ++within_1e9;
  }
  std::string json() const {
    std::vector<double> sorted = differences;
    std::sort(sorted.begin(), sorted.end());
    auto quantile = [&](double q) {
      return sorted.empty() ? 0.0 : sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1))];
    };
    char text[512];
    std::snprintf(text, sizeof text,
                  "{\"compared\": %ld, \"both_interior\": %ld, \"both_not_interior\": %ld, "
                  "\"boundary_class\": %ld, \"disagreements\": %ld, \"interior_within_1e-9\": %ld, "
                  "\"relative_difference\": {\"median\": %.3g, \"p99\": %.3g, \"max\": %.3g}}",
                  compared, both_interior, both_not_interior, boundary, disagreements, within_1e9, quantile(0.5),
                  quantile(0.99), sorted.empty() ? 0.0 : sorted.back());
    return text;
  }
};

}  // namespace

int main(int argc, char** argv) {
  const long count = argc > 1 ? std::atol(argv[1]) : 100000;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atol(argv[2])) : 20240601u;
  const long exact_sample = argc > 3 ? std::atol(argv[3]) : 200;
  const int max_points = argc > 4 ? std::atoi(argv[4]) : 128;
  const int exact_max_points = 40;

  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> contacts_dist(3, 10);
  std::uniform_int_distribution<int> edges_dist(4, 32);
  Comparison fast_vs_qhull, fast_vs_exact, qhull_vs_exact;
  long fell_back = 0, statuses_differ = 0, rank_deficient = 0, exact_done = 0;
  double fast_seconds = 0, qhull_seconds = 0, exact_seconds = 0, total_points = 0;
  const long exact_every = exact_sample > 0 ? std::max(1L, count / exact_sample) : 0;
  long next_exact = 0;

  for (long trial = 0; trial < count; ++trial) {
    int n = contacts_dist(rng), m = edges_dist(rng);
    while (n * m > max_points) n = contacts_dist(rng), m = edges_dist(rng);
    inertigrasp::wrench::WrenchConventions conventions;
    conventions.cone.edges = m;
    const WrenchMatrix w = inertigrasp::wrench::primitive_wrenches(random_grasp(rng, n), conventions).wrenches;
    total_points += static_cast<double>(w.cols());

    auto start = Clock::now();
    const EpsilonResult f = inertigrasp::quality::epsilon_l1_fast(w);
    fast_seconds += seconds_since(start);
    start = Clock::now();
    const EpsilonResult q = inertigrasp::quality::epsilon_l1_qhull(w);
    qhull_seconds += seconds_since(start);

    if ((trial + 1) % 10000 == 0) std::fprintf(stderr, "%ld grasps done\n", trial + 1);
    if (f.fell_back) ++fell_back;
    if (f.status != q.status) ++statuses_differ;
    if (q.status == EpsilonStatus::RankDeficient) ++rank_deficient;
    if (f.status == EpsilonStatus::Ok && q.status == EpsilonStatus::Ok) fast_vs_qhull.add(w, q, f);

    // The referee on every exact_every-th grasp (the next one small enough).
    if (exact_every > 0 && trial >= next_exact && w.cols() <= exact_max_points) {
      next_exact += exact_every;
      start = Clock::now();
      const EpsilonResult e = inertigrasp::quality::epsilon_l1_exact(w);
      exact_seconds += seconds_since(start);
      ++exact_done;
      if (e.status == EpsilonStatus::Ok) {
        fast_vs_exact.add(w, e, f);
        qhull_vs_exact.add(w, e, q);
      }
    }
  }

  std::printf("{\n  \"experiment\": \"epsilon-l1 agreement\",\n  \"seed\": %u,\n  \"grasps\": %ld,\n"
              "  \"distribution\": \"contacts uniform 3..10, edges uniform 4..32, resampled while contacts x edges "
              "> %d; contacts on the unit sphere, normals -p + 0.6 N(0, I) normalised, mu uniform [0.1, 1], rho 1\",\n"
              "  \"mean_points\": %.1f,\n  \"rank_deficient\": %ld,\n  \"statuses_differ\": %ld,\n"
              "  \"fast_fell_back\": %ld,\n  \"fast_vs_qhull\": %s,\n"
              "  \"exact_sample\": {\"grasps\": %ld, \"max_points\": %d, \"fast_vs_exact\": %s, "
              "\"qhull_vs_exact\": %s},\n"
              "  \"seconds\": {\"fast_total\": %.3f, \"qhull_total\": %.3f, \"exact_total\": %.3f, "
              "\"fast_mean_us\": %.2f, \"qhull_mean_us\": %.2f, \"exact_mean_ms\": %.2f, \"qhull_over_fast\": %.1f}\n}\n",
              seed, count, max_points, total_points / static_cast<double>(count), rank_deficient, statuses_differ,
              fell_back, fast_vs_qhull.json().c_str(), exact_done, exact_max_points, fast_vs_exact.json().c_str(),
              qhull_vs_exact.json().c_str(), fast_seconds, qhull_seconds, exact_seconds,
              1e6 * fast_seconds / static_cast<double>(count), 1e6 * qhull_seconds / static_cast<double>(count),
              exact_done ? 1e3 * exact_seconds / static_cast<double>(exact_done) : 0.0,
              fast_seconds > 0 ? qhull_seconds / fast_seconds : 0.0);
  return fast_vs_qhull.disagreements == 0 && fast_vs_exact.disagreements == 0 ? 0 : 1;
}
