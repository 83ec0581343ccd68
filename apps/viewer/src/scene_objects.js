// three.js objects for one plan: the object and obstacle meshes, the table,
// the gripper's collision body at a grasp (planner/gripper_body.hpp:
// fingertip spheres, link capsules, the palm box, given in the gripper frame
// G and placed by X_OG) and, per contact, a marker and its linearised
// friction cone (the planner's edges, contacts[].cone_edges).
import * as THREE from 'three';

import { pinnedConeEdges } from './friction_cone.js';

export const COLORS = {
  object: 0x3d7fd6,     // blue: the test looks for it in the picture's centre
  obstacle: 0xa0784f,
  table: 0xc8c8c0,
  gripper: 0x8c9299,
  ghost: 0x7f8fa6,
  contact: 0xd62828,
  cone: 0xf2b705,
  background: 0xf4f4f2,
};

/// Gripper opacity: alone (see-through, for the contacts inside), selected
/// among ghosts, ghost.
export const GRIPPER_OPACITY = 0.55;
export const SOLID_OPACITY = 0.9;
export const GHOST_OPACITY = 0.14;

export function setGroupOpacity(group, opacity) {
  group.traverse((node) => {
    if (node.material) node.material.opacity = opacity;
  });
}

/// Row-major nested 4x4 list (the plan JSON's X_OG, X_OB) to a Matrix4.
export function matrixFromRows(rows) {
  const m = new THREE.Matrix4();
  m.set(...rows[0], ...rows[1], ...rows[2], ...rows[3]);
  return m;
}

export function triangleMesh(positions, indices, color, name) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setIndex(new THREE.BufferAttribute(indices, 1));
  geometry.computeBoundingSphere();
  // Flat shading: repaired meshes share vertices across sharp edges, where
  // averaged normals would smear a box's faces.
  const material = new THREE.MeshStandardMaterial({ color, roughness: 0.75, metalness: 0.0, flatShading: true,
                                                   side: THREE.DoubleSide });
  const mesh = new THREE.Mesh(geometry, material);
  mesh.name = name;
  return mesh;
}

/// The table z_O = height as the rectangle [x0, x1] x [y0, y1] (the planner's
/// table is unbounded; the viewer draws the part under the framed scene).
export function tablePlane(height, x0, x1, y0, y1) {
  const geometry = new THREE.PlaneGeometry(x1 - x0, y1 - y0);
  const material = new THREE.MeshStandardMaterial({ color: COLORS.table, roughness: 1.0, transparent: true,
                                                   opacity: 0.6, side: THREE.DoubleSide });
  const plane = new THREE.Mesh(geometry, material);
  plane.position.set((x0 + x1) / 2, (y0 + y1) / 2, height);
  plane.name = 'table';
  return plane;
}

function vec(a) {
  return new THREE.Vector3(a[0], a[1], a[2]);
}

/// The gripper body of one grasp, as a group in G; the caller sets its
/// matrix to X_OG. A ghost (`ghost` true) is faint and its parts are unnamed: the "show all
/// grasps" option draws one per unselected grasp.
export function gripperGroup(bodyG, ghost = false) {
  const group = new THREE.Group();
  group.name = 'gripper';
  group.matrixAutoUpdate = false;
  const material = new THREE.MeshStandardMaterial({ color: ghost ? COLORS.ghost : COLORS.gripper, roughness: 0.5,
                                                   metalness: 0.2, transparent: true, opacity: ghost ? GHOST_OPACITY : GRIPPER_OPACITY,
                                                   depthWrite: false });
  for (const [i, tip] of bodyG.fingertips.entries()) {
    const sphere = new THREE.Mesh(new THREE.SphereGeometry(tip.radius, 32, 16), material);
    sphere.position.copy(vec(tip.center));
    if (!ghost) sphere.name = `fingertip ${i}`;
    group.add(sphere);
  }
  for (const [i, link] of bodyG.links.entries()) {
    const a = vec(link.a), b = vec(link.b);
    const length = a.distanceTo(b);
    // CapsuleGeometry runs along +y, centred on the origin.
    const capsule = new THREE.Mesh(new THREE.CapsuleGeometry(link.radius, length, 8, 24), material);
    capsule.position.copy(a.clone().add(b).multiplyScalar(0.5));
    if (length > 0)
      capsule.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), b.clone().sub(a).normalize());
    if (!ghost) capsule.name = `link ${i}`;
    group.add(capsule);
  }
  const h = bodyG.palm.half_extents;
  const palm = new THREE.Mesh(new THREE.BoxGeometry(2 * h[0], 2 * h[1], 2 * h[2]), material);
  palm.matrixAutoUpdate = false;
  palm.matrix.copy(matrixFromRows(bodyG.palm.X_GB));
  if (!ghost) palm.name = 'palm';
  group.add(palm);
  return group;
}

