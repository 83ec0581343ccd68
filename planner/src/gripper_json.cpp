// Gripper description files: JSON in and out (format in gripper.hpp).
// nlohmann_json stays in this file.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/gripper.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace inertigrasp::planner {
namespace {

using nlohmann::json;

// Keys of the format; anything else is refused so that a misspelt optional
// key ("finger_lenght") does not silently fall back to a default.
const std::set<std::string>& known_keys() {
  static const std::set<std::string> keys{"name",          "kind",          "description",  "fingertip_radius",
                                          "finger_spacing", "min_opening",  "max_opening",  "finger_length",
                                          "finger_radius", "palm_size",     "contact_model", "mu",
                                          "torsional_mu"};
  return keys;
}

class Reader {
 public:
  Reader(const json& document, std::string source) : document_(document), source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source_ + ": key \"" + key + "\" " + what);
  }

  bool has(const std::string& key) const { return document_.contains(key); }

  double number(const std::string& key, bool required, double fallback) const {
    if (!has(key)) {
      if (required) fail(key, "is missing (required)");
      return fallback;
    }
    const json& value = document_.at(key);
    if (!value.is_number()) fail(key, "must be a number (metres for lengths)");
    return value.get<double>();
  }

  std::string text(const std::string& key, bool required, const std::string& fallback) const {
    if (!has(key)) {
      if (required) fail(key, "is missing (required)");
      return fallback;
    }
    const json& value = document_.at(key);
    if (!value.is_string()) fail(key, "must be a string");
    return value.get<std::string>();
  }

  Eigen::Vector3d vector3(const std::string& key) const {
    if (!has(key)) fail(key, "is missing (required)");
    const json& value = document_.at(key);
    if (!value.is_array() || value.size() != 3) fail(key, "must be a list of 3 numbers [x, y, z]");
    Eigen::Vector3d v;
    for (std::size_t i = 0; i < 3; ++i) {
      if (!value[i].is_number()) fail(key, "must be a list of 3 numbers [x, y, z]");
      v[static_cast<Eigen::Index>(i)] = value[i].get<double>();
    }
    return v;
  }

 private:
  const json& document_;
  std::string source_;
};

}  // namespace

GripperDescription parse_gripper_json(const std::string& text, const std::string& source,
                                      const std::string& default_name) {
  json document;
  try {
    document = json::parse(text);
  } catch (const json::parse_error& error) {
    throw InputError(source + ": not valid JSON (" + error.what() + ")");
  }
  if (!document.is_object()) throw InputError(source + ": a gripper description must be a JSON object");
  for (const auto& item : document.items())
    if (!known_keys().count(item.key())) {
      std::string keys;
      for (const auto& known : known_keys()) keys += (keys.empty() ? "" : ", ") + known;
      throw InputError(source + ": unknown key \"" + item.key() + "\"; accepted keys: " + keys);
    }

  const Reader in(document, source);
  GripperDescription g;
  const std::string kind = in.text("kind", true, "");
  const auto parsed_kind = parse_gripper_kind(kind);
  if (!parsed_kind)
    in.fail("kind", "= \"" + kind + "\" is not a gripper kind; accepted: two-finger-three-contact, parallel-jaw, "
                                   "three-finger");
  g.kind = *parsed_kind;
  g.name = in.text("name", false, default_name);
  g.description = in.text("description", false, "");
  g.fingertip_radius = in.number("fingertip_radius", true, 0.0);
  g.finger_spacing = in.number("finger_spacing", g.kind == GripperKind::TwoFingerThreeContact, 0.0);
  g.min_opening = in.number("min_opening", false, 0.0);
  g.max_opening = in.number("max_opening", true, 0.0);
  g.finger_length = in.number("finger_length", true, 0.0);
  g.finger_radius = in.number("finger_radius", true, 0.0);
  g.palm_size = in.vector3("palm_size");
  const std::string model = in.text("contact_model", false, "hard-finger");
  const auto parsed_model = wrench::parse_contact_model(model);
  if (!parsed_model)
    in.fail("contact_model", "= \"" + model + "\" is not a contact model; accepted: frictionless, hard-finger, "
                                             "soft-finger");
  g.contact_model = *parsed_model;
  g.mu = in.number("mu", false, g.mu);
  g.torsional_mu = in.number("torsional_mu", false, 0.0);
  try {
    validate(g);
  } catch (const InputError& error) {
    throw InputError(source + ": " + error.what());
  }
  return g;
}

GripperDescription load_gripper(const std::filesystem::path& file) {
  std::ifstream stream(file);
  if (!stream) throw InputError(file.string() + ": cannot read the gripper description file");
  std::ostringstream text;
  text << stream.rdbuf();
  return parse_gripper_json(text.str(), file.string(), file.stem().string());
}

GripperDescription gripper_by_name_or_file(const std::string& name_or_file) {
  for (const auto& name : builtin_gripper_names())
    if (name == name_or_file) return builtin_gripper(name);
  std::error_code error;
  if (std::filesystem::is_regular_file(name_or_file, error)) return load_gripper(name_or_file);
  std::string names;
  for (const auto& name : builtin_gripper_names()) names += (names.empty() ? "" : ", ") + name;
  throw InputError("gripper '" + name_or_file + "' is neither a built-in gripper (" + names +
                   ") nor a readable JSON file");
}

std::string to_json(const GripperDescription& g) {
  // Keys in the order a person reads them; numbers with 17 significant
  // digits (nlohmann's default round-trips doubles exactly).
  nlohmann::ordered_json document = nlohmann::ordered_json::object();
  document["name"] = g.name;
  document["kind"] = to_string(g.kind);
  document["description"] = g.description;
  document["fingertip_radius"] = g.fingertip_radius;
  document["finger_spacing"] = g.finger_spacing;
  document["min_opening"] = g.min_opening;
  document["max_opening"] = g.max_opening;
  document["finger_length"] = g.finger_length;
  document["finger_radius"] = g.finger_radius;
  document["palm_size"] = {g.palm_size.x(), g.palm_size.y(), g.palm_size.z()};
  document["contact_model"] = wrench::to_string(g.contact_model);
  document["mu"] = g.mu;
  document["torsional_mu"] = g.torsional_mu;
  return document.dump(2) + "\n";
}

void save_gripper(const GripperDescription& gripper, const std::filesystem::path& file) {
  std::ofstream stream(file);
  stream << to_json(gripper);
  if (!stream) throw InputError(file.string() + ": cannot write the gripper description file");
}

}  // namespace inertigrasp::planner
