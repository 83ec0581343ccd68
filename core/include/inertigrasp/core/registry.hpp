// One way to look members up in the library's registries: force-closure
// tests, quality metrics and grasp generators are each a fixed list of
// members with stable string ids (docs/design.md, "One family, one interface, one registry"), and every
// caller (the planner, the CLI, the harness, Python) finds them and words an
// unknown id the same way: "unknown <family> 'x' (known: a, b, c)".
#pragma once

#include <inertigrasp/core/error.hpp>

#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace inertigrasp {

/// The ids of a registry's members, in registry order. `Registry` is a
/// range of pointers to members with `id()`.
template <class Registry>
[[nodiscard]] std::vector<std::string> registry_ids(const Registry& members) {
  std::vector<std::string> ids;
  for (const auto* member : members) ids.emplace_back(member->id());
  return ids;
}

/// "unknown <family> '<id>' (known: a, b, c[<extra>])", the one wording of
/// the error; `extra` names ids accepted beside the registry's.
[[nodiscard]] inline std::string unknown_id_message(std::string_view family, std::string_view id,
                                                    const std::vector<std::string>& known,
                                                    std::string_view extra = {}) {
  std::string message = "unknown ";
  message += family;
  message += " '";
  message += id;
  message += "' (known: ";
  for (std::size_t i = 0; i < known.size(); ++i) {
    if (i > 0) message += ", ";
    message += known[i];
  }
  message += extra;
  message += ")";
  return message;
}

/// The member with this id, or nullptr.
template <class Registry>
[[nodiscard]] auto find_in_registry(const Registry& members, std::string_view id)
    -> std::remove_cvref_t<decltype(*members.begin())> {
  for (const auto* member : members)
    if (member->id() == id) return member;
  return nullptr;
}

/// The member with this id; InputError with unknown_id_message otherwise.
template <class Registry>
[[nodiscard]] const auto& find_or_throw(const Registry& members, std::string_view id, std::string_view family) {
  const auto* member = find_in_registry(members, id);
  if (member == nullptr) throw InputError(unknown_id_message(family, id, registry_ids(members)));
  return *member;
}

}  // namespace inertigrasp
