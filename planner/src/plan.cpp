// Planner::plan (plan.hpp) as a sequence of named steps
// (candidate_evaluator.hpp): resolve the ids, evaluate the candidates in
// parallel chunks, merge them in candidate order, rank, refine the best,
// measure their contacts against the surface.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/plan.hpp>

#include "candidate_evaluator.hpp"
#include "plan_prepared.hpp"
#include "robot_filter.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

namespace inertigrasp::planner {
namespace {

using Clock = std::chrono::steady_clock;
using detail::seconds_since;

/// Candidates evaluated between two merges: the first chunk is small and
/// each next one twice as large up to kChunk, so that a stop_when_found run
/// that ends early wastes little work while long runs keep every core busy
/// with large chunks. The chunking does not change the result: candidates
/// merge in index order.
constexpr std::uint64_t kFirstChunk = 16;
constexpr std::uint64_t kChunk = 256;
constexpr std::uint64_t kDefaultRandomBudget = 2000;

void validate_plan_options(const PlanOptions& options) {
  wrench::validate(options.cone);
  if (options.threads < 0) throw InputError("threads = " + std::to_string(options.threads) + " (accepted: >= 0)");
  if (options.refine.enabled) validate(options.refine);
}

/// Evaluates candidates 0, 1, ... of the budget in parallel chunks and merges
/// them in order, until the budget or (stop_when_found) max_grasps grasps.
void run_candidates(const detail::CandidateEvaluator& evaluator, std::uint64_t budget, const PlanOptions& options,
                    tbb::task_arena& arena, PlanResult& result) {
  const PlanStats& stats = result.stats;
  std::vector<detail::Outcome> outcomes;
  // A stop_when_found run need not evaluate a chunk much longer than the
  // yield so far predicts it still needs (x 1.25).
  const std::uint64_t smallest_chunk = std::min<std::uint64_t>(kChunk, std::max(4, 2 * arena.max_concurrency()));
  const auto next_chunk = [&](std::uint64_t current) {
    std::uint64_t next = std::min(kChunk, 2 * current);
    if (options.stop_when_found && options.max_grasps > 0 && !result.grasps.empty() &&
        result.grasps.size() < options.max_grasps) {
      const double per_grasp = static_cast<double>(stats.candidates) / static_cast<double>(result.grasps.size());
      const double missing = static_cast<double>(options.max_grasps - result.grasps.size());
      const auto predicted = static_cast<std::uint64_t>(std::ceil(1.25 * missing * per_grasp));
      next = std::min(next, std::max(smallest_chunk, predicted));
    }
    return next;
  };
  bool done = false;
  std::uint64_t chunk = kFirstChunk;
  for (std::uint64_t begin = 0; begin < budget && !done; begin += chunk, chunk = next_chunk(chunk)) {
    const std::uint64_t end = std::min(budget, begin + chunk);
    outcomes.assign(end - begin, detail::Outcome{});
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::uint64_t>(begin, end), [&](const auto& range) {
        for (std::uint64_t k = range.begin(); k != range.end(); ++k) outcomes[k - begin] = evaluator.evaluate(k);
      });
    });
    // Merged in candidate order, so that counts, the first grasp and an
    // early stop do not depend on how the threads interleaved.
    for (detail::Outcome& out : outcomes) {
      detail::merge(std::move(out), result);
      if (options.stop_when_found && options.max_grasps > 0 && result.grasps.size() >= options.max_grasps) {
        done = true;
        break;
      }
    }
    if (options.progress) options.progress(stats.candidates, budget);
  }
}

/// Refinement (refinement.hpp) of the best grasps, each independent of the
/// others, so the parallel loop gives the same grasps for any thread count.
void refine_best(const detail::CandidateEvaluator& evaluator, const GenerationSetup& setup,
                 const quality::QualityMetric& metric, const PlanOptions& options, tbb::task_arena& arena,
                 PlanResult& result) {
  const auto start = Clock::now();
  const std::size_t count = std::min(options.refine.grasps, result.grasps.size());
  const GraspScorer scorer = [&evaluator](const Grasp& g) { return evaluator.score(g); };
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) {
      PlannedGrasp& planned = result.grasps[i];
      RefinedGrasp refined =
          refine_grasp(setup, planned.grasp, planned.score, result.higher_is_better, scorer, options.refine);
      if (refined.report.improved) {
        planned.grasp = std::move(refined.grasp);
        planned.score = refined.report.quality_after;
        planned.metrics.clear();
        planned.metrics.emplace(std::string(metric.id()), planned.score);
        (void)evaluator.add_report_metrics(planned);
      }
      planned.refinement = std::move(refined.report);
    });
  });
  for (std::size_t i = 0; i < count; ++i) result.stats.refine_evaluations += result.grasps[i].refinement->evaluations;
  detail::rank(result.grasps, result.higher_is_better);
  result.stats.refine_seconds = seconds_since(start);
}

