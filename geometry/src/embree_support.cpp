#include "embree_support.hpp"

#include "morton.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace inertigrasp::geometry::detail {

void throw_embree(RTCDevice device, const char* during) {
  const RTCError code = rtcGetDeviceError(device);
  throw std::runtime_error(std::string("Embree error ") + std::to_string(static_cast<int>(code)) + " during " +
                           during);
}

std::vector<std::uint32_t> morton_order(const TriangleMesh& m, const Box3& box) {
  return morton_sort(m.triangles.size(), box,
                     [&](std::size_t f) { return Eigen::Vector3d((m.corner(f, 0) + m.corner(f, 1) + m.corner(f, 2)) / 3.0); });
}

RTCScene new_triangle_scene(const TriangleMesh& m, std::span<const std::uint32_t> order, RTCBuildQuality quality) {
  RTCDevice device = shared_embree_device();
  RTCScene scene = rtcNewScene(device);
  if (scene == nullptr) throw_embree(device, "rtcNewScene");
  // ROBUST: watertight traversal, no float shortcuts that drop hits on edges.
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene, quality);
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  if (geom == nullptr) {
    rtcReleaseScene(scene);
    throw_embree(device, "rtcNewGeometry");
  }
  // Embree reads vertex buffers with 16-byte loads: one padding float.
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), m.vertices.size() + 1));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), order.size()));
  if (vertices == nullptr || indices == nullptr) {
    rtcReleaseGeometry(geom);
    rtcReleaseScene(scene);
    throw_embree(device, "rtcSetNewGeometryBuffer");
  }
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vertices[3 * i + static_cast<std::size_t>(k)] = static_cast<float>(m.vertices[i][k]);
  for (int k = 0; k < 3; ++k) vertices[3 * m.vertices.size() + static_cast<std::size_t>(k)] = 0.0f;
  for (std::size_t k = 0; k < order.size(); ++k)
    for (std::size_t i = 0; i < 3; ++i) indices[3 * k + i] = m.triangles[order[k]][i];
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE) {
    rtcReleaseScene(scene);
    throw_embree(device, "building a triangle scene");
  }
  return scene;
}

RTCDevice shared_embree_device() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    if (d == nullptr) throw std::runtime_error("Embree: rtcNewDevice failed (unsupported CPU?)");
    return d;
  }();
  return device;
}

}  // namespace inertigrasp::geometry::detail
