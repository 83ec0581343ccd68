// Borst, Fischer & Hirzinger's task-wrench-space quality (ICRA 2004;
// docs/algorithms.md section 6), metric 'tws-ellipsoid'. The object wrench space
// (OWS) collects the wrenches w = (f, (p - CM) x f / rho) that unit
// disturbance forces f applied anywhere on the surface produce. It is
// approximated by the ellipsoid E = {w : w^T M^-1 w <= 1}; the quality is the
// largest k with k E inside the grasp wrench space W1 = {w : a_f . w <= b_f},
// which is
//     k* = min_f b_f / sqrt(a_f^T M a_f)    (a_f unit outward facet normals),
// equivalently the Ferrari-Canny Q1 of the hull of M^(-1/2) w_ij.
//
// Our choice of M (the implementer's, per Borst): the area-weighted second
// moment of the unit-normal-force wrenches over the surface,
//     M = (1 / A) int_S w(p) w(p)^T dA,  w(p) = (n(p), (p - CM) x n(p) / rho),
// with n the unit inward normal (the direction a finger pushes; the sign does
// not matter in w w^T). This is the limit of uniform surface sampling, and it
// is computed exactly, not sampled: w is affine on each triangle, so w w^T is
// quadratic and the three-edge-midpoint rule (weights A_t / 3) integrates it
// exactly. Friction forces are not included: disturbances are modelled as
// pushes along the normal. Sphere: M = diag(1/3, 1/3, 1/3, 0, 0, 0) (normals
// through the centre give no torque, E is flat and facets whose normals have
// no force part never limit k*). Cube of half-width a about its centre:
// M = diag(1/3, 1/3, 1/3, 2 a^2 / (9 rho^2) x 3).
//
// Computation: when M is well conditioned (smallest eigenvalue > 1e-9 x the
// largest), k* = epsilon_l1_fast(M^(-1/2) W) (microseconds); otherwise (e.g.
// a sphere) the formula above over qhull's facets of W1 (milliseconds).
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>
#include <inertigrasp/wrench/wrench_hull.hpp>

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace inertigrasp::quality {

using WrenchMoment = Eigen::Matrix<double, 6, 6>;

/// M as above, for a mesh with outward triangles (orientation only flips n,
/// which M does not see), the centre of mass `center_of_mass` and torque
/// scale rho. Zero-area triangles are skipped. Throws InputError for an
/// empty or zero-area mesh, bad indices, non-finite input or rho <= 0.
[[nodiscard]] WrenchMoment object_wrench_second_moment(const geometry::TriangleMesh& mesh,
                                                       const Eigen::Vector3d& center_of_mass, double rho);

/// min_f b_f / sqrt(a_f^T M a_f) over the facets (offset b_f, unit normal
/// a_f); facets where the ellipsoid has no extent (a^T M a <= 1e-300) are
/// skipped; +infinity when all are. The caller checks that the origin is
/// inside (otherwise k* = 0).
[[nodiscard]] double tws_ellipsoid_scale(const std::vector<wrench::HullFacet>& facets, const WrenchMoment& M);

}  // namespace inertigrasp::quality
