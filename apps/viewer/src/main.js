// The inertigrasp grasp viewer: renders the plan inlined in the page (see
// scene_data.js) with three.js and lists its grasps best quality first;
// clicking a row moves the gripper there and shows that grasp's metrics.
//
// For tests and scripts the page exposes window.inertigraspViewer:
//   ready (first frame drawn), error (message or null), graspCount,
//   order (plan.grasps indices in list order), selected (plan.grasps index or
//   -1), select(index), gripperMatrix() (X_OG of the drawn gripper, 16
//   numbers row-major, null without grasps), frames (frames drawn),
//   partNames() (names of every named scene node) and cone(k) (apex and rim
//   points, object frame, of contact k's drawn friction cone, and the edge
//   forces it drew with their source: 'plan' = contacts[].cone_edges),
//   ghosts (the "show all grasps" option is on), setGhosts(on),
//   ghostMatrices() ({plan.grasps index: X_OG row-major} of the ghost
//   grippers drawn), opacities() ({selected, ghosts: [...]} of the gripper
//   materials), framing (the first view's candidate directions and the
//   distance each needs) and project(points) (object-frame points to the
//   camera's normalised device coordinates, inside the view when x and y
//   are in [-1, 1]).
// A grasp with physics.trajectory (`simulate --trajectory N`) gets the
// replay control (replay_control.js, frames in trajectory_replay.js):
//   trajectoryDuration() (s, null without a trajectory), replayAt(t) (moves
//   the object to time t of the trial; its scene-frame matrix, 16 numbers
//   row-major, null without a trajectory), replayTime, objectMatrix() (the
//   object's matrix now, the identity at rest) and replayPlay(on).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

import { graspsByQuality, readScene } from './scene_data.js';
import { boundedCorners, clipBox, framingDistance } from './camera_framing.js';
import { replayControl } from './replay_control.js';
import { readTrack } from './trajectory_replay.js';
import { COLORS, GRIPPER_OPACITY, SOLID_OPACITY, contactsGroup, disposeGroup, gripperGroup, inertiaFrame, matrixFromRows,
         setGroupOpacity, tablePlane, triangleMesh }
  from './scene_objects.js';

const state = { ready: false, error: null, graspCount: 0, order: [], selected: -1, frames: 0,
                select: () => {}, gripperMatrix: () => null, partNames: () => [], cone: () => null,
                ghosts: false, setGhosts: () => {}, ghostMatrices: () => ({}), opacities: () => ({}), project: () => [],
                trajectoryDuration: () => null, replayAt: () => null, replayTime: 0, objectMatrix: () => null,
                replayPlay: () => {} };
window.inertigraspViewer = state;

function fail(message) {
  state.error = message;
  const box = document.getElementById('message');
  box.textContent = message;
  box.className = 'error';
  console.error(`inertigrasp viewer: ${message}`);
}

function formatNumber(x) {
  if (typeof x !== 'number') return String(x);
  if (x === 0) return '0';
  const a = Math.abs(x);
  return a >= 1e4 || a < 1e-3 ? x.toExponential(3) : x.toPrecision(4);
}

/// Matrix4.elements is column-major; the plan's matrices (and the page's
/// interface) are row-major.
function rowMajor(matrix) {
  const e = matrix.elements;
  return [0, 1, 2, 3].flatMap((r) => [e[r], e[r + 4], e[r + 8], e[r + 12]]);
}

function cell(row, text, className) {
  const td = document.createElement('td');
  td.textContent = text;
  if (className) td.className = className;
  row.appendChild(td);
}

function describe(plan) {
  const o = plan.object;
  const c = plan.conventions;
  document.getElementById('title').textContent = o.file;
  document.title = `inertigrasp: ${o.file}`;
  const mu = plan.grasps.length && plan.grasps[0].contacts.length ? plan.grasps[0].contacts[0].mu : null;
  document.getElementById('summary').textContent =
    `${o.facets} facets, scale ${formatNumber(o.scale)}; gripper ${plan.gripper}; generator ${plan.generator}; ` +
    `ranked by ${plan.metric} (${plan.metric_higher_is_better ? 'higher' : 'lower'} is better); ` +
    `cones: ${c.edges} edges${mu === null ? '' : `, mu ${mu}`}; ${plan.grasps.length} grasps. ` +
    'Centre of mass: black dot; principal axes (moments ascending): red, green, blue.';
}

