#include <inertigrasp/closure/force_closure.hpp>
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/plan.hpp>
#include <inertigrasp/planner/reachability.hpp>
#include <inertigrasp/quality/object_context.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

#include "collision_internal.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <string_view>

namespace inertigrasp::planner {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Candidates evaluated between two merges: the first chunk is small and
/// each next one twice as large up to kChunk, so a stop_when_found run that
/// ends early wastes little work (a fixed 256 made the Table I workload
/// evaluate 256 candidates where it needed 9), while long runs keep both
/// cores busy with large chunks. The
/// chunking does not change the result: candidates merge in index order.
constexpr std::uint64_t kFirstChunk = 16;
constexpr std::uint64_t kChunk = 256;
constexpr std::uint64_t kDefaultRandomBudget = 2000;

/// The seed paper's proposed third criterion (its conclusion): the distance
/// from the gripper body to the obstacles and the table. It needs the
/// gripper's pose, which the contact-based metric registry does not see, so
/// the planner computes it (CollisionWorld::clearance) as a report metric.
constexpr std::string_view kClearance = "clearance";

using Stage = CandidateStage;

/// What happened to one candidate: how far it got and what it cost.
struct Outcome {
  Stage stage = Stage::Generation;
  std::string_view failure;  ///< generation failure reason
  std::optional<PlannedGrasp> grasp;
  double generate = 0, reachability = 0, collision = 0, closure = 0, quality = 0;
  /// Filled only with PlanOptions::record_candidates.
  std::optional<CandidateRecord> record;
};

template <typename Registry>
std::string known_ids(const Registry& registry) {
  std::string known;
  for (const auto* member : registry) known += (known.empty() ? "" : ", ") + std::string(member->id());
  return known;
}

/// The test the seed paper uses where it applies (three hard fingers), the
/// LP test (any contact count and model) elsewhere.
std::string default_closure(const GripperDescription& gripper) {
  return gripper.fingertips() == 3 && gripper.contact_model == wrench::ContactModel::HardFinger ? "li-geometric"
                                                                                               : "lp-margin";
}

/// Would CollisionWorld::check accept these options for this gripper's body
/// (its check_options)? The early link test runs only then, so that bad
/// options still throw from check() as before.
bool collision_options_usable(const GripperDescription& gripper, const CollisionOptions& o) {
  return std::isfinite(o.fingertip_tolerance) && o.fingertip_tolerance >= 0.0 &&
         o.fingertip_tolerance < gripper.fingertip_radius && std::isfinite(o.cover_excess) && o.cover_excess > 0.0;
}

}  // namespace

const char* to_string(CandidateStage stage) {
  switch (stage) {
    case CandidateStage::Generation: return "generation";
    case CandidateStage::Reachability: return "reachability";
    case CandidateStage::Collision: return "collision";
    case CandidateStage::Closure: return "closure";
    case CandidateStage::Quality: return "quality";
    case CandidateStage::Accepted: return "accepted";
  }
  return "unknown";
}

namespace {

/// Per-object preprocessing that plan() needs and that depends only on the
/// object, the gripper and a few options: rho, the quality ObjectContext
/// (the object-wrench-space moment) and the GenerationSetup, O(F) each
/// (on a large mesh more than a whole Table I workload). Planner keeps the one for the last options, so repeated plans
/// do not redo it (the results are the same: it is a pure function of these
/// inputs).
struct Prepared {
  Prepared(const geometry::GraspObject& object, const GripperDescription& gripper, const PlanOptions& options)
      : cone(options.cone),
        rho_policy(options.rho_policy),
        rho(options.rho),
        conventions(make_conventions(object, options)),
        context(quality::make_object_context(object, conventions)),
        setup(object, gripper, options.generation) {}

  static wrench::WrenchConventions make_conventions(const geometry::GraspObject& object, const PlanOptions& options) {
    const geometry::MassProperties& mass = object.mass();
    wrench::WrenchConventions conventions;
    conventions.cone = options.cone;
    conventions.reference_point = mass.center_of_mass;
    conventions.rho = options.rho ? wrench::given_torque_scale(*options.rho)
                                  : wrench::torque_scale(options.rho_policy, object.mesh(), mass.center_of_mass,
                                                         mass.inertia, mass.mass);
    return conventions;
  }

