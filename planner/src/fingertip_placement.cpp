// Offset-surface queries and the seed paper's sub-algorithm 2 (see
// fingertip_placement.hpp for the construction and its conventions).
#include <inertigrasp/planner/fingertip_placement.hpp>

#include <inertigrasp/geometry/error.hpp>

#include "generator_internal.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace inertigrasp::planner {

namespace {

constexpr int kMaxMarchSteps = 200;

struct Segment {
  Eigen::Vector3d from, dir;  // dir unit
  [[nodiscard]] Eigen::Vector3d point(double s) const { return from + s * dir; }
  [[nodiscard]] Eigen::Vector3d tangent(double) const { return dir; }
};

struct Arc {
  Eigen::Vector3d center, u, v;
  double radius;
  [[nodiscard]] Eigen::Vector3d point(double psi) const {
    return center + radius * (std::cos(psi) * u + std::sin(psi) * v);
  }
  [[nodiscard]] Eigen::Vector3d tangent(double psi) const {
    return radius * (-std::sin(psi) * u + std::cos(psi) * v);
  }
};

}  // namespace

OffsetSurface::OffsetSurface(const geometry::RayScene& scene, double fingertip_radius, double relative_tolerance)
    : scene_(&scene), radius_(fingertip_radius), tolerance_(relative_tolerance * fingertip_radius) {
  if (!std::isfinite(fingertip_radius) || fingertip_radius <= 0.0)
    throw InputError("OffsetSurface: fingertip radius " + std::to_string(fingertip_radius) +
                     " must be finite and > 0");
  if (!(relative_tolerance > 0.0 && relative_tolerance <= 1e-3))
    throw InputError("OffsetSurface: relative tolerance " + std::to_string(relative_tolerance) +
                     " must be in (0, 1e-3]");
}

double OffsetSurface::excess(const Eigen::Vector3d& x) const { return scene_->closest_point(x).distance - radius_; }

