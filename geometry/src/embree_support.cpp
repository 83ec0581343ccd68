#include "embree_support.hpp"

#include <stdexcept>

namespace inertigrasp::geometry::detail {

RTCDevice shared_embree_device() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    if (d == nullptr) throw std::runtime_error("Embree: rtcNewDevice failed (unsupported CPU?)");
    return d;
  }();
  return device;
}

}  // namespace inertigrasp::geometry::detail
