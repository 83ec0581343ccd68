// `inertigrasp evaluate CONTACTS.json`: scores contacts from any planner with
// every requested quality metric and force-closure test (all registered ones
// when none is named) and prints one JSON object. Schema: docs/cli.md.
#include "cli_checks.hpp"
#include "commands.hpp"
#include "json_conversions.hpp"
#include "rho_option.hpp"

#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/registry.hpp>
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/quality/object_context.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace inertigrasp::apps {
namespace {

struct EvaluateArgs {
  std::string contacts_file;
  double mu = 0.5;
  int edges = 8;
  std::string rho;  ///< a length, or a policy name; empty: the default
  std::string cone = "inscribed";
  std::string object_file;
  double object_scale = 1.0;
  std::vector<std::string> metrics;
  std::vector<std::string> closures;
  int repeat = 1;
};

Eigen::Vector3d read_vector(const nlohmann::json& j, const std::string& what, const std::string& file) {
  if (!j.is_array() || j.size() != 3 || !std::all_of(j.begin(), j.end(), [](const auto& x) { return x.is_number(); }))
    throw InputError(file + ": " + what + " must be a list of three numbers");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

struct ContactsInput {
  std::vector<wrench::Contact> contacts;
  std::optional<Eigen::Vector3d> center_of_mass;
};

ContactsInput read_contacts(const EvaluateArgs& args) {
  const std::string& file = args.contacts_file;
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open the contacts file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("contacts") || !j["contacts"].is_array())
    throw InputError(file + ": expected an object with a list \"contacts\"");
  ContactsInput input;
  for (std::size_t i = 0; i < j["contacts"].size(); ++i) {
    const nlohmann::json& c = j["contacts"][i];
    const std::string where = "contacts[" + std::to_string(i) + "]";
    if (!c.is_object() || !c.contains("position") || !c.contains("normal"))
      throw InputError(file + ": " + where + " needs \"position\" and \"normal\"");
    wrench::Contact contact;
    contact.position = read_vector(c["position"], where + ".position", file);
    contact.normal = read_vector(c["normal"], where + ".normal", file);
    contact.mu = args.mu;
    if (c.contains("mu")) {
      if (!c["mu"].is_number()) throw InputError(file + ": " + where + ".mu must be a number");
      contact.mu = c["mu"].get<double>();
    }
    if (c.contains("model")) {
      const auto model = c["model"].is_string() ? wrench::parse_contact_model(c["model"].get<std::string>())
                                                : std::nullopt;
      if (!model) throw InputError(file + ": " + where + ".model must be \"frictionless\", \"hard\" or \"soft\"");
      contact.model = *model;
    }
    if (c.contains("torsional_mu")) {
      if (!c["torsional_mu"].is_number()) throw InputError(file + ": " + where + ".torsional_mu must be a number");
      contact.torsional_mu = c["torsional_mu"].get<double>();
    }
    input.contacts.push_back(contact);
  }
  if (j.contains("center_of_mass")) input.center_of_mass = read_vector(j["center_of_mass"], "center_of_mass", file);
  if (input.center_of_mass && !input.center_of_mass->allFinite())
    throw InputError(file + ": center_of_mass is not finite (accepted: three finite numbers)");
  return input;
}

wrench::TorqueScale choose_rho(const EvaluateArgs& args, const geometry::GraspObject* object) {
  if (args.rho.empty()) {
    if (!object) return wrench::given_torque_scale(1.0);
    return wrench::torque_scale(wrench::TorqueScalePolicy::MaxRadius, object->mesh(), object->mass().center_of_mass,
                                object->mass().inertia, object->mass().mass);
  }
  const auto rho = parse_rho_option(args.rho);
  if (const auto* policy = std::get_if<wrench::TorqueScalePolicy>(&rho)) {
    if (!object) throw InputError("--rho " + args.rho + " needs --object MESH (it is measured on the object)");
    return wrench::torque_scale(*policy, object->mesh(), object->mass().center_of_mass, object->mass().inertia,
                                object->mass().mass);
  }
  return wrench::given_torque_scale(std::get<double>(rho));
}

/// The median of `repeat` runs of `f`'s reported seconds; returns the last result.
template <typename Result, typename F>
Result timed(int repeat, F&& f) {
  std::vector<double> seconds;
  Result result = f();
  seconds.push_back(result.seconds);
  for (int r = 1; r < repeat; ++r) {
    result = f();
    seconds.push_back(result.seconds);
  }
  std::nth_element(seconds.begin(), seconds.begin() + static_cast<long>(seconds.size() / 2), seconds.end());
  result.seconds = seconds[seconds.size() / 2];
  return result;
}

/// The ids to run: those named, else every member when `all_when_none`
/// (neither family was named), else none (the other family was named).
template <typename Family, typename Find>
std::vector<std::string> chosen_ids(const std::vector<std::string>& requested, const Family& family, Find find,
                                    const char* kind, bool all_when_none) {
  if (requested.empty()) return all_when_none ? registry_ids(family) : std::vector<std::string>{};
  for (const std::string& id : requested)
    if (!find(id)) throw InputError(unknown_id_message(kind, id, registry_ids(family)));
  return requested;
}

int run_evaluate(const EvaluateArgs& args) {
  ContactsInput input = read_contacts(args);
  std::shared_ptr<const geometry::GraspObject> object;
  if (!args.object_file.empty()) {
    geometry::GraspObjectOptions options;
    options.import.scale = args.object_scale;
    object = geometry::GraspObject::load(args.object_file, options);
  }
  wrench::WrenchConventions conventions;
  conventions.cone.edges = args.edges;
  conventions.cone.approximation =
      args.cone == "inscribed" ? wrench::ConeApproximation::Inscribed : wrench::ConeApproximation::Circumscribed;
  wrench::validate(conventions.cone);
  conventions.reference_point = input.center_of_mass  ? *input.center_of_mass
                                : object              ? object->mass().center_of_mass
                                                      : Eigen::Vector3d::Zero();
  conventions.rho = choose_rho(args, object.get());

  std::optional<quality::ObjectContext> context;
  if (object) context = quality::make_object_context(*object, conventions);
  quality::QualityOptions quality_options{conventions, context ? &*context : nullptr};
  closure::ClosureOptions closure_options;
  closure_options.conventions = conventions;

  const bool none_named = args.metrics.empty() && args.closures.empty();
  nlohmann::json metrics = nlohmann::json::object();
  for (const std::string& id : chosen_ids(args.metrics, quality::quality_metrics(), quality::find_quality_metric,
                                          "quality metric", none_named)) {
    const auto r = timed<quality::QualityResult>(
        args.repeat, [&] { return quality::evaluate_quality(id, input.contacts, quality_options); });
    // A value is only reported where the metric decided; elsewhere null and a reason.
    nlohmann::json m{{"value", r.decided() && std::isfinite(r.value) ? nlohmann::json(r.value) : nlohmann::json(nullptr)},
                     {"status", quality::to_string(r.status)},
                     {"seconds", r.seconds},
                     {"units", std::string(r.units)},
                     {"direction", quality::to_string(r.direction)}};
    if (!r.reason.empty()) m["reason"] = r.reason;
    metrics[id] = m;
  }
  nlohmann::json closures = nlohmann::json::object();
  for (const std::string& id : chosen_ids(args.closures, closure::force_closure_tests(),
                                          closure::find_force_closure_test, "force-closure test", none_named)) {
    const auto r = timed<closure::ClosureResult>(
        args.repeat, [&] { return closure::test_force_closure(id, input.contacts, closure_options); });
    // A decision only where the test decided (like a metric's value).
    const bool decided = r.status == closure::ClosureStatus::Decided;
    nlohmann::json c{{"force_closure", decided ? nlohmann::json(r.force_closure) : nlohmann::json(nullptr)},
                     {"status", closure::to_string(r.status)},
                     {"seconds", r.seconds}};
    if (r.margin) c["margin"] = *r.margin;
    if (!r.reason.empty()) c["reason"] = r.reason;
    closures[id] = c;
  }
  nlohmann::json out{{"metrics", metrics},
                     {"closure", closures},
                     {"conventions",
                      {{"mu", args.mu},
                       {"edges", args.edges},
                       {"cone", wrench::to_string(conventions.cone.approximation)},
                       {"rho", conventions.rho.value},
                       {"rho_policy", wrench::to_string(conventions.rho.policy)},
                       {"center_of_mass", to_json(conventions.reference_point)},
                       {"normals", "inward"}}},
                     {"contacts", input.contacts.size()}};
  if (object) out["object"] = {{"file", object->name()}, {"triangles", object->mesh().num_triangles()}};
  std::cout << out.dump(2) << '\n';
  return 0;
}

}  // namespace

CommandRun add_evaluate_command(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand("evaluate", "Score contacts with the quality metrics and force-closure tests");
  cmd->add_option("CONTACTS", args->contacts_file, "JSON file with \"contacts\" (position, inward normal, mu)")
      ->required();
  cmd->add_option("--mu", args->mu, "Friction coefficient of contacts that give none")
      ->check(finite_real(RealBound::NonNegative));
  cmd->add_option("--edges", args->edges, "Friction-cone edges m")->check(integer_between(3, 4096));
  cmd->add_option("--cone", args->cone, "Cone polygon")->check(CLI::IsMember({"inscribed", "circumscribed"}));
  cmd->add_option("--rho", args->rho,
                  "Torque scale: a length, or max-radius|bbox-median|gyration (default: max-radius with --object, "
                  "else 1)");
  cmd->add_option("--object", args->object_file, "Object mesh: its centre of mass, size and surface");
  cmd->add_option("--object-scale", args->object_scale, "Scale of the object mesh")->check(finite_real(RealBound::Positive));
  cmd->add_option("--metric", args->metrics,
                  "Quality metric id (repeatable; default: all, or none when only --closure is given)");
  cmd->add_option("--closure", args->closures,
                  "Force-closure test id (repeatable; default: all, or none when only --metric is given)");
  cmd->add_option("--repeat", args->repeat, "Evaluate N times and report the median seconds")
      ->check(integer_between(1, 1000000));
  return [args] { return run_evaluate(*args); };
}

}  // namespace inertigrasp::apps
