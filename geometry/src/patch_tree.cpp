// The patch tree (patch_tree.hpp): near-planar patches by region growing,
// a median-split tree of boxes per patch in the patch's own frame, and
// Embree's BVH over the patches in the world frame.
#include "patch_tree.hpp"

#include "closest_points.hpp"
#include "embree_support.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace inertigrasp::geometry::detail {
namespace {

constexpr std::uint32_t kUnassigned = std::numeric_limits<std::uint32_t>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();

using Box = std::array<float, 6>;  // lo xyz, hi xyz

// The float box of points given in double, one float step outside (a
// priori, float_rounding.hpp: this loop is vectorised).

template <class Points>
Box box_of(const Points& points) {
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const Eigen::Vector3d& x : points) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  Box b{};
  for (int k = 0; k < 3; ++k) {
    b[static_cast<std::size_t>(k)] = float_below(lo[k]);
    b[static_cast<std::size_t>(k + 3)] = float_above(hi[k]);
  }
  return b;
}

Box merge(const Box& a, const Box& b) {
  Box m{};
  for (std::size_t k = 0; k < 3; ++k) {
    m[k] = std::min(a[k], b[k]);
    m[k + 3] = std::max(a[k + 3], b[k + 3]);
  }
  return m;
}

// A right-handed orthonormal frame whose third axis is n (unit).
Eigen::Matrix3d frame_about(const Eigen::Vector3d& n) {
  Eigen::Index least = 0;
  n.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d u = n.cross(Eigen::Vector3d::Unit(least)).normalized();
  Eigen::Matrix3d rows;
  rows.row(0) = u.transpose();
  rows.row(1) = n.cross(u).transpose();
  rows.row(2) = n.transpose();
  return rows;
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain, counter-clockwise, dropping points within `tol`
// (a cross product, i.e. length times distance) of the line through their
// neighbours: the rounding of a subdivided straight edge must not make
// every point of it a corner. How far outside the result the dropped points
// lie is measured afterwards (Patch::hull_slack) and subtracted from the
// bound, so it stays a lower bound.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points, double tol) {
  std::sort(points.begin(), points.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const Eigen::Vector2d& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= tol) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= tol) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

// Distance from q to the convex polygon (counter-clockwise; 0 inside). A
// polygon of one or two points is a point or a segment.
double polygon_distance(std::span<const Eigen::Vector2d> hull, const Eigen::Vector2d& q) {
  if (hull.size() == 1) return (q - hull[0]).norm();
  bool inside = hull.size() >= 3;
  double best2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[i + 1 < hull.size() ? i + 1 : 0];
    if (cross(a, b, q) < 0.0) inside = false;
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best2 = std::min(best2, (q - (a + t * ab)).squaredNorm());
  }
  return inside ? 0.0 : std::sqrt(best2);
}

}  // namespace

// The pruning radius of a search: a node or triangle is visited when its
// lower bound is within it. The relative and absolute pads are far larger
// than the double rounding of a frame change (about 1e-15 of |p| and of the
// scene), so a triangle within reach is never pruned; they only add visits.
struct PatchTree::Search {
  double abs_margin;
  double limit2 = kInf;
  void set_reach(double reach) {
    const double limit = reach * (1.0 + 1e-9) + abs_margin;
    limit2 = limit * limit;
  }
};

void vertex_faces(const TriangleMesh& mesh, std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& faces) {
  start.assign(mesh.vertices.size() + 1, 0);
  for (const Triangle& t : mesh.triangles)
    for (Index v : t) ++start[v + 1];
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  faces.resize(3 * mesh.triangles.size());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (Index v : mesh.triangles[f]) faces[fill[v]++] = static_cast<std::uint32_t>(f);
}

