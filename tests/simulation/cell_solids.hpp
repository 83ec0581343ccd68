// Closed solids made of cubic cells, for the simulation tests: the boundary
// of a set of cells (two outward triangles per exposed face) and an L of
// two arms, a non-convex solid whose convex decomposition is known (two
// boxes).
#pragma once

#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <array>
#include <cmath>
#include <map>
#include <set>

namespace inertigrasp::test {

/// The boundary of a union of unit cells (cell size h, cell (i, j, k) at
/// [i, i+1] x [j, j+1] x [k, k+1] h): two outward triangles per face
/// between a filled and an empty cell. Closed and manifold when no two
/// filled cells touch along an edge only.
inline geometry::TriangleMesh cell_surface(const std::set<std::array<int, 3>>& cells, double h) {
  geometry::TriangleMesh mesh;
  std::map<std::array<int, 3>, geometry::Index> index;
  auto vertex = [&](std::array<int, 3> p) {
    const auto [it, inserted] = index.try_emplace(p, static_cast<geometry::Index>(mesh.vertices.size()));
    if (inserted) mesh.vertices.emplace_back(h * p[0], h * p[1], h * p[2]);
    return it->second;
  };
  for (const auto& c : cells)
    for (int axis = 0; axis < 3; ++axis)
      for (const int side : {0, 1}) {
        std::array<int, 3> neighbour = c;
        neighbour[static_cast<std::size_t>(axis)] += side ? 1 : -1;
        if (cells.count(neighbour)) continue;
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        std::array<std::array<int, 3>, 4> q;
        for (int k = 0; k < 4; ++k) {
          q[static_cast<std::size_t>(k)] = c;
          q[static_cast<std::size_t>(k)][static_cast<std::size_t>(axis)] += side;
        }
        q[1][static_cast<std::size_t>(u)] += 1;
        q[2][static_cast<std::size_t>(u)] += 1;
        q[2][static_cast<std::size_t>(v)] += 1;
        q[3][static_cast<std::size_t>(v)] += 1;
        // (u, v) counter-clockwise seen from +axis; reversed on the - side.
        const geometry::Index a = vertex(q[0]), b = vertex(q[1]), cc = vertex(q[2]), d = vertex(q[3]);
        if (side) {
          mesh.triangles.push_back({a, b, cc});
          mesh.triangles.push_back({a, cc, d});
        } else {
          mesh.triangles.push_back({a, cc, b});
          mesh.triangles.push_back({a, d, cc});
        }
      }
  return mesh;
}

/// An L of two 6 x 2 x 2 cm arms sharing a corner, in cells of `h` (5 mm
/// or 1 cm: the finer, the more triangles HACD has to cluster).
inline geometry::TriangleMesh l_shape(double h) {
  std::set<std::array<int, 3>> cells;
  const int n = static_cast<int>(std::lround(0.02 / h));
  for (int i = 0; i < 3 * n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        cells.insert({i, j, k});
        cells.insert({j, i, k});
      }
  return cell_surface(cells, h);
}

}  // namespace inertigrasp::test
