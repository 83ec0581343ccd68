#include "stress_families.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <cmath>

namespace inertigrasp::bench {
namespace {

StressGrasp from_random(const test::RandomGrasp& grasp, int cone_edges) {
  return {grasp.contacts, test::RandomGraspGenerator::options_for(grasp, cone_edges), std::nullopt};
}

bool lp_margin_says_fc(std::vector<wrench::Contact> contacts, const std::vector<double>& mu, double scale,
                       const closure::ClosureOptions& options) {
  for (std::size_t i = 0; i < contacts.size(); ++i) contacts[i].mu = scale * mu[i];
  const closure::ClosureResult r = closure::test_force_closure("lp-margin", contacts, options);
  return r.status == closure::ClosureStatus::Decided && r.force_closure;
}

}  // namespace

const std::vector<std::string>& stress_families() {
  static const std::vector<std::string> families{"random", "friction-boundary", "collinear", "coincident",
                                                 "soft-pair-boundary"};
  return families;
}

StressFamily::StressFamily(std::string family, std::uint64_t seed, int cone_edges)
    : family_(std::move(family)), cone_edges_(cone_edges), random_(seed), rng_(seed ^ 0x9e3779b97f4a7c15ULL) {
  bool known = false;
  for (const std::string& f : stress_families()) known = known || f == family_;
  if (!known) throw InputError("unknown stress family '" + family_ + "'");
}

double StressFamily::uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

StressGrasp StressFamily::next() {
  if (family_ == "random") return random();
  if (family_ == "friction-boundary") return at_the_boundary([this] { return random(); });
  if (family_ == "collinear") return on_a_line(false);
  if (family_ == "coincident") return on_a_line(true);
  return at_the_boundary([this] { return soft_pair(); });
}

StressGrasp StressFamily::random() { return from_random(random_.next(), cone_edges_); }

template <typename Source>
StressGrasp StressFamily::at_the_boundary(Source source) {
  // Force closure is monotone in the friction coefficients (larger cones
  // only add wrenches) and these grasps are never FC without friction, so
  // the verdict changes once on s in [0, 1] for a grasp FC at s = 1.
  for (;;) {
    StressGrasp g = source();
    std::vector<double> mu;
    for (const wrench::Contact& c : g.contacts) mu.push_back(c.mu);
    if (!lp_margin_says_fc(g.contacts, mu, 1.0, g.options) || lp_margin_says_fc(g.contacts, mu, 0.0, g.options))
      continue;
    double lo = 0.0, hi = 1.0;
    while (hi - lo > 1e-13) {
      const double mid = 0.5 * (lo + hi);
      (lp_margin_says_fc(g.contacts, mu, mid, g.options) ? hi : lo) = mid;
    }
    const double delta = (uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, uniform(-12.0, -3.0));
    for (std::size_t i = 0; i < g.contacts.size(); ++i) g.contacts[i].mu = hi * (1.0 + delta) * mu[i];
    return g;
  }
}

StressGrasp StressFamily::on_a_line(bool coincident) {
  StressGrasp g = random();
  const Eigen::Vector3d origin = g.contacts.front().position;
  const Eigen::Vector3d direction = (g.contacts.back().position - origin).normalized();
  for (wrench::Contact& c : g.contacts) {
    const double t = coincident ? 0.0 : uniform(-1.0, 1.0);
    c.position = origin + t * direction;
  }
  g.known_force_closure = false;
  return g;
}

StressGrasp StressFamily::soft_pair() {
  std::normal_distribution<double> gauss;
  auto unit = [&] { return Eigen::Vector3d(gauss(rng_), gauss(rng_), gauss(rng_)).normalized(); };
  const Eigen::Vector3d u = unit();
  StressGrasp g;
  for (const Eigen::Vector3d& p : {u, Eigen::Vector3d(-u)}) {
    wrench::Contact c;
    c.position = p;
    // The inward normal turned from the connecting line (-p) by up to 0.5 rad.
    const Eigen::Vector3d axis = p.cross(unit()).normalized();
    c.normal = Eigen::AngleAxisd(uniform(0.0, 0.5), axis) * Eigen::Vector3d(-p);
    c.mu = uniform(0.1, 1.0);
    c.model = wrench::ContactModel::SoftFinger;
    c.torsional_mu = uniform(0.01, 0.2);
    g.contacts.push_back(c);
  }
  g.options.conventions.cone.edges = cone_edges_;
  g.options.conventions.rho = wrench::given_torque_scale(1.0);
  g.options.conventions.reference_point = Eigen::Vector3d::Zero();
  return g;
}

}  // namespace inertigrasp::bench
