// Grasp trials against known physics (simulation/simulator.hpp): a box
// squeezed through its centre of mass holds; the Coulomb bound of a
// two-finger pinch, 2 mu F >= m (g + a), tested on both sides; a bar gripped
// far from its centre of mass turns out of hard fingers, held at its centre
// or by soft fingers within their torsional bound; fingers that miss the
// object lose it; planned grasps of every built-in gripper hold a box; the
// mocap palm loses even a light box (the measurement
// behind HandDrive::FreeJoint); trials are bit-identical across runs and
// threads and with or without far pieces left out of collision detection;
// a model MuJoCo refuses is a status, bad input an InputError.
#include "cell_solids.hpp"
#include "parallel_jaw_grasps.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/simulation/protocol.hpp>
#include <inertigrasp/simulation/simulator.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace inertigrasp::simulation {
namespace {

using test::jaw_grasp;
using test::parallel_jaw;
using test::prepared_box;

constexpr double box_side = 0.05;

/// The mass at which the pinch's friction exactly carries the weight plus
/// the protocol's peak acceleration: 2 mu F / (g + a).
double coulomb_mass(const SimulationOptions& options, double mu) {
  const ProtocolOptions& p = options.protocol;
  return 2.0 * mu * p.grip_force / (p.gravity_G.norm() + peak_linear_acceleration(p));
}

Trial box_trial(double mass, const SimulationOptions& options = {}) {
  const planner::GripperDescription gripper = parallel_jaw();
  return Simulator(prepared_box(Eigen::Vector3d::Constant(box_side), mass), gripper, options)
      .run(jaw_grasp(gripper, 0.5 * box_side));
}

TEST(Simulator, BoxGrippedThroughItsCentreOfMassHolds) {
  const Trial trial = box_trial(0.2);
  ASSERT_EQ(trial.status, TrialStatus::Completed) << trial.reason;
  EXPECT_TRUE(trial.success);
  EXPECT_TRUE(trial.fingers_stalled);
  EXPECT_FALSE(trial.time_of_loss.has_value());
  EXPECT_LT(trial.slip_translation, 1e-3);
  EXPECT_EQ(trial.contacts_at_end, 2);
  ASSERT_EQ(trial.finger_normal_forces.size(), 2u);
  for (const double f : trial.finger_normal_forces) EXPECT_NEAR(f, trial.grip_force, 0.02 * trial.grip_force);
  EXPECT_DOUBLE_EQ(trial.mass, 0.2);
  EXPECT_DOUBLE_EQ(trial.shake_acceleration, peak_linear_acceleration(SimulationOptions{}.protocol));
  // The whole protocol ran.
  EXPECT_NEAR(trial.sim_seconds, trial.close_seconds + 0.05 + duration_after_reference({}), 0.01);
}

// 2 mu F / (g + a) = 20 N / 14.74 m/s^2 = 1.357 kg with the defaults.
TEST(Simulator, CoulombBoundOfThePinchHoldsOnBothSides) {
  const SimulationOptions options;
  const double m = coulomb_mass(options, 0.5);
  const Trial light = box_trial(0.8 * m, options);
  ASSERT_EQ(light.status, TrialStatus::Completed) << light.reason;
  EXPECT_TRUE(light.success);
  EXPECT_LT(light.slip_translation, 5e-5) << "80 % of the bound must stick (MuJoCo's soft contacts creep ~0.02 mm)";
  // Just over the bound the box slides while the load peaks, by far more
  // than it creeps below the bound.
  const Trial over = box_trial(1.1 * m, options);
  ASSERT_EQ(over.status, TrialStatus::Completed) << over.reason;
  EXPECT_GT(over.slip_translation, 3e-4);
  const Trial heavy = box_trial(1.4 * m, options);
  ASSERT_EQ(heavy.status, TrialStatus::Completed) << heavy.reason;
  EXPECT_FALSE(heavy.success);
  ASSERT_TRUE(heavy.time_of_loss.has_value());
  EXPECT_GT(heavy.slip_translation, options.protocol.max_translation);
}

TEST(Simulator, BarGrippedFarFromItsCentreOfMassTurnsOutOfHardFingers) {
  // 2.5 x 20 x 2.5 cm, 0.3 kg: held 7 cm from its centre the weight's
  // moment about the jaw axis is 0.21 N m, which point contacts cannot resist.
  const auto bar = prepared_box({0.025, 0.2, 0.025}, 0.3);
  const planner::GripperDescription hard = parallel_jaw();
  const Simulator simulator(bar, hard);
  const Trial off_centre = simulator.run(jaw_grasp(hard, 0.0125, {0.0, 0.07, 0.0}));
  ASSERT_EQ(off_centre.status, TrialStatus::Completed) << off_centre.reason;
  EXPECT_FALSE(off_centre.success);
  // Turning about the jaw axis carries the centre of mass, 7 cm off it,
  // past the 1 cm limit after 0.14 rad.
  EXPECT_GT(off_centre.slip_rotation, 0.1);
  ASSERT_TRUE(off_centre.phase_of_loss.has_value());
  EXPECT_EQ(*off_centre.phase_of_loss, ProtocolPhase::Gravity);
  const Trial centred = simulator.run(jaw_grasp(hard, 0.0125));
  ASSERT_EQ(centred.status, TrialStatus::Completed) << centred.reason;
  EXPECT_TRUE(centred.success);
  EXPECT_LT(centred.slip_rotation, 0.05);
}

TEST(Simulator, SoftFingersHoldTheBarWithinTheirTorsionalBound) {
  // Torsional capacity 2 torsional_mu F = 2 x 0.005 m x 20 N = 0.2 N m; the
  // weight's moment 3 cm from the centre is 0.3 x 9.81 x 0.03 = 0.088 N m.
  const auto bar = prepared_box({0.025, 0.2, 0.025}, 0.3);
  const planner::GripperDescription soft = parallel_jaw(wrench::ContactModel::SoftFinger);
  ASSERT_DOUBLE_EQ(soft.torsional_mu, 0.005);
  const Trial soft_trial = Simulator(bar, soft).run(jaw_grasp(soft, 0.0125, {0.0, 0.03, 0.0}));
  ASSERT_EQ(soft_trial.status, TrialStatus::Completed) << soft_trial.reason;
  EXPECT_TRUE(soft_trial.success);
  const planner::GripperDescription hard = parallel_jaw();
  const Trial hard_trial = Simulator(bar, hard).run(jaw_grasp(hard, 0.0125, {0.0, 0.03, 0.0}));
  EXPECT_FALSE(hard_trial.success);
}

TEST(Simulator, FingersThatMissTheObjectLoseIt) {
  const planner::GripperDescription gripper = parallel_jaw();
  // The jaws' centres 5 cm beside the box: they close on nothing.
  const Trial trial = Simulator(prepared_box(Eigen::Vector3d::Constant(box_side), 0.2), gripper)
                          .run(jaw_grasp(gripper, 0.5 * box_side, {0.0, 0.05, 0.0}));
  ASSERT_EQ(trial.status, TrialStatus::Completed) << trial.reason;
  EXPECT_FALSE(trial.success);
  EXPECT_EQ(trial.contacts_at_end, 0);
  for (const double f : trial.finger_normal_forces) EXPECT_EQ(f, 0.0);
  ASSERT_TRUE(trial.phase_of_loss.has_value());
  EXPECT_EQ(*trial.phase_of_loss, ProtocolPhase::Gravity);
}

TEST(Simulator, MocapPalmLosesEvenALightBoxInTheLift) {
  // MuJoCo gives a mocap body zero velocity, so friction holds the box at
  // rest while the fingers move up: the reason FreeJoint is the default.
  SimulationOptions options;
  options.hand.drive = HandDrive::Mocap;
  const Trial trial = box_trial(0.2, options);
  ASSERT_EQ(trial.status, TrialStatus::Completed) << trial.reason;
  EXPECT_FALSE(trial.success);
  ASSERT_TRUE(trial.phase_of_loss.has_value());
  EXPECT_EQ(*trial.phase_of_loss, ProtocolPhase::Lift);
}

TEST(Simulator, PlannedGraspsOfEveryBuiltInGripperHoldABox) {
  const auto object =
      geometry::GraspObject::from_mesh(test::centered_box_mesh({0.05, 0.07, 0.06}), {}, "box");
  ObjectPhysicsOptions physics;
  physics.density = 500.0;
  const auto prepared = PreparedObject::prepare(*object, physics);
  for (const std::string& name : planner::builtin_gripper_names()) {
    const planner::GripperDescription gripper = planner::builtin_gripper(name);
    planner::PlanOptions plan;
    plan.max_grasps = 2;
    plan.threads = 1;
    const planner::PlanResult result = planner::plan(object, gripper, {}, plan);
    ASSERT_FALSE(result.grasps.empty()) << name;
    const Simulator simulator(prepared, gripper);
    for (const planner::PlannedGrasp& g : result.grasps) {
      const Trial trial = simulator.run(g.grasp);
      ASSERT_EQ(trial.status, TrialStatus::Completed) << name << ": " << trial.reason;
      EXPECT_TRUE(trial.success) << name;
      EXPECT_NEAR(trial.mass, 500.0 * 0.05 * 0.07 * 0.06, 1e-9);
      const std::size_t fingers = name == "three-finger" ? 3 : 2;
      ASSERT_EQ(trial.finger_normal_forces.size(), fingers) << name;
      // Every finger pushes on the box (three fingers at 120 degrees on a
      // box's faces share the load unevenly).
      for (const double f : trial.finger_normal_forces) EXPECT_GT(f, 0.5 * trial.grip_force) << name;
      // Both tips of the paper's double finger touch.
      if (name == "two-finger-three-contact") {
        EXPECT_EQ(trial.finger_contacts_at_end.at(0), 2);
      }
    }
  }
  // The GraspObject overload prepares the object itself.
  const planner::GripperDescription jaw = planner::builtin_gripper("parallel-jaw");
  planner::PlanOptions plan;
  plan.max_grasps = 1;
  plan.threads = 1;
  const Trial trial = simulate(*object, jaw, planner::plan(object, jaw, {}, plan).grasps.at(0).grasp, {}, physics);
  EXPECT_TRUE(trial.success);
}

void expect_identical(const Trial& a, const Trial& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.slip_translation, b.slip_translation);
  EXPECT_EQ(a.slip_rotation, b.slip_rotation);
  EXPECT_EQ(a.time_of_loss, b.time_of_loss);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.contacts_at_end, b.contacts_at_end);
  EXPECT_EQ(a.finger_normal_forces, b.finger_normal_forces);
  EXPECT_EQ(a.hand_tracking_error, b.hand_tracking_error);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].p_HO, b.trajectory[i].p_HO);
    EXPECT_EQ(a.trajectory[i].q_HO.coeffs(), b.trajectory[i].q_HO.coeffs());
  }
}

