// End-to-end test of the HTML viewer (`inertigrasp plan --html`,
// `inertigrasp view`), in Debian's headless Chromium driven by
// playwright-core. On a generated 6 x 10 x 8 cm box with an obstacle and a
// table it checks:
// - the JSON's gripper_body (frame G) placed by X_OG puts the fingertips on
//   the contacts' fingertip_center, and the environment names the obstacle;
// - both pages inline the plan (same grasps) and the object triangles (their
//   bounding box is the box's), load nothing from the network, and `view`
//   reads back the same object and obstacle as `plan --html` drew;
// - the page renders (WebGL): the screenshot is not blank (many colours) and
//   the object's blue fills part of the view's centre; every part is drawn
//   (object, table, obstacle, inertial frame, palm, fingertips, links,
//   contacts, cones) and each friction cone has its apex on the contact and
//   m rim points at atan(mu) from the outward normal; the grasp list has one
//   row per grasp, best quality first; clicking the second row selects it,
//   highlights it, moves the gripper to its X_OG (window.inertigraspViewer)
//   and changes the picture;
// - a plan without grasps renders the object alone (read from a file named
//   "odd<!--<script>name.off": the inlined JSON is escaped); `view` of a missing
//   file, of JSON without gripper_body, or naming a missing mesh exits 2 with
//   one line naming the problem;
// - the trial replay: `simulate --trajectory 20 --grasps 1` on the plan and
//   `view` of it show the replay control for the simulated grasp only;
//   replayAt(t) puts the object at X_OG * X_HO(t) (the trajectory row at a
//   row's time, lerp and slerp between rows, the rest pose at 0: computed
//   here from the JSON), the play button and the slider move it, and a row
//   edited to a large offset moves the object by exactly that offset and
//   changes the picture; malformed rows make `view` exit 2 with one line
//   naming the grasp and the row.
// Usage (CTest): node viewer_test.js TOOL NODE_MODULES OUTPUT_DIR
// Exits 77 (skipped) when /usr/bin/chromium is absent.
'use strict';
const childProcess = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { decodePng } = require('./viewer_test_png.js');

const [tool, nodeModules, outputDir] = process.argv.slice(2).map((a) => path.resolve(a));
const CHROMIUM = '/usr/bin/chromium';
if (!tool || !nodeModules || !outputDir) {
  console.error('usage: node viewer_test.js TOOL NODE_MODULES OUTPUT_DIR');
  process.exit(2);
}
if (!fs.existsSync(CHROMIUM)) {
  console.log(`SKIP: ${CHROMIUM} is not installed (./scripts/setup installs Debian's chromium)`);
  process.exit(77);
}
const { chromium } = require(path.join(nodeModules, 'playwright-core'));

const failures = [];
function check(condition, message) {
  if (!condition) {
    failures.push(message);
    console.log(`FAIL: ${message}`);
  }
}

function run(...args) {
  const r = childProcess.spawnSync(tool, args, { encoding: 'utf8', timeout: 300000 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

function boxOff(sx, sy, sz, cx = 0, cy = 0, cz = 0) {
  const v = [];
  for (let i = 0; i < 8; ++i)
    v.push([cx + ((i & 1 ? 1 : -1) * sx) / 2, cy + ((i & 2 ? 1 : -1) * sy) / 2, cz + ((i & 4 ? 1 : -1) * sz) / 2]);
  const f = [[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4],
             [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]];
  return ['OFF', '8 12 0', ...v.map((p) => p.join(' ')), ...f.map((t) => `3 ${t.join(' ')}`)].join('\n') + '\n';
}

function apply(X, p) {
  return [0, 1, 2].map((r) => X[r][0] * p[0] + X[r][1] * p[1] + X[r][2] * p[2] + X[r][3]);
}

const near = (a, b, tol) => a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) <= tol);

/// Row-major 4x4 products and poses, written here independently of the page.
function matMul(A, B) {
  return A.map((row) => [0, 1, 2, 3].map((c) => row.reduce((acc, x, k) => acc + x * B[k][c], 0)));
}
function poseMatrix(p, q) {
  const n = Math.hypot(...q);
  const [w, x, y, z] = q.map((v) => v / n);
  return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), p[0]],
          [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), p[1]],
          [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y), p[2]],
          [0, 0, 0, 1]];
}
/// Shortest-arc slerp of (w, x, y, z) quaternions.
function slerp(a, b, s) {
  let dot = a.reduce((acc, x, i) => acc + x * b[i], 0);
  const bb = dot < 0 ? b.map((x) => -x) : b;
  dot = Math.abs(dot);
  if (dot > 1 - 1e-12) return a.map((x, i) => x + s * (bb[i] - x));
  const th = Math.acos(dot);
  return a.map((x, i) => (Math.sin((1 - s) * th) * x + Math.sin(s * th) * bb[i]) / Math.sin(th));
}
/// The object's pose in the scene (frame O at rest) at a trajectory row
/// [t, x, y, z, qw, qx, qy, qz] = X_HO: X_OG * X_HO, flattened row-major.
function rowPose(X_OG, row) {
  return matMul(X_OG, poseMatrix(row.slice(1, 4), row.slice(4, 8))).flat();
}
const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/// The wrench module's pinned friction cone edges, written again from
/// docs/algorithms.md section 4 (independent of the viewer's friction_cone.js):
/// f_j = n + mu (cos th_j t1 + sin th_j t2), th_j = 2 pi j / m, n the unit
/// inward normal, t1 = normalize(z x n) (x x n when n is parallel to z),
/// t2 = n x t1; inscribed.
function expectedConeEdges(normal, mu, m) {
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const unit = (a) => a.map((x) => x / Math.hypot(...a));
  const n = unit(normal);
  let t1 = cross([0, 0, 1], n);
  if (Math.hypot(...t1) < 1e-9) t1 = cross([1, 0, 0], n);
  t1 = unit(t1);
  const t2 = cross(n, t1);
  return Array.from({ length: m }, (_, j) =>
    n.map((x, k) => x + mu * (Math.cos((2 * Math.PI * j) / m) * t1[k] + Math.sin((2 * Math.PI * j) / m) * t2[k])));
}

