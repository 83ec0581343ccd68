// Mass properties of a closed, outward-oriented triangle mesh of uniform
// density: volume, mass, centre of mass (CM), inertia tensor about the CM and
// its principal frame. The grasp planner of the seed paper (section III.2,
// eqs. 1-3) seeds its grasp frames with the CM and the principal axes of
// inertia; it computes them with Mirtich's algorithm, which is the reference
// method here. Signed tetrahedra (Eberly; Kallay 2006) are the independent
// second implementation. Conventions and closed-form test values:
// docs/algorithms.md section 1.
//
// Conventions:
// - Units: lengths in the mesh's units (metres for the planner); density in
//   mass per cubed length; inertia in mass times squared length.
// - `inertia` is the standard tensor about the CM, I = tr(S) E - S with
//   S = rho * int (x - c)(x - c)^T dV, i.e. the paper's
//   T = [[Ixx, -Ixy, -Ixz], [-Iyx, Iyy, -Iyz], [-Izx, -Izy, Izz]] with the
//   products of inertia Ixy = rho * int (x - cx)(y - cy) dV.
// - Both methods integrate about a point near the solid (the bbox centre) and
//   shift the results back, so a solid far from the origin keeps ~1e-12
//   relative accuracy (integrating about the origin loses 3-5 digits at 1e3).
// - Cost: two O(F) passes (checks + bbox, then the integrals), no allocation;
//   Mirtich's projections cost a few times the signed tetrahedra
//   (bench/mass_properties_bench.cpp; docs/performance.md).
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <Eigen/Core>

#include <optional>

namespace inertigrasp::geometry {

enum class MassMethod {
  Mirtich,           ///< Mirtich 1996 projection integrals (the paper's reference)
  SignedTetrahedra,  ///< one signed tetrahedron (origin, a, b, c) per triangle
};

/// "mirtich" or "signed-tetrahedra".
[[nodiscard]] const char* to_string(MassMethod method);

struct MassOptions {
  MassMethod method = MassMethod::Mirtich;
  /// At most one of density and mass; neither means density 1. Each must be
  /// finite and > 0.
  std::optional<double> density;
  std::optional<double> mass;
  /// Relative tolerance under which two principal moments count as equal
  /// (see principal_frame()).
  double repeated_moment_tolerance = 1e-9;
  /// A globally inward-facing mesh has negative signed volume. By default
  /// that is an InputError (the repair step orients meshes outward first);
  /// when true, the orientation is flipped here and `inverted` is reported.
  bool allow_inverted = false;
  /// Upper bound on closure_error (see MassProperties). A mesh above it is
  /// open or inconsistently oriented and its volume depends on the origin:
  /// InputError. Infinity disables the check.
  double max_closure_error = 1e-8;
};

/// Principal moments and axes of an inertia tensor. `axes` is the rotation
/// R_OP of the principal frame P in the object frame O: with the CM c,
/// x_O = c + R_OP x_P, and R_OP^T I R_OP = diag(moments).
struct PrincipalFrame {
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();       ///< ascending
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();      ///< column k: axis of moments[k]; det = +1
  int distinct_moments = 3;                                ///< 3, 2 or 1
};

struct MassProperties {
  double volume = 0.0;          ///< > 0 (the flipped value when `inverted`)
  double signed_volume = 0.0;   ///< as integrated, before any flip: < 0 when inverted
  double density = 0.0;
  double mass = 0.0;
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the CM, world axes
  PrincipalFrame principal;
  MassMethod method = MassMethod::Mirtich;
  bool inverted = false;        ///< the mesh was inward-facing and allow_inverted flipped it
  /// |sum of triangle area vectors| / bbox_diagonal^2: ~1e-16 for a closed,
  /// consistently oriented mesh. A necessary (not sufficient) closure test:
  /// the volume of a surface with holes changes with the integration origin
  /// exactly by that vector area.
  double closure_error = 0.0;
};

/// Mass properties of `mesh` (indices valid, vertices finite, closed,
/// triangles counter-clockwise seen from outside). Throws InputError for an
/// empty mesh, bad indices, non-finite vertices, a bad density/mass/option,
/// a zero volume (|V| < 1e-12 bbox_diagonal^3: flat or empty solid), an
/// inverted mesh (unless allow_inverted), closure_error above the option,
/// or coordinates whose fifth power leaves double range. Degenerate
/// (zero-area) triangles are allowed and contribute nothing.
[[nodiscard]] MassProperties mass_properties(const TriangleMesh& mesh, const MassOptions& options = {});

/// Principal moments (ascending) and axes (columns of a rotation, det = +1)
/// of a symmetric 3x3 tensor; only its symmetric part is used.
/// Canonical axes: for a simple moment, the eigenvector with its
/// largest-magnitude component made positive; the third axis is flipped if
/// that leaves det < 0. Moments with |l_i - l_j| <= relative_tolerance *
/// max|l| count as one repeated moment, whose eigenspace has no preferred
/// basis: a repeated pair gets the normalized projection of the world axis
/// closest to its plane, then the vector completing a right-handed frame;
/// three equal moments give the identity. Components within 1e-9 of each
/// other count as tied, and ties go to the lowest index (so a box turned by
/// exactly 45 degrees gets stable axes).
/// Throws InputError for a non-finite tensor or a tolerance outside [0, 1).
[[nodiscard]] PrincipalFrame principal_frame(const Eigen::Matrix3d& inertia, double relative_tolerance = 1e-9);

/// Unit-density integrals over the solid bounded by a mesh, about `origin`:
/// V = int dV, first = int (x - o) dV, second = int (x - o)(x - o)^T dV.
/// Also the sum of triangle area vectors (zero for a closed mesh).
struct VolumeIntegrals {
  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  Eigen::Vector3d vector_area = Eigen::Vector3d::Zero();
};

/// The raw integrals behind mass_properties(), for callers that want their
/// own origin (e.g. to show that an open mesh's volume depends on it).
/// Validates indices and finiteness (InputError) but nothing else.
[[nodiscard]] VolumeIntegrals volume_integrals(const TriangleMesh& mesh, MassMethod method,
                                               const Eigen::Vector3d& origin);

namespace detail {
// The two implementations, unchecked: indices must be valid. One pass over
// the triangles, no allocation. mass_mirtich.cpp, mass_tetrahedra.cpp.
[[nodiscard]] VolumeIntegrals mirtich_volume_integrals(const TriangleMesh& mesh, const Eigen::Vector3d& origin);
[[nodiscard]] VolumeIntegrals tetrahedra_volume_integrals(const TriangleMesh& mesh, const Eigen::Vector3d& origin);
}  // namespace detail

}  // namespace inertigrasp::geometry
