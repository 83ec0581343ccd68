// Fuzz target: every registered quality metric on arbitrary contact sets
// (docs/reliability.md). Input: one flags byte, then a contact set (fuzz_contacts.hpp).
//   flags bit 0: also run the exact metrics (CGAL Epeck_d hulls take about
//                0.15 s at 3 contacts x 8 edges, so only on sets of at most
//                32 primitive wrenches, fuzz_contacts.hpp);
//   flags bits 1-2: the object: 0 none, 1 and 2 the cube [-1, 1]^3 (mesh,
//                mass 8, size 2 sqrt 3, distance to the nearest cube edge),
//                2 also with the torque reference point at the cube's CM,
//                3 the cube with a precomputed OWS second moment.
// The contract checked (quality/quality_metric.hpp, "Error tiers"):
//  - evaluate() throws InputError exactly when the conventions are invalid
//    and nothing else ever; why_not_applicable() never throws;
//  - the result names its metric; NotApplicable exactly when
//    why_not_applicable() says so; unusable contacts (contact_problem())
//    are never Decided; a Decided value is finite;
//  - the three epsilon-l1 implementations agree (to 1e-7 of the largest
//    primitive wrench) whenever they decide a well-scaled input.
#include "fuzz_check.hpp"
#include "fuzz_contacts.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/quality/quality_metric.hpp>
#include <inertigrasp/quality/tws_ellipsoid.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

namespace {

using namespace inertigrasp;

geometry::TriangleMesh cube_mesh() {
  geometry::TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) mesh.vertices.emplace_back(i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({geometry::Index(q[0]), geometry::Index(q[1]), geometry::Index(q[2])});
    mesh.triangles.push_back({geometry::Index(q[0]), geometry::Index(q[2]), geometry::Index(q[3])});
  }
  return mesh;
}

/// Distance from p to the nearest edge line of the cube [-1, 1]^3 (edges
/// are where two coordinates are +-1).
double distance_to_cube_edge(const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = (p.cwiseAbs().array() - 1.0).matrix();
  return std::min({std::hypot(d.x(), d.y()), std::hypot(d.y(), d.z()), std::hypot(d.x(), d.z())});
}

struct CubeObject {
  geometry::TriangleMesh mesh = cube_mesh();
  quality::ObjectContext plain;
  quality::ObjectContext with_moment;
  CubeObject() {
    plain.mesh = &mesh;
    plain.mass = 8.0;
    plain.inertia = Eigen::Matrix3d::Identity() * (16.0 / 3.0);  // m (a^2 + b^2) / 12, sides 2
    plain.size = 2.0 * std::sqrt(3.0);
    plain.distance_to_feature = distance_to_cube_edge;
    with_moment = plain;
  }
};

const CubeObject& cube() {
  static const CubeObject object;
  return object;
}

bool is_epsilon_l1(std::string_view id) { return id.starts_with("epsilon-l1/"); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::FuzzBytes in(data, size);
  const std::uint8_t flags = in.byte();
  const bool run_exact = flags & 1;
  const int object_mode = (flags >> 1) & 3;
  fuzz::FuzzGrasp grasp = fuzz::decode_grasp(in);

  quality::ObjectContext object;
  quality::QualityOptions options;
  options.conventions = grasp.conventions;
  if (object_mode != 0) {
    object = cube().plain;
    if (object_mode >= 2) options.conventions.reference_point = Eigen::Vector3d::Zero();
    if (object_mode == 3 && grasp.conventions_valid) {
      // Computed with the options' CM and rho, as ObjectContext requires.
      object.ows_second_moment = quality::object_wrench_second_moment(cube().mesh, Eigen::Vector3d::Zero(),
                                                                     options.conventions.rho.value);
    }
    options.object = &object;
  }
  // Recomputed: objects 2 and 3 replace the decoded reference point.
  const double rho = options.conventions.rho.value;
  const bool conventions_valid = options.conventions.cone.edges >= 3 && std::isfinite(rho) && rho > 0.0 &&
                                 options.conventions.reference_point.allFinite();
  const bool unusable = wrench::contacts_problem(grasp.contacts).has_value();

  std::map<std::string_view, double> epsilon_l1;
  for (const quality::QualityMetric* metric : quality::quality_metrics()) {
    const quality::QualityCapabilities caps = metric->capabilities();
    if (caps.exact && !(run_exact && fuzz::primitive_wrench_count(grasp) <= fuzz::kMaxExactHullWrenches)) continue;
    const std::optional<std::string> why_not = metric->why_not_applicable(grasp.contacts, options);
    quality::QualityResult result;
    try {
      result = metric->evaluate(grasp.contacts, options);
    } catch (const InputError& error) {
      FUZZ_CHECK(!conventions_valid, metric->id() << " threw InputError on valid options: " << error.what());
      continue;
    }
    FUZZ_CHECK(conventions_valid, metric->id() << " accepted invalid options (edges "
                                               << options.conventions.cone.edges << ", rho "
                                               << options.conventions.rho.value << ")");
    FUZZ_CHECK(result.metric == metric->id(), "result.metric '" << result.metric << "' from " << metric->id());
    FUZZ_CHECK((result.status == quality::QualityStatus::NotApplicable) == why_not.has_value(),
               metric->id() << ": status " << to_string(result.status) << " but why_not_applicable "
                            << (why_not ? *why_not : std::string("(none)")) << "; reason " << result.reason);
    if (unusable)
      FUZZ_CHECK(!result.decided(), metric->id() << " decided " << result.value << " on unusable contacts");
    if (result.decided()) {
      FUZZ_CHECK(std::isfinite(result.value), metric->id() << " decided a non-finite value " << result.value);
      if (is_epsilon_l1(metric->id())) epsilon_l1.emplace(metric->id(), result.value);
    }
  }

  if (grasp.nice && !unusable && epsilon_l1.size() >= 2) {
    const wrench::WrenchSet set = wrench::primitive_wrenches(grasp.contacts, options.conventions);
    const double scale = set.wrenches.cols() > 0 ? set.wrenches.colwise().norm().maxCoeff() : 0.0;
    const auto& [first_id, first_value] = *epsilon_l1.begin();
    for (const auto& [id, value] : epsilon_l1)
      FUZZ_CHECK(std::abs(value - first_value) <= 1e-7 * std::max(scale, 1.0),
                 id << " = " << value << " but " << first_id << " = " << first_value << " (largest wrench "
                    << scale << ")");
  }
  return 0;
}