/// Checks the cone the page drew for contact k of grasp g: apex on the
/// contact, the edge forces the expected ones, and rim point j on the line
/// through the contact along -f_j (outside the object), at atan(mu) from the
/// outward normal.
async function checkDrawnCone(page, what, k, c, expectedEdges, source) {
  const cone = await page.evaluate((i) => window.inertigraspViewer.cone(i), k);
  check(cone && near(cone.apex, c.position, 1e-6), `${what} cone ${k}: apex ${cone && cone.apex} is not the contact`);
  if (!cone) return;
  check(cone.source === source, `${what} cone ${k}: edges from ${cone.source} (expected ${source})`);
  check(cone.rim.length === expectedEdges.length && cone.edges.length === expectedEdges.length &&
        cone.edges.every((f, j) => near(f, expectedEdges[j], 1e-9)),
        `${what} cone ${k}: drew edges ${JSON.stringify(cone.edges)}, expected ${JSON.stringify(expectedEdges)}`);
  const n = Math.hypot(...c.normal);
  for (const [j, r] of cone.rim.entries()) {
    const d = r.map((x, i) => x - cone.apex[i]);
    const f = expectedEdges[j] || [0, 0, 0];
    const along = -d.reduce((acc, x, i) => acc + x * f[i], 0) / (Math.hypot(...d) * Math.hypot(...f));
    check(along > 1 - 1e-9, `${what} cone ${k}: rim point ${j} is not along -f_${j} (cosine ${along})`);
    const cosine = -d.reduce((acc, x, i) => acc + x * c.normal[i], 0) / (Math.hypot(...d) * n);
    check(Math.abs(Math.acos(Math.min(1, cosine)) - Math.atan(c.mu)) < 1e-4,
          `${what} cone ${k}: rim point at ${Math.acos(cosine)} rad from the outward normal, atan(mu) = ${Math.atan(c.mu)}`);
  }
}

/// The scene JSON a page inlines, with its mesh buffers decoded.
function pageScene(html) {
  const m = html.match(/<script type="application\/json" id="inertigrasp-scene">([\s\S]*?)<\/script>/);
  if (!m) return null;
  const scene = JSON.parse(m[1]);
  const floats = (b64) => {
    const bytes = Buffer.from(b64, 'base64');
    return new Float32Array(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length));
  };
  scene.objectPositions = floats(scene.object.positions);
  scene.obstaclePositions = scene.obstacles.map((o) => floats(o.positions));
  return scene;
}

function boundingSize(positions) {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; ++i) {
    lo[i % 3] = Math.min(lo[i % 3], positions[i]);
    hi[i % 3] = Math.max(hi[i % 3], positions[i]);
  }
  return hi.map((h, k) => h - lo[k]);
}

/// The 8 corners of the axis-aligned bounding box of x,y,z positions.
function boxCornersOf(positions) {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; ++i) {
    lo[i % 3] = Math.min(lo[i % 3], positions[i]);
    hi[i % 3] = Math.max(hi[i % 3], positions[i]);
  }
  return Array.from({ length: 8 }, (_, i) => [i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]]);
}

/// The height of the object's bounding box in the view, as a fraction of the
/// view's height (NDC spans 2).
async function objectViewHeight(page, positions) {
  const q = await page.evaluate((p) => window.inertigraspViewer.project(p), boxCornersOf(positions));
  return (Math.max(...q.map((v) => v[1])) - Math.min(...q.map((v) => v[1]))) / 2;
}

/// Pixel statistics of a decoded screenshot inside a rectangle.
function regionStats(png, x0, y0, x1, y1) {
  const colours = new Set();
  let blue = 0, brown = 0, total = 0;
  [x0, y0, x1, y1] = [x0, y0, x1, y1].map(Math.round);
  for (let y = Math.max(0, y0); y < Math.min(png.height, y1); ++y)
    for (let x = Math.max(0, x0); x < Math.min(png.width, x1); ++x) {
      const i = 3 * (y * png.width + x);
      const r = png.rgb[i], g = png.rgb[i + 1], b = png.rgb[i + 2];
      colours.add((r << 16) | (g << 8) | b);
      // The object's colour 0x3d7fd6 under any lighting: blue well above red.
      if (b > r + 60 && b > g + 20) ++blue;
      // The obstacles' 0xa0784f under any lighting: b/r about 0.5 and g/r
      // about 0.75 (the cones' yellow has b/r < 0.1, the table and the
      // gripper are greys, the contacts red with g ~ b).
      if (r > 40 && g / r > 0.6 && g / r < 0.88 && b / r > 0.3 && b / r < 0.65) ++brown;
      ++total;
    }
  return { colours: colours.size, blueFraction: blue / Math.max(total, 1), brownPixels: brown };
}

