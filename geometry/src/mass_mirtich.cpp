// Mirtich's volume integrals (B. Mirtich, "Fast and accurate computation of
// polyhedral mass properties", J. Graphics Tools 1(2), 1996), written from the
// paper's formulas for triangular faces.
//
// The ten integrals int {1, x, y, z, x^2, y^2, z^2, xy, yz, zx} dV become face
// integrals by the divergence theorem, and each face integral becomes an
// integral over the face's projection onto the coordinate plane that drops
// the largest normal component (Green's theorem on the projected edges).
// Dropping the largest component keeps |n_alpha / n_gamma| and
// |n_beta / n_gamma| <= 1, which is what makes the method accurate on slivers.
#include <inertigrasp/geometry/mass_properties.hpp>

#include <cmath>

namespace inertigrasp::geometry::detail {
namespace {

// Integrals over the projected triangle (alpha, beta) of
// 1, a, b, a^2, ab, b^2, a^3, a^2 b, a b^2, b^3 (Mirtich's P terms).
struct ProjectionIntegrals {
  double p1 = 0, pa = 0, pb = 0, paa = 0, pab = 0, pbb = 0, paaa = 0, paab = 0, pabb = 0, pbbb = 0;
};

// Powers of one projected corner, shared by the two edges that meet there.
struct CornerPowers {
  double a, a2, a3, a4, b, b2, b3, b4;
  CornerPowers(double a_, double b_)
      : a(a_), a2(a_ * a_), a3(a2 * a_), a4(a3 * a_), b(b_), b2(b_ * b_), b3(b2 * b_), b4(b3 * b_) {}
};

// Green's-theorem terms of the projected edge from corner 0 to corner 1,
// Mirtich's C and K polynomials, added to the running (unscaled) sums.
inline void add_edge(const CornerPowers& c0, const CornerPowers& c1, ProjectionIntegrals& p) {
  const double da = c1.a - c0.a, db = c1.b - c0.b;
  const double a0 = c0.a, b0 = c0.b, a1 = c1.a, b1 = c1.b;

  const double c_1 = a1 + a0;
  const double ca = a1 * c_1 + c0.a2, caa = a1 * ca + c0.a3, caaa = a1 * caa + c0.a4;
  const double cb = b1 * (b1 + b0) + c0.b2, cbb = b1 * cb + c0.b3, cbbb = b1 * cbb + c0.b4;
  const double cab = 3 * c1.a2 + 2 * a1 * a0 + c0.a2, kab = c1.a2 + 2 * a1 * a0 + 3 * c0.a2;
  const double caab = a0 * cab + 4 * c1.a3, kaab = a1 * kab + 4 * c0.a3;
  const double cabb = 4 * c1.b3 + 3 * c1.b2 * b0 + 2 * b1 * c0.b2 + c0.b3;
  const double kabb = c1.b3 + 2 * c1.b2 * b0 + 3 * b1 * c0.b2 + 4 * c0.b3;

  p.p1 += db * c_1;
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

// Projection integrals of the triangle whose projected corners are
// (a[i], b[i]), in the face's order (Mirtich's compProjectionIntegrals).
inline ProjectionIntegrals projection_integrals(double a0, double b0, double a1, double b1, double a2, double b2) {
  const CornerPowers c0(a0, b0), c1(a1, b1), c2(a2, b2);
  ProjectionIntegrals p;
  add_edge(c0, c1, p);
  add_edge(c1, c2, p);
  add_edge(c2, c0, p);
  // Mirtich divides by 2, 6, 12, ...; multiplying by the rounded reciprocals
  // costs one ulp and saves nine divisions per face.
  p.p1 *= 1.0 / 2.0;
  p.pa *= 1.0 / 6.0;
  p.paa *= 1.0 / 12.0;
  p.paaa *= 1.0 / 20.0;
  p.pb *= -1.0 / 6.0;
  p.pbb *= -1.0 / 12.0;
  p.pbbb *= -1.0 / 20.0;
  p.pab *= 1.0 / 24.0;
  p.paab *= 1.0 / 60.0;
  p.pabb *= -1.0 / 60.0;
  return p;
}

// t1[k] = 2 int x_k, t2[k] = 3 int x_k^2, tp = 2 {int xy, int yz, int zx}
// (the factors are divided out once at the end).
struct Sums {
  double t0 = 0.0;
  double t1[3] = {0, 0, 0}, t2[3] = {0, 0, 0}, tp[3] = {0, 0, 0};
};

// One face whose normal's largest component is along axis C (gamma);
// (alpha, beta, gamma) = (A, B, C) is a cyclic permutation of (x, y, z).
// The axes are template parameters so that every index is a compile-time
// constant and the sums stay in registers.
//
// Mirtich uses the unit normal n and the plane offset w = -n.p0; every face
// term below is homogeneous of degree -1 in (n, w) and gets multiplied by a
// component of n, so any non-zero multiple of the normal gives the same
// result. We use m = (area normal) / (its gamma component): m_gamma = 1,
// |m_alpha|, |m_beta| <= 1, so Mirtich's k1..k4 = 1/n_gamma^k are all 1, and
// neither a square root nor an overflow on tiny faces can occur.
template <int C>
inline void add_face(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                     const Eigen::Vector3d& area_normal, Sums& sums) {
  constexpr int A = (C + 1) % 3;
  constexpr int B = (A + 1) % 3;
  const double inv_nc = 1.0 / area_normal[C];
  const double na = area_normal[A] * inv_nc, nb = area_normal[B] * inv_nc;  // m_gamma = 1
  const double w = -(na * p0[A] + nb * p0[B] + p0[C]);

  const ProjectionIntegrals p = projection_integrals(p0[A], p0[B], p1[A], p1[B], p2[A], p2[B]);

  // Mirtich's face integrals F with k1 = k2 = k3 = k4 = 1.
  const double na2 = na * na, nb2 = nb * nb;
  const double linear = na * p.pa + nb * p.pb;
  const double quadratic = na2 * p.paa + 2 * na * nb * p.pab + nb2 * p.pbb;

  const double fa = p.pa, fb = p.pb, fc = -(linear + w * p.p1);
  const double faa = p.paa, fbb = p.pbb;
  const double fcc = quadratic + w * (2 * linear + w * p.p1);
  const double faaa = p.paaa, fbbb = p.pbbb;
  const double fccc = -(na2 * na * p.paaa + 3 * na2 * nb * p.paab + 3 * na * nb2 * p.pabb + nb2 * nb * p.pbbb +
                        3 * w * quadratic + w * w * (3 * linear + w * p.p1));
  const double faab = p.paab;
  const double fbbc = -(na * p.pabb + nb * p.pbbb + w * p.pbb);
  const double fcca = na2 * p.paaa + 2 * na * nb * p.paab + nb2 * p.pabb + w * (2 * (na * p.paa + nb * p.pab) + w * p.pa);

  // T0 = int_S x n_x dA: the x-component term, whichever axis x is here.
  if constexpr (A == 0) {
    sums.t0 += na * fa;
  } else if constexpr (B == 0) {
    sums.t0 += nb * fb;
  } else {
    sums.t0 += fc;
  }
  sums.t1[A] += na * faa;
  sums.t1[B] += nb * fbb;
  sums.t1[C] += fcc;
  sums.t2[A] += na * faaa;
  sums.t2[B] += nb * fbbb;
  sums.t2[C] += fccc;
  // tp[k] holds int x_k x_{k+1}: cyclic order sends alpha-beta, beta-gamma
  // and gamma-alpha products to tp[A], tp[B], tp[C].
  sums.tp[A] += na * faab;
  sums.tp[B] += nb * fbbc;
  sums.tp[C] += fcca;
}

}  // namespace

VolumeIntegrals mirtich_volume_integrals(const TriangleMesh& mesh, const Eigen::Vector3d& origin) {
  Sums sums;
  Eigen::Vector3d twice_vector_area = Eigen::Vector3d::Zero();

  for (const Triangle& tri : mesh.triangles) {
    const Eigen::Vector3d p0 = mesh.vertices[tri[0]] - origin;
    const Eigen::Vector3d p1 = mesh.vertices[tri[1]] - origin;
    const Eigen::Vector3d p2 = mesh.vertices[tri[2]] - origin;
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
    twice_vector_area += n;
    // gamma = the dropped axis, the largest |n_k| (x on ties, then y).
    const double ax = std::abs(n.x()), ay = std::abs(n.y()), az = std::abs(n.z());
    if (ax >= ay && ax >= az) {
      if (ax == 0.0) continue;  // zero-area face: no normal, no contribution
      add_face<0>(p0, p1, p2, n, sums);
    } else if (ay >= az) {
      add_face<1>(p0, p1, p2, n, sums);
    } else {
      add_face<2>(p0, p1, p2, n, sums);
    }
  }

  VolumeIntegrals out;
  out.volume = sums.t0;
  out.first = Eigen::Vector3d(sums.t1[0], sums.t1[1], sums.t1[2]) / 2.0;
  const double xx = sums.t2[0] / 3.0, yy = sums.t2[1] / 3.0, zz = sums.t2[2] / 3.0;
  const double xy = sums.tp[0] / 2.0, yz = sums.tp[1] / 2.0, zx = sums.tp[2] / 2.0;
  out.second << xx, xy, zx, xy, yy, yz, zx, yz, zz;
  out.vector_area = twice_vector_area / 2.0;
  return out;
}

}  // namespace inertigrasp::geometry::detail