// March along the curve c(u), u in [0, length], to the first root of
// f(u) = dist(c(u), surface) - R_f.
// - Conservative advancement: dist is 1-Lipschitz and the curve moves at
//   most `speed` per unit of u, so a step of f / speed cannot pass a contact.
// - Newton on f (slope = grad dist . c'(u), grad dist = (x - p) / |x - p|)
//   may go further than that safe step, but by at most 0.5 R_f of travel.
//   That unverified stretch can only skip a region of the offset surface it
//   clips, and a chord of length l clips at most l^2 / (8 R_f) = R_f / 32
//   deep (every offset region contains a ball of radius R_f about each
//   surface point). The end position is always verified exactly.
// - Once a step lands inside (f < 0) the root is bracketed and found by the
//   Newton from the bracket end nearer the root while it stays inside the
//   bracket, else the Illinois variant of regula falsi.
// A tangent approach converges too (Newton halves the distance to the
// tangent point per step); a path ending with f > 0 is NoTouch.
template <class Curve>
Touch OffsetSurface::march(const Curve& curve, double speed, double length, std::optional<std::uint32_t> hint) const {
  struct Probe {
    double f;
    double slope;  // df/du, from grad dist = (x - p) / |x - p|
    Eigen::Vector3d x;
    geometry::ClosestPoint closest;
  };
  // nullopt: farther than the rest of the path can reach. Each query is
  // seeded with the previous probe's triangle (a nearby point's answer, so
  // a tight first search sphere); the answer does not depend on the seed.
  auto probe = [&](double u) -> std::optional<Probe> {
    const Eigen::Vector3d x = curve.point(u);
    const double reach = radius_ + speed * (length - u) + 2.0 * tolerance_;
    const std::optional<geometry::ClosestPoint> closest =
        hint ? scene_->closest_point_within(x, reach, *hint) : scene_->closest_point_within(x, reach);
    if (!closest) return std::nullopt;
    hint = closest->triangle;
    const double slope =
        closest->distance > 0.0 ? ((x - closest->point) / closest->distance).dot(curve.tangent(u)) : 0.0;
    return Probe{closest->distance - radius_, slope, x, *closest};
  };
  auto touch_at = [](double u, const Probe& p) { return Touch{TouchStatus::Touch, u, p.x, p.closest}; };
  const double max_extra = 0.5 * radius_ / speed;

  double u = 0.0;
  std::optional<Probe> at = probe(u);
  if (!at) return Touch{};
  if (std::abs(at->f) <= tolerance_) return touch_at(u, *at);
  if (at->f < 0.0) return Touch{TouchStatus::StartsInside, 0.0, at->x, at->closest};
  for (int step = 0; step < kMaxMarchSteps; ++step) {
    const double safe = at->f / speed;
    double du = safe;
    if (at->slope < 0.0) du = std::max(safe, std::min(-at->f / at->slope, safe + max_extra));
    const double next_u = std::min(u + du, length);
    std::optional<Probe> next = probe(next_u);
    if (!next) return Touch{};
    if (std::abs(next->f) <= tolerance_) return touch_at(next_u, *next);
    if (next->f > 0.0) {
      if (next_u >= length) return Touch{};
      u = next_u;
      at = next;
      continue;
    }
    // Bracketed: f(a) > 0 > f(b). Newton from the end nearer the root when
    // it stays inside the bracket, else Illinois regula falsi.
    // (fa, fb are the true values; wa, wb the Illinois-weighted ones.)
    double a = u, fa = at->f, b = next_u, fb = next->f, wa = fa, wb = fb;
    double slope_a = at->slope, slope_b = next->slope;
    int side = 0;
    for (int i = 0; i < kMaxMarchSteps; ++i) {
      double m = std::abs(fb) < std::abs(fa) ? (slope_b != 0.0 ? b - fb / slope_b : b)
                                             : (slope_a != 0.0 ? a - fa / slope_a : a);
      if (!(m > a && m < b)) m = (a * wb - b * wa) / (wb - wa);
      if (!(m > a && m < b)) m = 0.5 * (a + b);
      const std::optional<Probe> mid = probe(m);
      if (!mid) return Touch{TouchStatus::NotConverged, m, curve.point(m), {}};
      if (std::abs(mid->f) <= tolerance_ || (b - a) * speed <= tolerance_) return touch_at(m, *mid);
      if (mid->f > 0.0) {
        a = m, fa = wa = mid->f, slope_a = mid->slope;
        if (side == +1) wb *= 0.5;
        side = +1;
      } else {
        b = m, fb = wb = mid->f, slope_b = mid->slope;
        if (side == -1) wa *= 0.5;
        side = -1;
      }
    }
    return Touch{TouchStatus::NotConverged, a, curve.point(a), {}};
  }
  return Touch{TouchStatus::NotConverged, u, at->x, at->closest};
}

Touch OffsetSurface::first_touch_on_segment(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                            std::optional<std::uint32_t> hint) const {
  const double length = (to - from).norm();
  if (!std::isfinite(length)) throw InputError("first_touch_on_segment: non-finite end point");
  if (length == 0.0) {
    const geometry::ClosestPoint closest = scene_->closest_point(from);
    const double f = closest.distance - radius_;
    Touch touch{TouchStatus::NoTouch, 0.0, from, closest};
    if (std::abs(f) <= tolerance_) touch.status = TouchStatus::Touch;
    else if (f < 0.0) touch.status = TouchStatus::StartsInside;
    return touch;
  }
  if (hint && *hint >= scene_->mesh().triangles.size()) hint.reset();
  return march(Segment{from, (to - from) / length}, 1.0, length, hint);
}

Touch OffsetSurface::first_touch_on_arc(const Eigen::Vector3d& center, const Eigen::Vector3d& u,
                                        const Eigen::Vector3d& v, double radius, double max_angle,
                                        std::optional<std::uint32_t> hint) const {
  if (!center.allFinite() || !u.allFinite() || !v.allFinite() || !std::isfinite(radius) || radius <= 0.0 ||
      !std::isfinite(max_angle) || max_angle < 0.0)
    throw InputError("first_touch_on_arc: needs a finite centre and axes, radius > 0 and max_angle >= 0");
  if (hint && *hint >= scene_->mesh().triangles.size()) hint.reset();
  return march(Arc{center, u, v, radius}, radius, max_angle, hint);
}