function differingPixels(a, b) {
  if (a.width !== b.width || a.height !== b.height) return Infinity;
  let n = 0;
  for (let i = 0; i < a.width * a.height; ++i)
    if (Math.abs(a.rgb[3 * i] - b.rgb[3 * i]) + Math.abs(a.rgb[3 * i + 1] - b.rgb[3 * i + 1]) +
        Math.abs(a.rgb[3 * i + 2] - b.rgb[3 * i + 2]) > 24) ++n;
  return n;
}

async function openPage(context, file) {
  const page = await context.newPage();
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  const consoleErrors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') consoleErrors.push(m.text());
  });
  page.on('pageerror', (e) => consoleErrors.push(e.message));
  await page.goto(`file://${file}`);
  await page.waitForFunction(() => window.inertigraspViewer && (window.inertigraspViewer.ready ||
                                                                window.inertigraspViewer.error), null,
                             { timeout: 60000 });
  return { page, requests, consoleErrors };
}

/// The trial replay (see the header): simulates the plan's first grasp with
/// a trajectory, views it, and checks the control and the object's poses.
async function checkReplay(context, plan, tmp, write, canvas) {
  const planFile = write('replay_plan.json', JSON.stringify(plan));
  const simulatedFile = path.join(tmp, 'simulated.json');
  const simulated = run('simulate', planFile, '--trajectory', '20', '--grasps', '1', '--json', simulatedFile, '--quiet');
  check(simulated.code === 0, `simulate --trajectory: exit ${simulated.code} ${simulated.stderr}`);
  if (simulated.code !== 0) return;
  const sim = JSON.parse(fs.readFileSync(simulatedFile, 'utf8'));
  const g = sim.grasps[0], rows = g.physics && g.physics.trajectory;
  check(Array.isArray(rows) && rows.length >= 3 && sim.grasps.slice(1).every((o) => !o.physics),
        'simulate --grasps 1 --trajectory 20: a trajectory on grasp 0 alone');
  if (!Array.isArray(rows) || rows.length < 3) return;
  const last = rows[rows.length - 1];
  // The frames against the simulator: the trial starts the object at
  // X_HO = X_OG^-1 and the fingers reach it only later, so the first row
  // (20 steps in) puts the object at its rest pose.
  check(near(rowPose(g.X_OG, rows[0]), IDENTITY, 1e-6),
        `X_OG * the first row ${rowPose(g.X_OG, rows[0])} is not the rest pose (the hand frame is not G at time 0?)`);
  const html = path.join(tmp, 'replay.html');
  const viewed = run('view', simulatedFile, '--html', html);
  check(viewed.code === 0, `view of a simulated plan: exit ${viewed.code} ${viewed.stderr}`);
  if (viewed.code !== 0) return;

  const { page, consoleErrors } = await openPage(context, html);
  const viewer = (f, arg) => page.evaluate(f, arg);
  await viewer(() => window.inertigraspViewer.select(0));
  const shown = await viewer(() => ({ error: window.inertigraspViewer.error,
                                      hidden: document.getElementById('replay').hidden,
                                      duration: window.inertigraspViewer.trajectoryDuration(),
                                      outcome: document.getElementById('replay-outcome').textContent }));
  check(shown.error === null && consoleErrors.length === 0, `replay page: ${shown.error} ${consoleErrors.join(' | ')}`);
  check(!shown.hidden && shown.duration === last[0], `replay control: ${JSON.stringify(shown)} (duration ${last[0]})`);
  const slip = `${(1000 * g.physics.slip_translation).toFixed(2)} mm`;
  check(shown.outcome.startsWith(g.physics.success ? 'held' : 'lost at') && shown.outcome.includes(slip),
        `replay outcome "${shown.outcome}" (success ${g.physics.success}, slip ${slip})`);

  // Poses: rest at 0, each row at its time, lerp/slerp between rows.
  const at = (t) => viewer((time) => window.inertigraspViewer.replayAt(time), t);
  const rest = await at(0);
  check(rest && near(rest, IDENTITY, 1e-12), `replayAt(0) ${rest} is not the rest pose`);
  const end = await at(last[0]);
  check(end && near(end, rowPose(g.X_OG, last), 1e-6), `replayAt(t_end) ${end}, expected ${rowPose(g.X_OG, last)}`);
  const k = Math.floor(rows.length / 2), s = 0.3;
  const a = rows[k], b = rows[k + 1];
  const between = [a[0] + s * (b[0] - a[0]), ...a.slice(1, 4).map((x, i) => x + s * (b[i + 1] - x)),
                   ...slerp(a.slice(4, 8), b.slice(4, 8), s)];
  const mid = await at(between[0]);
  check(mid && near(mid, rowPose(g.X_OG, between), 1e-6), `replayAt between rows ${k} and ${k + 1}: ${mid}`);
  const clock = await viewer(() => document.getElementById('replay-clock').textContent);
  check(/^t = \d+\.\d{3} s \/ \d+\.\d{3} s · [a-z-]+$/.test(clock), `replay clock "${clock}"`);

  // The play button advances the time; the slider sets it.
  await at(0);
  await page.click('#replay-play');
  await page.waitForTimeout(400);
  const played = await viewer(() => ({ t: window.inertigraspViewer.replayTime,
                                       label: document.getElementById('replay-play').textContent }));
  await page.click('#replay-play');
  check(played.t > 0 && played.label === 'pause', `after play: ${JSON.stringify(played)}`);
  const slid = await viewer((t) => {
    const slider = document.getElementById('replay-time');
    slider.value = String(t);
    slider.dispatchEvent(new Event('input'));
    return { t: window.inertigraspViewer.replayTime, matrix: window.inertigraspViewer.objectMatrix() };
  }, rows[1][0]);
  check(Math.abs(slid.t - rows[1][0]) < 1e-12 && near(slid.matrix, rowPose(g.X_OG, rows[1]), 1e-6),
        `the slider at row 1's time: ${JSON.stringify(slid)}`);

  // A grasp without a trajectory: no control, the object at rest.
  await viewer(() => window.inertigraspViewer.select(1));
  const other = await viewer(() => ({ hidden: document.getElementById('replay').hidden,
                                      duration: window.inertigraspViewer.trajectoryDuration(),
                                      at: window.inertigraspViewer.replayAt(0.5),
                                      matrix: window.inertigraspViewer.objectMatrix() }));
  check(other.hidden && other.duration === null && other.at === null && near(other.matrix, IDENTITY, 0),
        `grasp without a trajectory: ${JSON.stringify(other)}`);
  await page.close();

  // The last row moved by a large offset in the hand frame: the object
  // moves by exactly R_OG * offset, and the picture changes.
  const offset = [0.03, -0.02, 0.015];
  const edited = JSON.parse(JSON.stringify(sim));
  const editedLast = edited.grasps[0].physics.trajectory[rows.length - 1];
  for (let i = 0; i < 3; ++i) editedLast[i + 1] += offset[i];
  const editedHtml = path.join(tmp, 'replay_edited.html');
  const editedRun = run('view', write('replay_edited.json', JSON.stringify(edited)), '--html', editedHtml);
  check(editedRun.code === 0, `view of an edited trajectory: exit ${editedRun.code} ${editedRun.stderr}`);
  if (editedRun.code !== 0) return;
  const opened = await openPage(context, editedHtml);
  await opened.page.evaluate(() => window.inertigraspViewer.select(0));
  const still = decodePng(await opened.page.screenshot({ path: path.join(outputDir, 'viewer_replay_start.png') }));
  const moved = await opened.page.evaluate((t) => window.inertigraspViewer.replayAt(t), last[0]);
  const movedShot = decodePng(await opened.page.screenshot({ path: path.join(outputDir, 'viewer_replay_end.png') }));
  check(moved && near(moved, rowPose(g.X_OG, editedLast), 1e-6), `edited row: replayAt(t_end) ${moved}`);
  const shift = moved ? [3, 7, 11].map((i) => moved[i] - end[i]) : [];
  const expectedShift = [0, 1, 2].map((r) => g.X_OG[r].slice(0, 3).reduce((acc, x, c) => acc + x * offset[c], 0));
  check(near(shift, expectedShift, 1e-6), `the edited row moved the object by ${shift}, expected ${expectedShift}`);
  const changed = differingPixels(still, movedShot);
  console.log(`replay: the edited row's offset changed ${changed} pixels`);
  check(changed > 500, `the object's replayed offset changed only ${changed} pixels`);
  await opened.page.close();
}