std::uint32_t PatchTree::build(std::vector<Node>& nodes, std::span<std::uint32_t> items, std::uint32_t items_offset,
                               std::span<const Box> boxes, std::uint32_t leaf_size) {
  // The items as contiguous records that the splits permute in place (an
  // index array into boxes and centres cost a cache line per comparison).
  struct Item {
    std::array<float, 3> center;
    std::uint32_t rank;  // the item's position in `items`: the tie-break
    Box box;
  };
  const auto count = static_cast<std::uint32_t>(items.size());
  std::vector<Item> work(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    work[i].rank = i;
    work[i].box = boxes[i];
    for (std::size_t k = 0; k < 3; ++k) work[i].center[k] = 0.5f * (boxes[i][k] + boxes[i][k + 3]);
  }

  const auto root = static_cast<std::uint32_t>(nodes.size());
  nodes.emplace_back();
  // Explicit stack of (node, begin, end): median splits keep it shallow.
  struct Task {
    std::uint32_t node, begin, end;
  };
  std::vector<Task> tasks{{root, 0, count}};
  while (!tasks.empty()) {
    const Task t = tasks.back();
    tasks.pop_back();
    Box box = work[t.begin].box;
    std::array<float, 3> clo = work[t.begin].center, chi = clo;
    for (std::uint32_t i = t.begin + 1; i < t.end; ++i) {
      box = merge(box, work[i].box);
      for (std::size_t k = 0; k < 3; ++k) {
        clo[k] = std::min(clo[k], work[i].center[k]);
        chi[k] = std::max(chi[k], work[i].center[k]);
      }
    }
    Node node{};
    std::copy_n(box.begin(), 3, node.lo.begin());
    std::copy_n(box.begin() + 3, 3, node.hi.begin());
    if (t.end - t.begin <= leaf_size) {
      node.first = items_offset + t.begin;
      node.count = t.end - t.begin;
      nodes[t.node] = node;
      continue;
    }
    std::size_t axis = 0;
    for (std::size_t k = 1; k < 3; ++k)
      if (chi[k] - clo[k] > chi[axis] - clo[axis]) axis = k;
    const std::uint32_t mid = t.begin + (t.end - t.begin) / 2;
    // Ties by item: the same tree on every run and platform.
    std::nth_element(work.begin() + t.begin, work.begin() + mid, work.begin() + t.end,
                     [axis](const Item& a, const Item& b) {
                       return a.center[axis] < b.center[axis] || (a.center[axis] == b.center[axis] && a.rank < b.rank);
                     });
    // Children side by side at an even index: one 64-byte block.
    if (nodes.size() % 2 == 1) nodes.emplace_back();
    node.first = static_cast<std::uint32_t>(nodes.size());
    node.count = 0;
    nodes.resize(nodes.size() + 2);
    nodes[t.node] = node;
    tasks.push_back({node.first + 1, mid, t.end});
    tasks.push_back({node.first, t.begin, mid});
  }
  std::vector<std::uint32_t> permuted(count);
  for (std::uint32_t i = 0; i < count; ++i) permuted[i] = items[work[i].rank];
  std::copy(permuted.begin(), permuted.end(), items.begin());
  return root;
}

PatchGrouping group_into_patches(const TriangleMesh& mesh, std::span<const std::uint32_t> vertex_start,
                                 std::span<const std::uint32_t> vertex_faces, double max_normal_angle_deg) {
  if (!(max_normal_angle_deg >= 0.0 && max_normal_angle_deg < 90.0))
    throw std::invalid_argument("group_into_patches: needs an angle in [0, 90) degrees");
  const std::size_t nf = mesh.triangles.size();
  // Unit normals in float (zero for a degenerate triangle): they only decide
  // the grouping, which the answers do not depend on, and the build's peak
  // memory counts (issue 18's bytes per facet).
  std::vector<Eigen::Vector3f> normal(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const Eigen::Vector3d area = area_vector(mesh, f);
    const double a = area.norm();
    normal[f] = a > 0.0 && std::isfinite(a) ? Eigen::Vector3f((area / a).cast<float>()) : Eigen::Vector3f::Zero();
  }

  // Region growing over triangles that share a vertex, seeds in index order.
  const auto cos_tol = static_cast<float>(std::cos(max_normal_angle_deg * std::numbers::pi / 180.0));
  std::vector<std::uint32_t> patch_of(nf, kUnassigned);
  PatchGrouping out;
  out.triangles.reserve(nf);
  for (std::uint32_t seed = 0; seed < nf; ++seed) {
    if (patch_of[seed] != kUnassigned) continue;
    const auto id = static_cast<std::uint32_t>(out.begin.size());
    out.begin.push_back(static_cast<std::uint32_t>(out.triangles.size()));
    patch_of[seed] = id;
    out.triangles.push_back(seed);
    const Eigen::Vector3f n0 = normal[seed];
    if (n0.isZero()) continue;  // degenerate: a patch of its own
    for (std::size_t k = out.begin.back(); k < out.triangles.size(); ++k) {
      for (Index v : mesh.triangles[out.triangles[k]]) {
        for (std::uint32_t j = vertex_start[v]; j < vertex_start[v + 1]; ++j) {
          const std::uint32_t g = vertex_faces[j];
          if (patch_of[g] != kUnassigned || !(normal[g].dot(n0) >= cos_tol)) continue;
          patch_of[g] = id;
          out.triangles.push_back(g);
        }
      }
    }
  }
  out.begin.push_back(static_cast<std::uint32_t>(out.triangles.size()));
  return out;
}

