// Bindings of inertigrasp::closure: every registered force-closure test by
// id (force_closure.hpp; the registry, not a hand-kept list), evaluated on
// contacts given as N x 3 positions, N x 3 INWARD normals and mu.
// The GIL is released while a test runs (hull-exact takes 0.1-0.3 s).
#include "bindings.hpp"

#include <inertigrasp/closure/force_closure.hpp>

namespace inertigrasp::python {

using namespace closure;

void bind_closure(py::module_& m) {
  RecordClass<ClosureResult>(m, "ClosureResult", "The answer of a force-closure test (force_closure.hpp).")
      .property(
          "force_closure",
          [](const ClosureResult& r) {
            return r.status == ClosureStatus::Decided ? py::object(py::bool_(r.force_closure)) : py::object(py::none());
          },
          "The decision: True or False when status is 'decided', None otherwise (as in evaluate's JSON).")
      .property(
          "status", [](const ClosureResult& r) { return std::string(to_string(r.status)); },
          "'decided', 'degenerate-input', 'not-applicable' or 'failed'.")
      .field("reason", &ClosureResult::reason, "Why undecided or not FC; empty when FC.")
      .field("margin", &ClosureResult::margin, "Method-specific distance from the FC boundary (> 0 inside) or None.")
      .field("seconds", &ClosureResult::seconds, "Wall time of the test.")
      .field("method", &ClosureResult::method, "Id of the test.")
      .done()
      .def("__bool__", [](const ClosureResult& r) { return r.force_closure; });

  m.def(
      "closure_tests",
      [] {
        py::list tests;
        for (const ForceClosureTest* t : force_closure_tests()) {
          const ClosureCapabilities c = t->capabilities();
          py::dict d;
          d["id"] = std::string(t->id());
          d["min_contacts"] = c.min_contacts;
          d["max_contacts"] = c.max_contacts;
          d["frictionless"] = c.frictionless;
          d["hard_finger"] = c.hard_finger;
          d["soft_finger"] = c.soft_finger;
          d["exact"] = c.exact;
          d["summary"] = std::string(c.summary);
          tests.append(d);
        }
        return tests;
      },
      "Every registered force-closure test, in registry order, as dicts (id, contact counts, models, exact, "
      "summary).");
  m.def(
      "test_force_closure",
      [](const std::string& id, const py::object& positions, const py::object& normals, const py::object& mu,
         int edges, const py::object& approximation, const py::object& rho, const py::object& reference_point,
         const py::object& object, wrench::ContactModel model, double torsional_mu, double tolerance) {
        const ForceClosureTest& test = force_closure_test(id);
        const std::vector<wrench::Contact> contacts = contacts_from_arrays(positions, normals, mu, model, torsional_mu);
        ClosureOptions options;
        options.conventions = conventions_from(object, edges, approximation, rho, reference_point);
        options.tolerance = tolerance;
        py::gil_scoped_release release;
        return test.test(contacts, options);
      },
      py::arg("id"), py::arg("positions"), py::arg("normals"), py::arg("mu") = 0.5, py::arg("edges") = 8,
      py::arg("approximation") = py::none(), py::arg("rho") = py::none(), py::arg("reference_point") = py::none(),
      py::arg("object") = py::none(), py::arg("model") = wrench::ContactModel::HardFinger,
      py::arg("torsional_mu") = 0.0, py::arg("tolerance") = wrench::kForceClosureMargin,
      "Runs the registered test `id` (see closure_tests()) on N contacts: positions N x 3, normals N x 3 "
      "pointing INTO the object, mu a number or N values. rho: a length (default 1) or, with object=, a policy "
      "name (default 'max-radius'); reference_point: the torque origin (default the object's CM, else 0). "
      "Degenerate contacts give a status, not an exception; an unknown id or bad options raise InputError.");
}

}  // namespace inertigrasp::python
