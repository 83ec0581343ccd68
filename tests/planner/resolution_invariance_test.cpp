// The same surface at two resolutions gives the same plan: a real mesh and
// its flat midpoint subdivision (each triangle split into 16 in place,
// geometry/simplify.hpp) are the same object, so the planner must pick the
// same candidates with the same rejections and nearly the same scores; the
// differences left are the rounding of the midpoints and of the mass
// properties summed over 16 times the triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <inertigrasp/geometry/grasp_object.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/simplify.hpp>
#include <inertigrasp/planner/plan.hpp>

#include "shared_meshes.hpp"

namespace inertigrasp::planner {
namespace {

TEST(ResolutionInvariance, SubdividedSurfaceGivesTheSamePlan) {
  INERTIGRASP_SHARED_MESH_OR_SKIP(path, "bunny_decimated.off");
  const geometry::TriangleMesh coarse = geometry::import_mesh(path);
  const geometry::TriangleMesh fine = geometry::subdivide_midpoint(coarse, 2);
  geometry::GraspObjectOptions object_options;
  object_options.longest_side = 0.12;
  const GripperDescription gripper = builtin_gripper("two-finger-three-contact");
  PlanOptions options;
  options.threads = 1;
  options.max_grasps = 20;
  const PlanResult a =
      Planner(geometry::GraspObject::from_mesh(coarse, object_options, "bunny"), gripper, Environment{}).plan(options);
  const PlanResult b =
      Planner(geometry::GraspObject::from_mesh(fine, object_options, "bunny x16"), gripper, Environment{})
          .plan(options);
  EXPECT_EQ(a.stats.candidates, b.stats.candidates);
  EXPECT_EQ(a.stats.force_closure_grasps, b.stats.force_closure_grasps);
  EXPECT_EQ(a.stats.rejected_reachability, b.stats.rejected_reachability);
  EXPECT_EQ(a.stats.rejected_collision, b.stats.rejected_collision);
  EXPECT_EQ(a.stats.rejected_closure, b.stats.rejected_closure);
  EXPECT_EQ(a.stats.generation_failures, b.stats.generation_failures);
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  ASSERT_GT(a.grasps.size(), 5u);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_EQ(a.grasps[i].candidate, b.grasps[i].candidate) << i;
    worst = std::max(worst, std::abs(a.grasps[i].score - b.grasps[i].score) / std::abs(a.grasps[i].score));
  }
  EXPECT_LT(worst, 1e-9);
  std::printf("worst relative score difference x1 vs x16: %.3g\n", worst);
}

}  // namespace
}  // namespace inertigrasp::planner
