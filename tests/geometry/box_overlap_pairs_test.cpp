// The broad phase of the self-intersection count (geometry/src/box_overlap_pairs.hpp)
// against the loop over all pairs: the same set of overlapping pairs, each
// reported once, on random boxes that overlap, touch (closed boxes: a shared
// face, edge or corner counts), coincide or have zero extent, at sizes around
// the leaf size and far from the origin (where the float node bounds round).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "../../geometry/src/box_overlap_pairs.hpp"

namespace inertigrasp::geometry {
namespace {

using Pair = std::pair<std::uint32_t, std::uint32_t>;

bool overlap(const Box3& a, const Box3& b) {
  for (int k = 0; k < 3; ++k)
    if (a.min[k] > b.max[k] || b.min[k] > a.max[k]) return false;
  return true;
}

std::vector<Pair> brute_force(const std::vector<Box3>& boxes) {
  std::vector<Pair> pairs;
  for (std::uint32_t i = 0; i < boxes.size(); ++i)
    for (std::uint32_t j = i + 1; j < boxes.size(); ++j)
      if (overlap(boxes[i], boxes[j])) pairs.emplace_back(i, j);
  return pairs;
}

/// The pairs the tree reports, each as (smaller, larger), sorted; fails the
/// test when one is reported twice or pairs a box with itself.
std::vector<Pair> from_tree(const std::vector<Box3>& boxes) {
  const detail::BoxOverlapPairs tree(boxes.size(), [&](std::size_t i) { return boxes[i]; });
  std::vector<Pair> pairs;
  tree.for_each([&](std::uint32_t i, std::uint32_t j) {
    EXPECT_NE(i, j);
    pairs.emplace_back(std::min(i, j), std::max(i, j));
  });
  std::sort(pairs.begin(), pairs.end());
  EXPECT_EQ(std::adjacent_find(pairs.begin(), pairs.end()), pairs.end()) << "a pair reported twice";
  return pairs;
}

/// Boxes with corners on a grid of step `step` around `origin`, so that
/// many share faces, edges and corners exactly; some of zero extent.
std::vector<Box3> grid_boxes(std::mt19937_64& random, std::size_t n, const Eigen::Vector3d& origin, double step) {
  std::uniform_int_distribution<int> cell(0, 12), size(0, 3);
  std::vector<Box3> boxes(n);
  for (Box3& b : boxes) {
    for (int k = 0; k < 3; ++k) {
      b.min[k] = origin[k] + step * cell(random);
      b.max[k] = b.min[k] + step * size(random);
    }
  }
  return boxes;
}

TEST(BoxOverlapPairs, FindsEveryOverlappingPairOnceAtEverySize) {
  std::mt19937_64 random(1801);
  std::size_t pairs_seen = 0;
  for (std::size_t n : {0, 1, 2, 3, 7, 8, 9, 16, 17, 33, 200, 1500}) {
    for (int trial = 0; trial < 4; ++trial) {
      const std::vector<Box3> boxes = grid_boxes(random, n, Eigen::Vector3d::Zero(), 1.0);
      const std::vector<Pair> expected = brute_force(boxes);
      EXPECT_EQ(from_tree(boxes), expected) << n << " boxes, trial " << trial;
      pairs_seen += expected.size();
    }
  }
  EXPECT_GT(pairs_seen, 10000u);  // the boxes do overlap: not a comparison of empty sets
}

TEST(BoxOverlapPairs, TouchingBoxesFarFromTheOriginAreNotLostToFloatBounds) {
  // Boxes 1e-9 wide 1e3 from the origin: far below a float ulp there, so
  // every node bound is rounded; touching pairs must survive the rounding.
  std::mt19937_64 random(1802);
  for (int trial = 0; trial < 6; ++trial) {
    const std::vector<Box3> boxes = grid_boxes(random, 400, Eigen::Vector3d(1e3, -2e3, 3e3), 1e-9);
    const std::vector<Pair> expected = brute_force(boxes);
    EXPECT_FALSE(expected.empty());
    EXPECT_EQ(from_tree(boxes), expected) << "trial " << trial;
  }
}

TEST(BoxOverlapPairs, BoxesTouchingBetweenTwoFloatsStillPair) {
  // Two leaves of 8 that touch at x = 1 + 2^-40, between the floats 1 and
  // its successor (only x varies, so the Morton order puts the left boxes
  // in one leaf and the right ones in the other): a node bound rounded to
  // the nearest float, 1, would put the right leaf's boxes outside the
  // left leaf's bound.
  const double c = 1.0 + std::ldexp(1.0, -40);
  std::vector<Box3> boxes;
  for (int i = 0; i < 8; ++i) boxes.push_back(Box3{Eigen::Vector3d(0.1 * i, 0, 0), Eigen::Vector3d(c, 1, 1)});
  for (int i = 0; i < 8; ++i) boxes.push_back(Box3{Eigen::Vector3d(c, 0, 0), Eigen::Vector3d(1.2 + 0.1 * i, 1, 1)});
  const std::vector<Pair> expected = brute_force(boxes);
  ASSERT_EQ(expected.size(), 120u);  // all 16 boxes share the plane x = c or more
  EXPECT_EQ(from_tree(boxes), expected);
}

TEST(BoxOverlapPairs, IdenticalBoxesAllPair) {
  const Box3 b{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1)};
  const std::vector<Box3> boxes(25, b);
  EXPECT_EQ(from_tree(boxes).size(), 25u * 24u / 2u);
}

TEST(BoxOverlapPairs, ApartBoxesGiveNothing) {
  std::vector<Box3> boxes;
  for (int i = 0; i < 100; ++i)
    boxes.push_back(Box3{Eigen::Vector3d(2.0 * i, 0, 0), Eigen::Vector3d(2.0 * i + 1.0, 1, 1)});
  EXPECT_TRUE(from_tree(boxes).empty());
}

TEST(BoxOverlapPairs, PartsReportWhatTheWholeTraversalDoesInItsOrder) {
  std::mt19937_64 random(1803);
  for (std::size_t n : {1, 5, 40, 700, 3000}) {
    const std::vector<Box3> boxes = grid_boxes(random, n, Eigen::Vector3d::Zero(), 1.0);
    const detail::BoxOverlapPairs tree(boxes.size(), [&](std::size_t i) { return boxes[i]; });
    std::vector<Pair> whole;
    tree.for_each([&](std::uint32_t i, std::uint32_t j) { whole.emplace_back(i, j); });
    for (std::size_t count : {1, 3, 64, 1000}) {
      const auto parts = tree.split(count);
      if (n > 100 * detail::BoxOverlapPairs::kLeafSize) {
        EXPECT_GE(parts.size(), std::min<std::size_t>(count, 64));
      }
      std::vector<Pair> joined;
      for (const auto& part : parts) tree.run(part, [&](std::uint32_t i, std::uint32_t j) { joined.emplace_back(i, j); });
      EXPECT_EQ(joined, whole) << n << " boxes in " << parts.size() << " parts";
    }
  }
}

}  // namespace
}  // namespace inertigrasp::geometry
