// SegmentIndex: nearest-segment queries on an Embree 3 BVH of user
// primitives (one axis-aligned box per segment), traversed with
// rtcPointQuery; the distance to each candidate segment is computed in
// double in the callback. Chosen over a CGAL AABB tree of segments because it
// compiles in a fraction of the time (docs/performance.md, "Compile costs"),
// and it is far faster than a loop over all edges (ray_scene_bench,
// NearestFeatureEdge against NearestFeatureEdgeBruteForce); it was not
// compared with CGAL's segment tree.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/features.hpp>

#include "closest_points.hpp"
#include "embree_support.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace inertigrasp::geometry {
namespace {

using detail::closest_on_segment;

using detail::round_down;
using detail::round_up;

struct Query {
  const std::vector<SegmentIndex::Segment>* segments;
  const std::function<bool(std::size_t)>* accept;
  Eigen::Vector3d p;
  double pad;
  double best_d2 = std::numeric_limits<double>::infinity();
  std::size_t best = 0;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
};

bool segment_query(RTCPointQueryFunctionArguments* args) {
  auto& q = *static_cast<Query*>(args->userPtr);
  const std::size_t s = args->primID;
  if (*q.accept && !(*q.accept)(s)) return false;
  const auto& seg = (*q.segments)[s];
  const Eigen::Vector3d c = closest_on_segment(q.p, seg[0], seg[1]);
  const double d2 = (c - q.p).squaredNorm();
  if (!(d2 < q.best_d2)) return false;
  q.best_d2 = d2;
  q.best = s;
  q.best_point = c;
  // Float culling must not drop a segment the double distance would prefer:
  // the radius is the double distance plus the float rounding of the query.
  const float radius = round_up(std::sqrt(d2) * (1.0 + 1e-6) + q.pad);
  if (radius < args->query->radius) {
    args->query->radius = radius;
    return true;
  }
  return false;
}

void segment_bounds(const RTCBoundsFunctionArguments* args) {
  const auto& segments = *static_cast<const std::vector<SegmentIndex::Segment>*>(args->geometryUserPtr);
  const auto& s = segments[args->primID];
  // Rounded outward so the float box contains the double segment.
  args->bounds_o->lower_x = round_down(std::min(s[0].x(), s[1].x()));
  args->bounds_o->lower_y = round_down(std::min(s[0].y(), s[1].y()));
  args->bounds_o->lower_z = round_down(std::min(s[0].z(), s[1].z()));
  args->bounds_o->upper_x = round_up(std::max(s[0].x(), s[1].x()));
  args->bounds_o->upper_y = round_up(std::max(s[0].y(), s[1].y()));
  args->bounds_o->upper_z = round_up(std::max(s[0].z(), s[1].z()));
}

}  // namespace

struct SegmentIndex::Impl {
  std::vector<Segment> segments;
  RTCScene scene = nullptr;
  double max_abs = 0.0;  // largest |coordinate|, for the float rounding pad
  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
  }
};

SegmentIndex::SegmentIndex(std::vector<Segment> segments) : impl_(std::make_unique<Impl>()) {
  for (std::size_t i = 0; i < segments.size(); ++i)
    for (const Eigen::Vector3d& e : segments[i])
      if (!e.allFinite() || !(e.cwiseAbs().maxCoeff() < 1e18))
        throw InputError("SegmentIndex: segment " + std::to_string(i) +
                         " has an end point that is not finite or beyond 1e18 (Embree's float range)");
  if (segments.size() >= RTC_INVALID_GEOMETRY_ID)
    throw InputError("SegmentIndex: " + std::to_string(segments.size()) + " segments exceed Embree's limit");
  impl_->segments = std::move(segments);
  for (const Segment& s : impl_->segments)
    impl_->max_abs = std::max({impl_->max_abs, s[0].cwiseAbs().maxCoeff(), s[1].cwiseAbs().maxCoeff()});
  if (impl_->segments.empty()) return;
  RTCDevice device = detail::shared_embree_device();
  impl_->scene = rtcNewScene(device);
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  if (impl_->scene == nullptr || geom == nullptr)
    throw std::runtime_error("Embree error " + std::to_string(static_cast<int>(rtcGetDeviceError(device))) +
                             " creating the segment scene");
  rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned>(impl_->segments.size()));
  rtcSetGeometryUserData(geom, &impl_->segments);
  rtcSetGeometryBoundsFunction(geom, segment_bounds, nullptr);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl_->scene);
  if (const RTCError code = rtcGetDeviceError(device); code != RTC_ERROR_NONE)
    throw std::runtime_error("Embree error " + std::to_string(static_cast<int>(code)) +
                             " building the segment BVH");
}

SegmentIndex::~SegmentIndex() = default;
SegmentIndex::SegmentIndex(SegmentIndex&&) noexcept = default;
SegmentIndex& SegmentIndex::operator=(SegmentIndex&&) noexcept = default;

std::size_t SegmentIndex::size() const { return impl_->segments.size(); }
const std::vector<SegmentIndex::Segment>& SegmentIndex::segments() const { return impl_->segments; }

std::optional<SegmentIndex::Nearest> SegmentIndex::nearest(const Eigen::Vector3d& p,
                                                           const std::function<bool(std::size_t)>& accept) const {
  if (!p.allFinite() || !(p.cwiseAbs().maxCoeff() < 1e18))
    throw InputError("SegmentIndex::nearest: query point must be finite with |coordinates| < 1e18 (Embree's float range)");
  if (impl_->scene == nullptr) return std::nullopt;
  Query q{&impl_->segments, &accept, p, 8.0 * std::numeric_limits<float>::epsilon() * (p.cwiseAbs().maxCoeff() + impl_->max_abs)};
  RTCPointQuery query;
  query.x = static_cast<float>(p.x());
  query.y = static_cast<float>(p.y());
  query.z = static_cast<float>(p.z());
  query.time = 0.0f;
  query.radius = std::numeric_limits<float>::infinity();
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(impl_->scene, &query, &context, segment_query, &q);
  if (!(q.best_d2 < std::numeric_limits<double>::infinity())) return std::nullopt;
  return Nearest{q.best, q.best_point, std::sqrt(q.best_d2)};
}

}  // namespace inertigrasp::geometry
