// `inertigrasp plan MESH`: the seed paper's pipeline end to end. Prints the
// paper's Table I columns and writes the plan as JSON (schema: docs/cli.md).
#include "cli_checks.hpp"
#include "commands.hpp"
#include "grasp_physics.hpp"
#include "json_conversions.hpp"
#include "plan_html.hpp"
#include "plan_output.hpp"
#include "plan_scene.hpp"
#include "plan_settings.hpp"
#include "robot_option.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/plan.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace inertigrasp::apps {
namespace {

struct PlanArgs {
  std::string file;
  double scale = 1.0;
  std::optional<double> longest_side;
  double max_hole_fraction = geometry::RepairOptions{}.max_hole_fraction;
  PlanSettings planning;
  RobotArgs robot;
  std::vector<std::string> obstacles;
  std::vector<std::string> obstacle_poses;
  std::string json_file;
  std::string glb_file;
  std::size_t glb_grasps = 3;
  std::string png_file;
  std::string html_file;
  bool simulate = false;
  PhysicsArgs physics;
  bool quiet = false;
};

/// "x,y,z[,qw,qx,qy,qz]": a position in metres and a unit quaternion.
Eigen::Isometry3d parse_pose(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double x = std::nan("");
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(x))
      throw InputError("--obstacle-pose '" + text + "': '" + item + "' is not a finite number");
    v.push_back(x);
  }
  if (v.size() != 3 && v.size() != 7)
    throw InputError("--obstacle-pose '" + text + "' (accepted: x,y,z or x,y,z,qw,qx,qy,qz)");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  if (v.size() == 7) {
    const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-6)
      throw InputError("--obstacle-pose '" + text + "': the quaternion (qw,qx,qy,qz) must have unit length");
    pose.linear() = q.normalized().toRotationMatrix();
  }
  return pose;
}

planner::Environment environment(const PlanArgs& a) {
  if (a.obstacle_poses.size() > a.obstacles.size())
    throw InputError("more --obstacle-pose than --obstacle options");
  planner::Environment env;
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    planner::Obstacle obstacle;
    obstacle.name = a.obstacles[i];
    obstacle.mesh = geometry::import_mesh(a.obstacles[i]);
    if (i < a.obstacle_poses.size()) obstacle.X_OB = parse_pose(a.obstacle_poses[i]);
    env.obstacles.push_back(std::move(obstacle));
  }
  env.table_height = a.planning.table_height;
  return env;
}

