// Every pair of overlapping boxes among n, each unordered pair once: the
// broad phase of the self-intersection count (repair_self_intersections.cpp).
//
// The boxes are sorted along a Morton curve of their centres and grouped by
// halving into a binary tree whose leaves hold at most kLeafSize boxes and
// whose nodes keep their bound in float, one float step outside the double
// bound (float_rounding.hpp). The tree is
// traversed against itself: a node's pairs are those inside each child and
// those across the two children, and a pair of nodes whose bounds are apart
// is dropped whole. Leaves compare their boxes in double, closed (boxes
// that touch overlap), which is the test CGAL's box_self_intersection_d
// makes; since a node's float bound contains the double boxes below it,
// no overlapping pair is lost. Pairs come out in an order that walks the
// surface, so the narrow phase finds the faces it compares in cache; CGAL's
// segment tree, the reference of the differential test, reports them in an
// order that does not.
#pragma once

#include "float_rounding.hpp"
#include "morton.hpp"

#include <inertigrasp/core/triangle_mesh.hpp>

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace inertigrasp::geometry::detail {

class BoxOverlapPairs {
 public:
  static constexpr std::uint32_t kLeafSize = 8;

  /// The boxes box(0) .. box(n - 1), each a Box3; box(i) is called three
  /// times and should be cheap (no box array is needed beside the tree's).
  template <class BoxOf>
  BoxOverlapPairs(std::size_t n, BoxOf&& box) {
    if (n == 0) return;
    Box3 all = box(0);
    for (std::size_t i = 1; i < n; ++i) {
      const Box3 b = box(i);
      all.min = all.min.cwiseMin(b.min);
      all.max = all.max.cwiseMax(b.max);
    }
    ids_ = morton_sort(n, all, [&](std::size_t i) { return box(i).center(); });
    boxes_.reserve(n);
    for (std::uint32_t id : ids_) boxes_.push_back(box(id));
    nodes_.reserve(2 * (n / kLeafSize + 1));
    build(0, static_cast<std::uint32_t>(n));
  }

  /// Calls report(i, j) for every pair of box indices i != j whose closed
  /// boxes overlap; once per pair.
  template <class Report>
  void for_each(Report&& report) const {
    if (!nodes_.empty()) within(0, report);
  }

  /// A part of the traversal: the pairs within node `a` (a == b) or across
  /// nodes a and b. The parts of split() together report every pair once.
  struct Part {
    std::uint32_t a, b;
  };

  /// The traversal cut into at least `count` parts where the tree is deep
  /// enough (fewer on a small tree), in a fixed order: for_each(report)
  /// reports what run(part, report) over the parts, in that order, does.
  [[nodiscard]] std::vector<Part> split(std::size_t count) const {
    std::vector<Part> parts;
    if (nodes_.empty()) return parts;
    parts.push_back({0, 0});
    while (parts.size() < count) {
      std::vector<Part> finer;
      for (const Part& part : parts) {
        const Node& a = nodes_[part.a];
        const Node& b = nodes_[part.b];
        if (part.a == part.b && !a.leaf()) {
          finer.push_back({part.a + 1, part.a + 1});
          finer.push_back({a.right, a.right});
          finer.push_back({part.a + 1, a.right});
        } else if (part.a != part.b && !apart(a, b) && !(a.leaf() && b.leaf())) {
          if (opens_second(a, b)) {
            finer.push_back({part.a, part.b + 1});
            finer.push_back({part.a, b.right});
          } else {
            finer.push_back({part.a + 1, part.b});
            finer.push_back({a.right, part.b});
          }
        } else {
          finer.push_back(part);
        }
      }
      if (finer.size() == parts.size()) break;  // nothing left to open
      parts = std::move(finer);
    }
    return parts;
  }

  template <class Report>
  void run(const Part& part, Report&& report) const {
    if (part.a == part.b)
      within(part.a, report);
    else
      across(part.a, part.b, report);
  }

 private:
  struct Node {
    std::array<float, 3> min, max;
    std::uint32_t begin, end;  // the range of boxes_ below
    std::uint32_t right;       // the right child's index; the left child follows the node
    [[nodiscard]] bool leaf() const { return end - begin <= kLeafSize; }
  };

  std::uint32_t build(std::uint32_t begin, std::uint32_t end) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node{{}, {}, begin, end, 0});
    Box3 bound = boxes_[begin];
    for (std::uint32_t k = begin + 1; k < end; ++k) {
      bound.min = bound.min.cwiseMin(boxes_[k].min);
      bound.max = bound.max.cwiseMax(boxes_[k].max);
    }
    for (int a = 0; a < 3; ++a) {
      nodes_[index].min[static_cast<std::size_t>(a)] = float_below(bound.min[a]);
      nodes_[index].max[static_cast<std::size_t>(a)] = float_above(bound.max[a]);
    }
    if (end - begin > kLeafSize) {
      const std::uint32_t middle = begin + (end - begin) / 2;
      build(begin, middle);
      const std::uint32_t right = build(middle, end);
      nodes_[index].right = right;
    }
    return index;
  }

  /// Which of two nodes, not both leaves, a traversal across them opens:
  /// the larger (by count; a leaf cannot be opened).
  [[nodiscard]] static bool opens_second(const Node& a, const Node& b) {
    return a.leaf() || (!b.leaf() && b.end - b.begin > a.end - a.begin);
  }

  [[nodiscard]] static bool apart(const Node& a, const Node& b) {
    for (std::size_t k = 0; k < 3; ++k)
      if (a.min[k] > b.max[k] || b.min[k] > a.max[k]) return true;
    return false;
  }

  [[nodiscard]] static bool apart(const Box3& box, const Node& node) {
    for (std::size_t k = 0; k < 3; ++k) {
      const auto axis = static_cast<Eigen::Index>(k);
      if (box.min[axis] > static_cast<double>(node.max[k]) || static_cast<double>(node.min[k]) > box.max[axis]) return true;
    }
    return false;
  }

  [[nodiscard]] bool overlap(std::uint32_t i, std::uint32_t j) const {
    const Box3& a = boxes_[i];
    const Box3& b = boxes_[j];
    return a.min.x() <= b.max.x() && b.min.x() <= a.max.x() && a.min.y() <= b.max.y() && b.min.y() <= a.max.y() &&
           a.min.z() <= b.max.z() && b.min.z() <= a.max.z();
  }

  template <class Report>
  void within(std::uint32_t n, Report& report) const {
    const Node& node = nodes_[n];
    if (node.leaf()) {
      for (std::uint32_t i = node.begin; i < node.end; ++i)
        for (std::uint32_t j = i + 1; j < node.end; ++j)
          if (overlap(i, j)) report(ids_[i], ids_[j]);
      return;
    }
    within(n + 1, report);
    within(node.right, report);
    across(n + 1, node.right, report);
  }

  template <class Report>
  void across(std::uint32_t m, std::uint32_t n, Report& report) const {
    const Node& a = nodes_[m];
    const Node& b = nodes_[n];
    if (apart(a, b)) return;
    if (a.leaf() && b.leaf()) {
      // Only the boxes that reach the other leaf's bound can pair (leaves
      // that meet mostly meet at a corner).
      std::array<std::uint32_t, kLeafSize> reaching{};
      std::size_t count = 0;
      for (std::uint32_t j = b.begin; j < b.end; ++j)
        if (!apart(boxes_[j], a)) reaching[count++] = j;
      if (count == 0) return;
      for (std::uint32_t i = a.begin; i < a.end; ++i) {
        if (apart(boxes_[i], b)) continue;
        for (std::size_t k = 0; k < count; ++k)
          if (overlap(i, reaching[k])) report(ids_[i], ids_[reaching[k]]);
      }
      return;
    }
    if (opens_second(a, b)) {
      across(m, n + 1, report);
      across(m, b.right, report);
    } else {
      across(m + 1, n, report);
      across(a.right, n, report);
    }
  }

  std::vector<std::uint32_t> ids_;  // box index at each position of the Morton order
  std::vector<Box3> boxes_;         // the boxes in that order
  std::vector<Node> nodes_;         // pre-order; the root is nodes_[0]
};

}  // namespace inertigrasp::geometry::detail
