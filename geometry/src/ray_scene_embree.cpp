// RayScene on Embree 3: float BVH traversal, double-precision answers.
//
// Embree finds a candidate triangle in float; the hit is then recomputed on
// the double triangle (Moller & Trumbore, "Fast, minimum storage ray/triangle
// intersection", JGT 1997). When the float answer lands just outside the
// double triangle (a ray through an edge or vertex), the triangles sharing a
// vertex with it are tried in double too, so the reported triangle is one the
// double ray really crosses. Closest points come from one of two exact
// searches, the patch tree or Embree's point query over the triangles
// (closest_point_search.hpp); both give the same bits.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/ray_scene.hpp>

#include "closest_points.hpp"
#include "embree_support.hpp"
#include "closest_points_embree.hpp"
#include "patch_tree.hpp"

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

// The patch tree pays off only when patches hold many triangles (a fine
// tessellation of a smooth or flat surface). On a coarse or noisy mesh a
// patch is a triangle or two, and its frame and outline cost more than
// Embree's per-triangle test. The crossover, measured: docs/performance.md.
constexpr double kPatchTreeMinMeanSize = 8.0;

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

struct RayScene::Impl {
  TriangleMesh mesh;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  // Triangles around each vertex (CSR), used when the float hit falls just
  // outside the double triangle.
  std::vector<std::uint32_t> vertex_start, vertex_faces;
  double scale = 1.0;  // bounding-box diagonal, for the parity stepping
  // A spread-out sample of triangles (one corner each) whose nearest one to
  // the query seeds the point-query radius, instead of an infinite sphere:
  // faster for points away from the surface, no change for points near it
  // (bench/ray_scene_bench.cpp; docs/performance.md).
  std::vector<std::uint32_t> seed_faces;
  // Embree sees the triangles in Morton order of their centroids (its
  // primitive k is mesh triangle triangle_of[k]); every answer is reported
  // in mesh triangle ids.
  std::vector<std::uint32_t> triangle_of;
  // Closest points and the within test: the patch tree (patch_tree.hpp)
  // when the mesh's patches are large, else Embree's point query over the
  // triangles (closest_points_embree.hpp); the same answers either way
  // (docs/geometry.md). Built on `mesh` above, which never moves (Impl
  // lives on the heap).
  std::unique_ptr<const detail::ClosestPointSearch> points;

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
  }

  std::optional<RayHit> refine(const Ray& ray, std::uint32_t f) const;
  std::optional<RayHit> first_hit(const Ray& ray) const;
  std::optional<RayHit> first_hit_unit(const Ray& unit_ray) const;  // |direction| = 1, checked
  std::optional<ClosestPoint> closest(const Eigen::Vector3d& p, double max_distance,
                                      std::optional<std::uint32_t> hint) const;
  bool any_within(const Eigen::Vector3d& p, double max_distance) const;

};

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
  const Eigen::Vector3d c = closest_on_triangle(p, mesh.corner(seed, 0), mesh.corner(seed, 1), mesh.corner(seed, 2));
  detail::ClosestCandidate best{(c - p).squaredNorm(), seed, c};
  points->closest(p, max_distance, best);
  const double d = std::sqrt(best.d2);
  if (!(d <= max_distance)) return std::nullopt;
  return ClosestPoint{best.point, best.triangle, d};
}

bool RayScene::Impl::any_within(const Eigen::Vector3d& p, double max_distance) const {
  return points->any_within(p, max_distance);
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
  s.scale = std::max(box.diagonal(), std::numeric_limits<double>::min());

  detail::vertex_faces(m, s.vertex_start, s.vertex_faces);

  const std::size_t nseed = std::min<std::size_t>(m.triangles.size(), 128);
  for (std::size_t k = 0; k < nseed; ++k)
    s.seed_faces.push_back(static_cast<std::uint32_t>(k * m.triangles.size() / nseed));

  s.triangle_of = detail::morton_order(m, box);
  s.device = detail::shared_embree_device();
  s.scene = detail::new_triangle_scene(
      m, s.triangle_of, quality == BuildQuality::high ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM);
  detail::PatchGrouping patches = detail::group_into_patches(m, s.vertex_start, s.vertex_faces);
  if (patches.mean_size() >= kPatchTreeMinMeanSize)
    s.points = std::make_unique<detail::PatchTree>(m, std::move(patches));
  else
    s.points = std::make_unique<detail::EmbreeClosestPoints>(m, s.scene, s.triangle_of);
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
