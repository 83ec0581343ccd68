// Random grasps for the differential tests and the agreement experiment:
// contact points uniformly on a sphere or on the faces of a box (the object
// centred at a random point, which is also the torque reference point),
// inward normals tilted by a random angle so that both answers occur, random
// mu. Deterministic for a given seed.
#pragma once

#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/wrench/contact.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace inertigrasp::test {

enum class GraspShape { Sphere, Box };

struct RandomGraspOptions {
  int min_contacts = 3;
  int max_contacts = 6;
  double mu_min = 0.1;
  double mu_max = 1.0;
  double max_tilt = 0.6;  ///< radians; the normal is rotated by U(0, max_tilt) about a random tangent
  wrench::ContactModel model = wrench::ContactModel::HardFinger;
  double torsional_mu = 0.05;  ///< soft fingers only (a length)
};

struct RandomGrasp {
  GraspShape shape = GraspShape::Sphere;
  std::vector<wrench::Contact> contacts;
  Eigen::Vector3d center{Eigen::Vector3d::Zero()};  ///< object centre = torque reference point
  double rho = 1.0;                                  ///< max distance from the centre to the surface
};

class RandomGraspGenerator {
 public:
  explicit RandomGraspGenerator(std::uint64_t seed, RandomGraspOptions options = {})
      : rng_(seed), options_(options) {}

  RandomGrasp next() {
    RandomGrasp grasp;
    grasp.shape = uniform(0, 1) < 0.5 ? GraspShape::Sphere : GraspShape::Box;
    grasp.center = Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    const int n = std::uniform_int_distribution<int>(options_.min_contacts, options_.max_contacts)(rng_);
    const double radius = uniform(0.05, 2.0);
    const Eigen::Vector3d half(uniform(0.05, 1.0), uniform(0.05, 1.0), uniform(0.05, 1.0));
    grasp.rho = grasp.shape == GraspShape::Sphere ? radius : half.norm();
    for (int i = 0; i < n; ++i) {
      Eigen::Vector3d p, inward;
      if (grasp.shape == GraspShape::Sphere) {
        const Eigen::Vector3d u = random_unit();
        p = radius * u;
        inward = -u;
      } else {
        // A face chosen with probability proportional to its area.
        const double areas[3] = {half.y() * half.z(), half.x() * half.z(), half.x() * half.y()};
        const double pick = uniform(0, areas[0] + areas[1] + areas[2]);
        const int axis = pick < areas[0] ? 0 : (pick < areas[0] + areas[1] ? 1 : 2);
        const double side = uniform(0, 1) < 0.5 ? -1.0 : 1.0;
        for (int k = 0; k < 3; ++k) p(k) = uniform(-half(k), half(k));
        p(axis) = side * half(axis);
        inward = Eigen::Vector3d::Zero();
        inward(axis) = -side;
      }
      wrench::Contact c;
      c.position = grasp.center + p;
      c.normal = tilt(inward, uniform(0, options_.max_tilt));
      c.mu = uniform(options_.mu_min, options_.mu_max);
      c.model = options_.model;
      c.torsional_mu = options_.model == wrench::ContactModel::SoftFinger ? options_.torsional_mu : 0.0;
      grasp.contacts.push_back(c);
    }
    return grasp;
  }

  /// Options with this grasp's reference point and rho and the given cone.
  static closure::ClosureOptions options_for(const RandomGrasp& grasp, int cone_edges = 8,
                                             wrench::ConeApproximation cone = wrench::ConeApproximation::Inscribed) {
    closure::ClosureOptions options;
    options.conventions.cone.edges = cone_edges;
    options.conventions.cone.approximation = cone;
    options.conventions.rho = wrench::given_torque_scale(grasp.rho);
    options.conventions.reference_point = grasp.center;
    return options;
  }

 private:
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

  Eigen::Vector3d random_unit() {
    std::normal_distribution<double> gauss;
    Eigen::Vector3d v;
    do v = Eigen::Vector3d(gauss(rng_), gauss(rng_), gauss(rng_));
    while (v.norm() < 1e-6);
    return v.normalized();
  }

  Eigen::Vector3d tilt(const Eigen::Vector3d& n, double angle) {
    const Eigen::Vector3d axis = n.cross(random_unit()).normalized();
    return Eigen::AngleAxisd(angle, axis) * n;
  }

  std::mt19937_64 rng_;
  RandomGraspOptions options_;
};

}  // namespace inertigrasp::test
