// NLopt refinement of a grasp's frame (refinement.hpp). NLopt's C API
// (nlopt.h): the optimiser works on u in [-1, 1]^4, x = u * range, so one
// tolerance and one initial step suit all four parameters.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/refinement.hpp>

#include <nlopt.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <exception>
#include <memory>

namespace inertigrasp::planner {

const char* to_string(RefineMethod method) {
  switch (method) {
    case RefineMethod::Cobyla: return "cobyla";
    case RefineMethod::Bobyqa: return "bobyqa";
    case RefineMethod::Sbplx: return "sbplx";
  }
  return "?";
}

RefineMethod parse_refine_method(std::string_view name) {
  for (RefineMethod m : {RefineMethod::Cobyla, RefineMethod::Bobyqa, RefineMethod::Sbplx})
    if (name == to_string(m)) return m;
  throw InputError("refinement method '" + std::string(name) + "' (accepted: cobyla, bobyqa, sbplx)");
}

void validate(const RefineOptions& o) {
  auto fail = [](const std::string& what) { throw InputError("refinement: " + what); };
  if (o.max_evaluations < 1 || o.max_evaluations > 100000)
    fail("max_evaluations = " + std::to_string(o.max_evaluations) + " (accepted: 1..100000)");
  if (o.grasps < 1) fail("grasps = 0 (accepted: >= 1)");
  if (!std::isfinite(o.offset_range) || o.offset_range < 0.0 || o.offset_range > 1.0)
    fail("offset_range = " + std::to_string(o.offset_range) + " (accepted: [0, 1], a fraction of the diagonal)");
  for (const auto& [name, value] : {std::pair{"tilt_range", o.tilt_range}, std::pair{"roll_range", o.roll_range}})
    if (!std::isfinite(value) || value <= 0.0 || value > std::numbers::pi)
      fail(std::string(name) + " = " + std::to_string(value) + " (accepted: (0, pi] radians)");
  if (!std::isfinite(o.relative_tolerance) || o.relative_tolerance <= 0.0 || o.relative_tolerance >= 1.0)
    fail("relative_tolerance = " + std::to_string(o.relative_tolerance) + " (accepted: (0, 1))");
}

namespace {

nlopt_algorithm algorithm(RefineMethod method) {
  switch (method) {
    case RefineMethod::Cobyla: return NLOPT_LN_COBYLA;
    case RefineMethod::Bobyqa: return NLOPT_LN_BOBYQA;
    case RefineMethod::Sbplx: return NLOPT_LN_SBPLX;
  }
  return NLOPT_LN_COBYLA;
}

std::string stop_reason(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "stopval reached";
    case NLOPT_FTOL_REACHED: return "ftol reached";
    case NLOPT_XTOL_REACHED: return "xtol reached";
    case NLOPT_MAXEVAL_REACHED: return "maxeval reached";
    case NLOPT_MAXTIME_REACHED: return "maxtime reached";
    case NLOPT_FAILURE: return "failure";
    case NLOPT_INVALID_ARGS: return "invalid arguments";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_ROUNDOFF_LIMITED: return "roundoff limited";
    case NLOPT_FORCED_STOP: return "forced stop";
    default: return "nlopt code " + std::to_string(static_cast<int>(r));
  }
}

struct NloptDeleter {
  void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
};

/// State shared with NLopt's callback.
struct Search {
  const GenerationSetup* setup;
  const PlacementFrame* start_frame;
  const Grasp* start;
  const GraspScorer* score;
  std::array<double, 4> range{};
  double sign = 1.0;        ///< +1: higher is better, -1: lower is better
  double penalty = 0.0;     ///< objective of an infeasible trial
  double best_objective = 0.0;
  std::optional<Grasp> best;
  RefineParameters best_x;
  int evaluations = 0, infeasible = 0;
  std::exception_ptr error;
  nlopt_opt opt = nullptr;

  double evaluate(const double* u) {
    ++evaluations;
    const RefineParameters x{u[0] * range[0], u[1] * range[1], u[2] * range[2], u[3] * range[3]};
    Candidate candidate = place_fingertips(*setup, perturbed_frame(*start_frame, x), start->origin);
    std::optional<double> value;
    if (candidate.grasp) value = (*score)(*candidate.grasp);
    if (!value || !std::isfinite(*value)) {
      ++infeasible;
      return penalty;
    }
    const double objective = sign * *value;
    // Strictly better only: the start is kept on ties.
    if (objective > best_objective) {
      best_objective = objective;
      best = std::move(candidate.grasp);
      best_x = x;
    }
    return objective;
  }
};

double objective_callback(unsigned n, const double* u, double* gradient, void* data) {
  (void)n;
  (void)gradient;  // derivative-free algorithms only: never requested
  auto* search = static_cast<Search*>(data);
  try {
    return search->evaluate(u);
  } catch (...) {
    // Exceptions must not unwind through NLopt's C code.
    search->error = std::current_exception();
    nlopt_force_stop(search->opt);
    return search->penalty;
  }
}

}  // namespace

