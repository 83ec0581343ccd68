// decompose() with Bullet's libHACD (convex_decomposition.hpp).
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/mass_properties.hpp>
#include <inertigrasp/geometry/simplify.hpp>
#include <inertigrasp/simulation/convex_decomposition.hpp>

#include "surface_maximum.hpp"

#include <hacdHACD.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>

namespace inertigrasp::simulation {
namespace {

void validate(const DecompositionOptions& o) {
  if (!(std::isfinite(o.concavity) && o.concavity > 0.0))
    throw InputError("decomposition concavity " + std::to_string(o.concavity) + " (accepted: a finite number > 0)");
  if (!(std::isfinite(o.max_excess) && o.max_excess > 0.0))
    throw InputError("decomposition max_excess " + std::to_string(o.max_excess) + " (accepted: a finite number > 0)");
  if (o.max_pieces < 1) throw InputError("decomposition max_pieces 0 (accepted: an integer >= 1)");
  if (!(std::isfinite(o.min_piece_volume) && o.min_piece_volume >= 0.0 && o.min_piece_volume < 1.0))
    throw InputError("decomposition min_piece_volume " + std::to_string(o.min_piece_volume) +
                     " (accepted: a number in [0, 1))");
}

/// HACD's run-wide flag (gCancelRequest) is a global, so one run at a time.
std::mutex& hacd_mutex() {
  static std::mutex m;
  return m;
}

struct HacdInput {
  std::vector<HACD::Vec3<HACD::Real>> points;
  std::vector<HACD::Vec3<long>> triangles;
};

HacdInput hacd_input(const geometry::TriangleMesh& mesh) {
  HacdInput in;
  in.points.reserve(mesh.vertices.size());
  for (const Eigen::Vector3d& v : mesh.vertices) in.points.emplace_back(v.x(), v.y(), v.z());
  in.triangles.reserve(mesh.triangles.size());
  for (const geometry::Triangle& t : mesh.triangles)
    in.triangles.emplace_back(static_cast<long>(t[0]), static_cast<long>(t[1]), static_cast<long>(t[2]));
  return in;
}

/// A hull as HACD returns it, with every triangle turned to face away from
/// the hull's vertex centroid (HACD's own orientation is not documented) and
/// unreferenced vertices kept out.
geometry::TriangleMesh oriented_hull(const std::vector<HACD::Vec3<HACD::Real>>& points,
                                     const std::vector<HACD::Vec3<long>>& triangles) {
  geometry::TriangleMesh hull;
  for (const auto& p : points) hull.vertices.emplace_back(p.X(), p.Y(), p.Z());
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& v : hull.vertices) centroid += v;
  if (!hull.vertices.empty()) centroid /= static_cast<double>(hull.vertices.size());
  for (const auto& t : triangles) {
    geometry::Triangle tri{static_cast<geometry::Index>(t.X()), static_cast<geometry::Index>(t.Y()),
                           static_cast<geometry::Index>(t.Z())};
    const Eigen::Vector3d& a = hull.vertices[tri[0]];
    const Eigen::Vector3d& b = hull.vertices[tri[1]];
    const Eigen::Vector3d& c = hull.vertices[tri[2]];
    if ((b - a).cross(c - a).dot((a + b + c) / 3.0 - centroid) < 0.0) std::swap(tri[1], tri[2]);
    hull.triangles.push_back(tri);
  }
  return hull;
}

double hull_volume(const geometry::TriangleMesh& hull) {
  if (hull.triangles.size() < 4) return 0.0;
  return geometry::volume_integrals(hull, geometry::MassMethod::SignedTetrahedra, bounding_box(hull).center()).volume;
}

/// A cluster of the decomposed mesh's triangles and its convex hull (empty
/// when the cluster is flat).
struct Cluster {
  std::vector<std::uint32_t> triangles;
  geometry::TriangleMesh hull;
};

/// One HACD run: its clusters (every triangle in exactly one).
std::vector<Cluster> run_hacd(const geometry::TriangleMesh& mesh, double concavity_normalised,
                              std::size_t min_clusters, std::size_t max_hull_vertices) {
  HacdInput in = hacd_input(mesh);  // HACD normalises the points in place
  HACD::HACD hacd;
  hacd.SetPoints(in.points.data());
  hacd.SetNPoints(in.points.size());
  hacd.SetTriangles(in.triangles.data());
  hacd.SetNTriangles(in.triangles.size());
  hacd.SetNClusters(min_clusters);
  hacd.SetConcavity(concavity_normalised);
  hacd.SetCompacityWeight(0.1);
  hacd.SetVolumeWeight(0.0);
  // Concavity measured also at the triangles' centroids and at points
  // pushed inward from the surface: without them a flat cluster's hull can
  // span a cavity it does not see.
  hacd.SetAddFacesPoints(true);
  hacd.SetAddExtraDistPoints(true);
  hacd.SetAddNeighboursDistPoints(false);
  hacd.SetNVerticesPerCH(max_hull_vertices == 0 ? std::size_t{1} << 20 : max_hull_vertices);
  if (!hacd.Compute(max_hull_vertices == 0, false)) throw InputError("HACD could not decompose the mesh");
  std::vector<Cluster> clusters(hacd.GetNClusters());
  const long* partition = hacd.GetPartition();
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t)
    clusters[static_cast<std::size_t>(partition[t])].triangles.push_back(static_cast<std::uint32_t>(t));
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    std::vector<HACD::Vec3<HACD::Real>> points(hacd.GetNPointsCH(c));
    std::vector<HACD::Vec3<long>> triangles(hacd.GetNTrianglesCH(c));
    if (points.size() < 4 || triangles.size() < 4) continue;
    hacd.GetCH(c, points.data(), triangles.data());
    clusters[c].hull = oriented_hull(points, triangles);
  }
  return clusters;
}

