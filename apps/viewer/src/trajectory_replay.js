// The replay of a simulated trial (`inertigrasp simulate --trajectory N`):
// the object's pose over time, in the scene's frame, from the grasp's
// physics.trajectory rows, and the protocol phase at each time.
//
// Frames (simulation/simulation_options.hpp, trial_setup.cpp): a row
// [t, x, y, z, qw, qx, qy, qz] is X_HO(t), the object frame O in the hand
// (palm body) frame H. H is the grasp frame G at time 0 and is rigid with
// the palm, so the hand-frame replay keeps the gripper where the plan put
// it, at X_OG in the scene (whose frame is O at rest). The trial starts the
// object at X_HO(0) = X_GO = X_OG^-1, so the object is drawn at
//   X_scene_O(t) = X_OG * X_HO(t),
// the identity (the rest pose) at t = 0. Rows start N steps in; before the
// first one the replay interpolates from that exact time-0 pose.
import * as THREE from 'three';

import { matrixFromRows } from './scene_objects.js';

/// The rows as numbers, or an Error naming the row that is not
/// [t, x, y, z, qw, qx, qy, qz] of finite numbers with increasing t (`view`
/// refuses such plans; this guards pages written some other way).
function checkedRows(rows, what) {
  if (!Array.isArray(rows) || rows.length === 0) throw new Error(`${what}: not a non-empty list of rows`);
  let previous = -Infinity;
  for (const [i, row] of rows.entries()) {
    if (!Array.isArray(row) || row.length !== 8 || !row.every((x) => typeof x === 'number' && Number.isFinite(x)))
      throw new Error(`${what}[${i}]: not 8 finite numbers [t, x, y, z, qw, qx, qy, qz]`);
    if (row[0] < 0) throw new Error(`${what}[${i}]: time ${row[0]} is before the trial's start`);
    if (!(row[0] > previous)) throw new Error(`${what}[${i}]: time ${row[0]} is not after the previous row's ${previous}`);
    previous = row[0];
  }
  return rows;
}

/// The replay track of a grasp: times (s since the trial's start) and the
/// object's scene-frame poses there, or null when the grasp has no
/// trajectory. Throws on malformed rows.
export function readTrack(grasp, index) {
  const rows = grasp.physics && grasp.physics.trajectory;
  if (rows === undefined || rows === null) return null;
  checkedRows(rows, `grasps[${index}].physics.trajectory`);
  // X_OG as position and rotation: composing there keeps the poses rigid.
  const pOG = new THREE.Vector3(), qOG = new THREE.Quaternion(), scale = new THREE.Vector3();
  matrixFromRows(grasp.X_OG).decompose(pOG, qOG, scale);
  const times = [], positions = [], quaternions = [];
  if (rows[0][0] > 0) {
    times.push(0);
    positions.push(new THREE.Vector3());
    quaternions.push(new THREE.Quaternion());
  }
  for (const [t, x, y, z, qw, qx, qy, qz] of rows) {
    times.push(t);
    positions.push(new THREE.Vector3(x, y, z).applyQuaternion(qOG).add(pOG));
    quaternions.push(qOG.clone().multiply(new THREE.Quaternion(qx, qy, qz, qw).normalize()));
  }
  return { times, positions, quaternions, duration: times[times.length - 1] };
}

/// Index i of the segment [times[i], times[i + 1]] holding t (binary search;
/// t already clamped to the track).
function segmentOf(times, t) {
  let lo = 0, hi = times.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

/// The object's scene-frame pose at time t (clamped to [0, duration]):
/// position interpolated linearly, orientation by slerp, between the rows
/// around t. Interpolating in the scene frame equals interpolating X_HO:
/// the constant X_OG commutes with both.
export function poseAt(track, t) {
  const { times, positions, quaternions } = track;
  const time = Math.min(Math.max(t, 0), track.duration);
  const m = new THREE.Matrix4();
  if (times.length === 1) return m.compose(positions[0], quaternions[0], new THREE.Vector3(1, 1, 1));
  const i = segmentOf(times, time);
  const s = (time - times[i]) / (times[i + 1] - times[i]);
  const p = positions[i].clone().lerp(positions[i + 1], s);
  const q = new THREE.Quaternion().slerpQuaternions(quaternions[i], quaternions[i + 1], s);
  return m.compose(p, q, new THREE.Vector3(1, 1, 1));
}

/// The protocol phase at time t of a trial ("close", "settle", "gravity",
/// "lift", "shake-x", "shake-y", "shake-z", "twist", "hold"), from the
/// plan's `simulation.protocol` schedule (simulation/src/protocol.cpp) and
/// the trial's close_seconds; the reference (end of settle) is
/// close_seconds + settle_time, which the trial reaches to within a step.
/// null when the plan does not record the protocol.
export function phaseAt(simulation, physics, t) {
  const p = simulation && simulation.protocol;
  if (!p || typeof physics.close_seconds !== 'number') return null;
  if (t < physics.close_seconds) return 'close';
  const tau = t - physics.close_seconds - p.settle_time;
  if (tau < 0) return 'settle';
  const shake = p.shake_frequency > 0 ? p.shake_cycles / p.shake_frequency : 0;
  const ends = [['gravity', p.gravity_ramp_time + p.gravity_hold_time], ['lift', p.lift_time],
                ['shake-x', shake], ['shake-y', shake], ['shake-z', shake], ['twist', shake]];
  let end = 0;
  for (const [phase, length] of ends) {
    end += length;
    if (tau < end) return phase;
  }
  return 'hold';
}
