// Bindings of inertigrasp::quality: every registered quality metric by id
// (quality_metric.hpp), on contacts given as arrays, optionally with a
// GraspObject for the object-aware metrics (tws-ellipsoid,
// stability-border, size-normalised lengths). The ObjectContext is built per
// call (O(#triangles) for the object-wrench-space moment), so evaluate many
// metrics at once with evaluate_qualities(). The GIL is released while the
// metrics run.
#include "bindings.hpp"

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/quality/object_context.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

#include <optional>

namespace inertigrasp::python {

using namespace quality;

namespace {

const QualityMetric& metric_or_throw(const std::string& id) {
  if (const QualityMetric* metric = find_quality_metric(id)) return *metric;
  (void)evaluate_quality(id, {}, QualityOptions{});  // throws the library's InputError listing the ids
  throw InputError("unknown quality metric '" + id + "'");  // not reached
}

/// Evaluates `ids` (all registered metrics when empty) on the contacts.
std::vector<QualityResult> evaluate_many(const std::vector<std::string>& ids, const py::object& positions,
                                         const py::object& normals, const py::object& mu, int edges,
                                         const py::object& approximation, const py::object& rho,
                                         const py::object& reference_point, const py::object& object,
                                         wrench::ContactModel model, double torsional_mu) {
  std::vector<const QualityMetric*> metrics;
  if (ids.empty())
    for (const QualityMetric* q : quality_metrics()) metrics.push_back(q);
  for (const std::string& id : ids) metrics.push_back(&metric_or_throw(id));
  const std::vector<wrench::Contact> contacts = contacts_from_arrays(positions, normals, mu, model, torsional_mu);
  QualityOptions options;
  options.conventions = conventions_from(object, edges, approximation, rho, reference_point);
  std::optional<ObjectContext> context;
  const geometry::GraspObject* grasp_object = object.is_none() ? nullptr : &object.cast<const geometry::GraspObject&>();
  py::gil_scoped_release release;
  if (grasp_object) {
    context = make_object_context(*grasp_object, options.conventions);
    options.object = &*context;
  }
  std::vector<QualityResult> results;
  for (const QualityMetric* q : metrics) results.push_back(q->evaluate(contacts, options));
  return results;
}

}  // namespace

void bind_quality(py::module_& m) {
  RecordClass<QualityResult>(m, "QualityResult", "A quality metric's value with its status and conventions.")
      .field("value", &QualityResult::value, "The metric (see status; 0 or NaN when undecided, as documented).")
      .field("units", &QualityResult::units, "e.g. 'wrench (N, N m / rho)', 'm', '1'.")
      .property(
          "direction", [](const QualityResult& r) { return std::string(to_string(r.direction)); },
          "'higher-is-better' or 'lower-is-better'.")
      .property(
          "status", [](const QualityResult& r) { return std::string(to_string(r.status)); },
          "'decided', 'degenerate-input', 'not-applicable' or 'failed'.")
      .field("reason", &QualityResult::reason, "Why undecided (or a note); empty when decided.")
      .field("seconds", &QualityResult::seconds, "Wall time of the evaluation.")
      .field("metric", &QualityResult::metric, "Id of the metric.")
      .field("conventions", &QualityResult::conventions, "WrenchConventions used.")
      .property("decided", &QualityResult::decided, "status == 'decided'.")
      .done();

  m.def(
      "quality_metrics",
      [] {
        py::list metrics;
        for (const QualityMetric* q : quality_metrics()) {
          const QualityCapabilities c = q->capabilities();
          py::dict d;
          d["id"] = std::string(q->id());
          d["direction"] = std::string(to_string(q->direction()));
          d["units"] = std::string(q->units());
          d["min_contacts"] = c.min_contacts;
          d["max_contacts"] = c.max_contacts;
          d["needs_object_mesh"] = c.needs_object_mesh;
          d["needs_feature_distance"] = c.needs_feature_distance;
          d["uses_wrench_conventions"] = c.uses_wrench_conventions;
          d["exact"] = c.exact;
          d["summary"] = std::string(c.summary);
          metrics.append(d);
        }
        return metrics;
      },
      "Every registered quality metric, in registry order, as dicts (id, direction, units, capabilities).");

  const char* contact_doc =
      " Contacts: positions N x 3, normals N x 3 pointing INTO the object, mu a number or N values. rho: a "
      "length (default 1) or, with object=, a policy name (default 'max-radius'); reference_point: the torque "
      "origin (default the object's CM, else 0). object= (a GraspObject) enables the object-aware metrics. "
      "Degenerate contacts give a status; an unknown id or bad options raise InputError.";
  m.def(
      "evaluate_quality",
      [](const std::string& id, const py::object& positions, const py::object& normals, const py::object& mu,
         int edges, const py::object& approximation, const py::object& rho, const py::object& reference_point,
         const py::object& object, wrench::ContactModel model, double torsional_mu) {
        return evaluate_many({id}, positions, normals, mu, edges, approximation, rho, reference_point, object, model,
                             torsional_mu)
            .front();
      },
      py::arg("id"), py::arg("positions"), py::arg("normals"), py::arg("mu") = 0.5, py::arg("edges") = 8,
      py::arg("approximation") = py::none(), py::arg("rho") = py::none(), py::arg("reference_point") = py::none(),
      py::arg("object") = py::none(), py::arg("model") = wrench::ContactModel::HardFinger,
      py::arg("torsional_mu") = 0.0,
      (std::string("Evaluates the registered metric `id` (see quality_metrics()).") + contact_doc).c_str());
  m.def(
      "evaluate_qualities",
      [](const py::object& positions, const py::object& normals, const py::object& mu,
         const std::vector<std::string>& metrics, int edges, const py::object& approximation, const py::object& rho,
         const py::object& reference_point, const py::object& object, wrench::ContactModel model,
         double torsional_mu) {
        py::dict out;
        for (QualityResult& r : evaluate_many(metrics, positions, normals, mu, edges, approximation, rho,
                                              reference_point, object, model, torsional_mu))
          out[py::str(std::string(r.metric))] = py::cast(std::move(r));
        return out;
      },
      py::arg("positions"), py::arg("normals"), py::arg("mu") = 0.5,
      py::arg("metrics") = std::vector<std::string>{}, py::arg("edges") = 8, py::arg("approximation") = py::none(),
      py::arg("rho") = py::none(), py::arg("reference_point") = py::none(), py::arg("object") = py::none(),
      py::arg("model") = wrench::ContactModel::HardFinger, py::arg("torsional_mu") = 0.0,
      (std::string("{metric id: QualityResult} for `metrics` (default: every registered metric), sharing one "
                   "object context.") +
       contact_doc)
          .c_str());
}

}  // namespace inertigrasp::python
