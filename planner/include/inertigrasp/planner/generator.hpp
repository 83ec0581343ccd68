// Grasp generators: the "random generation" step of the seed paper's basic
// planner (section III.1, step A). Each generator turns an object and a
// gripper into a sequence of candidate grasps, candidate k being a pure
// function of (object, gripper, options, k), so the planner can evaluate
// candidates in parallel and get the same results as sequentially.
//
// Registered generators (ids are stable; the CLI's --generator takes them):
// - `inertia` — the paper's sub-algorithm 1: grasp frames from the centre of
//   mass (CM) and each principal axis of inertia as Z, rotated by a tilt about
//   their X and Y axes, rolled about Z, and shifted along the axis; then the
//   contact points of sub-algorithm 2 (fingertip_placement.hpp). A finite
//   sequence ordered most central first (offset 0 and tilt 0 come first).
//   GraspOrigin records the axis index, tilts, roll and offset; whether Z
//   was +axis or -axis is the sign of X_OG's Z against that principal axis.
//   Options turn off one ingredient at a time (the ablations): frames
//   centred on the principal-frame box instead of the CM, random frame
//   directions instead of the principal axes, a shuffled order; and a
//   jittered grid, its randomised variant (InertiaGridOptions).
// - `borst-random` — Borst, Fischer & Hirzinger (ICRA 1999): a uniformly
//   random point inside the object (rejection sampling of the bounding box)
//   and a uniformly random frame there; then the same placement as `inertia`
//   from that frame (for the three-finger gripper that is exactly Borst's
//   three rays at 120 degrees).
// - `surface-random` — the Dex-Net-style baseline: an area-uniform random
//   surface point p and a closing direction uniform in a cone about the
//   inward normal there; the frame origin is the middle of the chord through
//   p along that direction, its X axis points back at p, so the placement's
//   first contact is p and the rest follows from the gripper's geometry.
// Every generator yields the same grasp structure for a gripper (grasp.hpp):
// X_OG, contacts (closest surface points to the fingertip centres, inward
// normals), fingertip centres at distance R_f from the surface, and the
// GraspOrigin that regenerates it.
//
// Randomness: candidate k of a random generator draws from its own RNG
// seeded with splitmix64 of (seed, k); no generator shares state between
// candidates, so any order of k gives the same candidates. The inertia
// generator is deterministic unless one of its randomised options is set
// (random directions, shuffled order, jitter); they use the same streams,
// and the shuffled order one permutation drawn from the seed alone.
//
// Errors: unusable options or gripper numbers (non-finite, out of range)
// throw inertigrasp::InputError from the GenerationSetup constructor. A
// candidate that cannot be built (a ray misses, the object is too wide for
// the opening, a fingertip would penetrate the object) is a Candidate with
// an empty grasp and one of the `failure` reasons below; generate() does not
// throw for such cases.
#pragma once

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/planner/grasp.hpp>
#include <inertigrasp/planner/gripper.hpp>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <numbers>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

