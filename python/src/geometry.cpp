// Bindings of inertigrasp::geometry: mesh import and repair, mass
// properties and the principal frame (seed paper, section III.2), and the
// GraspObject bundle the planner works on.
//
// Zero-copy: TriangleMesh.vertices (N x 3 float64) and .triangles (N x 3
// uint32) are read-only views of the C++ vectors (Eigen::Vector3d and
// std::array<uint32_t, 3> are packed, 24 and 12 bytes); their numpy `base`
// is the TriangleMesh object, which for GraspObject.mesh keeps the
// GraspObject alive. Inputs given as arrays are copied (the library owns
// std::vectors). The GIL is released while a file is read and repaired.
#include "bindings.hpp"

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/mass_properties.hpp>
#include <inertigrasp/geometry/repair.hpp>

#include <memory>

namespace inertigrasp::python {

using namespace geometry;

static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "vertex views need packed Vector3d");
static_assert(sizeof(Triangle) == 3 * sizeof(Index), "triangle views need packed index triples");

namespace {

py::array vertices_view(const TriangleMesh& mesh, const py::handle& owner) {
  static const double none[3] = {0, 0, 0};
  const double* data = mesh.vertices.empty() ? none : mesh.vertices.data()->data();
  return readonly_view(data, mesh.vertices.size(), 3, sizeof(Eigen::Vector3d), owner);
}

py::array triangles_view(const TriangleMesh& mesh, const py::handle& owner) {
  static const Index none[3] = {0, 0, 0};
  const Index* data = mesh.triangles.empty() ? none : mesh.triangles.data()->data();
  return readonly_view(data, mesh.triangles.size(), 3, sizeof(Triangle), owner);
}

/// X_OP: the principal frame P in the object frame O (origin at the CM,
/// columns the principal axes, ascending moments).
Eigen::Matrix4d principal_pose(const MassProperties& mass) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  X.topLeftCorner<3, 3>() = mass.principal.axes;
  X.topRightCorner<3, 1>() = mass.center_of_mass;
  return X;
}

std::shared_ptr<GraspObject> mutable_pointer(std::shared_ptr<const GraspObject> object) {
  // pybind11 holders cannot be shared_ptr<const T>; every bound method is const.
  return std::const_pointer_cast<GraspObject>(std::move(object));
}

}  // namespace