/// The triangles of a cluster as a mesh of their own.
geometry::TriangleMesh sub_mesh(const geometry::TriangleMesh& mesh, const std::vector<std::uint32_t>& triangles) {
  geometry::TriangleMesh sub;
  std::vector<geometry::Index> index(mesh.num_vertices(), std::numeric_limits<geometry::Index>::max());
  for (const std::uint32_t t : triangles) {
    geometry::Triangle tri{};
    for (int k = 0; k < 3; ++k) {
      const geometry::Index v = mesh.triangles[t][static_cast<std::size_t>(k)];
      if (index[v] == std::numeric_limits<geometry::Index>::max()) {
        index[v] = static_cast<geometry::Index>(sub.vertices.size());
        sub.vertices.push_back(mesh.vertices[v]);
      }
      tri[static_cast<std::size_t>(k)] = index[v];
    }
    sub.triangles.push_back(tri);
  }
  return sub;
}

/// HACD on the cluster's own triangles down to two clusters (more when the
/// cluster falls apart into pieces HACD does not connect): the cluster's
/// last merges undone.
std::vector<Cluster> split_by_hacd(const geometry::TriangleMesh& mesh, const Cluster& cluster,
                                   std::size_t max_hull_vertices) {
  std::vector<Cluster> parts =
      run_hacd(sub_mesh(mesh, cluster.triangles), std::numeric_limits<double>::max(), 2, max_hull_vertices);
  for (Cluster& part : parts)
    for (std::uint32_t& t : part.triangles) t = cluster.triangles[t];
  return parts;
}

/// The cluster cut by the plane through its triangles' mean centroid normal
/// to their direction of largest spread, each half one cluster again (HACD
/// merging all of it). Halving a curved patch quarters the sagitta its hull
/// spans, where HACD's last merge may only peel off a small part.
std::vector<Cluster> split_by_plane(const geometry::TriangleMesh& mesh, const Cluster& cluster,
                                    std::size_t max_hull_vertices) {
  std::vector<Eigen::Vector3d> centroids;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const std::uint32_t t : cluster.triangles) {
    centroids.push_back((mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0);
    mean += centroids.back();
  }
  mean /= static_cast<double>(centroids.size());
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& c : centroids) spread += (c - mean) * (c - mean).transpose();
  const Eigen::Vector3d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread).eigenvectors().col(2);
  std::vector<std::uint32_t> halves[2];
  for (std::size_t i = 0; i < centroids.size(); ++i)
    halves[(centroids[i] - mean).dot(axis) < 0.0 ? 0 : 1].push_back(cluster.triangles[i]);
  if (halves[0].empty() || halves[1].empty()) return {};
  std::vector<Cluster> parts;
  for (const auto& half : halves)
    for (Cluster& part : run_hacd(sub_mesh(mesh, half), std::numeric_limits<double>::max(), 1, max_hull_vertices)) {
      for (std::uint32_t& t : part.triangles) t = half[t];
      parts.push_back(std::move(part));
    }
  return parts;
}

/// How far the hull reaches out of the solid, to 5 % of `limit`, or 0 when
/// it does not reach beyond `limit`.
double excess(const Cluster& cluster, const detail::SolidDistance& distance, double limit) {
  if (cluster.hull.empty()) return 0.0;
  std::size_t budget = 400'000;
  detail::MaximiseLimits limits;
  limits.tolerance = 0.05 * limit;
  limits.prune_below = limit;
  const DistanceBracket bracket = detail::maximise(cluster.hull, distance, limits, budget);
  return bracket.lower > limit ? bracket.lower : 0.0;
}

}  // namespace

