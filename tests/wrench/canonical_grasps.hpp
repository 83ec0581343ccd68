// Canonical grasps with known answers (docs/algorithms.md, sections 2-4), shared
// by the wrench, closure and quality suites.
#pragma once

#include <inertigrasp/wrench/contact.hpp>

#include <cmath>
#include <numbers>
#include <vector>

namespace inertigrasp::test {

/// Three contacts on the equator of a sphere of radius r centred at the
/// origin, at 0/120/240 degrees, inward normals.
inline std::vector<wrench::Contact> equator_grasp(double r = 1.0, double mu = 0.5) {
  std::vector<wrench::Contact> contacts;
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 3.0;
    const Eigen::Vector3d p(r * std::cos(a), r * std::sin(a), 0.0);
    contacts.push_back({p, -p.normalized(), mu, wrench::ContactModel::HardFinger, 0.0});
  }
  return contacts;
}

/// Two hard contacts at +-r along x with inward normals.
inline std::vector<wrench::Contact> antipodal_pair(double r = 1.0, double mu = 0.5) {
  return {{{r, 0, 0}, {-1, 0, 0}, mu, wrench::ContactModel::HardFinger, 0.0},
          {{-r, 0, 0}, {1, 0, 0}, mu, wrench::ContactModel::HardFinger, 0.0}};
}

}  // namespace inertigrasp::test
