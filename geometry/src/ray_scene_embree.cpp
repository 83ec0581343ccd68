// RayScene on Embree 3: float BVH traversal, double-precision answers.
//
// Embree finds a candidate triangle in float; the hit is then recomputed on
// the double triangle (Moller & Trumbore, "Fast, minimum storage ray/triangle
// intersection", JGT 1997). When the float answer lands just outside the
// double triangle (a ray through an edge or vertex), the triangles sharing a
// vertex with it are tried in double too, so the reported triangle is one the
// double ray really crosses. Closest points are computed in double in the
// point-query callback (region classification after Ericson, "Real-Time
// Collision Detection", section 5.1.5); the float query radius is padded by a
// few float ulps of the scene size so float culling cannot drop the true
// nearest triangle.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/ray_scene.hpp>

#include "closest_points.hpp"
#include "embree_support.hpp"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <mutex>
#include <string>
#include <vector>

namespace inertigrasp::geometry {
namespace {

using detail::closest_on_triangle;
using detail::round_down;
using detail::round_up;

constexpr double kInf = std::numeric_limits<double>::infinity();

[[noreturn]] void throw_embree(RTCDevice device, const char* during) {
  const RTCError code = rtcGetDeviceError(device);
  throw std::runtime_error(std::string("Embree error ") + std::to_string(static_cast<int>(code)) + " during " +
                           during);
}

void check_embree(RTCDevice device, const char* during) {
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE) throw_embree(device, during);
}


// Double-precision ray/triangle intersection. Returns false for a ray parallel
// to (or a triangle without) a plane. u, v, t are filled in either way they
// are computable; inside says whether (u, v) lies in the closed triangle.
struct Crossing {
  double t, u, v;
  bool inside;
};

bool intersect_plane(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b, const Eigen::Vector3d& c, Crossing& out) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d pvec = d.cross(e2);
  const double det = e1.dot(pvec);
  // Scale-free parallel test: |det| = |d| |e1 x e2| |cos|; compare to the
  // scale (also false for a zero-area triangle, where both sides are 0).
  if (!(std::abs(det) > 1e-14 * d.norm() * e1.cross(e2).norm())) return false;
  const double inv = 1.0 / det;
  const Eigen::Vector3d tvec = o - a;
  out.u = tvec.dot(pvec) * inv;
  const Eigen::Vector3d qvec = tvec.cross(e1);
  out.v = d.dot(qvec) * inv;
  out.t = e2.dot(qvec) * inv;
  out.inside = out.u >= 0.0 && out.v >= 0.0 && out.u + out.v <= 1.0;
  return std::isfinite(out.t);
}

void check_point(const Eigen::Vector3d& p, const char* what) {
  if (!p.allFinite() || !(p.cwiseAbs().maxCoeff() < 1e18))
    throw InputError(std::string(what) + ": query point must be finite with |coordinates| < 1e18 (Embree's float range)");
}


}  // namespace

void validate(const Ray& ray) {
  if (!ray.origin.allFinite() || !(ray.origin.cwiseAbs().maxCoeff() < 1e18))
    throw InputError("Ray: origin must be finite with |coordinates| < 1e18 (Embree's float range)");
  if (!ray.direction.allFinite() || !(ray.direction.cwiseAbs().maxCoeff() > 0.0))
    throw InputError("Ray: direction must be finite and non-zero");
  if (!(ray.tmin >= 0.0) || std::isinf(ray.tmin))
    throw InputError("Ray: tmin = " + std::to_string(ray.tmin) + " must be finite and >= 0");
  if (!(ray.tmax >= ray.tmin))
    throw InputError("Ray: tmax = " + std::to_string(ray.tmax) + " must be >= tmin = " + std::to_string(ray.tmin));
}

