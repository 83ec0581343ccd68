// hausdorff_distance() (hausdorff.hpp): the two one-sided suprema by the
// branch and bound of surface_maximum.hpp.
#include "surface_maximum.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/ray_scene.hpp>
#include <inertigrasp/simulation/hausdorff.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace inertigrasp::simulation {
namespace detail {

double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

}  // namespace detail

namespace {

using detail::point_triangle_distance;
using detail::Sample;

/// A convex piece as half-spaces n.x <= d (n unit), with its box.
struct Cell {
  const geometry::TriangleMesh* hull = nullptr;
  std::vector<Eigen::Vector4d> planes;
  geometry::Box3 box;

  bool contains(const Eigen::Vector3d& p, double slack) const {
    if ((p.array() < box.min.array() - slack).any() || (p.array() > box.max.array() + slack).any()) return false;
    for (const Eigen::Vector4d& plane : planes)
      if (plane.head<3>().dot(p) - plane.w() > slack) return false;
    return true;
  }
  double distance(const Eigen::Vector3d& p, double slack) const {
    if (contains(p, slack)) return 0.0;
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < hull->num_triangles(); ++f)
      d = std::min(d, point_triangle_distance(p, hull->corner(f, 0), hull->corner(f, 1), hull->corner(f, 2)));
    return d;
  }
};

Cell make_cell(const geometry::TriangleMesh& hull) {
  Cell cell;
  cell.hull = &hull;
  cell.box = bounding_box(hull);
  for (std::size_t f = 0; f < hull.num_triangles(); ++f) {
    const Eigen::Vector3d n = geometry::unit_normal(hull, f);
    if (n.isZero()) continue;
    cell.planes.emplace_back(n.x(), n.y(), n.z(), n.dot(hull.corner(f, 0)));
  }
  return cell;
}

/// f = distance to the union of the pieces (0 inside one).
struct ToPieces {
  const std::vector<Cell>& cells;
  const geometry::RayScene& boundaries;           ///< every piece's triangles
  const std::vector<std::uint32_t>& piece_of_triangle;
  double slack;

  Sample operator()(const Eigen::Vector3d& p) const {
    for (std::size_t k = 0; k < cells.size(); ++k)
      if (cells[k].contains(p, slack)) return {p, 0.0, static_cast<std::uint32_t>(k), 0.0, 0.0};
    const geometry::ClosestPoint c = boundaries.closest_point(p);
    return {p, c.distance, piece_of_triangle[c.triangle], c.distance, 0.0};
  }
  double to_part(const Eigen::Vector3d& p, std::uint32_t part) const { return cells[part].distance(p, slack); }
};

/// Everything the pieces' triangles form together, as one mesh, and which
/// piece each triangle came from.
geometry::TriangleMesh union_of_boundaries(std::span<const ConvexPiece> pieces,
                                           std::vector<std::uint32_t>& piece_of_triangle) {
  geometry::TriangleMesh all;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const auto base = static_cast<geometry::Index>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), pieces[k].hull.vertices.begin(), pieces[k].hull.vertices.end());
    for (const geometry::Triangle& t : pieces[k].hull.triangles) {
      all.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
      piece_of_triangle.push_back(static_cast<std::uint32_t>(k));
    }
  }
  return all;
}

}  // namespace

HausdorffResult hausdorff_distance(const geometry::TriangleMesh& solid, std::span<const ConvexPiece> pieces,
                                   const HausdorffOptions& options) {
  if (!(std::isfinite(options.tolerance) && options.tolerance > 0.0))
    throw InputError("Hausdorff tolerance " + std::to_string(options.tolerance) + " (accepted: a finite number > 0)");
  if (options.max_evaluations < 1) throw InputError("Hausdorff max_evaluations 0 (accepted: an integer >= 1)");
  if (solid.empty()) throw InputError("Hausdorff distance of an empty solid");
  if (pieces.empty()) throw InputError("Hausdorff distance to an empty decomposition");
  const auto start = std::chrono::steady_clock::now();

  const double size = bounding_box(solid).extent().maxCoeff();
  const double tolerance = options.tolerance * size;
  const double slack = 1e-9 * size;  // a point on a face plane counts as inside
  const geometry::RayScene solid_scene{geometry::TriangleMesh(solid)};
  std::vector<std::uint32_t> piece_of_triangle;
  const geometry::RayScene pieces_scene{union_of_boundaries(pieces, piece_of_triangle)};
  std::vector<Cell> cells;
  cells.reserve(pieces.size());
  for (const ConvexPiece& piece : pieces) cells.push_back(make_cell(piece.hull));

  HausdorffResult result;
  std::size_t budget = options.max_evaluations;
  const detail::MaximiseLimits limits{tolerance};
  result.uncovered = detail::maximise(solid, ToPieces{cells, pieces_scene, piece_of_triangle, slack}, limits, budget);
  result.excess = detail::maximise(pieces_scene.mesh(), detail::SolidDistance{solid_scene, slack}, limits, budget);
  result.evaluations = result.uncovered.evaluations + result.excess.evaluations;
  result.budget_exhausted = budget < 3;
  result.lower = std::max(result.uncovered.lower, result.excess.lower);
  result.upper = std::max(result.uncovered.upper, result.excess.upper);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace inertigrasp::simulation