/// Contact markers and friction cones of one grasp, in O. Each cone is the
/// planner's own linearisation (contacts[].cone_edges: the wrench module's
/// edge forces f_j, unit normal component, pointing into the object; the
/// pinned convention recomputed by friction_cone.js when a plan lacks them),
/// drawn outside the object: apex at the contact, rim point j = p - h f_j /
/// (f_j . n), h = coneHeight along the outward normal, so edge j is the line
/// along which f_j pushes. A frictionless contact (one edge, the normal) is a
/// line. The first edge (along t1 = normalize(z x n)) is drawn darker.
export function contactsGroup(contacts, conventions, coneHeight, markerRadius) {
  const group = new THREE.Group();
  group.name = 'contacts';
  const markerMaterial = new THREE.MeshStandardMaterial({ color: COLORS.contact, roughness: 0.4 });
  const coneMaterial = new THREE.MeshStandardMaterial({ color: COLORS.cone, roughness: 0.6, transparent: true,
                                                       opacity: 0.45, side: THREE.DoubleSide, depthWrite: false });
  const edgeMaterial = new THREE.LineBasicMaterial({ color: 0x8a6500 });
  const firstEdgeMaterial = new THREE.LineBasicMaterial({ color: 0x3a2a00 });
  for (const [i, c] of contacts.entries()) {
    const p = vec(c.position);
    const marker = new THREE.Mesh(new THREE.SphereGeometry(markerRadius, 16, 8), markerMaterial);
    marker.position.copy(p);
    marker.name = `contact ${i}`;
    group.add(marker);

    const fromPlan = Array.isArray(c.cone_edges) && c.cone_edges.length > 0;
    const forces = fromPlan ? c.cone_edges : pinnedConeEdges(c.normal, c.mu, conventions.edges, conventions.cone);
    const inward = vec(c.normal).normalize();
    const rim = forces.map((f) => {
      const force = vec(f);
      return p.clone().addScaledVector(force, -coneHeight / force.dot(inward));
    });
    const m = rim.length;
    if (m >= 3) {
      const faces = [];
      for (let k = 0; k < m; ++k) {
        const a = rim[k], b = rim[(k + 1) % m];
        faces.push(p.x, p.y, p.z, a.x, a.y, a.z, b.x, b.y, b.z);
      }
      const coneGeometry = new THREE.BufferGeometry();
      coneGeometry.setAttribute('position', new THREE.Float32BufferAttribute(faces, 3));
      coneGeometry.computeVertexNormals();
      group.add(new THREE.Mesh(coneGeometry, coneMaterial));
    }
    const lines = new THREE.Group();
    for (const [k, r] of rim.entries())
      lines.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints([p, r]), k === 0 ? firstEdgeMaterial : edgeMaterial));
    lines.name = `friction cone ${i}`;
    // Read by tests: the apex, the rim points and the edge forces drawn.
    lines.userData = { apex: p.toArray(), rim: rim.map((r) => r.toArray()), edges: forces,
                       source: fromPlan ? 'plan' : 'convention' };
    group.add(lines);
  }
  return group;
}

export function disposeGroup(group) {
  group.traverse((node) => {
    if (node.geometry) node.geometry.dispose();
    if (node.material) node.material.dispose();
  });
}

/// The object's inertial frame, which the seed paper's generator builds its
/// grasps around: a dot at the centre of mass and the three principal axes
/// (plan.object.principal_axes: the columns, moments ascending) drawn red,
/// green, blue, `length` on each side, visible through the object.
export function inertiaFrame(centerOfMass, principalAxes, length, dotRadius) {
  const group = new THREE.Group();
  group.name = 'inertial frame';
  const c = vec(centerOfMass);
  const dot = new THREE.Mesh(new THREE.SphereGeometry(dotRadius, 16, 8),
                             new THREE.MeshBasicMaterial({ color: 0x111111, depthTest: false }));
  dot.position.copy(c);
  dot.renderOrder = 10;
  group.add(dot);
  for (const [k, color] of [0xd03030, 0x30a030, 0x3050e0].entries()) {
    const axis = new THREE.Vector3(principalAxes[0][k], principalAxes[1][k], principalAxes[2][k]).normalize();
    const a = c.clone().addScaledVector(axis, -length), b = c.clone().addScaledVector(axis, length);
    const geometry = new THREE.BufferGeometry().setFromPoints([a, b]);
    const line = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color, depthTest: false, transparent: true,
                                                                        opacity: 0.8 }));
    line.renderOrder = 10;
    line.name = `principal axis ${k}`;
    group.add(line);
  }
  return group;
}
