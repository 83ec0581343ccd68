// principal_frame(): principal moments and a canonical right-handed frame of
// principal axes (docs/algorithms.md section 1, "Principal axes"). Eigen's solver
// returns eigenvectors of arbitrary sign, an eigenvector matrix that can be a
// reflection (it is for diag(6.5, 5, 2.5)), and an arbitrary basis of a
// repeated eigenvalue's eigenspace; the grasp planner builds grasp frames on
// these axes, so they are made unique here.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/mass_properties.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>

namespace inertigrasp::geometry {
namespace {

// Components of a unit vector closer than this count as tied. Exact ties
// are common (a box rotated by 45 degrees); without this, rounding noise in
// the eigensolver would pick the index and flip axes between runs on
// near-identical input.
constexpr double kTie = 1e-9;

// Makes the largest-magnitude component positive; among components tied
// for largest, the lowest index decides.
Eigen::Vector3d with_canonical_sign(const Eigen::Vector3d& axis) {
  const double largest = axis.cwiseAbs().maxCoeff();
  int k = 0;
  while (std::abs(axis[k]) < largest - kTie) ++k;
  return axis[k] < 0.0 ? Eigen::Vector3d(-axis) : axis;
}

// Unit vector of the plane orthogonal to `normal` (unit): the projection of
// the world axis closest to that plane, i.e. the one with the smallest
// |normal_k| (lowest index among ties).
Eigen::Vector3d canonical_in_plane_axis(const Eigen::Vector3d& normal) {
  const double smallest = normal.cwiseAbs().minCoeff();
  int k = 0;
  while (std::abs(normal[k]) > smallest + kTie) ++k;
  const Eigen::Vector3d world = Eigen::Vector3d::Unit(k);
  return (world - world.dot(normal) * normal).normalized();
}

}  // namespace

PrincipalFrame principal_frame(const Eigen::Matrix3d& inertia, double relative_tolerance) {
  if (!inertia.allFinite()) throw InputError("principal_frame: the inertia tensor has a non-finite entry (NaN or inf)");
  if (!(relative_tolerance >= 0.0 && relative_tolerance < 1.0))
    throw InputError("principal_frame: relative_tolerance = " + std::to_string(relative_tolerance) +
                     " is not accepted: it must be in [0, 1)");

  const Eigen::Matrix3d symmetric = 0.5 * (inertia + inertia.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(symmetric);
  // The iterative 3x3 solver does not fail on finite input; a failure would
  // be an internal bug, not bad input.
  if (solver.info() != Eigen::Success) throw std::logic_error("principal_frame: eigen decomposition failed");

  PrincipalFrame frame;
  frame.moments = solver.eigenvalues();  // ascending
  const Eigen::Matrix3d& vectors = solver.eigenvectors();
  const double scale = frame.moments.cwiseAbs().maxCoeff();
  const double tolerance = relative_tolerance * scale;
  const bool low_pair = frame.moments[1] - frame.moments[0] <= tolerance;
  const bool high_pair = frame.moments[2] - frame.moments[1] <= tolerance;

  if (low_pair && high_pair) {
    frame.distinct_moments = 1;
    frame.axes.setIdentity();
  } else if (low_pair) {
    // Axis 2 is unique; axes 0 and 1 span the plane orthogonal to it.
    frame.distinct_moments = 2;
    const Eigen::Vector3d unique = with_canonical_sign(vectors.col(2).normalized());
    const Eigen::Vector3d first = canonical_in_plane_axis(unique);
    frame.axes.col(0) = first;
    frame.axes.col(1) = unique.cross(first);  // so that col0 x col1 = col2
    frame.axes.col(2) = unique;
  } else if (high_pair) {
    frame.distinct_moments = 2;
    const Eigen::Vector3d unique = with_canonical_sign(vectors.col(0).normalized());
    const Eigen::Vector3d first = canonical_in_plane_axis(unique);
    frame.axes.col(0) = unique;
    frame.axes.col(1) = first;
    frame.axes.col(2) = unique.cross(first);
  } else {
    frame.distinct_moments = 3;
    for (int k = 0; k < 3; ++k) frame.axes.col(k) = with_canonical_sign(vectors.col(k));
    if (frame.axes.determinant() < 0.0) frame.axes.col(2) = -frame.axes.col(2);
  }
  return frame;
}

}  // namespace inertigrasp::geometry