namespace {

// A triangle lies within the slab |n.(q - c)| <= s about its plane (unit
// normal n through its centroid c; s is the rounding of its corners off that
// plane, 0 in exact arithmetic) and within the ball of radius r about c.
// So for a point p at height h = n.(p - c) and in-plane distance l from c,
// dist(p, triangle)^2 >= max(0, |h| - s)^2 + max(0, l - r)^2. On a flat
// patch this leaves only the triangles whose disc holds the foot of p (the
// ball bound |p - c| - r leaves all within about sqrt(2 d r) of it).
// A zero-area triangle has n = 0: the bound is the ball bound.
//
// Stored in float, 32 bytes, two to a cache line: the callbacks of one query
// read a hundred of them, and with 64-byte double records the stalls on those
// loads were about half of the horse's planning time (perf; simulated L1
// read misses of its generation 332k -> 235k with these records). The float
// rounding is folded into s and r (build_bound), and the float normal's
// length error (< 1e-6) into the test's margin, so the bound stays a lower
// bound.
struct alignas(32) TriangleBound {
  std::array<float, 3> center;
  float radius;
  std::array<float, 3> normal;
  float slab;
};
static_assert(sizeof(TriangleBound) == 32);

// Could the triangle hold a point within `reach` of p? The bound's rounding
// (a few ulps of |p - c|) and the float normal's length error (|n'| within
// 4e-7 of 1, which moves h and l by at most 4e-7 |h| each, the bound by at
// most 6e-7 |h|) are covered by the margin, so no triangle that is within
// reach is ever skipped.
bool may_be_within(const TriangleBound& t, const Eigen::Vector3d& p, double reach) {
  const Eigen::Vector3d center(t.center[0], t.center[1], t.center[2]);
  const Eigen::Vector3d normal(t.normal[0], t.normal[1], t.normal[2]);
  const Eigen::Vector3d d = p - center;
  const double h = normal.dot(d);
  const double l = (d - h * normal).norm();
  const double height = std::max(0.0, std::abs(h) - t.slab);
  const double lateral = std::max(0.0, l - t.radius);
  const double limit = reach + 1e-6 * (reach + l + std::abs(h));
  return height * height + lateral * lateral <= limit * limit;
}

// The bound of triangle abc, rounded outwards to float. A float conversion
// (in any rounding mode) moves each coordinate by at most one float ulp,
// 2^-23 |x| (or the smallest subnormal), so the float centre c' is within
// ec = sqrt(3) (2^-23 max|c_k| + 2^-149) of c, and the float normal n'
// within en = sqrt(3) (2^-23 + 2^-149) of the unit n; its unit vector u is
// then within 2 en + 1e-15 of n. Every corner t satisfies
// |u.(t - c')| <= s + (2 en + 1e-15) r + ec and |t - c'| <= r + ec.
// (The bounds are a priori on purpose: reading the converted floats back
// to measure the error is folded away by Debian's GCC 12.2 at -O2 when
// vectorised, double -> float -> double becoming the identity.)
TriangleBound build_bound(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d center = (a + b + c) / 3.0;
  const double radius = std::max({(a - center).norm(), (b - center).norm(), (c - center).norm()}) * (1.0 + 1e-12);
  const Eigen::Vector3d cross = (b - a).cross(c - a);
  const double area2 = cross.norm();
  const Eigen::Vector3d normal = area2 > 0.0 ? Eigen::Vector3d(cross / area2) : Eigen::Vector3d::Zero();
  // How far rounding (or a sliver's inaccurate normal) puts the corners off
  // the plane, doubled for the rounding of this very estimate.
  const double slab = 2.0 * std::max({std::abs(normal.dot(a - center)), std::abs(normal.dot(b - center)),
                                      std::abs(normal.dot(c - center))});
  const double ulp = std::ldexp(1.0, -23), tiny = std::ldexp(1.0, -149);
  const double ec = std::sqrt(3.0) * (ulp * center.cwiseAbs().maxCoeff() + tiny) * (1.0 + 1e-12);
  const double en = area2 > 0.0 ? std::sqrt(3.0) * (ulp + tiny) * (1.0 + 1e-12) : 0.0;
  TriangleBound t{};
  for (std::size_t i = 0; i < 3; ++i) {
    t.center[i] = static_cast<float>(center[static_cast<Eigen::Index>(i)]);
    t.normal[i] = static_cast<float>(normal[static_cast<Eigen::Index>(i)]);
  }
  t.radius = round_up((radius + ec) * (1.0 + 1e-12));
  t.slab = round_up((slab + (2.0 * en + 1e-15) * radius + ec) * (1.0 + 1e-12));
  return t;
}

// 21 bits of x in every third bit (Morton interleave).
std::uint64_t spread_bits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

// The triangles sorted by the Morton code of their centroid on a 2^21 grid
// over the bounding box (ties by index: the order is deterministic).
std::vector<std::uint32_t> morton_order(const TriangleMesh& m, const Box3& box) {
  const Eigen::Vector3d extent = (box.max - box.min).cwiseMax(std::numeric_limits<double>::min());
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(m.triangles.size());
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const Eigen::Vector3d c = (m.corner(f, 0) + m.corner(f, 1) + m.corner(f, 2)) / 3.0;
    std::uint64_t code = 0;
    for (int k = 0; k < 3; ++k) {
      const double unit = std::clamp((c[k] - box.min[k]) / extent[k], 0.0, 1.0);
      code |= spread_bits(static_cast<std::uint64_t>(unit * 2097151.0)) << k;
    }
    keyed[f] = {code, static_cast<std::uint32_t>(f)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order(keyed.size());
  for (std::size_t k = 0; k < keyed.size(); ++k) order[k] = keyed[k].second;
  return order;
}

}  // namespace

struct RayScene::Impl {
  TriangleMesh mesh;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  // Triangles around each vertex (CSR), used when the float hit falls just
  // outside the double triangle.
  std::vector<std::uint32_t> vertex_start, vertex_faces;
  // Absolute float rounding of the scene: a few ulps of its largest coordinate.
  double float_pad = 0.0;
  double scale = 1.0;  // bounding-box diagonal, for the parity stepping
  // A spread-out sample of triangles (one corner each) whose nearest one to
  // the query seeds the point-query radius, instead of an infinite sphere:
  // faster for points away from the surface, no change for points near it
  // (bench/ray_scene_bench.cpp; docs/performance.md).
  std::vector<std::uint32_t> seed_faces;
  // Embree sees the triangles in Morton order of their centroids (its
  // primitive k is mesh triangle triangle_of[k]), so that the bounds the
  // callbacks of one query read lie close together in memory whatever the
  // file's triangle order. Every answer is reported in mesh triangle ids.
  std::vector<std::uint32_t> triangle_of;
  // Per primitive a lower bound on the distance to it (TriangleBound), so
  // the point-query callbacks skip in a few flops most of the triangles
  // Embree's box culling hands them: a sphere tangent to a fine mesh
  // overlaps the boxes of a hundred or more triangles about the tangent
  // point, all but a few of them farther.
  std::vector<TriangleBound> bounds;

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
  }

