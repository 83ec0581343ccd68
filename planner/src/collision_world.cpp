// The CollisionWorld (collision.hpp): builds the BVHs once, then combines the
// primitive queries of collision_fcl.cpp / collision_embree.cpp per part.
#include "collision_internal.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/collision.hpp>

#include <algorithm>
#include <map>
#include <cmath>
#include <mutex>
#include <unordered_map>

namespace inertigrasp::planner {

const char* to_string(CollisionBackend backend) {
  switch (backend) {
    case CollisionBackend::Fcl: return "fcl";
    case CollisionBackend::EmbreeSpheres: return "embree-spheres";
    case CollisionBackend::Hybrid: return "hybrid";
  }
  return "unknown";
}

const char* to_string(CollisionTarget target) {
  switch (target) {
    case CollisionTarget::Object: return "object";
    case CollisionTarget::Obstacle: return "obstacle";
    case CollisionTarget::Table: return "table";
  }
  return "unknown";
}

std::string CollisionResult::describe(const Environment& environment) const {
  if (hits.empty()) return "collision-free";
  std::string text;
  for (const auto& hit : hits) {
    if (!text.empty()) text += "; ";
    // Appends one piece at a time (g++ 12 warns falsely, -Wrestrict, on
    // "literal" + std::string temporaries).
    text.append(to_string(hit.part)).append(" hits the ").append(to_string(hit.target));
    if (hit.target == CollisionTarget::Obstacle) {
      text.append(" ").append(std::to_string(hit.obstacle));
      const auto i = static_cast<std::size_t>(hit.obstacle);
      if (i < environment.obstacles.size() && !environment.obstacles[i].name.empty())
        text.append(" '").append(environment.obstacles[i].name).append("'");
    }
  }
  return text;
}

std::string ArmCollision::describe(const robot::RobotModel& model, const Environment& environment) const {
  std::string text = "link '";
  text += link >= 0 && static_cast<std::size_t>(link) < model.links().size() ? model.links()[static_cast<std::size_t>(link)].name
                                                                             : std::to_string(link);
  text.append("' hits the ").append(to_string(target));
  if (target == CollisionTarget::Obstacle) {
    text.append(" ").append(std::to_string(obstacle));
    const auto i = static_cast<std::size_t>(obstacle);
    if (i < environment.obstacles.size() && !environment.obstacles[i].name.empty())
      text.append(" '").append(environment.obstacles[i].name).append("'");
  }
  return text;
}

namespace {

// Closed surface: every undirected edge is shared by exactly two triangles.
bool is_closed(const geometry::TriangleMesh& mesh) {
  std::unordered_map<std::uint64_t, int> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      std::uint64_t a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      if (a > b) std::swap(a, b);
      ++edges[(a << 32) | b];
    }
  return std::all_of(edges.begin(), edges.end(), [](const auto& e) { return e.second == 2; });
}

double lowest_z(const Sphere& s) { return s.center.z() - s.radius; }
double lowest_z(const Capsule& c) { return std::min(c.a.z(), c.b.z()) - c.radius; }
double lowest_z(const OrientedBox& b) {
  return b.X_OB.translation().z() - b.X_OB.linear().row(2).cwiseAbs().dot(b.half_extents);
}

// Lowest z_O of an arm shape posed by X_OS.
double lowest_z(const robot::CollisionShape& shape, const Eigen::Isometry3d& X_OS) {
  const Eigen::Vector3d c = X_OS.translation();
  const Eigen::Matrix3d& R = X_OS.linear();
  switch (shape.kind) {
    case robot::CollisionShape::Kind::Sphere: return c.z() - shape.radius;
    case robot::CollisionShape::Kind::Box: return c.z() - 0.5 * R.row(2).cwiseAbs().dot(shape.size);
    case robot::CollisionShape::Kind::Cylinder: {
      const double axis_z = std::abs(R(2, 2));  // the axis is the shape's z
      return c.z() - 0.5 * shape.length * axis_z - shape.radius * std::sqrt(std::max(0.0, 1.0 - axis_z * axis_z));
    }
    case robot::CollisionShape::Kind::Mesh: {
      double lowest = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& v : shape.mesh->vertices) lowest = std::min(lowest, (X_OS * v).z());
      return lowest;
    }
  }
  return c.z();
}

