// The object of a configuration, ready to plan on: the mesh file read,
// scaled, repaired (geometry/grasp_object.hpp), then decimated to about
// decimate_to triangles (CGAL edge collapse) and subdivided `subdivide`
// Loop or flat midpoint steps (geometry/simplify.hpp), and analysed again.
// Every step is part of preprocessing_seconds.
#pragma once

#include "config.hpp"

#include <inertigrasp/geometry/grasp_object.hpp>

#include <memory>
#include <optional>
#include <string>

namespace inertigrasp::bench {

struct PreparedObject {
  std::shared_ptr<const geometry::GraspObject> object;  ///< null when skipped
  std::optional<std::string> skip_reason;               ///< set when the object cannot be used
  std::size_t facets = 0;
  double preprocessing_seconds = 0.0;
};

/// Never throws for a missing or unusable file: that is a skip reason.
[[nodiscard]] PreparedObject prepare_object(const ObjectSpec& spec);

}  // namespace inertigrasp::bench