PatchTree::PatchTree(const TriangleMesh& mesh, PatchGrouping patches, const PatchTreeOptions& options)
    : mesh_(&mesh), triangles_(std::move(patches.triangles)) {
  if (options.leaf_triangles == 0) throw std::invalid_argument("PatchTree: leaves need at least one triangle");
  if (triangles_.size() != mesh.triangles.size() || patches.begin.empty() || patches.begin.back() != triangles_.size())
    throw std::invalid_argument("PatchTree: the grouping does not cover the mesh's triangles");
  const std::size_t nf = mesh.triangles.size();
  scale_ = std::max(bounding_box(mesh).diagonal(), std::numeric_limits<double>::min());
  const std::vector<std::uint32_t>& patch_begin = patches.begin;

  // Per patch: its frame, its triangles' boxes in it, its outline, its
  // tree; and its world box for Embree.
  const std::size_t np = patch_begin.size() - 1;
  patches_.resize(np);
  std::vector<Box> local, world(np);  // local: the current patch's triangles
  std::vector<Eigen::Vector3d> in_patch;  // the current patch's vertices in its frame
  std::vector<Eigen::Vector2d> flat;      // the same, projected on its plane
  std::vector<std::uint32_t> seen_in(mesh.vertices.size(), kUnassigned);  // the last patch that met the vertex
  std::vector<std::uint32_t> slot(mesh.vertices.size());                  // its index in in_patch
  patch_nodes_.reserve(nf);
  for (std::size_t p = 0; p < np; ++p) {
    const std::uint32_t begin = patch_begin[p], end = patch_begin[p + 1];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), centroid = Eigen::Vector3d::Zero();
    for (std::uint32_t k = begin; k < end; ++k) {
      const std::uint32_t f = triangles_[k];
      sum += area_vector(mesh, f);
      centroid += (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
    }
    Patch& patch = patches_[p];
    const double norm = sum.norm();
    patch.rotation = norm > 0.0 && std::isfinite(norm) ? frame_about(sum / norm) : Eigen::Matrix3d::Identity();
    patch.origin = centroid / static_cast<double>(end - begin);
    // Each vertex of the patch once, in the patch's frame (a vertex is
    // shared by about six of its triangles).
    in_patch.clear();
    for (std::uint32_t k = begin; k < end; ++k)
      for (Index v : mesh.triangles[triangles_[k]])
        if (seen_in[v] != p) {
          seen_in[v] = static_cast<std::uint32_t>(p);
          slot[v] = static_cast<std::uint32_t>(in_patch.size());
          in_patch.push_back(patch.rotation * (mesh.vertices[v] - patch.origin));
        }
    local.resize(end - begin);
    for (std::uint32_t k = begin; k < end; ++k) {
      const Triangle& t = mesh.triangles[triangles_[k]];
      local[k - begin] = box_of(std::array<Eigen::Vector3d, 3>{in_patch[slot[t[0]]], in_patch[slot[t[1]]], in_patch[slot[t[2]]]});
      const std::array<Eigen::Vector3d, 3> corners{mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]};
      world[p] = k == begin ? box_of(corners) : merge(world[p], box_of(corners));
    }
    flat.clear();
    patch.z_lo = kInf, patch.z_hi = -kInf;
    double extent = 0.0;
    for (const Eigen::Vector3d& x : in_patch) {
      flat.emplace_back(x.x(), x.y());
      patch.z_lo = std::min(patch.z_lo, x.z());
      patch.z_hi = std::max(patch.z_hi, x.z());
      extent = std::max(extent, x.head<2>().cwiseAbs().maxCoeff());
    }
    const std::vector<Eigen::Vector2d> hull = convex_hull(flat, 1e-12 * extent * extent);
    patch.hull_slack = 0.0;
    for (const Eigen::Vector2d& x : flat) patch.hull_slack = std::max(patch.hull_slack, polygon_distance(hull, x));
    patch.hull_begin = static_cast<std::uint32_t>(hull_.size());
    patch.hull_size = static_cast<std::uint32_t>(hull.size());
    hull_.insert(hull_.end(), hull.begin(), hull.end());
    patch.root = build(patch_nodes_, std::span(triangles_).subspan(begin, end - begin), begin,
                       local, options.leaf_triangles);
  }
  patch_nodes_.shrink_to_fit();
  build_top_scene(world);
}