TEST(Simulator, TrialsAreBitIdenticalAcrossRunsWorkspacesAndThreads) {
  const auto box = prepared_box(Eigen::Vector3d::Constant(box_side), 1.5);  // slips: a sensitive trial
  const planner::GripperDescription gripper = parallel_jaw();
  SimulationOptions options;
  options.trajectory_every = 25;
  const std::vector<planner::Grasp> grasps{jaw_grasp(gripper, 0.5 * box_side),
                                           jaw_grasp(gripper, 0.5 * box_side, {0.0, 0.01, 0.005}),
                                           jaw_grasp(gripper, 0.5 * box_side, {0.0, -0.012, 0.0})};
  const Simulator simulator(box, gripper, options);
  std::vector<Trial> one_by_one;
  Workspace workspace;  // reused: nothing of a trial may leak into the next
  for (const planner::Grasp& g : grasps) one_by_one.push_back(simulator.run(g, workspace));
  ASSERT_FALSE(one_by_one.front().trajectory.empty());
  // Each row is labelled with the time of its poses: MuJoCo's step computes
  // them at the step's start, so row k (every 25th step) is at (25 k - 1) dt.
  const double dt = options.solver.timestep;
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(one_by_one.front().trajectory[k].time, (25.0 * static_cast<double>(k + 1) - 1.0) * dt, 1e-12) << k;
  const std::vector<Trial> threaded = simulator.run(grasps, 2);
  const Trial again = Simulator(box, gripper, options).run(grasps[1]);
  ASSERT_EQ(threaded.size(), grasps.size());
  for (std::size_t i = 0; i < grasps.size(); ++i) expect_identical(one_by_one[i], threaded[i]);
  expect_identical(one_by_one[1], again);
}

