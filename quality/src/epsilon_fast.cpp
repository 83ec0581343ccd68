// Q1 without the full hull: the incremental support-point algorithm in the
// spirit of Zheng (IEEE T-RO 29(2), 2013; docs/algorithms.md section 5), with the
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
#include <Eigen/LU>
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

// Through Eigen so that the 6-term sum is vectorised (a plain loop is not:
// without -ffast-math the compiler may not reorder the additions).
double dot(const double* a, const double* b) {
  return Eigen::Map<const Eigen::Matrix<double, kDim, 1>>(a).dot(Eigen::Map<const Eigen::Matrix<double, kDim, 1>>(b));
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

// Open-addressing table that pairs the new facets across their shared
// ridges. A ridge (4 horizon vertices + the new point) is keyed by the XOR of
// per-vertex random 64-bit words (Zobrist hashing: order-free, no sorting);
// the sum of the vertex indices guards against the ~2^-64 chance of a
// collision.
struct RidgeEntry {
  std::uint64_t key = 0;
  int stamp = -1;  // empty unless == the current insertion's stamp: no clearing
  int check = 0;
  int facet = -1;  // -1 once paired
  int slot = 0;
};

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Per-thread reusable storage: no allocation once warmed up.
struct Workspace {
  std::vector<Facet> facets;
  std::vector<int> free_slots;
  std::vector<int> stack;
  std::vector<int> visible;
  std::vector<std::pair<int, int>> horizon;  // (visible facet, slot of its invisible neighbour)
  std::vector<double> offsets;  // offsets[f] of live facets, +inf for free slots: a flat array to scan
  std::vector<RidgeEntry> table;
  int table_stamp = 0;
  std::vector<double> residuals;  // initial simplex: Gram-Schmidt residuals, 6 per point
  std::vector<std::uint64_t> zobrist;  // one random word per input column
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
  bool finish_plane(Facet& f) const;  // offset from a candidate normal, checked; QR when off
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
  // farthest from the affine span of those chosen (Gram-Schmidt residuals,
  // updated by one projection per step), like qhull's initial simplex:
  // well-conditioned, and it decides the affine rank.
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
  auto& residual = ws_.residuals;
  residual.resize(static_cast<std::size_t>(count_) * kDim);
  for (int k = 0; k < count_; ++k)
    for (int i = 0; i < kDim; ++i) residual[static_cast<std::size_t>(k) * kDim + i] = point(k)[i] - point(first)[i];
  double spread2 = 0.0;
  for (int s = 0; s < kDim; ++s) {
    int arg = -1;
    double far2 = -1.0;
    for (int k = 0; k < count_; ++k) {
      const double* r = &residual[static_cast<std::size_t>(k) * kDim];
      const double len2 = dot(r, r);
      if (len2 > far2) far2 = len2, arg = k;
    }
    if (s == 0) spread2 = far2;
    // Same relative threshold as wrench_rank's 1e-9 (on lengths).
    if (!(spread2 > 0.0) || !(far2 > 1e-18 * spread2)) return false;
    chosen[s + 1] = arg;
    Vec6 b;
    const double inv = 1.0 / std::sqrt(far2);
    for (int i = 0; i < kDim; ++i) b[i] = residual[static_cast<std::size_t>(arg) * kDim + i] * inv;
    for (int k = 0; k < count_; ++k) {
      double* r = &residual[static_cast<std::size_t>(k) * kDim];
      const double c = dot(r, b.data());
      for (int i = 0; i < kDim; ++i) r[i] -= c * b[i];
    }
  }
  interior_.fill(0.0);
  for (int v : chosen)
    for (int i = 0; i < kDim; ++i) interior_[i] += point(v)[i] / (kDim + 1);

  // Facet planes from the barycentric coordinates: with M = [v_j - v_0],
  // lambda = M^-1 (x - v_0); the facet opposite v_j (j >= 1) is lambda_j = 0
  // with outward normal -row_j(M^-1), the one opposite v_0 is sum lambda = 1.
  Eigen::Matrix<double, kDim, kDim> m;
  for (int j = 1; j <= kDim; ++j)
    for (int i = 0; i < kDim; ++i) m(i, j - 1) = point(chosen[j])[i] - point(chosen[0])[i];
  const Eigen::Matrix<double, kDim, kDim> m_inverse = m.partialPivLu().inverse();
  std::array<Vec6, kDim + 1> normals;
  for (int i = 0; i < kDim; ++i) {
    normals[0][i] = m_inverse.col(i).sum();
    for (int j = 1; j <= kDim; ++j) normals[j][i] = -m_inverse(j - 1, i);
  }

  ws_.facets.clear();
  ws_.offsets.clear();
  ws_.free_slots.clear();
  if (ws_.zobrist.size() < static_cast<std::size_t>(count_)) {
    const std::size_t old = ws_.zobrist.size();
    ws_.zobrist.resize(static_cast<std::size_t>(count_));
    for (std::size_t v = old; v < ws_.zobrist.size(); ++v) ws_.zobrist[v] = splitmix64(v) | 1u;
  }
  for (int f = 0; f <= kDim; ++f) {  // facet f omits simplex vertex f
    Facet facet;
    int slot = 0;
    for (int j = 0; j <= kDim; ++j) {
      if (j == f) continue;
      facet.vertex[slot] = chosen[j];
      facet.neighbour[slot] = j;  // across the ridge without vertex j: the facet omitting j
      ++slot;
    }
    double len2 = 0.0;
    for (int i = 0; i < kDim; ++i) len2 += normals[f][i] * normals[f][i];
    for (int i = 0; i < kDim; ++i) facet.normal[i] = normals[f][i] / std::sqrt(len2);
    if (!finish_plane(facet)) return false;
    ws_.facets.push_back(facet);
    ws_.offsets.push_back(facet.offset);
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


// Sets the offset for a candidate unit normal as the mean height of the six
// vertices, and keeps it only if every vertex is within plane_tolerance_ of
// the plane and the interior point is clearly inside; else fits by QR.
bool IncrementalHull::finish_plane(Facet& f) const {
  std::array<double, kDim> heights;
  double mean = 0.0;
  for (int j = 0; j < kDim; ++j) mean += heights[j] = dot(f.normal.data(), point(f.vertex[j]));
  mean /= kDim;
  double drift = 0.0;
  for (int j = 0; j < kDim; ++j) drift = std::max(drift, std::abs(heights[j] - mean));
  f.offset = mean;
  if (drift <= plane_tolerance_ && mean - dot(f.normal.data(), interior_.data()) > plane_tolerance_) return true;
  return fit_plane(f);
}

int IncrementalHull::new_facet() {
  ++facets_built_;
  if (!ws_.free_slots.empty()) {
    const int id = ws_.free_slots.back();
    ws_.free_slots.pop_back();
    ws_.facets[static_cast<std::size_t>(id)].alive = true;
    return id;
  }
  ws_.facets.emplace_back();
  ws_.offsets.push_back(0.0);
  return static_cast<int>(ws_.facets.size()) - 1;
}

// Beneath-beyond: add input point k, which lies beyond facet start.
//
// One pass instead of three (search, horizon, cone), with the same
// arithmetic: the same facets in the same slots and the same links, so the
// answers and the work counters do not depend on the layout. The horizon is
// collected while the visible region is searched (a neighbour's visibility
// is final once the facet that reaches it has tested it), storage is
// reserved up front so that the facet array is addressed through one
// pointer, and each new facet's five ridge keys come from one XOR of its
// vertices' words. The hull size bounds the remaining work (docs/algorithms.md
// section 5 on symmetric grasps; instruction counts in docs/performance.md).
bool IncrementalHull::add_point(int k, int start, int mark) {
  const double* p = point(k);
  ws_.visible.clear();
  ws_.horizon.clear();
  ws_.stack.assign(1, start);
  {
    Facet* facets = ws_.facets.data();  // no facet is created during the search
    facets[start].tested_mark = mark;
    facets[start].visible_mark = mark;
    // The visible region is connected: search it from the start facet. A
    // horizon ridge (f, s) is one whose neighbour is not visible; f's
    // neighbours are all tested before f's ridges are classified, so the
    // horizon comes out in the order (visible facet in search order, slot).
    while (!ws_.stack.empty()) {
      const int f = ws_.stack.back();
      ws_.stack.pop_back();
      ws_.visible.push_back(f);
      for (int s = 0; s < kDim; ++s) {
        const int g = facets[f].neighbour[s];
        Facet& ng = facets[g];
        if (ng.tested_mark != mark) {
          ng.tested_mark = mark;
          if (dot(ng.normal.data(), p) - ng.offset > visible_tolerance_) {
            ng.visible_mark = mark;
            ws_.stack.push_back(g);
            continue;
          }
        } else if (ng.visible_mark == mark) {
          continue;
        }
        ws_.horizon.emplace_back(f, s);
      }
    }
  }
  if (ws_.horizon.empty()) return false;

  // Cone every horizon ridge to p. Reserve first: new_facet() then never
  // reallocates and the facet array can be held by pointer.
  const std::size_t horizon_size = ws_.horizon.size();
  if (ws_.facets.capacity() < ws_.facets.size() + horizon_size) {
    ws_.facets.reserve(2 * (ws_.facets.size() + horizon_size));
    ws_.offsets.reserve(2 * (ws_.facets.size() + horizon_size));
  }
  std::size_t table_size = 16;
  while (table_size < 10 * horizon_size) table_size *= 2;  // load <= 1/2 for 5 entries per facet
  if (ws_.table.size() < table_size) ws_.table.resize(table_size);
  table_size = ws_.table.size();  // a power of two: it only ever doubles
  const std::size_t mask = table_size - 1;
  RidgeEntry* table = ws_.table.data();
  const std::uint64_t* zobrist = ws_.zobrist.data();
  const int stamp = ++ws_.table_stamp;
  int open_ridges = 0;
  for (const auto& [f, s] : ws_.horizon) {
    const int id = new_facet();
    Facet* facets = ws_.facets.data();  // stable: capacity reserved above
    Facet& nf = facets[id];
    const Facet& old = facets[f];
    const int kept = old.neighbour[s];
    Facet& nb = facets[kept];
    nf.vertex = old.vertex;
    nf.vertex[s] = k;
    nf.neighbour[s] = kept;
    nf.visible_mark = nf.tested_mark = -1;
    // Pencil of hyperplanes through the ridge: n' ~ h_F n_N - h_N n_F.
    const double h_old = dot(old.normal.data(), p) - old.offset;
    const double h_kept = dot(nb.normal.data(), p) - nb.offset;
    double len2 = 0.0;
    for (int i = 0; i < kDim; ++i) {
      nf.normal[i] = h_old * nb.normal[i] - h_kept * old.normal[i];
      len2 += nf.normal[i] * nf.normal[i];
    }
    const double inv = 1.0 / std::sqrt(len2);
    for (int i = 0; i < kDim; ++i) nf.normal[i] *= inv;
    // Checked against the six vertices; recomputed by QR when round-off drifted.
    if (!finish_plane(nf)) return false;
    ws_.offsets[static_cast<std::size_t>(id)] = nf.offset;
    // Re-link the kept neighbour from the removed facet to the new one.
    bool linked = false;
    for (int t = 0; t < kDim; ++t)
      if (nb.neighbour[t] == f) nb.neighbour[t] = id, linked = true;
    if (!linked) return false;
    // The other five ridges of the new facet all contain p: key each by its
    // four horizon vertices (the old facet's ridge s without vertex u) and
    // pair it with the new facet that shares it.
    std::uint64_t ridge_key = 0;
    int ridge_check = 0;
    for (int j = 0; j < kDim; ++j) ridge_key ^= zobrist[old.vertex[j]], ridge_check += old.vertex[j];
    ridge_key ^= zobrist[old.vertex[s]];
    ridge_check -= old.vertex[s];
    for (int u = 0; u < kDim; ++u) {
      if (u == s) continue;
      const int vu = nf.vertex[u];
      const std::uint64_t key = ridge_key ^ zobrist[vu];
      const int check = ridge_check - vu;
      std::size_t h = static_cast<std::size_t>(key >> 20) & mask;  // key is already random
      while (true) {
        RidgeEntry& e = table[h];
        if (e.stamp != stamp) {
          e = {key, stamp, check, id, u};
          ++open_ridges;
          break;
        }
        if (e.key == key && e.check == check) {
          if (e.facet < 0) return false;  // a third facet on one ridge: not a closed horizon
          nf.neighbour[u] = e.facet;
          facets[e.facet].neighbour[e.slot] = id;
          e.facet = -1;
          --open_ridges;
          break;
        }
        h = (h + 1) & mask;
      }
    }
  }
  if (open_ridges != 0) return false;  // a ridge without its partner
  Facet* facets = ws_.facets.data();
  for (const int f : ws_.visible) {
    facets[f].alive = false;
    ws_.offsets[static_cast<std::size_t>(f)] = std::numeric_limits<double>::infinity();
    ws_.free_slots.push_back(f);
  }
  return true;
}

Outcome IncrementalHull::run(EpsilonResult& result) {
  if (!initial_simplex()) return Outcome::RankDeficient;
  auto& facets = ws_.facets;
  for (int iteration = 0; iteration <= count_; ++iteration) {
    // Nearest facet: a flat scan of the offsets (free slots hold +inf).
    const double* offsets = ws_.offsets.data();
    const std::size_t slots = ws_.offsets.size();
    constexpr double inf = std::numeric_limits<double>::infinity();
    double lanes[4] = {inf, inf, inf, inf};  // four independent minima
    std::size_t f = 0;
    for (; f + 4 <= slots; f += 4)
      for (int l = 0; l < 4; ++l) lanes[l] = offsets[f + l] < lanes[l] ? offsets[f + l] : lanes[l];
    for (; f < slots; ++f) lanes[0] = offsets[f] < lanes[0] ? offsets[f] : lanes[0];
    const double d = std::min(std::min(lanes[0], lanes[1]), std::min(lanes[2], lanes[3]));
    int nearest = 0;
    while (offsets[nearest] != d) ++nearest;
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
