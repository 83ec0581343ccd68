// The ObjectContext of a GraspObject: what object-aware metrics
// (tws-ellipsoid, stability-border, size-normalised lengths) need, built once
// per object and set of wrench conventions and then shared read-only.
#pragma once

#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

namespace inertigrasp::quality {

/// Mesh, mass properties, the distance to the nearest feature edge or facet-
/// region border (seed paper, section V.B), the bounding-box diagonal as the
/// size, and the object-wrench-space moment for `conventions` (rho and the
/// centre of mass must be the ones the metrics will use). The object must
/// outlive the context. Throws InputError when the object has no mass
/// properties.
[[nodiscard]] ObjectContext make_object_context(const geometry::GraspObject& object,
                                                const wrench::WrenchConventions& conventions);

}  // namespace inertigrasp::quality