  /// Built from the same inputs? Every field of GeneratorOptions counts (the
  /// static_assert trips when one is added, so this list is updated too).
  [[nodiscard]] bool matches(const PlanOptions& o) const {
    // (early_link_rejection is not compared: it changes plan()'s hook, not the setup.)
    static_assert(sizeof(GeneratorOptions) == 88, "a GeneratorOptions field was added: compare it here");
    const GeneratorOptions& a = setup.options();
    const GeneratorOptions& b = o.generation;
    return cone.edges == o.cone.edges && cone.approximation == o.cone.approximation && rho_policy == o.rho_policy &&
           rho == o.rho && a.seed == b.seed && a.mu == b.mu && a.tilt_step == b.tilt_step &&
           a.tilt_steps == b.tilt_steps && a.roll_steps == b.roll_steps && a.offset_steps == b.offset_steps &&
           a.offset_step == b.offset_step && a.both_z_signs == b.both_z_signs &&
           a.interior_attempts == b.interior_attempts && a.approach_cone_half_angle == b.approach_cone_half_angle &&
           a.touch_tolerance == b.touch_tolerance;
  }

  wrench::ConeOptions cone;
  wrench::TorqueScalePolicy rho_policy;
  std::optional<double> rho;
  wrench::WrenchConventions conventions;
  quality::ObjectContext context;
  GenerationSetup setup;
};

}  // namespace

struct Planner::Impl {
  std::shared_ptr<const geometry::GraspObject> object;
  GripperDescription gripper;
  Environment environment;
  std::unique_ptr<CollisionWorld> world;
  double setup_seconds = 0.0;
  mutable std::mutex prepared_mutex;
  mutable std::shared_ptr<const Prepared> prepared;  ///< for the last options (Prepared)

