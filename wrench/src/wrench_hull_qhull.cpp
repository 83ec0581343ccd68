// The 6-D wrench hull by qhull's reentrant C API, plus the degeneracy
// pre-check shared with the exact implementation (wrench_hull_exact.cpp).
//
// qhull is told "Qt" (triangulated output: every facet a simplex, so merged
// coplanar facets still report their common plane) and never "QJ": joggling
// perturbs the input and with it Q1 (docs/algorithms.md section 4, "Traps").
// Anything qhull would print goes to an in-memory stream and becomes `reason`.
#include <inertigrasp/wrench/wrench_hull.hpp>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>

namespace inertigrasp::wrench {

const char* to_string(HullStatus status) {
  switch (status) {
    case HullStatus::Ok: return "ok";
    case HullStatus::RankDeficient: return "rank-deficient";
    case HullStatus::Failed: return "failed";
  }
  return "unknown";
}

bool wrench_hull_precheck(const WrenchMatrix& w, WrenchHull& result) {
  result.facets.clear();
  result.origin_strictly_inside = false;
  result.min_offset = 0.0;
  result.volume = 0.0;
  result.rank = 0;
  if (w.cols() == 0) {
    result.status = HullStatus::Failed;
    result.reason = "wrench hull: no wrenches (0 columns)";
    return false;
  }
  for (Eigen::Index k = 0; k < w.cols(); ++k) {
    if (!w.col(k).allFinite()) {
      result.status = HullStatus::Failed;
      result.reason = "wrench hull: wrench " + std::to_string(k) + " has a non-finite entry (NaN or inf)";
      return false;
    }
  }
  result.rank = wrench_rank(w);
  if (result.rank < 6) {
    result.status = HullStatus::RankDeficient;
    result.reason = "wrench hull: the wrenches have rank " + std::to_string(result.rank) +
                    " < 6 (they span no 6-D hull; the origin cannot be interior)";
    return false;
  }
  // Rank 6 but all points on one affine hyperplane that misses the origin:
  // still a flat set, on which qhull fails ("initial simplex is flat").
  const Eigen::Matrix<double, 6, 1> centroid = w.rowwise().mean();
  const int affine_dimension = wrench_rank(w.colwise() - centroid);
  if (affine_dimension < 6) {
    result.status = HullStatus::RankDeficient;
    result.reason = "wrench hull: the wrenches lie in a " + std::to_string(affine_dimension) +
                    "-D affine subspace (no 6-D hull; the origin cannot be interior)";
    return false;
  }
  return true;
}

namespace {

// An in-memory FILE* for qhull's error stream: nothing reaches stderr, and the
// text becomes the reason on failure.
class CapturedStream {
 public:
  CapturedStream() : file_(open_memstream(&buffer_, &size_)) {}
  CapturedStream(const CapturedStream&) = delete;
  CapturedStream& operator=(const CapturedStream&) = delete;
  ~CapturedStream() {
    if (file_) std::fclose(file_);
    std::free(buffer_);
  }
  FILE* file() const { return file_; }
  std::string text() {
    if (!file_) return {};
    std::fflush(file_);
    return std::string(buffer_ ? buffer_ : "", size_);
  }

 private:
  char* buffer_ = nullptr;
  std::size_t size_ = 0;
  FILE* file_ = nullptr;
};

// First non-blank line of qhull's message (it starts with a code such as
// "QH6154", kept because it is what one looks the error up by).
std::string first_line(const std::string& text) {
  const auto start = text.find_first_not_of(" \n");
  if (start == std::string::npos) return {};
  const auto end = text.find('\n', start);
  return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

}  // namespace

WrenchHull wrench_hull_qhull(const WrenchMatrix& w) {
  WrenchHull result;
  if (!wrench_hull_precheck(w, result)) return result;

  CapturedStream errors;
  FILE* err = errors.file();
  if (!err) {
    result.status = HullStatus::Failed;
    result.reason = "wrench hull (qhull): could not open an in-memory error stream";
    return result;
  }
  // qhull wants a mutable row-per-point array; Eigen's column-major 6 x K
  // storage is exactly that, but qhull may scale points in place, so copy.
  std::vector<coordT> points(w.data(), w.data() + w.size());
  char options[] = "qhull Qt";
  // qhT is large (tens of kB): keep it off the stack of callers' threads.
  auto qh_storage = std::make_unique<qhT>();
  qhT* qh = qh_storage.get();
  qh_zero(qh, err);
  const int exit_code = qh_new_qhull(qh, 6, static_cast<int>(w.cols()), points.data(), False, options,
                                     nullptr, err);
  if (exit_code != 0) {
    result.status = HullStatus::Failed;
    const std::string message = first_line(errors.text());
    result.reason = "wrench hull (qhull) failed with exit code " + std::to_string(exit_code) +
                    (message.empty() ? std::string() : ": " + message);
  } else {
    result.status = HullStatus::Ok;
    double min_offset = std::numeric_limits<double>::infinity();
    facetT* facet;
    FORALLfacets {
      HullFacet f;
      for (int i = 0; i < 6; ++i) f.normal(i) = facet->normal[i];
      // qhull's plane is normal . x + offset = 0 with an outward unit normal,
      // so the origin's signed distance to the inner side is -offset.
      f.offset = -facet->offset;
      min_offset = std::min(min_offset, f.offset);
      result.facets.push_back(f);
    }
    result.min_offset = result.facets.empty() ? 0.0 : min_offset;
    result.origin_strictly_inside = !result.facets.empty() && min_offset > 0.0;
    // qh_getarea fills totvol (qhull's 'FA'); it sums facet area x distance
    // to an interior point over the facets.
    qh_getarea(qh, qh->facet_list);
    result.volume = qh->totvol;
    if (!std::isfinite(result.volume) || result.facets.empty()) {
      result.status = HullStatus::Failed;
      result.reason = "wrench hull (qhull): no facets or a non-finite volume";
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int still_long = 0, total_long = 0;
  qh_memfreeshort(qh, &still_long, &total_long);
  return result;
}

}  // namespace inertigrasp::wrench