/// The robot's filters on the ranked grasps, best first, in parallel chunks,
/// until max_grasps pass (all of them when 0); the others are dropped. Only
/// the verdicts up to the last grasp needed count, so the result and the
/// stats are the same for any number of threads.
void filter_by_robot(const detail::RobotFilter& robot, const PlanOptions& options, tbb::task_arena& arena,
                     PlanResult& result) {
  std::vector<PlannedGrasp>& ranked = result.grasps;
  const std::size_t wanted = options.max_grasps > 0 ? options.max_grasps : ranked.size();
  const std::size_t chunk = static_cast<std::size_t>(std::max(2, 2 * arena.max_concurrency()));
  std::vector<PlannedGrasp> kept;
  std::vector<detail::RobotVerdict> verdicts;
  for (std::size_t begin = 0; begin < ranked.size() && kept.size() < wanted; begin += chunk) {
    const std::size_t end = std::min(ranked.size(), begin + chunk);
    verdicts.assign(end - begin, {});
    arena.execute([&] {
      tbb::parallel_for(begin, end, [&](std::size_t i) {
        verdicts[i - begin] = robot.check(ranked[i].grasp, ranked[i].candidate);
      });
    });
    for (std::size_t i = begin; i < end && kept.size() < wanted; ++i) {
      detail::RobotVerdict& verdict = verdicts[i - begin];
      detail::count_robot_verdict(verdict.stage, verdict.seconds, result.stats);
      if (!result.candidates.empty()) {
        CandidateRecord& record = result.candidates[ranked[i].candidate];
        record.stage = verdict.stage;
        record.reason = verdict.reason;
      }
      if (verdict.stage != CandidateStage::Accepted) continue;
      ranked[i].robot = std::move(verdict.plan);
      kept.push_back(std::move(ranked[i]));
    }
  }
  ranked = std::move(kept);
}

/// A refined grasp moved: the robot must be able to execute it too, or the
/// grasp goes back to the one the robot accepted.
void recheck_refined_by_robot(const detail::RobotFilter& robot, const std::vector<PlannedGrasp>& before,
                              PlanResult& result) {
  for (std::size_t i = 0; i < result.grasps.size(); ++i) {
    PlannedGrasp& planned = result.grasps[i];
    if (!planned.refinement || !planned.refinement->improved) continue;
    detail::RobotVerdict verdict = robot.check(planned.grasp, planned.candidate);
    result.stats.robot_seconds += verdict.seconds;
    if (verdict.plan) {
      planned.robot = std::move(verdict.plan);
      continue;
    }
    const auto original = std::find_if(before.begin(), before.end(),
                                       [&](const PlannedGrasp& g) { return g.candidate == planned.candidate; });
    RefinementReport report = *planned.refinement;
    planned = *original;
    report.improved = false;
    report.stop_reason = "the refined grasp fails the robot (" + verdict.reason + "): kept the original";
    planned.refinement = std::move(report);
  }
  detail::rank(result.grasps, result.higher_is_better);
}

/// Measured, not assumed: each kept grasp's contacts against the contact
/// surface by a query independent of the one that placed them.
void measure_surface_deviation(const geometry::GraspObject& object, PlanResult& result) {
  const auto start = Clock::now();
  for (PlannedGrasp& planned : result.grasps)
    for (const wrench::Contact& c : planned.grasp.contacts)
      planned.surface_deviation = std::max(planned.surface_deviation, object.reference_distance(c.position));
  result.stats.verification_seconds = seconds_since(start);
}

}  // namespace

const char* to_string(CandidateStage stage) {
  switch (stage) {
    case CandidateStage::Generation: return "generation";
    case CandidateStage::Reachability: return "reachability";
    case CandidateStage::Collision: return "collision";
    case CandidateStage::Closure: return "closure";
    case CandidateStage::Quality: return "quality";
    case CandidateStage::Ik: return "ik";
    case CandidateStage::ArmCollision: return "arm_collision";
    case CandidateStage::Path: return "path";
    case CandidateStage::Accepted: return "accepted";
  }
  return "unknown";
}

