// Contact-geometry metrics: cm-distance, grasp-polygon-area and -shape (Roa &
// Suarez 2015, docs/algorithms.md section 7), stability-border (seed paper V.B).
#include "quality_test_objects.hpp"

#include <inertigrasp/quality/grasp_polygon.hpp>
#include <inertigrasp/quality/quality_metric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace inertigrasp::quality {
namespace {

std::vector<wrench::Contact> contacts_at(const std::vector<Eigen::Vector3d>& points) {
  std::vector<wrench::Contact> contacts;
  for (const auto& p : points) contacts.push_back({p, Eigen::Vector3d(0, 0, -1), 0.5, wrench::ContactModel::HardFinger, 0});
  return contacts;
}

TEST(CmDistance, ZeroForTheEquatorGraspAndTheDistanceOtherwise) {
  QualityOptions options;
  EXPECT_NEAR(evaluate_quality("cm-distance", test::equator_grasp(), options).value, 0.0, 1e-15);
  options.conventions.reference_point = {0.3, -0.4, 0.0};
  const QualityResult raw = evaluate_quality("cm-distance", test::equator_grasp(), options);
  EXPECT_NEAR(raw.value, 0.5, 1e-15);
  EXPECT_EQ(raw.direction, Direction::LowerIsBetter);
  ObjectContext object;
  object.size = 2.0;
  options.object = &object;
  const QualityResult normalised = evaluate_quality("cm-distance", test::equator_grasp(), options);
  EXPECT_NEAR(normalised.value, 0.25, 1e-15);
  EXPECT_EQ(normalised.units, "fraction of object size");
}

TEST(GraspPolygon, EquatorTriangleIsRegular) {
  const QualityResult area = evaluate_quality("grasp-polygon-area", test::equator_grasp(), {});
  const QualityResult shape = evaluate_quality("grasp-polygon-shape", test::equator_grasp(), {});
  EXPECT_NEAR(area.value, 3.0 * std::sqrt(3.0) / 4.0, 1e-14);
  EXPECT_NEAR(shape.value, 0.0, 1e-12);
  EXPECT_EQ(shape.direction, Direction::LowerIsBetter);
}

TEST(GraspPolygon, RightIsoscelesTriangle) {
  // Angles 90, 45, 45: sum |theta - 60| = 30 + 15 + 15 = 60, theta_max = 120 + 120.
  const auto contacts = contacts_at({{0, 0, 1}, {2, 0, 1}, {0, 2, 1}});
  EXPECT_NEAR(evaluate_quality("grasp-polygon-area", contacts, {}).value, 2.0, 1e-14);
  EXPECT_NEAR(evaluate_quality("grasp-polygon-shape", contacts, {}).value, 0.25, 1e-12);
  const std::vector<Eigen::Vector3d> points{{0, 0, 1}, {2, 0, 1}, {0, 2, 1}};
  const GraspPolygon polygon = grasp_polygon(points);
  ASSERT_TRUE(polygon.valid);
  std::vector<double> angles = polygon.interior_angles_degrees;
  std::sort(angles.begin(), angles.end());
  EXPECT_NEAR(angles[0], 45.0, 1e-12);
  EXPECT_NEAR(angles[1], 45.0, 1e-12);
  EXPECT_NEAR(angles[2], 90.0, 1e-12);
}

TEST(GraspPolygon, ShuffledTiltedRectangleKeepsAreaAndShape) {
  // A 2 x 1 rectangle in a tilted plane, corners given out of order: the
  // angle order about the centroid recovers it; all angles 90 = theta_bar.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -1, 2).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(5, -3, 2);
  std::vector<Eigen::Vector3d> corners{{0, 0, 0}, {2, 1, 0}, {2, 0, 0}, {0, 1, 0}};
  for (auto& c : corners) c = R * c + t;
  const auto contacts = contacts_at(corners);
  EXPECT_NEAR(evaluate_quality("grasp-polygon-area", contacts, {}).value, 2.0, 1e-12);
  EXPECT_NEAR(evaluate_quality("grasp-polygon-shape", contacts, {}).value, 0.0, 1e-12);
  EXPECT_LT(grasp_polygon(corners).planarity, 1e-12);
}

TEST(GraspPolygon, RegularPentagonAndAKiteInBetween) {
  std::vector<Eigen::Vector3d> pentagon;
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * std::numbers::pi * k / 5;
    pentagon.emplace_back(std::cos(a), std::sin(a), 0);
  }
  EXPECT_NEAR(evaluate_quality("grasp-polygon-shape", contacts_at(pentagon), {}).value, 0.0, 1e-12);
  // Kite (0,1), (-1,0), (0,-2), (1,0): angles 90, atan-based; check against
  // the formula on angles computed here independently.
  const std::vector<Eigen::Vector3d> kite{{0, 1, 0}, {-1, 0, 0}, {0, -2, 0}, {1, 0, 0}};
  const double top = 90.0, bottom = 2 * std::atan(0.5) * 180 / std::numbers::pi;
  const double side = (360.0 - top - bottom) / 2;
  const double expected = (std::abs(top - 90) + std::abs(bottom - 90) + 2 * std::abs(side - 90)) / (2 * 90 + 2 * 90);
  EXPECT_NEAR(evaluate_quality("grasp-polygon-shape", contacts_at(kite), {}).value, expected, 1e-12);
  EXPECT_NEAR(evaluate_quality("grasp-polygon-area", contacts_at(kite), {}).value, 3.0, 1e-12);
}

