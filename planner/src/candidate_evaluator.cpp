// The named steps of Planner::plan (candidate_evaluator.hpp).
#include "candidate_evaluator.hpp"

#include "collision_internal.hpp"
#include "plan_prepared.hpp"
#include "robot_filter.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/registry.hpp>
#include <inertigrasp/planner/reachability.hpp>
#include <inertigrasp/planner/robust_quality.hpp>

#include <algorithm>
#include <cmath>

namespace inertigrasp::planner::detail {
namespace {

using Clock = std::chrono::steady_clock;
using Stage = CandidateStage;

/// Would CollisionWorld::check accept these options for this gripper's body
/// (its check_options)? The early link test runs only then, so that bad
/// options still throw from check() as before.
bool collision_options_usable(const GripperDescription& gripper, const CollisionOptions& o) {
  return std::isfinite(o.fingertip_tolerance) && o.fingertip_tolerance >= 0.0 &&
         o.fingertip_tolerance < gripper.fingertip_radius && std::isfinite(o.cover_excess) && o.cover_excess > 0.0;
}

// Early rejection (GeneratorOptions::early_link_rejection; generator.hpp,
// EarlyReject): a finger's link is the capsule from its fingertip centre
// along +Z_G (gripper_body.cpp), known as soon as the generator has placed
// that centre. When it hits the object, the collision filter would reject
// the finished candidate too (it rejects when any part hits), so the
// generator stops there: most collision rejections are the first finger's
// link, found before the costly arc search for the second contact. Only
// where the verdict would certainly be "collision": reachability runs first
// and its table test depends on the whole body, so not with a table; a Z_G
// outside the approach cone is left to reachability; the FCL backends build
// the object's model inside the world, so only EmbreeSpheres.
EarlyReject early_link_test(const geometry::GraspObject& object, const GripperDescription& gripper,
                            const Environment& environment, const PlanOptions& options) {
  if (!options.generation.early_link_rejection || environment.table_height ||
      options.collision.backend != CollisionBackend::EmbreeSpheres ||
      !collision_options_usable(gripper, options.collision))
    return {};
  const CollisionOptions collision = options.collision;
  return [&object, &gripper, &environment, collision](std::size_t, const Eigen::Vector3d& center,
                                                      const Eigen::Vector3d& z_G) {
    if (!center.allFinite() || !z_G.allFinite()) return EarlyVerdict::None;
    if (environment.approach_cone) {
      Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
      X_OG.linear().col(2) = z_G;
      if (!within_approach_cone(X_OG, environment)) return EarlyVerdict::None;
    }
    // The same capsule as gripper_body() builds, to the bit.
    const Capsule link{center, center + gripper.finger_length * z_G, gripper.finger_radius};
    return link_hits_object(object, link, collision).value_or(false) ? EarlyVerdict::Collision : EarlyVerdict::None;
  };
}

std::string reason_of(const std::string& reason, const char* status) { return reason.empty() ? status : reason; }

}  // namespace

std::string default_closure(const GripperDescription& gripper) {
  return gripper.fingertips() == 3 && gripper.contact_model == wrench::ContactModel::HardFinger ? "li-geometric"
                                                                                               : "lp-margin";
}

ResolvedIds resolve_ids(const PlanOptions& options, const GripperDescription& gripper) {
  ResolvedIds ids;
  ids.generator = &find_or_throw(grasp_generators(), options.generator, "generator");
  if (!ids.generator->supports(gripper.kind))
    throw InputError("generator '" + options.generator + "' does not support the " + to_string(gripper.kind) +
                     " gripper");
  ids.closure_id = options.closure.empty() ? default_closure(gripper) : options.closure;
  ids.closure = &closure::force_closure_test(ids.closure_id);
  ids.metric = &quality::quality_metric(options.metric);
  for (const std::string& id : options.report_metrics) {
    if (id == kClearance) {
      ids.report_clearance = true;
      continue;
    }
    bool* robust = id == kRobustForceClosure ? &ids.report_robust_force_closure
                   : id == kRobustEpsilon    ? &ids.report_robust_epsilon
                   : id == kRobustEpsilonQ05 ? &ids.report_robust_epsilon_q05
                                             : nullptr;
    if (robust) {
      *robust = true;
      continue;
    }
    const quality::QualityMetric* m = quality::find_quality_metric(id);
    if (m == nullptr)
      throw InputError(unknown_id_message("quality metric", id, registry_ids(quality::quality_metrics()),
                                          ", and the planner's " + std::string(kClearance) + ", " +
                                              std::string(kRobustForceClosure) + ", " + std::string(kRobustEpsilon) +
                                              ", " + std::string(kRobustEpsilonQ05)));
    ids.report_metrics.push_back(m);
  }
  if (ids.report_robust_force_closure || ids.report_robust_epsilon || ids.report_robust_epsilon_q05) {
    validate(options.robust);
    ids.robust_epsilon = &quality::quality_metric("epsilon-l1/fast");
  }
  return ids;
}

CandidateEvaluator::CandidateEvaluator(const geometry::GraspObject& object, const GripperDescription& gripper,
                                       const Environment& environment, const CollisionWorld& world,
                                       const Prepared& prepared, const ResolvedIds& ids, const PlanOptions& options,
                                       const RobotFilter* robot_in_loop)
    : object_(object),
      gripper_(gripper),
      environment_(environment),
      world_(world),
      setup_(prepared.setup),
      ids_(ids),
      options_(options),
      quality_options_{prepared.conventions, &prepared.context},
      early_(early_link_test(object, gripper, environment, options)),
      robot_in_loop_(robot_in_loop) {
  closure_options_.conventions = prepared.conventions;
}

double CandidateEvaluator::add_report_metrics(PlannedGrasp& planned) const {
  double seconds = 0.0;
  for (const quality::QualityMetric* m : ids_.report_metrics) {
    const quality::QualityResult r = m->evaluate(planned.grasp.contacts, quality_options_);
    seconds += r.seconds;
    if (r.decided()) planned.metrics.emplace(std::string(m->id()), r.value);
  }
  if (ids_.report_clearance) {
    const auto start = Clock::now();
    const double distance = world_.clearance(gripper_, planned.grasp).distance;
    seconds += seconds_since(start);
    if (std::isfinite(distance)) planned.metrics.emplace(std::string(kClearance), distance);
  }
  if (ids_.robust_epsilon) {
    const RobustQuality r = robust_quality(setup_, planned.grasp, *ids_.closure, *ids_.robust_epsilon,
                                           quality_options_.conventions, quality_options_.object, options_.robust,
                                           planned.candidate);
    seconds += r.seconds;
    if (ids_.report_robust_force_closure)
      planned.metrics.emplace(std::string(kRobustForceClosure), r.force_closure_probability);
    if (ids_.report_robust_epsilon) planned.metrics.emplace(std::string(kRobustEpsilon), r.expected_epsilon);
    if (ids_.report_robust_epsilon_q05) planned.metrics.emplace(std::string(kRobustEpsilonQ05), r.epsilon_q05);
  }
  return seconds;
}

void CandidateEvaluator::filter(Grasp& grasp, std::uint64_t k, Outcome& out) const {
  const bool record = out.record.has_value();
  out.stage = Stage::Reachability;
  auto start = Clock::now();
  const GripperBody body = gripper_body(gripper_, grasp);
  const bool reachable = check_reachability(body, grasp.X_OG, environment_).reachable();
  out.reachability = seconds_since(start);
  if (!reachable) return;

  out.stage = Stage::Collision;
  start = Clock::now();
  const bool free = world_.check(body, options_.collision).collision_free();
  out.collision = seconds_since(start);
  if (!free) return;

  out.stage = Stage::Closure;
  if (record && options_.record_candidate_grasps) out.record->grasp = grasp;
  const closure::ClosureResult closed = ids_.closure->test(grasp.contacts, closure_options_);
  out.closure = closed.seconds;
  if (closed.status != closure::ClosureStatus::Decided || !closed.force_closure) {
    if (record) out.record->reason = reason_of(closed.reason, to_string(closed.status));
    return;
  }

  out.stage = Stage::Quality;
  const quality::QualityResult score = ids_.metric->evaluate(grasp.contacts, quality_options_);
  out.quality = score.seconds;
  if (!score.decided()) {
    if (record) out.record->reason = reason_of(score.reason, to_string(score.status));
    return;
  }
  if (record) out.record->score = score.value;

  out.stage = Stage::Accepted;
  PlannedGrasp planned;
  planned.candidate = k;
  planned.score = score.value;
  planned.metrics.emplace(std::string(ids_.metric->id()), score.value);
  planned.closure.emplace(ids_.closure_id, true);
  planned.grasp = std::move(grasp);
  out.grasp = std::move(planned);
}

Outcome CandidateEvaluator::evaluate(std::uint64_t k) const {
  Outcome out;
  // The candidate log (record_candidates) is filled where the outcome is
  // decided, so that the normal path pays one branch per candidate.
  if (options_.record_candidates) {
    out.record.emplace();
    out.record->index = k;
  }
  const auto start = Clock::now();
  Candidate candidate = ids_.generator->generate(setup_, k, early_);
  out.generate = seconds_since(start);
  if (candidate.early == EarlyVerdict::Collision) {
    out.stage = Stage::Collision;
    if (out.record) out.record->origin = *candidate.early_origin;
    return out;
  }
  if (!candidate.grasp) {
    out.failure = candidate.failure;
    if (out.record) out.record->reason = std::string(candidate.failure);
    return out;
  }
  if (out.record) out.record->origin = candidate.grasp->origin;
  filter(*candidate.grasp, k, out);
  if (out.grasp) out.quality += add_report_metrics(*out.grasp);
  if (out.grasp && robot_in_loop_) {
    RobotVerdict verdict = robot_in_loop_->check(out.grasp->grasp, k);
    out.robot = verdict.seconds;
    out.stage = verdict.stage;
    if (verdict.plan) out.grasp->robot = std::move(verdict.plan);
    if (out.record && !verdict.reason.empty()) out.record->reason = verdict.reason;
  }
  return out;
}

std::optional<double> CandidateEvaluator::score(const Grasp& grasp) const {
  Outcome out;
  Grasp copy = grasp;
  filter(copy, 0, out);
  if (!out.grasp) return std::nullopt;
  return out.grasp->score;
}

void merge(Outcome&& out, PlanResult& result) {
  PlanStats& stats = result.stats;
  ++stats.candidates;
  stats.generate_seconds += out.generate;
  stats.reachability_seconds += out.reachability;
  stats.collision_seconds += out.collision;
  stats.closure_seconds += out.closure;
  stats.quality_seconds += out.quality;
  switch (out.stage) {
    case Stage::Generation:
      ++stats.generation_failures;
      ++stats.generation_failure_reasons[std::string(out.failure)];
      break;
    case Stage::Reachability: ++stats.rejected_reachability; break;
    case Stage::Collision: ++stats.rejected_collision; break;
    case Stage::Closure: ++stats.rejected_closure; break;
    case Stage::Quality: ++stats.rejected_quality; break;
    case Stage::Ik:
    case Stage::ArmCollision:
    case Stage::Path:
    case Stage::Accepted:
      // Passed the gripper's filters (and, in the loop, maybe the robot's).
      ++stats.force_closure_grasps;
      if (!stats.first_force_closure_candidate) stats.first_force_closure_candidate = out.grasp->candidate;
      if (out.stage != Stage::Accepted || out.grasp->robot) count_robot_verdict(out.stage, out.robot, stats);
      if (out.stage == Stage::Accepted) result.grasps.push_back(std::move(*out.grasp));
      break;
  }
  if (out.record) {
    out.record->stage = out.stage;
    result.candidates.push_back(std::move(*out.record));
  }
}

void count_robot_verdict(CandidateStage stage, double seconds, PlanStats& stats) {
  stats.robot_seconds += seconds;
  switch (stage) {
    case Stage::Ik: ++stats.rejected_ik; break;
    case Stage::ArmCollision: ++stats.rejected_arm_collision; break;
    case Stage::Path: ++stats.rejected_path; break;
    case Stage::Accepted: ++stats.robot_accepted; break;
    default: break;
  }
}

void rank(std::vector<PlannedGrasp>& grasps, bool higher_is_better) {
  std::stable_sort(grasps.begin(), grasps.end(), [higher_is_better](const PlannedGrasp& a, const PlannedGrasp& b) {
    if (a.score != b.score) return higher_is_better ? a.score > b.score : a.score < b.score;
    return a.candidate < b.candidate;
  });
}

}  // namespace inertigrasp::planner::detail