std::vector<Eigen::Vector3d> offset_facet_circle_points(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                        const Eigen::Vector3d& c, double fingertip_radius,
                                                        const Eigen::Vector3d& plane_point,
                                                        const Eigen::Vector3d& plane_normal,
                                                        const Eigen::Vector3d& circle_center, double radius) {
  std::vector<Eigen::Vector3d> points;
  const Eigen::Vector3d area = (b - a).cross(c - a);
  const double area_norm = area.norm();
  const double plane_norm = plane_normal.norm();
  if (!(area_norm > 0.0) || !(plane_norm > 0.0)) return points;
  const Eigen::Vector3d n = area / area_norm, z = plane_normal / plane_norm;
  // The offset facet, shifted along its own normal: the paper's facets
  // "translated by a distance Rf in the facet normal direction".
  const std::array<Eigen::Vector3d, 3> corner{a + fingertip_radius * n, b + fingertip_radius * n,
                                              c + fingertip_radius * n};
  std::array<double, 3> side{};
  for (int i = 0; i < 3; ++i) side[static_cast<std::size_t>(i)] = (corner[static_cast<std::size_t>(i)] - plane_point).dot(z);
  // A facet parallel to the plane (all sides equal) either misses it or lies
  // in it; in both cases there is no segment to intersect.
  const double size = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
  if (std::abs(n.dot(z)) > 1.0 - 1e-14 || (std::abs(side[0] - side[1]) <= 1e-15 * size &&
                                            std::abs(side[0] - side[2]) <= 1e-15 * size))
    return points;
  // The plane cuts the triangle in a segment [A, B]: the crossings of its edges.
  std::vector<Eigen::Vector3d> ends;
  for (int i = 0; i < 3; ++i) {
    const auto si = static_cast<std::size_t>(i), sj = static_cast<std::size_t>((i + 1) % 3);
    const double di = side[si], dj = side[sj];
    if (di == 0.0) ends.push_back(corner[si]);
    if ((di < 0.0 && dj > 0.0) || (di > 0.0 && dj < 0.0))
      ends.push_back(corner[si] + (di / (di - dj)) * (corner[sj] - corner[si]));
  }
  if (ends.size() < 2) return points;
  const Eigen::Vector3d A = ends[0], B = ends[1];
  const Eigen::Vector3d d = B - A, f = A - circle_center;
  const double qa = d.dot(d), half_b = f.dot(d), qc = f.dot(f) - radius * radius;
  if (!(qa > 0.0)) return points;
  // A tangent circle gives a discriminant that rounding can push either way
  // of zero: within 1e-12 of the terms' size it is one (double) root.
  const double disc = half_b * half_b - qa * qc;
  const double terms = half_b * half_b + std::abs(qa * qc);
  if (disc < -1e-12 * terms) return points;
  const double root = disc <= 1e-12 * terms ? 0.0 : std::sqrt(disc);
  // Stable roots of qa t^2 + 2 half_b t + qc = 0.
  const double q = -(half_b + std::copysign(root, half_b));
  std::array<double, 2> ts{q / qa, q != 0.0 ? qc / q : q / qa};
  if (root == 0.0) ts[1] = ts[0];
  constexpr double slack = 1e-12;
  for (int i = 0; i < (root == 0.0 ? 1 : 2); ++i) {
    const double t = ts[static_cast<std::size_t>(i)];
    if (t >= -slack && t <= 1.0 + slack) points.push_back(A + std::clamp(t, 0.0, 1.0) * d);
  }
  return points;
}

namespace detail {

std::optional<geometry::RayHit> first_exit(const geometry::RayScene& scene, const Eigen::Vector3d& origin,
                                           const Eigen::Vector3d& dir, double tmin, double step_over) {
  geometry::Ray ray{origin, dir, tmin, std::numeric_limits<double>::infinity()};
  for (int i = 0; i < 64; ++i) {
    const std::optional<geometry::RayHit> hit = scene.first_hit(ray);
    if (!hit || hit->normal.dot(dir) > 0.0) return hit;
    ray.tmin = hit->t + step_over;
  }
  return std::nullopt;
}

}  // namespace detail

