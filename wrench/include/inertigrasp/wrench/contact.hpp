// Point contacts between a fingertip and the object (docs/conventions.md,
// "Contacts and friction"): a position, the unit normal pointing INTO the
// object (the direction in which the finger pushes), a Coulomb friction
// coefficient and a contact model.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <span>
#include <string>

namespace inertigrasp::wrench {

enum class ContactModel {
  Frictionless,  ///< force along the normal only
  HardFinger,    ///< point contact with Coulomb friction (the seed paper's model)
  SoftFinger,    ///< hard finger plus a torsional moment about the normal
};

struct Contact {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};  ///< on the object surface, object frame
  Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};   ///< inward; normalised by the wrench code
  double mu = 0.5;                                     ///< Coulomb coefficient, >= 0
  ContactModel model = ContactModel::HardFinger;
  double torsional_mu = 0.0;  ///< soft finger: |tau_n| <= torsional_mu * f_n (a length)
};

[[nodiscard]] const char* to_string(ContactModel model);
/// Parses "frictionless", "hard" / "hard-finger", "soft" / "soft-finger".
[[nodiscard]] std::optional<ContactModel> parse_contact_model(const std::string& text);

/// Why this contact cannot produce wrenches (non-finite or zero normal,
/// non-finite position, negative or non-finite mu, ...), or nothing when it is
/// usable. Force-closure tests and metrics turn this into a status.
[[nodiscard]] std::optional<std::string> contact_problem(const Contact& contact);

/// The first problem among the contacts, prefixed with the contact's index.
[[nodiscard]] std::optional<std::string> contacts_problem(std::span<const Contact> contacts);

}  // namespace inertigrasp::wrench
