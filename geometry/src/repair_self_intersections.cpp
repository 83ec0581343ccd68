// Step 4 of repair_mesh(): count self-intersecting face pairs. The broad
// phase finds the pairs of faces whose closed boxes overlap: by default the
// Morton tree of box_overlap_pairs.hpp, which reports them in an order that
// walks the surface, so that the narrow phase finds both faces in cache;
// CGAL's box_self_intersection_d (the streaming segment tree, cutoff and
// sequential order of CGAL PMP's self_intersections) is kept as the
// reference of the differential test, and finds the same pairs. The narrow
// phase makes the same exact Epick predicates as PMP's do_faces_intersect,
// applied to the indexed mesh directly: faces sharing an edge intersect only
// when they fold onto each other (coplanar, apexes on the same side of the
// edge), faces sharing one vertex when an opposite edge crosses the other
// triangle, others when the triangles meet. Building a CGAL Surface_mesh
// only to run PMP's version cost about as much as the broad phase itself.
//
// Before the 3-D predicates, a pair is tried in 2-D: both triangles are
// projected along the dominant axis of the first one's normal (dropping a
// coordinate is exact, and this projection is one-to-one on the first
// triangle), and 2-D orientations look for a separating line along one of
// their edges. Projections that meet only in the shared corners (or edge)
// prove that the triangles do, so the pair is clear. Flat regions of a
// finely tessellated scan are exactly or nearly coplanar, where the 3-D
// filters fail and every test falls back to exact arithmetic (the
// subdivided elephant of bench/resolution_bench.cpp spent most of its
// repair there); in 2-D the same pairs are well-conditioned. The 2-D
// orientations are used only where a double evaluation proves their sign
// (proven_orientation); a pair the projection cannot clear goes to the 3-D
// predicates as before, so the count is the same (tested against them
// alone). A face with collinear corners is reported as intersecting itself,
// as PMP does. The Morton tree's traversal is cut into parts that TBB's
// threads run, joined in a fixed order (the same pairs in the same order
// on any number of threads); CGAL's own parallel box intersection spent
// more on its concurrent containers than it saved.
//
// Face pairs that share a vertex *position* but no vertex *index* are
// found (their triangles touch) but not counted: they are the vertices
// orient_polygon_soup split at pinches and non-manifold edges, or shells
// touching along an edge, which do not spoil the volume.
#include "box_overlap_pairs.hpp"
#include "repair_internal.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace inertigrasp::geometry::repair_detail {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Point2 = Kernel::Point_2;
using CgalBox = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t,
                                                          CGAL::Box_intersection_d::ID_FROM_BOX_ADDRESS>;

// Parts the broad phase's traversal is cut into for TBB: enough for two to
// a few dozen threads to balance, few enough that a part is thousands of
// pairs.
constexpr std::size_t kParallelParts = 64;

/// The orientation of (p, q, r) when a double evaluation proves its sign
/// (the error bound A of Shewchuk's orient2d, "Adaptive precision
/// floating-point arithmetic and fast robust geometric predicates", 1997),
/// else COLLINEAR. The projection test treats COLLINEAR as "cannot
/// separate": an uncertain sign can only send a pair on to the exact 3-D
/// predicates, never clear it. The triples the bound cannot decide are the
/// collinear and nearly collinear ones (corners along a subdivided edge);
/// sending them on keeps the 2-D test free of exact arithmetic.
CGAL::Orientation proven_orientation(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
  constexpr double kEpsilon = 0x1p-53;  // Shewchuk's epsilon: half an ulp of 1
  constexpr double kBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
  const double left = (p.x() - r.x()) * (q.y() - r.y());
  const double right = (p.y() - r.y()) * (q.x() - r.x());
  const double det = left - right;
  const double bound = kBound * (std::abs(left) + std::abs(right));
  if (det > bound) return CGAL::LEFT_TURN;
  if (-det > bound) return CGAL::RIGHT_TURN;
  return CGAL::COLLINEAR;
}

class ExactFaces {
 public:
  ExactFaces(const TriangleMesh& mesh, NarrowPhase narrow_phase) : mesh_(mesh), narrow_phase_(narrow_phase) {
    points_.reserve(mesh.vertices.size());
    for (const Eigen::Vector3d& v : mesh.vertices) points_.emplace_back(v.x(), v.y(), v.z());
  }

  [[nodiscard]] bool degenerate(std::uint32_t f) const {
    const Triangle& t = mesh_.triangles[f];
    return CGAL::collinear(points_[t[0]], points_[t[1]], points_[t[2]]);
  }

  [[nodiscard]] CGAL::Bbox_3 bbox(std::uint32_t f) const {
    const Triangle& t = mesh_.triangles[f];
    return points_[t[0]].bbox() + points_[t[1]].bbox() + points_[t[2]].bbox();
  }