  std::optional<RayHit> refine(const Ray& ray, std::uint32_t f) const;
  std::optional<RayHit> first_hit(const Ray& ray) const;
  std::optional<RayHit> first_hit_unit(const Ray& unit_ray) const;  // |direction| = 1, checked
  std::optional<ClosestPoint> closest(const Eigen::Vector3d& p, double max_distance,
                                      std::optional<std::uint32_t> hint) const;
  bool any_within(const Eigen::Vector3d& p, double max_distance) const;

  // The float query point is off by up to an ulp of |p|: the scene's float
  // rounding plus that.
  double query_pad(const Eigen::Vector3d& p) const {
    return float_pad + 4.0 * std::numeric_limits<float>::epsilon() * p.cwiseAbs().maxCoeff();
  }
  // Embree's query sphere about p: max_distance, padded and rounded up.
  static RTCPointQuery float_query(const Eigen::Vector3d& p, double max_distance, double pad) {
    RTCPointQuery query;
    query.x = static_cast<float>(p.x());
    query.y = static_cast<float>(p.y());
    query.z = static_cast<float>(p.z());
    query.time = 0.0f;
    query.radius = std::isinf(max_distance) ? std::numeric_limits<float>::infinity()
                                            : round_up(max_distance * (1.0 + 1e-6) + pad);
    return query;
  }
};

