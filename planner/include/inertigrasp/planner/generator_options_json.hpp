// The one JSON form of GeneratorOptions (generator.hpp), read by the CLI's
// --generator-options, the benchmark harness's "generator_options" and
// Python's GeneratorOptions.from_json, and written into plan files:
//
//   {"seed": 0, "mu": 0.5, "touch_tolerance": 1e-9, "early_link_rejection": true,
//    "inertia": {"tilt_step": 0.2618, "tilt_steps": 2, "roll_steps": 4,
//                "offset_steps": 2, "offset_step": 0.15, "both_z_signs": true,
//                "center": "center-of-mass", "directions": "principal",
//                "order": "central", "jitter": 0},
//    "borst-random": {"interior_attempts": 64},
//    "surface-random": {"approach_cone_half_angle": 0.4636}}
//
// Every key is optional (the defaults, or the given base options, stand);
// angles in radians; "mu" and "approach_cone_half_angle" may be null (the
// gripper's mu, atan(mu)). Each generator's own options sit under its
// registry id. The inertia generator's ablations are named by strings:
// "center" "center-of-mass" | "bounding-box", "directions" "principal" |
// "random", "order" "central" | "shuffled"; "jitter" is in [0, 1)
// (InertiaGridOptions, generator.hpp).
#pragma once

#include <inertigrasp/planner/generator.hpp>

#include <string>
#include <string_view>

namespace inertigrasp::planner {

/// `base` with the keys of the JSON object `text` applied, validated as
/// GenerationSetup does. InputError naming `source` and the key for text
/// that is not a JSON object, an unknown key (the message lists the known
/// ones), a value of the wrong type or out of range.
[[nodiscard]] GeneratorOptions generator_options_from_json(std::string_view text, std::string_view source,
                                                           const GeneratorOptions& base = {});

/// The JSON form of `options`, every key present.
[[nodiscard]] std::string generator_options_to_json(const GeneratorOptions& options);

}  // namespace inertigrasp::planner