void bind_geometry(py::module_& m) {
  bind_enum<WrapPolicy>(m, "WrapPolicy", "When repair replaces a mesh by its alpha-wrap envelope (repair.hpp).",
                        {{"never", WrapPolicy::Never},
                         {"when-not-closed", WrapPolicy::WhenNotClosed},
                         {"always", WrapPolicy::Always}});
  bind_enum<MassMethod>(m, "MassMethod", "Mass-property integration: Mirtich 1996 (the paper's) or signed tetrahedra.",
                        {{to_string(MassMethod::Mirtich), MassMethod::Mirtich},
                         {to_string(MassMethod::SignedTetrahedra), MassMethod::SignedTetrahedra}});

  bind_enum<MeshReader>(m, "MeshReader", "Which reader parses a mesh file (import.hpp).",
                        {{"automatic", MeshReader::Automatic}, {"assimp", MeshReader::Assimp}});
  bind_enum<SolidSource>(m, "SolidSource", "Where the closed solid came from (repair.hpp).",
                         {{to_string(SolidSource::ContactSurface), SolidSource::ContactSurface},
                          {to_string(SolidSource::HoleFilled), SolidSource::HoleFilled},
                          {to_string(SolidSource::AlphaWrap), SolidSource::AlphaWrap},
                          {to_string(SolidSource::None), SolidSource::None}});

  OptionsClass<ImportOptions>(m, "ImportOptions", "How a mesh file is read: scale, vertex joining, reader.")
      .field("scale", &ImportOptions::scale, "Multiplies every coordinate (finite, > 0).")
      .field("join_identical_vertices", &ImportOptions::join_identical_vertices,
             "One vertex per distinct position (off in GraspObjectOptions: repair welds exactly).")
      .field("reader", &ImportOptions::reader,
             "MeshReader ('automatic': the library's double-precision readers for OFF/OBJ/PLY/STL; 'assimp').")
      .done();
  OptionsClass<RepairOptions>(m, "RepairOptions", "Mesh repair before mass properties (repair.hpp).")
      .field("fill_holes", &RepairOptions::fill_holes, "Close an open contact surface into the solid by filling small holes.")
      .field("fill_holes_in_contact_surface", &RepairOptions::fill_holes_in_contact_surface,
             "Put the hole patches into the contact surface too.")
      .field("max_hole_fraction", &RepairOptions::max_hole_fraction,
             "Largest hole filled, as a fraction of the bounding-box diagonal.")
      .field("check_self_intersections", &RepairOptions::check_self_intersections,
             "Count self-intersecting face pairs (the slowest step).")
      .field("max_self_intersection_area_fraction", &RepairOptions::max_self_intersection_area_fraction,
             "Tolerated self-intersecting area within one component, fraction of the surface.")
      .field("wrap", &RepairOptions::wrap, "WrapPolicy (or its name: 'never', 'when-not-closed', 'always').")
      .field("wrap_alpha", &RepairOptions::wrap_alpha, "alpha_wrap_3 alpha, fraction of the bbox diagonal.")
      .field("wrap_offset", &RepairOptions::wrap_offset, "alpha_wrap_3 offset, fraction of the bbox diagonal.")
      .field("require_closed", &RepairOptions::require_closed,
             "True: InputError when the result bounds no volume; False: volume_valid=False.")
      .done();
  OptionsClass<MassOptions>(m, "MassOptions", "Mass-property options (density or mass, method, checks).")
      .field("method", &MassOptions::method, "MassMethod or 'mirtich' / 'signed-tetrahedra'.")
      .field("density", &MassOptions::density, "Mass per cubed length (None: 1 unless mass is set).")
      .field("mass", &MassOptions::mass, "Total mass (None: from the density).")
      .field("repeated_moment_tolerance", &MassOptions::repeated_moment_tolerance,
             "Relative tolerance under which principal moments count as equal.")
      .field("allow_inverted", &MassOptions::allow_inverted, "Flip an inward mesh instead of refusing it.")
      .field("max_closure_error", &MassOptions::max_closure_error, "Upper bound on the closure error (inf: off).")
      .done();
  OptionsClass<FeatureOptions>(m, "FeatureOptions", "Feature edges and facet regions (seed paper, section V.B).")
      .field("sharp_angle_deg", &FeatureOptions::sharp_angle_deg, "Normal angle above which an edge is sharp.")
      .field("coplanar_angle_deg", &FeatureOptions::coplanar_angle_deg,
             "Max normal angle between neighbours of one region.")
      .field("plane_distance_rel", &FeatureOptions::plane_distance_rel,
             "Max distance from the seed plane, relative to the bbox diagonal.")
      .done();
  OptionsClass<GraspObjectOptions>(m, "GraspObjectOptions",
                                   "Everything GraspObject.load does: import, scaling, repair, mass, features.")
      .field("import_options", &GraspObjectOptions::import, "ImportOptions (C++ field `import`).")
      .property(
          "scale", [](const GraspObjectOptions& o) { return o.import.scale; },
          [](GraspObjectOptions& o, double scale) { o.import.scale = scale; },
          "Shortcut for import_options.scale: multiplies the file's coordinates.")
      .field("longest_side", &GraspObjectOptions::longest_side,
             "Rescale so that the longest bounding-box side is this length (None: keep).")
      .field("repair", &GraspObjectOptions::repair, "RepairOptions.")
      .field("mass", &GraspObjectOptions::mass, "MassOptions.")
      .field("features", &GraspObjectOptions::features, "FeatureOptions.")
      .done();

  bind_enum<CoordinatePrecision>(m, "CoordinatePrecision", "What a file's coordinates went through (import.hpp).",
                                 {{to_string(CoordinatePrecision::Double), CoordinatePrecision::Double},
                                  {to_string(CoordinatePrecision::FileSingle), CoordinatePrecision::FileSingle},
                                  {to_string(CoordinatePrecision::ReaderSingle), CoordinatePrecision::ReaderSingle}});
  RecordClass<ImportReport>(m, "ImportReport", "What was read and how (import.hpp).")
      .field("format", &ImportReport::format, "The file's extension, lower case.")
      .field("reader", &ImportReport::reader, "'inertigrasp-off', '-obj', '-ply', '-stl', 'assimp' or 'in-memory'.")
      .field("precision", &ImportReport::precision, "CoordinatePrecision of the coordinates.")
      .field("source_meshes", &ImportReport::source_meshes, "Meshes of the scene that contributed triangles.")
      .field("mesh_instances", &ImportReport::mesh_instances, "Node references to those meshes.")
      .field("dropped_primitives", &ImportReport::dropped_primitives, "Points and lines ignored.")
      .field("polygons_fanned", &ImportReport::polygons_fanned, "Polygons without an ear, triangulated as fans.")
      .field("warnings", &ImportReport::warnings, "What the reader noticed that does not change the geometry.")
      .done();

  RecordClass<RepairReport>(m, "RepairReport", "What repair found and did (repair.hpp); str() gives the text report.")
      .field("input_vertices", &RepairReport::input_vertices, "Vertices of the input as given.")
      .field("input_triangles", &RepairReport::input_triangles, "Triangles of the input as given.")
      .field("signed_volume_before", &RepairReport::signed_volume_before, "Divergence sum about the bbox centre, input as given.")
      .field("merged_vertices", &RepairReport::merged_vertices, "Vertices welded onto an earlier one at the same position.")
      .field("unreferenced_vertices", &RepairReport::unreferenced_vertices, "Vertices no triangle used (removed).")
      .field("degenerate_faces_removed", &RepairReport::degenerate_faces_removed, "Faces with a repeated vertex after welding.")
      .field("duplicate_faces_removed", &RepairReport::duplicate_faces_removed, "Faces with the vertex set of another face.")
      .field("back_to_back_pairs_removed", &RepairReport::back_to_back_pairs_removed, "Of those: face + reversed twin both removed (fins).")
      .field("components", &RepairReport::components, "Face components connected through shared edges (welded soup).")
      .field("boundary_edges", &RepairReport::boundary_edges, "Edges with one face (welded soup).")
      .field("non_manifold_edges", &RepairReport::non_manifold_edges, "Edges with more than two faces.")
      .field("non_manifold_vertices", &RepairReport::non_manifold_vertices, "Vertices with more than one fan of faces.")
      .field("misoriented_edges", &RepairReport::misoriented_edges, "Edges used in the same direction by two faces.")
      .field("zero_area_faces", &RepairReport::zero_area_faces, "Faces without area.")
      .field("vertices_split_to_orient", &RepairReport::vertices_split_to_orient, "Added by orient_polygon_soup at non-manifold spots.")
      .field("faces_flipped_for_consistency", &RepairReport::faces_flipped_for_consistency, "Faces flipped to orient the soup consistently.")
      .field("stitched_edges", &RepairReport::stitched_edges, "Border edges stitched together.")
      .field("zero_area_faces_removed", &RepairReport::zero_area_faces_removed, "Zero-area faces collapsed.")
      .field("holes", &RepairReport::holes, "Simple boundary loops before filling.")
      .field("holes_filled", &RepairReport::holes_filled, "Holes filled (fill_holes).")
      .field("hole_faces_added", &RepairReport::hole_faces_added, "Faces added by hole filling.")
      .field("open_boundary_cycles", &RepairReport::open_boundary_cycles, "Boundary cycles left after orientation (0 when closed).")
      .field("faces_reversed_to_bound_volume", &RepairReport::faces_reversed_to_bound_volume, "Faces reversed by orient_to_bound_a_volume.")
      .field("orientation_reversed", &RepairReport::orientation_reversed, "The mesh was flipped outward (e.g. a globally inward mesh).")
      .field("self_intersections_checked", &RepairReport::self_intersections_checked, "Self-intersections were counted.")
      .field("self_intersections", &RepairReport::self_intersections, "Intersecting face pairs (0 when not checked).")
      .field("self_intersections_between_components", &RepairReport::self_intersections_between_components, "Of those, pairs from two different shells.")
      .field("self_intersecting_area_fraction", &RepairReport::self_intersecting_area_fraction, "Area of the faces involved / surface area.")
      .field("self_intersections_spoil_volume", &RepairReport::self_intersections_spoil_volume, "The self-intersections make the volume unreliable.")
      .field("hole_area_added", &RepairReport::hole_area_added, "Area of the hole patches.")
      .field("largest_hole_diagonal", &RepairReport::largest_hole_diagonal, "Bounding-box diagonal of the largest filled hole.")
      .field("closed", &RepairReport::closed, "The contact surface has no boundary edges.")
      .field("outward", &RepairReport::outward, "The contact surface is closed and its signed volume is > 0.")
      .field("solid_source", &RepairReport::solid_source, "SolidSource: where the closed solid came from.")
      .field("solid_triangles", &RepairReport::solid_triangles, "Triangles of the solid.")
      .field("mass_approximate", &RepairReport::mass_approximate, "The solid is an envelope, not the object's own surface.")
      .field("volume_uncertainty", &RepairReport::volume_uncertainty, "Bound on the envelope's volume excess (absolute).")
      .field("components_reoriented", &RepairReport::components_reoriented,
             "Contact-surface components turned to face out of the solid.")
      .field("wrapped", &RepairReport::wrapped, "The solid is the alpha-wrap envelope.")
      .field("wrap_is_thin_shell", &RepairReport::wrap_is_thin_shell, "The envelope encloses sheets (a sheet object's solid).")
      .field("wrap_alpha", &RepairReport::wrap_alpha, "Absolute alpha used (0 when not wrapped).")
      .field("wrap_offset", &RepairReport::wrap_offset, "Absolute offset used (0 when not wrapped).")
      .field("volume_valid", &RepairReport::volume_valid, "A closed solid exists (mass properties).")
      .field("signed_volume_after", &RepairReport::signed_volume_after, "Signed volume of the solid.")
      .field("output_vertices", &RepairReport::output_vertices, "Vertices of the contact surface.")
      .field("output_triangles", &RepairReport::output_triangles, "Triangles of the contact surface.")
      .field("notes", &RepairReport::notes, "One line per defect found or action taken.")
      .done()
      .def("__str__", [](const RepairReport& r) { return to_text(r); });

  RecordClass<PrincipalFrame>(m, "PrincipalFrame",
                              "Principal moments (ascending) and axes (columns, det +1) of an inertia tensor.")
      .field("moments", &PrincipalFrame::moments, "3 moments, ascending.")
      .field("axes", &PrincipalFrame::axes, "3 x 3 rotation R_OP: column k is the axis of moments[k].")
      .field("distinct_moments", &PrincipalFrame::distinct_moments, "3, 2 or 1.")
      .done();
  RecordClass<MassProperties>(m, "MassProperties",
                              "Volume, mass, centre of mass, inertia about the CM (world axes) and principal frame.")
      .field("volume", &MassProperties::volume, "> 0.")
      .field("signed_volume", &MassProperties::signed_volume, "As integrated (< 0 when inverted).")
      .field("density", &MassProperties::density, "Mass per cubed length.")
      .field("mass", &MassProperties::mass, "density x volume.")
      .field("center_of_mass", &MassProperties::center_of_mass, "3-vector.")
      .field("inertia", &MassProperties::inertia, "3 x 3 tensor about the CM: tr(S) E - S (docs/algorithms.md section 1).")
      .field("principal", &MassProperties::principal, "PrincipalFrame.")
      .property("X_OP", &principal_pose, "4 x 4 pose of the principal frame (origin the CM) in the object frame.")
      .field("method", &MassProperties::method, "MassMethod used.")
      .field("inverted", &MassProperties::inverted, "The mesh was inward and allow_inverted flipped it.")
      .field("closure_error", &MassProperties::closure_error, "|sum of area vectors| / diagonal^2.")
      .done();
  RecordClass<PreprocessingTimes>(m, "PreprocessingTimes", "Wall-clock seconds of each preprocessing stage.")
      .field("import_", &PreprocessingTimes::import, "Reading the file (C++ field `import`).")
      .field("repair", &PreprocessingTimes::repair, "Seconds of the repair stage.")
      .field("mass", &PreprocessingTimes::mass, "Seconds of the mass stage.")
      .field("rays", &PreprocessingTimes::rays, "Building the Embree scene.")
      .field("features", &PreprocessingTimes::features, "Seconds of the features stage.")
      .field("total", &PreprocessingTimes::total, "Seconds in all.")
      .done();
  RecordClass<Box3>(m, "Box3", "Axis-aligned bounding box.")
      .field("min", &Box3::min, "Lowest corner.")
      .field("max", &Box3::max, "Highest corner.")
      .property("extent", &Box3::extent, "max - min.")
      .property("diagonal", &Box3::diagonal, "|max - min|.")
      .done();

  py::class_<TriangleMesh>(m, "TriangleMesh",
                           "Indexed triangle mesh (float64 vertices, uint32 triangles, counter-clockwise "
                           "from outside after repair). vertices / triangles are read-only views, no copy.")
      .def(py::init([](const py::object& vertices, const py::object& triangles) {
             TriangleMesh mesh = mesh_from_arrays(vertices, triangles);
             validate(mesh, "TriangleMesh");
             return mesh;
           }),
           py::arg("vertices"), py::arg("triangles"),
           "Copies N x 3 vertices and M x 3 vertex indices; InputError for bad shapes, indices or NaN.")
      .def_property_readonly(
          "vertices", [](const py::object& self) { return vertices_view(self.cast<const TriangleMesh&>(), self); },
          "N x 3 float64, read-only view (base keeps the mesh alive).")
      .def_property_readonly(
          "triangles", [](const py::object& self) { return triangles_view(self.cast<const TriangleMesh&>(), self); },
          "M x 3 uint32 vertex indices, read-only view.")
      .def_property_readonly("num_vertices", &TriangleMesh::num_vertices, "Number of vertices.")
      .def_property_readonly("num_triangles", &TriangleMesh::num_triangles, "Number of triangles.")
      .def("bounding_box", &bounding_box, "Box3 of the referenced vertices.")
      .def("surface_area", &surface_area, "Total area.")
      .def("signed_volume", &signed_volume, "Divergence-theorem volume about the bbox centre.")
      .def("__repr__",
           [](const TriangleMesh& mesh) {
             return "TriangleMesh(" + std::to_string(mesh.num_vertices()) + " vertices, " +
                    std::to_string(mesh.num_triangles()) + " triangles)";
           })
      .def(py::pickle(
          [](const py::object& self) {
            const TriangleMesh& mesh = self.cast<const TriangleMesh&>();
            return py::make_tuple(py::array(vertices_view(mesh, self)).attr("copy")(),
                                  py::array(triangles_view(mesh, self)).attr("copy")());
          },
          [](const py::tuple& state) {
            if (state.size() != 2) throw InputError("TriangleMesh pickle: (vertices, triangles) expected");
            return mesh_from_arrays(state[0], state[1]);
          }));

  m.def(
      "import_mesh",
      [](const std::string& path, double scale, bool join_identical_vertices) {
        ImportOptions options;
        options.scale = scale;
        options.join_identical_vertices = join_identical_vertices;
        py::gil_scoped_release release;
        return import_mesh(path, options);
      },
      py::arg("path"), py::arg("scale") = 1.0, py::arg("join_identical_vertices") = true,
      "Reads a mesh file (OFF, OBJ, PLY, STL in double precision; glTF, 3DS, DAE, ... through assimp), unrepaired. "
      "InputError naming the file.");
  m.def(
      "repair_mesh",
      [](const py::object& vertices, const py::object& triangles, const py::object& options, const py::kwargs& kw) {
        const TriangleMesh mesh = mesh_from_arrays(vertices, triangles);
        const RepairOptions o = options_from<RepairOptions>(options, kw, "RepairOptions");
        RepairedMesh repaired = [&] {
          py::gil_scoped_release release;
          return repair_mesh(mesh, o);
        }();
        TriangleMesh solid = repaired.solid_mesh();
        return py::make_tuple(std::move(repaired.mesh), std::move(repaired.report), std::move(solid));
      },
      py::arg("vertices"), py::arg("triangles"), py::arg("options") = py::none(),
      "Repairs a mesh (repair.hpp): returns (contact surface, RepairReport, solid) as (TriangleMesh, RepairReport, "
      "TriangleMesh); the solid is the contact surface when that is closed. Keyword arguments set RepairOptions "
      "fields.");
  m.def(
      "mass_properties",
      [](const py::object& vertices, const py::object& triangles, const py::object& options, const py::kwargs& kw) {
        const TriangleMesh mesh = mesh_from_arrays(vertices, triangles);
        return mass_properties(mesh, options_from<MassOptions>(options, kw, "MassOptions"));
      },
      py::arg("vertices"), py::arg("triangles"), py::arg("options") = py::none(),
      "Mass properties of a closed, outward mesh of uniform density (no repair). Keyword arguments set "
      "MassOptions fields (density=..., method='signed-tetrahedra', ...).");
  m.def("principal_frame", &principal_frame, py::arg("inertia"), py::arg("relative_tolerance") = 1e-9,
        "Principal moments (ascending) and axes of a symmetric 3 x 3 tensor (canonical signs).");

  py::class_<GraspObject, std::shared_ptr<GraspObject>>(
      m, "GraspObject",
      "An object ready for planning, immutable: the contact surface (the object's own triangles) with its ray "
      "scene and features, and the closed solid with its mass properties. Build it with GraspObject.load(file) "
      "or GraspObject.from_mesh(...).")
      .def_static(
          "load",
          [](const std::string& file, const py::object& options, const py::kwargs& kw) {
            const GraspObjectOptions o = options_from<GraspObjectOptions>(options, kw, "GraspObjectOptions");
            std::shared_ptr<const GraspObject> object;
            {
              py::gil_scoped_release release;
              object = GraspObject::load(file, o);
            }
            return mutable_pointer(std::move(object));
          },
          py::arg("file"), py::arg("options") = py::none(),
          "Reads, scales, repairs and analyses a mesh file (the GIL is released meanwhile). `options` is a "
          "GraspObjectOptions; keyword arguments set its fields, e.g. scale=0.001, longest_side=0.12, "
          "repair={'fill_holes': True}, mass={'density': 1000}. InputError naming the file.")
      .def_static(
          "from_mesh",
          [](const py::object& vertices, const py::object& triangles, const std::string& name,
             const py::object& options, const py::kwargs& kw) {
            const TriangleMesh mesh = mesh_from_arrays(vertices, triangles);
            const GraspObjectOptions o = options_from<GraspObjectOptions>(options, kw, "GraspObjectOptions");
            std::shared_ptr<const GraspObject> object;
            {
              py::gil_scoped_release release;
              object = GraspObject::from_mesh(mesh, o, name);
            }
            return mutable_pointer(std::move(object));
          },
          py::arg("vertices"), py::arg("triangles"), py::arg("name") = "mesh", py::arg("options") = py::none(),
          "The same from N x 3 vertices and M x 3 triangles (copied); `name` stands in for the file name.")
      .def_property_readonly("name", &GraspObject::name, "The file (or given name).")
      .def_property_readonly("mesh", &GraspObject::mesh, py::return_value_policy::reference_internal,
                             "The contact surface (TriangleMesh; keeps this object alive).")
      .def_property_readonly("solid", &GraspObject::solid, py::return_value_policy::reference_internal,
                             "The closed solid (the contact surface when that is closed).")
      .def_property_readonly("mass_is_approximate", &GraspObject::mass_is_approximate,
                             "The solid is an envelope: repair_report.volume_uncertainty bounds the volume error.")
      .def(
          "contains",
          [](const GraspObject& o, const py::object& points) {
            const std::vector<Eigen::Vector3d> p = points_from_array(points, "points");
            std::vector<bool> inside(p.size());
            for (std::size_t i = 0; i < p.size(); ++i) inside[i] = o.contains(p[i]);
            return inside;
          },
          py::arg("points"), "Inside tests of N x 3 points against the solid (a list of bools).")
      .def_property_readonly(
          "vertices",
          [](const py::object& self) { return vertices_view(self.cast<const GraspObject&>().mesh(), self); },
          "Contact-surface vertices, N x 3 float64 read-only view (base: this object).")
      .def_property_readonly(
          "triangles",
          [](const py::object& self) { return triangles_view(self.cast<const GraspObject&>().mesh(), self); },
          "Contact-surface triangles, M x 3 uint32 read-only view (base: this object).")
      .def_property_readonly("repair_report", &GraspObject::repair_report, py::return_value_policy::reference_internal,
                             "RepairReport of the preprocessing.")
      .def_property_readonly("import_report", &GraspObject::import_report,
                             py::return_value_policy::reference_internal, "ImportReport: reader and precision.")
      .def_property_readonly("has_mass_properties", &GraspObject::has_mass_properties,
                             "False only when the options accepted an open mesh.")
      .def_property_readonly("mass", &GraspObject::mass, py::return_value_policy::reference_internal,
                             "MassProperties of the solid (InputError when there is none).")
      .def_property_readonly(
          "X_OP", [](const GraspObject& o) { return principal_pose(o.mass()); },
          "4 x 4 pose of the principal frame (CM, principal axes) in the object frame.")
      .def_property_readonly("bounds", &GraspObject::bounds, py::return_value_policy::reference_internal, "Box3.")
      .def_property_readonly("scale", &GraspObject::scale, "File units to object units.")
      .def_property_readonly("imported_triangles", &GraspObject::imported_triangles, "Triangles as read.")
      .def_property_readonly("times", &GraspObject::times, py::return_value_policy::reference_internal,
                             "PreprocessingTimes.")
      .def(
          "distance_to_feature_edge",
          [](const GraspObject& o, const py::object& points) {
            const std::vector<Eigen::Vector3d> p = points_from_array(points, "points");
            Eigen::VectorXd d(static_cast<Eigen::Index>(p.size()));
            for (std::size_t i = 0; i < p.size(); ++i)
              d[static_cast<Eigen::Index>(i)] = o.features().distance_to_feature_edge(p[i]);
            return d;
          },
          py::arg("points"), "Distance of N x 3 points to the nearest sharp/boundary edge (inf when none).")
      .def("__repr__", [](const GraspObject& o) {
        return "GraspObject('" + o.name() + "', " + std::to_string(o.mesh().num_triangles()) + " triangles)";
      });
}

}  // namespace inertigrasp::python
