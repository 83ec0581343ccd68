// Self-collision against an independent check that uses no FCL: each shape's
// surface sampled at spacing h, and points tested for inside-ness in the
// other shape (spheres, cylinders and boxes have exact point tests).
//   - some sample of one shape lies inside the other by more than 1e-6:
//     the solids intersect, so the library must report the pair;
//   - the library reports the pair: the solids intersect, so some sample
//     lies within h of the other shape (a boundary point of one in the other
//     has a sample within h, and if one holds the other all its samples are
//     inside).
// Also: the allowed-collision matrix (adjacency through fixed joints,
// always-colliding pairs found by sampling, user pairs).
#include "robot_test_support.hpp"

#include <inertigrasp/robot/builtin_robots.hpp>
#include <inertigrasp/robot/collision_shapes.hpp>
#include <inertigrasp/robot/configuration_check.hpp>
#include <inertigrasp/robot/kinematics.hpp>
#include <inertigrasp/robot/self_collision.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>
#include <numbers>
#include <random>

namespace inertigrasp::robot {
namespace {

constexpr double kSpacing = 0.008;
constexpr double pi = std::numbers::pi;

// Surface samples of a shape in its own frame, no two neighbours farther
// apart than kSpacing.
std::vector<Eigen::Vector3d> surface_samples(const CollisionShape& shape) {
  std::vector<Eigen::Vector3d> points;
  const auto count = [](double length) { return std::max(2, static_cast<int>(std::ceil(length / kSpacing)) + 1); };
  switch (shape.kind) {
    case CollisionShape::Kind::Sphere: {
      const int rings = count(pi * shape.radius);
      for (int i = 0; i < rings; ++i) {
        const double polar = pi * i / (rings - 1);
        const int around = count(2 * pi * shape.radius * std::sin(polar));
        for (int j = 0; j < around; ++j) {
          const double azimuth = 2 * pi * j / around;
          points.emplace_back(shape.radius * std::sin(polar) * std::cos(azimuth),
                              shape.radius * std::sin(polar) * std::sin(azimuth), shape.radius * std::cos(polar));
        }
      }
      break;
    }
    case CollisionShape::Kind::Cylinder: {
      const double r = shape.radius;
      const double half = 0.5 * shape.length;
      const int around = count(2 * pi * r);
      const int along = count(shape.length);
      for (int k = 0; k < along; ++k)
        for (int j = 0; j < around; ++j)
          points.emplace_back(r * std::cos(2 * pi * j / around), r * std::sin(2 * pi * j / around),
                              -half + shape.length * k / (along - 1));
      const int radial = count(r);
      for (int i = 0; i < radial; ++i) {
        const double rho = r * i / (radial - 1);
        const int n = std::max(1, count(2 * pi * rho));
        for (int j = 0; j < n; ++j)
          for (const double z : {-half, half}) points.emplace_back(rho * std::cos(2 * pi * j / n), rho * std::sin(2 * pi * j / n), z);
      }
      break;
    }
    case CollisionShape::Kind::Box: {
      const Eigen::Vector3d h = 0.5 * shape.size;
      for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const int nu = count(shape.size[u]), nv = count(shape.size[v]);
        for (int i = 0; i < nu; ++i)
          for (int j = 0; j < nv; ++j)
            for (const double side : {-1.0, 1.0}) {
              Eigen::Vector3d p;
              p[axis] = side * h[axis];
              p[u] = -h[u] + shape.size[u] * i / (nu - 1);
              p[v] = -h[v] + shape.size[v] * j / (nv - 1);
              points.push_back(p);
            }
      }
      break;
    }
    case CollisionShape::Kind::Mesh: ADD_FAILURE() << "no mesh shapes here"; break;
  }
  return points;
}

// Distance from p (shape frame) to the solid: 0 inside; `depth` is how far
// inside (0 outside).
struct Where {
  double outside = 0.0;
  double depth = 0.0;
};

Where where(const CollisionShape& shape, const Eigen::Vector3d& p) {
  switch (shape.kind) {
    case CollisionShape::Kind::Sphere: {
      const double d = p.norm() - shape.radius;
      return {std::max(d, 0.0), std::max(-d, 0.0)};
    }
    case CollisionShape::Kind::Cylinder: {
      const double radial = std::hypot(p.x(), p.y()) - shape.radius;
      const double axial = std::abs(p.z()) - 0.5 * shape.length;
      return {std::hypot(std::max(radial, 0.0), std::max(axial, 0.0)), std::max(-std::max(radial, axial), 0.0)};
    }
    case CollisionShape::Kind::Box: {
      const Eigen::Vector3d d = p.cwiseAbs() - 0.5 * shape.size;
      return {d.cwiseMax(0.0).norm(), std::max(-d.maxCoeff(), 0.0)};
    }
    case CollisionShape::Kind::Mesh: break;
  }
  return {};
}

struct Verdict {
  bool deep = false;  // some sample inside the other by > 1e-6
  bool near = false;  // some sample within kSpacing of the other
};

Verdict oracle(const CollisionShape& a, const Eigen::Isometry3d& X_a, const CollisionShape& b, const Eigen::Isometry3d& X_b) {
  Verdict verdict;
  const auto probe = [&](const CollisionShape& from, const Eigen::Isometry3d& X_from, const CollisionShape& into,
                         const Eigen::Isometry3d& X_into) {
    const Eigen::Isometry3d X_into_from = X_into.inverse() * X_from;
    // Samples depend on the kind and sizes only: computed once per shape.
    using Key = std::tuple<int, double, double, double, double, double>;
    static std::map<Key, std::vector<Eigen::Vector3d>> cache;
    const Key key{static_cast<int>(from.kind), from.radius, from.length, from.size.x(), from.size.y(), from.size.z()};
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(key, surface_samples(from)).first;
    for (const Eigen::Vector3d& s : it->second) {
      const Where w = where(into, X_into_from * s);
      if (w.depth > 1e-6) verdict.deep = true;
      if (w.outside <= kSpacing) verdict.near = true;
      if (verdict.deep) return;
    }
  };
  probe(a, X_a, b, X_b);
  if (!verdict.deep) probe(b, X_b, a, X_a);
  return verdict;
}

Verdict oracle_links(const RobotModel& model, const std::vector<PosedShape>& posed, int link_a, int link_b) {
  Verdict verdict;
  for (const PosedShape& pa : posed) {
    if (pa.link != link_a) continue;
    for (const PosedShape& pb : posed) {
      if (pb.link != link_b) continue;
      const Verdict v = oracle(shape_of(model, pa), pa.X_BS, shape_of(model, pb), pb.X_BS);
      verdict.deep = verdict.deep || v.deep;
      verdict.near = verdict.near || v.near;
    }
  }
  return verdict;
}

TEST(SelfCollision, AgreesWithSurfaceSamplingOnBuiltins) {
  for (const std::string& name : builtin_robot_names()) {
    const RobotModel model = builtin_robot(name);
    std::mt19937_64 random(5);
    KinematicsData data(model);
    int colliding_configurations = 0;
    int reported_pairs = 0;
    std::map<std::string, int> per_pair;
    for (int s = 0; s < 150; ++s) {
      // Half uniform, half folded back so that the flange is within 0.4 m
      // of the base's origin (where links meet the base).
      Eigen::VectorXd q = test::random_configuration(model, random);
      for (int tries = 0; s % 2 == 1 && tries < 5000 && tool_pose(model, q).translation().norm() > 0.4; ++tries)
        q = test::random_configuration(model, random);
      forward_kinematics(model, q, data);
      const SelfCollisionResult result = check_self_collision(model, data, /*first_hit_only=*/false);
      std::vector<PosedShape> posed;
      posed_collision_shapes(model, data, posed);
      for (const LinkPair& pair : checked_link_pairs(model)) {
        const bool reported = std::find(result.pairs.begin(), result.pairs.end(), pair) != result.pairs.end();
        const Verdict verdict = oracle_links(model, posed, pair.link_a, pair.link_b);
        if (verdict.deep) {
          EXPECT_TRUE(reported) << name << " sample " << s << ": missed " << result.describe(model);
        }
        if (reported) {
          EXPECT_TRUE(verdict.near) << name << " sample " << s << ": spurious";
        }
        reported_pairs += reported;
        if (reported)
          ++per_pair[model.links()[static_cast<std::size_t>(pair.link_a)].name + " - " +
                     model.links()[static_cast<std::size_t>(pair.link_b)].name];
      }
      colliding_configurations += !result.collision_free();
      // The first-hit answer agrees with the full list.
      EXPECT_EQ(check_self_collision(model, data).collision_free(), result.collision_free());
    }
    std::printf("%s: %d of 150 sampled configurations in self-collision, %d pairs\n", name.c_str(), colliding_configurations,
                reported_pairs);
    for (const auto& [pair, count] : per_pair) std::printf("  %s: %d\n", pair.c_str(), count);
    EXPECT_GT(colliding_configurations, 0) << name << ": the sample tests nothing";
  }
}

// Two capsule-like links folding onto each other, with boxes and spheres:
// checks the cases around the threshold of contact.
TEST(SelfCollision, AgreesWithSurfaceSamplingNearContact) {
  const std::string urdf = R"(<robot name="fold">
  <link name="base"><collision><origin xyz="0 0 0.1"/><geometry><box size="0.2 0.15 0.2"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.2"/>
    <axis xyz="0 1 0"/><limit lower="-1.6" upper="1.6" effort="1" velocity="1"/></joint>
  <link name="l1"><collision><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.03" length="0.2"/></geometry></collision></link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.3"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="l2"><collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.03" length="0.1"/></geometry></collision>
    <collision><origin xyz="0 0 0.22"/><geometry><sphere radius="0.05"/></geometry></collision></link>
</robot>)";
  const RobotModel model = parse_robot_urdf(urdf, "fold.urdf", test::fast_load());
  KinematicsData data(model);
  int reported = 0;
  for (double q1 = -1.6; q1 <= 1.6; q1 += 0.4)
    for (double q2 = -3.0; q2 <= 3.0; q2 += 0.05) {
      const Eigen::Vector2d q(q1, q2);
      forward_kinematics(model, q, data);
      const SelfCollisionResult result = check_self_collision(model, data, false);
      std::vector<PosedShape> posed;
      posed_collision_shapes(model, data, posed);
      for (const LinkPair& pair : checked_link_pairs(model)) {
        const bool hit = std::find(result.pairs.begin(), result.pairs.end(), pair) != result.pairs.end();
        const Verdict verdict = oracle_links(model, posed, pair.link_a, pair.link_b);
        if (verdict.deep) {
          EXPECT_TRUE(hit) << q.transpose();
        }
        if (hit) {
          EXPECT_TRUE(verdict.near) << q.transpose();
        }
        reported += hit;
      }
    }
  EXPECT_GT(reported, 10);
}

