// `inertigrasp inspect MESH`: reads, repairs and analyses one mesh and prints
// the repair report and the mass properties, as text or as one JSON object.
#include "cli_checks.hpp"
#include "commands.hpp"
#include "json_conversions.hpp"

#include <inertigrasp/geometry/grasp_object.hpp>

#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

namespace inertigrasp::apps {
namespace {

struct InspectArgs {
  std::string file;
  double scale = 1.0;
  std::optional<double> longest_side;
  std::optional<double> density;
  std::optional<double> mass;
  std::string method = "mirtich";
  std::string wrap = "when-not-closed";
  bool fill_holes = false;
  double max_hole_fraction = geometry::RepairOptions{}.max_hole_fraction;
  bool accept_open = false;
  bool skip_self_intersections = false;
  bool json = false;
};

geometry::GraspObjectOptions object_options(const InspectArgs& a) {
  geometry::GraspObjectOptions o;
  o.import.scale = a.scale;
  o.longest_side = a.longest_side;
  o.mass.density = a.density;
  o.mass.mass = a.mass;
  o.mass.method = a.method == "tetrahedra" ? geometry::MassMethod::SignedTetrahedra : geometry::MassMethod::Mirtich;
  static const std::map<std::string, geometry::WrapPolicy> wraps{{"never", geometry::WrapPolicy::Never},
                                                                 {"when-not-closed", geometry::WrapPolicy::WhenNotClosed},
                                                                 {"always", geometry::WrapPolicy::Always}};
  o.repair.wrap = wraps.at(a.wrap);
  o.repair.fill_holes_in_contact_surface = a.fill_holes;
  o.repair.max_hole_fraction = a.max_hole_fraction;
  o.repair.require_closed = !a.accept_open;
  o.repair.check_self_intersections = !a.skip_self_intersections;
  return o;
}

std::string vector_text(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << std::setprecision(9) << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

void print_text(const geometry::GraspObject& object) {
  const geometry::ImportReport& in = object.import_report();
  std::cout << "file: " << object.name() << "\n"
            << "read by: " << in.reader << " (" << geometry::to_string(in.precision) << ")\n"
            << "triangles: " << object.mesh().num_triangles() << " (imported " << object.imported_triangles()
            << ", scale " << object.scale() << ")\n"
            << "bounding box: " << vector_text(object.bounds().min) << " .. " << vector_text(object.bounds().max)
            << "\n\nrepair report\n"
            << geometry::to_text(object.repair_report()) << "\n";
  if (!object.has_mass_properties()) {
    std::cout << "mass properties: none (no closed solid)\n";
    return;
  }
  const geometry::MassProperties& m = object.mass();
  std::cout << std::setprecision(9) << "mass properties (" << geometry::to_string(m.method) << ", of the "
            << geometry::to_string(object.repair_report().solid_source) << " solid"
            << (object.mass_is_approximate() ? ", APPROXIMATE" : "") << ")\n"
            << "  volume: " << m.volume << "\n  density: " << m.density << "\n  mass: " << m.mass << "\n"
            << "  centre of mass: " << vector_text(m.center_of_mass) << "\n"
            << "  inertia about the CM:\n";
  for (int r = 0; r < 3; ++r) std::cout << "    " << vector_text(m.inertia.row(r).transpose()) << "\n";
  std::cout << "  principal moments: " << vector_text(m.principal.moments) << " (" << m.principal.distinct_moments
            << " distinct)\n  principal axes (columns):\n";
  for (int r = 0; r < 3; ++r) std::cout << "    " << vector_text(m.principal.axes.row(r).transpose()) << "\n";
  const auto& t = object.times();
  std::cout << std::setprecision(3) << "\npreprocessing: " << t.total * 1e3 << " ms (import " << t.import * 1e3
            << ", repair " << t.repair * 1e3 << ", mass " << t.mass * 1e3 << ", rays " << t.rays * 1e3
            << ", features " << t.features * 1e3 << ")\n";
}

void print_json(const geometry::GraspObject& object) {
  nlohmann::json j{{"file", object.name()},
                   {"scale", object.scale()},
                   {"triangles", object.mesh().num_triangles()},
                   {"vertices", object.mesh().num_vertices()},
                   // A closed solid exists (the contact surface, its hole-filled
                   // copy or an envelope); the contact surface may be open.
                   {"closed", object.repair_report().volume_valid},
                   {"contact_surface_closed", object.repair_report().closed},
                   {"solid", geometry::to_string(object.repair_report().solid_source)},
                   {"mass_approximate", object.repair_report().mass_approximate},
                   {"import", to_json(object.import_report())},
                   {"bounding_box", {{"min", to_json(object.bounds().min)}, {"max", to_json(object.bounds().max)}}},
                   {"repair", to_json(object.repair_report())},
                   {"seconds", to_json(object.times())}};
  if (object.has_mass_properties()) {
    const nlohmann::json mass = to_json(object.mass());
    j.update(mass);  // volume, center_of_mass, inertia, principal_moments, principal_axes, ...
    j["mass_method"] = mass["method"];
    j.erase("method");
  } else {
    j["volume"] = nullptr;
  }
  std::cout << j.dump(2) << '\n';
}

}  // namespace

CommandRun add_inspect_command(CLI::App& app) {
  auto args = std::make_shared<InspectArgs>();
  CLI::App* cmd = app.add_subcommand("inspect", "Repair report and mass properties of a mesh");
  cmd->add_option("MESH", args->file, "Mesh file: OFF, OBJ, PLY, STL (double precision) or any format assimp reads")->required();
  cmd->add_option("--scale", args->scale, "Multiply the file's coordinates (e.g. 0.001 for millimetres)")
      ->check(finite_real(RealBound::Positive));
  cmd->add_option("--longest-side", args->longest_side, "Scale so the bounding box's longest side is this length")
      ->check(finite_real(RealBound::Positive));
  auto* density = cmd->add_option("--density", args->density, "Density (mass per cubed unit; default 1)")
                      ->check(finite_real(RealBound::Positive));
  cmd->add_option("--mass", args->mass, "Total mass instead of a density")
      ->check(finite_real(RealBound::Positive))->excludes(density);
  cmd->add_option("--method", args->method, "Mass-property integration")
      ->check(CLI::IsMember({"mirtich", "tetrahedra"}));
  cmd->add_option("--wrap", args->wrap, "Alpha-wrap a surface that repair cannot close")
      ->check(CLI::IsMember({"never", "when-not-closed", "always"}));
  cmd->add_flag("--fill-holes", args->fill_holes,
                "Put the patches of small holes into the contact surface too (the solid is hole-filled anyway)");
  cmd->add_option("--max-hole-fraction", args->max_hole_fraction,
                  "Fill holes up to this fraction of the object's diagonal to close the solid (default 0.2)")
      ->check(finite_real(RealBound::NonNegative));
  cmd->add_flag("--accept-open", args->accept_open, "Report an open mesh instead of refusing it (no mass properties)");
  cmd->add_flag("--skip-self-intersections", args->skip_self_intersections,
                "Do not count self-intersections (faster on large meshes)");
  cmd->add_flag("--json", args->json, "Print one JSON object");
  return [args] {
    const auto object = geometry::GraspObject::load(args->file, object_options(*args));
    if (args->json)
      print_json(*object);
    else
      print_text(*object);
    return 0;
  };
}

}  // namespace inertigrasp::apps