async function main() {
  fs.mkdirSync(outputDir, { recursive: true });
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'inertigrasp-viewer-'));
  const write = (name, text) => {
    const p = path.join(tmp, name);
    fs.writeFileSync(p, text);
    return p;
  };
  // Half size in the file: --longest-side 0.1 scales it to 6 x 10 x 8 cm,
  // which `view` must reproduce from the recorded object.scale.
  const box = write('box.off', boxOff(0.03, 0.05, 0.04));
  const wall = write('wall.off', boxOff(0.01, 0.30, 0.20));
  const planJson = path.join(tmp, 'plan.json'), planHtml = path.join(tmp, 'plan.html');
  const planned = run('plan', box, '--longest-side', '0.1', '--grasps', '6', '--obstacle', wall, '--obstacle-pose', '0.25,0,0',
                      '--table-height', '-0.045', '--json', planJson, '--html', planHtml, '--quiet');
  check(planned.code === 0, `plan --html exit ${planned.code}: ${planned.stderr}`);
  if (planned.code !== 0) return;
  const plan = JSON.parse(fs.readFileSync(planJson, 'utf8'));
  check(plan.grasps.length >= 2, `the plan has ${plan.grasps.length} grasps, the test needs 2`);

  // The JSON's viewer keys, against the grasp's own fingertip centres.
  check(plan.environment && plan.environment.obstacles.length === 1 &&
        plan.environment.obstacles[0].file === wall && near(plan.environment.obstacles[0].X_OB[0], [1, 0, 0, 0.25], 0),
        `environment.obstacles ${JSON.stringify(plan.environment && plan.environment.obstacles)}`);
  check(plan.environment.table_height === -0.045, `environment.table_height ${plan.environment.table_height}`);
  for (const [i, g] of plan.grasps.entries()) {
    const body = g.gripper_body;
    check(body && body.fingertips.length === g.contacts.length && body.links.length === g.contacts.length,
          `grasp ${i}: gripper_body has one fingertip and link per contact`);
    for (const [k, tip] of body.fingertips.entries())
      check(near(apply(g.X_OG, tip.center), g.contacts[k].fingertip_center, 1e-9),
            `grasp ${i} fingertip ${k}: X_OG * center_G ${apply(g.X_OG, tip.center)} is not fingertip_center ` +
            `${g.contacts[k].fingertip_center}`);
    check(near(body.links[0].a, body.fingertips[0].center, 1e-12), `grasp ${i}: link 0 rises from fingertip 0`);
    check(body.palm.half_extents.every((h) => h > 0), `grasp ${i}: palm half extents > 0`);
    // The cone edges the planner used, against the pinned convention.
    for (const [k, c] of g.contacts.entries()) {
      const expected = expectedConeEdges(c.normal, c.mu, plan.conventions.edges);
      check(Array.isArray(c.cone_edges) && c.cone_edges.length === expected.length &&
            c.cone_edges.every((f, j) => near(f, expected[j], 1e-12)),
            `grasp ${i} contact ${k}: cone_edges ${JSON.stringify(c.cone_edges)}, expected ${JSON.stringify(expected)}`);
    }
  }
  check(plan.conventions.cone === 'inscribed', `conventions.cone ${plan.conventions.cone}`);

  // `view` of the JSON writes the same scene.
  const viewHtml = path.join(tmp, 'view.html');
  const viewed = run('view', planJson, '--html', viewHtml);
  check(viewed.code === 0, `view exit ${viewed.code}: ${viewed.stderr}`);
  const pages = { plan: fs.readFileSync(planHtml, 'utf8'), view: fs.readFileSync(viewHtml, 'utf8') };
  const scenes = {};
  for (const [name, html] of Object.entries(pages)) {
    check(!/<script[^>]+src=|<link[^>]+href=/i.test(html), `${name}.html refers to an outside script or style`);
    const scene = pageScene(html);
    check(scene !== null, `${name}.html has no inertigrasp-scene data`);
    if (!scene) continue;
    scenes[name] = scene;
    check(scene.plan.grasps.length === plan.grasps.length &&
          scene.plan.grasps.every((g, i) => near(g.X_OG.flat(), plan.grasps[i].X_OG.flat(), 1e-12)),
          `${name}.html: the inlined plan's grasps are the JSON's`);
    check(near(boundingSize(scene.objectPositions), [0.06, 0.10, 0.08], 1e-6),
          `${name}.html: object bounding box ${boundingSize(scene.objectPositions)} (expected 0.06 0.1 0.08)`);
    check(scene.obstacles.length === 1 && near(boundingSize(scene.obstaclePositions[0]), [0.01, 0.30, 0.20], 1e-6),
          `${name}.html: one 1 x 30 x 20 cm obstacle`);
  }

  if (scenes.plan && scenes.view) {
    const a = scenes.plan, b = scenes.view;
    check(a.object.indices === b.object.indices && a.objectPositions.length === b.objectPositions.length &&
          a.objectPositions.every((x, i) => Math.abs(x - b.objectPositions[i]) <= 1e-7),
          'view re-reads the same object triangles as plan --html drew');
    check(a.obstacles[0].positions === b.obstacles[0].positions, 'view re-reads the same obstacle');
  }

  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'inertigrasp-chromium-'));
  // The flags of the environment notes for Debian's chromium as root on a
  // closed network; WebGL comes from SwiftShader (software), asked for
  // explicitly since Chromium deprecates falling back to it silently.
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 1000, height: 700 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync',
           '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  try {
    // The decoder, on a picture of one known colour.
    const probe = await context.newPage();
    await probe.setContent('<body style="margin:0;background:rgb(10,200,30)"></body>');
    const solid = decodePng(await probe.screenshot());
    let wrong = 0;
    for (let i = 0; i < solid.width * solid.height; ++i)
      if (solid.rgb[3 * i] !== 10 || solid.rgb[3 * i + 1] !== 200 || solid.rgb[3 * i + 2] !== 30) ++wrong;
    check(solid.width === 1000 && solid.height === 700 && wrong === 0,
          `PNG decoder: ${solid.width}x${solid.height}, ${wrong} pixels not rgb(10,200,30)`);
    await probe.close();

    const { page, requests, consoleErrors } = await openPage(context, viewHtml);
    const state = await page.evaluate(() => ({ ...window.inertigraspViewer }));
    check(state.error === null, `viewer error: ${state.error}`);
    const noReplay = await page.evaluate(() => ({ hidden: document.getElementById('replay').hidden,
                                                  duration: window.inertigraspViewer.trajectoryDuration() }));
    check(noReplay.hidden && noReplay.duration === null, `a plan without trajectories shows a replay: ${JSON.stringify(noReplay)}`);
    check(consoleErrors.length === 0, `console errors: ${consoleErrors.join(' | ')}`);
    check(requests.every((u) => u.startsWith('file://')) && requests.length === 1,
          `the page loaded more than itself: ${requests.join(', ')}`);
    const canvas = await page.evaluate(() => {
      const r = document.querySelector('#view canvas').getBoundingClientRect();
      return { x: r.x, y: r.y, w: r.width, h: r.height };
    });
    check(canvas.w > 300 && canvas.h > 300, `canvas ${canvas.w}x${canvas.h}`);

    const before = decodePng(await page.screenshot({ path: path.join(outputDir, 'viewer_best.png') }));
    const whole = regionStats(before, canvas.x, canvas.y, canvas.x + canvas.w, canvas.y + canvas.h);
    const centre = regionStats(before, canvas.x + canvas.w / 3, canvas.y + canvas.h / 3,
                               canvas.x + (2 * canvas.w) / 3, canvas.y + (2 * canvas.h) / 3);
    console.log(`view: ${whole.colours} distinct colours, object blue in ${centre.blueFraction.toFixed(3)} of the centre`);
    check(whole.colours > 200, `the view has only ${whole.colours} distinct colours (blank?)`);
    check(centre.blueFraction > 0.1, `the object's blue covers ${centre.blueFraction} of the view's centre`);

    // The list: one row per grasp, best first.
    const rows = await page.$$eval('#grasp-list tbody tr', (trs) => trs.map((tr) => Number(tr.dataset.grasp)));
    check(rows.length === plan.grasps.length, `${rows.length} rows for ${plan.grasps.length} grasps`);
    const sign = plan.metric_higher_is_better ? -1 : 1;
    const sorted = plan.grasps.map((_, i) => i).sort((a, b) =>
      sign * (plan.grasps[a].score - plan.grasps[b].score) || a - b);
    check(JSON.stringify(rows) === JSON.stringify(sorted), `row order ${rows} (expected ${sorted})`);
    check(state.selected === rows[0], `first selected grasp ${state.selected} (expected ${rows[0]})`);
    const matrixBefore = await page.evaluate(() => window.inertigraspViewer.gripperMatrix());

    // What is drawn: every part, and each friction cone against its closed
    // form (apex at the contact, m = conventions.edges rim points at angle
    // atan(mu) from the outward normal).
    const names = await page.evaluate(() => window.inertigraspViewer.partNames());
    const best = plan.grasps[rows[0]];
    const expected = ['object', 'table', `obstacle 0 ${wall}`, 'inertial frame', 'gripper', 'palm',
                      ...best.contacts.flatMap((_, k) => [`fingertip ${k}`, `link ${k}`, `contact ${k}`,
                                                          `friction cone ${k}`])];
    check(expected.every((n) => names.includes(n)), `drawn parts ${names} lack some of ${expected}`);
    for (const [k, c] of best.contacts.entries()) await checkDrawnCone(page, 'best grasp', k, c, c.cone_edges, 'plan');

    // The first view frames the object, the gripper and the obstacle: their
    // points project inside the view, and the obstacle's colour is seen.
    const scene0 = scenes.view || scenes.plan;
    const framedPoints = [...boxCornersOf(scene0.objectPositions), ...best.gripper_body.fingertips.map((t) =>
      apply(best.X_OG, t.center)), apply(best.X_OG, apply(best.gripper_body.palm.X_GB, [0, 0, 0]))];
    const ndc = await page.evaluate((p) => window.inertigraspViewer.project(p), framedPoints);
    check(ndc.length === framedPoints.length && ndc.every((q) => Math.abs(q[0]) <= 1 && Math.abs(q[1]) <= 1 && q[2] < 1),
          `object or gripper points outside the first view: ${JSON.stringify(ndc)}`);
    console.log(`view: ${whole.brownPixels} obstacle-coloured pixels`);
    check(whole.brownPixels > 2000, `the obstacle's colour covers only ${whole.brownPixels} pixels of the first view`);
    const objectHeight = await objectViewHeight(page, scene0.objectPositions);
    console.log(`view: the object spans ${objectHeight.toFixed(3)} of the view's height`);
    check(objectHeight > 0.15, `the object spans only ${objectHeight} of the view's height`);
    check(near(matrixBefore, plan.grasps[rows[0]].X_OG.flat(), 1e-6), 'the gripper starts at the best X_OG');

    await page.click('#grasp-list tbody tr:nth-child(2)');
    await page.waitForTimeout(300);
    const after = await page.evaluate(() => ({
      selected: window.inertigraspViewer.selected,
      matrix: window.inertigraspViewer.gripperMatrix(),
      highlighted: [...document.querySelectorAll('#grasp-list tbody tr.selected')].map((tr) => Number(tr.dataset.grasp)),
      details: document.getElementById('details').textContent,
    }));
    check(after.selected === rows[1], `after the click grasp ${after.selected} is selected (expected ${rows[1]})`);
    check(JSON.stringify(after.highlighted) === JSON.stringify([rows[1]]), `highlighted rows ${after.highlighted}`);
    check(near(after.matrix, plan.grasps[rows[1]].X_OG.flat(), 1e-6), 'the gripper moved to the second X_OG');
    check(!near(after.matrix, matrixBefore, 1e-9), 'the gripper transform did not change');
    check(after.details.includes(String(plan.grasps[rows[1]].candidate)), 'details show the second grasp');
    const clicked = decodePng(await page.screenshot({ path: path.join(outputDir, 'viewer_second.png') }));
    const changed = differingPixels(before, clicked);
    console.log(`the click changed ${changed} pixels`);
    check(changed > 500, `the picture changed in only ${changed} pixels after the click`);
    if (rows.length >= 3) {
      await page.keyboard.press('ArrowDown');
      const third = await page.evaluate(() => ({ selected: window.inertigraspViewer.selected,
                                                  matrix: window.inertigraspViewer.gripperMatrix() }));
      check(third.selected === rows[2] && near(third.matrix, plan.grasps[rows[2]].X_OG.flat(), 1e-6),
            `ArrowDown selects the third row (got grasp ${third.selected}, expected ${rows[2]})`);
    }

    // "Show all grasps": a ghost gripper at every other grasp's X_OG, the
    // selected one still drawn at its own; off again removes them.
    const ghostState = () => page.evaluate(() => ({
      on: window.inertigraspViewer.ghosts,
      checked: document.getElementById('show-all').checked,
      selected: window.inertigraspViewer.selected,
      matrix: window.inertigraspViewer.gripperMatrix(),
      ghosts: window.inertigraspViewer.ghostMatrices(),
      names: window.inertigraspViewer.partNames().filter((n) => n.startsWith('ghost')),
      opacities: window.inertigraspViewer.opacities(),
    }));
    const checkGhosts = (what, s, on) => {
      check(s.on === on && s.checked === on, `${what}: ghosts ${s.on}, checkbox ${s.checked} (expected ${on})`);
      const want = on ? plan.grasps.map((_, i) => i).filter((i) => i !== s.selected) : [];
      const got = Object.keys(s.ghosts).map(Number).sort((a, b) => a - b);
      check(JSON.stringify(got) === JSON.stringify(want), `${what}: ghosts of grasps ${got} (expected ${want})`);
      for (const i of got)
        check(near(s.ghosts[i], plan.grasps[i].X_OG.flat(), 1e-6), `${what}: ghost ${i} is not at its X_OG`);
      check(want.every((i) => s.names.includes(`ghost ${i}`)) && (on || s.names.length === 0),
            `${what}: ghost parts drawn ${s.names}`);
      check(near(s.matrix, plan.grasps[s.selected].X_OG.flat(), 1e-6), `${what}: the selected gripper left its X_OG`);
      const o = s.opacities;
      check(o.ghosts.length === want.length && o.ghosts.every((g) => g < 0.25) && (!on || o.selected >= 0.85),
            `${what}: opacities ${JSON.stringify(o)} (ghosts faint, the selected one solid)`);
    };
    const noGhosts = await ghostState();
    checkGhosts('before the toggle', noGhosts, false);
    const plain = decodePng(await page.screenshot());
    await page.click('#show-all');
    const ghostsOn = await ghostState();
    checkGhosts('all grasps shown', ghostsOn, true);
    const ghostShot = decodePng(await page.screenshot({ path: path.join(outputDir, 'viewer_ghosts.png') }));
    const ghostChange = differingPixels(plain, ghostShot);
    console.log(`showing all grasps changed ${ghostChange} pixels`);
    check(ghostChange > 500, `showing all grasps changed only ${ghostChange} pixels`);
    await page.click('#grasp-list tbody tr:nth-child(1)');
    const reselected = await ghostState();
    check(reselected.selected === rows[0], `with ghosts on, the click selected ${reselected.selected}`);
    checkGhosts('all grasps shown, first row selected', reselected, true);
    await page.click('#show-all');
    checkGhosts('toggled off', await ghostState(), false);
    await page.keyboard.press('g');
    checkGhosts('key g', await ghostState(), true);
    await page.keyboard.press('g');
    checkGhosts('key g again', await ghostState(), false);
    await page.close();

    // A plan JSON without cone_edges (hand-written, or an older tool): the
    // page draws the pinned convention itself; one normal along -z takes
    // its fallback first edge t1 = normalize(x x n) = +y: f_0 = n + mu y.
    const bare = JSON.parse(JSON.stringify(plan));
    for (const g of bare.grasps) for (const c of g.contacts) delete c.cone_edges;
    const bareBest = bare.grasps[rows[0]];
    bareBest.contacts[0].normal = [0, 0, -1];
    const bareHtml = path.join(tmp, 'bare.html');
    const bareRun = run('view', write('bare.json', JSON.stringify(bare)), '--html', bareHtml);
    check(bareRun.code === 0, `view of a plan without cone_edges: exit ${bareRun.code} ${bareRun.stderr}`);
    if (bareRun.code === 0) {
      const opened = await openPage(context, bareHtml);
      for (const [k, c] of bareBest.contacts.entries()) {
        const expected = expectedConeEdges(c.normal, c.mu, plan.conventions.edges);
        if (k === 0)
          check(near(expected[0], [0, c.mu, -1], 1e-12), `the test's own convention: f_0 ${expected[0]} for n = -z`);
        await checkDrawnCone(opened.page, 'without cone_edges', k, c, expected, 'convention');
      }
      await opened.page.close();
    }

    // A huge obstacle (a 20 x 20 m slab under the table) must not shrink the
    // object to a dot: it is clipped from the framing.
    const slab = write('slab.off', boxOff(20, 20, 0.1));
    const huge = JSON.parse(JSON.stringify(plan));
    huge.environment.obstacles = [{ file: slab, X_OB: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -0.2], [0, 0, 0, 1]] }];
    const hugeHtml = path.join(tmp, 'huge.html');
    const hugeRun = run('view', write('huge.json', JSON.stringify(huge)), '--html', hugeHtml);
    check(hugeRun.code === 0, `view with a huge obstacle: exit ${hugeRun.code} ${hugeRun.stderr}`);
    if (hugeRun.code === 0 && scenes.view) {
      const opened = await openPage(context, hugeHtml);
      const shot = decodePng(await opened.page.screenshot({ path: path.join(outputDir, 'viewer_huge_obstacle.png') }));
      const c = regionStats(shot, canvas.x + canvas.w / 3, canvas.y + canvas.h / 3,
                            canvas.x + (2 * canvas.w) / 3, canvas.y + (2 * canvas.h) / 3);
      const height = await objectViewHeight(opened.page, scenes.view.objectPositions);
      console.log(`huge obstacle: object blue in ${c.blueFraction.toFixed(3)} of the centre, ` +
                  `object spans ${height.toFixed(3)} of the view's height, ${c.brownPixels} obstacle pixels there`);
      check(c.blueFraction > 0.1 && height > 0.15,
            `huge obstacle: the object's blue covers ${c.blueFraction} of the centre, the object ${height} of the height`);
      check(regionStats(shot, canvas.x, canvas.y, canvas.x + canvas.w, canvas.y + canvas.h).brownPixels > 2000,
            'huge obstacle: its colour is not seen');
      await opened.page.close();
    }

    // A plan without grasps: the object alone, read from a file whose name
    // would end or confuse the inlined <script> if the JSON were not escaped.
    const oddName = path.join(tmp, 'odd<!--<script>name.off');
    fs.copyFileSync(box, oddName);
    const empty = { ...plan, grasps: [], object: { ...plan.object, file: oddName } };
    const emptyJson = write('empty.json', JSON.stringify(empty));
    const emptyHtml = path.join(tmp, 'empty.html');
    const emptyRun = run('view', emptyJson, '--html', emptyHtml);
    check(emptyRun.code === 0, `view of a plan without grasps: exit ${emptyRun.code} ${emptyRun.stderr}`);
    if (emptyRun.code === 0) {
      const opened = await openPage(context, emptyHtml);
      const s = await opened.page.evaluate(() => ({
        title: document.getElementById('title').textContent,
        error: window.inertigraspViewer.error,
        rows: document.querySelectorAll('#grasp-list tbody tr').length,
        matrix: window.inertigraspViewer.gripperMatrix(),
      }));
      check(s.error === null && s.rows === 0 && s.matrix === null && s.title === oddName,
            `empty plan page: ${JSON.stringify(s)}`);
      const shot = decodePng(await opened.page.screenshot({ path: path.join(outputDir, 'viewer_empty.png') }));
      const c = regionStats(shot, canvas.x + canvas.w / 3, canvas.y + canvas.h / 3,
                            canvas.x + (2 * canvas.w) / 3, canvas.y + (2 * canvas.h) / 3);
      check(c.blueFraction > 0.1, `empty plan: the object's blue covers ${c.blueFraction} of the centre`);
      await opened.page.close();
    }

    await checkReplay(context, plan, tmp, write, canvas);
  } finally {
    await context.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  }

  // Bad input: one line on stderr, exit 2.
  const bad = (what, args, pattern) => {
    const r = run(...args);
    const lines = r.stderr.trim().split('\n');
    check(r.code === 2 && lines.length === 1 && pattern.test(r.stderr),
          `${what}: exit ${r.code}, stderr ${JSON.stringify(r.stderr)}`);
  };
  bad('missing JSON', ['view', path.join(tmp, 'nothing.json'), '--html', path.join(tmp, 'x.html')], /nothing\.json/);
  const noBody = { ...plan, grasps: plan.grasps.map(({ gripper_body, ...rest }) => rest) };
  bad('no gripper_body', ['view', write('nobody.json', JSON.stringify(noBody)), '--html', path.join(tmp, 'x.html')],
      /gripper_body/);
  const noMesh = { ...plan, object: { ...plan.object, file: path.join(tmp, 'gone.off') } };
  bad('missing mesh', ['view', write('nomesh.json', JSON.stringify(noMesh)), '--html', path.join(tmp, 'x.html')],
      /gone\.off/);
  bad('not JSON', ['view', write('broken.json', '{"object": '), '--html', path.join(tmp, 'x.html')], /not valid JSON/);
  const simulatedFile = path.join(tmp, 'simulated.json');
  if (fs.existsSync(simulatedFile)) {
    const simulated = JSON.parse(fs.readFileSync(simulatedFile, 'utf8'));
    const badRow = (what, edit, pattern) => {
      const broken = JSON.parse(JSON.stringify(simulated));
      edit(broken.grasps[0].physics.trajectory);
      bad(what, ['view', write('badrow.json', JSON.stringify(broken)), '--html', path.join(tmp, 'x.html')], pattern);
    };
    badRow('a trajectory row of 7 numbers', (rows) => rows[3].pop(),
           /badrow\.json grasps\[0\]\.physics\.trajectory\[3\]: expected 8 numbers/);
    badRow('a trajectory row with a string', (rows) => (rows[2][5] = 'x'),
           /grasps\[0\]\.physics\.trajectory\[2\]: entry 5 is not a finite number/);
    badRow('a trajectory time that does not increase', (rows) => (rows[4][0] = rows[3][0]),
           /grasps\[0\]\.physics\.trajectory\[4\]: time .* is not after the previous row's/);
    badRow('a non-unit trajectory quaternion', (rows) => (rows[1][4] *= 1.001),
           /grasps\[0\]\.physics\.trajectory\[1\]: quaternion .* has norm/);
  }
  fs.rmSync(tmp, { recursive: true, force: true });
}

main()
  .catch((e) => {
    failures.push(`exception: ${e.stack || e}`);
    console.log(`FAIL: ${e.stack || e}`);
  })
  .finally(() => {
    console.log(failures.length ? `viewer_test: ${failures.length} failures` : 'viewer_test: all checks passed');
    process.exit(failures.length ? 1 : 0);
  });