namespace {

struct ClosestQuery {
  const TriangleMesh* mesh;
  const TriangleBound* bounds;        // by Embree primitive
  const std::uint32_t* triangle_of;  // Embree primitive -> mesh triangle
  Eigen::Vector3d p;
  double pad;
  double max_distance;
  double best_d2 = kInf;
  double best_d = kInf;
  std::uint32_t best_f = 0;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
};

bool closest_point_callback(RTCPointQueryFunctionArguments* args) {
  auto& q = *static_cast<ClosestQuery*>(args->userPtr);
  if (!may_be_within(q.bounds[args->primID], q.p, std::min(q.best_d, q.max_distance))) return false;
  const std::uint32_t f = q.triangle_of[args->primID];
  const TriangleMesh& m = *q.mesh;
  const Eigen::Vector3d c = closest_on_triangle(q.p, m.corner(f, 0), m.corner(f, 1), m.corner(f, 2));
  const double d2 = (c - q.p).squaredNorm();
  // Ties go to the smaller triangle index: the answer is the minimum of
  // (d2, f), whatever the hint and the order of the search.
  if (!(d2 < q.best_d2 || (d2 == q.best_d2 && f < q.best_f))) return false;
  q.best_d2 = d2;
  q.best_d = std::sqrt(d2);
  q.best_f = f;
  q.best_point = c;
  const float radius = round_up(q.best_d * (1.0 + 1e-6) + q.pad);
  if (radius < args->query->radius) {
    args->query->radius = radius;
    return true;
  }
  return false;
}

// Any triangle within max_distance of p: the first one found ends the search
// (the query sphere shrinks to nothing).
struct WithinQuery {
  const TriangleMesh* mesh;
  const TriangleBound* bounds;        // by Embree primitive
  const std::uint32_t* triangle_of;  // Embree primitive -> mesh triangle
  Eigen::Vector3d p;
  double max_distance;
  bool found = false;
};

bool within_callback(RTCPointQueryFunctionArguments* args) {
  auto& q = *static_cast<WithinQuery*>(args->userPtr);
  if (q.found || !may_be_within(q.bounds[args->primID], q.p, q.max_distance)) return false;
  const std::uint32_t f = q.triangle_of[args->primID];
  const TriangleMesh& m = *q.mesh;
  const Eigen::Vector3d c = closest_on_triangle(q.p, m.corner(f, 0), m.corner(f, 1), m.corner(f, 2));
  // The same comparison as closest(): the rounded distance against the bound.
  if (!(std::sqrt((c - q.p).squaredNorm()) <= q.max_distance)) return false;
  q.found = true;
  args->query->radius = 0.0f;
  return true;
}

}  // namespace

std::optional<RayHit> RayScene::Impl::refine(const Ray& ray, std::uint32_t f) const {
  auto make_hit = [&](std::uint32_t tri, const Crossing& x) {
    RayHit hit;
    hit.triangle = tri;
    hit.t = x.t;
    hit.point = ray.origin + x.t * ray.direction;
    hit.normal = unit_normal(mesh, tri);
    hit.distance = x.t;  // refine() sees unit directions only; first_hit() rescales t
    hit.u = x.u;
    hit.v = x.v;
    return hit;
  };
  Crossing x{};
  const bool has_plane = intersect_plane(ray.origin, ray.direction, mesh.corner(f, 0), mesh.corner(f, 1),
                                         mesh.corner(f, 2), x);
  // Well inside f: the float answer is the double answer.
  constexpr double kNearEdge = 1e-4;
  if (has_plane && x.inside && std::min({x.u, x.v, 1.0 - x.u - x.v}) > kNearEdge) return make_hit(f, x);
  // The float hit is on or near an edge or vertex of f: the double ray may
  // really cross a neighbour first (a fold of a scanned mesh, a sliver), or
  // only a neighbour. Try every triangle sharing a vertex with f (f among
  // them) and keep the nearest one the double ray crosses.
  std::optional<RayHit> best;
  for (Index vtx : mesh.triangles[f]) {
    for (std::uint32_t k = vertex_start[vtx]; k < vertex_start[vtx + 1]; ++k) {
      const std::uint32_t g = vertex_faces[k];
      Crossing y{};
      if (!intersect_plane(ray.origin, ray.direction, mesh.corner(g, 0), mesh.corner(g, 1), mesh.corner(g, 2), y) ||
          !y.inside || y.t < ray.tmin || y.t > ray.tmax)
        continue;
      if (!best || y.t < best->t) best = make_hit(g, y);
    }
  }
  if (best) return best;
  if (has_plane && x.inside) return make_hit(f, x);  // outside [tmin, tmax]: first_hit moves on
  // No neighbour contains the double hit (it slipped through a float crack
  // no wider than the float rounding): report f's plane point, which is within
  // that rounding of the surface.
  if (has_plane) {
    x.u = std::clamp(x.u, 0.0, 1.0);
    x.v = std::clamp(x.v, 0.0, 1.0 - x.u);
    return make_hit(f, x);
  }
  return std::nullopt;
}

