#include <inertigrasp/wrench/contact.hpp>

#include <cmath>
#include <sstream>

namespace inertigrasp::wrench {

const char* to_string(ContactModel model) {
  switch (model) {
    case ContactModel::Frictionless: return "frictionless";
    case ContactModel::HardFinger: return "hard-finger";
    case ContactModel::SoftFinger: return "soft-finger";
  }
  return "unknown";
}

std::optional<ContactModel> parse_contact_model(const std::string& text) {
  if (text == "frictionless") return ContactModel::Frictionless;
  if (text == "hard" || text == "hard-finger") return ContactModel::HardFinger;
  if (text == "soft" || text == "soft-finger") return ContactModel::SoftFinger;
  return std::nullopt;
}

std::optional<std::string> contact_problem(const Contact& contact) {
  if (!contact.position.allFinite()) return std::string("position is not finite");
  if (!contact.normal.allFinite()) return std::string("normal is not finite");
  // Normals are normalised internally; one this short carries no direction.
  if (contact.normal.norm() < 1e-12) return std::string("normal is zero");
  if (!std::isfinite(contact.mu) || contact.mu < 0.0) {
    std::ostringstream out;
    out << "friction coefficient mu = " << contact.mu << " (accepted: finite, >= 0)";
    return out.str();
  }
  if (contact.model == ContactModel::SoftFinger &&
      (!std::isfinite(contact.torsional_mu) || contact.torsional_mu < 0.0)) {
    std::ostringstream out;
    out << "torsional friction coefficient = " << contact.torsional_mu << " (accepted: finite, >= 0)";
    return out.str();
  }
  return std::nullopt;
}

std::optional<std::string> contacts_problem(std::span<const Contact> contacts) {
  for (std::size_t i = 0; i < contacts.size(); ++i)
    if (auto problem = contact_problem(contacts[i])) return "contact " + std::to_string(i) + ": " + *problem;
  return std::nullopt;
}

}  // namespace inertigrasp::wrench
