// GeneratorOptions <-> JSON (generator_options_json.hpp).
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/generator_options_json.hpp>

#include "generator_internal.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace inertigrasp::planner {
namespace {

using json = nlohmann::json;

class Reader {
 public:
  Reader(const json& object, std::string where) : object_(object), where_(std::move(where)) {}

  /// Refuses keys outside `known`, naming them and the accepted ones.
  void only(const std::set<std::string>& known) const {
    if (!object_.is_object()) fail("", "expected a JSON object, got " + object_.dump());
    for (const auto& [key, value] : object_.items()) {
      if (known.count(key)) continue;
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      fail(key, "unknown key (accepted: " + list + ")");
    }
  }

  void number(const char* key, double& out) const {
    if (!object_.contains(key)) return;
    const json& v = object_[key];
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(key, "expected a finite number, got " + v.dump());
    out = v.get<double>();
  }

  void optional_number(const char* key, std::optional<double>& out) const {
    if (!object_.contains(key)) return;
    if (object_[key].is_null()) {
      out.reset();
      return;
    }
    double value = 0.0;
    number(key, value);
    out = value;
  }

  void integer(const char* key, int& out) const {
    if (!object_.contains(key)) return;
    const json& v = object_[key];
    if (!v.is_number_integer()) fail(key, "expected an integer, got " + v.dump());
    out = v.get<int>();
  }

  void count(const char* key, std::uint64_t& out) const {
    if (!object_.contains(key)) return;
    const json& v = object_[key];
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0))
      fail(key, "expected a non-negative integer, got " + v.dump());
    out = v.get<std::uint64_t>();
  }

  void boolean(const char* key, bool& out) const {
    if (!object_.contains(key)) return;
    const json& v = object_[key];
    if (!v.is_boolean()) fail(key, "expected true or false, got " + v.dump());
    out = v.get<bool>();
  }

  /// A string naming one of `names`' values; the message lists them.
  template <class Enum>
  void choice(const char* key, const std::vector<std::pair<std::string, Enum>>& names, Enum& out) const {
    if (!object_.contains(key)) return;
    const json& v = object_[key];
    std::string list;
    for (const auto& [name, value] : names) list += (list.empty() ? "" : ", ") + name;
    if (!v.is_string()) fail(key, "expected a string (" + list + "), got " + v.dump());
    for (const auto& [name, value] : names)
      if (name == v.get<std::string>()) {
        out = value;
        return;
      }
    fail(key, v.dump() + " is not one of " + list);
  }

  [[nodiscard]] std::optional<Reader> section(const char* key) const {
    if (!object_.contains(key)) return std::nullopt;
    return Reader(object_[key], where_ + "." + key);
  }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(where_ + (key.empty() ? "" : "." + key) + ": " + what);
  }
  const json& object_;
  std::string where_;
};

// The JSON names of the inertia generator's ablation options, the first of
// each list being the default.
const std::vector<std::pair<std::string, InertiaCenter>> kCenterNames = {
    {"center-of-mass", InertiaCenter::CenterOfMass}, {"bounding-box", InertiaCenter::BoundingBox}};
const std::vector<std::pair<std::string, InertiaDirections>> kDirectionNames = {
    {"principal", InertiaDirections::Principal}, {"random", InertiaDirections::Random}};
const std::vector<std::pair<std::string, InertiaOrder>> kOrderNames = {{"central", InertiaOrder::Central},
                                                                       {"shuffled", InertiaOrder::Shuffled}};

template <class Enum>
std::string name_of(const std::vector<std::pair<std::string, Enum>>& names, Enum value) {
  for (const auto& [name, v] : names)
    if (v == value) return name;
  return names.front().first;
}

}  // namespace

GeneratorOptions generator_options_from_json(std::string_view text, std::string_view source,
                                             const GeneratorOptions& base) {
  json document;
  try {
    document = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(std::string(source) + ": not valid JSON (" + e.what() + ")");
  }
  GeneratorOptions o = base;
  const Reader root(document, std::string(source));
  root.only({"seed", "mu", "touch_tolerance", "early_link_rejection", "inertia", "borst-random", "surface-random"});
  root.count("seed", o.seed);
  root.optional_number("mu", o.mu);
  root.number("touch_tolerance", o.touch_tolerance);
  root.boolean("early_link_rejection", o.early_link_rejection);
  if (const auto inertia = root.section("inertia")) {
    inertia->only({"tilt_step", "tilt_steps", "roll_steps", "offset_steps", "offset_step", "both_z_signs", "center",
                   "directions", "order", "jitter"});
    inertia->number("tilt_step", o.inertia.tilt_step);
    inertia->integer("tilt_steps", o.inertia.tilt_steps);
    inertia->integer("roll_steps", o.inertia.roll_steps);
    inertia->integer("offset_steps", o.inertia.offset_steps);
    inertia->number("offset_step", o.inertia.offset_step);
    inertia->boolean("both_z_signs", o.inertia.both_z_signs);
    inertia->choice("center", kCenterNames, o.inertia.center);
    inertia->choice("directions", kDirectionNames, o.inertia.directions);
    inertia->choice("order", kOrderNames, o.inertia.order);
    inertia->number("jitter", o.inertia.jitter);
  }
  if (const auto borst = root.section("borst-random")) {
    borst->only({"interior_attempts"});
    borst->integer("interior_attempts", o.borst.interior_attempts);
  }
  if (const auto surface = root.section("surface-random")) {
    surface->only({"approach_cone_half_angle"});
    surface->optional_number("approach_cone_half_angle", o.surface.approach_cone_half_angle);
  }
  try {
    detail::validate_generator_options(o);
  } catch (const InputError& e) {
    throw InputError(std::string(source) + ": " + e.what());
  }
  return o;
}

std::string generator_options_to_json(const GeneratorOptions& o) {
  const auto optional = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  const json j = {
      {"seed", o.seed},
      {"mu", optional(o.mu)},
      {"touch_tolerance", o.touch_tolerance},
      {"early_link_rejection", o.early_link_rejection},
      {"inertia",
       {{"tilt_step", o.inertia.tilt_step},
        {"tilt_steps", o.inertia.tilt_steps},
        {"roll_steps", o.inertia.roll_steps},
        {"offset_steps", o.inertia.offset_steps},
        {"offset_step", o.inertia.offset_step},
        {"both_z_signs", o.inertia.both_z_signs},
        {"center", name_of(kCenterNames, o.inertia.center)},
        {"directions", name_of(kDirectionNames, o.inertia.directions)},
        {"order", name_of(kOrderNames, o.inertia.order)},
        {"jitter", o.inertia.jitter}}},
      {"borst-random", {{"interior_attempts", o.borst.interior_attempts}}},
      {"surface-random", {{"approach_cone_half_angle", optional(o.surface.approach_cone_half_angle)}}},
  };
  return j.dump();
}

}  // namespace inertigrasp::planner