/// A one-line progress bar, redrawn in place, only for a terminal.
class ProgressBar {
 public:
  ProgressBar() : enabled_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}
  void operator()(std::uint64_t done, std::uint64_t total) {
    if (!enabled_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (elapsed < 1.0) return;  // short runs stay quiet
    const int width = 30;
    const int filled = total ? static_cast<int>(width * done / total) : width;
    std::fprintf(stderr, "\r[%s%s] %llu/%llu candidates", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), ' ').c_str(),
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total));
    drawn_ = true;
  }
  ~ProgressBar() {
    if (drawn_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
};

void print_table(const geometry::GraspObject& object, const planner::PlanResult& result, double total_seconds) {
  const auto& s = result.stats;
  std::cout << std::left << std::setw(28) << "object" << std::right << std::setw(12) << "total time" << std::setw(10)
            << "grasps" << std::setw(10) << "quality" << std::setw(10) << "facets" << std::setw(12) << "candidates"
            << "\n";
  std::ostringstream quality;
  if (result.grasps.empty())
    quality << "-";
  else
    quality << std::setprecision(3) << result.grasps.front().score;
  std::ostringstream time;
  time << std::fixed << std::setprecision(3) << total_seconds << " s";
  std::cout << std::left << std::setw(28) << std::filesystem::path(object.name()).filename().string() << std::right
            << std::setw(12) << time.str() << std::setw(10) << s.force_closure_grasps << std::setw(10)
            << quality.str() << std::setw(10) << object.mesh().num_triangles() << std::setw(12) << s.candidates
            << "\n";
  std::cout << std::fixed << std::setprecision(2) << "planning " << s.planning_seconds * 1e3 << " ms after "
            << (total_seconds - s.planning_seconds) * 1e3 << " ms preprocessing; rejected: generation "
            << s.generation_failures << ", reachability " << s.rejected_reachability << ", collision "
            << s.rejected_collision << ", force closure (" << result.closure << ") " << s.rejected_closure
            << ", quality " << s.rejected_quality << "; ranked by " << result.metric << "\n";
  if (!result.grasps.empty()) {
    double worst = 0.0;
    for (const auto& g : result.grasps) worst = std::max(worst, g.surface_deviation);
    std::cout << std::scientific << std::setprecision(2) << "contacts on the object's triangles: worst distance "
              << worst << " m (" << worst / object.bounds().diagonal() << " of the object's size; "
              << geometry::to_string(object.repair_report().solid_source) << " solid"
              << (object.mass_is_approximate() ? ", mass properties APPROXIMATE" : "") << ")\n"
              << std::fixed;
  }
  if (s.robot_accepted + s.rejected_ik + s.rejected_arm_collision + s.rejected_path > 0)
    std::cout << "robot: " << s.robot_accepted << " grasps executable (best first), rejected: ik " << s.rejected_ik
              << ", arm collision " << s.rejected_arm_collision << ", path " << s.rejected_path << " ("
              << s.robot_seconds << " s CPU)\n";
  if (s.refine_evaluations > 0) {
    std::size_t refined = 0, improved = 0;
    for (const auto& g : result.grasps)
      if (g.refinement) {
        ++refined;
        improved += g.refinement->improved ? 1 : 0;
      }
    std::cout << "refined " << refined << " grasps (" << improved << " improved) in " << s.refine_seconds * 1e3
              << " ms, " << s.refine_evaluations << " evaluations";
    if (!result.grasps.empty() && result.grasps.front().refinement)
      std::cout << std::setprecision(4) << "; best grasp quality " << result.grasps.front().refinement->quality_before
                << " -> " << result.grasps.front().refinement->quality_after;
    std::cout << "\n";
  }
  std::cout.unsetf(std::ios::fixed);
}

int run_plan(const PlanArgs& a) {
  if (!a.html_file.empty()) require_viewer();  // before the planning it would waste
  const auto start = std::chrono::steady_clock::now();
  geometry::GraspObjectOptions object_options;
  object_options.import.scale = a.scale;
  object_options.longest_side = a.longest_side;
  object_options.repair.max_hole_fraction = a.max_hole_fraction;
  const auto object = geometry::GraspObject::load(a.file, object_options);

  planner::PlanOptions options = to_plan_options(a.planning);
  options.robot = robot_setup_for(a.robot, *object, a.planning.table_height);
  ProgressBar progress;
  options.progress = [&progress](std::uint64_t done, std::uint64_t total) { progress(done, total); };

  const planner::Planner planner(object, planner::gripper_by_name_or_file(a.planning.gripper), environment(a));
  const planner::PlanResult result = planner.plan(options);
  const double total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // `--json -` writes the JSON to stdout, so the tables stay out of it.
  const bool json_to_stdout = a.json_file == "-";
  if (!a.quiet && !json_to_stdout) print_table(*object, result, total_seconds);
  nlohmann::json plan_json = plan_to_json(planner, result, total_seconds);
  plan_json["physics_object"] = physics_object_json(a.physics);
  if (a.simulate) {
    // Every grasp written, in the gripper alone (the plan's obstacles and
    // table are not simulated: simulation.md).
    std::vector<planner::Grasp> grasps;
    for (const planner::PlannedGrasp& g : result.grasps) grasps.push_back(g.grasp);
    PhysicsArgs physics = a.physics;
    physics.threads = a.planning.threads;
    add_physics(plan_json, *object, planner.gripper(), grasps, physics, a.quiet || json_to_stdout, a.file, start);
  }
  if (json_to_stdout) {
    std::cout << plan_json.dump(2) << '\n';
  } else if (!a.json_file.empty()) {
    std::ofstream out(a.json_file);
    if (!out) throw InputError(a.json_file + ": cannot write the JSON output");
    out << plan_json.dump(2) << '\n';
  }
  if (!a.html_file.empty()) {
    std::vector<ViewerObstacle> obstacles;
    for (const planner::Obstacle& o : planner.collision_world().environment().obstacles)
      obstacles.push_back({o.name, o.X_OB, o.mesh});
    write_viewer_html(plan_json, object->mesh(), obstacles, a.html_file);
  }
  if (!a.glb_file.empty() || !a.png_file.empty()) {
    const std::vector<ScenePart> scene = plan_scene(planner, result, a.glb_file.empty() ? 1 : a.glb_grasps);
    if (!a.glb_file.empty()) write_plan_glb(scene, a.glb_file);
    if (!a.png_file.empty()) {
      // The picture shows the best grasp only.
      std::vector<ScenePart> best;
      for (const ScenePart& part : scene)
        if (part.grasp <= 0) best.push_back(part);
      write_plan_png(best, result, a.png_file);
    }
  }
  return 0;
}

}  // namespace