namespace inertigrasp::planner {

/// Where the inertia generator centres its frames (before the shift along
/// the axis).
enum class InertiaCenter {
  CenterOfMass,  ///< the paper: the CM
  /// Ablation of the CM: the centre of the object's box in its principal
  /// frame, CM + sum_k a_k (lo_k + hi_k) / 2 with (lo_k, hi_k) =
  /// axis_extent(k). The principal-frame box rather than the object
  /// frame's axis-aligned box, so that only the centre changes (the box is
  /// as independent of how the mesh file happens to be posed as the CM is).
  BoundingBox,
};

/// The inertia generator's frame directions.
enum class InertiaDirections {
  Principal,  ///< the paper: Z along each principal axis of inertia
  /// Ablation of the principal axes: a uniformly random rotation per
  /// candidate, drawn from (seed, k), stands in for the principal frame;
  /// axes, signs, rolls, tilts and offsets then apply to its columns.
  Random,
};

/// The inertia generator's candidate order.
enum class InertiaOrder {
  Central,  ///< the paper: most central first (see InertiaGenerator)
  /// Ablation of the order: the same finite sequence in a uniformly random
  /// order, a Fisher-Yates permutation drawn once from the seed
  /// (GenerationSetup), so that candidate k stays a pure function of
  /// (seed, k). At most max_shuffled_candidates candidates.
  Shuffled,
};

/// The longest inertia sequence InertiaOrder::Shuffled accepts: its
/// permutation is held in memory (4 bytes a candidate).
inline constexpr std::uint64_t max_shuffled_candidates = 1ULL << 24;

/// The inertia generator's grid (the seed paper's sub-algorithm 1). The
/// paper names its parameters (a tilt angle theta about X and Y, positions
/// along the axes) but gives no values; the defaults are ours and give
/// 3 axes x 2 signs x 4 rolls x 5 x 5 tilts x 5 offsets = 3000 frames.
/// The last four members are ablations and a randomised variant
/// (docs/algorithms.md section 9); their defaults are the paper's method.
struct InertiaGridOptions {
  double tilt_step = std::numbers::pi / 12.0;  ///< radians (15 deg) between tilts about X and about Y
  int tilt_steps = 2;         ///< tilts i * tilt_step, i in [-tilt_steps, tilt_steps], about X and about Y (0..90)
  int roll_steps = 4;         ///< rolls about Z: j * 2 pi / roll_steps, j in [0, roll_steps) (1..360)
  int offset_steps = 2;       ///< shifts along the axis: m * offset_step * extent, m in [-offset_steps, offset_steps] (0..100)
  double offset_step = 0.15;  ///< fraction of the object's extent along the axis (>= 0)
  bool both_z_signs = true;   ///< also use -axis as Z (the gripper approaching from the other side)
  InertiaCenter center = InertiaCenter::CenterOfMass;
  InertiaDirections directions = InertiaDirections::Principal;
  InertiaOrder order = InertiaOrder::Central;
  /// The randomised variant, in [0, 1): each tilt angle moves by
  /// jitter * tilt_step and the offset by jitter * offset_step * extent,
  /// times an independent uniform number in [-1, 1) drawn from (seed, k),
  /// so that the spread of results over seeds can be measured. Rolls stay
  /// on their grid. 0: the exact grid.
  double jitter = 0.0;
  friend bool operator==(const InertiaGridOptions&, const InertiaGridOptions&) = default;
};

/// Borst, Fischer and Hirzinger's random interior points.
struct BorstRandomOptions {
  int interior_attempts = 64;  ///< bounding-box samples tried for an interior point (1..10000)
  friend bool operator==(const BorstRandomOptions&, const BorstRandomOptions&) = default;
};

/// Random surface points with closing directions in a cone about the
/// inward normal.
struct SurfaceRandomOptions {
  /// Half-angle of the cone of closing directions, radians in [0, pi/2);
  /// nullopt = atan(mu) (mu as used for the contacts), the friction cone as
  /// in Dex-Net.
  std::optional<double> approach_cone_half_angle;
  friend bool operator==(const SurfaceRandomOptions&, const SurfaceRandomOptions&) = default;
};

/// The generators' options: what every generator uses, and each
/// generator's own. generator_options_from_json() reads their one JSON form
/// (generator_options_json.hpp), shared by the CLI, the harness and Python.
struct GeneratorOptions {
  std::uint64_t seed = 0;  ///< random generators only
  /// Coulomb coefficient written into every contact (finite, >= 0);
  /// nullopt = the gripper's own `mu` (its fingertip material).
  std::optional<double> mu;
  /// A fingertip centre touches when |dist(centre, surface) - R_f| <= this
  /// times R_f, and penetrates when dist < R_f (1 - this). In (0, 1e-3].
  double touch_tolerance = 1e-9;
  /// plan() only, any generator calling the EarlyReject hook (inertia): stop
  /// a candidate as soon as the link of a placed finger hits the object (the
  /// collision filter would reject it anyway), instead of searching its
  /// remaining contacts first. The grasps found, their order and the
  /// candidate count are the same; what changes is the split of the
  /// rejections: a candidate that collides there but whose contact search
  /// would have failed later counts as rejected at collision, not as a
  /// generation failure. On by default because it saves most of the
  /// contact searches of colliding candidates (docs/performance.md); false
  /// gives every candidate its full contact search, and so the
  /// generation-failure counts of a filter order that collides last. Not
  /// used with a table, a non-Embree collision backend or unusable collision
  /// options.
  bool early_link_rejection = true;

