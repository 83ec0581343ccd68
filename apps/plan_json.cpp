#include "json_conversions.hpp"
#include "plan_output.hpp"

#include <inertigrasp/planner/generator_options_json.hpp>

#include <inertigrasp/planner/gripper_body.hpp>
#include <inertigrasp/wrench/friction_cone.hpp>

#include <Eigen/Geometry>

namespace inertigrasp::apps {
namespace {

nlohmann::json matrix4(const Eigen::Isometry3d& X) {
  nlohmann::json rows = nlohmann::json::array();
  const Eigen::Matrix4d m = X.matrix();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return rows;
}

/// The gripper's collision body (gripper_body.hpp) in the gripper frame G,
/// for viewers: X_OG places it.
nlohmann::json gripper_body_json(const planner::GripperDescription& gripper, const planner::Grasp& g) {
  const planner::GripperBody body = planner::gripper_body(gripper, g);
  const Eigen::Isometry3d X_GO = g.X_OG.inverse(Eigen::Isometry);
  nlohmann::json fingertips = nlohmann::json::array(), links = nlohmann::json::array();
  for (const auto& s : body.fingertips)
    fingertips.push_back({{"center", to_json(Eigen::Vector3d(X_GO * s.center))}, {"radius", s.radius}});
  for (const auto& c : body.links)
    links.push_back({{"a", to_json(Eigen::Vector3d(X_GO * c.a))}, {"b", to_json(Eigen::Vector3d(X_GO * c.b))},
                     {"radius", c.radius}});
  return {{"fingertips", fingertips},
          {"links", links},
          {"palm", {{"X_GB", matrix4(X_GO * body.palm.X_OB)}, {"half_extents", to_json(body.palm.half_extents)}}}};
}

nlohmann::json environment_json(const planner::Environment& env) {
  nlohmann::json obstacles = nlohmann::json::array();
  for (const auto& o : env.obstacles) obstacles.push_back({{"file", o.name}, {"X_OB", matrix4(o.X_OB)}});
  return {{"obstacles", obstacles},
          {"table_height", env.table_height ? nlohmann::json(*env.table_height) : nlohmann::json()}};
}

/// The linearised friction cone's edge forces (friction_cone.hpp: unit
/// normal component, pointing into the object, first edge along
/// normalize(z x n)) as the planner's metrics used them, so that viewers draw
/// those and not a cone of their own phase; [] for a contact the wrench code
/// refuses (never the case for a ranked grasp).
nlohmann::json cone_edges_json(const wrench::Contact& contact, const wrench::ConeOptions& cone) {
  nlohmann::json edges = nlohmann::json::array();
  if (wrench::contact_problem(contact)) return edges;
  const Eigen::Matrix3Xd f = wrench::friction_cone_edges(contact, cone);
  for (Eigen::Index j = 0; j < f.cols(); ++j) edges.push_back(to_json(Eigen::Vector3d(f.col(j))));
  return edges;
}

nlohmann::json grasp_json(const planner::PlannedGrasp& planned, const planner::GripperDescription& gripper,
                          const wrench::ConeOptions& cone) {
  const planner::Grasp& g = planned.grasp;
  nlohmann::json contacts = nlohmann::json::array();
  for (std::size_t i = 0; i < g.contacts.size(); ++i)
    contacts.push_back({{"position", to_json(g.contacts[i].position)},
                        {"normal", to_json(g.contacts[i].normal)},
                        {"fingertip_center", to_json(g.fingertip_centers[i])},
                        {"mu", g.contacts[i].mu},
                        {"cone_edges", cone_edges_json(g.contacts[i], cone)}});
  const Eigen::Quaterniond q(g.X_OG.linear());
  nlohmann::json refinement;  // null unless refined
  if (const auto& r = planned.refinement)
    refinement = {{"method", planner::to_string(r->method)},
                  {"quality_before", r->quality_before},
                  {"quality_after", r->quality_after},
                  {"improved", r->improved},
                  {"evaluations", r->evaluations},
                  {"infeasible_evaluations", r->infeasible},
                  {"seconds", r->seconds},
                  {"generator_frame", r->generator_frame},
                  {"parameters",
                   {{"offset", r->best.offset}, {"tilt_x", r->best.tilt_x}, {"tilt_y", r->best.tilt_y},
                    {"roll", r->best.roll}}},
                  {"stop_reason", r->stop_reason}};
  nlohmann::json robot;  // null without a robot
  if (const auto& r = planned.robot) {
    const auto q_json = [](const Eigen::VectorXd& q) { return std::vector<double>(q.data(), q.data() + q.size()); };
    nlohmann::json path = nlohmann::json::array(), approach = nlohmann::json::array();
    for (const Eigen::VectorXd& q : r->path) path.push_back(q_json(q));
    for (const Eigen::VectorXd& q : r->approach) approach.push_back(q_json(q));
    nlohmann::json links = nlohmann::json::array();
    for (std::size_t l = 0; l < r->link_names.size(); ++l)
      links.push_back({{"name", r->link_names[l]}, {"X_OL", matrix4(r->X_OL_grasp[l])}});
    robot = {{"name", r->robot},
             {"links", links},
             {"joint_names", r->joint_names},
             {"q_home", q_json(r->q_home)},
             {"q_pregrasp", q_json(r->q_pregrasp)},
             {"q_grasp", q_json(r->q_grasp)},
             {"path", path},
             {"approach", approach},
             {"X_OB", matrix4(r->X_OB)},
             {"X_flange_G", matrix4(r->X_flange_G)}};
  }
  return {{"candidate", planned.candidate},
          {"score", planned.score},
          {"robot", robot},
          {"surface_deviation", planned.surface_deviation},
          {"X_OG", matrix4(g.X_OG)},
          {"position", to_json(Eigen::Vector3d(g.X_OG.translation()))},
          {"quat_wxyz", {q.w(), q.x(), q.y(), q.z()}},
          {"contacts", contacts},
          {"gripper_body", gripper_body_json(gripper, g)},
          {"metrics", planned.metrics},
          {"closure", planned.closure},
          {"refinement", refinement},
          {"origin",
           {{"generator", g.origin.generator},
            {"sample", g.origin.sample},
            {"axis", g.origin.axis},
            {"tilt_x", g.origin.tilt_x},
            {"tilt_y", g.origin.tilt_y},
            {"roll", g.origin.roll},
            {"offset", g.origin.offset}}}};
}

}  // namespace

nlohmann::json plan_to_json(const planner::Planner& planner, const planner::PlanResult& result,
                            double total_seconds) {
  const geometry::GraspObject& object = planner.object();
  const auto& s = result.stats;
  nlohmann::json grasps = nlohmann::json::array();
  for (const auto& g : result.grasps) grasps.push_back(grasp_json(g, planner.gripper(), result.conventions.cone));
  nlohmann::json failures = nlohmann::json::object();
  for (const auto& [reason, count] : s.generation_failure_reasons) failures[reason] = count;
  return {
      {"object",
       {{"file", object.name()},
        {"facets", object.mesh().num_triangles()},
        {"scale", object.scale()},
        {"center_of_mass", to_json(object.mass().center_of_mass)},
        {"principal_axes", to_json(object.mass().principal.axes)},
        {"principal_moments", to_json(object.mass().principal.moments)},
        {"mass", object.mass().mass},
        {"mass_approximate", object.mass_is_approximate()},
        {"solid", geometry::to_string(object.repair_report().solid_source)},
        {"contact_surface_closed", object.repair_report().closed},
        {"import", to_json(object.import_report())},
        {"wrapped", object.repair_report().wrapped},
        {"repair", to_json(object.repair_report())}}},
      {"gripper", planner.gripper().name},
      {"environment", environment_json(planner.collision_world().environment())},
      {"generator", result.generator},
      {"generator_options", nlohmann::json::parse(planner::generator_options_to_json(result.generation))},
      {"closure_test", result.closure},
      {"metric", result.metric},
      {"metric_higher_is_better", result.higher_is_better},
      {"conventions",
       {{"edges", result.conventions.cone.edges},
        {"cone", wrench::to_string(result.conventions.cone.approximation)},
        {"rho", result.conventions.rho.value},
        {"rho_policy", wrench::to_string(result.conventions.rho.policy)},
        {"normals", "inward"},
        {"frame", "object (mesh file after scaling), metres"}}},
      {"grasps", grasps},
      {"stats",
       {{"total_seconds", total_seconds},
        {"planning_seconds", s.planning_seconds},
        {"setup_seconds", s.setup_seconds},
        {"verification_seconds", s.verification_seconds},
        {"refine_seconds", s.refine_seconds},
        {"refine_evaluations", s.refine_evaluations},
        {"preprocessing_seconds", object.times().total},
        {"candidates", s.candidates},
        {"force_closure_grasps", s.force_closure_grasps},
        {"first_force_closure_candidate",
         s.first_force_closure_candidate ? nlohmann::json(*s.first_force_closure_candidate) : nlohmann::json()},
        {"rejected",
         {{"generation", s.generation_failures},
          {"generation_reasons", failures},
          {"reachability", s.rejected_reachability},
          {"collision", s.rejected_collision},
          {"closure", s.rejected_closure},
          {"quality", s.rejected_quality},
          {"ik", s.rejected_ik},
          {"arm_collision", s.rejected_arm_collision},
          {"path", s.rejected_path}}},
        {"robot_accepted", s.robot_accepted},
        {"robot_seconds", s.robot_seconds},
        {"stage_cpu_seconds",
         {{"generate", s.generate_seconds},
          {"reachability", s.reachability_seconds},
          {"collision", s.collision_seconds},
          {"closure", s.closure_seconds},
          {"quality", s.quality_seconds}}}}},
  };
}

}  // namespace inertigrasp::apps