namespace {

struct Closing {
  Touch touch;
  std::string_view failure;
};

// The object's principal box (GenerationSetup::axis_extent about the CM)
// grown by R_f and a rounding margin: every point within R_f of the
// surface lies inside it.
struct ReachBox {
  Eigen::Vector3d center;
  Eigen::Matrix3d axes;  // columns
  Eigen::Vector3d lo, hi;

  ReachBox(const GenerationSetup& setup, double fingertip_radius) {
    const geometry::MassProperties& mass = setup.object().mass();
    center = mass.center_of_mass;
    axes = mass.principal.axes;
    const double margin = fingertip_radius + 1e-9 * setup.scale();
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = setup.axis_extent(k);
      lo[k] = a - margin;
      hi[k] = b + margin;
    }
  }

  // The first s in [0, length] where from + s dir (dir unit) is in the box,
  // or nullopt when the segment misses it (slab method).
  [[nodiscard]] std::optional<double> entry(const Eigen::Vector3d& from, const Eigen::Vector3d& dir,
                                            double length) const {
    double enter = 0.0, leave = length;
    for (int k = 0; k < 3; ++k) {
      const double q = (from - center).dot(axes.col(k)), speed = dir.dot(axes.col(k));
      if (speed == 0.0) {
        if (q < lo[k] || q > hi[k]) return std::nullopt;
        continue;
      }
      double s0 = (lo[k] - q) / speed, s1 = (hi[k] - q) / speed;
      if (s0 > s1) std::swap(s0, s1);
      enter = std::max(enter, s0);
      leave = std::min(leave, s1);
    }
    if (!(enter <= leave)) return std::nullopt;
    return enter;
  }
};

// A fingertip closing from outside: it starts at `towards + travel * dir`
// and moves to `towards`, stopping at its first touch. The start must be
// outside the object: the first surface met walking back must be an entry.
// With `reach`, the march starts where the path enters it (it cannot touch
// before: far probes are the costliest queries), the parameter still
// counted from the start.
Closing close_from_outside(const geometry::GraspObject& object, const OffsetSurface& offset,
                           const Eigen::Vector3d& towards, const Eigen::Vector3d& dir, double travel,
                           const ReachBox* reach = nullptr) {
  const Eigen::Vector3d start = towards + travel * dir;
  // Up to R_f past the target: a target on the surface itself (P1 when a
  // first fingertip is pushed out) must still be seen, rounding or not.
  const std::optional<geometry::RayHit> hit =
      offset.scene().first_hit(geometry::Ray{start, -dir, 0.0, travel + offset.radius()});
  // No surface between start and target: both outside (the path misses the
  // object) or both inside the solid (the object is wider than the reach).
  if (!hit) return {{}, object.contains(start) ? failure::opening_too_large : failure::closing_ray_missed};
  if (hit->normal.dot(-dir) > 0.0) return {{}, failure::opening_too_large};  // the start is inside
  double skipped = 0.0;
  if (reach) {
    const std::optional<double> entry = reach->entry(start, -dir, travel);
    if (!entry) return {{}, failure::closing_ray_missed};  // never within R_f of the object: no touch
    skipped = *entry;
  }
  Closing closing{offset.first_touch_on_segment(start - skipped * dir, towards, hit->triangle), {}};
  closing.touch.parameter += skipped;
  switch (closing.touch.status) {
    case TouchStatus::Touch: break;
    case TouchStatus::StartsInside: closing.failure = failure::opening_too_large; break;
    case TouchStatus::NoTouch: closing.failure = failure::closing_ray_missed; break;
    case TouchStatus::NotConverged: closing.failure = failure::not_converged; break;
  }
  return closing;
}

