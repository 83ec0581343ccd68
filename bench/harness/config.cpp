#include "config.hpp"

#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/registry.hpp>
#include <inertigrasp/planner/generator.hpp>
#include <inertigrasp/planner/generator_options_json.hpp>
#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/planner/refinement.hpp>
#include <inertigrasp/planner/robust_quality.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace inertigrasp::bench {
namespace {

using nlohmann::json;

/// Where messages point: "<config>: <key path>".
struct Where {
  std::string source;
  std::string path;
  [[nodiscard]] Where operator/(const std::string& key) const { return {source, path.empty() ? key : path + "." + key}; }
  [[nodiscard]] Where operator[](std::size_t i) const { return {source, path + "[" + std::to_string(i) + "]"}; }
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(source + ": " + (path.empty() ? "" : path + ": ") + problem);
  }
};

const std::set<std::string> kAxisKeys = {"objects",  "grippers",   "generators", "closures",          "metrics",
                                         "budgets",  "stop_after", "obstacles",  "refine",            "seeds",
                                         "generator_options", "compare_closures", "compare_metrics", "compare_limits",
                                         "simulate", "description"};

void refuse_unknown_keys(const json& object, const std::set<std::string>& known, const Where& where) {
  for (const auto& [key, value] : object.items()) {
    (void)value;
    if (!known.contains(key)) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      (where / key).fail("unknown key (accepted: " + list + ")");
    }
  }
}

/// An axis: one value or a list of them.
std::vector<json> as_list(const json& value) {
  if (value.is_array()) return std::vector<json>(value.begin(), value.end());
  return {value};
}

std::string as_string(const json& value, const Where& where) {
  if (!value.is_string()) where.fail("expected a string, got " + value.dump());
  return value.get<std::string>();
}

double as_positive(const json& value, const Where& where) {
  if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() <= 0)
    where.fail("expected a finite number > 0, got " + value.dump());
  return value.get<double>();
}

std::uint64_t as_count(const json& value, const Where& where) {
  if (!value.is_number_integer() || value.get<std::int64_t>() < 0)
    where.fail("expected an integer >= 0, got " + value.dump());
  return value.get<std::uint64_t>();
}

std::array<double, 3> as_vector3(const json& value, const Where& where, bool positive) {
  if (!value.is_array() || value.size() != 3) where.fail("expected [x, y, z], got " + value.dump());
  std::array<double, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!value[i].is_number() || !std::isfinite(value[i].get<double>()) || (positive && value[i].get<double>() <= 0))
      where[i].fail(std::string("expected a finite number") + (positive ? " > 0" : "") + ", got " + value[i].dump());
    out[i] = value[i].get<double>();
  }
  return out;
}

std::filesystem::path env_or(const char* name, const std::filesystem::path& fallback) {
  if (const char* value = std::getenv(name); value && *value) return value;
  return fallback;
}

std::filesystem::path resolve_path(const std::string& written, const std::filesystem::path& base_dir) {
  std::string text = written;
  for (const auto& [variable, dir] : {std::pair<std::string, std::filesystem::path>{"${SHARED_MESHES}", shared_meshes_dir()},
                                      std::pair<std::string, std::filesystem::path>{"${CGAL_DATA}", cgal_data_dir()},
                                      std::pair<std::string, std::filesystem::path>{"${OBJECTS}", objects_dir()}}) {
    if (text.starts_with(variable)) return dir.string() + text.substr(variable.size());
  }
  std::filesystem::path path(text);
  return path.is_absolute() ? path : base_dir / path;
}

/// The keys that say how an object is prepared, shared by a file entry and
/// a manifest entry (which applies them to every row).
void parse_preparation(const json& value, const Where& where, ObjectSpec& spec) {
  if (value.contains("longest_side")) spec.longest_side = as_positive(value["longest_side"], where / "longest_side");
  if (value.contains("scale")) spec.scale = as_positive(value["scale"], where / "scale");
  if (spec.longest_side && spec.scale) where.fail("give longest_side or scale, not both");
  if (value.contains("decimate_to")) {
    spec.decimate_to = as_count(value["decimate_to"], where / "decimate_to");
    if (*spec.decimate_to < 4) (where / "decimate_to").fail("expected >= 4 triangles");
  }
  if (value.contains("subdivide")) {
    const std::uint64_t steps = as_count(value["subdivide"], where / "subdivide");
    if (steps > 8) (where / "subdivide").fail("expected 0 to 8 subdivision steps");
    spec.subdivide = static_cast<int>(steps);
  }
  if (value.contains("subdivision")) {
    const std::string kind = as_string(value["subdivision"], where / "subdivision");
    if (kind != "loop" && kind != "midpoint")
      (where / "subdivision").fail("expected \"loop\" or \"midpoint\", got \"" + kind + "\"");
    spec.flat_subdivision = kind == "midpoint";
  }
}