  /// The same box as bbox(f) (corner coordinates are doubles: exact).
  [[nodiscard]] Box3 box(std::uint32_t f) const {
    const Triangle& t = mesh_.triangles[f];
    const Eigen::Vector3d& a = mesh_.vertices[t[0]];
    const Eigen::Vector3d& b = mesh_.vertices[t[1]];
    const Eigen::Vector3d& c = mesh_.vertices[t[2]];
    return Box3{a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)};
  }

  /// True when faces f and g meet beyond a shared vertex or edge.
  [[nodiscard]] bool intersect(std::uint32_t f, std::uint32_t g) const {
    const Triangle& a = mesh_.triangles[f];
    const Triangle& b = mesh_.triangles[g];
    int shared = 0;
    std::array<int, 3> in_b{-1, -1, -1};  // for each corner of a, its corner in b
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (a[static_cast<std::size_t>(i)] == b[static_cast<std::size_t>(j)]) {
          in_b[static_cast<std::size_t>(i)] = j;
          ++shared;
        }
    if (narrow_phase_ == NarrowPhase::ProjectionFirst && shared < 3 && separated_in_projection(a, b, in_b, shared))
      return false;
    const auto pa = [&](int i) -> const Point& { return points_[a[static_cast<std::size_t>(i % 3)]]; };
    const auto pb = [&](int j) -> const Point& { return points_[b[static_cast<std::size_t>(j % 3)]]; };
    if (shared == 3) return true;  // the same triangle twice: they coincide
    if (shared == 2) {
      // The shared edge (u, v) and the two apexes r (of f) and s (of g):
      // only a fold of one face onto the other is an intersection.
      int apex_a = 0;
      while (in_b[static_cast<std::size_t>(apex_a)] >= 0) ++apex_a;
      int apex_b = 3 - in_b[static_cast<std::size_t>((apex_a + 1) % 3)] - in_b[static_cast<std::size_t>((apex_a + 2) % 3)];
      const Point& u = pa(apex_a + 1);
      const Point& v = pa(apex_a + 2);
      const Point& r = pa(apex_a);
      const Point& s = pb(apex_b);
      return CGAL::coplanar(u, v, r, s) && CGAL::coplanar_orientation(u, v, r, s) == CGAL::POSITIVE;
    }
    const Kernel::Triangle_3 ta(pa(0), pa(1), pa(2)), tb(pb(0), pb(1), pb(2));
    if (shared == 1) {
      int i = 0;
      while (in_b[static_cast<std::size_t>(i)] < 0) ++i;
      const int j = in_b[static_cast<std::size_t>(i)];
      return CGAL::do_intersect(ta, Kernel::Segment_3(pb(j + 1), pb(j + 2))) ||
             CGAL::do_intersect(tb, Kernel::Segment_3(pa(i + 1), pa(i + 2)));
    }
    return CGAL::do_intersect(ta, tb);
  }

 private:
  /// True when the projections of a and b along the dominant axis of a's
  /// normal meet at most in their shared corners (in_b[i]: the corner of b
  /// that is corner i of a, or -1).
  [[nodiscard]] bool separated_in_projection(const Triangle& a, const Triangle& b, const std::array<int, 3>& in_b,
                                             int shared) const {
    const Eigen::Vector3d normal = (mesh_.vertices[a[1]] - mesh_.vertices[a[0]])
                                       .cross(mesh_.vertices[a[2]] - mesh_.vertices[a[0]]);
    int drop = 0;
    normal.cwiseAbs().maxCoeff(&drop);
    const auto project = [&](Index v) {
      const Eigen::Vector3d& p = mesh_.vertices[v];
      return Eigen::Vector2d(p[(drop + 1) % 3], p[(drop + 2) % 3]);
    };
    std::array<Eigen::Vector2d, 3> pa, pb;
    for (std::size_t i = 0; i < 3; ++i) {
      pa[i] = project(a[i]);
      pb[i] = project(b[i]);
    }
    if (proven_orientation(pa[0], pa[1], pa[2]) == CGAL::COLLINEAR) return false;  // not one-to-one (or unproven)
    std::array<bool, 3> b_shared{false, false, false};
    for (int j : in_b)
      if (j >= 0) b_shared[static_cast<std::size_t>(j)] = true;
    std::array<bool, 3> a_shared{in_b[0] >= 0, in_b[1] >= 0, in_b[2] >= 0};
    // The line through edge (x, y) of one triangle, whose third corner z
    // lies on one side, separates when every unshared corner of the other
    // lies strictly on the other side and its shared corners are x or y.
    const auto separates = [](const std::array<Eigen::Vector2d, 3>& t, const std::array<bool, 3>& t_shared,
                              const std::array<Eigen::Vector2d, 3>& u, const std::array<bool, 3>& u_shared, int count) {
      for (std::size_t e = 0; e < 3; ++e) {
        const Eigen::Vector2d& x = t[e];
        const Eigen::Vector2d& y = t[(e + 1) % 3];
        const Eigen::Vector2d& z = t[(e + 2) % 3];
        // A shared corner off the line would sit on both sides' boundary.
        if (count == 2 && t_shared[(e + 2) % 3]) continue;
        if (count == 1 && !t_shared[e] && !t_shared[(e + 1) % 3]) continue;
        const CGAL::Orientation side = proven_orientation(x, y, z);
        if (side == CGAL::COLLINEAR) continue;
        bool all_opposite = true;
        for (std::size_t k = 0; k < 3 && all_opposite; ++k)
          if (!u_shared[k]) all_opposite = proven_orientation(x, y, u[k]) == -side;
        if (all_opposite) return true;
      }
      return false;
    };
    return separates(pa, a_shared, pb, b_shared, shared) || separates(pb, b_shared, pa, a_shared, shared);
  }

  const TriangleMesh& mesh_;
  NarrowPhase narrow_phase_;
  std::vector<Point> points_;
};

}  // namespace