std::string_view arc_failure(TouchStatus status) {
  switch (status) {
    case TouchStatus::Touch: return {};
    case TouchStatus::StartsInside: return failure::second_tip_blocked;
    case TouchStatus::NoTouch: return failure::no_second_contact;
    case TouchStatus::NotConverged: return failure::not_converged;
  }
  return failure::no_second_contact;
}

// True when p lies strictly inside triangle f (not on an edge): the contact
// of a centre above it is then on the offset facet, where the closed form
// applies.
bool strictly_inside_facet(const geometry::TriangleMesh& mesh, std::uint32_t f, const Eigen::Vector3d& p) {
  const Eigen::Vector3d a = mesh.corner(f, 0), b = mesh.corner(f, 1), c = mesh.corner(f, 2);
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();
  if (!(n2 > 0.0)) return false;
  const double wa = (c - b).cross(p - b).dot(n) / n2, wb = (a - c).cross(p - c).dot(n) / n2;
  const double wc = 1.0 - wa - wb;
  constexpr double margin = 1e-9;
  return wa > margin && wb > margin && wc > margin;
}

class Placer {
 public:
  Placer(const GenerationSetup& setup, const GraspOrigin& origin, const EarlyReject* early)
      : setup_(setup),
        gripper_(setup.gripper()),
        scene_(setup.object().rays()),
        offset_(scene_, gripper_.fingertip_radius, setup.options().touch_tolerance),
        reach_(setup, gripper_.fingertip_radius),
        origin_(origin),
        early_(early != nullptr && *early ? early : nullptr) {}

  Candidate two_finger_three_contact(const PlacementFrame& frame) const {
    const Eigen::Vector3d X = frame.axes.col(0), Y = frame.axes.col(1), Z = frame.axes.col(2);
    const double R = gripper_.finger_spacing;
    // Step 2: P1 and P1'.
    const std::optional<geometry::RayHit> hit = detail::first_exit(scene_, frame.origin, X, 0.0, step_over());
    if (!hit) return fail(failure::first_ray_missed);
    const auto first = first_fingertip(*hit);
    if (!first) return fail(failure::penetrates);
    const auto& [p1c, c1] = *first;
    if (const EarlyVerdict v = early(0, p1c, Z); v != EarlyVerdict::None) return stopped(v);
    // Step 3: the second fingertip swings about P1' in the plane through P1'
    // normal to Z, from beyond P1 (psi = 0) over the +Y side (eq. 4).
    const Touch second = offset_.first_touch_on_arc(p1c, X, Y, R, std::numbers::pi, c1.triangle);
    if (second.status != TouchStatus::Touch) return fail(arc_failure(second.status));
    Eigen::Vector3d p2c = second.center;
    geometry::ClosestPoint c2 = second.closest;
    snap_to_offset_facet(p1c, Z, R, p2c, c2);
    if (const EarlyVerdict v = early(1, p2c, Z); v != EarlyVerdict::None) return stopped(v);
    // Step 4: relocate the frame (eqs. 5, 6).
    const Eigen::Vector3d Yg = (p1c - p2c).normalized();
    const Eigen::Vector3d Xg = Yg.cross(Z).normalized();
    // Step 5: the thumb closes along X_G towards mid(P1', P2').
    const Eigen::Vector3d mid = 0.5 * (p1c + p2c);
    const Closing thumb = close_from_outside(setup_.object(), offset_, mid, Xg, gripper_.max_opening, &reach_);
    if (!thumb.failure.empty()) return fail(thumb.failure);
    const double opening = gripper_.max_opening - thumb.touch.parameter;
    if (opening < gripper_.min_opening) return fail(failure::opening_too_small);
    // Step 6: the new origin.
    const Eigen::Vector3d origin = 0.5 * (thumb.touch.center + mid);
    return finish(Xg, Yg, Z, origin, {{p1c, c1}, {p2c, c2}, {thumb.touch.center, thumb.touch.closest}});
  }

