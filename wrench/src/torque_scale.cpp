#include <inertigrasp/core/error.hpp>
#include <inertigrasp/wrench/torque_scale.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace inertigrasp::wrench {

const char* to_string(TorqueScalePolicy policy) {
  switch (policy) {
    case TorqueScalePolicy::MaxRadius: return "max-radius";
    case TorqueScalePolicy::BoundingBoxMedian: return "bbox-median";
    case TorqueScalePolicy::Gyration: return "gyration";
    case TorqueScalePolicy::Given: return "given";
  }
  return "unknown";
}

std::optional<TorqueScalePolicy> parse_torque_scale_policy(const std::string& text) {
  if (text == "max-radius") return TorqueScalePolicy::MaxRadius;
  if (text == "bbox-median") return TorqueScalePolicy::BoundingBoxMedian;
  if (text == "gyration") return TorqueScalePolicy::Gyration;
  return std::nullopt;
}

TorqueScale given_torque_scale(double rho) {
  if (!std::isfinite(rho) || rho <= 0.0) {
    std::ostringstream out;
    out << "torque scale rho = " << rho << " (accepted: a finite length > 0)";
    throw InputError(out.str());
  }
  return {TorqueScalePolicy::Given, rho};
}

TorqueScale torque_scale(TorqueScalePolicy policy, const geometry::TriangleMesh& mesh,
                         const Eigen::Vector3d& center_of_mass, const Eigen::Matrix3d& inertia_about_cm,
                         double mass) {
  if (mesh.empty()) throw InputError("torque scale: the mesh has no triangles");
  // Non-finite inputs would only surface as "rho is not positive"; name them.
  if (!center_of_mass.allFinite())
    throw InputError("torque scale: the centre of mass is not finite (accepted: three finite coordinates)");
  if (policy == TorqueScalePolicy::Gyration && (!inertia_about_cm.allFinite() || !std::isfinite(mass)))
    throw InputError("torque scale 'gyration': the inertia and the mass must be finite");
  double rho = 0.0;
  switch (policy) {
    case TorqueScalePolicy::MaxRadius:
      for (const auto& t : mesh.triangles)
        for (auto v : t) rho = std::max(rho, (mesh.vertices[v] - center_of_mass).norm());
      break;
    case TorqueScalePolicy::BoundingBoxMedian: {
      const Eigen::Vector3d e = geometry::bounding_box(mesh).extent();
      std::array<double, 3> extents{e.x(), e.y(), e.z()};
      std::sort(extents.begin(), extents.end());
      rho = extents[1];
      break;
    }
    case TorqueScalePolicy::Gyration:
      if (!(mass > 0.0)) throw InputError("torque scale 'gyration' needs a positive mass");
      rho = std::sqrt(inertia_about_cm.trace() / (2.0 * mass));
      break;
    case TorqueScalePolicy::Given:
      throw InputError("torque scale 'given' needs a value: use given_torque_scale(rho)");
  }
  if (!std::isfinite(rho) || rho <= 0.0)
    throw InputError(std::string("torque scale '") + to_string(policy) + "' is not positive for this object");
  return {policy, rho};
}

}  // namespace inertigrasp::wrench