PlacementFrame refinement_start_frame(const GenerationSetup& setup, const Grasp& grasp, bool* generator_frame) {
  const GraspOrigin& o = grasp.origin;
  const Eigen::Vector3d Z_G = grasp.X_OG.linear().col(2);
  if (o.generator == "inertia" && o.axis >= 0 && o.axis <= 2 && setup.object().has_mass_properties()) {
    // inertia_generator.cpp: Z0 = s a_k, X0 = a_{k+1}, R = R0 Rz Rx Ry,
    // origin = CM + offset a_k. The sign s is not stored; the placement keeps
    // the frame's Z as Z_G, so it is the one whose Z matches.
    const geometry::MassProperties& mass = setup.object().mass();
    const Eigen::Vector3d a = mass.principal.axes.col(o.axis);
    const Eigen::Vector3d X0 = mass.principal.axes.col((o.axis + 1) % 3);
    const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(o.roll, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(o.tilt_x, Eigen::Vector3d::UnitX()) *
                                  Eigen::AngleAxisd(o.tilt_y, Eigen::Vector3d::UnitY()))
                                     .toRotationMatrix();
    for (double s : {1.0, -1.0}) {
      const Eigen::Vector3d Z0 = s * a;
      Eigen::Matrix3d R0;
      R0 << X0, Z0.cross(X0), Z0;
      const Eigen::Matrix3d R = R0 * tilt;
      if (R.col(2).dot(Z_G) > 1.0 - 1e-9) {
        if (generator_frame) *generator_frame = true;
        return PlacementFrame{mass.center_of_mass + o.offset * a, R};
      }
    }
  }
  if (generator_frame) *generator_frame = false;
  PlacementFrame frame;
  frame.origin = grasp.X_OG.translation();
  const Eigen::Vector3d X = -grasp.X_OG.linear().col(0);
  frame.axes.col(0) = X;
  frame.axes.col(1) = Z_G.cross(X);
  frame.axes.col(2) = Z_G;
  return frame;
}

PlacementFrame perturbed_frame(const PlacementFrame& start, const RefineParameters& x) {
  PlacementFrame frame;
  frame.origin = start.origin + x.offset * start.axes.col(2);
  frame.axes = start.axes * (Eigen::AngleAxisd(x.roll, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(x.tilt_x, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(x.tilt_y, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  return frame;
}

RefinedGrasp refine_grasp(const GenerationSetup& setup, const Grasp& start, double start_quality,
                          bool higher_is_better, const GraspScorer& score, const RefineOptions& options) {
  validate(options);
  if (!std::isfinite(start_quality))
    throw InputError("refinement: start quality " + std::to_string(start_quality) + " (accepted: finite)");
  if (!score) throw InputError("refinement: no scoring function");
  const auto clock_start = std::chrono::steady_clock::now();

  RefinedGrasp result{start, {}};
  RefinementReport& report = result.report;
  report.method = options.method;
  report.quality_before = report.quality_after = start_quality;

  bool generator_frame = false;
  const PlacementFrame frame = refinement_start_frame(setup, start, &generator_frame);
  report.generator_frame = generator_frame;

  Search search;
  search.setup = &setup;
  search.start_frame = &frame;
  search.start = &start;
  search.score = &score;
  search.range = {options.offset_range * setup.scale(), options.tilt_range, options.tilt_range, options.roll_range};
  search.sign = higher_is_better ? 1.0 : -1.0;
  search.best_objective = search.sign * start_quality;
  search.penalty = search.best_objective - (1.0 + std::abs(search.best_objective));

  // A zero offset range fixes that parameter (NLopt accepts equal bounds).
  std::array<double, 4> lower{-1, -1, -1, -1}, upper{1, 1, 1, 1}, step{0.25, 0.25, 0.25, 0.25};
  if (search.range[0] == 0.0) lower[0] = upper[0] = 0.0;

  const std::unique_ptr<std::remove_pointer_t<nlopt_opt>, NloptDeleter> opt(nlopt_create(algorithm(options.method), 4));
  if (!opt) throw std::runtime_error("refinement: nlopt_create failed");
  search.opt = opt.get();
  nlopt_set_max_objective(opt.get(), objective_callback, &search);
  nlopt_set_lower_bounds(opt.get(), lower.data());
  nlopt_set_upper_bounds(opt.get(), upper.data());
  nlopt_set_initial_step(opt.get(), step.data());
  nlopt_set_maxeval(opt.get(), options.max_evaluations);
  nlopt_set_xtol_abs1(opt.get(), options.relative_tolerance);
  std::array<double, 4> u{0, 0, 0, 0};
  double value = 0.0;
  const nlopt_result code = nlopt_optimize(opt.get(), u.data(), &value);
  if (search.error) std::rethrow_exception(search.error);
  report.stop_reason = stop_reason(code);
  report.evaluations = search.evaluations;
  report.infeasible = search.infeasible;

  if (search.best) {
    result.grasp = std::move(*search.best);
    report.quality_after = search.sign * search.best_objective;
    report.improved = true;
    report.best = search.best_x;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return result;
}

}  // namespace inertigrasp::planner
