// The replay control under the view (page.html's #replay): play/pause, a
// time slider, the time and protocol phase, and the trial's outcome. It
// shows only while the selected grasp has a physics.trajectory; it moves
// the object (the caller's `place(matrix)`) along trajectory_replay.js's
// track and asks for a frame (`render`) after each move.
import * as THREE from 'three';

import { phaseAt, poseAt } from './trajectory_replay.js';

function formatSeconds(t) {
  return `${t.toFixed(3)} s`;
}

/// "held" or "lost at t s (phase)", with the largest slips since the
/// reference (mm and degrees, as `simulate` prints them).
export function outcomeText(physics) {
  const held = physics.success ? 'held' : typeof physics.time_of_loss === 'number'
    ? `lost at ${formatSeconds(physics.time_of_loss)}${physics.phase_of_loss ? ` (${physics.phase_of_loss})` : ''}`
    : `not held (${physics.status || 'unknown status'})`;
  const mm = typeof physics.slip_translation === 'number' ? (1000 * physics.slip_translation).toFixed(2) : '?';
  const deg = typeof physics.slip_rotation === 'number' ? ((180 / Math.PI) * physics.slip_rotation).toFixed(2) : '?';
  return `${held}; largest slip ${mm} mm, ${deg}°`;
}

export function replayControl(documentRef, place, render) {
  const box = documentRef.getElementById('replay');
  const button = documentRef.getElementById('replay-play');
  const slider = documentRef.getElementById('replay-time');
  const clock = documentRef.getElementById('replay-clock');
  const outcome = documentRef.getElementById('replay-outcome');
  const self = { track: null, time: 0, playing: false };
  let physics = null, simulation = null, frame = 0, wallStart = 0, timeStart = 0;

  function showTime() {
    const phase = phaseAt(simulation, physics, self.time);
    clock.textContent = `t = ${formatSeconds(self.time)} / ${formatSeconds(self.track.duration)}` +
      (phase ? ` · ${phase}` : '');
    slider.value = String(self.time);
  }

  /// Moves the object to time t (clamped) and draws; the scene-frame
  /// matrix placed, or null without a track.
  self.seek = (t) => {
    if (!self.track) return null;
    self.time = Math.min(Math.max(Number(t) || 0, 0), self.track.duration);
    const m = poseAt(self.track, self.time);
    place(m);
    showTime();
    render();
    return m;
  };

  // Played in real time from where the slider is, stopping at the end.
  function tick(now) {
    if (!self.playing) return;
    const t = timeStart + (now - wallStart) / 1000;
    self.seek(t);
    if (t >= self.track.duration) self.pause();
    else frame = requestAnimationFrame(tick);
  }
  self.play = () => {
    if (!self.track || self.playing) return;
    if (self.time >= self.track.duration) self.seek(0);
    self.playing = true;
    button.textContent = 'pause';
    timeStart = self.time;
    wallStart = performance.now();
    frame = requestAnimationFrame(tick);
  };
  self.pause = () => {
    self.playing = false;
    cancelAnimationFrame(frame);
    button.textContent = 'play';
  };

  /// The selected grasp's track (null hides the control) and records; the
  /// object goes back to rest, paused at t = 0.
  self.load = (track, graspPhysics, planSimulation) => {
    self.pause();
    self.track = track;
    physics = graspPhysics;
    simulation = planSimulation;
    box.hidden = !track;
    if (!track) {
      self.time = 0;
      place(new THREE.Matrix4());
      return;
    }
    slider.max = String(track.duration);
    outcome.textContent = outcomeText(physics);
    self.seek(0);
  };

  button.addEventListener('click', () => (self.playing ? self.pause() : self.play()));
  slider.addEventListener('input', () => {
    self.pause();
    self.seek(Number(slider.value));
  });
  return self;
}
