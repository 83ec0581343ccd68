// Borst's TWS ellipsoid quality: M from the surface, k* from the qhull facets
// of W1. See tws_ellipsoid.hpp.
#include "metric_support.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/quality/epsilon.hpp>
#include <inertigrasp/quality/tws_ellipsoid.hpp>
#include <inertigrasp/wrench/torque_scale.hpp>
#include <inertigrasp/wrench/wrench_hull.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>

namespace inertigrasp::quality {

WrenchMoment object_wrench_second_moment(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& center_of_mass,
                                         double rho) {
  if (mesh.empty()) throw InputError("object wrench second moment: the mesh has no triangles");
  geometry::validate(mesh, "object wrench second moment");
  if (!center_of_mass.allFinite()) throw InputError("object wrench second moment: the centre of mass is not finite");
  rho = wrench::given_torque_scale(rho).value;

  WrenchMoment sum = WrenchMoment::Zero();
  double area = 0.0;
  for (std::size_t f = 0; f < mesh.num_triangles(); ++f) {
    const Eigen::Vector3d area_vector = geometry::area_vector(mesh, f);
    const double twice_area = area_vector.norm();
    if (!(twice_area > 0.0)) continue;
    const Eigen::Vector3d n = -area_vector / twice_area;  // inward
    const double a = 0.5 * twice_area;
    for (int k = 0; k < 3; ++k) {
      // Edge midpoints: exact for the quadratic integrand w w^T.
      const Eigen::Vector3d mid = 0.5 * (mesh.corner(f, k) + mesh.corner(f, (k + 1) % 3));
      wrench::Wrench w;
      w << n, (mid - center_of_mass).cross(n) / rho;
      sum += (a / 3.0) * w * w.transpose();
    }
    area += a;
  }
  if (!(area > 0.0)) throw InputError("object wrench second moment: the mesh has zero surface area");
  return sum / area;
}

double tws_ellipsoid_scale(const std::vector<wrench::HullFacet>& facets, const WrenchMoment& M) {
  double k = std::numeric_limits<double>::infinity();
  for (const auto& facet : facets) {
    const double extent2 = facet.normal.dot(M * facet.normal);
    if (extent2 <= 1e-300) continue;
    k = std::min(k, facet.offset / std::sqrt(extent2));
  }
  return k;
}

namespace detail {
namespace {

void compute_tws(std::span<const wrench::Contact> contacts, const QualityOptions& options, QualityResult& result) {
  const auto set = wrenches_or_status(contacts, options, result);
  if (!set) return;
  const ObjectContext& object = *options.object;
  WrenchMoment M;
  if (object.ows_second_moment) {
    M = *object.ows_second_moment;
  } else {
    try {
      M = object_wrench_second_moment(*object.mesh, options.conventions.reference_point,
                                      options.conventions.rho.value);
    } catch (const InputError& error) {
      set_status(result, QualityStatus::DegenerateInput, std::string("object mesh: ") + error.what());
      return;
    }
  }
  if (!M.allFinite()) {
    set_status(result, QualityStatus::DegenerateInput, "the object wrench second moment is not finite");
    return;
  }
  // Well-conditioned M (a solid with some torque spread): k* is Q1 of the
  // whitened wrenches M^(-1/2) w_ij, by the fast support-point epsilon. A
  // (nearly) singular M (sphere-like objects: no torque from surface pushes)
  // has no inverse square root: take min_f b_f / sqrt(a_f^T M a_f) over qhull's facets.
  const Eigen::SelfAdjointEigenSolver<WrenchMoment> eigen(M);
  const auto& lambda = eigen.eigenvalues();  // ascending
  if (lambda(5) > 0.0 && lambda(0) > 1e-9 * lambda(5)) {
    const EpsilonResult whitened = epsilon_l1_fast(eigen.operatorInverseSqrt() * set->wrenches);
    switch (whitened.status) {
      case EpsilonStatus::Ok: result.value = whitened.value; break;
      case EpsilonStatus::RankDeficient:
        set_status(result, QualityStatus::DegenerateInput, "the wrenches span no 6-D volume: " + whitened.reason);
        break;
      case EpsilonStatus::Failed: set_status(result, QualityStatus::Failed, whitened.reason); break;
    }
    return;
  }
  const wrench::WrenchHull hull = wrench::wrench_hull_qhull(set->wrenches);
  if (hull.status == wrench::HullStatus::RankDeficient) {
    set_status(result, QualityStatus::DegenerateInput, "the wrenches span no 6-D volume: " + hull.reason);
    return;
  }
  if (hull.status != wrench::HullStatus::Ok) {
    set_status(result, QualityStatus::Failed, hull.reason);
    return;
  }
  if (!hull.origin_strictly_inside) return;  // not force closure: no scale of E fits, k* = 0
  const double k = tws_ellipsoid_scale(hull.facets, M);
  if (!std::isfinite(k)) {
    set_status(result, QualityStatus::DegenerateInput, "the object wrench ellipsoid has no extent (M = 0)");
    return;
  }
  result.value = k;
}

QualityCapabilities capabilities() {
  QualityCapabilities caps;
  caps.min_contacts = 1;  // fewer than 2 hard contacts: rank < 6, reported as a status
  caps.needs_object_mesh = true;
  caps.summary = "largest scale of the object-wrench-space ellipsoid inside the grasp wrench space (Borst 2004)";
  return caps;
}

}  // namespace

const QualityMetric& tws_ellipsoid_metric() {
  static const BasicMetric metric("tws-ellipsoid", "1 (scale of the OWS ellipsoid)", Direction::HigherIsBetter,
                                  capabilities(), compute_tws);
  return metric;
}

}  // namespace detail
}  // namespace inertigrasp::quality