TEST(SelfCollision, AllowedCollisionMatrix) {
  // base -fixed- plate -j1- arm -j2- hand, with a ball on the base and one on
  // the hand that overlap whatever the joints do, and a user pair.
  const std::string urdf = R"(<robot name="acm">
  <link name="base"><collision><geometry><sphere radius="0.5"/></geometry></collision></link>
  <joint name="mount" type="fixed"><parent link="base"/><child link="plate"/><origin xyz="0 0 0.1"/></joint>
  <link name="plate"><collision><geometry><box size="0.3 0.3 0.02"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="plate"/><child link="arm"/><origin xyz="0 0 0.05"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="arm"><collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.02" length="0.3"/></geometry></collision></link>
  <joint name="j2" type="revolute"><parent link="arm"/><child link="hand"/><origin xyz="0 0 0.4"/>
    <axis xyz="0 1 0"/><limit lower="-0.5" upper="0.5" effort="1" velocity="1"/></joint>
  <link name="hand"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
</robot>)";
  RobotLoadOptions options;
  options.acm_samples = 200;
  const RobotModel model = parse_robot_urdf(urdf, "acm.urdf", options);
  const auto link = [&](const char* name) { return *model.find_link(name); };
  const AllowedCollisionMatrix& acm = model.allowed_collisions();
  EXPECT_EQ(acm.reason(link("base"), link("plate")), AllowedReason::Rigid);
  EXPECT_EQ(acm.reason(link("base"), link("arm")), AllowedReason::Adjacent);  // through the fixed mount
  EXPECT_EQ(acm.reason(link("plate"), link("arm")), AllowedReason::Adjacent);
  EXPECT_EQ(acm.reason(link("arm"), link("hand")), AllowedReason::Adjacent);
  // The hand's ball is 0.55 m above the base's centre, which has radius 0.5:
  // they overlap for every |j2| <= 0.5.
  EXPECT_EQ(acm.reason(link("base"), link("hand")), AllowedReason::AlwaysInCollision);
  EXPECT_EQ(acm.reason(link("plate"), link("hand")), AllowedReason::NotAllowed);
  EXPECT_TRUE(checked_link_pairs(model) == (std::vector<LinkPair>{{link("plate"), link("hand")}}));

  options.allowed_link_pairs = {{"hand", "plate"}};
  const RobotModel with_user = parse_robot_urdf(urdf, "acm.urdf", options);
  EXPECT_EQ(with_user.allowed_collisions().reason(link("plate"), link("hand")), AllowedReason::User);
  EXPECT_TRUE(checked_link_pairs(with_user).empty());

  options.acm_samples = 0;
  const RobotModel unsampled = parse_robot_urdf(urdf, "acm.urdf", options);
  EXPECT_EQ(unsampled.allowed_collisions().reason(link("base"), link("hand")), AllowedReason::NotAllowed);
  EXPECT_FALSE(self_collision_free(unsampled, Eigen::Vector2d::Zero()));
  EXPECT_EQ(describe_configuration(unsampled, Eigen::Vector2d::Zero(), {}), "hand hits base");
}

// The built-ins' matrices hold only adjacent and rigid pairs (docs/robot.md):
// no pair is in collision everywhere, so every other pair is checked.
TEST(SelfCollision, BuiltinMatricesAreStructural) {
  for (const std::string& name : builtin_robot_names()) {
    const RobotModel model = builtin_robot(name);
    for (const AllowedPair& pair : model.allowed_collisions().allowed_pairs())
      EXPECT_TRUE(pair.reason == AllowedReason::Adjacent || pair.reason == AllowedReason::Rigid) << name;
  }
  EXPECT_EQ(checked_link_pairs(builtin_robot("pa10")).size(), 11u);
  EXPECT_EQ(checked_link_pairs(builtin_robot("pa10-7")).size(), 16u);
  EXPECT_EQ(checked_link_pairs(builtin_robot("panda")).size(), 21u);
}

}  // namespace
}  // namespace inertigrasp::robot
