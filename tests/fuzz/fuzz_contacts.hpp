// Contact sets and wrench conventions decoded from fuzzer bytes, shared by
// closure_fuzz.cpp and quality_fuzz.cpp.
//
// Layout (after FuzzBytes' number encoding, fuzz_bytes.hpp; each target
// reads its own flags byte before this):
//   byte  count: contacts = count % 65 (0..64)
//   byte  cone:  edges = 3 + cone % 14 (3..16); cone == 255 gives edges =
//                0 (invalid, the targets expect InputError); bit 7 of cone
//                chooses circumscribed cones
//   number rho   (used as a given torque scale; invalid values expected to
//                throw InputError)
//   3 numbers    reference point (the CM)
//   byte  tol:   closure tolerance from {1e-9, 1e-6, 0, 1e-12, 1e-3, -1,
//                NaN, 0.5} (the last three invalid)
//   per contact: byte mode, then by mode % 8:
//     0-4  fresh: position (3 numbers), normal (3), mu (1), model byte
//          (% 3: frictionless, hard, soft), torsional mu (1)
//     5    an exact copy of an earlier contact (coincident points)
//     6    the antipodal partner of the previous contact: position moved by
//          one number along its normal, normal reversed, same mu and model
//     7    an earlier contact's position with a fresh normal (3 numbers)
// Earlier contact k is chosen by one byte (% contacts so far).
#pragma once

#include "fuzz_bytes.hpp"

#include <inertigrasp/wrench/contact.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <vector>

namespace inertigrasp::fuzz {

struct FuzzGrasp {
  std::vector<wrench::Contact> contacts;
  wrench::WrenchConventions conventions;
  double tolerance = 1e-9;
  /// The conventions as decoded are ones the library must accept (cone
  /// edges, rho, reference point): an InputError is then a bug.
  bool conventions_valid = true;
  /// The closure tolerance is in [0, 1e-2) (ClosureOptions accepts that).
  bool tolerance_valid = true;
  /// Every number came from the grid (no huge, tiny or special values).
  bool nice = true;
};

/// How many primitive wrenches the contacts give (wrench/primitive_wrenches.hpp:
/// m per hard contact, 2m per soft one, 1 when frictionless or mu = 0). The
/// targets run the exact CGAL hulls only on small sets: Epeck_d needs about
/// 0.1-0.3 s for 24 points uninstrumented, over 10 s for 128 under ASan.
inline int primitive_wrench_count(const FuzzGrasp& grasp) {
  int count = 0;
  for (const auto& c : grasp.contacts) {
    if (c.model == wrench::ContactModel::Frictionless || c.mu == 0.0) count += 1;
    else count += (c.model == wrench::ContactModel::SoftFinger ? 2 : 1) * grasp.conventions.cone.edges;
  }
  return count;
}

/// The exact-hull budget of the fuzz targets (see primitive_wrench_count).
inline constexpr int kMaxExactHullWrenches = 32;

inline Eigen::Vector3d decode_vector(FuzzBytes& in) {
  const double x = in.number();
  const double y = in.number();
  const double z = in.number();
  return {x, y, z};
}

inline FuzzGrasp decode_grasp(FuzzBytes& in) {
  FuzzGrasp grasp;
  const int count = in.byte() % 65;
  const std::uint8_t cone = in.byte();
  grasp.conventions.cone.edges = cone == 255 ? 0 : 3 + cone % 14;
  grasp.conventions.cone.approximation =
      (cone & 0x80) ? wrench::ConeApproximation::Circumscribed : wrench::ConeApproximation::Inscribed;
  grasp.conventions.rho = {wrench::TorqueScalePolicy::Given, in.number()};
  grasp.conventions.reference_point = decode_vector(in);
  static constexpr std::array<double, 8> tolerances{1e-9, 1e-6, 0.0, 1e-12, 1e-3, -1.0, NAN, 0.5};
  grasp.tolerance = tolerances[in.byte() % tolerances.size()];

  const double rho = grasp.conventions.rho.value;
  grasp.conventions_valid = grasp.conventions.cone.edges >= 3 && std::isfinite(rho) && rho > 0.0 &&
                        grasp.conventions.reference_point.allFinite();
  grasp.tolerance_valid = std::isfinite(grasp.tolerance) && grasp.tolerance >= 0.0 && grasp.tolerance < 1e-2;

  for (int i = 0; i < count && !in.exhausted(); ++i) {
    const std::uint8_t mode = in.byte() % 8;
    const auto earlier = [&]() -> const wrench::Contact& {
      return grasp.contacts[in.byte() % grasp.contacts.size()];
    };
    wrench::Contact c;
    if (mode == 5 && !grasp.contacts.empty()) {
      c = earlier();
    } else if (mode == 6 && !grasp.contacts.empty()) {
      const wrench::Contact& previous = grasp.contacts.back();
      c = previous;
      c.position = previous.position + in.number() * previous.normal;
      c.normal = -previous.normal;
    } else if (mode == 7 && !grasp.contacts.empty()) {
      c = earlier();
      c.normal = decode_vector(in);
    } else {
      c.position = decode_vector(in);
      c.normal = decode_vector(in);
      c.mu = in.number();
      c.model = static_cast<wrench::ContactModel>(in.byte() % 3);
      c.torsional_mu = in.number();
    }
    grasp.contacts.push_back(c);
  }
  grasp.nice = in.nice();
  return grasp;
}

}  // namespace inertigrasp::fuzz
