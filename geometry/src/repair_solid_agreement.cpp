// Step 6 of repair_mesh(): when the closed solid is not the contact surface
// (a hole-filled copy, or an alpha-wrap envelope), each component of the
// contact surface is turned so that its normals point out of the solid. A
// face's front probe (centroid + probe n) should lie outside the solid and
// its back probe inside; each of a component's largest faces votes, and a
// component whose votes say "reversed" is flipped. Faces with the solid on
// neither side or on both (sheets thinner than the probes, walls inside an
// envelope's offset) abstain.
#include "repair_internal.hpp"

#include <inertigrasp/geometry/ray_scene.hpp>

#include <algorithm>
#include <numeric>

namespace inertigrasp::geometry::repair_detail {

std::size_t orient_components_by_solid(TriangleMesh& surface, const TriangleMesh& solid, double probe) {
  constexpr std::size_t kVotersPerComponent = 32;
  const RayScene inside(solid);
  const std::vector<std::uint32_t> component = face_components(surface);
  const std::uint32_t components = component.empty() ? 0 : *std::max_element(component.begin(), component.end()) + 1;

  std::vector<std::vector<std::uint32_t>> faces(components);
  for (std::uint32_t f = 0; f < component.size(); ++f) faces[component[f]].push_back(f);
  std::vector<double> twice_area(surface.triangles.size());
  for (std::size_t f = 0; f < surface.triangles.size(); ++f) twice_area[f] = area_vector(surface, f).norm();

  std::size_t turned = 0;
  for (std::vector<std::uint32_t>& members : faces) {
    const std::size_t voters = std::min(members.size(), kVotersPerComponent);
    std::partial_sort(members.begin(), members.begin() + static_cast<std::ptrdiff_t>(voters), members.end(),
                      [&](std::uint32_t a, std::uint32_t b) { return twice_area[a] != twice_area[b] ? twice_area[a] > twice_area[b] : a < b; });
    int votes = 0;
    for (std::size_t k = 0; k < voters; ++k) {
      const std::uint32_t f = members[k];
      if (!(twice_area[f] > 0.0)) continue;
      const Eigen::Vector3d centroid = (surface.corner(f, 0) + surface.corner(f, 1) + surface.corner(f, 2)) / 3.0;
      const Eigen::Vector3d n = unit_normal(surface, f);
      const bool front_inside = inside.contains(centroid + probe * n);
      const bool back_inside = inside.contains(centroid - probe * n);
      if (front_inside != back_inside) votes += back_inside ? 1 : -1;
    }
    if (votes >= 0) continue;
    for (const std::uint32_t f : members) std::swap(surface.triangles[f][1], surface.triangles[f][2]);
    ++turned;
  }
  return turned;
}

}  // namespace inertigrasp::geometry::repair_detail
