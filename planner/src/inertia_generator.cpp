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
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/planner/fingertip_placement.hpp>
#include <inertigrasp/planner/generator.hpp>

#include "generator_internal.hpp"

#include <Eigen/Geometry>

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

std::uint64_t offset_count(const GeneratorOptions& o) { return static_cast<std::uint64_t>(2 * o.inertia.offset_steps + 1); }

class InertiaGenerator final : public GraspGenerator {
 public:
  [[nodiscard]] std::string_view id() const override { return "inertia"; }
  [[nodiscard]] std::string_view summary() const override {
    return "seed paper: frames from the CM and principal axes (tilts, rolls, axis offsets), sub-algorithm 2 contacts";
  }

  [[nodiscard]] std::optional<std::uint64_t> size(const geometry::GraspObject&, const GripperDescription&,
                                                  const GeneratorOptions& options) const override {
    detail::validate_generator_options(options);
    return inner_count(options) * tilt_count(options) * offset_count(options);
  }

  [[nodiscard]] Candidate make(const GenerationSetup& setup, std::uint64_t k, const EarlyReject& early) const override {
    const GeneratorOptions& o = setup.options();
    const std::uint64_t inner = inner_count(o), tilts = tilt_count(o);
    const std::uint64_t offset_rank = k / (inner * tilts);
    const std::uint64_t tilt_rank = (k / inner) % tilts;
    const std::uint64_t rest = k % inner;
    const std::uint64_t signs = o.inertia.both_z_signs ? 2 : 1, rolls = static_cast<std::uint64_t>(o.inertia.roll_steps);
    const int axis = static_cast<int>(rest / (signs * rolls));
    const double sign = ((rest / rolls) % signs) == 0 ? 1.0 : -1.0;
    const double roll = 2.0 * std::numbers::pi * static_cast<double>(rest % rolls) / static_cast<double>(rolls);
    const auto [ix, iy] = setup.tilt_order()[tilt_rank];
    const double tilt_x = ix * o.inertia.tilt_step, tilt_y = iy * o.inertia.tilt_step;
    const auto half = static_cast<long long>((offset_rank + 1) / 2);
    const long long m = (offset_rank % 2 == 1) ? half : -half;

    const geometry::MassProperties& mass = setup.object().mass();
    const Eigen::Matrix3d& principal = mass.principal.axes;
    const Eigen::Vector3d a = principal.col(axis);
    const Eigen::Vector3d Z0 = sign * a;
    const Eigen::Vector3d X0 = principal.col((axis + 1) % 3);
    Eigen::Matrix3d R0;
    R0 << X0, Z0.cross(X0), Z0;
    const Eigen::Matrix3d R = R0 * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                              Eigen::AngleAxisd(tilt_x, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                              Eigen::AngleAxisd(tilt_y, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const auto [lo, hi] = setup.axis_extent(axis);
    const double offset = static_cast<double>(m) * o.inertia.offset_step * (hi - lo);

    PlacementFrame frame;
    frame.origin = mass.center_of_mass + offset * a;
    frame.axes = R;
    GraspOrigin origin;
    origin.generator = std::string(id());
    origin.sample = k;
    origin.axis = axis;
    origin.tilt_x = tilt_x;
    origin.tilt_y = tilt_y;
    origin.roll = roll;
    origin.offset = offset;
    return detail::place_fingertips(setup, frame, origin, &early);
  }
};

}  // namespace

const GraspGenerator& detail::inertia_generator() {
  static const InertiaGenerator generator;
  return generator;
}

}  // namespace inertigrasp::planner