ObjectSpec parse_object(const json& value, const Where& where, const std::filesystem::path& base_dir) {
  refuse_unknown_keys(value, {"name", "file", "longest_side", "scale", "decimate_to", "subdivide", "subdivision"},
                     where);
  ObjectSpec spec;
  if (!value.contains("file")) where.fail("missing \"file\" (or \"manifest\")");
  spec.file_as_written = as_string(value["file"], where / "file");
  spec.file = resolve_path(spec.file_as_written, base_dir);
  spec.name = value.contains("name") ? as_string(value["name"], where / "name") : spec.file.stem().string();
  parse_preparation(value, where, spec);
  return spec;
}

/// One usable row of a manifest (scripts/objects' MANIFEST.tsv).
struct ManifestRow {
  std::string name, file;
  std::optional<double> longest_side;
};

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> fields;
  std::string::size_type start = 0;
  for (;;) {
    const std::string::size_type tab = line.find('\t', start);
    fields.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) return fields;
    start = tab + 1;
  }
}

/// The rows marked usable, in file order. Columns are found by their header
/// names, so that the script may add columns without breaking old configs.
std::vector<ManifestRow> read_manifest(std::istream& in, const std::string& source) {
  auto fail = [&](std::size_t line, const std::string& problem) -> void {
    throw InputError(source + ":" + std::to_string(line) + ": " + problem);
  };
  std::string line;
  if (!std::getline(in, line)) fail(1, "empty manifest (expected a header row)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = split_tabs(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  for (const char* required : {"name", "file", "usable", "longest_side_m"})
    if (!column.contains(required)) fail(1, std::string("no column \"") + required + "\" in the header");
  std::vector<ManifestRow> rows;
  std::set<std::string> names;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = split_tabs(line);
    if (fields.size() != header.size())
      fail(number, std::to_string(fields.size()) + " fields, the header has " + std::to_string(header.size()));
    if (fields[column["usable"]] != "yes") continue;
    ManifestRow row{fields[column["name"]], fields[column["file"]], std::nullopt};
    if (row.name.empty() || row.file.empty()) fail(number, "empty name or file");
    if (!names.insert(row.name).second) fail(number, "name '" + row.name + "' repeated");
    if (const std::string& side = fields[column["longest_side_m"]]; !side.empty()) {
      char* end = nullptr;
      const double value = std::strtod(side.c_str(), &end);
      if (end != side.c_str() + side.size() || !std::isfinite(value) || value <= 0)
        fail(number, "longest_side_m '" + side + "' is not a number > 0");
      row.longest_side = value;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

/// {"manifest": ...}: one object per usable row, each prepared as the entry
/// says (or scaled to the row's longest_side_m). A missing manifest is one
/// unavailable object, so that the run records why nothing was planned.
std::vector<ObjectSpec> parse_manifest_entry(const json& value, const Where& where, const std::filesystem::path& base_dir) {
  refuse_unknown_keys(value, {"manifest", "first", "longest_side", "scale", "decimate_to", "subdivide", "subdivision"},
                     where);
  ObjectSpec common;
  parse_preparation(value, where, common);
  const std::string written = as_string(value["manifest"], where / "manifest");
  const std::filesystem::path manifest = resolve_path(written, base_dir);
  std::optional<std::uint64_t> first;
  if (value.contains("first")) {
    first = as_count(value["first"], where / "first");
    if (*first == 0) (where / "first").fail("expected >= 1");
  }
  std::ifstream in(manifest);
  if (!in) {
    common.name = written;
    common.file_as_written = written;
    common.file = manifest;
    common.unavailable = "manifest not found: " + manifest.string() + " (written as " + written +
                         "; scripts/objects builds the corpus)";
    return {common};
  }
  const std::vector<ManifestRow> rows = read_manifest(in, manifest.string());
  if (rows.empty()) (where / "manifest").fail(manifest.string() + ": no usable row");
  // Rows' relative paths are relative to the manifest; the database keeps
  // them as written through the manifest's own path (e.g. ${OBJECTS}/...).
  const std::string written_dir = std::filesystem::path(written).parent_path().string();
  std::vector<ObjectSpec> objects;
  for (const ManifestRow& row : rows) {
    if (first && objects.size() == *first) break;
    ObjectSpec spec = common;
    spec.name = row.name;
    const bool relative = !row.file.starts_with("${") && !std::filesystem::path(row.file).is_absolute();
    spec.file_as_written = relative && !written_dir.empty() ? written_dir + "/" + row.file : row.file;
    spec.file = resolve_path(row.file, manifest.parent_path());
    if (!common.longest_side && !common.scale) spec.longest_side = row.longest_side;
    objects.push_back(std::move(spec));
  }
  return objects;
}

/// An "objects" item: a file, or a manifest of many.
std::vector<ObjectSpec> parse_objects(const json& value, const Where& where, const std::filesystem::path& base_dir) {
  if (!value.is_object())
    where.fail("expected an object {\"file\": ...} or {\"manifest\": ...}, got " + value.dump());
  if (value.contains("manifest")) return parse_manifest_entry(value, where, base_dir);
  return {parse_object(value, where, base_dir)};
}

std::optional<ObstacleSpec> parse_obstacle(const json& value, const Where& where) {
  if (value.is_null()) return std::nullopt;
  if (!value.is_object()) where.fail("expected null or an object {\"kind\": ...}, got " + value.dump());
  refuse_unknown_keys(value, {"name", "kind", "size", "offset", "height", "distance", "count"}, where);
  ObstacleSpec spec;
  if (!value.contains("kind")) where.fail("missing \"kind\" (accepted: palm-box, box, table, random-box)");
  spec.kind = as_string(value["kind"], where / "kind");
  if (spec.kind != "palm-box" && spec.kind != "box" && spec.kind != "table" && spec.kind != "random-box")
    (where / "kind").fail("'" + spec.kind + "' (accepted: palm-box, box, table, random-box)");
  const bool random = spec.kind == "random-box";
  for (const char* key : {"distance", "count"})
    if (value.contains(key) && !random) (where / key).fail("only a random-box has a " + std::string(key));
  if (random && value.contains("offset")) (where / "offset").fail("a random-box is placed by the seed, not an offset");
  if (value.contains("distance")) {
    spec.distance = as_positive(value["distance"], where / "distance");
  }
  if (value.contains("count")) {
    spec.count = as_count(value["count"], where / "count");
    if (spec.count == 0 || spec.count > 100) (where / "count").fail("expected 1 to 100");
  }
  spec.name = value.contains("name") ? as_string(value["name"], where / "name") : spec.kind;
  if (value.contains("size")) spec.size = as_vector3(value["size"], where / "size", true);
  if (value.contains("offset")) spec.offset = as_vector3(value["offset"], where / "offset", false);
  if (value.contains("height")) {
    if (!value["height"].is_number() || !std::isfinite(value["height"].get<double>()))
      (where / "height").fail("expected a finite number, got " + value["height"].dump());
    spec.height = value["height"].get<double>();
  }
  return spec;
}

std::optional<RefineSpec> parse_refine(const json& value, const Where& where) {
  if (value.is_null()) return std::nullopt;
  if (!value.is_object()) where.fail("expected null or an object {\"method\": ...}, got " + value.dump());
  refuse_unknown_keys(value, {"method", "evaluations", "grasps"}, where);
  RefineSpec spec;
  if (value.contains("method")) spec.method = as_string(value["method"], where / "method");
  try {
    (void)planner::parse_refine_method(spec.method);
  } catch (const InputError& e) {
    (where / "method").fail(e.what());
  }
  if (value.contains("evaluations")) {
    const std::uint64_t n = as_count(value["evaluations"], where / "evaluations");
    if (n < 1 || n > 100000) (where / "evaluations").fail("expected 1 to 100000");
    spec.evaluations = static_cast<int>(n);
  }
  if (value.contains("grasps")) {
    spec.grasps = as_count(value["grasps"], where / "grasps");
    if (spec.grasps < 1) (where / "grasps").fail("expected >= 1");
  }
  return spec;
}

// The planner's one JSON form (generator_options_json.hpp) decides what is
// accepted; its message names the key.
void check_generator_options(const json& value, const Where& where) {
  try {
    (void)planner::generator_options_from_json(value.dump(), "generator_options");
  } catch (const InputError& e) {
    where.fail(e.what());
  }
}

/// One point of the generator_options axis: the planner's options and the
/// set's label.
struct GeneratorOptionSet {
  std::string name;  ///< empty: unnamed
  json options = json::object();
};

GeneratorOptionSet parse_generator_option_set(const json& value, const Where& where) {
  if (!value.is_object()) where.fail("expected an object (generator options, optionally with a \"name\"), got " +
                                     value.dump());
  GeneratorOptionSet set;
  set.options = value;
  if (value.contains("name")) {
    set.name = as_string(value["name"], where / "name");
    if (set.name.empty()) (where / "name").fail("expected a non-empty name");
    set.options.erase("name");
  }
  check_generator_options(set.options, where);
  return set;
}

/// "generator_options": absent (the defaults), one set, or a list of sets
/// with distinct names.
std::vector<GeneratorOptionSet> parse_generator_option_sets(const json& effective, const Where& where) {
  if (!effective.contains("generator_options")) return {GeneratorOptionSet{}};
  const json& value = effective["generator_options"];
  if (!value.is_array()) return {parse_generator_option_set(value, where)};
  if (value.empty()) where.fail("empty list");
  std::vector<GeneratorOptionSet> sets;
  std::set<std::string> names;
  for (std::size_t i = 0; i < value.size(); ++i) {
    sets.push_back(parse_generator_option_set(value[i], where[i]));
    const std::string& name = sets.back().name;
    if (!name.empty() && !names.insert(name).second) (where[i] / "name").fail("'" + name + "' names two sets");
  }
  return sets;
}

std::string joined(const std::vector<std::string>& ids) {
  std::string text;
  for (const std::string& id : ids) text += (text.empty() ? "" : ", ") + id;
  return text;
}

/// The ids of `value` (one or a list), each in `known`; with `all` set the
/// word "all" is accepted too and stands for every id of *all.
std::vector<std::string> parse_ids(const json& value, const Where& where, std::string_view family,
                                   const std::vector<std::string>& known,
                                   const std::vector<std::string>* all = nullptr) {
  std::vector<std::string> ids;
  const std::vector<json> items = as_list(value);
  for (std::size_t i = 0; i < items.size(); ++i) {
    std::string id = as_string(items[i], where[i]);
    if (all != nullptr && id == "all") {
      for (const std::string& k : *all)
        if (std::find(ids.begin(), ids.end(), k) == ids.end()) ids.push_back(k);
      continue;
    }
    if (id == "epsilon-l1") id = "epsilon-l1/fast";  // the registry's alias
    if (std::find(known.begin(), known.end(), id) == known.end())
      where[i].fail(unknown_id_message(family, id, known, all != nullptr ? ", or all" : ""));
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  }
  return ids;
}

std::string parse_gripper(const json& value, const Where& where, const std::filesystem::path& base_dir) {
  const std::string written = as_string(value, where);
  const std::vector<std::string> builtins = planner::builtin_gripper_names();
  if (std::find(builtins.begin(), builtins.end(), written) != builtins.end()) return written;
  const std::filesystem::path file = resolve_path(written, base_dir);
  try {
    (void)planner::load_gripper(file);
  } catch (const InputError& e) {
    where.fail("'" + written + "' is neither a built-in gripper (" + joined(builtins) + ") nor a usable file: " +
               e.what());
  }
  return file.string();
}

bool is_robust_metric(const std::string& id) {
  return std::find(planner::robust_metric_ids.begin(), planner::robust_metric_ids.end(), id) !=
         planner::robust_metric_ids.end();
}

json object_json(const ObjectSpec& o) {
  json j = {{"name", o.name}, {"file", o.file_as_written}, {"subdivide", o.subdivide}};
  j["longest_side"] = o.longest_side ? json(*o.longest_side) : json(nullptr);
  j["scale"] = o.scale ? json(*o.scale) : json(nullptr);
  j["decimate_to"] = o.decimate_to ? json(*o.decimate_to) : json(nullptr);
  if (o.flat_subdivision) j["subdivision"] = "midpoint";  // absent for Loop: older databases keep their keys
  return j;
}

}  // namespace

std::filesystem::path shared_meshes_dir() { return env_or("SHARED_MESHES", INERTIGRASP_BENCH_SHARED_MESHES); }
std::filesystem::path cgal_data_dir() { return env_or("CGAL_DATA", INERTIGRASP_BENCH_CGAL_DATA); }
std::filesystem::path objects_dir() {
  return env_or("OBJECTS", std::filesystem::path(INERTIGRASP_BENCH_SOURCE_DIR) / "out" / "objects");
}

json Configuration::parameters() const {
  json j;
  j["object"] = object_json(object);
  j["gripper"] = gripper;
  j["generator"] = generator;
  j["closure"] = closure;
  j["metric"] = metric;
  j["budget"] = budget;
  j["stop_after"] = stop_after ? json(*stop_after) : json(nullptr);
  if (obstacle) {
    j["obstacle"] = {{"name", obstacle->name}, {"kind", obstacle->kind}, {"size", obstacle->size},
                     {"offset", obstacle->offset}, {"height", obstacle->height}};
    if (obstacle->kind == "random-box") {
      j["obstacle"]["distance"] = obstacle->distance;
      j["obstacle"]["count"] = obstacle->count;
    }
  } else {
    j["obstacle"] = nullptr;
  }
  if (refine) {
    j["refine"] = {{"method", refine->method}, {"evaluations", refine->evaluations}, {"grasps", refine->grasps}};
  } else {
    j["refine"] = nullptr;
  }
  j["generator_options"] = generator_options;
  // Only when named, so that the keys of unnamed sets stay as before.
  if (!generator_options_name.empty()) j["generator_options_name"] = generator_options_name;
  j["compare_closures"] = compare_closures;
  j["compare_metrics"] = compare_metrics;
  // Only when set, so that keys of configurations without them stay as before.
  if (!compare_limits.empty()) j["compare_limits"] = compare_limits;
  if (simulate) {
    j["simulate"] = {{"grasps", simulate->grasps},
                     {"density", simulate->density ? json(*simulate->density) : json(nullptr)},
                     {"mass", simulate->mass ? json(*simulate->mass) : json(nullptr)}};
    if (simulate->select == SimulateSpec::Select::Reached) j["simulate"]["select"] = "reached";
  }
  if (std::any_of(compare_metrics.begin(), compare_metrics.end(), is_robust_metric)) {
    const planner::RobustOptions r;
    j["robust"] = {{"samples", r.samples},
                   {"seed", r.seed},
                   {"sigma_translation", r.sigma_translation},
                   {"sigma_rotation", r.sigma_rotation},
                   {"sigma_mu", r.sigma_mu},
                   {"sigma_center_of_mass", r.sigma_center_of_mass}};
  }
  return j;
}

Experiment parse_experiment(const std::string& text, const std::string& source,
                            const std::filesystem::path& base_dir, const std::string& size) {
  const Where root{source, ""};
  if (size != "tiny" && size != "paper" && size != "full")
    throw InputError("--size " + size + " (accepted: tiny, paper, full)");
  json file;
  try {
    file = json::parse(text);
  } catch (const json::parse_error& e) {
    root.fail(std::string("not valid JSON: ") + e.what());
  }
  if (!file.is_object()) root.fail("expected a JSON object at the top level");
  std::set<std::string> top = kAxisKeys;
  top.insert("experiment");
  top.insert("sizes");
  top.insert("analysis");  // the plots' statistics (bench/plots/results.py): stored, never read here
  refuse_unknown_keys(file, top, root);
  if (!file.contains("experiment")) root.fail("missing \"experiment\" (the experiment's name)");

  Experiment experiment;
  experiment.name = as_string(file["experiment"], root / "experiment");
  if (experiment.name.empty()) (root / "experiment").fail("empty name");
  experiment.size = size;

  // Apply the size's overrides: they replace whole top-level keys.
  json effective = file;
  effective.erase("sizes");
  if (file.contains("sizes")) {
    const json& sizes = file["sizes"];
    if (!sizes.is_object()) (root / "sizes").fail("expected an object {\"tiny\": {...}, ...}");
    refuse_unknown_keys(sizes, {"tiny", "paper", "full"}, root / "sizes");
    if (sizes.contains(size)) {
      const json& overrides = sizes[size];
      if (!overrides.is_object()) (root / "sizes" / size).fail("expected an object of overrides");
      refuse_unknown_keys(overrides, kAxisKeys, root / "sizes" / size);
      for (const auto& [key, value] : overrides.items()) effective[key] = value;
    }
  }
  experiment.effective_config = effective;
  if (effective.contains("description"))
    experiment.description = as_string(effective["description"], root / "description");

  auto axis = [&](const std::string& key, json fallback) {
    return as_list(effective.contains(key) ? effective[key] : std::move(fallback));
  };

  if (!effective.contains("objects")) root.fail("missing \"objects\"");
  std::vector<ObjectSpec> objects;
  {
    const std::vector<json> items = as_list(effective["objects"]);
    if (items.empty()) (root / "objects").fail("empty list");
    for (std::size_t i = 0; i < items.size(); ++i)
      for (ObjectSpec& object : parse_objects(items[i], (root / "objects")[i], base_dir)) objects.push_back(std::move(object));
  }
  std::vector<std::string> grippers;
  {
    const std::vector<json> items = axis("grippers", "two-finger-three-contact");
    for (std::size_t i = 0; i < items.size(); ++i) grippers.push_back(parse_gripper(items[i], (root / "grippers")[i], base_dir));
  }
  const std::vector<std::string> generators =
      parse_ids(effective.value("generators", json("inertia")), root / "generators", "generator",
                registry_ids(planner::grasp_generators()));
  const std::vector<std::string> closure_ids = registry_ids(closure::force_closure_tests());
  const std::vector<std::string> metric_ids = registry_ids(quality::quality_metrics());
  const std::vector<std::string> closures =
      parse_ids(effective.value("closures", json("li-geometric")), root / "closures", "force-closure test", closure_ids);
  const std::vector<std::string> metrics =
      parse_ids(effective.value("metrics", json("epsilon-l1/fast")), root / "metrics", "quality metric", metric_ids);
  std::vector<std::uint64_t> budgets;
  {
    const std::vector<json> items = axis("budgets", 0);
    for (std::size_t i = 0; i < items.size(); ++i) budgets.push_back(as_count(items[i], (root / "budgets")[i]));
  }
  std::vector<std::optional<std::uint64_t>> stops;
  {
    const std::vector<json> items = axis("stop_after", nullptr);
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (items[i].is_null()) {
        stops.emplace_back();
      } else {
        const std::uint64_t n = as_count(items[i], (root / "stop_after")[i]);
        if (n == 0) (root / "stop_after")[i].fail("expected null (no stop) or >= 1");
        stops.emplace_back(n);
      }
    }
  }
  std::vector<std::optional<ObstacleSpec>> obstacles;
  {
    const std::vector<json> items = axis("obstacles", nullptr);
    for (std::size_t i = 0; i < items.size(); ++i) obstacles.push_back(parse_obstacle(items[i], (root / "obstacles")[i]));
  }
  std::vector<std::optional<RefineSpec>> refines;
  {
    const std::vector<json> items = axis("refine", nullptr);
    for (std::size_t i = 0; i < items.size(); ++i) refines.push_back(parse_refine(items[i], (root / "refine")[i]));
  }
  {
    const std::vector<json> items = axis("seeds", 0);
    for (std::size_t i = 0; i < items.size(); ++i) experiment.seeds.push_back(as_count(items[i], (root / "seeds")[i]));
    std::set<std::uint64_t> unique(experiment.seeds.begin(), experiment.seeds.end());
    if (unique.size() != experiment.seeds.size()) (root / "seeds").fail("repeated seed");
  }
  const std::vector<GeneratorOptionSet> option_sets = parse_generator_option_sets(effective, root / "generator_options");
  const std::vector<std::string> compare_closures =
      effective.contains("compare_closures")
          ? parse_ids(effective["compare_closures"], root / "compare_closures", "force-closure test", closure_ids,
                      &closure_ids)
          : std::vector<std::string>{};
  // "all" is the registry; the robust estimates (a hundred contact searches
  // each) are named one by one.
  std::vector<std::string> comparable_metrics = metric_ids;
  for (std::string_view id : planner::robust_metric_ids) comparable_metrics.emplace_back(id);
  const std::vector<std::string> compare_metrics =
      effective.contains("compare_metrics") ? parse_ids(effective["compare_metrics"], root / "compare_metrics",
                                                        "quality metric", comparable_metrics, &metric_ids)
                                            : std::vector<std::string>{};

  std::map<std::string, std::uint64_t> compare_limits;
  if (effective.contains("compare_limits")) {
    const json& limits = effective["compare_limits"];
    const Where where = root / "compare_limits";
    if (!limits.is_object()) where.fail("expected an object {\"<test or metric id>\": N}, got " + limits.dump());
    for (const auto& [id, n] : limits.items()) {
      const bool listed = std::find(compare_closures.begin(), compare_closures.end(), id) != compare_closures.end() ||
                          std::find(compare_metrics.begin(), compare_metrics.end(), id) != compare_metrics.end();
      if (!listed) (where / id).fail("not in compare_closures or compare_metrics");
      compare_limits[id] = as_count(n, where / id);
      if (compare_limits[id] == 0) (where / id).fail("expected >= 1");
    }
  }

  std::optional<SimulateSpec> simulate;
  if (effective.contains("simulate") && !effective["simulate"].is_null()) {
    const json& value = effective["simulate"];
    const Where where = root / "simulate";
    if (!value.is_object()) where.fail("expected null or an object {\"grasps\": K, \"density\": D}, got " + value.dump());
    refuse_unknown_keys(value, {"grasps", "density", "mass", "select"}, where);
    SimulateSpec spec;
    if (value.contains("select")) {
      const std::string select = as_string(value["select"], where / "select");
      if (select == "reached") spec.select = SimulateSpec::Select::Reached;
      else if (select != "best") (where / "select").fail("'" + select + "' (accepted: best, reached)");
    }
    if (value.contains("grasps")) spec.grasps = as_count(value["grasps"], where / "grasps");
    if (spec.grasps == 0) (where / "grasps").fail("expected >= 1");
    if (value.contains("density")) spec.density = as_positive(value["density"], where / "density");
    if (value.contains("mass")) spec.mass = as_positive(value["mass"], where / "mass");
    if (spec.density && spec.mass) where.fail("give density or mass, not both");
    simulate = spec;
  }

  std::set<std::string> keys;
  for (const ObjectSpec& object : objects)
    for (const std::string& gripper : grippers)
      for (const std::string& generator : generators)
        for (const std::string& closure : closures)
          for (const std::string& metric : metrics)
            for (const std::uint64_t budget : budgets)
              for (const auto& stop : stops)
                for (const auto& obstacle : obstacles)
                  for (const auto& refine : refines)
                    for (const GeneratorOptionSet& option_set : option_sets) {
                      Configuration c;
                      c.object = object;
                      c.gripper = gripper;
                      c.generator = generator;
                      c.closure = closure;
                      c.metric = metric;
                      c.budget = budget;
                      c.stop_after = stop;
                      c.obstacle = obstacle;
                      c.refine = refine;
                      c.generator_options = option_set.options;
                      c.generator_options_name = option_set.name;
                      c.simulate = simulate;
                      c.compare_closures = compare_closures;
                      c.compare_metrics = compare_metrics;
                      c.compare_limits = compare_limits;
                      if (!keys.insert(c.parameters().dump()).second)
                        root.fail("two identical configurations (a value repeated in a list?): " +
                                  c.parameters().dump());
                      experiment.configurations.push_back(std::move(c));
                    }
  return experiment;
}

Experiment load_experiment(const std::filesystem::path& config_file, const std::string& size) {
  std::ifstream in(config_file);
  if (!in) throw InputError(config_file.string() + ": cannot read the config file");
  std::stringstream text;
  text << in.rdbuf();
  Experiment experiment =
      parse_experiment(text.str(), config_file.string(), config_file.parent_path().empty() ? "." : config_file.parent_path(), size);
  experiment.config_file = config_file;
  return experiment;
}

}  // namespace inertigrasp::bench
