#include "exact_rank.hpp"

#include <CGAL/Gmpzf.h>

#include <utility>
#include <vector>

namespace inertigrasp::closure::detail {

int exact_wrench_rank(const wrench::WrenchMatrix& wrenches) {
  using Exact = CGAL::Gmpzf;
  const Eigen::Index cols = wrenches.cols();
  std::vector<std::vector<Exact>> a(6, std::vector<Exact>(static_cast<std::size_t>(cols)));
  for (int r = 0; r < 6; ++r)
    for (Eigen::Index c = 0; c < cols; ++c) a[r][static_cast<std::size_t>(c)] = Exact(wrenches(r, c));

  // Fraction-free elimination: row_i <- row_i * pivot - row_p * a_ic keeps
  // every entry an exact product of the inputs (6 steps: bounded growth).
  int rank = 0;
  for (Eigen::Index c = 0; c < cols && rank < 6; ++c) {
    const auto col = static_cast<std::size_t>(c);
    int pivot = -1;
    for (int r = rank; r < 6; ++r)
      if (!CGAL::is_zero(a[r][col])) {
        pivot = r;
        break;
      }
    if (pivot < 0) continue;
    std::swap(a[rank], a[pivot]);
    const Exact p = a[rank][col];
    for (int r = rank + 1; r < 6; ++r) {
      const Exact factor = a[r][col];
      if (CGAL::is_zero(factor)) continue;
      for (std::size_t k = col; k < a[r].size(); ++k) a[r][k] = a[r][k] * p - a[rank][k] * factor;
    }
    ++rank;
  }
  return rank;
}

}  // namespace inertigrasp::closure::detail
