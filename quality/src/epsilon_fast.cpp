// Q1 without the full hull: the incremental support-point algorithm in the
// spirit of Zheng (IEEE T-RO 29(2), 2013; ALGORITHMS.md section 5), with the
// polytope conv(V) kept by our own beneath-beyond update in R^6.
//
//   V0 = 7 affinely independent input points (greedy, farthest from the
//        affine span so far, which also decides the affine rank);
//   loop: (n, d) = facet of conv(V) with the smallest signed offset d;
//         (k, h) = support point of direction n, h = max_k w_k . n;
//         d > 0 and h - d <= tol      -> Q1 = d (d <= Q1 <= h)
//         h <= 0                      -> origin not strictly inside W1
//         otherwise add w_k: remove the facets it sees, cone the horizon.
// While the origin is outside conv(V) some facet has d <= 0 and the same step
// moves the hull toward it, so one loop decides force closure and computes
// Q1; each step adds a new input point, so it ends after at most K steps.
//
// A new facet shares a horizon ridge with a removed facet F and a kept facet
// N, so its normal lies in span(n_F, n_N): n' ~ h_F n_N - h_N n_F with
// h_X = n_X . p - d_X. That costs O(6) instead of a 6 x 5 QR; the plane is
// then checked against its six vertices and recomputed by QR when the check
// fails. Any topological inconsistency (a ridge that does not pair, a
// repeated support point) is handed to qhull (fell_back = true) rather than
// trusted.
#include <inertigrasp/quality/epsilon.hpp>

#include <Eigen/Core>
#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace inertigrasp::quality {

namespace {

constexpr int kDim = 6;
using Vec6 = std::array<double, kDim>;

double dot(const double* a, const double* b) {
  double s = 0.0;
  for (int i = 0; i < kDim; ++i) s += a[i] * b[i];
  return s;
}

struct Facet {
  Vec6 normal;                   // unit, outward
  double offset = 0.0;           // normal . x = offset on the facet; origin inside iff > 0
  std::array<int, kDim> vertex;  // input column indices
  std::array<int, kDim> neighbour;  // facet across the ridge opposite vertex[i]
  int visible_mark = -1;         // == iteration when seen by the current point
  int tested_mark = -1;          // == iteration when tested for visibility
  bool alive = true;
};

struct RidgeKey {
  std::uint64_t key;
  int facet;
  int slot;
};

// Per-thread reusable storage: no allocation once warmed up.
struct Workspace {
  std::vector<Facet> facets;
  std::vector<int> free_slots;
  std::vector<int> stack;
  std::vector<int> visible;
  std::vector<std::pair<int, int>> horizon;  // (visible facet, slot of its invisible neighbour)
  std::vector<int> created;
  std::vector<RidgeKey> ridges;
  std::vector<char> used;
};

enum class Outcome { Interior, NotInterior, RankDeficient, Inconsistent };

class IncrementalHull {
 public:
  IncrementalHull(const double* points, int count, double scale, double tolerance, Workspace& ws)
      : p_(points), count_(count), scale_(scale), tolerance_(tolerance), ws_(ws) {
    // Visibility threshold: far below the stopping tolerance, far above the
    // round-off of n . p - d (a few ulps of scale).
    visible_tolerance_ = 64.0 * std::numeric_limits<double>::epsilon() * scale_;
    plane_tolerance_ = 256.0 * std::numeric_limits<double>::epsilon() * scale_;
  }

  Outcome run(EpsilonResult& result);

 private:
  const double* point(int k) const { return p_ + static_cast<std::ptrdiff_t>(k) * kDim; }
  bool initial_simplex();
  bool fit_plane(Facet& f) const;  // QR through the six vertices, oriented by interior_
  bool plane_ok(const Facet& f) const;
  int new_facet();
  bool add_point(int k, int start_facet, int mark);

