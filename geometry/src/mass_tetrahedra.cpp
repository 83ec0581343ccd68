// Signed-tetrahedra volume integrals (D. Eberly, "Polyhedral Mass Properties
// (Revisited)"; M. Kallay, JGT 11(2), 2006). Each triangle (a, b, c), taken
// relative to the integration origin, spans a tetrahedron with it whose
// signed volume is v = a.(b x c)/6; summed over a closed outward mesh the
// signed tetrahedra tile the solid. Per tetrahedron, with s = a + b + c:
//   int x dV = v s / 4,   int x x^T dV = (v/20)(a a^T + b b^T + c c^T + s s^T).
// The independent check on Mirtich (mass_mirtich.cpp).
#include <inertigrasp/geometry/mass_properties.hpp>

namespace inertigrasp::geometry::detail {

VolumeIntegrals tetrahedra_volume_integrals(const TriangleMesh& mesh, const Eigen::Vector3d& origin) {
  // Accumulate 6 v (and 6 v times the sums) and divide once at the end.
  double six_volume = 0.0;
  Eigen::Vector3d six_first_times4 = Eigen::Vector3d::Zero();
  // Upper triangle of sum 6 v (a a^T + b b^T + c c^T + s s^T): xx yy zz xy yz zx.
  double xx = 0, yy = 0, zz = 0, xy = 0, yz = 0, zx = 0;
  Eigen::Vector3d twice_vector_area = Eigen::Vector3d::Zero();

  for (const Triangle& tri : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[tri[0]] - origin;
    const Eigen::Vector3d b = mesh.vertices[tri[1]] - origin;
    const Eigen::Vector3d c = mesh.vertices[tri[2]] - origin;
    const Eigen::Vector3d bxc = b.cross(c);
    const double v6 = a.dot(bxc);
    const Eigen::Vector3d s = a + b + c;
    twice_vector_area += (b - a).cross(c - a);
    six_volume += v6;
    six_first_times4 += v6 * s;
    xx += v6 * (a.x() * a.x() + b.x() * b.x() + c.x() * c.x() + s.x() * s.x());
    yy += v6 * (a.y() * a.y() + b.y() * b.y() + c.y() * c.y() + s.y() * s.y());
    zz += v6 * (a.z() * a.z() + b.z() * b.z() + c.z() * c.z() + s.z() * s.z());
    xy += v6 * (a.x() * a.y() + b.x() * b.y() + c.x() * c.y() + s.x() * s.y());
    yz += v6 * (a.y() * a.z() + b.y() * b.z() + c.y() * c.z() + s.y() * s.z());
    zx += v6 * (a.z() * a.x() + b.z() * b.x() + c.z() * c.x() + s.z() * s.x());
  }

  VolumeIntegrals out;
  out.volume = six_volume / 6.0;
  out.first = six_first_times4 / 24.0;
  out.second << xx, xy, zx, xy, yy, yz, zx, yz, zz;
  out.second /= 120.0;
  out.vector_area = twice_vector_area / 2.0;
  return out;
}

}  // namespace inertigrasp::geometry::detail
