// Bindings of inertigrasp::planner: grippers (built-in names or JSON files),
// environments (obstacles, table, approach cone), every PlanOptions field,
// and the planner itself (seed paper, section III.1: generation, filters,
// ranking), with results as numpy arrays.
//
// The GIL is released while a Planner is built (collision world) and while
// plan() runs. The planner calls its progress hook from the calling thread
// between chunks of candidates (16, then doubling up to 256); the hook
// reacquires the GIL, calls the Python `progress(done, total)` callable and
// checks PyErr_CheckSignals(), so Ctrl-C (or an exception raised by the
// callable) cancels the plan at the next chunk boundary by unwinding through
// plan() (nothing is left behind: the result is discarded). The refinement
// step after ranking has no hook and cannot be interrupted.
//
// Zero-copy: PlanResult.poses (N x 4 x 4), .scores (N,) and .candidates (N,)
// are read-only strided views into the C++ std::vector<PlannedGrasp> (each
// pose is the column-major Eigen matrix, read transposed through the
// strides, so it is not C-contiguous); their base is the PlanResult.
// Contacts, normals, fingertip centres, mu and the metric / closure dicts
// are copied into new arrays on each access: they live in per-grasp heap
// vectors and std::maps with no common stride.
#include "bindings.hpp"

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/planner/environment.hpp>
#include <inertigrasp/planner/generator_options_json.hpp>
#include <inertigrasp/planner/gripper.hpp>
#include <inertigrasp/planner/plan.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <set>

namespace inertigrasp::python {

using namespace planner;

GripperDescription gripper_from(const py::object& gripper) {
  if (py::isinstance<py::str>(gripper)) return gripper_by_name_or_file(gripper.cast<std::string>());
  if (py::hasattr(gripper, "__fspath__")) return gripper_by_name_or_file(py::str(gripper).cast<std::string>());
  return cast_argument<GripperDescription>(gripper, "gripper");
}

std::shared_ptr<const geometry::GraspObject> object_from(const py::object& object) {
  if (!py::isinstance<geometry::GraspObject>(object)) check_argument_type<geometry::GraspObject>(object, "object");
  return object.cast<std::shared_ptr<geometry::GraspObject>>();
}

namespace {

Environment environment_from(const py::object& environment) {
  return environment.is_none() ? Environment{} : cast_argument<Environment>(environment, "environment");
}

/// Runs the plan with the GIL released; see the header comment for the hook.
std::shared_ptr<PlanResult> run_plan(const Planner& planner, PlanOptions options, const py::object& progress) {
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("progress: a callable (done, total) expected");
  const py::object* callback = &progress;  // lives on this frame; not copied without the GIL
  options.progress = [callback](std::uint64_t done, std::uint64_t total) {
    py::gil_scoped_acquire gil;
    if (!callback->is_none()) (*callback)(done, total);
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
  py::gil_scoped_release release;
  return std::make_shared<PlanResult>(planner.plan(options));
}

std::size_t contacts_per_grasp(const PlanResult& r) {
  if (r.grasps.empty()) return 0;
  const std::size_t k = r.grasps.front().grasp.contacts.size();
  for (const PlannedGrasp& g : r.grasps)
    if (g.grasp.contacts.size() != k) throw std::runtime_error("grasps with different contact counts in one plan");
  return k;
}

/// N x k x 3 copy of a per-contact vector (positions, normals, centres).
template <class Get>
py::array per_contact_vectors(const PlanResult& r, Get get) {
  const std::size_t n = r.grasps.size(), k = contacts_per_grasp(r);
  py::array_t<double> out({n, k, std::size_t{3}});
  auto w = out.mutable_unchecked<3>();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < k; ++j) {
      const Eigen::Vector3d v = get(r.grasps[i].grasp, j);
      for (int c = 0; c < 3; ++c) w(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j), c) = v[c];
    }
  return out;
}

}  // namespace

