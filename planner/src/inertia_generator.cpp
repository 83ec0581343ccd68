// The seed paper's inertia-guided generator (section III.3, sub-algorithm 1):
// grasp frames at the CM with a principal axis as Z, tilted about their X
// and Y axes, rolled about Z and shifted along the axis, most central first;
// contacts by sub-algorithm 2 (fingertip_placement.cpp).
//
// Frame of a candidate: for principal axis k (moments ascending, so axis 0,
// the long axis of an elongated object, comes first) and sign s,
// Z0 = s a_k, X0 = a_{k+1 mod 3}, Y0 = Z0 x X0; then
// R = [X0 Y0 Z0] Rz(roll) Rx(tilt_x) Ry(tilt_y) and origin = CM + offset a_k,
// offset = m * offset_step * (extent of the object along a_k).
// Order: offset rank (0, +1, -1, +2, -2, ...) outermost, then the tilt pairs
// in GenerationSetup::tilt_order(), then axis, sign and roll innermost, so
// candidates 0 .. 3 * signs * rolls - 1 are the untilted frames at the CM.
//
// Ablations (InertiaGridOptions): the frames centred on the principal-frame
// box instead of the CM; a random rotation of candidate k's own stream in
// place of the principal axes (offsets then scaled by the object's extent
// along the random axis); grid point perm[k] of the setup's seeded
// permutation instead of grid point k; and the jittered grid, each tilt and
// the offset moved by up to jitter steps, drawn from candidate k's stream.
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/fingertip_placement.hpp>
#include <inertigrasp/planner/generator.hpp>

#include "generator_internal.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>
#include <numbers>
#include <string>

namespace inertigrasp::planner {

namespace {

std::uint64_t inner_count(const GeneratorOptions& o) {
  return 3ULL * (o.inertia.both_z_signs ? 2ULL : 1ULL) * static_cast<std::uint64_t>(o.inertia.roll_steps);
}

std::uint64_t tilt_count(const GeneratorOptions& o) {
  const auto side = static_cast<std::uint64_t>(2 * o.inertia.tilt_steps + 1);
  return side * side;
}

/// The integer coordinates of one grid point of the sequence.
struct GridPoint {
  int axis = 0;
  double sign = 1.0;
  std::uint64_t roll_index = 0;
  std::pair<int, int> tilt{0, 0};
  long long offset_multiple = 0;
};

/// Grid point g in the paper's order: offset rank (0, +1, -1, +2, ...)
/// outermost, then the tilt pairs most central first, then axis, sign and
/// roll.
GridPoint grid_point(const GenerationSetup& setup, std::uint64_t g) {
  const GeneratorOptions& o = setup.options();
  const std::uint64_t inner = inner_count(o), tilts = tilt_count(o);
  const std::uint64_t offset_rank = g / (inner * tilts);
  const std::uint64_t tilt_rank = (g / inner) % tilts;
  const std::uint64_t rest = g % inner;
  const std::uint64_t signs = o.inertia.both_z_signs ? 2 : 1, rolls = static_cast<std::uint64_t>(o.inertia.roll_steps);
  GridPoint p;
  p.axis = static_cast<int>(rest / (signs * rolls));
  p.sign = ((rest / rolls) % signs) == 0 ? 1.0 : -1.0;
  p.roll_index = rest % rolls;
  p.tilt = setup.tilt_order()[tilt_rank];
  const auto half = static_cast<long long>((offset_rank + 1) / 2);
  p.offset_multiple = (offset_rank % 2 == 1) ? half : -half;
  return p;
}

/// hi - lo of (v . axis) over the mesh's vertices: the object's extent
/// along a direction that is not a principal axis (random directions).
double extent_along(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    const double s = v.dot(axis);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return hi - lo;
}

class InertiaGenerator final : public GraspGenerator {
 public:
  [[nodiscard]] std::string_view id() const override { return "inertia"; }
  [[nodiscard]] std::string_view summary() const override {
    return "seed paper: frames from the CM and principal axes (tilts, rolls, axis offsets), sub-algorithm 2 contacts";
  }

