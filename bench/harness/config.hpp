// Experiment configurations of inertigrasp-bench (docs/experiments.md): a JSON file
// names an experiment and lists, per parameter, the values to take the cross
// product of; each point of that product is one Configuration, run once per
// seed. Per-size overrides (tiny for tests, paper for ./scripts/paper, full)
// replace top-level keys.
//
//   { "experiment": "table1",                    required, the experiments.name
//     "description": "...",                      free text
//     "objects": [ { "name": "horse",            default: the file's stem
//                    "file": "${SHARED_MESHES}/horse_gatech.ply",
//                    "longest_side": 0.12 | "scale": 1.0,   metres / factor
//                    "decimate_to": 600,         edge collapse to ~N triangles (of the closed
//                                                solid when the surface is open)
//                    "subdivide": 2,             subdivision steps after decimation,
//                    "subdivision": "loop" },    "loop" (default) or "midpoint" (flat)
//                  { "manifest": "${OBJECTS}/MANIFEST.tsv",  one object per usable row
//                    "first": 10,                the first N usable rows only (default all)
//                    "longest_side" | "scale" | "decimate_to" | "subdivide" | "subdivision":
//                                                as above, for every row (default: the
//                                                row's longest_side_m) } ],
//     "grippers":   ["two-finger-three-contact"],   built-in name or JSON file
//     "generators": ["inertia"],
//     "closures":   ["li-geometric"],            the planner's filter test
//     "metrics":    ["epsilon-l1/fast"],         the ranking metric
//     "budgets":    [0],                         candidates (0: planner default)
//     "stop_after": [null, 17],                  stop at the first N FC grasps
//     "obstacles":  [null, {"name": "palm-box", "kind": "palm-box",
//                           "size": [0.1, 0.1, 0.04]},
//                    {"kind": "random-box", "size": [0.05, 0.05, 0.05], "distance": 0.01, "count": 3}],
//     "refine":     [null, {"method": "cobyla", "evaluations": 60, "grasps": 1}],
//     "seeds":      [0, 1, 2],
//     "generator_options": { "inertia": { "tilt_steps": 2 }, ... }   one set, or an axis:
//                          [ {"name": "paper"},
//                            {"name": "random-directions", "inertia": {"directions": "random"}} ]
//                          (the planner's JSON form, generator_options_json.hpp, plus
//                          an optional "name", unique in the list, that labels the set)
//                          ("early_link_rejection" is false here unless set:
//                          every candidate's failure reason is recorded)
//     "compare_closures": ["li-geometric", "lp-margin"] | ["all"],
//     "compare_metrics":  ["epsilon-l1/fast", ...] | ["all"],
//     "compare_limits":   {"hull-exact": 4},     per id: evaluate on the first N only
//     "simulate": {"grasps": 5, "density": 1000},  the best K grasps of each run in MuJoCo
//                                                (or "mass": M, kg): the physics table;
//                 "select": "reached"            instead the first K candidates that
//                                                reached the closure stage, FC or not
//     "sizes": { "tiny": { <any key above but experiment/sizes> }, "paper": {...}, "full": {...} } }
//
// Every axis accepts one value or a list. generator_options: a set without a
// "name" gives the configuration key it always had (the set as written);
// a named set adds "generator_options_name" to the key (and so to
// configurations.params_json), and the set without its name is what the
// planner reads. Paths: ${SHARED_MESHES},
// ${CGAL_DATA} and ${OBJECTS} expand from the environment, defaulting to the
// project's ../shared/meshes, the build's extracted libcgal-demo data
// (<build>/cgal-data/data) and the object corpus that scripts/objects builds
// (<repo>/out/objects); other relative paths are relative to the config
// file. A manifest (scripts/objects' MANIFEST.tsv: a header row, then one
// object a row) is read for its columns name, file (expanded as above,
// relative to the manifest's folder), usable ("yes" rows only) and
// longest_side_m; a missing manifest is one object that the runner records
// as skipped, like a missing mesh. Obstacle kinds (environment.hpp, in the object frame):
//   palm-box  a box of `size` (m) centred on the palm of the first
//             force-closure grasp of the obstacle-free inertia plan (the
//             grasp nearest the CM; the seed paper's Figs. 3-4), aligned with
//             its grasp frame, shifted by `offset` (m, grasp frame);
//   box       a box of `size` centred at CM + `offset` (object frame);
//   table     the support plane z = (lowest point of the object) + `height`;
//   random-box `count` boxes of `size`, placed independently of any plan:
//             each in a uniformly random orientation, in a uniformly random
//             direction u from the CM, pushed out along u until the planes
//             normal to u that support the object and the box are
//             `distance` apart (so the box is at least that far from the
//             object); drawn from the run's seed, so each seed is another
//             placement (obstacles.hpp).
// compare_closures: every listed test is evaluated on each candidate that
// reached the planner's closure stage; compare_metrics: every listed metric
// on each force-closure grasp (and on every simulated candidate with
// simulate.select "reached", so that each trial has every metric's value;
// epsilon is 0 off force closure, a metric that cannot decide is stored as
// NULL); both timed per evaluation. Besides the registry's metrics
// ("all"), compare_metrics accepts the planner's robust estimates
// "robust-force-closure", "robust-epsilon", "robust-epsilon-q05"
// (planner/robust_quality.hpp, default RobustOptions, the configuration's
// closure test; the options are recorded as the parameters' "robust"). compare_limits
// caps an expensive one (hull-exact takes about a second per grasp) at the
// first N eligible candidates of each run, in index order, so that the
// others still see every candidate and the agreement on those N is complete.
//
// Errors: a key not listed above, a value of the wrong type or range, an
// unknown id: InputError "<config>: <key path>: <problem>". A missing mesh
// file is not an error here: the runner records it as skipped.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace inertigrasp::bench {

