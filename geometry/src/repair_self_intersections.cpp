// Step 4 of repair_mesh(): count self-intersecting face pairs. The broad
// phase is CGAL's box_self_intersection_d on the triangles' boxes (the
// same streaming segment tree, cutoff and sequential order as CGAL PMP's
// self_intersections), the narrow phase the same exact Epick predicates as
// PMP's do_faces_intersect, applied to the indexed mesh directly: faces
// sharing an edge intersect only when they fold onto each other (coplanar,
// apexes on the same side of the edge), faces sharing one vertex when an
// opposite edge crosses the other triangle, others when the triangles meet.
// Building a CGAL Surface_mesh only to run PMP's version cost about as much
// as the broad phase itself. A face with collinear corners is reported as
// intersecting itself, as PMP does. Sequential on purpose: CGAL's parallel
// box intersection spends more on its concurrent containers than it saves.
//
// Face pairs that share a vertex *position* but no vertex *index* are
// found (their triangles touch) but not counted: they are the vertices
// orient_polygon_soup split at pinches and non-manifold edges, or shells
// touching along an edge, which do not spoil the volume.
#include "repair_internal.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <array>
#include <unordered_set>
#include <utility>

namespace inertigrasp::geometry::repair_detail {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t,
                                                      CGAL::Box_intersection_d::ID_FROM_BOX_ADDRESS>;

class ExactFaces {
 public:
  explicit ExactFaces(const TriangleMesh& mesh) : mesh_(mesh) {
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
  const TriangleMesh& mesh_;
  std::vector<Point> points_;
};

}  // namespace

SelfIntersections count_self_intersections(const TriangleMesh& oriented) {
  const ExactFaces faces(oriented);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  std::vector<Box> boxes;
  boxes.reserve(oriented.triangles.size());
  for (std::uint32_t f = 0; f < oriented.triangles.size(); ++f) {
    if (faces.degenerate(f))
      pairs.emplace_back(f, f);
    else
      boxes.emplace_back(faces.bbox(f), f);
  }
  std::vector<const Box*> box_pointers;
  box_pointers.reserve(boxes.size());
  for (const Box& b : boxes) box_pointers.push_back(&b);
  const auto report = [&](const Box* b, const Box* c) {
    if (faces.intersect(b->info(), c->info())) pairs.emplace_back(b->info(), c->info());
  };
  constexpr std::ptrdiff_t kCutoff = 2000;  // PMP's
  CGAL::box_self_intersection_d<CGAL::Sequential_tag>(box_pointers.begin(), box_pointers.end(), report, kCutoff);

  SelfIntersections result;
  if (pairs.empty()) return result;
  // Components through shared edges: an intersection between two of them is
  // an overlap of shells (the volume is counted twice), not a local fold.
  const std::vector<std::uint32_t> component = face_components(oriented);
  std::unordered_set<std::uint32_t> faces_involved;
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
    faces_involved.insert(f);
    faces_involved.insert(g);
  }
  for (std::uint32_t f : faces_involved) result.intersecting_area += 0.5 * area_vector(oriented, f).norm();
  return result;
}

}  // namespace inertigrasp::geometry::repair_detail
