// The wrench module's linearised friction cone (wrench/friction_cone.hpp;
// docs/conventions.md, "Contacts and friction"; docs/algorithms.md section 4:
// the pinned convention of GraspIt! and Dex-Net):
//   f_j = n + mu' (cos th_j t1 + sin th_j t2),  th_j = 2 pi j / m,
// n the unit INWARD normal, t1 = normalize(z x n) (x x n when n is parallel
// to z, |z x n| < 1e-9), t2 = n x t1, mu' = mu (inscribed) or mu / cos(pi/m)
// (circumscribed); a single edge n when mu = 0.
// Plans carry these edges per contact (contacts[].cone_edges, written by the
// planner from the same code its metrics use) and the viewer draws those;
// this copy is only for plan JSON without the key (written by hand or by an
// older inertigrasp).

function cross(a, b) {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

function normalized(a) {
  const l = Math.hypot(a[0], a[1], a[2]);
  return a.map((x) => x / l);
}

/// Edge forces [[fx, fy, fz], ...] of the cone at a contact with inward
/// normal `normal` (any length > 0), friction `mu`, `edges` = m and
/// `approximation` 'inscribed' (default) or 'circumscribed'.
export function pinnedConeEdges(normal, mu, edges, approximation) {
  const n = normalized(normal);
  if (!(mu > 0)) return [n];
  let t1 = cross([0, 0, 1], n);
  if (Math.hypot(...t1) < 1e-9) t1 = cross([1, 0, 0], n);
  t1 = normalized(t1);
  const t2 = cross(n, t1);
  const m = edges;
  const radius = approximation === 'circumscribed' ? mu / Math.cos(Math.PI / m) : mu;
  const out = [];
  for (let j = 0; j < m; ++j) {
    const theta = (2 * Math.PI * j) / m;
    const c = Math.cos(theta), s = Math.sin(theta);
    out.push([0, 1, 2].map((k) => n[k] + radius * (c * t1[k] + s * t2[k])));
  }
  return out;
}