  Candidate parallel_jaw(const PlacementFrame& frame) const {
    const Eigen::Vector3d X = frame.axes.col(0), Y = frame.axes.col(1), Z = frame.axes.col(2);
    const std::optional<geometry::RayHit> hit = detail::first_exit(scene_, frame.origin, X, 0.0, step_over());
    if (!hit) return fail(failure::first_ray_missed);
    const auto first = first_fingertip(*hit);
    if (!first) return fail(failure::penetrates);
    const auto& [p1c, c1] = *first;
    if (const EarlyVerdict v = early(0, p1c, Z); v != EarlyVerdict::None) return stopped(v);
    const Eigen::Vector3d Xg = -X;
    const Closing jaw = close_from_outside(setup_.object(), offset_, p1c, Xg, gripper_.max_opening, &reach_);
    if (!jaw.failure.empty()) return fail(jaw.failure);
    const double opening = gripper_.max_opening - jaw.touch.parameter;
    if (opening < gripper_.min_opening) return fail(failure::opening_too_small);
    return finish(Xg, -Y, Z, 0.5 * (p1c + jaw.touch.center), {{p1c, c1}, {jaw.touch.center, jaw.touch.closest}});
  }

  Candidate three_finger(const PlacementFrame& frame) const {
    const Eigen::Vector3d X = frame.axes.col(0), Y = frame.axes.col(1), Z = frame.axes.col(2);
    const double reach = 0.5 * gripper_.max_opening;
    std::vector<std::pair<Eigen::Vector3d, geometry::ClosestPoint>> tips;
    for (int i = 0; i < 3; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / 3.0;
      const Eigen::Vector3d dir = std::cos(angle) * X + std::sin(angle) * Y;
      const Closing finger = close_from_outside(setup_.object(), offset_, frame.origin, dir, reach, &reach_);
      if (!finger.failure.empty()) return fail(finger.failure);
      tips.emplace_back(finger.touch.center, finger.touch.closest);
      if (const EarlyVerdict v = early(static_cast<std::size_t>(i), finger.touch.center, Z); v != EarlyVerdict::None)
        return stopped(v);
    }
    // The opening of a three-finger hand is the diameter of the circle
    // through its fingertip centres (gripper.hpp).
    const Eigen::Vector3d a = tips[0].first, b = tips[1].first, c = tips[2].first;
    const double twice_area = (b - a).cross(c - a).norm();
    if (!(twice_area > 0.0)) return fail(failure::opening_too_large);
    const double diameter = (b - a).norm() * (c - b).norm() * (a - c).norm() / twice_area;
    if (diameter > gripper_.max_opening) return fail(failure::opening_too_large);
    if (diameter < gripper_.min_opening) return fail(failure::opening_too_small);
    return finish(X, Y, Z, frame.origin, tips);
  }

 private:
  [[nodiscard]] double step_over() const { return 1e-9 * setup_.scale(); }

  [[nodiscard]] Candidate fail(std::string_view why) const { return Candidate{std::nullopt, why}; }

  // The hook's verdict on fingertip `finger` (centre fixed, Z = the
  // finished grasp's Z_G), None without a hook.
  [[nodiscard]] EarlyVerdict early(std::size_t finger, const Eigen::Vector3d& center, const Eigen::Vector3d& Z) const {
    return early_ ? (*early_)(finger, center, Z) : EarlyVerdict::None;
  }
  [[nodiscard]] Candidate stopped(EarlyVerdict verdict) const {
    Candidate candidate;
    candidate.early = verdict;
    candidate.early_origin = origin_;
    return candidate;
  }

  // P1' = P1 + R_f n (the paper). Where a neighbouring facet comes closer
  // than R_f (a concave spot, or the facet-to-facet noise of a scanned
  // surface), the fingertip is pushed out along n to where it stops
  // penetrating: the first touch of a fingertip coming down the normal line
  // from P1 + 2 R_f n. Still penetrating there: nullopt.
  [[nodiscard]] std::optional<std::pair<Eigen::Vector3d, geometry::ClosestPoint>> first_fingertip(
      const geometry::RayHit& hit) const {
    const double Rf = gripper_.fingertip_radius;
    const Eigen::Vector3d center = hit.point + Rf * hit.normal;
    // Seeded with the hit triangle (about R_f away): the unbounded query's
    // answer, found with a search sphere of radius R_f.
    const geometry::ClosestPoint closest =
        *scene_.closest_point_within(center, std::numeric_limits<double>::infinity(), hit.triangle);
    if (closest.distance >= Rf - offset_.tolerance()) return std::pair{center, closest};
    const Closing pushed = close_from_outside(setup_.object(), offset_, hit.point, hit.normal, 2.0 * Rf);
    if (!pushed.failure.empty()) return std::nullopt;
    return std::pair{pushed.touch.center, pushed.touch.closest};
  }

