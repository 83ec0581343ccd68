// Simulator and Workspace (simulator.hpp): the model compiled once, one
// model copy and data per workspace, trials in parallel over grasps.
#include "hand_layout.hpp"
#include "mujoco_support.hpp"
#include "scene_xml.hpp"
#include "trial_runner.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/simulation/simulator.hpp>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <optional>

namespace inertigrasp::simulation {

struct Workspace::Impl {
  const mjModel* source = nullptr;  ///< the compiled model the copy was made from
  detail::ModelPtr model;
  detail::DataPtr data;
};

Workspace::Workspace() : impl_(std::make_unique<Impl>()) {}
Workspace::~Workspace() = default;
Workspace::Workspace(Workspace&&) noexcept = default;
Workspace& Workspace::operator=(Workspace&&) noexcept = default;

struct Simulator::Impl {
  std::shared_ptr<const PreparedObject> object;
  planner::GripperDescription gripper;
  SimulationOptions options;
  std::string xml;
  std::string error;
  detail::ModelPtr model;
  std::optional<detail::ModelIds> ids;
  std::vector<detail::PieceSphere> pieces;
  std::vector<detail::PairRef> pairs;  ///< per contact pair of the model
  double compile_seconds = 0.0;
};

namespace {

/// MuJoCo's compiler messages span lines; the trial's reason is one line.
std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

Simulator::Simulator(std::shared_ptr<const PreparedObject> object, planner::GripperDescription gripper,
                     SimulationOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (!object) throw InputError("simulator: no object");
  planner::validate(gripper);
  validate(options);
  impl_->object = std::move(object);
  impl_->gripper = std::move(gripper);
  impl_->options = std::move(options);
  const auto start = std::chrono::steady_clock::now();
  impl_->xml = detail::scene_xml(*impl_->object, impl_->gripper, impl_->options);
  impl_->model = detail::compile_mjcf(impl_->xml, impl_->error);
  if (impl_->model) {
    impl_->ids = detail::find_ids(impl_->model.get(), impl_->gripper.kind, impl_->options.hand.drive);
    impl_->pieces = detail::piece_spheres(*impl_->object, impl_->ids->piece_geoms);
    for (const detail::PairIds& p : impl_->ids->pairs) impl_->pairs.push_back({p.piece, p.hand_geom});
  } else {
    impl_->error = one_line(impl_->error);
  }
  impl_->compile_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

void Simulator::check(const planner::Grasp& grasp) const { (void)detail::hand_layout(impl_->gripper, grasp); }

Trial Simulator::run(const planner::Grasp& grasp) const {
  Workspace workspace;
  return run(grasp, workspace);
}

Trial Simulator::run(const planner::Grasp& grasp, Workspace& workspace) const {
  const auto start = std::chrono::steady_clock::now();
  // Bad input is reported before anything is simulated.
  const detail::HandLayout layout = detail::hand_layout(impl_->gripper, grasp);
  Trial trial;
  if (!impl_->model) {
    trial.status = TrialStatus::ModelRejected;
    trial.reason = impl_->error;
    trial.mass = impl_->object->mass().mass;
    trial.grip_force = impl_->options.protocol.grip_force;
    return trial;
  }
  Workspace::Impl& ws = *workspace.impl_;
  const mjModel* source = impl_->model.get();
  if (ws.source != source || !ws.model) {
    ws.model.reset(mj_copyModel(nullptr, source));
    ws.data.reset(mj_makeData(ws.model.get()));
    ws.source = source;
  } else {
    mj_copyModel(ws.model.get(), source);  // undoes the previous trial's placement
  }
  try {
    detail::set_up_trial(ws.model.get(), ws.data.get(), *impl_->ids, layout, grasp, impl_->options);
    std::optional<detail::ContactPruning> pruning;
    if (impl_->options.solver.prune_far_pieces) {
      pruning.emplace(ws.model.get(), impl_->pieces, impl_->pairs, impl_->ids->object_body);
      pruning->update(ws.model.get(), ws.data.get());
    }
    trial = detail::run_protocol(ws.model.get(), ws.data.get(), *impl_->ids, *impl_->object, impl_->options,
                                 pruning ? &*pruning : nullptr);
  } catch (const detail::MujocoError& e) {
    // mjData may be left half updated: the next trial starts from new data.
    ws.data.reset(mj_makeData(ws.model.get()));
    trial = Trial{};
    trial.status = TrialStatus::Unstable;
    trial.reason = std::string("MuJoCo: ") + e.what();
    trial.mass = impl_->object->mass().mass;
    trial.grip_force = impl_->options.protocol.grip_force;
  }
  trial.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return trial;
}

std::vector<Trial> Simulator::run(std::span<const planner::Grasp> grasps, int threads) const {
  std::vector<Trial> trials(grasps.size());
  if (grasps.empty()) return trials;
  // Validate every grasp first, so that bad input throws here and not from
  // a worker thread.
  for (const planner::Grasp& g : grasps) check(g);
  const int workers = threads > 0 ? threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(std::max(1, workers));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, grasps.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
      Workspace workspace;
      for (std::size_t i = r.begin(); i != r.end(); ++i) trials[i] = run(grasps[i], workspace);
    });
  });
  return trials;
}

const PreparedObject& Simulator::object() const { return *impl_->object; }
const planner::GripperDescription& Simulator::gripper() const { return impl_->gripper; }
const SimulationOptions& Simulator::options() const { return impl_->options; }
const std::string& Simulator::model_error() const { return impl_->error; }
const std::string& Simulator::model_xml() const { return impl_->xml; }
double Simulator::compile_seconds() const { return impl_->compile_seconds; }

Trial simulate(std::shared_ptr<const PreparedObject> object, const planner::GripperDescription& gripper,
               const planner::Grasp& grasp, const SimulationOptions& options) {
  return Simulator(std::move(object), gripper, options).run(grasp);
}

Trial simulate(const geometry::GraspObject& object, const planner::GripperDescription& gripper,
               const planner::Grasp& grasp, const SimulationOptions& options,
               const ObjectPhysicsOptions& object_options) {
  return simulate(PreparedObject::prepare(object, object_options), gripper, grasp, options);
}

std::string mujoco_version() { return mj_versionString(); }

}  // namespace inertigrasp::simulation