std::optional<RayHit> RayScene::Impl::first_hit(const Ray& ray) const {
  validate(ray);
  // Embree and the refinement work on the unit direction, t then being a
  // length: a tiny or huge double direction would underflow or overflow in
  // float (and in |d| products).
  double length = ray.direction.norm();
  if (!(length > 0.0 && length < kInf)) length = ray.direction.stableNorm();  // rare: slower but safe
  Ray unit_ray{ray.origin, ray.direction / length, ray.tmin * length, ray.tmax * length};
  if (std::isinf(unit_ray.tmin) || unit_ray.tmin > std::numeric_limits<float>::max()) return std::nullopt;
  if (std::isnan(unit_ray.tmax)) unit_ray.tmax = kInf;  // inf * length
  std::optional<RayHit> hit = first_hit_unit(unit_ray);
  if (hit) {
    hit->distance = hit->t;
    hit->t = hit->t / length;
  }
  return hit;
}

std::optional<RayHit> RayScene::Impl::first_hit_unit(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  float tnear = round_down(ray.tmin);
  const float tfar = std::isinf(ray.tmax) ? std::numeric_limits<float>::infinity() : round_up(ray.tmax);
  // A float hit whose double refinement falls outside [tmin, tmax] is skipped
  // by restarting just past it; a few rounds suffice (each passes a hit).
  for (int round = 0; round < 8; ++round) {
    RTCRayHit rh;
    rh.ray.org_x = static_cast<float>(ray.origin.x());
    rh.ray.org_y = static_cast<float>(ray.origin.y());
    rh.ray.org_z = static_cast<float>(ray.origin.z());
    rh.ray.dir_x = static_cast<float>(ray.direction.x());
    rh.ray.dir_y = static_cast<float>(ray.direction.y());
    rh.ray.dir_z = static_cast<float>(ray.direction.z());
    rh.ray.tnear = tnear;
    rh.ray.tfar = tfar;
    rh.ray.time = 0.0f;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    std::optional<RayHit> hit = refine(ray, triangle_of[rh.hit.primID]);
    if (hit && hit->t >= ray.tmin && hit->t <= ray.tmax) return hit;
    if (hit && hit->t > ray.tmax) return std::nullopt;
    tnear = std::nextafter(rh.ray.tfar, std::numeric_limits<float>::infinity());
    if (!(tnear <= tfar)) return std::nullopt;
  }
  return std::nullopt;
}

std::optional<ClosestPoint> RayScene::Impl::closest(const Eigen::Vector3d& p, double max_distance,
                                                    std::optional<std::uint32_t> hint) const {
  // Seed with the exact closest point of the hint, else of the sampled
  // triangle whose corner is nearest: a true candidate, so the answer is
  // unchanged, only found with a smaller search.
  std::uint32_t seed = seed_faces.front();
  if (hint) {
    seed = *hint;
  } else {
    double seed_d2 = kInf;
    for (std::uint32_t f : seed_faces) {
      const double d2 = (mesh.corner(f, 0) - p).squaredNorm();
      if (d2 < seed_d2) seed_d2 = d2, seed = f;
    }
  }
  ClosestQuery q{&mesh, bounds.data(), triangle_of.data(), p, float_pad, max_distance};
  const double pad = query_pad(p);
  q.pad = pad;
  RTCPointQuery query = float_query(p, max_distance, pad);
  const Eigen::Vector3d c = closest_on_triangle(p, mesh.corner(seed, 0), mesh.corner(seed, 1), mesh.corner(seed, 2));
  q.best_d2 = (c - p).squaredNorm();
  q.best_d = std::sqrt(q.best_d2);
  q.best_f = seed;
  q.best_point = c;
  query.radius = std::min(query.radius, round_up(q.best_d * (1.0 + 1e-6) + pad));
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene, &query, &context, closest_point_callback, &q);
  if (!(q.best_d2 < kInf)) return std::nullopt;
  const double d = std::sqrt(q.best_d2);
  if (d > max_distance) return std::nullopt;
  return ClosestPoint{q.best_point, q.best_f, d};
}

