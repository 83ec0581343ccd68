// Bindings of inertigrasp::wrench (conventions: docs/conventions.md):
// contacts with INWARD normals, the pinned linearised friction cones,
// primitive wrenches w = (f, (p - x_ref) x f / rho) and the grasp matrix.
// Contacts come in as N x 3 positions, N x 3 inward normals and mu (copied
// into std::vector<Contact>); matrices go out as new numpy arrays (Eigen
// column-major results are copied by pybind11's Eigen caster).
#include "bindings.hpp"

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/wrench/friction_cone.hpp>
#include <inertigrasp/wrench/grasp_matrix.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>
#include <inertigrasp/wrench/torque_scale.hpp>

namespace inertigrasp::python {

using namespace wrench;

wrench::WrenchConventions conventions_from(const py::object& object, int edges, const py::object& approximation,
                                           const py::object& rho, const py::object& reference_point) {
  WrenchConventions c;
  c.cone.edges = edges;
  if (!approximation.is_none()) c.cone.approximation = approximation.cast<ConeApproximation>();
  validate(c.cone);
  if (!object.is_none() && !py::isinstance<geometry::GraspObject>(object))
    check_argument_type<geometry::GraspObject>(object, "object");
  const geometry::GraspObject* grasp_object = object.is_none() ? nullptr : &object.cast<const geometry::GraspObject&>();
  if (grasp_object) c.reference_point = grasp_object->mass().center_of_mass;
  if (!reference_point.is_none()) c.reference_point = reference_point.cast<Eigen::Vector3d>();
  if (!c.reference_point.allFinite()) throw InputError("reference_point: not finite (accepted: a finite 3-vector)");

  if (py::isinstance<py::str>(rho) || (rho.is_none() && grasp_object)) {
    const std::string name = rho.is_none() ? "max-radius" : rho.cast<std::string>();
    const auto policy = parse_torque_scale_policy(name);
    if (!policy)
      throw InputError("rho '" + name + "' (accepted: a length > 0, max-radius, bbox-median or gyration)");
    if (!grasp_object) throw InputError("rho '" + name + "' needs object= (a GraspObject) to measure it on");
    const geometry::MassProperties& mass = grasp_object->mass();
    c.rho = torque_scale(*policy, grasp_object->mesh(), mass.center_of_mass, mass.inertia, mass.mass);
  } else {
    c.rho = given_torque_scale(rho.is_none() ? 1.0 : rho.cast<double>());
  }
  return c;
}

void bind_wrench(py::module_& m) {
  bind_enum<ContactModel>(m, "ContactModel", "Point-contact model.",
                          {{"frictionless", ContactModel::Frictionless},
                           {"hard-finger", ContactModel::HardFinger},
                           {"soft-finger", ContactModel::SoftFinger}});
  bind_enum<ConeApproximation>(m, "ConeApproximation", "Inscribed (default) or circumscribed polygonal cone.",
                               {{"inscribed", ConeApproximation::Inscribed},
                                {"circumscribed", ConeApproximation::Circumscribed}});
  bind_enum<TorqueScalePolicy>(m, "TorqueScalePolicy", "How the torque scale rho is chosen (torque_scale.hpp).",
                               {{"max-radius", TorqueScalePolicy::MaxRadius},
                                {"bbox-median", TorqueScalePolicy::BoundingBoxMedian},
                                {"gyration", TorqueScalePolicy::Gyration},
                                {"given", TorqueScalePolicy::Given}});

  OptionsClass<Contact>(m, "Contact", "A point contact: position, INWARD unit normal, mu, model (object frame, m).")
      .field("position", &Contact::position, "3-vector on the surface.")
      .field("normal", &Contact::normal, "3-vector pointing into the object.")
      .field("mu", &Contact::mu, "Coulomb coefficient >= 0.")
      .field("model", &Contact::model, "ContactModel or 'frictionless' / 'hard-finger' / 'soft-finger'.")
      .field("torsional_mu", &Contact::torsional_mu, "Soft finger: |tau_n| <= torsional_mu f_n (a length).")
      .done();
  OptionsClass<ConeOptions>(m, "ConeOptions", "Linearised friction cone: m edges, inscribed or circumscribed.")
      .field("edges", &ConeOptions::edges, "m >= 3.")
      .field("approximation", &ConeOptions::approximation, "ConeApproximation or 'inscribed' / 'circumscribed'.")
      .done();
  RecordClass<TorqueScale>(m, "TorqueScale", "A torque scale rho with the policy that chose it.")
      .field("policy", &TorqueScale::policy, "TorqueScalePolicy that chose it (given: a length).")
      .field("value", &TorqueScale::value, "rho, a length.")
      .done();
  RecordClass<WrenchConventions>(m, "WrenchConventions", "Cone, rho and torque reference point a result used.")
      .field("cone", &WrenchConventions::cone, "ConeOptions.")
      .field("rho", &WrenchConventions::rho, "TorqueScale.")
      .field("reference_point", &WrenchConventions::reference_point, "Torque origin (the CM).")
      .done();

  m.def(
      "tangent_frame",
      [](const Eigen::Vector3d& normal) {
        const Eigen::Vector3d n = normal.normalized();
        if (!n.allFinite()) throw InputError("normal: zero or not finite (accepted: a non-zero finite 3-vector)");
        const TangentFrame t = tangent_frame(n);
        return py::make_tuple(t.t1, t.t2);
      },
      py::arg("normal"), "(t1, t2) of the pinned cone convention: t1 = normalize(z x n) (x x n when n || z).");
  m.def(
      "friction_cone_edges",
      [](const Eigen::Vector3d& normal, double mu, int edges, const py::object& approximation, ContactModel model) {
        Contact c;
        c.normal = normal;
        c.mu = mu;
        c.model = model;
        ConeOptions o;
        o.edges = edges;
        if (!approximation.is_none()) o.approximation = approximation.cast<ConeApproximation>();
        if (const auto problem = contact_problem(c)) throw InputError("contact: " + *problem);
        return Eigen::Matrix3Xd(friction_cone_edges(c, o));
      },
      py::arg("normal"), py::arg("mu"), py::arg("edges") = 8, py::arg("approximation") = py::none(),
      py::arg("model") = ContactModel::HardFinger,
      "Edge forces of the cone as a 3 x m array (unit normal component; 3 x 1 when frictionless or mu = 0).");
  m.def(
      "primitive_wrenches",
      [](const py::object& positions, const py::object& normals, const py::object& mu, int edges,
         const py::object& approximation, const py::object& rho, const py::object& reference_point,
         const py::object& object, ContactModel model, double torsional_mu) {
        const std::vector<Contact> contacts = contacts_from_arrays(positions, normals, mu, model, torsional_mu);
        if (const auto problem = contacts_problem(contacts)) throw InputError(*problem);
        const WrenchSet set =
            primitive_wrenches(contacts, conventions_from(object, edges, approximation, rho, reference_point));
        return py::make_tuple(Eigen::MatrixXd(set.wrenches), py::array(py::cast(set.contact_index)));
      },
      py::arg("positions"), py::arg("normals"), py::arg("mu") = 0.5, py::arg("edges") = 8,
      py::arg("approximation") = py::none(), py::arg("rho") = py::none(), py::arg("reference_point") = py::none(),
      py::arg("object") = py::none(), py::arg("model") = ContactModel::HardFinger, py::arg("torsional_mu") = 0.0,
      "(W, contact_index): W is 6 x K, one primitive wrench (f, (p - x_ref) x f / rho) per cone edge; "
      "contact_index (K,) the contact of each column. Normals point INTO the object. rho: a length, or a "
      "policy name with object=; reference_point defaults to the object's CM (or the origin).");
  m.def(
      "grasp_matrix",
      [](const py::object& positions, const py::object& normals, const py::object& mu,
         const py::object& reference_point, double rho, ContactModel model, double torsional_mu) {
        const std::vector<Contact> contacts = contacts_from_arrays(positions, normals, mu, model, torsional_mu);
        // A None default: a numpy default argument would need numpy at import time.
        const Eigen::Vector3d x_ref =
            reference_point.is_none() ? Eigen::Vector3d::Zero().eval() : reference_point.cast<Eigen::Vector3d>();
        return Eigen::MatrixXd(grasp_matrix(contacts, x_ref, rho));
      },
      py::arg("positions"), py::arg("normals"), py::arg("mu") = 0.5,
      py::arg("reference_point") = py::none(), py::arg("rho") = 1.0,
      py::arg("model") = ContactModel::HardFinger, py::arg("torsional_mu") = 0.0,
      "The 6 x (sum of contact dimensions) grasp matrix G about reference_point (docs/algorithms.md section 7).");
  m.def("wrench_rank", &wrench_rank, py::arg("wrenches"), py::arg("relative_tolerance") = 1e-9,
        "Numerical rank of a 6 x K wrench matrix.");
  m.def(
      "torque_scale",
      [](const geometry::GraspObject& object, TorqueScalePolicy policy) {
        const geometry::MassProperties& mass = object.mass();
        return torque_scale(policy, object.mesh(), mass.center_of_mass, mass.inertia, mass.mass).value;
      },
      py::arg("object"), py::arg("policy") = TorqueScalePolicy::MaxRadius,
      "rho of a GraspObject by a size-tied policy ('max-radius', 'bbox-median', 'gyration').");
}

}  // namespace inertigrasp::python