TEST(Simulator, LeavingFarPiecesOutChangesNothing) {
  // An L of 1 cm cells (several pieces), squeezed across one arm away from
  // its corner: pruning on and off give the same trial, bit for bit.
  const auto l = geometry::GraspObject::from_mesh(test::l_shape(0.01), {}, "L");
  ObjectPhysicsOptions physics;
  physics.measure_hausdorff = false;
  const auto prepared = PreparedObject::prepare(*l, physics);
  ASSERT_GE(prepared->decomposition().pieces.size(), 2u);
  const planner::GripperDescription gripper = parallel_jaw();
  const planner::Grasp grasp = jaw_grasp(gripper, 0.01, {0.01, 0.045, 0.01});
  SimulationOptions pruned, full;
  pruned.trajectory_every = full.trajectory_every = 20;
  full.solver.prune_far_pieces = false;
  const Trial a = Simulator(prepared, gripper, pruned).run(grasp);
  const Trial b = Simulator(prepared, gripper, full).run(grasp);
  ASSERT_EQ(a.status, TrialStatus::Completed) << a.reason;
  EXPECT_GT(a.contacts_at_end + (a.success ? 0 : 1), 0);
  expect_identical(a, b);
}

TEST(Simulator, ModelMuJoCoRefusesIsAStatusNotAnException) {
  // A 5 um cube: its volume (1.25e-16 m^3) is below MuJoCo's mesh minimum.
  const planner::GripperDescription gripper = parallel_jaw();
  const Simulator simulator(prepared_box(Eigen::Vector3d::Constant(5e-6), 1e-3), gripper);
  EXPECT_FALSE(simulator.model_error().empty());
  const Trial trial = simulator.run(jaw_grasp(gripper, 2.5e-6));
  EXPECT_EQ(trial.status, TrialStatus::ModelRejected);
  EXPECT_EQ(trial.reason, simulator.model_error());
  EXPECT_EQ(trial.reason.find('\n'), std::string::npos);
  EXPECT_FALSE(trial.success);
}