bool RayScene::Impl::any_within(const Eigen::Vector3d& p, double max_distance) const {
  WithinQuery q{&mesh, bounds.data(), triangle_of.data(), p, max_distance};
  RTCPointQuery query = float_query(p, max_distance, query_pad(p));
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene, &query, &context, within_callback, &q);
  return q.found;
}

RayScene::RayScene(TriangleMesh mesh, BuildQuality quality) : impl_(std::make_unique<Impl>()) {
  validate(mesh, "RayScene mesh");
  for (const Triangle& t : mesh.triangles)
    for (Index v : t)
      if (!(mesh.vertices[v].cwiseAbs().maxCoeff() < 1e18))
        throw InputError("RayScene mesh: vertex " + std::to_string(v) +
                         " has a coordinate beyond 1e18 (Embree's float range); rescale the mesh");
  if (mesh.triangles.empty()) throw InputError("RayScene mesh: has no triangles; at least one is required");
  if (mesh.triangles.size() >= RTC_INVALID_GEOMETRY_ID)
    throw InputError("RayScene mesh: " + std::to_string(mesh.triangles.size()) + " triangles exceed Embree's limit");
  Impl& s = *impl_;
  s.mesh = std::move(mesh);
  const TriangleMesh& m = s.mesh;

  const Box3 box = bounding_box(m);
  const double max_abs = std::max(box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff());
  s.float_pad = 8.0 * std::numeric_limits<float>::epsilon() * max_abs;
  s.scale = std::max(box.diagonal(), std::numeric_limits<double>::min());

  s.vertex_start.assign(m.vertices.size() + 1, 0);
  for (const Triangle& t : m.triangles)
    for (Index v : t) ++s.vertex_start[v + 1];
  for (std::size_t i = 1; i < s.vertex_start.size(); ++i) s.vertex_start[i] += s.vertex_start[i - 1];
  s.vertex_faces.resize(3 * m.triangles.size());
  std::vector<std::uint32_t> fill(s.vertex_start.begin(), s.vertex_start.end() - 1);
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (Index v : m.triangles[f]) s.vertex_faces[fill[v]++] = static_cast<std::uint32_t>(f);

  const std::size_t nseed = std::min<std::size_t>(m.triangles.size(), 128);
  for (std::size_t k = 0; k < nseed; ++k)
    s.seed_faces.push_back(static_cast<std::uint32_t>(k * m.triangles.size() / nseed));

  s.triangle_of = morton_order(m, box);
  s.bounds.resize(m.triangles.size());
  for (std::size_t k = 0; k < m.triangles.size(); ++k) {
    const std::uint32_t f = s.triangle_of[k];
    const Eigen::Vector3d a = m.corner(f, 0), b = m.corner(f, 1), c = m.corner(f, 2);
    s.bounds[k] = build_bound(a, b, c);
  }

  s.device = detail::shared_embree_device();
  s.scene = rtcNewScene(s.device);
  if (s.scene == nullptr) throw_embree(s.device, "rtcNewScene");
  // ROBUST: watertight traversal, no float shortcuts that drop hits on edges.
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(s.scene, quality == BuildQuality::high ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry geom = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  if (geom == nullptr) throw_embree(s.device, "rtcNewGeometry");
  // Embree reads vertex buffers with 16-byte loads: one padding float.
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), m.vertices.size() + 1));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), m.triangles.size()));
  if (vertices == nullptr || indices == nullptr) {
    rtcReleaseGeometry(geom);
    throw_embree(s.device, "rtcSetNewGeometryBuffer");
  }
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vertices[3 * i + static_cast<std::size_t>(k)] = static_cast<float>(m.vertices[i][k]);
  for (int k = 0; k < 3; ++k) vertices[3 * m.vertices.size() + static_cast<std::size_t>(k)] = 0.0f;
  for (std::size_t k = 0; k < m.triangles.size(); ++k)
    for (std::size_t i = 0; i < 3; ++i) indices[3 * k + i] = m.triangles[s.triangle_of[k]][i];
  rtcCommitGeometry(geom);
  rtcAttachGeometry(s.scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(s.scene);
  check_embree(s.device, "building the ray scene");
}