  [[nodiscard]] std::optional<std::uint64_t> size(const geometry::GraspObject&, const GripperDescription&,
                                                  const GeneratorOptions& options) const override {
    detail::validate_generator_options(options);
    return detail::inertia_sequence_size(options.inertia);
  }

  [[nodiscard]] Candidate make(const GenerationSetup& setup, std::uint64_t k, const EarlyReject& early) const override {
    const InertiaFrame f = frame_of(setup, k);
    PlacementFrame frame;
    frame.origin = f.origin;
    frame.axes = f.axes;
    return detail::place_fingertips(setup, frame, f.record, &early);
  }

  /// Candidate k's frame (k in range). Randomised options draw from
  /// candidate k's stream in a fixed order: the rotation, then the jitter
  /// of tilt X, tilt Y and offset.
  [[nodiscard]] InertiaFrame frame_of(const GenerationSetup& setup, std::uint64_t k) const {
    const GeneratorOptions& o = setup.options();
    const GridPoint p = grid_point(setup, setup.inertia_grid_point(k));
    const double roll =
        2.0 * std::numbers::pi * static_cast<double>(p.roll_index) / static_cast<double>(o.inertia.roll_steps);
    double tilt_x = p.tilt.first * o.inertia.tilt_step, tilt_y = p.tilt.second * o.inertia.tilt_step;

    detail::CandidateRng rng(o.seed, k);
    const bool random_directions = o.inertia.directions == InertiaDirections::Random;
    const Eigen::Matrix3d directions = random_directions ? rng.rotation() : setup.object().mass().principal.axes;
    const Eigen::Vector3d a = directions.col(p.axis);
    const Eigen::Vector3d Z0 = p.sign * a;
    const Eigen::Vector3d X0 = directions.col((p.axis + 1) % 3);
    Eigen::Matrix3d R0;
    R0 << X0, Z0.cross(X0), Z0;
    double extent = 0.0;
    if (random_directions) {
      extent = extent_along(setup.object().mesh(), a);
    } else {
      const auto [lo, hi] = setup.axis_extent(p.axis);
      extent = hi - lo;
    }
    double offset = static_cast<double>(p.offset_multiple) * o.inertia.offset_step * extent;
    if (o.inertia.jitter > 0.0) {
      const double tilt_reach = o.inertia.jitter * o.inertia.tilt_step;
      tilt_x += tilt_reach * rng.symmetric();
      tilt_y += tilt_reach * rng.symmetric();
      offset += o.inertia.jitter * o.inertia.offset_step * extent * rng.symmetric();
    }
    const Eigen::Matrix3d R = R0 * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                              Eigen::AngleAxisd(tilt_x, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                              Eigen::AngleAxisd(tilt_y, Eigen::Vector3d::UnitY()).toRotationMatrix();

    InertiaFrame f;
    f.origin = setup.inertia_center() + offset * a;
    f.axes = R;
    f.record.generator = std::string(id());
    f.record.sample = k;
    f.record.axis = p.axis;
    f.record.tilt_x = tilt_x;
    f.record.tilt_y = tilt_y;
    f.record.roll = roll;
    f.record.offset = offset;
    return f;
  }
};

const InertiaGenerator& the_inertia_generator() {
  static const InertiaGenerator generator;
  return generator;
}

}  // namespace

const GraspGenerator& detail::inertia_generator() { return the_inertia_generator(); }

InertiaFrame inertia_frame(const GenerationSetup& setup, std::uint64_t k) {
  const std::uint64_t total = detail::inertia_sequence_size(setup.options().inertia);
  if (k >= total)
    throw InputError("inertia generator: candidate " + std::to_string(k) + " out of range [0, " +
                     std::to_string(total) + ")");
  return the_inertia_generator().frame_of(setup, k);
}

}  // namespace inertigrasp::planner
