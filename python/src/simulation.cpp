// Bindings of simulation/: `simulate(object, result, gripper, ...)` executes
// the grasps of a plan in MuJoCo (simulation/simulator.hpp), as the CLI's
// `simulate` and `plan --simulate` do, and returns one dict per grasp with
// the stable keys of docs/cli.md (success, slip_translation,
// slip_rotation, grip_force, shake_acceleration, mass, sim_seconds,
// seconds) plus status and reason.
#include "bindings.hpp"

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/simulation/simulator.hpp>

#include <optional>
#include <string>
#include <vector>

namespace inertigrasp::python {

namespace {

py::dict trial_dict(const simulation::Trial& t) {
  py::dict d;
  d["success"] = t.success;
  d["status"] = std::string(simulation::to_string(t.status));
  d["reason"] = t.reason;
  d["slip_translation"] = t.slip_translation;
  d["slip_rotation"] = t.slip_rotation;
  d["time_of_loss"] = t.time_of_loss ? py::object(py::float_(*t.time_of_loss)) : py::object(py::none());
  d["contacts_at_end"] = t.contacts_at_end;
  d["grip_force"] = t.grip_force;
  d["shake_acceleration"] = t.shake_acceleration;
  d["mass"] = t.mass;
  d["sim_seconds"] = t.sim_seconds;
  d["seconds"] = t.seconds;
  return d;
}

}  // namespace

void bind_simulation(py::module_& m) {
  m.def(
      "simulate",
      [](const py::object& object, const planner::PlanResult& result, const py::object& gripper,
         std::optional<std::size_t> grasps, std::optional<double> density, std::optional<double> mass,
         const std::string& decomposition_cache, int threads) {
        const std::shared_ptr<const geometry::GraspObject> target = object_from(object);
        const planner::GripperDescription hand = gripper_from(gripper);
        const std::size_t count = std::min(grasps.value_or(result.grasps.size()), result.grasps.size());
        std::vector<planner::Grasp> to_run;
        for (std::size_t i = 0; i < count; ++i) to_run.push_back(result.grasps[i].grasp);
        simulation::ObjectPhysicsOptions physics;
        physics.density = density;
        physics.mass = mass;
        physics.cache_directory = decomposition_cache;
        std::vector<simulation::Trial> trials;
        {
          py::gil_scoped_release release;
          const simulation::Simulator simulator(simulation::PreparedObject::prepare(*target, physics), hand, {});
          for (const planner::Grasp& g : to_run) simulator.check(g);
          trials = simulator.run(to_run, threads);
        }
        py::list out;
        for (const simulation::Trial& t : trials) out.append(trial_dict(t));
        return out;
      },
      py::arg("object"), py::arg("result"), py::arg("gripper") = "two-finger-three-contact",
      py::arg("grasps") = py::none(), py::arg("density") = py::none(), py::arg("mass") = py::none(),
      py::arg("decomposition_cache") = "", py::arg("threads") = 0,
      "Execute the first `grasps` grasps of `result` (all by default) on `object` in MuJoCo: close, lift, shake "
      "(docs/simulation.md). `gripper` must be the one planned with (name, file or GripperDescription). "
      "`density` (kg/m^3, default 1000) or `mass` (kg). Returns one dict per grasp: success, status, reason, "
      "slip_translation (m), slip_rotation (rad), time_of_loss, contacts_at_end, grip_force (N), "
      "shake_acceleration (m/s^2), mass (kg), sim_seconds, seconds.");
}

}  // namespace inertigrasp::python