  InertiaGridOptions inertia;
  BorstRandomOptions borst;
  SurfaceRandomOptions surface;

  friend bool operator==(const GeneratorOptions&, const GeneratorOptions&) = default;
};

/// Why a candidate has no grasp. The planner counts candidates per reason.
namespace failure {
inline constexpr std::string_view unsupported_gripper = "gripper kind not supported";
inline constexpr std::string_view first_ray_missed = "first ray missed";
inline constexpr std::string_view penetrates = "fingertip penetrates the object";
inline constexpr std::string_view no_second_contact = "no second contact on the circle";
inline constexpr std::string_view second_tip_blocked = "second fingertip starts its swing inside the object";
inline constexpr std::string_view closing_ray_missed = "closing ray misses the object";
inline constexpr std::string_view opening_too_large = "opening exceeds the gripper";
inline constexpr std::string_view opening_too_small = "opening below the gripper's minimum";
inline constexpr std::string_view not_converged = "grazing contact did not converge";
inline constexpr std::string_view no_interior_point = "no interior point found";
inline constexpr std::string_view no_chord = "no exit behind the surface point";
}  // namespace failure

/// What an EarlyReject hook decided about a partly built candidate.
enum class EarlyVerdict {
  None,       ///< undecided: build the candidate to the end
  Collision,  ///< the planner's collision filter would certainly reject the finished candidate
};

/// An optional hook a generator calls as soon as fingertip centre `finger`
/// (index into Grasp::fingertip_centers, in object coordinates) and the
/// grasp-plane normal z_G (unit, = the finished X_OG's Z column) are fixed.
/// plan() passes one that tests the finger's link (the capsule from the
/// centre along +z_G) against the object, so that a candidate whose first
/// finger already collides skips the costly rest of the contact search.
/// Called from many threads at once; must be thread safe.
using EarlyReject =
    std::function<EarlyVerdict(std::size_t finger, const Eigen::Vector3d& center, const Eigen::Vector3d& z_G)>;

struct Candidate {
  std::optional<Grasp> grasp;  ///< set on success
  std::string_view failure;    ///< empty on success, else one of failure::*
  /// Not None when an EarlyReject hook stopped the candidate part-way (then
  /// no grasp and an empty failure); `early_origin` is its GraspOrigin.
  EarlyVerdict early = EarlyVerdict::None;
  std::optional<GraspOrigin> early_origin{};
};

/// The per-(object, gripper, options) data every candidate needs, computed
/// once (O(F + V)) and then immutable, shared by all threads: validated
/// options, the principal frame, the object's extent along each principal
/// axis, the area table for surface sampling and the centrality order of
/// the inertia generator's tilts. Holds a reference to the object: the
/// object must outlive the setup.
class GenerationSetup {
 public:
  /// Throws InputError for unusable options or gripper numbers, and (from
  /// object.mass()) for an object without a volume.
  GenerationSetup(const geometry::GraspObject& object, const GripperDescription& gripper,
                  const GeneratorOptions& options);

  [[nodiscard]] const geometry::GraspObject& object() const { return *object_; }
  [[nodiscard]] const GripperDescription& gripper() const { return gripper_; }
  [[nodiscard]] const GeneratorOptions& options() const { return options_; }
  /// The contacts' Coulomb coefficient: options().mu, else gripper().mu.
  [[nodiscard]] double mu() const { return mu_; }

