// Polygon triangulation for the readers: ear clipping (Meisters' two-ears
// theorem: a simple polygon always has an ear, a convex corner whose
// triangle holds no other corner) in the plane orthogonal to the dominant
// axis of the polygon's Newell normal, which keeps the polygon's winding.
// Only reflex corners can lie inside a candidate ear, so only they are
// tested; a convex polygon costs O(n) per ear. A polygon without an ear
// (self-intersecting, or non-planar enough to fold in projection) or one that
// exhausts the work bound is finished as a fan and reported.
#include "import_internal.hpp"

#include <cmath>

namespace inertigrasp::geometry::import_detail {
namespace {

struct Point2 {
  double x, y;
};

double cross(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool same(const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }

/// p inside or on the boundary of the counter-clockwise triangle (a, b, c).
bool in_triangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

void fan(const Index* polygon, const std::vector<std::size_t>& corners, std::vector<Triangle>& out) {
  for (std::size_t k = 1; k + 1 < corners.size(); ++k)
    out.push_back({polygon[corners[0]], polygon[corners[k]], polygon[corners[k + 1]]});
}

}  // namespace

void triangulate_polygon(const std::vector<Eigen::Vector3d>& vertices, const Index* polygon, std::size_t n,
                         std::vector<Triangle>& out, bool& fanned) {
  fanned = false;
  if (n < 3) return;
  if (n == 3) {
    out.push_back({polygon[0], polygon[1], polygon[2]});
    return;
  }
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // Newell's method
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = vertices[polygon[i]];
    const Eigen::Vector3d& b = vertices[polygon[(i + 1) % n]];
    normal += Eigen::Vector3d((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                              (a.x() - b.x()) * (a.y() + b.y()));
  }
  std::vector<std::size_t> corners(n);
  for (std::size_t i = 0; i < n; ++i) corners[i] = i;
  Eigen::Index axis = 0;
  if (!(normal.cwiseAbs().maxCoeff(&axis) > 0.0)) {  // no area: the triangles will be degenerate anyway
    fan(polygon, corners, out);
    return;
  }
  // Drop the dominant axis; order the other two so that the projection keeps
  // the polygon counter-clockwise.
  Eigen::Index u = (axis + 1) % 3, v = (axis + 2) % 3;
  if (normal[axis] < 0.0) std::swap(u, v);
  std::vector<Point2> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = {vertices[polygon[i]][u], vertices[polygon[i]][v]};

  std::vector<std::size_t> prev(n), next(n);
  for (std::size_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  std::vector<char> reflex(n);
  const auto update = [&](std::size_t i) { reflex[i] = cross(p[prev[i]], p[i], p[next[i]]) <= 0.0; };
  for (std::size_t i = 0; i < n; ++i) update(i);

  const auto is_ear = [&](std::size_t i, std::size_t& work) {
    if (reflex[i]) return false;
    const std::size_t a = prev[i], c = next[i];
    for (std::size_t j = next[c]; j != a; j = next[j]) {
      ++work;
      if (!reflex[j] || same(p[j], p[a]) || same(p[j], p[i]) || same(p[j], p[c])) continue;
      if (in_triangle(p[j], p[a], p[i], p[c])) return false;
    }
    return true;
  };

  // Pathological polygons (thousands of reflex corners) could cost O(n^3);
  // past this bound the rest becomes a fan.
  const std::size_t work_bound = 64 * n * n + 100000;
  std::size_t work = 0, remaining = n, current = 0;
  while (remaining > 3) {
    std::size_t tried = 0;
    while (tried < remaining && !is_ear(current, work)) {
      current = next[current];
      ++tried;
    }
    if (tried == remaining || work > work_bound) {
      fanned = true;
      std::vector<std::size_t> rest;
      std::size_t i = current;
      do {
        rest.push_back(i);
        i = next[i];
      } while (i != current);
      fan(polygon, rest, out);
      return;
    }
    const std::size_t a = prev[current], c = next[current];
    out.push_back({polygon[a], polygon[current], polygon[c]});
    next[a] = c;
    prev[c] = a;
    --remaining;
    update(a);
    update(c);
    current = c;
  }
  out.push_back({polygon[prev[current]], polygon[current], polygon[next[current]]});
}

}  // namespace inertigrasp::geometry::import_detail
