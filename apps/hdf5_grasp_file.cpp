// The ACRONYM-like grasp file (layout: hdf5_grasp_file.hpp).
#include "hdf5_grasp_file.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>

namespace inertigrasp::apps {
namespace {

std::vector<double> flatten(const Eigen::Matrix3d& m) {
  std::vector<double> v;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) v.push_back(m(r, c));
  return v;
}

std::vector<double> flatten(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

/// "epsilon-l1/fast" and "epsilon-l1" cannot both be quality paths: the
/// second would be a group holding the first.
void check_metric_paths(const std::vector<std::string>& ids) {
  for (const auto& a : ids)
    for (const auto& b : ids)
      if (b.size() > a.size() && b.compare(0, a.size(), a) == 0 && b[a.size()] == '/')
        throw InputError("metrics '" + a + "' and '" + b +
                         "' cannot both be stored (the first would be the HDF5 group of the second)");
}

}  // namespace

void write_grasp_file(const std::filesystem::path& file, const planner::Planner& planner,
                      const planner::PlanResult& result, const GraspFileMetadata& metadata) {
  std::vector<std::string> metric_ids{result.metric};
  for (const auto& id : metadata.report_metrics)
    if (std::find(metric_ids.begin(), metric_ids.end(), id) == metric_ids.end()) metric_ids.push_back(id);
  check_metric_paths(metric_ids);

  const geometry::GraspObject& object = planner.object();
  const geometry::MassProperties& mass = object.mass();
  const auto& grasps = result.grasps;
  const std::uint64_t n = grasps.size();
  const auto k = static_cast<std::uint64_t>(planner.gripper().fingertips());

  Hdf5Writer h5(file);
  for (const auto& [name, value] : metadata.attributes) h5.attribute("/", name, value);

  // Grasps, best first. Every grasp of one gripper has k contacts; a grasp
  // with fewer (none is known) would leave NaN rows rather than shift data.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> transforms, contacts(n * k * 3, nan), normals(n * k * 3, nan), centres(n * k * 3, nan),
      friction(n * k, nan);
  std::vector<std::uint64_t> candidates;
  for (std::uint64_t i = 0; i < n; ++i) {
    const planner::Grasp& g = grasps[i].grasp;
    const Eigen::Matrix4d X = g.X_OG.matrix();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) transforms.push_back(X(r, c));
    candidates.push_back(grasps[i].candidate);
    for (std::uint64_t j = 0; j < std::min<std::uint64_t>(k, g.contacts.size()); ++j) {
      for (int d = 0; d < 3; ++d) {
        contacts[(i * k + j) * 3 + d] = g.contacts[j].position[d];
        normals[(i * k + j) * 3 + d] = g.contacts[j].normal[d];
        if (j < g.fingertip_centers.size()) centres[(i * k + j) * 3 + d] = g.fingertip_centers[j][d];
      }
      friction[i * k + j] = g.contacts[j].mu;
    }
  }
  h5.group("/grasps");
  h5.attribute("/grasps", "ranking_metric", result.metric);
  h5.attribute("/grasps", "higher_is_better", std::int64_t{result.higher_is_better ? 1 : 0});
  h5.dataset("/grasps/transforms", {n, 4, 4}, transforms);
  h5.dataset("/grasps/contacts", {n, k, 3}, contacts);
  h5.dataset("/grasps/normals", {n, k, 3}, normals);
  h5.dataset("/grasps/fingertip_centers", {n, k, 3}, centres);
  h5.dataset("/grasps/friction", {n, k}, friction);
  h5.dataset("/grasps/candidate", {n}, candidates);
  for (const auto& id : metric_ids) {
    std::vector<double> values;
    for (const auto& g : grasps) {
      if (id == result.metric) {
        values.push_back(g.score);
      } else {
        const auto it = g.metrics.find(id);
        values.push_back(it == g.metrics.end() ? nan : it->second);
      }
    }
    const std::string path = "/grasps/qualities/" + id;
    h5.dataset(path, {n}, values);
    h5.attribute(path, "metric", id);
  }

  if (!metadata.physics.empty()) {
    std::vector<double> success(n, nan), slip_translation(n, nan), slip_rotation(n, nan);
    for (std::size_t i = 0; i < std::min<std::size_t>(n, metadata.physics.size()); ++i) {
      success[i] = metadata.physics[i].success ? 1.0 : 0.0;
      slip_translation[i] = metadata.physics[i].slip_translation;
      slip_rotation[i] = metadata.physics[i].slip_rotation;
    }
    h5.dataset("/grasps/qualities/physics_success", {n}, success);
    h5.attribute("/grasps/qualities/physics_success", "metric", std::string("physics_success"));
    h5.group("/grasps/physics");
    h5.dataset("/grasps/physics/slip_translation", {n}, slip_translation);
    h5.dataset("/grasps/physics/slip_rotation", {n}, slip_rotation);
  }

  h5.group("/object");
  h5.dataset("/object/file", metadata.file);
  h5.dataset("/object/name", metadata.name);
  h5.dataset("/object/scale", object.scale());
  h5.dataset("/object/mass", mass.mass);
  h5.dataset("/object/density", mass.density);
  h5.dataset("/object/volume", mass.volume);
  h5.dataset("/object/com", {3}, flatten(mass.center_of_mass));
  h5.dataset("/object/inertia", {3, 3}, flatten(mass.inertia));
  h5.dataset("/object/principal_moments", {3}, flatten(mass.principal.moments));
  h5.dataset("/object/principal_axes", {3, 3}, flatten(mass.principal.axes));
  h5.dataset("/object/facets", {}, std::vector<std::uint64_t>{object.mesh().num_triangles()});
  h5.dataset("/object/wrapped", {}, std::vector<std::uint64_t>{object.repair_report().wrapped ? 1u : 0u});

  // ACRONYM's gripper/type and gripper/configuration: the name, the kind and
  // the whole description (planner::to_json; parse_gripper_json reads it back).
  h5.group("/gripper");
  h5.dataset("/gripper/type", planner.gripper().name);
  h5.dataset("/gripper/kind", std::string(planner::to_string(planner.gripper().kind)));
  h5.dataset("/gripper/configuration", planner::to_json(planner.gripper()));

  const auto& s = result.stats;
  h5.group("/stats");
  const auto count = [](std::uint64_t v) { return static_cast<std::int64_t>(v); };
  h5.attribute("/stats", "candidates", count(s.candidates));
  h5.attribute("/stats", "force_closure_grasps", count(s.force_closure_grasps));
  h5.attribute("/stats", "rejected_generation", count(s.generation_failures));
  h5.attribute("/stats", "rejected_reachability", count(s.rejected_reachability));
  h5.attribute("/stats", "rejected_collision", count(s.rejected_collision));
  h5.attribute("/stats", "rejected_closure", count(s.rejected_closure));
  h5.attribute("/stats", "rejected_quality", count(s.rejected_quality));
  h5.close();
}

}  // namespace inertigrasp::apps
