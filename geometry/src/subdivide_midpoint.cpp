// Flat midpoint subdivision (simplify.hpp): the surface stays where it was.
#include <cmath>
#include <cstdint>
#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/simplify.hpp>
#include <string>
#include <unordered_map>

namespace inertigrasp::geometry {
namespace {

TriangleMesh split_once(const TriangleMesh& mesh) {
  TriangleMesh out;
  out.vertices = mesh.vertices;
  out.vertices.reserve(mesh.vertices.size() + 3 * mesh.triangles.size() / 2 + 1);
  out.triangles.reserve(4 * mesh.triangles.size());
  // One midpoint per undirected edge, so that neighbours share it.
  std::unordered_map<std::uint64_t, Index> midpoint_of;
  midpoint_of.reserve(3 * mesh.triangles.size() / 2 + 1);
  const auto midpoint = [&](Index u, Index v) {
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(u, v)) << 32) | std::max(u, v);
    const auto [it, inserted] = midpoint_of.try_emplace(key, static_cast<Index>(out.vertices.size()));
    if (inserted) out.vertices.push_back(0.5 * (mesh.vertices[u] + mesh.vertices[v]));
    return it->second;
  };
  for (const Triangle& t : mesh.triangles) {
    const Index a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
    out.triangles.push_back({t[0], a, c});
    out.triangles.push_back({a, t[1], b});
    out.triangles.push_back({c, b, t[2]});
    out.triangles.push_back({a, b, c});
  }
  return out;
}

}  // namespace

TriangleMesh subdivide_midpoint(const TriangleMesh& mesh, int iterations) {
  if (iterations < 0 || iterations > 8)
    throw InputError("subdivide_midpoint: " + std::to_string(iterations) + " iterations (accepted: 0 to 8)");
  constexpr double kMaxTriangles = 134217728.0;  // 2^27, as subdivide_loop
  if (static_cast<double>(mesh.num_triangles()) * std::pow(4.0, iterations) > kMaxTriangles)
    throw InputError("subdivide_midpoint: " + std::to_string(mesh.num_triangles()) + " triangles x 4^" +
                     std::to_string(iterations) + " exceeds 2^27 triangles");
  for (const Triangle& t : mesh.triangles)
    for (Index v : t)
      if (v >= mesh.vertices.size())
        throw InputError("subdivide_midpoint: a triangle refers to vertex " + std::to_string(v) + " of " +
                         std::to_string(mesh.vertices.size()));
  TriangleMesh result = mesh;
  for (int i = 0; i < iterations; ++i) result = split_once(result);
  return result;
}

}  // namespace inertigrasp::geometry
