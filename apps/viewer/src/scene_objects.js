// three.js objects for one plan: the object and obstacle meshes, the table,
// the gripper's collision body at a grasp (planner/gripper_body.hpp:
// fingertip spheres, link capsules, the palm box, given in the gripper frame
// G and placed by X_OG) and, per contact, a marker and its linearised
// friction cone (half-angle atan(mu), m edges: the plan's conventions).
import * as THREE from 'three';

export const COLORS = {
  object: 0x3d7fd6,     // blue: the test looks for it in the picture's centre
  obstacle: 0xa0784f,
  table: 0xc8c8c0,
  gripper: 0x8c9299,
  contact: 0xd62828,
  cone: 0xf2b705,
  background: 0xf4f4f2,
};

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

/// The table z_O = height as a square of side `size` around (cx, cy).
export function tablePlane(height, cx, cy, size) {
  const geometry = new THREE.PlaneGeometry(size, size);
  const material = new THREE.MeshStandardMaterial({ color: COLORS.table, roughness: 1.0, transparent: true,
                                                   opacity: 0.6, side: THREE.DoubleSide });
  const plane = new THREE.Mesh(geometry, material);
  plane.position.set(cx, cy, height);
  plane.name = 'table';
  return plane;
}

function vec(a) {
  return new THREE.Vector3(a[0], a[1], a[2]);
}

/// The gripper body of one grasp, as a group in G; the caller sets its
/// matrix to X_OG.
export function gripperGroup(bodyG) {
  const group = new THREE.Group();
  group.name = 'gripper';
  group.matrixAutoUpdate = false;
  const material = new THREE.MeshStandardMaterial({ color: COLORS.gripper, roughness: 0.5, metalness: 0.2,
                                                   transparent: true, opacity: 0.55, depthWrite: false });
  for (const [i, tip] of bodyG.fingertips.entries()) {
    const sphere = new THREE.Mesh(new THREE.SphereGeometry(tip.radius, 32, 16), material);
    sphere.position.copy(vec(tip.center));
    sphere.name = `fingertip ${i}`;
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
    capsule.name = `link ${i}`;
    group.add(capsule);
  }
  const h = bodyG.palm.half_extents;
  const palm = new THREE.Mesh(new THREE.BoxGeometry(2 * h[0], 2 * h[1], 2 * h[2]), material);
  palm.matrixAutoUpdate = false;
  palm.matrix.copy(matrixFromRows(bodyG.palm.X_GB));
  palm.name = 'palm';
  group.add(palm);
  return group;
}

/// Contact markers and friction cones of one grasp, in O. The cone is drawn
/// outside the object, apex at the contact, axis along the outward normal:
/// the lines through the contact along which the finger may push (force
/// directions inside the cone about the inward normal). Its m edges are at an
/// arbitrary phase about the normal.
export function contactsGroup(contacts, edges, coneHeight, markerRadius) {
  const group = new THREE.Group();
  group.name = 'contacts';
  const markerMaterial = new THREE.MeshStandardMaterial({ color: COLORS.contact, roughness: 0.4 });
  const coneMaterial = new THREE.MeshStandardMaterial({ color: COLORS.cone, roughness: 0.6, transparent: true,
                                                       opacity: 0.45, side: THREE.DoubleSide, depthWrite: false });
  const edgeMaterial = new THREE.LineBasicMaterial({ color: 0x8a6500 });
  for (const [i, c] of contacts.entries()) {
    const p = vec(c.position);
    const marker = new THREE.Mesh(new THREE.SphereGeometry(markerRadius, 16, 8), markerMaterial);
    marker.position.copy(p);
    marker.name = `contact ${i}`;
    group.add(marker);

    const outward = vec(c.normal).normalize().negate();
    const helper = Math.abs(outward.x) < 0.9 ? new THREE.Vector3(1, 0, 0) : new THREE.Vector3(0, 1, 0);
    const u = helper.clone().cross(outward).normalize();
    const v = outward.clone().cross(u);
    const radius = coneHeight * c.mu;
    const rim = [];
    for (let k = 0; k < edges; ++k) {
      const phi = (2 * Math.PI * k) / edges;
      rim.push(p.clone().addScaledVector(outward, coneHeight).addScaledVector(u, radius * Math.cos(phi))
                .addScaledVector(v, radius * Math.sin(phi)));
    }
    const faces = [], lines = [];
    for (let k = 0; k < edges; ++k) {
      const a = rim[k], b = rim[(k + 1) % edges];
      faces.push(p.x, p.y, p.z, a.x, a.y, a.z, b.x, b.y, b.z);
      lines.push(p.x, p.y, p.z, a.x, a.y, a.z);
    }
    const coneGeometry = new THREE.BufferGeometry();
    coneGeometry.setAttribute('position', new THREE.Float32BufferAttribute(faces, 3));
    coneGeometry.computeVertexNormals();
    const cone = new THREE.Mesh(coneGeometry, coneMaterial);
    cone.name = `friction cone ${i}`;
    cone.userData = { apex: p.toArray(), rim: rim.map((r) => r.toArray()) };  // read by tests
    group.add(cone);
    const edgeGeometry = new THREE.BufferGeometry();
    edgeGeometry.setAttribute('position', new THREE.Float32BufferAttribute(lines, 3));
    group.add(new THREE.LineSegments(edgeGeometry, edgeMaterial));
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