namespace {

double box_distance2(const std::array<float, 3>& lo, const std::array<float, 3>& hi, const Eigen::Vector3d& q) {
  double s = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double below = static_cast<double>(lo[k]) - q[static_cast<Eigen::Index>(k)];
    const double above = q[static_cast<Eigen::Index>(k)] - static_cast<double>(hi[k]);
    const double d = std::max({below, above, 0.0});
    s += d * d;
  }
  return s;
}

}  // namespace

double PatchTree::patch_distance2(const Patch& patch, const Eigen::Vector3d& q) const {
  const double lateral = std::max(
      0.0, polygon_distance(std::span(hull_).subspan(patch.hull_begin, patch.hull_size), q.head<2>()) - patch.hull_slack);
  const double height = std::max({patch.z_lo - q.z(), q.z() - patch.z_hi, 0.0});
  return lateral * lateral + height * height;
}

// The patches' world boxes as Embree user primitives: Embree's BVH finds
// the patches whose box meets the query sphere, and the callback bounds each
// by its prism before searching its tree.
void PatchTree::build_top_scene(std::span<const Box> world) {
  world_boxes_.assign(world.begin(), world.end());
  RTCDevice device = shared_embree_device();
  top_ = rtcNewScene(device);
  if (top_ == nullptr) throw_embree(device, "rtcNewScene (patches)");
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  if (geom == nullptr) throw_embree(device, "rtcNewGeometry (patches)");
  rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned>(world_boxes_.size()));
  rtcSetGeometryUserData(geom, &world_boxes_);
  rtcSetGeometryBoundsFunction(
      geom,
      [](const RTCBoundsFunctionArguments* args) {
        const Box& b = (*static_cast<const std::vector<Box>*>(args->geometryUserPtr))[args->primID];
        *args->bounds_o = {b[0], b[1], b[2], 0.0f, b[3], b[4], b[5], 0.0f};
      },
      nullptr);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(top_, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(top_);
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE) throw_embree(device, "building the patch scene");
  const Box3 box = bounding_box(*mesh_);
  float_pad_ = 8.0 * std::numeric_limits<float>::epsilon() *
               std::max(box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff());
}

PatchTree::~PatchTree() {
  if (top_ != nullptr) rtcReleaseScene(top_);
}

// The state of one query, reached from Embree's callback.
struct PatchTree::Query {
  const PatchTree* tree;
  Eigen::Vector3d p;
  double float_pad;  // the float rounding of p and of the scene, for Embree's radius
  Search search;
  // Visits one triangle; returns true to end the search, after setting
  // search's reach for what is left.
  VisitTriangle visit;
  void* state;
  bool done = false;  // a visit ended the search
};

namespace {

// Depth-first, nearer child first, through one patch's tree.
template <class Nodes, class Leaf>
bool descend(const Nodes& nodes, std::uint32_t root, const Eigen::Vector3d& q, const double& limit2, Leaf&& leaf) {
  struct Entry {
    std::uint32_t node;
    double d2;
  };
  std::array<Entry, 96> stack;
  std::size_t top = 0;
  stack[top++] = {root, 0.0};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.d2 > limit2) continue;
    const auto& n = nodes[e.node];
    if (n.count > 0) {
      if (leaf(n)) return true;
      continue;
    }
    Entry a{n.first, box_distance2(nodes[n.first].lo, nodes[n.first].hi, q)};
    Entry b{n.first + 1, box_distance2(nodes[n.first + 1].lo, nodes[n.first + 1].hi, q)};
    if (b.d2 < a.d2) std::swap(a, b);
    if (top + 2 > stack.size()) throw std::logic_error("PatchTree: traversal stack overflow");
    if (b.d2 <= limit2) stack[top++] = b;
    if (a.d2 <= limit2) stack[top++] = a;
  }
  return false;
}

}  // namespace