SelfIntersections count_self_intersections(const TriangleMesh& oriented, NarrowPhase narrow_phase,
                                           BroadPhase broad_phase) {
  const ExactFaces faces(oriented, narrow_phase);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  std::vector<std::uint32_t> boxed;  // the faces with a box: all but those with collinear corners
  boxed.reserve(oriented.triangles.size());
  for (std::uint32_t f = 0; f < oriented.triangles.size(); ++f) {
    if (faces.degenerate(f))
      pairs.emplace_back(f, f);
    else
      boxed.push_back(f);
  }
  if (broad_phase == BroadPhase::MortonTree) {
    // Parts of the traversal on TBB's threads, each collecting its own
    // pairs, joined in the parts' order: the same pairs in the same order
    // on any number of threads.
    const detail::BoxOverlapPairs overlaps(boxed.size(), [&](std::size_t i) { return faces.box(boxed[i]); });
    const auto parts = overlaps.split(kParallelParts);
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> found(parts.size());
    tbb::parallel_for(std::size_t{0}, parts.size(), [&](std::size_t k) {
      overlaps.run(parts[k], [&](std::uint32_t i, std::uint32_t j) {
        if (faces.intersect(boxed[i], boxed[j])) found[k].emplace_back(boxed[i], boxed[j]);
      });
    });
    for (const auto& part : found) pairs.insert(pairs.end(), part.begin(), part.end());
  } else {
    const auto report = [&](std::uint32_t f, std::uint32_t g) {
      if (faces.intersect(f, g)) pairs.emplace_back(f, g);
    };
    std::vector<CgalBox> boxes;
    boxes.reserve(boxed.size());
    for (std::uint32_t f : boxed) boxes.emplace_back(faces.bbox(f), f);
    std::vector<const CgalBox*> box_pointers;
    box_pointers.reserve(boxes.size());
    for (const CgalBox& b : boxes) box_pointers.push_back(&b);
    constexpr std::ptrdiff_t kCutoff = 2000;  // PMP's
    CGAL::box_self_intersection_d<CGAL::Sequential_tag>(
        box_pointers.begin(), box_pointers.end(),
        [&](const CgalBox* b, const CgalBox* c) { report(b->info(), c->info()); }, kCutoff);
  }

  SelfIntersections result;
  if (pairs.empty()) return result;
  // Components through shared edges: an intersection between two of them is
  // an overlap of shells (the volume is counted twice), not a local fold.
  const std::vector<std::uint32_t> component = face_components(oriented);
  std::vector<std::uint32_t> faces_involved;
  for (const auto& [f, g] : pairs) {
    const Triangle& a = oriented.triangles[f];
    const Triangle& b = oriented.triangles[g];
    bool share_index = false, share_position = false;
    for (Index u : a)
      for (Index v : b) {
        share_index = share_index || u == v;
        share_position = share_position || oriented.vertices[u] == oriented.vertices[v];
      }
    if (share_position && !share_index) {
      ++result.touching_pairs;
      continue;
    }
    ++result.intersecting_pairs;
    if (component[f] != component[g]) ++result.between_components;
    faces_involved.push_back(f);
    faces_involved.push_back(g);
  }
  // Summed in face order, so that the area does not depend on the order in
  // which the broad phase found the pairs.
  std::sort(faces_involved.begin(), faces_involved.end());
  faces_involved.erase(std::unique(faces_involved.begin(), faces_involved.end()), faces_involved.end());
  for (std::uint32_t f : faces_involved) result.intersecting_area += 0.5 * area_vector(oriented, f).norm();
  return result;
}

}  // namespace inertigrasp::geometry::repair_detail
