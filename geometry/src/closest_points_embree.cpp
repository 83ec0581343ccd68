// Embree's closest-point search (closest_points_embree.hpp). Closest
// points are computed in double in the point-query callback (region
// classification after Ericson, "Real-Time Collision Detection", section
// 5.1.5); the float query radius is padded by a few float ulps of the scene
// size so float culling cannot drop the true nearest triangle.
#include "closest_points_embree.hpp"

#include "closest_points.hpp"
#include "embree_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace inertigrasp::geometry::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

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
using TriangleBound = EmbreeClosestPoints::TriangleBound;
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

EmbreeClosestPoints::EmbreeClosestPoints(const TriangleMesh& mesh)
    : mesh_(&mesh), own_order_(morton_order(mesh, bounding_box(mesh))), triangle_of_(own_order_) {
  scene_ = new_triangle_scene(mesh, triangle_of_, RTC_BUILD_QUALITY_MEDIUM);
  build_bounds();
}

EmbreeClosestPoints::EmbreeClosestPoints(const TriangleMesh& mesh, RTCScene scene,
                                         std::span<const std::uint32_t> triangle_of)
    : mesh_(&mesh), triangle_of_(triangle_of), scene_(scene) {
  rtcRetainScene(scene_);
  build_bounds();
}

// Morton order (the scene's primitive order) keeps the bounds one query
// reads close together in memory.
void EmbreeClosestPoints::build_bounds() {
  const Box3 box = bounding_box(*mesh_);
  const double max_abs = std::max(box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff());
  float_pad_ = 8.0 * std::numeric_limits<float>::epsilon() * max_abs;
  bounds_.resize(triangle_of_.size());
  for (std::size_t k = 0; k < triangle_of_.size(); ++k) {
    const std::uint32_t f = triangle_of_[k];
    bounds_[k] = build_bound(mesh_->corner(f, 0), mesh_->corner(f, 1), mesh_->corner(f, 2));
  }
}

EmbreeClosestPoints::~EmbreeClosestPoints() {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
}

// The float query point is off by up to an ulp of |p|: the scene's float
// rounding plus that.
double EmbreeClosestPoints::query_pad(const Eigen::Vector3d& p) const {
  return float_pad_ + 4.0 * std::numeric_limits<float>::epsilon() * p.cwiseAbs().maxCoeff();
}

namespace {

// Embree's query sphere about p: max_distance, padded and rounded up.
RTCPointQuery float_query(const Eigen::Vector3d& p, double max_distance, double pad) {
  RTCPointQuery query;
  query.x = static_cast<float>(p.x());
  query.y = static_cast<float>(p.y());
  query.z = static_cast<float>(p.z());
  query.time = 0.0f;
  query.radius = std::isinf(max_distance) ? std::numeric_limits<float>::infinity()
                                          : round_up(max_distance * (1.0 + 1e-6) + pad);
  return query;
}

}  // namespace

void EmbreeClosestPoints::closest(const Eigen::Vector3d& p, double max_distance, ClosestCandidate& best) const {
  const double pad = query_pad(p);
  ClosestQuery q{mesh_, bounds_.data(), triangle_of_.data(), p, pad, max_distance};
  q.best_d2 = best.d2;
  q.best_d = std::sqrt(best.d2);
  q.best_f = best.triangle;
  q.best_point = best.point;
  RTCPointQuery query = float_query(p, max_distance, pad);
  if (q.best_d < kInf) query.radius = std::min(query.radius, round_up(q.best_d * (1.0 + 1e-6) + pad));
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene_, &query, &context, closest_point_callback, &q);
  best = {q.best_d2, q.best_f, q.best_point};
}

bool EmbreeClosestPoints::any_within(const Eigen::Vector3d& p, double max_distance) const {
  WithinQuery q{mesh_, bounds_.data(), triangle_of_.data(), p, max_distance};
  RTCPointQuery query = float_query(p, max_distance, query_pad(p));
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene_, &query, &context, within_callback, &q);
  return q.found;
}

}  // namespace inertigrasp::geometry::detail
