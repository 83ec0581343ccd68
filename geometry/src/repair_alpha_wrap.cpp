// Step 5 of repair_mesh(): CGAL::alpha_wrap_3 (CGAL 5.5), a watertight,
// 2-manifold, outward envelope of any triangle soup: holes, flipped faces,
// overlapping and touching shells do not matter. Parameters are absolute
// here; repair_mesh() scales them by the bounding-box diagonal. The envelope
// lies about `offset` outside the input and fills concavities narrower than
// about `alpha`, so its volume is an over-estimate of the object's.
#include "repair_internal.hpp"
#include "repair_surface_mesh.hpp"

#include <CGAL/alpha_wrap_3.h>

#include <array>

namespace inertigrasp::geometry::repair_detail {

TriangleMesh alpha_wrap(const TriangleMesh& soup, double alpha, double offset) {
  const std::vector<Point3> points = to_points(soup);
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(soup.triangles.size());
  for (const Triangle& t : soup.triangles) faces.push_back({t[0], t[1], t[2]});
  SurfaceMesh wrap;
  CGAL::alpha_wrap_3(points, faces, alpha, offset, wrap);
  return to_triangle_mesh(wrap);
}

}  // namespace inertigrasp::geometry::repair_detail