  [[nodiscard]] std::shared_ptr<const Prepared> prepare(const PlanOptions& options) const {
    const std::lock_guard<std::mutex> lock(prepared_mutex);
    if (!prepared || !prepared->matches(options)) prepared = std::make_shared<const Prepared>(*object, gripper, options);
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

  const GraspGenerator* generator = find_grasp_generator(options.generator);
  if (!generator)
    throw InputError("unknown generator '" + options.generator +
                     "' (known: " + known_ids(grasp_generators()) + ")");
  if (!generator->supports(gripper.kind))
    throw InputError("generator '" + options.generator + "' does not support the " + to_string(gripper.kind) +
                     " gripper");
  wrench::validate(options.cone);
  if (options.threads < 0) throw InputError("threads = " + std::to_string(options.threads) + " (accepted: >= 0)");
  if (options.refine.enabled) validate(options.refine);

  PlanResult result;
  result.generator = options.generator;
  result.closure = options.closure.empty() ? default_closure(gripper) : options.closure;
  result.metric = options.metric;
  const closure::ForceClosureTest* closure_test = closure::find_force_closure_test(result.closure);
  if (!closure_test)
    throw InputError("unknown force-closure test '" + result.closure +
                     "' (known: " + known_ids(closure::force_closure_tests()) + ")");
  const quality::QualityMetric* metric = quality::find_quality_metric(options.metric);
  if (!metric)
    throw InputError("unknown metric '" + options.metric + "' (known: " + known_ids(quality::quality_metrics()) +
                     ")");
  std::vector<const quality::QualityMetric*> report_metrics;
  bool report_clearance = false;
  for (const std::string& id : options.report_metrics) {
    if (id == kClearance) {
      report_clearance = true;
      continue;
    }
    const quality::QualityMetric* m = quality::find_quality_metric(id);
    if (!m)
      throw InputError("unknown metric '" + id + "' (known: " + known_ids(quality::quality_metrics()) +
                       ", and the planner's " + std::string(kClearance) + ")");
    report_metrics.push_back(m);
  }
  result.higher_is_better = metric->direction() == quality::Direction::HigherIsBetter;

  const std::shared_ptr<const Prepared> prepared = impl_->prepare(options);
  result.conventions = prepared->conventions;
  const quality::ObjectContext& context = prepared->context;
  const quality::QualityOptions quality_options{result.conventions, &context};
  closure::ClosureOptions closure_options;
  closure_options.conventions = result.conventions;

  const GenerationSetup& setup = prepared->setup;
  const std::optional<std::uint64_t> sequence = generator->size(object, gripper, options.generation);
  std::uint64_t budget = options.budget;
  if (budget == 0) budget = sequence.value_or(kDefaultRandomBudget);
  if (sequence) budget = std::min(budget, *sequence);

  const Environment& environment = impl_->environment;
  const CollisionWorld& world = *impl_->world;
  // The report metrics of an accepted grasp; returns their seconds.
  auto add_report_metrics = [&](PlannedGrasp& planned) {
    double seconds = 0.0;
    for (const quality::QualityMetric* m : report_metrics) {
      const quality::QualityResult r = m->evaluate(planned.grasp.contacts, quality_options);
      seconds += r.seconds;
      if (r.decided()) planned.metrics.emplace(std::string(m->id()), r.value);
    }
    if (report_clearance) {
      const auto clearance_start = Clock::now();
      const double distance = world.clearance(gripper, planned.grasp).distance;
      seconds += seconds_since(clearance_start);
      if (std::isfinite(distance)) planned.metrics.emplace(std::string(kClearance), distance);
    }
    return seconds;
  };

  // Early rejection (GeneratorOptions::early_link_rejection, on by
  // default; generator.hpp, EarlyReject): a finger's link is the
  // capsule from its fingertip centre along +Z_G (gripper_body.cpp), known
  // as soon as the generator has placed that centre. When it hits the
  // object, check() below would reject the finished candidate too (it
  // rejects when any part hits), so the generator stops there: on the horse
  // most collision rejections are the first finger's link, found before the
  // costly arc search for the second contact. The grasps found are the
  // same; a candidate whose generation would have failed after that finger
  // is counted as a collision rejection instead. Only where the verdict would
  // certainly be "collision": reachability runs first and its table test
  // depends on the whole body, so not with a table; a Z_G outside the
  // approach cone is left to reachability; the FCL backends build the
  // object's model inside the world, so only EmbreeSpheres.
  EarlyReject early;
  if (options.generation.early_link_rejection && !environment.table_height &&
      options.collision.backend == CollisionBackend::EmbreeSpheres &&
      collision_options_usable(gripper, options.collision)) {
    early = [&](std::size_t, const Eigen::Vector3d& center, const Eigen::Vector3d& z_G) {
      if (!center.allFinite() || !z_G.allFinite()) return EarlyVerdict::None;
      if (environment.approach_cone) {
        Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
        X_OG.linear().col(2) = z_G;
        if (!within_approach_cone(X_OG, environment)) return EarlyVerdict::None;
      }
      // The same capsule as gripper_body() builds, to the bit.
      const Capsule link{center, center + gripper.finger_length * z_G, gripper.finger_radius};
      return detail::link_hits_object(object, link, options.collision).value_or(false) ? EarlyVerdict::Collision
                                                                                       : EarlyVerdict::None;
    };
  }

  // The candidate log (record_candidates): filled where the outcome is
  // decided, so that the normal path pays one branch per candidate.
  const bool record = options.record_candidates;
  const bool record_grasps = record && options.record_candidate_grasps;
  auto evaluate = [&](std::uint64_t k) {
    Outcome out;
    if (record) {
      out.record.emplace();
      out.record->index = k;
    }
    auto stage_start = Clock::now();
    Candidate candidate = generator->generate(setup, k, early);
    out.generate = seconds_since(stage_start);
    if (candidate.early == EarlyVerdict::Collision) {
      out.stage = Stage::Collision;
      if (record) out.record->origin = *candidate.early_origin;
      return out;
    }
    if (!candidate.grasp) {
      out.failure = candidate.failure;
      if (record) out.record->reason = std::string(candidate.failure);
      return out;
    }
    Grasp& grasp = *candidate.grasp;
    if (record) out.record->origin = grasp.origin;

    out.stage = Stage::Reachability;
    stage_start = Clock::now();
    const GripperBody body = gripper_body(gripper, grasp);
    const bool reachable = check_reachability(body, grasp.X_OG, environment).reachable();
    out.reachability = seconds_since(stage_start);
    if (!reachable) return out;

    out.stage = Stage::Collision;
    stage_start = Clock::now();
    const bool free = world.check(body, options.collision).collision_free();
    out.collision = seconds_since(stage_start);
    if (!free) return out;

    out.stage = Stage::Closure;
    if (record_grasps) out.record->grasp = grasp;
    const closure::ClosureResult closed = closure_test->test(grasp.contacts, closure_options);
    out.closure = closed.seconds;
    if (closed.status != closure::ClosureStatus::Decided || !closed.force_closure) {
      if (record) out.record->reason = closed.reason.empty() ? to_string(closed.status) : closed.reason;
      return out;
    }

    out.stage = Stage::Quality;
    const quality::QualityResult score = metric->evaluate(grasp.contacts, quality_options);
    out.quality = score.seconds;
    if (!score.decided()) {
      if (record) out.record->reason = score.reason.empty() ? to_string(score.status) : score.reason;
      return out;
    }
    if (record) out.record->score = score.value;

    out.stage = Stage::Accepted;
    PlannedGrasp planned;
    planned.candidate = k;
    planned.score = score.value;
    planned.metrics.emplace(std::string(metric->id()), score.value);
    planned.closure.emplace(result.closure, true);
    planned.grasp = std::move(grasp);
    out.quality += add_report_metrics(planned);
    out.grasp = std::move(planned);
    return out;
  };

  PlanStats& stats = result.stats;
  stats.setup_seconds = impl_->setup_seconds;
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  std::vector<Outcome> outcomes;
  bool done = false;
  // A stop_when_found run needs not evaluate a chunk much longer than the
  // yield so far predicts it still needs (x 1.25): the doubling alone made
  // the horse's Table I workload evaluate 240 candidates for 155.
  const std::uint64_t smallest_chunk =
      std::min<std::uint64_t>(kChunk, std::max(4, 2 * arena.max_concurrency()));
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
  std::uint64_t chunk = kFirstChunk;
  for (std::uint64_t begin = 0; begin < budget && !done; begin += chunk, chunk = next_chunk(chunk)) {
    const std::uint64_t end = std::min(budget, begin + chunk);
    outcomes.assign(end - begin, Outcome{});
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::uint64_t>(begin, end), [&](const auto& range) {
        for (std::uint64_t k = range.begin(); k != range.end(); ++k) outcomes[k - begin] = evaluate(k);
      });
    });
    // Merge in candidate order, so that counts, the first grasp and an early
    // stop do not depend on how the threads interleaved.
    for (Outcome& out : outcomes) {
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
        case Stage::Accepted:
          ++stats.force_closure_grasps;
          if (!stats.first_force_closure_candidate) stats.first_force_closure_candidate = out.grasp->candidate;
          result.grasps.push_back(std::move(*out.grasp));
          break;
      }
      if (out.record) {
        out.record->stage = out.stage;
        result.candidates.push_back(std::move(*out.record));
      }
      if (options.stop_when_found && options.max_grasps > 0 && result.grasps.size() >= options.max_grasps) {
        done = true;
        break;
      }
    }
    if (options.progress) options.progress(stats.candidates, budget);
  }

  const bool higher = result.higher_is_better;
  std::stable_sort(result.grasps.begin(), result.grasps.end(), [higher](const PlannedGrasp& a, const PlannedGrasp& b) {
    if (a.score != b.score) return higher ? a.score > b.score : a.score < b.score;
    return a.candidate < b.candidate;
  });
  if (options.max_grasps > 0 && result.grasps.size() > options.max_grasps) result.grasps.resize(options.max_grasps);

  // Refinement (refinement.hpp) of the best grasps, each independent of the
  // others, so the parallel loop gives the same grasps for any thread count.
  if (options.refine.enabled && !result.grasps.empty()) {
    const auto refine_start = Clock::now();
    const std::size_t count = std::min(options.refine.grasps, result.grasps.size());
    const GraspScorer scorer = [&](const Grasp& g) -> std::optional<double> {
      const GripperBody body = gripper_body(gripper, g);
      if (!check_reachability(body, g.X_OG, environment).reachable()) return std::nullopt;
      if (!world.check(body, options.collision).collision_free()) return std::nullopt;
      const closure::ClosureResult closed = closure_test->test(g.contacts, closure_options);
      if (closed.status != closure::ClosureStatus::Decided || !closed.force_closure) return std::nullopt;
      const quality::QualityResult q = metric->evaluate(g.contacts, quality_options);
      if (!q.decided()) return std::nullopt;
      return q.value;
    };
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) {
        PlannedGrasp& planned = result.grasps[i];
        RefinedGrasp refined = refine_grasp(setup, planned.grasp, planned.score, higher, scorer, options.refine);
        if (refined.report.improved) {
          planned.grasp = std::move(refined.grasp);
          planned.score = refined.report.quality_after;
          planned.metrics.clear();
          planned.metrics.emplace(std::string(metric->id()), planned.score);
          (void)add_report_metrics(planned);
        }
        planned.refinement = std::move(refined.report);
      });
    });
    for (std::size_t i = 0; i < count; ++i) stats.refine_evaluations += result.grasps[i].refinement->evaluations;
    std::stable_sort(result.grasps.begin(), result.grasps.end(),
                     [higher](const PlannedGrasp& a, const PlannedGrasp& b) {
                       if (a.score != b.score) return higher ? a.score > b.score : a.score < b.score;
                       return a.candidate < b.candidate;
                     });
    stats.refine_seconds = seconds_since(refine_start);
  }
  stats.planning_seconds = seconds_since(start);

  const auto verify_start = Clock::now();
  for (PlannedGrasp& planned : result.grasps)
    for (const wrench::Contact& c : planned.grasp.contacts)
      planned.surface_deviation = std::max(planned.surface_deviation, object.reference_distance(c.position));
  stats.verification_seconds = seconds_since(verify_start);
  return result;
}

PlanResult plan(std::shared_ptr<const geometry::GraspObject> object, const GripperDescription& gripper,
                const Environment& environment, const PlanOptions& options) {
  const Planner planner(std::move(object), gripper, environment);
  return planner.plan(options);
}

}  // namespace inertigrasp::planner