  const double* p_;
  int count_;
  double scale_, tolerance_, visible_tolerance_, plane_tolerance_;
  Workspace& ws_;
  Vec6 interior_{};
  int facets_built_ = 0;
};

bool IncrementalHull::initial_simplex() {
  // Greedy: the point farthest from the centroid, then repeatedly the point
  // farthest from the affine span of those chosen (Gram-Schmidt residuals),
  // like qhull's initial simplex; well-conditioned and decides affine rank.
  Vec6 centroid{};
  for (int k = 0; k < count_; ++k)
    for (int i = 0; i < kDim; ++i) centroid[i] += point(k)[i];
  for (double& c : centroid) c /= count_;
  int first = 0;
  double best = -1.0;
  for (int k = 0; k < count_; ++k) {
    double s = 0.0;
    for (int i = 0; i < kDim; ++i) s += (point(k)[i] - centroid[i]) * (point(k)[i] - centroid[i]);
    if (s > best) best = s, first = k;
  }
  std::array<int, kDim + 1> chosen{};
  chosen[0] = first;
  std::array<Vec6, kDim> basis{};
  double spread = 0.0;
  for (int s = 0; s < kDim; ++s) {
    int arg = -1;
    double far = -1.0;
    for (int k = 0; k < count_; ++k) {
      Vec6 r;
      for (int i = 0; i < kDim; ++i) r[i] = point(k)[i] - point(first)[i];
      for (int b = 0; b < s; ++b) {
        const double c = dot(r.data(), basis[b].data());
        for (int i = 0; i < kDim; ++i) r[i] -= c * basis[b][i];
      }
      const double len = std::sqrt(dot(r.data(), r.data()));
      if (len > far) far = len, arg = k;
    }
    if (s == 0) spread = far;
    // Same relative threshold as wrench_rank's 1e-9.
    if (!(far > 1e-9 * spread) || !(spread > 0.0)) return false;
    Vec6 r;
    for (int i = 0; i < kDim; ++i) r[i] = point(arg)[i] - point(first)[i];
    for (int b = 0; b < s; ++b) {
      const double c = dot(r.data(), basis[b].data());
      for (int i = 0; i < kDim; ++i) r[i] -= c * basis[b][i];
    }
    const double len = std::sqrt(dot(r.data(), r.data()));
    for (int i = 0; i < kDim; ++i) basis[s][i] = r[i] / len;
    chosen[s + 1] = arg;
  }
  interior_.fill(0.0);
  for (int v : chosen)
    for (int i = 0; i < kDim; ++i) interior_[i] += point(v)[i] / (kDim + 1);

  ws_.facets.clear();
  ws_.free_slots.clear();
  for (int f = 0; f <= kDim; ++f) {  // facet f omits simplex vertex f
    Facet facet;
    int slot = 0;
    for (int j = 0; j <= kDim; ++j) {
      if (j == f) continue;
      facet.vertex[slot] = chosen[j];
      facet.neighbour[slot] = j;  // across the ridge without vertex j: the facet omitting j
      ++slot;
    }
    if (!fit_plane(facet)) return false;
    ws_.facets.push_back(facet);
  }
  facets_built_ = kDim + 1;
  ws_.used.assign(static_cast<std::size_t>(count_), 0);
  for (int v : chosen) ws_.used[static_cast<std::size_t>(v)] = 1;
  return true;
}

bool IncrementalHull::fit_plane(Facet& f) const {
  Eigen::Matrix<double, kDim, kDim - 1> edges;
  const double* q0 = point(f.vertex[0]);
  for (int j = 1; j < kDim; ++j)
    for (int i = 0; i < kDim; ++i) edges(i, j - 1) = point(f.vertex[j])[i] - q0[i];
  const Eigen::HouseholderQR<Eigen::Matrix<double, kDim, kDim - 1>> qr(edges);
  const Eigen::Matrix<double, kDim, kDim> q = qr.householderQ();
  for (int i = 0; i < kDim; ++i) f.normal[i] = q(i, kDim - 1);
  double offset = 0.0;
  for (int j = 0; j < kDim; ++j) offset += dot(f.normal.data(), point(f.vertex[j]));
  offset /= kDim;
  if (dot(f.normal.data(), interior_.data()) > offset) {
    for (double& x : f.normal) x = -x;
    offset = -offset;
  }
  f.offset = offset;
  const double depth = offset - dot(f.normal.data(), interior_.data());
  return std::isfinite(offset) && depth > plane_tolerance_;
}

bool IncrementalHull::plane_ok(const Facet& f) const {
  for (int j = 0; j < kDim; ++j)
    if (std::abs(dot(f.normal.data(), point(f.vertex[j])) - f.offset) > plane_tolerance_) return false;
  return f.offset - dot(f.normal.data(), interior_.data()) > plane_tolerance_;
}

int IncrementalHull::new_facet() {
  ++facets_built_;
  if (!ws_.free_slots.empty()) {
    const int id = ws_.free_slots.back();
    ws_.free_slots.pop_back();
    ws_.facets[static_cast<std::size_t>(id)] = Facet{};
    return id;
  }
  ws_.facets.emplace_back();
  return static_cast<int>(ws_.facets.size()) - 1;
}

// Beneath-beyond: add input point k, which lies beyond facet start.
bool IncrementalHull::add_point(int k, int start, int mark) {
  const double* p = point(k);
  auto& facets = ws_.facets;
  ws_.visible.clear();
  ws_.horizon.clear();
  ws_.stack.assign(1, start);
  facets[static_cast<std::size_t>(start)].tested_mark = mark;
  facets[static_cast<std::size_t>(start)].visible_mark = mark;
  // The visible region is connected: search it from the start facet.
  while (!ws_.stack.empty()) {
    const int f = ws_.stack.back();
    ws_.stack.pop_back();
    ws_.visible.push_back(f);
    for (int s = 0; s < kDim; ++s) {
      const int g = facets[static_cast<std::size_t>(f)].neighbour[s];
      Facet& ng = facets[static_cast<std::size_t>(g)];
      if (ng.tested_mark != mark) {
        ng.tested_mark = mark;
        if (dot(ng.normal.data(), p) - ng.offset > visible_tolerance_) {
          ng.visible_mark = mark;
          ws_.stack.push_back(g);
        }
      }
    }
  }
  for (const int f : ws_.visible)
    for (int s = 0; s < kDim; ++s)
      if (facets[static_cast<std::size_t>(facets[static_cast<std::size_t>(f)].neighbour[s])].visible_mark != mark)
        ws_.horizon.emplace_back(f, s);
  if (ws_.horizon.empty()) return false;

  // Cone every horizon ridge to p.
  ws_.created.clear();
  ws_.ridges.clear();
  for (const auto& [f, s] : ws_.horizon) {
    const int id = new_facet();  // may reallocate: index, never hold references across it
    Facet& nf = facets[static_cast<std::size_t>(id)];
    const Facet& old = facets[static_cast<std::size_t>(f)];
    const int kept = old.neighbour[s];
    const Facet& nb = facets[static_cast<std::size_t>(kept)];
    nf.vertex = old.vertex;
    nf.vertex[s] = k;
    nf.neighbour.fill(-1);
    nf.neighbour[s] = kept;
    nf.visible_mark = nf.tested_mark = -1;
    // Pencil of hyperplanes through the ridge.
    const double h_old = dot(old.normal.data(), p) - old.offset;
    const double h_kept = dot(nb.normal.data(), p) - nb.offset;
    double len2 = 0.0;
    for (int i = 0; i < kDim; ++i) {
      nf.normal[i] = h_old * nb.normal[i] - h_kept * old.normal[i];
      len2 += nf.normal[i] * nf.normal[i];
    }
    const double inv = 1.0 / std::sqrt(len2);
    double offset = 0.0;
    for (int i = 0; i < kDim; ++i) nf.normal[i] *= inv;
    for (int j = 0; j < kDim; ++j) offset += dot(nf.normal.data(), point(nf.vertex[j]));
    nf.offset = offset / kDim;
    if (!(len2 > 0.0) || !plane_ok(nf)) {
      if (!fit_plane(nf)) return false;
    }
    // Re-link the kept neighbour from the removed facet to the new one.
    Facet& kept_facet = facets[static_cast<std::size_t>(kept)];
    bool linked = false;
    for (int t = 0; t < kDim; ++t)
      if (kept_facet.neighbour[t] == f) kept_facet.neighbour[t] = id, linked = true;
    if (!linked) return false;
    ws_.created.push_back(id);
    // The other five ridges of the new facet all contain p; key each by its
    // four horizon vertices (sorted, 16 bits each) to pair new facets.
    for (int u = 0; u < kDim; ++u) {
      if (u == s) continue;
      std::array<int, 4> key4{};
      int n = 0;
      for (int j = 0; j < kDim; ++j)
        if (j != u && j != s) key4[n++] = nf.vertex[j];
      std::sort(key4.begin(), key4.end());
      std::uint64_t key = 0;
      for (int v : key4) key = (key << 16) | static_cast<std::uint64_t>(v);
      ws_.ridges.push_back({key, id, u});
    }
  }
  std::sort(ws_.ridges.begin(), ws_.ridges.end(),
            [](const RidgeKey& a, const RidgeKey& b) { return a.key < b.key; });
  for (std::size_t i = 0; i < ws_.ridges.size(); i += 2) {
    // A closed horizon pairs every ridge exactly twice.
    if (i + 1 >= ws_.ridges.size() || ws_.ridges[i].key != ws_.ridges[i + 1].key) return false;
    if (i + 2 < ws_.ridges.size() && ws_.ridges[i + 2].key == ws_.ridges[i].key) return false;
    const RidgeKey& a = ws_.ridges[i];
    const RidgeKey& b = ws_.ridges[i + 1];
    facets[static_cast<std::size_t>(a.facet)].neighbour[a.slot] = b.facet;
    facets[static_cast<std::size_t>(b.facet)].neighbour[b.slot] = a.facet;
  }
  for (const int f : ws_.visible) {
    facets[static_cast<std::size_t>(f)].alive = false;
    ws_.free_slots.push_back(f);
  }
  return true;
}

Outcome IncrementalHull::run(EpsilonResult& result) {
  if (!initial_simplex()) return Outcome::RankDeficient;
  auto& facets = ws_.facets;
  for (int iteration = 0; iteration <= count_; ++iteration) {
    int nearest = -1;
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < facets.size(); ++f)
      if (facets[f].alive && facets[f].offset < d) d = facets[f].offset, nearest = static_cast<int>(f);
    const Facet& near_facet = facets[static_cast<std::size_t>(nearest)];
    int support = 0;
    double h = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < count_; ++k) {
      const double v = dot(point(k), near_facet.normal.data());
      if (v > h) h = v, support = k;
    }
    result.iterations = iteration + 1;
    result.facets = facets_built_;
    if (h <= 0.0) return Outcome::NotInterior;  // all of W1 on one side of a plane through 0
    if (h - d <= std::max(tolerance_, visible_tolerance_)) {
      // Converged: d <= Q1 <= h. With d <= 0 the origin is at most h (a few
      // ulps) inside W1: reported as on the boundary, not interior.
      if (!(d > 0.0)) return Outcome::NotInterior;
      result.value = d;
      for (int i = 0; i < kDim; ++i) result.direction(i) = near_facet.normal[i];
      return Outcome::Interior;
    }
    if (ws_.used[static_cast<std::size_t>(support)]) return Outcome::Inconsistent;
    ws_.used[static_cast<std::size_t>(support)] = 1;
    if (!add_point(support, nearest, iteration)) return Outcome::Inconsistent;
  }
  return Outcome::Inconsistent;
}

}  // namespace