// One mesh as both backends see it.
struct Target {
  const detail::FclMesh* fcl;
  const geometry::RayScene* rays;  ///< the surface parts must not cross
  const geometry::Box3* bounds;    ///< the surface's bounding box
  /// The closed solid parts must not lie in (the object's solid, a closed
  /// obstacle's own surface), or null.
  const geometry::RayScene* inside;
  const geometry::Box3* inside_bounds;
  [[nodiscard]] bool closed() const { return inside != nullptr; }
};

bool intersects(const Target& t, const Sphere& s, CollisionBackend backend, double) {
  return backend == CollisionBackend::Fcl ? detail::fcl_intersects(*t.fcl, s)
                                          : detail::embree_intersects(*t.rays, *t.bounds, s);
}
bool intersects(const Target& t, const Capsule& c, CollisionBackend backend, double excess) {
  return backend == CollisionBackend::EmbreeSpheres ? detail::embree_intersects(*t.rays, *t.bounds, c, excess)
                                                    : detail::fcl_intersects(*t.fcl, c);
}
bool intersects(const Target& t, const OrientedBox& b, CollisionBackend backend, double excess) {
  return backend == CollisionBackend::EmbreeSpheres ? detail::embree_intersects(*t.rays, *t.bounds, b, excess)
                                                    : detail::fcl_intersects(*t.fcl, b);
}

}  // namespace

std::optional<bool> detail::link_hits_object(const geometry::GraspObject& object, const Capsule& link,
                                             const CollisionOptions& options) {
  if (options.backend != CollisionBackend::EmbreeSpheres) return std::nullopt;
  return detail::embree_intersects(object.rays(), object.bounds(), link, options.cover_excess);
}

namespace {

// Inside the closed solid? Never outside its bounding box (no parity rays then).
bool contains(const Target& t, const Eigen::Vector3d& p) {
  return detail::squared_distance(*t.inside_bounds, p) == 0.0 && t.inside->contains(p);
}

void check_options(const GripperBody& body, const CollisionOptions& options) {
  // gripper_body() builds finite bodies; a body assembled by hand may not be.
  bool finite = body.palm.X_OB.matrix().allFinite() && body.palm.half_extents.allFinite();
  for (const auto& s : body.fingertips) finite = finite && s.center.allFinite() && std::isfinite(s.radius);
  for (const auto& c : body.links) finite = finite && c.a.allFinite() && c.b.allFinite() && std::isfinite(c.radius);
  if (!finite) throw InputError("collision: the gripper body has a non-finite coordinate or size");
  double smallest_tip = std::numeric_limits<double>::infinity();
  for (const auto& s : body.fingertips) smallest_tip = std::min(smallest_tip, s.radius);
  if (!std::isfinite(options.fingertip_tolerance) || options.fingertip_tolerance < 0.0 ||
      (!body.fingertips.empty() && options.fingertip_tolerance >= smallest_tip))
    throw InputError("collision: fingertip_tolerance = " + std::to_string(options.fingertip_tolerance) +
                     " is not accepted; a length in [0, fingertip radius) is");
  if (!std::isfinite(options.cover_excess) || options.cover_excess <= 0.0)
    throw InputError("collision: cover_excess = " + std::to_string(options.cover_excess) +
                     " is not accepted; a finite value > 0 is");
}

// Link i joins the palm when its upper end lies on the palm's lower face
// (within the link radius) inside the face's rectangle. A connected piece of
// the body that crosses no triangle of a closed mesh is wholly inside or
// wholly outside it, so one inside test per piece decides.
std::vector<bool> links_joined_to_palm(const GripperBody& body) {
  std::vector<bool> joined(body.links.size());
  const Eigen::Isometry3d X_BO = body.palm.X_OB.inverse(Eigen::Isometry);
  const Eigen::Vector3d& h = body.palm.half_extents;
  for (std::size_t i = 0; i < body.links.size(); ++i) {
    const Eigen::Vector3d top_B = X_BO * body.links[i].b;
    joined[i] = std::abs(top_B.x()) <= h.x() && std::abs(top_B.y()) <= h.y() &&
                std::abs(top_B.z() + h.z()) <= body.links[i].radius;
  }
  return joined;
}

}  // namespace