function showDetails(plan, index) {
  const box = document.getElementById('details');
  box.replaceChildren();
  if (index < 0) {
    box.textContent = 'The plan has no grasps.';
    return;
  }
  const g = plan.grasps[index];
  const table = document.createElement('table');
  const add = (name, value) => {
    const row = table.insertRow();
    cell(row, name);
    cell(row, value, 'num');
  };
  add('candidate', g.candidate);
  add(`score (${plan.metric})`, formatNumber(g.score));
  for (const [id, value] of Object.entries(g.metrics || {})) add(id, formatNumber(value));
  for (const [id, value] of Object.entries(g.closure || {})) add(`closure ${id}`, value ? 'yes' : 'no');
  add('position (m)', g.position.map(formatNumber).join(', '));
  add('quat wxyz', g.quat_wxyz.map((x) => x.toFixed(4)).join(', '));
  add('contacts', g.contacts.length);
  if (g.origin) add('origin', `${g.origin.generator} axis ${g.origin.axis} sample ${g.origin.sample}`);
  if (g.refinement) add('refined', `${formatNumber(g.refinement.quality_before)} → ${formatNumber(g.refinement.quality_after)}`);
  box.appendChild(table);
}

function main() {
  const { plan, object, obstacles } = readScene(document);
  describe(plan);
  const order = graspsByQuality(plan);
  state.graspCount = plan.grasps.length;
  state.order = order;

  const container = document.getElementById('view');
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    fail(`WebGL is not available in this browser (${e.message})`);
    return;
  }
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setClearColor(COLORS.background);
  container.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 1.4));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  scene.add(sun);

  // What is rigid with the object (its mesh, inertial frame and the planned
  // contacts on it) hangs under one group that a trial's replay moves; at
  // rest its matrix is the identity (the scene frame is the object's).
  const objectPose = new THREE.Group();
  objectPose.name = 'object pose';
  objectPose.matrixAutoUpdate = false;
  scene.add(objectPose);
  const objectMesh = triangleMesh(object.positions, object.indices, COLORS.object, 'object');
  objectPose.add(objectMesh);
  const sphere = objectMesh.geometry.boundingSphere;
  const radius = Math.max(sphere.radius, 1e-6);
  objectMesh.geometry.computeBoundingBox();
  const objectBox = objectMesh.geometry.boundingBox.clone();
  const obstacleBoxes = [];
  for (const [i, o] of obstacles.entries()) {
    const mesh = triangleMesh(o.positions, o.indices, COLORS.obstacle, `obstacle ${i} ${o.name}`);
    mesh.matrixAutoUpdate = false;
    mesh.matrix.copy(matrixFromRows(o.X_OB));
    mesh.updateMatrixWorld(true);
    obstacleBoxes.push(new THREE.Box3().setFromObject(mesh));
    scene.add(mesh);
  }
  if (plan.object.center_of_mass && plan.object.principal_axes)
    objectPose.add(inertiaFrame(plan.object.center_of_mass, plan.object.principal_axes, radius * 0.7, radius * 0.02));
  const tableHeight = plan.environment ? plan.environment.table_height : null;

  // Camera: z_O up (the table's normal), looking at the object's bounding
  // sphere from the front-right; placed once the best gripper is drawn.
  const FOV = 35;
  const camera = new THREE.PerspectiveCamera(FOV, 1, radius * 0.01, radius * 200);
  camera.up.set(0, 0, 1);
  const viewDirection = new THREE.Vector3(1.0, -1.4, 0.9).normalize();
  camera.position.copy(sphere.center).addScaledVector(viewDirection, radius * 5.5);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(sphere.center);
  controls.update();

  const coneHeight = radius * 0.35;
  const markerRadius = radius * 0.035;
  let gripper = null, contacts = null, ghosts = null;
  const ghostToggle = document.getElementById('show-all');

  const resize = () => {
    const w = Math.max(container.clientWidth, 1), h = Math.max(container.clientHeight, 1);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  };
  const render = () => {
    sun.position.copy(camera.position).add(new THREE.Vector3(0, 0, radius * 3));
    renderer.render(scene, camera);
    state.frames += 1;
  };

  const tracks = plan.grasps.map((g, i) => readTrack(g, i));
  const replay = replayControl(document, (matrix) => {
    objectPose.matrix.copy(matrix);
    objectPose.matrixWorldNeedsUpdate = true;
  }, render);

  const rows = [];
  const tbody = document.querySelector('#grasp-list tbody');
  for (const [rank, index] of order.entries()) {
    const g = plan.grasps[index];
    const row = document.createElement('tr');
    row.dataset.grasp = String(index);
    cell(row, String(rank + 1));
    cell(row, formatNumber(g.score), 'num');
    cell(row, String(g.candidate), 'num');
    cell(row, g.origin ? `${g.origin.generator} axis ${g.origin.axis}` : '');
    row.addEventListener('click', () => state.select(index));
    tbody.appendChild(row);
    rows[index] = row;
  }

  state.select = (index) => {
    if (!Number.isInteger(index) || index < 0 || index >= plan.grasps.length) return;
    const g = plan.grasps[index];
    if (!g.gripper_body) {
      fail(`grasp ${index} has no gripper_body (plan JSON written by an older inertigrasp?)`);
      return;
    }
    for (const group of [gripper, contacts])
      if (group) {
        group.removeFromParent();
        disposeGroup(group);
      }
    gripper = gripperGroup(g.gripper_body);
    gripper.matrix.copy(matrixFromRows(g.X_OG));
    contacts = contactsGroup(g.contacts, plan.conventions, coneHeight, markerRadius);
    scene.add(gripper);
    objectPose.add(contacts);
    if (state.selected >= 0 && rows[state.selected]) rows[state.selected].classList.remove('selected');
    rows[index].classList.add('selected');
    state.selected = index;
    showDetails(plan, index);
    replay.load(tracks[index], g.physics, plan.simulation);
    drawGhosts();
    render();
  };
  state.trajectoryDuration = () => (replay.track ? replay.track.duration : null);
  state.replayAt = (t) => {
    const m = replay.seek(t);
    return m ? rowMajor(m) : null;
  };
  Object.defineProperty(state, 'replayTime', { get: () => replay.time, enumerable: true });
  state.objectMatrix = () => rowMajor(objectPose.matrix);
  state.replayPlay = (on) => (on ? replay.play() : replay.pause());

  // "Show all grasps": every other grasp's gripper as a faint ghost, the
  // selected one then nearly opaque so that it stands out among them.
  function drawGhosts() {
    if (ghosts) {
      scene.remove(ghosts);
      disposeGroup(ghosts);
      ghosts = null;
    }
    if (gripper) setGroupOpacity(gripper, state.ghosts ? SOLID_OPACITY : GRIPPER_OPACITY);
    if (!state.ghosts) return;
    ghosts = new THREE.Group();
    ghosts.name = 'ghost grippers';
    for (const [i, g] of plan.grasps.entries()) {
      if (i === state.selected || !g.gripper_body) continue;
      const ghost = gripperGroup(g.gripper_body, true);
      ghost.name = `ghost ${i}`;
      ghost.matrix.copy(matrixFromRows(g.X_OG));
      ghosts.add(ghost);
    }
    scene.add(ghosts);
  }
  state.setGhosts = (on) => {
    state.ghosts = Boolean(on);
    if (ghostToggle) ghostToggle.checked = state.ghosts;
    drawGhosts();
    render();
  };
  if (ghostToggle) ghostToggle.addEventListener('change', () => state.setGhosts(ghostToggle.checked));
  state.opacities = () => {
    const of = (group) => {
      let o = null;
      if (group) group.traverse((node) => {
        if (o === null && node.material) o = node.material.opacity;
      });
      return o;
    };
    return { selected: of(gripper), ghosts: ghosts ? ghosts.children.map(of) : [] };
  };
  state.ghostMatrices = () => {
    const out = {};
    if (ghosts)
      for (const ghost of ghosts.children) {
        out[Number(ghost.name.split(' ')[1])] = rowMajor(ghost.matrix);
      }
    return out;
  };
  state.project = (points) => points.map((p) => new THREE.Vector3(p[0], p[1], p[2]).project(camera).toArray());
  state.gripperMatrix = () => (gripper ? rowMajor(gripper.matrix) : null);

  state.partNames = () => {
    const names = [];
    scene.traverse((node) => {
      if (node.name) names.push(node.name);
    });
    return names;
  };
  state.cone = (k) => {
    const cone = contacts && contacts.getObjectByName(`friction cone ${k}`);
    return cone ? cone.userData : null;
  };

  resize();
  if (order.length) state.select(order[0]);
  else showDetails(plan, -1);
  // What the first picture frames: the object, the best grasp's gripper,
  // the obstacles and the table under them, each clipped to a ball of
  // radius REACH about the object so that a far or huge obstacle cannot
  // shrink the object to a dot (it keeps at least a quarter of the view).
  const REACH = 4 * radius;
  const framed = objectBox.clone();
  const boxes = [objectBox];
  if (gripper) {
    gripper.updateMatrixWorld(true);
    boxes.push(clipBox(new THREE.Box3().setFromObject(gripper), sphere.center, REACH));
  }
  for (const box of obstacleBoxes) boxes.push(clipBox(box, sphere.center, REACH));
  for (const box of boxes) framed.union(box);
  if (typeof tableHeight === 'number') {
    // The table is unbounded: draw it under the framed things, a little wider.
    const margin = 0.5 * radius;
    const under = clipBox(new THREE.Box3(new THREE.Vector3(framed.min.x - margin, framed.min.y - margin, tableHeight),
                                         new THREE.Vector3(framed.max.x + margin, framed.max.y + margin, tableHeight)),
                          sphere.center, REACH + margin);
    if (!under.isEmpty()) {
      scene.add(tablePlane(tableHeight, under.min.x, under.max.x, under.min.y, under.max.y));
      boxes.push(under);
    }
  }
  // The view turns about a point at most 0.75 radius from the object's
  // centre towards the framed box's, so the object stays near the middle;
  // of the four mirror images of the default direction (from the front
  // right, front left, back right, back left, all from above) the one that
  // frames everything from closest wins (it tends to put far obstacles
  // behind the object rather than in front of it).
  const target = framed.getCenter(new THREE.Vector3()).sub(sphere.center).clampLength(0, 0.75 * radius)
    .add(sphere.center);
  const corners = boxes.flatMap((box) => boundedCorners(box, sphere.center, REACH));
  state.framing = [];
  let best = null;
  for (const [sx, sy] of [[1, 1], [-1, 1], [1, -1], [-1, -1]]) {
    const direction = new THREE.Vector3(sx * viewDirection.x, sy * viewDirection.y, viewDirection.z);
    const distance = framingDistance({ target, direction, up: camera.up, fovDegrees: FOV, aspect: camera.aspect,
                                       points: corners, margin: 0.08, minDistance: 2.5 * radius });
    if (!best || distance < 0.98 * best.distance) best = { direction, distance };
    state.framing.push({ direction: direction.toArray(), distance });
  }
  camera.position.copy(target).addScaledVector(best.direction, best.distance);
  camera.far = Math.max(camera.far, best.distance * 10);
  camera.updateProjectionMatrix();
  controls.target.copy(target);
  controls.update();
  document.getElementById('message').textContent =
    order.length ? 'drag to orbit, wheel to zoom; click a grasp in the list (or ↑/↓); g: all grasps' : 'the plan has no grasps: the object alone';
  controls.addEventListener('change', render);
  // Up/down arrows step through the list.
  window.addEventListener('keydown', (event) => {
    if (event.key === 'g' && !event.ctrlKey && !event.metaKey && !event.altKey) {
      state.setGhosts(!state.ghosts);
      return;
    }
    if (event.key !== 'ArrowDown' && event.key !== 'ArrowUp') return;
    // On the focused replay slider the arrows move the time, not the list.
    if (event.target && event.target.id === 'replay-time') return;
    const rank = order.indexOf(state.selected);
    const next = rank + (event.key === 'ArrowDown' ? 1 : -1);
    if (rank < 0 || next < 0 || next >= order.length) return;
    event.preventDefault();
    state.select(order[next]);
    rows[order[next]].scrollIntoView({ block: 'nearest' });
  });
  window.addEventListener('resize', () => {
    resize();
    render();
  });
  render();
  requestAnimationFrame(() => {
    state.ready = true;
  });
}

try {
  main();
} catch (e) {
  fail(e.message || String(e));
}