struct ObjectSpec {
  std::string name;
  std::string file_as_written;  ///< before ${...} expansion, for the database
  std::filesystem::path file;   ///< resolved
  std::optional<double> longest_side;
  std::optional<double> scale;
  std::optional<std::uint64_t> decimate_to;
  int subdivide = 0;
  /// How `subdivide` splits: Loop's smoothing scheme (the default), or
  /// flat midpoint splits that leave the surface where it is (the same
  /// object at 4^k times the facets: the scaling experiment).
  bool flat_subdivision = false;
  /// Why the object cannot exist (a manifest that is not there): the runner
  /// records its configurations as skipped with this reason.
  std::optional<std::string> unavailable;
};

struct ObstacleSpec {
  std::string name;
  std::string kind;  ///< "palm-box" | "box" | "table" | "random-box"
  std::array<double, 3> size{0.1, 0.1, 0.04};
  std::array<double, 3> offset{0.0, 0.0, 0.0};
  double height = 0.0;
  double distance = 0.01;  ///< random-box: the gap (m) between the object's and each box's supporting planes
  std::uint64_t count = 1;  ///< random-box: boxes per run
};

/// `"simulate": {"grasps": K, "density": D | "mass": M, "select": S}`: K
/// grasps of every run executed in MuJoCo (simulation/), into the physics
/// table. One set for the experiment, not an axis.
struct SimulateSpec {
  /// Best: the K best-ranked force-closure grasps. Reached: the first K
  /// candidates (index order) that passed reachability and collision,
  /// whatever the closure test said: the sample on which a metric's power
  /// to predict physical success is measured.
  enum class Select { Best, Reached };
  std::uint64_t grasps = 5;
  Select select = Select::Best;
  std::optional<double> density;  ///< kg/m^3; neither: simulation::default_density
  std::optional<double> mass;     ///< kg
};

struct RefineSpec {
  std::string method = "cobyla";
  int evaluations = 60;
  std::uint64_t grasps = 1;
};

/// One point of the cross product.
struct Configuration {
  ObjectSpec object;
  std::string gripper, generator, closure, metric;
  std::uint64_t budget = 0;
  std::optional<std::uint64_t> stop_after;
  std::optional<ObstacleSpec> obstacle;
  std::optional<RefineSpec> refine;
  nlohmann::json generator_options = nlohmann::json::object();  ///< without its "name"
  std::string generator_options_name;  ///< the set's "name"; empty when unnamed
  std::vector<std::string> compare_closures, compare_metrics;
  std::map<std::string, std::uint64_t> compare_limits;  ///< id -> at most this many candidates per run
  std::optional<SimulateSpec> simulate;
  /// Canonical JSON of every field above (sorted keys): the configuration's
  /// identity in the database.
  [[nodiscard]] nlohmann::json parameters() const;
};

struct Experiment {
  std::string name, size, description;
  std::filesystem::path config_file;
  nlohmann::json effective_config;  ///< the file with the size's overrides applied
  std::vector<Configuration> configurations;  ///< objects outermost, so objects load once
  std::vector<std::uint64_t> seeds;
};

/// Reads and validates the config for one size ("tiny", "paper", "full").
/// Throws InputError (one line) for anything unusable.
[[nodiscard]] Experiment load_experiment(const std::filesystem::path& config_file, const std::string& size);

/// The same from text; `source` names it in messages and `base_dir`
/// resolves relative paths.
[[nodiscard]] Experiment parse_experiment(const std::string& text, const std::string& source,
                                          const std::filesystem::path& base_dir, const std::string& size);

/// ${SHARED_MESHES}, ${CGAL_DATA} and ${OBJECTS} as the runner resolves them.
[[nodiscard]] std::filesystem::path shared_meshes_dir();
[[nodiscard]] std::filesystem::path cgal_data_dir();
[[nodiscard]] std::filesystem::path objects_dir();

}  // namespace inertigrasp::bench