struct CollisionWorld::Impl {
  std::shared_ptr<const geometry::GraspObject> object;
  Environment environment;
  // The object's FCL model is built on first use (std::call_once, so still
  // safe from many threads): the default backend never needs it, and on a
  // large mesh it costs more than planning (docs/performance.md).
  mutable std::once_flag object_fcl_once;
  mutable std::shared_ptr<const detail::FclMesh> object_fcl;
  std::vector<std::shared_ptr<const detail::FclMesh>> obstacle_fcl;
  std::vector<std::unique_ptr<geometry::RayScene>> obstacle_rays;
  std::vector<bool> obstacle_closed;
  geometry::Box3 object_bounds, object_solid_bounds;
  std::vector<geometry::Box3> obstacle_bounds;
  // FCL models of the robots' mesh shapes, built on first use.
  mutable std::mutex arm_meshes_mutex;
  mutable std::map<const geometry::TriangleMesh*, std::shared_ptr<const detail::FclMesh>> arm_meshes;

  [[nodiscard]] const detail::FclMesh* arm_mesh(const robot::CollisionShape& shape) const {
    if (shape.kind != robot::CollisionShape::Kind::Mesh) return nullptr;
    const std::lock_guard<std::mutex> lock(arm_meshes_mutex);
    auto& model = arm_meshes[shape.mesh.get()];
    if (!model) model = detail::make_fcl_mesh(*shape.mesh);
    return model.get();
  }

  [[nodiscard]] Target object_target(CollisionBackend backend) const {
    if (backend != CollisionBackend::EmbreeSpheres)
      std::call_once(object_fcl_once, [this] { object_fcl = detail::make_fcl_mesh(object->mesh()); });
    return {object_fcl.get(), &object->rays(), &object_bounds,
            object->has_mass_properties() ? &object->solid_rays() : nullptr, &object_solid_bounds};
  }
  [[nodiscard]] Target obstacle_target(std::size_t i) const {
    return {obstacle_fcl[i].get(), obstacle_rays[i].get(), &obstacle_bounds[i],
            obstacle_closed[i] ? obstacle_rays[i].get() : nullptr, &obstacle_bounds[i]};
  }
};

