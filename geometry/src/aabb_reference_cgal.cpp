// AabbReference: the RayScene queries answered by CGAL's AABB tree in double,
// used as the independent reference in tests and benchmarks.
#include <inertigrasp/geometry/aabb_reference.hpp>
#include <inertigrasp/geometry/error.hpp>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace inertigrasp::geometry {
namespace {

// Epick: exact predicates decide which triangles a ray crosses (a plain
// double kernel skipped a sliver on the mannequin mesh), constructions in
// double give the points.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using CgalRay = Kernel::Ray_3;
using CgalTriangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<CgalTriangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point to_cgal(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
Eigen::Vector3d to_eigen(const Point& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

struct AabbReference::Impl {
  TriangleMesh mesh;
  std::vector<CgalTriangle> triangles;  // non-degenerate ones only
  std::vector<std::uint32_t> mesh_index;  // triangles[i] is mesh triangle mesh_index[i]
  Tree tree;

  std::uint32_t id_of(TriangleIterator it) const {
    return mesh_index[static_cast<std::size_t>(it - triangles.begin())];
  }
};

AabbReference::AabbReference(TriangleMesh mesh) : impl_(std::make_unique<Impl>()) {
  validate(mesh, "AabbReference mesh");
  if (mesh.triangles.empty()) throw InputError("AabbReference mesh: has no triangles; at least one is required");
  Impl& s = *impl_;
  s.mesh = std::move(mesh);
  for (std::size_t f = 0; f < s.mesh.triangles.size(); ++f) {
    CgalTriangle t(to_cgal(s.mesh.corner(f, 0)), to_cgal(s.mesh.corner(f, 1)), to_cgal(s.mesh.corner(f, 2)));
    if (t.is_degenerate()) continue;
    s.triangles.push_back(t);
    s.mesh_index.push_back(static_cast<std::uint32_t>(f));
  }
  if (s.triangles.empty())
    throw InputError("AabbReference mesh: every triangle has zero area; at least one proper triangle is required");
  s.tree.insert(s.triangles.begin(), s.triangles.end());
  s.tree.build();
  s.tree.accelerate_distance_queries();
}

AabbReference::~AabbReference() = default;
AabbReference::AabbReference(AabbReference&&) noexcept = default;
AabbReference& AabbReference::operator=(AabbReference&&) noexcept = default;

const TriangleMesh& AabbReference::mesh() const { return impl_->mesh; }

std::optional<RayHit> AabbReference::first_hit(const Ray& ray) const {
  validate(ray);
  const Impl& s = *impl_;
  // CGAL rays have no tmin: start the ray at origin + tmin direction. The
  // first intersection beyond that is the answer unless it lies past tmax.
  const Eigen::Vector3d start = ray.origin + ray.tmin * ray.direction;
  const CgalRay query(to_cgal(start), Vector(ray.direction.x(), ray.direction.y(), ray.direction.z()));
  const auto result = s.tree.first_intersection(query);
  if (!result) return std::nullopt;
  Eigen::Vector3d point;
  if (const Point* p = boost::get<Point>(&result->first)) {
    point = to_eigen(*p);
  } else if (const auto* seg = boost::get<Kernel::Segment_3>(&result->first)) {
    // The ray runs inside the triangle's plane: the nearer end is the hit.
    const Eigen::Vector3d a = to_eigen(seg->source()), b = to_eigen(seg->target());
    point = (a - start).squaredNorm() <= (b - start).squaredNorm() ? a : b;
  } else {
    return std::nullopt;
  }
  RayHit hit;
  hit.triangle = s.id_of(result->second);
  hit.point = point;
  const double d2 = ray.direction.squaredNorm();
  hit.t = (point - ray.origin).dot(ray.direction) / d2;
  if (hit.t > ray.tmax) return std::nullopt;
  hit.distance = (point - ray.origin).norm();
  hit.normal = unit_normal(s.mesh, hit.triangle);
  // Barycentrics of the point in its triangle (least squares on the plane).
  const Eigen::Vector3d a = s.mesh.corner(hit.triangle, 0);
  const Eigen::Vector3d e1 = s.mesh.corner(hit.triangle, 1) - a, e2 = s.mesh.corner(hit.triangle, 2) - a;
  const Eigen::Vector3d r = point - a;
  const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2), det = d11 * d22 - d12 * d12;
  hit.u = (d22 * e1.dot(r) - d12 * e2.dot(r)) / det;
  hit.v = (d11 * e2.dot(r) - d12 * e1.dot(r)) / det;
  return hit;
}

void AabbReference::first_hits(std::span<const Ray> rays, std::span<std::optional<RayHit>> hits) const {
  if (rays.size() != hits.size())
    throw InputError("AabbReference::first_hits: " + std::to_string(rays.size()) + " rays but " +
                     std::to_string(hits.size()) + " result slots; the spans must have the same length");
  for (std::size_t i = 0; i < rays.size(); ++i) hits[i] = first_hit(rays[i]);
}

ClosestPoint AabbReference::closest_point(const Eigen::Vector3d& p) const {
  if (!p.allFinite())
    throw InputError("AabbReference::closest_point: query point has a non-finite coordinate (NaN or inf)");
  const auto [point, id] = impl_->tree.closest_point_and_primitive(to_cgal(p));
  const Eigen::Vector3d q = to_eigen(point);
  return ClosestPoint{q, impl_->id_of(id), (q - p).norm()};
}

std::optional<ClosestPoint> AabbReference::closest_point_within(const Eigen::Vector3d& p, double max_distance) const {
  if (!(max_distance >= 0.0))
    throw InputError("AabbReference::closest_point_within: max_distance = " + std::to_string(max_distance) +
                     " must be >= 0");
  const ClosestPoint c = closest_point(p);
  if (c.distance > max_distance) return std::nullopt;
  return c;
}

}  // namespace inertigrasp::geometry