CommandRun add_plan_command(CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan grasps on a mesh (the seed paper's pipeline)");
  cmd->add_option("MESH", a->file, "Object mesh file")->required();
  cmd->add_option("--scale", a->scale, "Multiply the file's coordinates")->check(finite_real(RealBound::Positive));
  cmd->add_option("--longest-side", a->longest_side, "Scale so the longest bounding-box side is this (m)")
      ->check(finite_real(RealBound::Positive));
  cmd->add_option("--max-hole-fraction", a->max_hole_fraction,
                  "Fill holes up to this fraction of the object's diagonal to close the solid (default 0.2)")
      ->check(finite_real(RealBound::NonNegative));
  add_plan_settings_options(*cmd, a->planning);
  add_robot_options(*cmd, a->robot);
  cmd->add_option("--obstacle", a->obstacles, "Obstacle mesh file (repeatable)");
  cmd->add_option("--obstacle-pose", a->obstacle_poses,
                  "Pose of the matching --obstacle in the object frame: x,y,z[,qw,qx,qy,qz]");
  cmd->add_option("--threads", a->planning.threads, "Threads (0: all)")->check(integer_between(0, 1024));
  cmd->add_option("--json", a->json_file, "Write the plan as JSON (- for stdout, then no table)");
  cmd->add_option("--glb", a->glb_file, "Write a glTF binary scene (object, obstacles, best grasps, contacts)");
  cmd->add_option("--glb-grasps", a->glb_grasps, "Grasps drawn in the GLB scene, best first")
      ->check(integer_between(1, 1000));
  cmd->add_option("--png", a->png_file, "Write a ray-traced 640x480 picture of the best grasp");
  cmd->add_option("--html", a->html_file,
                  "Write a self-contained browser page: object, obstacles, gripper, contacts, cones, grasp list");
  cmd->add_flag("--simulate", a->simulate,
                "Execute every grasp in MuJoCo (close, lift, shake): `physics` per grasp, as `simulate` adds");
  auto* density = cmd->add_option("--density", a->physics.density,
                                  "Object density for --simulate, kg/m^3 (default 1000; recorded in the plan)")
                      ->check(finite_real(RealBound::Positive));
  cmd->add_option("--mass", a->physics.mass, "Object mass for --simulate, kg, instead of a density")
      ->check(finite_real(RealBound::Positive))
      ->excludes(density);
  cmd->add_option("--decomposition-cache", a->physics.cache,
                  "Folder keeping the object's convex decomposition between runs (--simulate)");
  cmd->add_flag("--quiet", a->quiet, "Do not print the tables");
  return [a] { return run_plan(*a); };
}

}  // namespace inertigrasp::apps