CollisionWorld::CollisionWorld(std::shared_ptr<const geometry::GraspObject> object, Environment environment)
    : impl_(std::make_unique<Impl>()) {
  if (!object) throw InputError("CollisionWorld: the object is null");
  validate(environment);
  impl_->object = std::move(object);
  impl_->object_bounds = geometry::bounding_box(impl_->object->mesh());
  impl_->object_solid_bounds = geometry::bounding_box(impl_->object->solid());
  for (const auto& obstacle : environment.obstacles) {
    geometry::TriangleMesh mesh = mesh_in_object_frame(obstacle);
    impl_->obstacle_fcl.push_back(detail::make_fcl_mesh(mesh));
    impl_->obstacle_closed.push_back(is_closed(mesh));
    impl_->obstacle_bounds.push_back(geometry::bounding_box(mesh));
    impl_->obstacle_rays.push_back(std::make_unique<geometry::RayScene>(std::move(mesh)));
  }
  impl_->environment = std::move(environment);
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

const geometry::GraspObject& CollisionWorld::object() const { return *impl_->object; }
const Environment& CollisionWorld::environment() const { return impl_->environment; }
bool CollisionWorld::obstacle_is_closed(std::size_t i) const { return impl_->obstacle_closed.at(i); }

CollisionResult CollisionWorld::check(const GripperDescription& gripper, const Grasp& grasp,
                                      const CollisionOptions& options) const {
  return check(gripper_body(gripper, grasp), options);
}

CollisionResult CollisionWorld::check(const GripperBody& body, const CollisionOptions& options) const {
  check_options(body, options);
  CollisionResult result;
  // Records a hit unless already listed; true when the caller should stop.
  const auto add = [&](GripperPart part, CollisionTarget target, int obstacle) {
    const bool listed = std::any_of(result.hits.begin(), result.hits.end(), [&](const CollisionHit& h) {
      return h.part == part && h.target == target && h.obstacle == obstacle;
    });
    if (!listed) result.hits.push_back({part, target, obstacle});
    return options.first_hit_only;
  };
  const auto tip = [](std::size_t i) { return GripperPart{GripperPartKind::Fingertip, static_cast<int>(i)}; };
  const auto link = [](std::size_t i) { return GripperPart{GripperPartKind::Link, static_cast<int>(i)}; };
  const GripperPart palm{GripperPartKind::Palm, 0};
  const auto backend = options.backend;
  const double excess = options.cover_excess;

  // The table first: a few comparisons.
  if (const auto& h = impl_->environment.table_height) {
    for (std::size_t i = 0; i < body.fingertips.size(); ++i)
      if (lowest_z(body.fingertips[i]) < *h && add(tip(i), CollisionTarget::Table, -1)) return result;
    for (std::size_t i = 0; i < body.links.size(); ++i)
      if (lowest_z(body.links[i]) < *h && add(link(i), CollisionTarget::Table, -1)) return result;
    if (lowest_z(body.palm) < *h && add(palm, CollisionTarget::Table, -1)) return result;
  }

  const std::vector<bool> joined = options.detect_enclosed ? links_joined_to_palm(body) : std::vector<bool>{};

  // Against one mesh; `shrink` is subtracted from the fingertip radii.
  // The links first: they are what rejects most grasps and cheap to test
  // (each cover sphere clear of the mesh's bounding box costs no query);
  // then the fingertips (a generator's fingertip touches the surface and
  // rarely collides, but its tangent sphere is a costly query), then the
  // palm (its subdivision is the costliest). In first-hit mode the order
  // decides only which part is reported.
  const auto against = [&](const Target& target, CollisionTarget kind, int obstacle, double shrink) {
    for (std::size_t i = 0; i < body.links.size(); ++i)
      if (intersects(target, body.links[i], backend, excess) && add(link(i), kind, obstacle)) return true;
    for (std::size_t i = 0; i < body.fingertips.size(); ++i) {
      const Sphere s{body.fingertips[i].center, body.fingertips[i].radius - shrink};
      if (intersects(target, s, backend, excess) && add(tip(i), kind, obstacle)) return true;
    }
    if (intersects(target, body.palm, backend, excess) && add(palm, kind, obstacle)) return true;
    if (options.detect_enclosed && target.closed()) {
      // A connected piece of the body that crosses no triangle is wholly
      // inside or wholly outside, so one point per piece decides. Each
      // fingertip with its link is a piece; it joins the palm when the link
      // reaches the palm's lower face. Inside tests cost several rays each,
      // so the common case (every link joined) tests only the palm centre.
      const Eigen::Vector3d palm_center = body.palm.X_OB.translation();
      for (std::size_t i = 0; i < body.fingertips.size(); ++i)
        if (!joined[i] && contains(target, body.fingertips[i].center) && add(tip(i), kind, obstacle)) return true;
      if (contains(target, palm_center) && add(palm, kind, obstacle)) return true;
    }
    return false;
  };
  if (options.include_object &&
      against(impl_->object_target(backend), CollisionTarget::Object, -1, options.fingertip_tolerance))
    return result;
  for (std::size_t i = 0; i < impl_->obstacle_fcl.size(); ++i)
    if (against(impl_->obstacle_target(i), CollisionTarget::Obstacle, static_cast<int>(i), 0.0)) return result;
  return result;
}

std::optional<ArmCollision> CollisionWorld::check_arm(const robot::RobotModel& model,
                                                     const std::vector<robot::PosedShape>& shapes,
                                                     const Eigen::Isometry3d& X_OB) const {
  const auto& table = impl_->environment.table_height;
  const auto near = [](const geometry::Box3& box, const Eigen::Vector3d& center, double radius) {
    return detail::squared_distance(box, center) <= radius * radius;
  };
  for (const robot::PosedShape& posed : shapes) {
    const robot::CollisionShape& shape = robot::shape_of(model, posed);
    const Eigen::Isometry3d X_OS = X_OB * posed.X_BS;
    const robot::BoundingSphere sphere = robot::bounding_sphere(shape);
    const Eigen::Vector3d center = X_OS * sphere.center;
    const auto hit = [&](CollisionTarget target, int obstacle) { return ArmCollision{posed.link, target, obstacle}; };
    // Resting on the table (the base stands on it) is not a collision.
    constexpr double kTableContact = 1e-6;
    if (table && lowest_z(shape, X_OS) < *table - kTableContact) return hit(CollisionTarget::Table, -1);
    if (near(impl_->object_solid_bounds, center, sphere.radius)) {
      const Target object = impl_->object_target(CollisionBackend::Fcl);
      if (detail::fcl_intersects(*object.fcl, shape, X_OS, impl_->arm_mesh(shape)) ||
          (object.closed() && contains(object, X_OS.translation())))
        return hit(CollisionTarget::Object, -1);
    }
    for (std::size_t i = 0; i < impl_->obstacle_fcl.size(); ++i) {
      if (!near(impl_->obstacle_bounds[i], center, sphere.radius)) continue;
      const Target obstacle = impl_->obstacle_target(i);
      if (detail::fcl_intersects(*obstacle.fcl, shape, X_OS, impl_->arm_mesh(shape)) ||
          (obstacle.closed() && contains(obstacle, X_OS.translation())))
        return hit(CollisionTarget::Obstacle, static_cast<int>(i));
    }
  }
  return std::nullopt;
}

ClearanceResult CollisionWorld::clearance(const GripperDescription& gripper, const Grasp& grasp) const {
  return clearance(gripper_body(gripper, grasp));
}

ClearanceResult CollisionWorld::clearance(const GripperBody& body) const {
  ClearanceResult best;
  const auto offer = [&](double distance, GripperPart part, CollisionTarget target, int obstacle) {
    if (distance < best.distance) best = {std::max(0.0, distance), part, target, obstacle};
  };
  const auto tip = [](std::size_t i) { return GripperPart{GripperPartKind::Fingertip, static_cast<int>(i)}; };
  const auto link = [](std::size_t i) { return GripperPart{GripperPartKind::Link, static_cast<int>(i)}; };
  const GripperPart palm{GripperPartKind::Palm, 0};

  if (const auto& h = impl_->environment.table_height) {
    for (std::size_t i = 0; i < body.fingertips.size(); ++i)
      offer(lowest_z(body.fingertips[i]) - *h, tip(i), CollisionTarget::Table, -1);
    for (std::size_t i = 0; i < body.links.size(); ++i)
      offer(lowest_z(body.links[i]) - *h, link(i), CollisionTarget::Table, -1);
    offer(lowest_z(body.palm) - *h, palm, CollisionTarget::Table, -1);
  }
  const std::vector<bool> joined = links_joined_to_palm(body);
  for (std::size_t o = 0; o < impl_->obstacle_fcl.size() && best.distance > 0.0; ++o) {
    const Target target = impl_->obstacle_target(o);
    const int index = static_cast<int>(o);
    const auto touching = [&](GripperPart part) { offer(0.0, part, CollisionTarget::Obstacle, index); };
    // FCL's distance is undefined for intersecting pairs, so intersections
    // first, then parts wholly inside, then distances.
    bool zero = false;
    for (std::size_t i = 0; i < body.fingertips.size() && !zero; ++i)
      if ((zero = detail::fcl_intersects(*target.fcl, body.fingertips[i]))) touching(tip(i));
    for (std::size_t i = 0; i < body.links.size() && !zero; ++i)
      if ((zero = detail::fcl_intersects(*target.fcl, body.links[i]))) touching(link(i));
    if (!zero && (zero = detail::fcl_intersects(*target.fcl, body.palm))) touching(palm);
    if (!zero && target.closed()) {
      for (std::size_t i = 0; i < body.fingertips.size() && !zero; ++i)
        if (!joined[i] && (zero = contains(target, body.fingertips[i].center))) touching(tip(i));
      if (!zero && (zero = contains(target, body.palm.X_OB.translation()))) touching(palm);
    }
    if (zero) continue;
    for (std::size_t i = 0; i < body.fingertips.size(); ++i)
      offer(detail::fcl_distance(*target.fcl, body.fingertips[i]), tip(i), CollisionTarget::Obstacle, index);
    for (std::size_t i = 0; i < body.links.size(); ++i)
      offer(detail::fcl_distance(*target.fcl, body.links[i]), link(i), CollisionTarget::Obstacle, index);
    offer(detail::fcl_distance(*target.fcl, body.palm), palm, CollisionTarget::Obstacle, index);
  }
  return best;
}

}  // namespace inertigrasp::planner