ConvexDecomposition decompose(const geometry::TriangleMesh& solid, const DecompositionOptions& options) {
  validate(options);
  const auto start = std::chrono::steady_clock::now();
  // Closed, outward, with a volume: mass_properties checks all three.
  const double solid_volume = geometry::mass_properties(solid).volume;

  ConvexDecomposition result;
  result.options = options;
  result.input_triangles = solid.num_triangles();
  const bool simplify = options.simplify_to > 0 && solid.num_triangles() > options.simplify_to;
  const geometry::TriangleMesh simplified =
      simplify ? geometry::simplify_edge_collapse(solid, options.simplify_to) : geometry::TriangleMesh{};
  const geometry::TriangleMesh& mesh = simplify ? simplified : solid;
  result.decomposed_triangles = mesh.num_triangles();

  // HACD scales the points so that their bounding-box diagonal is 2000
  // units; the bound is given relative to the longest side.
  const geometry::Box3 box = bounding_box(mesh);
  const double concavity = options.concavity * box.extent().maxCoeff() * 2000.0 / box.diagonal();

  std::vector<Cluster> clusters;
  {
    const std::lock_guard lock(hacd_mutex());
    // HACD stops merging at its cluster floor or at the first merge over the
    // bound. The floor is 1 for the first run; when the bound stopped it with
    // too many pieces left, a second run merges on in the same order (HACD's
    // priorities do not depend on the bound), leaving a quarter of the
    // pieces for the refinement below.
    clusters = run_hacd(mesh, concavity, 1, options.max_hull_vertices);
    if (clusters.size() > options.max_pieces)
      clusters = run_hacd(mesh, std::numeric_limits<double>::max(),
                          std::max<std::size_t>(1, options.max_pieces - options.max_pieces / 4),
                          options.max_hull_vertices);
    // Refinement: HACD's concavity is measured at surface points along their
    // normals and misses hulls that span a gap the cluster's points do not
    // face (a flat arc of a mug's rim closing over its opening). While
    // pieces are left, the hull reaching furthest out of the solid, if
    // further than max_excess, is split.
    const geometry::RayScene solid_scene{geometry::TriangleMesh(solid)};
    const detail::SolidDistance to_solid{solid_scene, 1e-9 * box.extent().maxCoeff()};
    const double limit = options.max_excess * bounding_box(solid).extent().maxCoeff();
    std::vector<double> reach(clusters.size());
    for (std::size_t c = 0; c < clusters.size(); ++c) reach[c] = excess(clusters[c], to_solid, limit);
    while (clusters.size() < options.max_pieces) {
      const auto worst = static_cast<std::size_t>(std::max_element(reach.begin(), reach.end()) - reach.begin());
      if (!(reach[worst] > limit)) break;
      // Both ways of splitting are tried; the one whose parts reach out
      // least wins. A split that leaves a flat part (no hull, or a sliver
      // that would be dropped) would uncover the surface it held: refused.
      std::vector<Cluster> best;
      std::vector<double> best_reach;
      double best_worst = reach[worst];
      if (clusters[worst].triangles.size() >= 2)
        for (auto* way : {&split_by_hacd, &split_by_plane}) {
          std::vector<Cluster> parts = way(mesh, clusters[worst], options.max_hull_vertices);
          const bool flat_part = std::any_of(parts.begin(), parts.end(), [&](const Cluster& part) {
            return !(hull_volume(part.hull) > options.min_piece_volume * solid_volume);
          });
          if (parts.size() < 2 || flat_part || clusters.size() + parts.size() - 1 > options.max_pieces) continue;
          std::vector<double> part_reach;
          for (const Cluster& part : parts) part_reach.push_back(excess(part, to_solid, limit));
          const double part_worst = *std::max_element(part_reach.begin(), part_reach.end());
          if (part_worst < best_worst) {
            best_worst = part_worst;
            best = std::move(parts);
            best_reach = std::move(part_reach);
          }
        }
      if (best.empty()) {
        reach[worst] = 0.0;  // no split helps: left as it is
        continue;
      }
      ++result.splits;
      clusters[worst] = std::move(best[0]);
      reach[worst] = best_reach[0];
      for (std::size_t k = 1; k < best.size(); ++k) {
        clusters.push_back(std::move(best[k]));
        reach.push_back(best_reach[k]);
      }
    }
  }
  for (Cluster& cluster : clusters) {
    geometry::TriangleMesh& hull = cluster.hull;
    const double volume = hull_volume(hull);
    if (!(volume > options.min_piece_volume * solid_volume)) {
      ++result.dropped_pieces;
      continue;
    }
    result.pieces.push_back({std::move(hull), volume});
  }
  if (result.pieces.empty()) throw InputError("the convex decomposition left no piece with a volume");
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace inertigrasp::simulation
