// Planar facet regions by region growing: merges the coplanar triangles a
// tessellation made of each polygon of the model back into one "facet" (seed
// paper, section V.B: contacts in the middle of big facets are more stable).
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/features.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace inertigrasp::geometry {

FacetRegions find_facet_regions(const TriangleMesh& mesh, const MeshEdges& edges, const FeatureOptions& options) {
  if (!(options.coplanar_angle_deg >= 0.0 && options.coplanar_angle_deg < 180.0))
    throw InputError("find_facet_regions: coplanar_angle_deg = " + std::to_string(options.coplanar_angle_deg) +
                     " must lie in [0, 180)");
  if (!(options.plane_distance_rel >= 0.0))
    throw InputError("find_facet_regions: plane_distance_rel = " + std::to_string(options.plane_distance_rel) +
                     " must be >= 0 (+inf disables the planarity test)");
  const std::size_t nf = mesh.triangles.size();
  std::vector<Eigen::Vector3d> normal(nf);
  std::vector<double> area(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const Eigen::Vector3d av = area_vector(mesh, f);
    area[f] = 0.5 * av.norm();
    normal[f] = area[f] > 0.0 ? Eigen::Vector3d(av.normalized()) : Eigen::Vector3d::Zero();
  }
  const double cos_tol = std::cos(options.coplanar_angle_deg * M_PI / 180.0);
  const double plane_tol = std::isinf(options.plane_distance_rel)
                               ? std::numeric_limits<double>::infinity()
                               : options.plane_distance_rel * bounding_box(mesh).diagonal();

  // Largest triangles first: they fix the best-conditioned planes, and the
  // order (ties by index) makes the result deterministic.
  std::vector<std::uint32_t> order(nf);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return area[x] > area[y]; });

  FacetRegions out;
  out.region_of.assign(nf, kNoRegion);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t seed : order) {
    if (out.region_of[seed] != kNoRegion) continue;
    const auto r = static_cast<std::uint32_t>(out.regions.size());
    const Eigen::Vector3d plane_n = normal[seed];
    const Eigen::Vector3d plane_p = mesh.corner(seed, 0);
    auto near_plane = [&](std::uint32_t g) {
      if (std::isinf(plane_tol) || plane_n.isZero()) return true;
      for (int k = 0; k < 3; ++k)
        if (std::abs(plane_n.dot(mesh.corner(g, k) - plane_p)) > plane_tol) return false;
      return true;
    };
    Region region;
    region.seed = seed;
    Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero(), centroid_sum = Eigen::Vector3d::Zero(),
                    vertex_sum = Eigen::Vector3d::Zero();
    out.region_of[seed] = r;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::uint32_t f = stack.back();
      stack.pop_back();
      ++region.triangles;
      region.area += area[f];
      normal_sum += area[f] * normal[f];
      const Eigen::Vector3d c = (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
      centroid_sum += area[f] * c;
      vertex_sum += c;
      for (std::uint32_t e : edges.face_edges[f]) {
        if (edges.face_count(e) != 2) continue;  // boundary and non-manifold edges stop growth
        const std::uint32_t* ef = edges.faces.data() + edges.face_start[e];
        const std::uint32_t g = ef[0] == f ? ef[1] : ef[0];
        if (g == f || out.region_of[g] != kNoRegion) continue;
        // A zero-area triangle has no normal: only the plane test applies.
        if (!normal[f].isZero() && !normal[g].isZero() && normal[f].dot(normal[g]) < cos_tol) continue;
        if (!near_plane(g)) continue;
        out.region_of[g] = r;
        stack.push_back(g);
      }
    }
    region.normal = normal_sum.norm() > 0.0 ? Eigen::Vector3d(normal_sum.normalized()) : Eigen::Vector3d::Zero();
    region.centroid = region.area > 0.0 ? Eigen::Vector3d(centroid_sum / region.area)
                                        : Eigen::Vector3d(vertex_sum / region.triangles);
    out.regions.push_back(region);
  }

  // Borders: edges between two regions, plus every boundary and non-manifold
  // edge (once per distinct region around it).
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges.vertices[e];
    if (a == b) continue;
    const std::size_t n = edges.face_count(e);
    const std::uint32_t* ef = edges.faces.data() + edges.face_start[e];
    // a and b captured by copy: clang 14 cannot capture structured bindings.
    auto add = [&, a = a, b = b](std::uint32_t r0, std::uint32_t r1) {
      out.borders.push_back(RegionBorder{{a, b}, {mesh.vertices[a], mesh.vertices[b]}, {r0, r1}});
    };
    if (n == 2) {
      const std::uint32_t r0 = out.region_of[ef[0]], r1 = out.region_of[ef[1]];
      if (r0 != r1) add(std::min(r0, r1), std::max(r0, r1));
      continue;
    }
    std::vector<std::uint32_t> around;
    for (std::size_t k = 0; k < n; ++k) around.push_back(out.region_of[ef[k]]);
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    for (std::uint32_t r : around) add(r, kNoRegion);
  }
  return out;
}

}  // namespace inertigrasp::geometry