  /// Signed extent of the object along principal axis k, measured from the
  /// CM: (min, max) of (v - CM) . axis_k over the vertices.
  [[nodiscard]] std::pair<double, double> axis_extent(int k) const { return extents_[static_cast<std::size_t>(k)]; }
  /// cumulative_area()[f] = total area of triangles 0..f (non-decreasing).
  [[nodiscard]] const std::vector<double>& cumulative_area() const { return cumulative_area_; }
  /// Tilt index pairs (i about X, j about Y) sorted most central first:
  /// by |i| + |j|, then max(|i|, |j|), then i, then j.
  [[nodiscard]] const std::vector<std::pair<int, int>>& tilt_order() const { return tilt_order_; }
  /// The bounding-box diagonal, the length scale of ray tolerances.
  [[nodiscard]] double scale() const { return scale_; }
  /// Where the inertia generator's frames are centred: the CM, or the
  /// principal-frame box centre (InertiaGridOptions::center).
  [[nodiscard]] const Eigen::Vector3d& inertia_center() const { return inertia_center_; }
  /// The inertia grid point candidate k takes: k itself in the central
  /// order, the seeded permutation's k-th entry when shuffled.
  [[nodiscard]] std::uint64_t inertia_grid_point(std::uint64_t k) const {
    return shuffled_.empty() ? k : shuffled_[static_cast<std::size_t>(k)];
  }

 private:
  const geometry::GraspObject* object_;
  GripperDescription gripper_;
  GeneratorOptions options_;
  std::array<std::pair<double, double>, 3> extents_{};
  std::vector<double> cumulative_area_;
  std::vector<std::pair<int, int>> tilt_order_;
  Eigen::Vector3d inertia_center_ = Eigen::Vector3d::Zero();
  std::vector<std::uint32_t> shuffled_;  ///< empty unless InertiaOrder::Shuffled
  double scale_ = 1.0;
  double mu_ = 0.5;
};

/// The inertia generator's frame of candidate k, before sub-algorithm 2
/// places the contacts on it: origin and axes (columns X, Y, Z) in the
/// object frame, and the GraspOrigin its grasp records (axis, tilts, roll
/// and offset as used, i.e. after jitter). For tests and tools that look at
/// the frames whatever the contact search makes of them.
struct InertiaFrame {
  Eigen::Vector3d origin{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d axes{Eigen::Matrix3d::Identity()};
  GraspOrigin record;
};

/// InertiaFrame of candidate k; InputError unless k < the inertia
/// generator's size().
[[nodiscard]] InertiaFrame inertia_frame(const GenerationSetup& setup, std::uint64_t k);

/// One generator. Implementations are stateless and thread safe. The
/// public generate() is the same envelope for every generator (the pattern
/// of the force-closure tests and the quality metrics): it checks k against
/// a finite generator's size(); a generator implements make().
class GraspGenerator {
 public:
  virtual ~GraspGenerator() = default;
  [[nodiscard]] virtual std::string_view id() const = 0;
  [[nodiscard]] virtual std::string_view summary() const = 0;
  /// Every generator here supports the three gripper kinds.
  [[nodiscard]] virtual bool supports(GripperKind kind) const;
  /// Length of the finite candidate sequence, nullopt = unbounded (random).
  [[nodiscard]] virtual std::optional<std::uint64_t> size(const geometry::GraspObject& object,
                                                          const GripperDescription& gripper,
                                                          const GeneratorOptions& options) const;
  /// Candidate k; for a finite generator k must be < size() (else
  /// InputError). The fast path: build the setup once, call this per k.
  /// `early` may be empty; a generator that calls it returns the same
  /// candidate unless the hook stopped it (Candidate::early).
  [[nodiscard]] Candidate generate(const GenerationSetup& setup, std::uint64_t k,
                                   const EarlyReject& early = {}) const;
  /// Convenience: builds a GenerationSetup (O(F + V)) and generates one
  /// candidate. Same result as the setup overload.
  [[nodiscard]] Candidate generate(const geometry::GraspObject& object, const GripperDescription& gripper,
                                   const GeneratorOptions& options, std::uint64_t k) const;

 protected:
  /// Candidate k, k in range (generate() checked it).
  [[nodiscard]] virtual Candidate make(const GenerationSetup& setup, std::uint64_t k,
                                       const EarlyReject& early) const = 0;
};

/// Every registered generator, in a fixed order: inertia, borst-random,
/// surface-random.
[[nodiscard]] std::span<const GraspGenerator* const> grasp_generators();

/// The registered generator with this id, or nullptr.
[[nodiscard]] const GraspGenerator* find_grasp_generator(std::string_view id);

/// The registered generator with this id; InputError "unknown generator 'x'
/// (known: ...)" otherwise.
[[nodiscard]] const GraspGenerator& grasp_generator(std::string_view id);

}  // namespace inertigrasp::planner
