// The 6-D wrench hull on CGAL's exact dD kernel Epeck_d, the referee for the
// qhull and fast implementations. Its own translation unit: the dD
// triangulation is the slowest kind of unit to compile (docs/performance.md,
// "Compile costs").
//
// Why Epeck_d and not Epick_d: the edges of one friction cone are coplanar in
// wrench space, so many boundary simplices are slivers and double-precision
// hyperplane constructions give wrong facets (Q1 off by up to 1.0;
// docs/algorithms.md section 3). Here the triangulation's predicates and every hyperplane are
// exact; only the reported numbers are rounded.
#include <inertigrasp/wrench/wrench_hull.hpp>

#include <CGAL/Epeck_d.h>
#include <CGAL/Triangulation.h>

#include <Eigen/LU>

#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <vector>

namespace inertigrasp::wrench {

namespace {

using Kernel = CGAL::Epeck_d<CGAL::Dimension_tag<6>>;
using Point = Kernel::Point_d;
using FT = Kernel::FT;
using Triangulation = CGAL::Triangulation<Kernel>;

Point to_point(const double* x) {
  const std::array<double, 6> a{x[0], x[1], x[2], x[3], x[4], x[5]};
  return Point(a.begin(), a.end());
}

}  // namespace

WrenchHull wrench_hull_exact(const WrenchMatrix& w) {
  WrenchHull result;
  if (!wrench_hull_precheck(w, result)) return result;
  try {
    const Kernel kernel;
    std::vector<Point> points;
    points.reserve(static_cast<std::size_t>(w.cols()));
    for (Eigen::Index k = 0; k < w.cols(); ++k) points.push_back(to_point(w.col(k).data()));

    Triangulation triangulation(6);
    triangulation.insert(points.begin(), points.end());
    if (triangulation.current_dimension() < 6) {
      // The double-precision rank test passed but the exact affine dimension
      // is lower: trust the exact answer.
      result.status = HullStatus::RankDeficient;
      result.reason = "wrench hull (exact): the wrenches span only " +
                      std::to_string(triangulation.current_dimension()) + " dimensions exactly";
      return result;
    }

    // The input centroid is strictly inside a full-dimensional hull; it
    // orients every facet's hyperplane (inside = negative side).
    std::array<FT, 6> sum{};
    for (const Point& p : points)
      for (int i = 0; i < 6; ++i) sum[i] += p[i];
    const FT count(static_cast<int>(points.size()));
    std::array<FT, 6> mean;
    for (int i = 0; i < 6; ++i) mean[i] = sum[i] / count;
    const Point centroid(mean.begin(), mean.end());
    const Point origin = to_point(std::array<double, 6>{}.data());

    auto hyperplane_through = kernel.construct_hyperplane_d_object();
    auto side_of = kernel.oriented_side_d_object();

    bool origin_inside = true;
    double min_offset = std::numeric_limits<double>::infinity();
    double volume = 0.0;
    std::vector<Point> facet_points;
    for (auto cell = triangulation.full_cells_begin(); cell != triangulation.full_cells_end(); ++cell) {
      if (!triangulation.is_infinite(cell)) {
        // A finite simplex of the triangulation: its volume is |det| / 6!,
        // computed in double from the (exactly representable) input points.
        Eigen::Matrix<double, 6, 6> edges;
        const Point& p0 = cell->vertex(0)->point();
        for (int j = 1; j <= 6; ++j) {
          const Point& pj = cell->vertex(j)->point();
          for (int i = 0; i < 6; ++i) edges(i, j - 1) = CGAL::to_double(pj[i]) - CGAL::to_double(p0[i]);
        }
        volume += std::abs(edges.determinant()) / 720.0;
        continue;
      }
      facet_points.clear();
      for (int j = 0; j <= 6; ++j) {
        const auto vertex = cell->vertex(j);
        if (!triangulation.is_infinite(vertex)) facet_points.push_back(vertex->point());
      }
      const auto plane =
          hyperplane_through(facet_points.begin(), facet_points.end(), centroid, CGAL::ON_NEGATIVE_SIDE);
      if (side_of(plane, origin) != CGAL::ON_NEGATIVE_SIDE) origin_inside = false;

      // plane: a . x = b with a pointing out of the hull.
      const auto& a = plane.orthogonal_vector();
      const FT b = plane.translation();
      FT norm2(0);
      std::array<double, 6> a_double;
      for (int i = 0; i < 6; ++i) {
        norm2 += a[i] * a[i];
        a_double[i] = CGAL::to_double(CGAL::exact(a[i]));
      }
      const double distance2 = CGAL::to_double(CGAL::exact(b * b / norm2));
      HullFacet facet;
      for (int i = 0; i < 6; ++i) facet.normal(i) = a_double[i];
      facet.normal.normalize();
      facet.offset = (CGAL::sign(b) == CGAL::NEGATIVE ? -1.0 : 1.0) * std::sqrt(distance2);
      min_offset = std::min(min_offset, facet.offset);
      result.facets.push_back(facet);
    }
    result.status = HullStatus::Ok;
    result.origin_strictly_inside = origin_inside && !result.facets.empty();
    result.min_offset = result.facets.empty() ? 0.0 : min_offset;
    result.volume = volume;
  } catch (const std::exception& e) {
    result = WrenchHull{};
    result.status = HullStatus::Failed;
    result.reason = std::string("wrench hull (exact): CGAL failed: ") + e.what();
  }
  return result;
}

}  // namespace inertigrasp::wrench
