// The largest value of a distance function over a triangulated surface, by
// branch and bound (private; hausdorff.cpp measures with it, the
// decomposition's refinement decides with it).
//
// Two upper bounds of a distance function f on a triangle T are combined:
// - Lipschitz: f <= f(v_k) + |x - v_k| for every corner v_k, and where v_k
//   lies inside the target at distance r from its boundary, the ball of
//   radius r about it is inside too, so f <= max(0, |x - v_k| - r);
// - convex: f is at most the distance to any one convex part C of the
//   target (a piece, or one triangle of the solid's surface), and the
//   distance to a convex set is a convex function, whose maximum over T is
//   at a corner: f <= max_k d(v_k, C). The candidates C are the corners'
//   closest parts. A triangle lying inside one piece, or on one triangle of
//   the surface, is thereby settled without subdivision, so the work scales
//   with the number of surface triangles a face spans, not with its area
//   over the tolerance squared.
// A triangle whose bound is within `tolerance` of the best value found (or
// below `prune_below`) is discarded, the others are split in four.
#pragma once

#include <inertigrasp/geometry/ray_scene.hpp>
#include <inertigrasp/geometry/triangle_mesh.hpp>
#include <inertigrasp/simulation/hausdorff.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace inertigrasp::simulation::detail {

/// Distance from p to the triangle (a, b, c), by the triangle's Voronoi
/// regions (vertex, edge or face).
[[nodiscard]] double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                             const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// A distance value, the convex part closest to the point, the distance to
/// that part, and the radius of a ball about the point inside the target.
struct Sample {
  Eigen::Vector3d p;
  double f = 0.0;
  std::uint32_t part = 0;
  double to_part = 0.0;
  double clearance = 0.0;
};

/// f = distance to the solid bounded by a closed mesh (0 inside it); the
/// parts are its surface triangles.
struct SolidDistance {
  const geometry::RayScene& solid;
  double slack;  ///< distances below this count as 0

  [[nodiscard]] Sample operator()(const Eigen::Vector3d& p) const {
    const geometry::ClosestPoint c = solid.closest_point(p);
    if (c.distance <= slack) return {p, 0.0, c.triangle, c.distance, 0.0};
    if (solid.contains(p)) return {p, 0.0, c.triangle, c.distance, c.distance};
    return {p, c.distance, c.triangle, c.distance, 0.0};
  }
  /// Bounds f from above: f <= the distance to any surface triangle.
  [[nodiscard]] double to_part(const Eigen::Vector3d& p, std::uint32_t part) const {
    const geometry::TriangleMesh& mesh = solid.mesh();
    return point_triangle_distance(p, mesh.corner(part, 0), mesh.corner(part, 1), mesh.corner(part, 2));
  }
};

template <class Distance>
double triangle_bound(const Distance& distance, const Sample& a, const Sample& b, const Sample& c) {
  const double ab = (a.p - b.p).norm(), bc = (b.p - c.p).norm(), ca = (c.p - a.p).norm();
  auto from = [](const Sample& s, double reach) { return std::max(0.0, s.f + reach - s.clearance); };
  double bound = std::min({from(a, std::max(ab, ca)), from(b, std::max(ab, bc)), from(c, std::max(bc, ca))});
  const std::array<std::uint32_t, 3> parts{a.part, b.part, c.part};
  for (std::size_t i = 0; i < 3; ++i) {
    if (std::find(parts.begin(), parts.begin() + static_cast<long>(i), parts[i]) != parts.begin() + static_cast<long>(i))
      continue;  // already tried
    double worst = 0.0;
    for (const Sample* s : {&a, &b, &c}) {
      worst = std::max(worst, s->part == parts[i] ? s->to_part : distance.to_part(s->p, parts[i]));
      if (worst >= bound) break;
    }
    bound = std::min(bound, worst);
  }
  return bound;
}

struct MaximiseLimits {
  double tolerance = 0.0;  ///< width of the bracket
  double prune_below = 0.0;  ///< triangles bounded by this need no split
  double stop_above = std::numeric_limits<double>::infinity();  ///< stop once a value exceeds this
};

/// sup of f over the surface, bracketed; `budget` evaluations at most
/// (decremented). With prune_below or stop_above set, the bracket answers
/// "is the supremum above the threshold" rather than bounding it tightly.
template <class Distance>
DistanceBracket maximise(const geometry::TriangleMesh& surface, const Distance& distance, const MaximiseLimits& limits,
                         std::size_t& budget) {
  DistanceBracket best;
  auto evaluate = [&](const Eigen::Vector3d& p) {
    const Sample s = distance(p);
    ++best.evaluations;
    if (budget > 0) --budget;
    if (s.f > best.lower) {
      best.lower = s.f;
      best.where = p;
    }
    return s;
  };
  auto threshold = [&] { return std::max(best.lower + limits.tolerance, limits.prune_below); };
  std::vector<Sample> at_vertex(surface.num_vertices());
  std::vector<char> used(surface.num_vertices(), 0);
  for (const geometry::Triangle& t : surface.triangles)
    for (const geometry::Index v : t) used[v] = 1;
  for (std::size_t v = 0; v < surface.num_vertices(); ++v)
    if (used[v]) {
      at_vertex[v] = evaluate(surface.vertices[v]);
      if (best.lower > limits.stop_above) {
        best.upper = std::numeric_limits<double>::infinity();
        return best;
      }
    }

  struct Item {
    Sample a, b, c;
    double bound;
  };
  std::vector<Item> stack;
  for (const geometry::Triangle& t : surface.triangles) {
    const Sample &a = at_vertex[t[0]], &b = at_vertex[t[1]], &c = at_vertex[t[2]];
    const double bound = triangle_bound(distance, a, b, c);
    if (bound > threshold()) stack.push_back({a, b, c, bound});
  }
  while (!stack.empty() && budget >= 3 && best.lower <= limits.stop_above) {
    const Item item = stack.back();
    stack.pop_back();
    if (item.bound <= threshold()) continue;
    const Sample ab = evaluate(0.5 * (item.a.p + item.b.p)), bc = evaluate(0.5 * (item.b.p + item.c.p)),
                 ca = evaluate(0.5 * (item.c.p + item.a.p));
    for (const auto& [x, y, z] : {std::array{item.a, ab, ca}, std::array{ab, item.b, bc}, std::array{ca, bc, item.c},
                                  std::array{ab, bc, ca}}) {
      const double bound = triangle_bound(distance, x, y, z);
      if (bound > threshold()) stack.push_back({x, y, z, bound});
    }
  }
  best.upper = threshold();
  for (const Item& item : stack) best.upper = std::max(best.upper, item.bound);
  return best;
}

}  // namespace inertigrasp::simulation::detail
