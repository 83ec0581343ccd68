// Mirtich's volume integrals (B. Mirtich, "Fast and accurate computation of
// polyhedral mass properties", J. Graphics Tools 1(2), 1996), written from the
// paper's formulas for triangular faces.
//
// The ten integrals int {1, x, y, z, x^2, y^2, z^2, xy, yz, zx} dV become face
// integrals by the divergence theorem, and each face integral becomes an
// integral over the face's projection onto the coordinate plane that drops
// the largest normal component (Green's theorem on the projected edges).
// Dropping the largest component keeps 1/n_gamma bounded by sqrt(3), which
// is what makes the method accurate on slivers.
#include <inertigrasp/geometry/mass_properties.hpp>

#include <cmath>

namespace inertigrasp::geometry::detail {
namespace {

// Integrals over the projected triangle (alpha, beta) of
// 1, a, b, a^2, ab, b^2, a^3, a^2 b, a b^2, b^3 (Mirtich's P terms).
struct ProjectionIntegrals {
  double p1 = 0, pa = 0, pb = 0, paa = 0, pab = 0, pbb = 0, paaa = 0, paab = 0, pabb = 0, pbbb = 0;
};

ProjectionIntegrals projection_integrals(const double (&a)[3], const double (&b)[3]) {
  ProjectionIntegrals p;
  for (int i = 0; i < 3; ++i) {
    const int j = i == 2 ? 0 : i + 1;
    const double a0 = a[i], b0 = b[i], a1 = a[j], b1 = b[j];
    const double da = a1 - a0, db = b1 - b0;
    const double a0_2 = a0 * a0, a0_3 = a0_2 * a0, a0_4 = a0_3 * a0;
    const double b0_2 = b0 * b0, b0_3 = b0_2 * b0, b0_4 = b0_3 * b0;
    const double a1_2 = a1 * a1, a1_3 = a1_2 * a1;
    const double b1_2 = b1 * b1, b1_3 = b1_2 * b1;

    const double c1 = a1 + a0;
    const double ca = a1 * c1 + a0_2, caa = a1 * ca + a0_3, caaa = a1 * caa + a0_4;
    const double cb = b1 * (b1 + b0) + b0_2, cbb = b1 * cb + b0_3, cbbb = b1 * cbb + b0_4;
    const double cab = 3 * a1_2 + 2 * a1 * a0 + a0_2, kab = a1_2 + 2 * a1 * a0 + 3 * a0_2;
    const double caab = a0 * cab + 4 * a1_3, kaab = a1 * kab + 4 * a0_3;
    const double cabb = 4 * b1_3 + 3 * b1_2 * b0 + 2 * b1 * b0_2 + b0_3;
    const double kabb = b1_3 + 2 * b1_2 * b0 + 3 * b1 * b0_2 + 4 * b0_3;

    p.p1 += db * c1;
    p.pa += db * ca;
    p.paa += db * caa;
    p.paaa += db * caaa;
    p.pb += da * cb;
    p.pbb += da * cbb;
    p.pbbb += da * cbbb;
    p.pab += db * (b1 * cab + b0 * kab);
    p.paab += db * (b1 * caab + b0 * kaab);
    p.pabb += da * (a1 * cabb + a0 * kabb);
  }
  p.p1 /= 2.0;
  p.pa /= 6.0;
  p.paa /= 12.0;
  p.paaa /= 20.0;
  p.pb /= -6.0;
  p.pbb /= -12.0;
  p.pbbb /= -20.0;
  p.pab /= 24.0;
  p.paab /= 60.0;
  p.pabb /= -60.0;
  return p;
}

}  // namespace

VolumeIntegrals mirtich_volume_integrals(const TriangleMesh& mesh, const Eigen::Vector3d& origin) {
  // t1[k] = int x_k, t2[k] = int x_k^2, tp = {int xy, int yz, int zx}.
  double t0 = 0.0;
  double t1[3] = {0, 0, 0}, t2[3] = {0, 0, 0}, tp[3] = {0, 0, 0};
  Eigen::Vector3d twice_vector_area = Eigen::Vector3d::Zero();

  for (const Triangle& tri : mesh.triangles) {
    const Eigen::Vector3d p0 = mesh.vertices[tri[0]] - origin;
    const Eigen::Vector3d p1 = mesh.vertices[tri[1]] - origin;
    const Eigen::Vector3d p2 = mesh.vertices[tri[2]] - origin;
    const Eigen::Vector3d area_normal = (p1 - p0).cross(p2 - p0);
    twice_vector_area += area_normal;
    const double length = area_normal.norm();
    if (length == 0.0) continue;  // zero-area face: no normal, no contribution
    const Eigen::Vector3d n = area_normal / length;
    const double w = -n.dot(p0);  // plane: n . x + w = 0

    // gamma = the dropped axis (largest |n_k|); (alpha, beta, gamma) cyclic.
    const Eigen::Vector3d abs_n = n.cwiseAbs();
    const int c = abs_n.x() > abs_n.y() ? (abs_n.x() > abs_n.z() ? 0 : 2) : (abs_n.y() > abs_n.z() ? 1 : 2);
    const int a = c == 2 ? 0 : c + 1;
    const int b = a == 2 ? 0 : a + 1;

    const double pa_coords[3] = {p0[a], p1[a], p2[a]};
    const double pb_coords[3] = {p0[b], p1[b], p2[b]};
    const ProjectionIntegrals p = projection_integrals(pa_coords, pb_coords);

    // Face integrals (Mirtich's F terms) from the projection integrals.
    const double na = n[a], nb = n[b], nc = n[c];
    const double k1 = 1.0 / nc, k2 = k1 * k1, k3 = k2 * k1, k4 = k3 * k1;
    const double na2 = na * na, nb2 = nb * nb;
    const double linear = na * p.pa + nb * p.pb + w * p.p1;
    const double quadratic = na2 * p.paa + 2 * na * nb * p.pab + nb2 * p.pbb;

    const double fa = k1 * p.pa, fb = k1 * p.pb, fc = -k2 * linear;
    const double faa = k1 * p.paa, fbb = k1 * p.pbb;
    const double fcc = k3 * (quadratic + w * (2 * (na * p.pa + nb * p.pb) + w * p.p1));
    const double faaa = k1 * p.paaa, fbbb = k1 * p.pbbb;
    const double fccc = -k4 * (na2 * na * p.paaa + 3 * na2 * nb * p.paab + 3 * na * nb2 * p.pabb +
                               nb2 * nb * p.pbbb + 3 * w * quadratic +
                               w * w * (3 * (na * p.pa + nb * p.pb) + w * p.p1));
    const double faab = k1 * p.paab;
    const double fbbc = -k2 * (na * p.pabb + nb * p.pbbb + w * p.pbb);
    const double fcca = k3 * (na2 * p.paaa + 2 * na * nb * p.paab + nb2 * p.pabb +
                              w * (2 * (na * p.paa + nb * p.pab) + w * p.pa));

    t0 += n.x() * (a == 0 ? fa : (b == 0 ? fb : fc));
    t1[a] += na * faa;
    t1[b] += nb * fbb;
    t1[c] += nc * fcc;
    t2[a] += na * faaa;
    t2[b] += nb * fbbb;
    t2[c] += nc * fccc;
    // tp[k] is int x_k x_{k+1}: the cyclic order makes alpha->beta,
    // beta->gamma and gamma->alpha land on the right entries.
    tp[a] += na * faab;
    tp[b] += nb * fbbc;
    tp[c] += nc * fcca;
  }

  VolumeIntegrals out;
  out.volume = t0;
  out.first = Eigen::Vector3d(t1[0], t1[1], t1[2]) / 2.0;
  const double xx = t2[0] / 3.0, yy = t2[1] / 3.0, zz = t2[2] / 3.0;
  const double xy = tp[0] / 2.0, yz = tp[1] / 2.0, zx = tp[2] / 2.0;
  out.second << xx, xy, zx, xy, yy, yz, zx, yz, zz;
  out.vector_area = twice_vector_area / 2.0;
  return out;
}

}  // namespace inertigrasp::geometry::detail