EpsilonResult epsilon_l1_fast(const wrench::WrenchMatrix& w, const FastEpsilonOptions& options) {
  EpsilonResult result;
  const auto count = w.cols();
  if (count == 0) {
    result.reason = "epsilon-l1/fast: no wrenches (0 columns)";
    return result;
  }
  if (count >= 65536) {
    result.reason = "epsilon-l1/fast: " + std::to_string(count) + " wrenches (accepted: fewer than 65536)";
    return result;
  }
  if (!(options.relative_tolerance >= 0.0)) {
    result.reason = "epsilon-l1/fast: relative_tolerance must be >= 0";
    return result;
  }
  double scale = 0.0;
  for (Eigen::Index k = 0; k < count; ++k) {
    if (!w.col(k).allFinite()) {
      result.reason = "epsilon-l1/fast: wrench " + std::to_string(k) + " has a non-finite entry (NaN or inf)";
      return result;
    }
    scale = std::max(scale, w.col(k).norm());
  }
  if (count < kDim + 1 || !(scale > 0.0)) {
    result.status = EpsilonStatus::RankDeficient;
    result.reason = "epsilon-l1/fast: " + std::to_string(count) + " wrenches cannot span a 6-D hull";
    return result;
  }

  thread_local Workspace workspace;
  IncrementalHull hull(w.data(), static_cast<int>(count), scale, options.relative_tolerance * scale, workspace);
  switch (hull.run(result)) {
    case Outcome::Interior:
      result.status = EpsilonStatus::Ok;
      result.origin_interior = true;
      return result;
    case Outcome::NotInterior:
      result.status = EpsilonStatus::Ok;
      result.origin_interior = false;
      result.value = 0.0;
      result.direction.setZero();
      return result;
    case Outcome::RankDeficient:
      result.status = EpsilonStatus::RankDeficient;
      result.reason = "epsilon-l1/fast: the wrenches span fewer than 6 affine dimensions "
                      "(no 6-D hull; the origin cannot be interior)";
      return result;
    case Outcome::Inconsistent: break;
  }
  if (!options.fall_back_to_qhull) {
    EpsilonResult failed;
    failed.iterations = result.iterations;
    failed.facets = result.facets;
    failed.reason = "epsilon-l1/fast: the incremental hull became numerically inconsistent";
    return failed;
  }
  EpsilonResult fallback = epsilon_l1_qhull(w);
  fallback.fell_back = true;
  fallback.iterations = result.iterations;
  if (fallback.reason.empty())
    fallback.reason = "epsilon-l1/fast: incremental hull inconsistent; answered by qhull";
  return fallback;
}

}  // namespace inertigrasp::quality
