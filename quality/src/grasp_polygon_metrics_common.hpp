// Shared by grasp_polygon_area.cpp and grasp_polygon_shape.cpp. Internal.
#pragma once

#include "metric_support.hpp"

#include <inertigrasp/quality/grasp_polygon.hpp>

#include <optional>
#include <vector>

namespace inertigrasp::quality::detail {

/// The contacts' grasp polygon, or nothing with DegenerateInput set.
inline std::optional<GraspPolygon> polygon_or_status(std::span<const wrench::Contact> contacts,
                                                     QualityResult& result) {
  if (!contacts_usable(contacts, result)) return std::nullopt;
  std::vector<Eigen::Vector3d> points;
  points.reserve(contacts.size());
  for (const auto& c : contacts) points.push_back(c.position);
  GraspPolygon polygon = grasp_polygon(points);
  if (!polygon.valid) {
    set_status(result, QualityStatus::DegenerateInput, polygon.reason);
    return std::nullopt;
  }
  return polygon;
}

inline QualityCapabilities polygon_capabilities(std::string_view summary) {
  QualityCapabilities caps;
  caps.min_contacts = 3;
  caps.uses_wrench_conventions = false;
  caps.summary = summary;
  return caps;
}

}  // namespace inertigrasp::quality::detail
