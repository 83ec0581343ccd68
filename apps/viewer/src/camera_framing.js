// Where the camera goes so that the first picture shows the whole grasp
// scene: the object, the selected gripper, the obstacles and the table. The
// view stays centred on the object (orbiting turns about it); the camera
// backs off along a fixed direction until every point to frame lies inside
// the view frustum with a margin. Things far from the object (a wall across
// the room, a floor of many metres) are clipped to a ball of radius `reach`
// around the object first, so they cannot shrink it to a dot.
import * as THREE from 'three';

/// The part of `box` inside the cube of half-side `reach` about `center`
/// (empty when they do not meet).
export function clipBox(box, center, reach) {
  const cube = new THREE.Box3(center.clone().subScalar(reach), center.clone().addScalar(reach));
  return box.clone().intersect(cube);
}

/// The corners of `box`, each moved towards `center` until it is at most
/// `reach` away (so everything framed lies within a ball of radius `reach`:
/// the object, of radius r, then spans at least r / reach of the view).
export function boundedCorners(box, center, reach) {
  return boxCorners(box).map((p) => {
    const d = p.clone().sub(center);
    return d.length() > reach ? center.clone().addScaledVector(d, reach / d.length()) : p;
  });
}

export function boxCorners(box) {
  if (box.isEmpty()) return [];
  const out = [];
  for (const x of [box.min.x, box.max.x])
    for (const y of [box.min.y, box.max.y])
      for (const z of [box.min.z, box.max.z]) out.push(new THREE.Vector3(x, y, z));
  return out;
}

/// The distance from `target` along the unit `direction` at which a
/// perspective camera (vertical field of view `fovDegrees`, `aspect` =
/// width / height, up vector `up`) looking at `target` sees every point with
/// `margin` (0.1: a tenth of the half-view kept free), and at least
/// `minDistance`.
export function framingDistance({ target, direction, up, fovDegrees, aspect, points, margin, minDistance }) {
  const back = direction.clone().normalize();
  const right = new THREE.Vector3().crossVectors(up, back).normalize();
  const upward = new THREE.Vector3().crossVectors(back, right);
  const tanV = Math.tan(THREE.MathUtils.degToRad(fovDegrees) / 2) * (1 - margin);
  const tanH = tanV * aspect;
  let distance = minDistance;
  for (const p of points) {
    const d = p.clone().sub(target);
    // In view coordinates the point is at depth D - d.back; it is inside the
    // frustum when |d.right| <= depth tanH and |d.upward| <= depth tanV.
    const along = d.dot(back);
    distance = Math.max(distance, along + Math.abs(d.dot(right)) / tanH, along + Math.abs(d.dot(upward)) / tanV);
  }
  return distance;
}
