// Objects and grasps with known physics for the simulation tests: boxes and
// bars (tests/support/analytic_meshes.hpp) squeezed by the parallel jaw
// across their x extent, the grasp frame G parallel to the object frame.
#pragma once

#include "analytic_meshes.hpp"

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/grasp.hpp>
#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/simulation/prepared_object.hpp>

#include <Eigen/Core>

#include <memory>
#include <string>

namespace inertigrasp::test {

/// The built-in parallel jaw with the given contact model.
inline planner::GripperDescription parallel_jaw(wrench::ContactModel model = wrench::ContactModel::HardFinger) {
  planner::GripperDescription gripper = planner::builtin_gripper("parallel-jaw");
  gripper.contact_model = model;
  return gripper;
}

/// A box centred on the origin, prepared with the given mass.
inline std::shared_ptr<const simulation::PreparedObject> prepared_box(const Eigen::Vector3d& size, double mass) {
  const auto object = geometry::GraspObject::from_mesh(centered_box_mesh(size), {}, "box");
  simulation::ObjectPhysicsOptions options;
  options.mass = mass;
  return simulation::PreparedObject::prepare(*object, options);
}

/// The jaws on the box's +-x faces, their centres at (+-(x/2 + R_f), y, z)
/// (G: X_G closing from the -x jaw, Z_G = +z towards the palm). The
/// contacts take the gripper's mu, contact model and torsional_mu.
inline planner::Grasp jaw_grasp(const planner::GripperDescription& gripper, double half_width,
                                const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  planner::Grasp grasp;
  grasp.X_OG.translation() = centre;
  for (const double side : {-1.0, 1.0}) {
    wrench::Contact contact;
    contact.position = centre + Eigen::Vector3d(side * half_width, 0.0, 0.0);
    contact.normal = Eigen::Vector3d(-side, 0.0, 0.0);
    contact.mu = gripper.mu;
    contact.model = gripper.contact_model;
    contact.torsional_mu = gripper.torsional_mu;
    grasp.contacts.push_back(contact);
    grasp.fingertip_centers.push_back(centre + Eigen::Vector3d(side * (half_width + gripper.fingertip_radius), 0, 0));
  }
  return grasp;
}

}  // namespace inertigrasp::test