struct Planner::Impl {
  std::shared_ptr<const geometry::GraspObject> object;
  GripperDescription gripper;
  Environment environment;
  std::unique_ptr<CollisionWorld> world;
  double setup_seconds = 0.0;
  mutable std::mutex prepared_mutex;
  mutable std::shared_ptr<const detail::Prepared> prepared;  ///< for the last options (Prepared)

  [[nodiscard]] std::shared_ptr<const detail::Prepared> prepare(const PlanOptions& options) const {
    const std::lock_guard<std::mutex> lock(prepared_mutex);
    if (!prepared || !prepared->matches(options))
      prepared = std::make_shared<const detail::Prepared>(*object, gripper, options);
    return prepared;
  }
};

Planner::Planner(std::shared_ptr<const geometry::GraspObject> object, GripperDescription gripper,
                 Environment environment)
    : impl_(std::make_unique<Impl>()) {
  const auto start = Clock::now();
  if (!object) throw InputError("planner: no object");
  if (!object->has_mass_properties())
    throw InputError(object->name() + ": the planner needs mass properties (a surface that bounds a volume)");
  validate(gripper);
  validate(environment);
  impl_->object = object;
  impl_->gripper = std::move(gripper);
  impl_->environment = environment;
  impl_->world = std::make_unique<CollisionWorld>(std::move(object), std::move(environment));
  impl_->setup_seconds = seconds_since(start);
}

Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

const geometry::GraspObject& Planner::object() const { return *impl_->object; }
const GripperDescription& Planner::gripper() const { return impl_->gripper; }
const CollisionWorld& Planner::collision_world() const { return *impl_->world; }
double Planner::setup_seconds() const { return impl_->setup_seconds; }

PlanResult Planner::plan(const PlanOptions& options) const {
  const auto start = Clock::now();
  const geometry::GraspObject& object = *impl_->object;
  const GripperDescription& gripper = impl_->gripper;
  validate_plan_options(options);
  const detail::ResolvedIds ids = detail::resolve_ids(options, gripper);

  PlanResult result;
  result.generator = options.generator;
  result.generation = options.generation;
  result.closure = ids.closure_id;
  result.metric = options.metric;
  result.higher_is_better = ids.metric->direction() == quality::Direction::HigherIsBetter;
  result.stats.setup_seconds = impl_->setup_seconds;
  const std::shared_ptr<const detail::Prepared> prepared = impl_->prepare(options);
  result.conventions = prepared->conventions;
  std::optional<detail::RobotFilter> robot;
  if (options.robot) robot.emplace(*options.robot, gripper, *impl_->world, options.collision);
  // With stop_when_found the first executable grasps in candidate order are
  // wanted, so the robot decides inside the loop; otherwise after ranking,
  // best first, only as far as needed.
  const bool robot_in_loop = robot && options.stop_when_found;
  const detail::CandidateEvaluator evaluator(object, gripper, impl_->environment, *impl_->world, *prepared, ids,
                                             options, robot_in_loop ? &*robot : nullptr);

  const std::optional<std::uint64_t> sequence = ids.generator->size(object, gripper, options.generation);
  std::uint64_t budget = options.budget;
  if (budget == 0) budget = sequence.value_or(kDefaultRandomBudget);
  if (sequence) budget = std::min(budget, *sequence);

  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  run_candidates(evaluator, budget, options, arena, result);
  detail::rank(result.grasps, result.higher_is_better);
  if (robot && !robot_in_loop) filter_by_robot(*robot, options, arena, result);
  if (options.max_grasps > 0 && result.grasps.size() > options.max_grasps) result.grasps.resize(options.max_grasps);
  if (options.refine.enabled && !result.grasps.empty()) {
    const std::vector<PlannedGrasp> before = robot ? result.grasps : std::vector<PlannedGrasp>{};
    refine_best(evaluator, prepared->setup, *ids.metric, options, arena, result);
    if (robot) recheck_refined_by_robot(*robot, before, result);
  }
  result.stats.planning_seconds = seconds_since(start);
  measure_surface_deviation(object, result);
  return result;
}

PlanResult plan(std::shared_ptr<const geometry::GraspObject> object, const GripperDescription& gripper,
                const Environment& environment, const PlanOptions& options) {
  const Planner planner(std::move(object), gripper, environment);
  return planner.plan(options);
}

}  // namespace inertigrasp::planner