TEST(GraspPolygon, CollinearAndCoincidentContactsAreDegenerate) {
  for (const auto& points : std::vector<std::vector<Eigen::Vector3d>>{
           {{0, 0, 0}, {1, 1, 1}, {3, 3, 3}}, {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}}}) {
    const QualityResult area = evaluate_quality("grasp-polygon-area", contacts_at(points), {});
    const QualityResult shape = evaluate_quality("grasp-polygon-shape", contacts_at(points), {});
    EXPECT_EQ(area.status, QualityStatus::DegenerateInput);
    EXPECT_EQ(area.value, 0.0);
    EXPECT_EQ(shape.status, QualityStatus::DegenerateInput);
    EXPECT_TRUE(std::isnan(shape.value));
    EXPECT_FALSE(shape.reason.empty());
  }
}

TEST(GraspPolygon, NonCoplanarContactsReportPlanarity) {
  const std::vector<Eigen::Vector3d> points{{1, 0, 0.1}, {0, 1, -0.1}, {-1, 0, 0.1}, {0, -1, -0.1}};
  const GraspPolygon polygon = grasp_polygon(points);
  ASSERT_TRUE(polygon.valid);
  EXPECT_NEAR(polygon.planarity, 0.1, 1e-12);
  EXPECT_NEAR(polygon.area, 2.0, 1e-12);  // the unit diamond, projected on z = 0
}

TEST(StabilityBorder, MinimumDistanceOverContactsNormalisedBySize) {
  ObjectContext object;
  // Feature: the plane y = 0 (e.g. an edge of a box seen edge-on).
  object.distance_to_feature = [](const Eigen::Vector3d& p) { return std::abs(p.y()); };
  QualityOptions options;
  options.object = &object;
  const auto contacts = test::equator_grasp();  // |y| = 0, sqrt(3)/2, sqrt(3)/2
  EXPECT_NEAR(evaluate_quality("stability-border", contacts, options).value, 0.0, 1e-15);
  auto moved = contacts;
  moved[0].position = {0.8, 0.6, 0};
  const QualityResult raw = evaluate_quality("stability-border", moved, options);
  EXPECT_NEAR(raw.value, 0.6, 1e-15);
  EXPECT_EQ(raw.direction, Direction::HigherIsBetter);
  object.size = 3.0;
  const QualityResult normalised = evaluate_quality("stability-border", moved, options);
  EXPECT_NEAR(normalised.value, 0.2, 1e-15);
  EXPECT_EQ(normalised.units, "fraction of object size");
}

TEST(StabilityBorder, NeedsTheCallbackAndDistrustsBadDistances) {
  QualityOptions options;
  EXPECT_EQ(evaluate_quality("stability-border", test::equator_grasp(), options).status,
            QualityStatus::NotApplicable);
  ObjectContext object;
  options.object = &object;
  EXPECT_EQ(evaluate_quality("stability-border", test::equator_grasp(), options).status,
            QualityStatus::NotApplicable);
  object.distance_to_feature = [](const Eigen::Vector3d& p) { return p.x(); };  // negative for two contacts
  const QualityResult r = evaluate_quality("stability-border", test::equator_grasp(), options);
  EXPECT_EQ(r.status, QualityStatus::Failed);
  EXPECT_NE(r.reason.find("contact 1"), std::string::npos) << r.reason;
  object.distance_to_feature = [](const Eigen::Vector3d&) -> double { throw std::runtime_error("no BVH"); };
  const QualityResult thrown = evaluate_quality("stability-border", test::equator_grasp(), options);
  EXPECT_EQ(thrown.status, QualityStatus::Failed);
  EXPECT_NE(thrown.reason.find("no BVH"), std::string::npos);
}

}  // namespace
}  // namespace inertigrasp::quality