RayScene::~RayScene() = default;
RayScene::RayScene(RayScene&&) noexcept = default;
RayScene& RayScene::operator=(RayScene&&) noexcept = default;

const TriangleMesh& RayScene::mesh() const { return impl_->mesh; }

std::optional<RayHit> RayScene::first_hit(const Ray& ray) const { return impl_->first_hit(ray); }

void RayScene::first_hits(std::span<const Ray> rays, std::span<std::optional<RayHit>> hits, bool parallel) const {
  if (rays.size() != hits.size())
    throw InputError("RayScene::first_hits: " + std::to_string(rays.size()) + " rays but " +
                     std::to_string(hits.size()) + " result slots; the spans must have the same length");
  if (!parallel) {
    for (std::size_t i = 0; i < rays.size(); ++i) hits[i] = impl_->first_hit(rays[i]);
    return;
  }
  // Exceptions thrown inside TBB tasks are re-thrown by parallel_for in the
  // calling thread; each ray is independent, so no locking is needed.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), 256),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i) hits[i] = impl_->first_hit(rays[i]);
                    });
}

ClosestPoint RayScene::closest_point(const Eigen::Vector3d& p) const {
  check_point(p, "RayScene::closest_point");
  std::optional<ClosestPoint> c = impl_->closest(p, kInf, std::nullopt);
  // Every non-empty mesh has a closest point; a miss is an internal bug.
  if (!c) throw std::logic_error("RayScene::closest_point: Embree point query visited no triangle");
  return *c;
}

std::optional<ClosestPoint> RayScene::closest_point_within(const Eigen::Vector3d& p, double max_distance) const {
  check_point(p, "RayScene::closest_point_within");
  if (!(max_distance >= 0.0))
    throw InputError("RayScene::closest_point_within: max_distance = " + std::to_string(max_distance) +
                     " must be >= 0");
  return impl_->closest(p, max_distance, std::nullopt);
}

std::optional<ClosestPoint> RayScene::closest_point_within(const Eigen::Vector3d& p, double max_distance,
                                                           std::uint32_t hint) const {
  check_point(p, "RayScene::closest_point_within");
  if (!(max_distance >= 0.0))
    throw InputError("RayScene::closest_point_within: max_distance = " + std::to_string(max_distance) +
                     " must be >= 0");
  if (hint >= impl_->mesh.triangles.size())
    throw InputError("RayScene::closest_point_within: hint triangle " + std::to_string(hint) + " out of range [0, " +
                     std::to_string(impl_->mesh.triangles.size()) + ")");
  return impl_->closest(p, max_distance, hint);
}

bool RayScene::any_within(const Eigen::Vector3d& p, double max_distance) const {
  check_point(p, "RayScene::any_within");
  if (!(max_distance >= 0.0))
    throw InputError("RayScene::any_within: max_distance = " + std::to_string(max_distance) + " must be >= 0");
  return impl_->any_within(p, max_distance);
}

bool RayScene::contains(const Eigen::Vector3d& p) const {
  check_point(p, "RayScene::contains");
  // Three fixed, mutually skew directions that are unlikely to be aligned
  // with modelled features (axis-aligned faces, symmetric tessellations).
  static const std::array<Eigen::Vector3d, 3> directions = {
      Eigen::Vector3d(0.5773, 0.6123, 0.5403).normalized(), Eigen::Vector3d(-0.7071, 0.2357, 0.6667).normalized(),
      Eigen::Vector3d(0.1233, -0.9411, -0.3149).normalized()};
  const double step = 1e-10 * impl_->scale;
  int inside_votes = 0;
  for (const Eigen::Vector3d& d : directions) {
    Ray ray{p, d, 0.0, kInf};
    int crossings = 0;
    const std::size_t limit = 2 * impl_->mesh.triangles.size() + 8;
    for (std::size_t k = 0; k < limit; ++k) {
      const std::optional<RayHit> hit = impl_->first_hit(ray);
      if (!hit) break;
      ++crossings;
      ray.tmin = hit->t + step;
    }
    if (crossings % 2 == 1) ++inside_votes;
  }
  return inside_votes >= 2;
}

}  // namespace inertigrasp::geometry