  // On a facet the touch is the paper's closed-form point (eq. 4); the
  // march found it to the touch tolerance, the closed form to rounding.
  void snap_to_offset_facet(const Eigen::Vector3d& p1c, const Eigen::Vector3d& Z, double R, Eigen::Vector3d& p2c,
                            geometry::ClosestPoint& c2) const {
    const geometry::TriangleMesh& mesh = scene_.mesh();
    if (!strictly_inside_facet(mesh, c2.triangle, c2.point)) return;
    const std::vector<Eigen::Vector3d> exact =
        offset_facet_circle_points(mesh.corner(c2.triangle, 0), mesh.corner(c2.triangle, 1),
                                   mesh.corner(c2.triangle, 2), gripper_.fingertip_radius, p1c, Z, p1c, R);
    for (const Eigen::Vector3d& x : exact) {
      if ((x - p2c).norm() <= 1e3 * offset_.tolerance()) {
        const Eigen::Vector3d n = geometry::unit_normal(mesh, c2.triangle);
        p2c = x;
        c2.point = x - gripper_.fingertip_radius * n;
        c2.distance = gripper_.fingertip_radius;
        return;
      }
    }
  }

  Candidate finish(const Eigen::Vector3d& Xg, const Eigen::Vector3d& Yg, const Eigen::Vector3d& Zg,
                   const Eigen::Vector3d& origin,
                   const std::vector<std::pair<Eigen::Vector3d, geometry::ClosestPoint>>& tips) const {
    Grasp grasp;
    grasp.X_OG.linear().col(0) = Xg;
    grasp.X_OG.linear().col(1) = Yg;
    grasp.X_OG.linear().col(2) = Zg;
    grasp.X_OG.translation() = origin;
    const double Rf = gripper_.fingertip_radius;
    for (const auto& [center, closest] : tips) {
      if (closest.distance < Rf - offset_.tolerance()) return fail(failure::penetrates);
      wrench::Contact contact;
      contact.position = closest.point;
      contact.normal = (closest.point - center) / closest.distance;
      contact.mu = setup_.mu();
      contact.model = gripper_.contact_model;
      contact.torsional_mu = gripper_.torsional_mu;
      grasp.contacts.push_back(contact);
      grasp.fingertip_centers.push_back(center);
    }
    grasp.origin = origin_;
    return Candidate{std::move(grasp), {}};
  }

  const GenerationSetup& setup_;
  const GripperDescription& gripper_;
  const geometry::RayScene& scene_;
  OffsetSurface offset_;
  ReachBox reach_;
  const GraspOrigin& origin_;
  const EarlyReject* early_;  ///< null: no hook
};

}  // namespace

Candidate place_fingertips(const GenerationSetup& setup, const PlacementFrame& frame, const GraspOrigin& origin) {
  return detail::place_fingertips(setup, frame, origin, nullptr);
}

Candidate detail::place_fingertips(const GenerationSetup& setup, const PlacementFrame& frame,
                                   const GraspOrigin& origin, const EarlyReject* early) {
  const Placer placer(setup, origin, early);
  switch (setup.gripper().kind) {
    case GripperKind::TwoFingerThreeContact: return placer.two_finger_three_contact(frame);
    case GripperKind::ParallelJaw: return placer.parallel_jaw(frame);
    case GripperKind::ThreeFinger: return placer.three_finger(frame);
  }
  return Candidate{std::nullopt, failure::unsupported_gripper};
}

}  // namespace inertigrasp::planner