void bind_planner(py::module_& m) {
  bind_enum<GripperKind>(m, "GripperKind", "Gripper kinds (gripper.hpp).",
                         {{"two-finger-three-contact", GripperKind::TwoFingerThreeContact},
                          {"parallel-jaw", GripperKind::ParallelJaw},
                          {"three-finger", GripperKind::ThreeFinger}});
  bind_enum<RefineMethod>(m, "RefineMethod", "NLopt local derivative-free algorithms.",
                          {{"cobyla", RefineMethod::Cobyla}, {"bobyqa", RefineMethod::Bobyqa},
                           {"sbplx", RefineMethod::Sbplx}});
  bind_enum<CollisionBackend>(m, "CollisionBackend", "Collision-check backends (collision.hpp).",
                              {{"fcl", CollisionBackend::Fcl},
                               {"embree-spheres", CollisionBackend::EmbreeSpheres},
                               {"hybrid", CollisionBackend::Hybrid}});

  OptionsClass<GripperDescription>(m, "GripperDescription",
                                   "Fingertip geometry and collision body of a gripper (gripper.hpp; metres). "
                                   "Get one with gripper(name_or_file).")
      .field("name", &GripperDescription::name, "Name (built-in name or the file stem).")
      .field("kind", &GripperDescription::kind, "GripperKind or its name.")
      .field("fingertip_radius", &GripperDescription::fingertip_radius, "R_f of the spherical fingertips.")
      .field("finger_spacing", &GripperDescription::finger_spacing, "R: double finger's tip distance.")
      .field("min_opening", &GripperDescription::min_opening, "Min distance between opposing fingertip centres.")
      .field("max_opening", &GripperDescription::max_opening, "Max distance between opposing fingertip centres.")
      .field("finger_length", &GripperDescription::finger_length, "Fingertip centre to the palm, along +Z_G.")
      .field("finger_radius", &GripperDescription::finger_radius, "Finger link capsules.")
      .field("palm_size", &GripperDescription::palm_size, "Palm box extents along X_G, Y_G, Z_G.")
      .field("contact_model", &GripperDescription::contact_model, "ContactModel or its name.")
      .field("torsional_mu", &GripperDescription::torsional_mu, "Soft-finger coefficient (a length).")
      .field("mu", &GripperDescription::mu, "Coulomb coefficient of the fingertips.")
      .field("description", &GripperDescription::description, "Free text for reports.")
      .done()
      .def_property_readonly("fingertips", &GripperDescription::fingertips, "Number of fingertips (contacts).")
      .def("validate", [](const GripperDescription& g) { validate(g); }, "InputError unless usable.")
      .def("to_json", [](const GripperDescription& g) { return to_json(g); }, "The JSON text of gripper.hpp.")
      .def("save", [](const GripperDescription& g, const std::string& file) { save_gripper(g, file); },
           py::arg("file"), "Writes the JSON description to a file.")
      .def(py::self == py::self);
  m.def("builtin_gripper_names", &builtin_gripper_names, "Names of the built-in grippers.");
  m.def(
      "gripper", [](const py::object& name_or_file) { return gripper_from(name_or_file); },
      py::arg("name_or_file"),
      "A built-in gripper by name (see builtin_gripper_names()) or a gripper JSON file; InputError otherwise.");
  m.def(
      "parse_gripper_json",
      [](const std::string& text, const std::string& source, const std::string& default_name) {
        return parse_gripper_json(text, source, default_name);
      },
      py::arg("text"), py::arg("source") = "<string>", py::arg("default_name") = "gripper",
      "A gripper from JSON text (format of gripper.hpp); InputError naming the key.");

  py::class_<Obstacle>(m, "Obstacle",
                       "An obstacle mesh in its own frame B, placed in the object frame by X_OB (4 x 4, rigid).")
      .def(py::init([](const py::object& vertices, const py::object& triangles, const py::object& X_OB,
                       const std::string& name) {
             Obstacle o;
             o.name = name;
             o.mesh = mesh_from_arrays(vertices, triangles);
             if (!X_OB.is_none()) o.X_OB = pose_from_matrix(X_OB.cast<Eigen::Matrix4d>(), "obstacle '" + name + "'");
             return o;
           }),
           py::arg("vertices"), py::arg("triangles"), py::arg("X_OB") = py::none(), py::arg("name") = "obstacle",
           "From N x 3 vertices and M x 3 triangles (copied) and a pose (default identity).")
      .def_static(
          "from_file",
          [](const std::string& file, const py::object& X_OB, double scale, const py::object& name) {
            Obstacle o;
            o.name = name.is_none() ? file : name.cast<std::string>();
            geometry::ImportOptions options;
            options.scale = scale;
            {
              py::gil_scoped_release release;
              o.mesh = geometry::import_mesh(file, options);
            }
            if (!X_OB.is_none()) o.X_OB = pose_from_matrix(X_OB.cast<Eigen::Matrix4d>(), "obstacle '" + o.name + "'");
            return o;
          },
          py::arg("file"), py::arg("X_OB") = py::none(), py::arg("scale") = 1.0, py::arg("name") = py::none(),
          "Reads a mesh file (as the CLI's --obstacle does: assimp, unrepaired) and places it by X_OB.")
      .def_readwrite("name", &Obstacle::name, "For messages and reports.")
      .def_readwrite("mesh", &Obstacle::mesh, "TriangleMesh in the obstacle's frame.")
      .def_property(
          "X_OB", [](const Obstacle& o) { return matrix_of(o.X_OB); },
          [](Obstacle& o, const Eigen::Matrix4d& X) { o.X_OB = pose_from_matrix(X, "obstacle '" + o.name + "'"); },
          "4 x 4 pose of the obstacle frame in the object frame (copy).")
      .def("__repr__",
           [](const Obstacle& o) {
             return "Obstacle('" + o.name + "', " + std::to_string(o.mesh.num_triangles()) + " triangles)";
           })
      .def(py::pickle(
          [](const Obstacle& o) { return py::make_tuple(o.name, py::cast(o.mesh), matrix_of(o.X_OB)); },
          [](const py::tuple& state) {
            if (state.size() != 3) throw InputError("Obstacle pickle: (name, mesh, X_OB) expected");
            Obstacle o;
            o.name = state[0].cast<std::string>();
            o.mesh = state[1].cast<geometry::TriangleMesh>();
            o.X_OB = pose_from_matrix(state[2].cast<Eigen::Matrix4d>(), "obstacle '" + o.name + "'");
            return o;
          }));
  OptionsClass<ApproachCone>(m, "ApproachCone", "Admissible approach directions -Z_G: axis and half-angle.")
      .field("direction", &ApproachCone::direction, "Axis in the object frame (any non-zero length).")
      .field("half_angle", &ApproachCone::half_angle, "Radians in [0, pi].")
      .done();
  OptionsClass<Environment>(m, "Environment", "Obstacles, table plane z = table_height, approach cone.")
      .field("obstacles", &Environment::obstacles, "List of Obstacle (assign a list; copied).")
      .field("table_height", &Environment::table_height, "None: no table.")
      .field("approach_cone", &Environment::approach_cone, "None: any approach.")
      .done()
      .def("validate", [](const Environment& e) { validate(e); }, "InputError unless usable.");

  // The names of generator_options_json's "center", "directions", "order".
  bind_enum<InertiaCenter>(m, "InertiaCenter", "Where the inertia generator centres its frames (generator.hpp).",
                           {{"center-of-mass", InertiaCenter::CenterOfMass},
                            {"bounding-box", InertiaCenter::BoundingBox}});
  bind_enum<InertiaDirections>(m, "InertiaDirections", "The inertia generator's frame directions (generator.hpp).",
                               {{"principal", InertiaDirections::Principal}, {"random", InertiaDirections::Random}});
  bind_enum<InertiaOrder>(m, "InertiaOrder", "The inertia generator's candidate order (generator.hpp).",
                          {{"central", InertiaOrder::Central}, {"shuffled", InertiaOrder::Shuffled}});
  OptionsClass<InertiaGridOptions>(m, "InertiaGridOptions", "The inertia generator's grid (generator.hpp).")
      .field("tilt_step", &InertiaGridOptions::tilt_step, "Radians between tilts.")
      .field("tilt_steps", &InertiaGridOptions::tilt_steps, "Tilts in [-n, n] about X and Y.")
      .field("roll_steps", &InertiaGridOptions::roll_steps, "Rolls about Z.")
      .field("offset_steps", &InertiaGridOptions::offset_steps, "Shifts in [-n, n] along the axis.")
      .field("offset_step", &InertiaGridOptions::offset_step, "Shift as a fraction of the extent.")
      .field("both_z_signs", &InertiaGridOptions::both_z_signs, "Also -axis as Z.")
      .field("center", &InertiaGridOptions::center, "InertiaCenter or its name (ablation: bounding-box).")
      .field("directions", &InertiaGridOptions::directions, "InertiaDirections or its name (ablation: random).")
      .field("order", &InertiaGridOptions::order, "InertiaOrder or its name (ablation: shuffled).")
      .field("jitter", &InertiaGridOptions::jitter, "Fraction of a step in [0, 1) tilts and offsets move by at random.")
      .done();
  OptionsClass<BorstRandomOptions>(m, "BorstRandomOptions", "borst-random's options (generator.hpp).")
      .field("interior_attempts", &BorstRandomOptions::interior_attempts, "Bounding-box samples for an interior point.")
      .done();
  OptionsClass<SurfaceRandomOptions>(m, "SurfaceRandomOptions", "surface-random's options (generator.hpp).")
      .field("approach_cone_half_angle", &SurfaceRandomOptions::approach_cone_half_angle,
             "Radians; None: atan(mu).")
      .done();
  OptionsClass<GeneratorOptions>(m, "GeneratorOptions",
                                 "Options of the grasp generators (generator.hpp): common fields, and each "
                                 "generator's own under inertia, borst, surface. from_json/to_json: the one JSON "
                                 "form (generator_options_json.hpp).")
      .field("seed", &GeneratorOptions::seed, "Random generators only.")
      .field("mu", &GeneratorOptions::mu, "Contact mu (None: the gripper's).")
      .field("touch_tolerance", &GeneratorOptions::touch_tolerance, "Relative fingertip touch tolerance.")
      .field("early_link_rejection", &GeneratorOptions::early_link_rejection,
             "Stop a candidate once a placed finger's link hits the object (same grasps; "
             "some generation failures count as collisions).")
      .field("inertia", &GeneratorOptions::inertia, "InertiaGridOptions.")
      .field("borst", &GeneratorOptions::borst, "BorstRandomOptions.")
      .field("surface", &GeneratorOptions::surface, "SurfaceRandomOptions.")
      .done()
      .def_static(
          "from_json", [](const std::string& text) { return generator_options_from_json(text, "GeneratorOptions"); },
          py::arg("text"), "GeneratorOptions from their JSON form; InputError naming a bad key or value.")
      .def("to_json", [](const GeneratorOptions& o) { return generator_options_to_json(o); },
           "The JSON form, every key present.");
  OptionsClass<CollisionOptions>(m, "CollisionOptions", "Collision filter options (collision.hpp).")
      .field("fingertip_tolerance", &CollisionOptions::fingertip_tolerance, "Metres, in [0, R_f).")
      .field("first_hit_only", &CollisionOptions::first_hit_only, "Stop at the first collision (False lists every pair).")
      .field("detect_enclosed", &CollisionOptions::detect_enclosed, "Also catch parts wholly inside the object or a closed obstacle.")
      .field("backend", &CollisionOptions::backend, "CollisionBackend or its name.")
      .field("cover_excess", &CollisionOptions::cover_excess, "embree-spheres margin, relative.")
      .done();
  OptionsClass<RefineOptions>(m, "RefineOptions", "NLopt refinement of the best grasps (refinement.hpp).")
      .field("enabled", &RefineOptions::enabled, "Refine the best grasps after ranking.")
      .field("method", &RefineOptions::method, "RefineMethod or 'cobyla' / 'bobyqa' / 'sbplx'.")
      .field("max_evaluations", &RefineOptions::max_evaluations, "Per grasp.")
      .field("grasps", &RefineOptions::grasps, "How many of the best grasps.")
      .field("offset_range", &RefineOptions::offset_range, "Fraction of the bbox diagonal.")
      .field("tilt_range", &RefineOptions::tilt_range, "Radians.")
      .field("roll_range", &RefineOptions::roll_range, "Radians.")
      .field("relative_tolerance", &RefineOptions::relative_tolerance, "Stop when a step changes x by less (relative to the range).")
      .done();
  OptionsClass<PlanOptions>(m, "PlanOptions",
                            "Every option of the planner (plan.hpp). Note max_grasps defaults to 0 (keep all), "
                            "the CLI's --grasps to 10. The progress hook is plan()'s `progress` argument.")
      .field("generator", &PlanOptions::generator, "'inertia', 'borst-random' or 'surface-random'.")
      .field("generation", &PlanOptions::generation, "GeneratorOptions.")
      .field("budget", &PlanOptions::budget, "Candidates at most (0: the generator's default).")
      .field("max_grasps", &PlanOptions::max_grasps, "Grasps kept, best first (0: all).")
      .field("stop_when_found", &PlanOptions::stop_when_found, "Stop at the first max_grasps FC grasps.")
      .field("closure", &PlanOptions::closure, "Force-closure test id ('' : the default for the gripper).")
      .field("metric", &PlanOptions::metric, "Ranking metric id.")
      .field("report_metrics", &PlanOptions::report_metrics,
             "Further metric ids (and 'clearance') reported per grasp (assign a list; copied).")
      .field("cone", &PlanOptions::cone, "ConeOptions.")
      .field("rho_policy", &PlanOptions::rho_policy, "TorqueScalePolicy or its name.")
      .field("rho", &PlanOptions::rho, "A given torque scale (metres) instead of the policy, or None.")
      .field("collision", &PlanOptions::collision, "CollisionOptions.")
      .field("refine", &PlanOptions::refine, "RefineOptions.")
      .field("threads", &PlanOptions::threads, "0: all hardware threads (results do not depend on it).")
      .field("record_candidates", &PlanOptions::record_candidates,
             "Keep a per-candidate log (PlanResult.candidate_log).")
      .field("record_candidate_grasps", &PlanOptions::record_candidate_grasps,
             "With record_candidates: also keep the grasps that reached the closure stage.")
      .done();

  RecordClass<GraspOrigin>(m, "GraspOrigin", "How a generator produced a grasp (enough to regenerate it).")
      .field("generator", &GraspOrigin::generator, "Generator id.")
      .field("sample", &GraspOrigin::sample, "Index of the candidate in the sequence.")
      .field("axis", &GraspOrigin::axis, "Principal axis used as Z_G (inertia), else -1.")
      .field("tilt_x", &GraspOrigin::tilt_x, "Radians.")
      .field("tilt_y", &GraspOrigin::tilt_y, "Radians.")
      .field("roll", &GraspOrigin::roll, "Radians.")
      .field("offset", &GraspOrigin::offset, "Metres along the axis from the CM.")
      .done();
  RecordClass<Grasp>(m, "Grasp", "Contacts on the surface and the grasp frame (grasp.hpp), object frame, metres.")
      .property("X_OG", [](const Grasp& g) { return matrix_of(g.X_OG); }, "4 x 4 pose of the grasp frame (copy).")
      .field("contacts", &Grasp::contacts, "List of Contact (inward normals).")
      .field("fingertip_centers", &Grasp::fingertip_centers, "List of 3-vectors.")
      .field("origin", &Grasp::origin, "GraspOrigin.")
      .done();
  RecordClass<RefineParameters>(m, "RefineParameters", "Frame parameters relative to the start frame.")
      .field("offset", &RefineParameters::offset, "Metres along Z0.")
      .field("tilt_x", &RefineParameters::tilt_x, "Radians.")
      .field("tilt_y", &RefineParameters::tilt_y, "Radians.")
      .field("roll", &RefineParameters::roll, "Radians.")
      .done();
  RecordClass<RefinementReport>(m, "RefinementReport", "What refinement did for one grasp.")
      .field("method", &RefinementReport::method, "RefineMethod used.")
      .field("quality_before", &RefinementReport::quality_before, "Metric value of the start grasp.")
      .field("quality_after", &RefinementReport::quality_after, "Of the returned grasp (== before when nothing better was found).")
      .field("evaluations", &RefinementReport::evaluations, "Objective evaluations.")
      .field("infeasible", &RefinementReport::infeasible, "Of those, trials without a feasible grasp.")
      .field("seconds", &RefinementReport::seconds, "Wall clock.")
      .field("improved", &RefinementReport::improved, "quality_after strictly better than quality_before.")
      .field("generator_frame", &RefinementReport::generator_frame, "The start frame was rebuilt from the generator parameters.")
      .field("best", &RefinementReport::best, "RefineParameters.")
      .field("stop_reason", &RefinementReport::stop_reason, "NLopt's return code.")
      .done();
  RecordClass<PlannedGrasp>(m, "PlannedGrasp", "One accepted grasp of a plan.")
      .field("grasp", &PlannedGrasp::grasp, "Grasp.")
      .field("candidate", &PlannedGrasp::candidate, "Index in the generator's sequence.")
      .field("score", &PlannedGrasp::score, "The ranking metric's value.")
      .field("metrics", &PlannedGrasp::metrics, "{metric id: value} (ranking and report metrics that decided).")
      .field("closure", &PlannedGrasp::closure, "{closure test id: decision}.")
      .field("refinement", &PlannedGrasp::refinement, "RefinementReport or None.")
      .done();
  RecordClass<PlanStats>(m, "PlanStats", "Counts and CPU seconds per stage (summed over threads).")
      .field("candidates", &PlanStats::candidates, "Candidates evaluated.")
      .field("generation_failures", &PlanStats::generation_failures, "Candidates the generator found no grasp for.")
      .field("generation_failure_reasons", &PlanStats::generation_failure_reasons, "{reason: count}.")
      .field("rejected_reachability", &PlanStats::rejected_reachability, "Rejected by the approach cone or the table.")
      .field("rejected_collision", &PlanStats::rejected_collision, "Rejected by the collision filter.")
      .field("rejected_closure", &PlanStats::rejected_closure, "Not force closure, or undecided.")
      .field("rejected_quality", &PlanStats::rejected_quality, "The ranking metric could not decide.")
      .field("force_closure_grasps", &PlanStats::force_closure_grasps, "Accepted grasps.")
      .field("first_force_closure_candidate", &PlanStats::first_force_closure_candidate, "Index of the first accepted candidate, or None.")
      .field("setup_seconds", &PlanStats::setup_seconds, "Collision world and metric context.")
      .field("generate_seconds", &PlanStats::generate_seconds, "CPU seconds, summed over threads.")
      .field("reachability_seconds", &PlanStats::reachability_seconds, "CPU seconds.")
      .field("collision_seconds", &PlanStats::collision_seconds, "CPU seconds.")
      .field("closure_seconds", &PlanStats::closure_seconds, "CPU seconds.")
      .field("quality_seconds", &PlanStats::quality_seconds, "CPU seconds.")
      .field("refine_seconds", &PlanStats::refine_seconds, "Wall clock of the refinement step.")
      .field("refine_evaluations", &PlanStats::refine_evaluations, "Objective evaluations over all refined grasps.")
      .field("planning_seconds", &PlanStats::planning_seconds, "Wall clock of plan(), setup excluded.")
      .done();

  RecordClass<CandidateRecord>(m, "CandidateRecord",
                               "What happened to one candidate (PlanOptions.record_candidates=True).")
      .field("index", &CandidateRecord::index, "k in the generator's sequence.")
      .property(
          "stage", [](const CandidateRecord& c) { return std::string(to_string(c.stage)); },
          "'generation', 'reachability', 'collision', 'closure', 'quality' or 'accepted'.")
      .field("reason", &CandidateRecord::reason, "Why it stopped (empty when accepted).")
      .field("score", &CandidateRecord::score, "The ranking metric's value when accepted, else None.")
      .field("origin", &CandidateRecord::origin, "GraspOrigin when a grasp was generated, else None.")
      .field("grasp", &CandidateRecord::grasp, "Grasp with record_candidate_grasps, else None.")
      .done();

  py::class_<PlanResult, std::shared_ptr<PlanResult>>(
      m, "PlanResult",
      "Grasps best first, with numpy views: poses (N x 4 x 4), scores, candidates (read-only, no copy), and "
      "copies: contacts / normals / fingertip_centers (N x k x 3), mu (N x k), metrics and closure dicts.")
      .def("__len__", [](const PlanResult& r) { return r.grasps.size(); })
      .def_readonly("grasps", &PlanResult::grasps, "List of PlannedGrasp (references into this result, which they keep alive).")
      .def_readonly("stats", &PlanResult::stats, "PlanStats.")
      .def_readonly("conventions", &PlanResult::conventions, "WrenchConventions the metrics used.")
      .def_readonly("generator", &PlanResult::generator, "The generator id used.")
      .def_readonly("closure_test", &PlanResult::closure, "The force-closure test id used.")
      .def_readonly("metric", &PlanResult::metric, "The ranking metric id.")
      .def_readonly("higher_is_better", &PlanResult::higher_is_better, "The ranking metric's direction.")
      .def_readonly("candidate_log", &PlanResult::candidates,
                    "List of CandidateRecord, one per evaluated candidate in index order, when planned with "
                    "record_candidates=True (C++ PlanResult::candidates); empty otherwise.")
      .def_property_readonly(
          "poses",
          [](const py::object& self) -> py::array {
            const PlanResult& r = self.cast<const PlanResult&>();
            if (r.grasps.empty()) return py::array_t<double>({std::size_t{0}, std::size_t{4}, std::size_t{4}});
            // Column-major storage read as [grasp][row][column].
            py::array view(py::dtype::of<double>(), {r.grasps.size(), std::size_t{4}, std::size_t{4}},
                           {sizeof(PlannedGrasp), sizeof(double), 4 * sizeof(double)},
                           r.grasps.front().grasp.X_OG.matrix().data(), self);
            py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
            return view;
          },
          "N x 4 x 4 float64 poses X_OG of the grasp frames in the object frame: read-only strided view, "
          "base this result.")
      .def_property_readonly(
          "scores",
          [](const py::object& self) -> py::array {
            const PlanResult& r = self.cast<const PlanResult&>();
            if (r.grasps.empty()) return py::array_t<double>(std::size_t{0});
            return readonly_view_1d(&r.grasps.front().score, r.grasps.size(), sizeof(PlannedGrasp), self);
          },
          "(N,) float64 ranking-metric values, best first: read-only strided view.")
      .def_property_readonly(
          "candidates",
          [](const py::object& self) -> py::array {
            const PlanResult& r = self.cast<const PlanResult&>();
            if (r.grasps.empty()) return py::array_t<std::uint64_t>(std::size_t{0});
            return readonly_view_1d(&r.grasps.front().candidate, r.grasps.size(), sizeof(PlannedGrasp), self);
          },
          "(N,) uint64 candidate indices: read-only strided view.")
      .def_property_readonly(
          "contacts",
          [](const PlanResult& r) {
            return per_contact_vectors(r, [](const Grasp& g, std::size_t j) { return g.contacts[j].position; });
          },
          "N x k x 3 contact points (copy).")
      .def_property_readonly(
          "normals",
          [](const PlanResult& r) {
            return per_contact_vectors(r, [](const Grasp& g, std::size_t j) { return g.contacts[j].normal; });
          },
          "N x k x 3 inward unit normals (copy).")
      .def_property_readonly(
          "fingertip_centers",
          [](const PlanResult& r) {
            return per_contact_vectors(r, [](const Grasp& g, std::size_t j) { return g.fingertip_centers[j]; });
          },
          "N x k x 3 fingertip sphere centres (copy).")
      .def_property_readonly(
          "mu",
          [](const PlanResult& r) {
            const std::size_t n = r.grasps.size(), k = contacts_per_grasp(r);
            py::array_t<double> out({n, k});
            auto w = out.mutable_unchecked<2>();
            for (std::size_t i = 0; i < n; ++i)
              for (std::size_t j = 0; j < k; ++j)
                w(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = r.grasps[i].grasp.contacts[j].mu;
            return out;
          },
          "N x k Coulomb coefficients (copy).")
      .def_property_readonly(
          "metrics",
          [](const PlanResult& r) {
            std::set<std::string> ids;
            for (const PlannedGrasp& g : r.grasps)
              for (const auto& entry : g.metrics) ids.insert(entry.first);
            py::dict out;
            for (const std::string& id : ids) {
              py::array_t<double> values(r.grasps.size());
              auto w = values.mutable_unchecked<1>();
              for (std::size_t i = 0; i < r.grasps.size(); ++i) {
                const auto it = r.grasps[i].metrics.find(id);
                w(static_cast<py::ssize_t>(i)) =
                    it == r.grasps[i].metrics.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
              }
              out[py::str(id)] = values;
            }
            return out;
          },
          "{metric id: (N,) float64} for the ranking and report metrics; NaN where a metric did not decide.")
      .def_property_readonly(
          "closure",
          [](const PlanResult& r) {
            std::set<std::string> ids;
            for (const PlannedGrasp& g : r.grasps)
              for (const auto& entry : g.closure) ids.insert(entry.first);
            py::dict out;
            for (const std::string& id : ids) {
              py::array_t<bool> values(r.grasps.size());
              auto w = values.mutable_unchecked<1>();
              for (std::size_t i = 0; i < r.grasps.size(); ++i) {
                const auto it = r.grasps[i].closure.find(id);
                w(static_cast<py::ssize_t>(i)) = it != r.grasps[i].closure.end() && it->second;
              }
              out[py::str(id)] = values;
            }
            return out;
          },
          "{closure test id: (N,) bool} force-closure decisions.")
      .def("__repr__", [](const PlanResult& r) {
        return "PlanResult(" + std::to_string(r.grasps.size()) + " grasps of " +
               std::to_string(r.stats.candidates) + " candidates, metric '" + r.metric + "')";
      });

  const char* plan_doc =
      "Plans grasps (the GIL is released meanwhile). `options` is a PlanOptions; keyword arguments set its "
      "fields (nested ones from dicts, enums from their names), e.g. max_grasps=10, budget=500, "
      "generation={'seed': 3}, cone={'edges': 16}, rho_policy='bbox-median'. `progress(done, total)` is "
      "called between chunks of candidates from the calling thread (e.g. a tqdm bar's update); an exception "
      "it raises, or Ctrl-C, cancels the plan at the next chunk.";
  py::class_<Planner>(m, "Planner",
                      "A planner for one (object, gripper, environment): builds the collision world once; "
                      "plan() may then be called many times (and from several Python threads).")
      .def(py::init([](const py::object& object, const py::object& gripper, const py::object& environment) {
             auto o = object_from(object);
             GripperDescription g = gripper_from(gripper);
             Environment e = environment_from(environment);
             py::gil_scoped_release release;
             return std::make_unique<Planner>(std::move(o), std::move(g), std::move(e));
           }),
           py::arg("object"), py::arg("gripper") = "two-finger-three-contact", py::arg("environment") = py::none(),
           "object: a GraspObject; gripper: a built-in name, a JSON file or a GripperDescription; environment: "
           "an Environment or None.")
      .def(
          "plan",
          [](const Planner& planner, const py::object& options, const py::object& progress, const py::kwargs& kw) {
            return run_plan(planner, options_from<PlanOptions>(options, kw, "PlanOptions"), progress);
          },
          py::arg("options") = py::none(), py::arg("progress") = py::none(), plan_doc)
      .def_property_readonly("gripper", &Planner::gripper, py::return_value_policy::copy, "GripperDescription.")
      .def_property_readonly("setup_seconds", &Planner::setup_seconds, "Collision world and metric context.");

  m.def(
      "plan",
      [](const py::object& object, const py::object& gripper, const py::object& environment,
         const py::object& options, const py::object& progress, const py::kwargs& kw) {
        const PlanOptions o = options_from<PlanOptions>(options, kw, "PlanOptions");
        auto obj = object_from(object);
        GripperDescription g = gripper_from(gripper);
        Environment e = environment_from(environment);
        std::unique_ptr<Planner> planner;
        {
          py::gil_scoped_release release;
          planner = std::make_unique<Planner>(std::move(obj), std::move(g), std::move(e));
        }
        return run_plan(*planner, o, progress);
      },
      py::arg("object"), py::arg("gripper") = "two-finger-three-contact", py::arg("environment") = py::none(),
      py::arg("options") = py::none(), py::arg("progress") = py::none(),
      (std::string("Planner(object, gripper, environment).plan(...) in one call. ") + plan_doc).c_str());
}

}  // namespace inertigrasp::python