TEST(Simulator, BadGraspsAndOptionsAreInputErrors) {
  const auto box = prepared_box(Eigen::Vector3d::Constant(box_side), 0.2);
  const planner::GripperDescription gripper = parallel_jaw();
  const Simulator simulator(box, gripper);
  planner::Grasp three = jaw_grasp(gripper, 0.5 * box_side);
  three.fingertip_centers.push_back(Eigen::Vector3d::Zero());
  three.contacts.push_back({});
  EXPECT_THROW((void)simulator.run(three), InputError);
  planner::Grasp bad_mu = jaw_grasp(gripper, 0.5 * box_side);
  bad_mu.contacts[1].mu = -0.1;
  EXPECT_THROW((void)simulator.run(bad_mu), InputError);
  planner::Grasp sheared = jaw_grasp(gripper, 0.5 * box_side);
  sheared.X_OG.linear()(0, 1) = 0.3;
  EXPECT_THROW((void)simulator.run(sheared), InputError);
  EXPECT_THROW((void)simulator.run(std::vector<planner::Grasp>{jaw_grasp(gripper, 0.025), bad_mu}), InputError);

  SimulationOptions options;
  options.solver.contact_solref[0] = options.solver.timestep;  // below 2 timesteps
  EXPECT_THROW(Simulator(box, gripper, options), InputError);
  options = {};
  options.protocol.grip_force = std::nan("");
  EXPECT_THROW(Simulator(box, gripper, options), InputError);
  options = {};
  options.protocol.gravity_G.x() = INFINITY;
  EXPECT_THROW(Simulator(box, gripper, options), InputError);
}

}  // namespace
}  // namespace inertigrasp::simulation
