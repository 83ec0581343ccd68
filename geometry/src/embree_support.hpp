// What the Embree-backed queries (the ray scene and the feature-edge index)
// share: one process-wide device, the Morton order of triangles, and
// double -> float conversions rounded outwards (float_rounding.hpp), so
// that a float box or radius never shrinks a double one.
#pragma once

#include "float_rounding.hpp"

#include <inertigrasp/core/triangle_mesh.hpp>

#include <embree3/rtcore.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace inertigrasp::geometry::detail {

/// The process's Embree device, created on first use and never released:
/// a device owns Embree's thread pool, far too costly per scene.
RTCDevice shared_embree_device();

/// Throws std::runtime_error naming Embree's last error and the step.
[[noreturn]] void throw_embree(RTCDevice device, const char* during);

/// The triangles sorted by the Morton code of their centroid on a 2^21 grid
/// over `box` (ties by index: the order is deterministic).
std::vector<std::uint32_t> morton_order(const TriangleMesh& m, const Box3& box);

/// A committed robust (watertight) scene of one triangle geometry on the
/// shared device whose primitive k is mesh triangle order[k], vertices
/// rounded to float. The caller releases it.
RTCScene new_triangle_scene(const TriangleMesh& m, std::span<const std::uint32_t> order, RTCBuildQuality quality);

}  // namespace inertigrasp::geometry::detail
