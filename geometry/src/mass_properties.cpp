// mass_properties(): input checks, the recentring that keeps far-away solids
// accurate, dispatch to one of the two integrators, density/mass, and the
// parallel-axis shift to the centre of mass (docs/algorithms.md section 1).
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/mass_properties.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace inertigrasp::geometry {
namespace {

std::string format(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

// Bounding box of the referenced vertices in the same pass that checks the
// indices and finiteness (one pass instead of validate() + bounding_box()).
// On any problem, validate() rethrows it with its usual message.
Box3 checked_bounding_box(const TriangleMesh& mesh) {
  const std::size_t n = mesh.vertices.size();
  Box3 box;
  box.min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  box.max = -box.min;
  bool ok = true;
  for (const Triangle& tri : mesh.triangles) {
    for (const Index v : tri) {
      if (v >= n || !mesh.vertices[v].allFinite()) {
        ok = false;
        break;
      }
      box.min = box.min.cwiseMin(mesh.vertices[v]);
      box.max = box.max.cwiseMax(mesh.vertices[v]);
    }
    if (!ok) break;
  }
  if (!ok) {
    validate(mesh, "mass_properties: mesh");
    throw InputError("mass_properties: mesh has an invalid triangle index or vertex");  // not reached
  }
  return box;
}

double checked_density_or_mass(const std::optional<double>& value, const char* name) {
  if (!value) return 0.0;
  if (!std::isfinite(*value) || *value <= 0.0)
    throw InputError(std::string("mass_properties: ") + name + " = " + format(*value) +
                     " is not accepted: it must be finite and > 0");
  return *value;
}

}  // namespace

const char* to_string(MassMethod method) {
  switch (method) {
    case MassMethod::Mirtich:
      return "mirtich";
    case MassMethod::SignedTetrahedra:
      return "signed-tetrahedra";
  }
  return "unknown";
}

VolumeIntegrals volume_integrals(const TriangleMesh& mesh, MassMethod method, const Eigen::Vector3d& origin) {
  validate(mesh, "volume_integrals: mesh");
  if (!origin.allFinite()) throw InputError("volume_integrals: the origin must be finite");
  switch (method) {
    case MassMethod::Mirtich:
      return detail::mirtich_volume_integrals(mesh, origin);
    case MassMethod::SignedTetrahedra:
      return detail::tetrahedra_volume_integrals(mesh, origin);
  }
  throw InputError("volume_integrals: unknown MassMethod value " + std::to_string(static_cast<int>(method)));
}

MassProperties mass_properties(const TriangleMesh& mesh, const MassOptions& options) {
  // Options first: they are cheap and their errors should not hide behind mesh errors.
  if (options.density && options.mass)
    throw InputError("mass_properties: both density and mass are set; set at most one (neither means density 1)");
  const double given_density = checked_density_or_mass(options.density, "density");
  const double given_mass = checked_density_or_mass(options.mass, "mass");
  if (!(options.max_closure_error >= 0.0))
    throw InputError("mass_properties: max_closure_error = " + format(options.max_closure_error) +
                     " is not accepted: it must be >= 0 (infinity disables the check)");
  if (!(options.repeated_moment_tolerance >= 0.0 && options.repeated_moment_tolerance < 1.0))
    throw InputError("mass_properties: repeated_moment_tolerance = " + format(options.repeated_moment_tolerance) +
                     " is not accepted: it must be in [0, 1)");
  if (options.method != MassMethod::Mirtich && options.method != MassMethod::SignedTetrahedra)
    throw InputError("mass_properties: unknown MassMethod value " +
                     std::to_string(static_cast<int>(options.method)));

  if (mesh.empty()) throw InputError("mass_properties: the mesh has no triangles, so it bounds no solid");
  const Box3 box = checked_bounding_box(mesh);
  const Eigen::Vector3d extent = box.extent();
  const double diagonal = extent.norm();
  const std::string zero_volume_message =
      "mass_properties: volume is zero: the mesh does not bound a solid (flat, collapsed or empty); "
      "bbox diagonal = " + format(diagonal);
  if (diagonal == 0.0) throw InputError(zero_volume_message);
  // Second moments scale as length^5: keep that inside the normal double range.
  const double diagonal5 = std::pow(diagonal, 5);
  if (!std::isfinite(diagonal5) || diagonal5 < std::numeric_limits<double>::min())
    throw InputError("mass_properties: bbox diagonal = " + format(diagonal) +
                     " is out of range: second moments (length^5) would leave double range; "
                     "accepted: about 1e-60 to 1e60, rescale the mesh");

  // Integrate about the bbox centre, not the world origin: moments about a
  // far origin cancel catastrophically in the shift to the CM.
  const Eigen::Vector3d centre = box.min + 0.5 * extent;
  VolumeIntegrals integrals = options.method == MassMethod::Mirtich
                                  ? detail::mirtich_volume_integrals(mesh, centre)
                                  : detail::tetrahedra_volume_integrals(mesh, centre);

  MassProperties result;
  result.method = options.method;
  result.closure_error = integrals.vector_area.norm() / (diagonal * diagonal);
  if (!(result.closure_error <= options.max_closure_error))
    throw InputError("mass_properties: mesh is not closed or not consistently oriented: closure error " +
                     format(result.closure_error) + " > max_closure_error " + format(options.max_closure_error) +
                     " (the volume would depend on the origin); repair it first");

  result.signed_volume = integrals.volume;
  if (!(std::abs(integrals.volume) >= 1e-12 * diagonal * diagonal * diagonal))
    throw InputError(zero_volume_message + ", |signed volume| = " + format(integrals.volume));
  if (integrals.volume < 0.0) {
    if (!options.allow_inverted)
      throw InputError("mass_properties: inverted (inward-facing) mesh: signed volume " +
                       format(integrals.volume) + " < 0; repair/orient it first (or set allow_inverted)");
    // Reversing every triangle negates every integral.
    integrals.volume = -integrals.volume;
    integrals.first = -integrals.first;
    integrals.second = -integrals.second;
    result.inverted = true;
  }

  const double volume = integrals.volume;
  result.volume = volume;
  result.density = options.mass ? given_mass / volume : (options.density ? given_density : 1.0);
  result.mass = options.mass ? given_mass : result.density * volume;

  // Parallel-axis shift of the second moment from the bbox centre to the CM:
  // S_c = S_o - V d d^T with d = c - o (small, so nothing cancels badly).
  const Eigen::Vector3d offset = integrals.first / volume;
  result.center_of_mass = centre + offset;
  Eigen::Matrix3d second_about_cm = integrals.second - volume * offset * offset.transpose();
  second_about_cm = 0.5 * (second_about_cm + second_about_cm.transpose()).eval();
  result.inertia = result.density * (second_about_cm.trace() * Eigen::Matrix3d::Identity() - second_about_cm);
  if (!(result.density > 0.0) || !std::isfinite(result.mass) || !result.inertia.allFinite())
    throw InputError("mass_properties: density " + format(result.density) + " times volume " + format(volume) +
                     " leaves double range (mass or inertia not finite, or density zero); use units closer to 1");
  result.principal = principal_frame(result.inertia, options.repeated_moment_tolerance);
  return result;
}

}  // namespace inertigrasp::geometry