// Embree's callback for a search in one pass: searches a patch whose prism
// bound is within reach at once, and shrinks Embree's sphere to what is
// left of the reach.
bool PatchTree::search_callback(RTCPointQueryFunctionArguments* args) {
  Query& query = *static_cast<Query*>(args->userPtr);
  const PatchTree& tree = *query.tree;
  if (query.done) return false;
  const Patch& patch = tree.patches_[args->primID];
  const Eigen::Vector3d q = patch.rotation * (query.p - patch.origin);
  // The root's box first: a few comparisons reject most patches.
  const Node& root = tree.patch_nodes_[patch.root];
  if (box_distance2(root.lo, root.hi, q) > query.search.limit2) return false;
  // A patch of a few triangles (one leaf) is cheaper to test than to bound.
  if (root.count == 0 && tree.patch_distance2(patch, q) > query.search.limit2) return false;
  const double before = query.search.limit2;
  if (tree.search_patch(query, args->primID)) {
    query.done = true;
    args->query->radius = 0.0f;
    return true;
  }
  if (!(query.search.limit2 < before)) return false;
  const float radius = round_up(std::sqrt(query.search.limit2) * (1.0 + 1e-6) + query.float_pad);
  if (!(radius < args->query->radius)) return false;
  args->query->radius = radius;
  return true;
}

void PatchTree::run(Query& query) const {
  RTCPointQuery point;
  point.x = static_cast<float>(query.p.x());
  point.y = static_cast<float>(query.p.y());
  point.z = static_cast<float>(query.p.z());
  point.time = 0.0f;
  point.radius = std::isinf(query.search.limit2)
                     ? std::numeric_limits<float>::infinity()
                     : round_up(std::sqrt(query.search.limit2) * (1.0 + 1e-6) + query.float_pad);
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(top_, &point, &context, search_callback, &query);
}

bool PatchTree::search_patch(Query& query, std::uint32_t id) const {
  const Patch& patch = patches_[id];
  const Eigen::Vector3d q = patch.rotation * (query.p - patch.origin);
  return descend(patch_nodes_, patch.root, q, query.search.limit2, [&](const Node& leaf) {
    for (std::uint32_t k = leaf.first; k < leaf.first + leaf.count; ++k)
      if (query.visit(query, triangles_[k])) return true;
    return false;
  });
}

// The float pad covers the rounding of p and of the scene for Embree's
// sphere; the search margins are the ones Search documents.
PatchTree::Query PatchTree::start_query(const Eigen::Vector3d& p, VisitTriangle visit, void* state) const {
  const double size = p.cwiseAbs().maxCoeff();
  return Query{this, p, float_pad_ + 4.0 * std::numeric_limits<float>::epsilon() * size,
               Search{1e-12 * (scale_ + size)}, visit, state};
}

void PatchTree::closest(const Eigen::Vector3d& p, double max_distance, ClosestCandidate& best) const {
  struct State {
    ClosestCandidate* best;
    double max_distance;
  } state{&best, max_distance};
  Query query = start_query(p,
              [](Query& q, std::uint32_t f) {
                auto& st = *static_cast<State*>(q.state);
                const TriangleMesh& m = *q.tree->mesh_;
                const Eigen::Vector3d c = closest_on_triangle(q.p, m.corner(f, 0), m.corner(f, 1), m.corner(f, 2));
                const double d2 = (c - q.p).squaredNorm();
                // Ties go to the smaller triangle index: the answer is the
                // minimum of (d2, f), whatever the seed and the search order.
                if (d2 < st.best->d2 || (d2 == st.best->d2 && f < st.best->triangle)) {
                  *st.best = {d2, f, c};
                  q.search.set_reach(std::min(std::sqrt(d2), st.max_distance));
                }
                return false;
              },
              &state);
  query.search.set_reach(std::min(std::sqrt(best.d2), max_distance));
  run(query);
}

bool PatchTree::any_within(const Eigen::Vector3d& p, double max_distance) const {
  struct State {
    double max_distance;
    bool found = false;
  } state{max_distance};
  Query query = start_query(p,
              [](Query& q, std::uint32_t f) {
                auto& st = *static_cast<State*>(q.state);
                // Embree may still hand over patches after the first find
                // (its sphere shrinks to a point, not to nothing).
                if (st.found) return true;
                const TriangleMesh& m = *q.tree->mesh_;
                const Eigen::Vector3d c = closest_on_triangle(q.p, m.corner(f, 0), m.corner(f, 1), m.corner(f, 2));
                // The same comparison as closest(): the rounded distance.
                st.found = std::sqrt((c - q.p).squaredNorm()) <= st.max_distance;
                return st.found;
              },
              &state);
  query.search.set_reach(max_distance);
  run(query);
  return state.found;
}

}  // namespace inertigrasp::geometry::detail
