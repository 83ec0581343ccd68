#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/triangle_mesh.hpp>

#include <gtest/gtest.h>

#include <limits>

namespace inertigrasp::geometry {
namespace {

TriangleMesh right_triangle() {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {9, 9, 9}};  // vertex 3 unreferenced
  mesh.triangles = {{0, 1, 2}};
  return mesh;
}

TEST(TriangleMesh, AreaNormalAndBoxIgnoreUnreferencedVertices) {
  const TriangleMesh mesh = right_triangle();
  EXPECT_DOUBLE_EQ(surface_area(mesh), 3.0);
  EXPECT_TRUE(unit_normal(mesh, 0).isApprox(Eigen::Vector3d(0, 0, 1)));
  const Box3 box = bounding_box(mesh);
  EXPECT_TRUE(box.min.isApprox(Eigen::Vector3d(0, 0, 0)));
  EXPECT_TRUE(box.max.isApprox(Eigen::Vector3d(2, 3, 0)));
}

TEST(TriangleMesh, DegenerateTriangleHasZeroNormal) {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  mesh.triangles = {{0, 1, 2}};
  EXPECT_EQ(unit_normal(mesh, 0), Eigen::Vector3d::Zero());
}

TEST(TriangleMesh, ValidateRejectsBadIndicesAndNaN) {
  TriangleMesh mesh = right_triangle();
  EXPECT_NO_THROW(validate(mesh, "t"));
  mesh.triangles.push_back({0, 1, 7});
  EXPECT_THROW(validate(mesh, "t"), InputError);
  mesh = right_triangle();
  mesh.vertices[1].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(all_finite(mesh));
  EXPECT_THROW(validate(mesh, "t"), InputError);
}

}  // namespace
}  // namespace inertigrasp::geometry
