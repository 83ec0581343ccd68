// The one JSON form of GeneratorOptions (generator_options_json.hpp), and
// the one wording of an unknown id across the three registries.
#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/generator.hpp>
#include <inertigrasp/planner/generator_options_json.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

#include <gtest/gtest.h>

#include <string>

namespace inertigrasp::planner {
namespace {

std::string error_of(const std::string& text) {
  try {
    (void)generator_options_from_json(text, "options");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GeneratorOptionsJson, EveryFieldRoundTrips) {
  GeneratorOptions o;
  o.seed = 7;
  o.mu = 0.3;
  o.touch_tolerance = 1e-7;
  o.early_link_rejection = false;
  o.inertia = {0.1, 3, 6, 1, 0.2, false};
  o.borst.interior_attempts = 10;
  o.surface.approach_cone_half_angle = 0.25;
  EXPECT_EQ(generator_options_from_json(generator_options_to_json(o), "round trip"), o);
  EXPECT_EQ(generator_options_from_json(generator_options_to_json(GeneratorOptions{}), "defaults"), GeneratorOptions{});
}

TEST(GeneratorOptionsJson, KeysApplyOnTopOfTheBase) {
  GeneratorOptions base;
  base.seed = 3;
  base.early_link_rejection = false;
  const GeneratorOptions o = generator_options_from_json(
      R"({"early_link_rejection": true, "inertia": {"tilt_steps": 1}, "mu": null})", "config", base);
  EXPECT_EQ(o.seed, 3u);
  EXPECT_TRUE(o.early_link_rejection);
  EXPECT_EQ(o.inertia.tilt_steps, 1);
  EXPECT_EQ(o.inertia.roll_steps, InertiaGridOptions{}.roll_steps);
  EXPECT_FALSE(o.mu.has_value());
  EXPECT_EQ(generator_options_from_json("{}", "empty"), GeneratorOptions{});
}

TEST(GeneratorOptionsJson, BadKeysTypesAndValuesNameTheKey) {
  const std::string unknown = error_of(R"({"inertia": {"tilt_stepz": 2}})");
  EXPECT_NE(unknown.find("options.inertia.tilt_stepz: unknown key"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("tilt_steps"), std::string::npos) << unknown;
  EXPECT_NE(error_of(R"({"borst": {}})").find("options.borst: unknown key"), std::string::npos);
  EXPECT_NE(error_of(R"({"seed": -1})").find("options.seed: expected a non-negative integer"), std::string::npos);
  EXPECT_NE(error_of(R"({"early_link_rejection": 1})").find("expected true or false"), std::string::npos);
  EXPECT_NE(error_of(R"({"inertia": {"tilt_steps": 2.5}})").find("expected an integer"), std::string::npos);
  EXPECT_NE(error_of(R"({"inertia": {"tilt_steps": 91}})").find("tilt_steps = 91: must be in [0, 90]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"surface-random": {"approach_cone_half_angle": 2}})").find("approach_cone_half_angle"),
            std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("expected a JSON object"), std::string::npos);
  EXPECT_NE(error_of("{").find("not valid JSON"), std::string::npos);
}

TEST(GeneratorOptionsJson, InertiaAblationsRoundTripByName) {
  const GeneratorOptions o = generator_options_from_json(
      R"({"inertia": {"center": "bounding-box", "directions": "random", "order": "shuffled", "jitter": 0.25}})",
      "ablations");
  EXPECT_EQ(o.inertia.center, InertiaCenter::BoundingBox);
  EXPECT_EQ(o.inertia.directions, InertiaDirections::Random);
  EXPECT_EQ(o.inertia.order, InertiaOrder::Shuffled);
  EXPECT_EQ(o.inertia.jitter, 0.25);
  EXPECT_EQ(generator_options_from_json(generator_options_to_json(o), "round trip"), o);
  const std::string defaults = generator_options_to_json(GeneratorOptions{});
  for (const char* key : {R"("center":"center-of-mass")", R"("directions":"principal")", R"("order":"central")",
                          R"("jitter":0.0)"})
    EXPECT_NE(defaults.find(key), std::string::npos) << key << " in " << defaults;
}

TEST(GeneratorOptionsJson, BadInertiaAblationsNameTheKey) {
  const std::string center = error_of(R"({"inertia": {"center": "middle"}})");
  EXPECT_NE(center.find("options.inertia.center: \"middle\" is not one of center-of-mass, bounding-box"),
            std::string::npos)
      << center;
  EXPECT_NE(error_of(R"({"inertia": {"directions": "randomly"}})").find("options.inertia.directions"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"inertia": {"order": 3}})").find("options.inertia.order: expected a string"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"inertia": {"jitter": 1}})").find("jitter = 1.000000: must be in [0, 1)"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"inertia": {"jitter": "some"}})").find("options.inertia.jitter: expected a finite number"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"inertia": {"order": "shuffled", "tilt_steps": 90, "roll_steps": 360}})")
                .find("order = shuffled"),
            std::string::npos);
}

TEST(Registries, WordAnUnknownIdAlike) {
  const auto message = [](auto&& find) {
    try {
      find();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message([] { (void)grasp_generator("magic"); }),
            "unknown generator 'magic' (known: inertia, borst-random, surface-random)");
  EXPECT_EQ(message([] { (void)closure::force_closure_test("magic"); })
                .rfind("unknown force-closure test 'magic' (known: li-geometric", 0),
            0u);
  EXPECT_EQ(message([] { (void)quality::quality_metric("magic"); })
                .rfind("unknown quality metric 'magic' (known: epsilon-l1", 0),
            0u);
  EXPECT_EQ(&quality::quality_metric("epsilon-l1"), quality::find_quality_metric("epsilon-l1/fast"));
}

}  // namespace
}  // namespace inertigrasp::planner
