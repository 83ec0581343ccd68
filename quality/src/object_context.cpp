#include <inertigrasp/quality/object_context.hpp>
#include <inertigrasp/quality/tws_ellipsoid.hpp>

#include <algorithm>

namespace inertigrasp::quality {

ObjectContext make_object_context(const geometry::GraspObject& object, const wrench::WrenchConventions& conventions) {
  const geometry::MassProperties& mass = object.mass();
  ObjectContext context;
  context.mesh = &object.mesh();
  context.center_of_mass = mass.center_of_mass;
  context.mass = mass.mass;
  context.inertia = mass.inertia;
  context.size = object.bounds().diagonal();
  const geometry::SurfaceFeatures* features = &object.features();
  const geometry::RayScene* rays = &object.rays();
  // A contact is as unstable as the nearest place where the surface turns: a
  // sharp or boundary edge, or the border of the planar facet region it lies
  // on (only that region's: across a thin part another region's border may
  // be nearer in space without mattering).
  context.distance_to_feature = [features, rays](const Eigen::Vector3d& p) {
    const std::uint32_t region = features->region_of(rays->closest_point(p).triangle);
    return std::min(features->distance_to_feature_edge(p), features->distance_to_region_border(p, region));
  };
  context.ows_second_moment =
      object_wrench_second_moment(object.mesh(), conventions.reference_point, conventions.rho.value);
  return context;
}

}  // namespace inertigrasp::quality
