// One object's grasps as an HDF5 file with an ACRONYM-like layout
// (Eppner, Mousavian, Fox, "ACRONYM: A Large-Scale Grasp Dataset Based on
// Simulation", ICRA 2021: grasps/transforms, grasps/qualities/..., object/...),
// written by `inertigrasp batch`. N grasps, best first, k contacts each;
// lengths in metres, object frame O = the mesh file's frame after scaling,
// normals pointing into the object.
//
//   /                       attributes: format "inertigrasp-grasps", format_version 1,
//                           inertigrasp_version, and every planning option used
//                           (gripper, generator, closure, metric, report_metrics,
//                           budget, max_grasps, stop_when_found, seed, mu, edges,
//                           cone, rho, rho_policy, table_height, refine*)
//   /grasps                 attributes: ranking_metric (id), higher_is_better (0/1)
//   /grasps/transforms      N x 4 x 4 float64, X_OG (grasp frame G in O, planner/grasp.hpp)
//   /grasps/qualities/<id>  N float64 per metric: the ranking metric and each report
//                           metric; NaN where a report metric did not decide. Ids
//                           with '/' nest ("epsilon-l1/fast" -> qualities/epsilon-l1/fast);
//                           each dataset's attribute "metric" holds the id.
//   /grasps/contacts        N x k x 3 float64, contact points on the surface
//   /grasps/normals         N x k x 3 float64, inward unit normals
//   /grasps/fingertip_centers N x k x 3 float64
//   /grasps/friction        N x k float64, mu per contact
//   /grasps/candidate       N uint64, index in the generator's sequence
//   /grasps/qualities/physics_success  N float64 (batch --simulate K only): 1 when the
//                           grasp held through the MuJoCo lift and shake, 0 when not,
//                           NaN beyond the K simulated (simulation.md)
//   /grasps/physics/slip_translation, slip_rotation  N float64 (m, rad; NaN beyond K)
//   /object/file            string, the file as written in the manifest (relative to it,
//                           unless the manifest gave an absolute path)
//   /object/name            string
//   /object/scale           float64, file units to metres (longest_side included)
//   /object/mass, density, volume  float64 (kg, kg/m^3, m^3)
//   /object/com             3 float64, centre of mass in O
//   /object/inertia         3 x 3 float64, about the com, O axes (kg m^2)
//   /object/principal_moments 3, /object/principal_axes 3 x 3 (columns)
//   /object/facets          uint64 scalar, triangles of the repaired surface
//   /object/wrapped         uint64 scalar, 1 when repair alpha-wrapped the mesh
//   /gripper/type           string, the gripper's name
//   /gripper/kind           string (planner/gripper.hpp GripperKind)
//   /gripper/configuration  string, the gripper description as JSON (planner::to_json)
//   /stats                  attributes: candidates, force_closure_grasps, rejected_*
//
// Strings (datasets and attributes) are fixed-length UTF-8 (h5py reads them as
// bytes). No time stamps, host names or absolute paths: the same inputs give
// the same bytes on any run (hdf5_file.hpp).
#pragma once

#include "hdf5_file.hpp"

#include <inertigrasp/planner/plan.hpp>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace inertigrasp::apps {

struct GraspFileMetadata {
  std::string name;  ///< the manifest's name of the object
  std::string file;  ///< the manifest's file text
  /// Root attributes, in this order (planning options, version...).
  std::vector<std::pair<std::string, Hdf5Scalar>> attributes;
  /// Canonical ids of the report metrics (one quality dataset each).
  std::vector<std::string> report_metrics;
  /// The simulated outcome of the first physics.size() grasps (batch
  /// --simulate); empty: no physics datasets.
  struct Physics {
    bool success = false;
    double slip_translation = 0.0, slip_rotation = 0.0;
  };
  std::vector<Physics> physics;
};

/// Writes the layout above to `file` (created or truncated). Throws
/// InputError when two metric ids would clash as HDF5 paths, and
/// std::runtime_error for HDF5 failures.
void write_grasp_file(const std::filesystem::path& file, const planner::Planner& planner,
                      const planner::PlanResult& result, const GraspFileMetadata& metadata);

}  // namespace inertigrasp::apps
