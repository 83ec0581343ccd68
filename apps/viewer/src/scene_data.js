// Reads the scene the inertigrasp tool inlines into the page (a
// <script type="application/json" id="inertigrasp-scene">, written by
// apps/plan_html.cpp) and turns its base64 mesh buffers into typed arrays.
//
// Shape (docs/cli.md, section "view"):
//   { "format": "inertigrasp-viewer 1",
//     "plan": the plan JSON of `inertigrasp plan --json` (docs/cli.md),
//     "object": { "positions": base64 little-endian float32 x,y,z ...,
//                 "indices": base64 little-endian uint32 triangles },
//     "obstacles": [ { "name", "X_OB": 4x4 row-major, "positions", "indices" } ] }
// Lengths are metres in the object frame O (obstacle vertices in their own
// frame B, placed by X_OB).

function decodeBase64(text) {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes.buffer;
}

function decodeMesh(mesh, what) {
  const positions = new Float32Array(decodeBase64(mesh.positions));
  const indices = new Uint32Array(decodeBase64(mesh.indices));
  if (positions.length % 3 !== 0 || indices.length % 3 !== 0)
    throw new Error(`${what}: vertex or triangle buffer length is not a multiple of 3`);
  for (const i of indices)
    if (i >= positions.length / 3) throw new Error(`${what}: triangle index ${i} out of range`);
  return { positions, indices };
}

export function readScene(documentRef) {
  const node = documentRef.getElementById('inertigrasp-scene');
  if (!node) throw new Error('the page has no inertigrasp-scene data');
  const scene = JSON.parse(node.textContent);
  if (scene.format !== 'inertigrasp-viewer 1')
    throw new Error(`unknown scene format ${JSON.stringify(scene.format)} (accepted: "inertigrasp-viewer 1")`);
  return {
    plan: scene.plan,
    object: decodeMesh(scene.object, 'object'),
    obstacles: (scene.obstacles || []).map((o, i) => ({
      name: o.name,
      X_OB: o.X_OB,
      ...decodeMesh(o, `obstacle ${i}`),
    })),
  };
}

/// Grasp indices into plan.grasps, best quality first (the plan already
/// lists them best first; sorting again keeps the list right for any JSON).
export function graspsByQuality(plan) {
  const higher = plan.metric_higher_is_better !== false;
  const order = plan.grasps.map((_, i) => i);
  order.sort((a, b) => {
    const sa = plan.grasps[a].score, sb = plan.grasps[b].score;
    if (sa === sb) return a - b;
    return higher ? sb - sa : sa - sb;
  });
  return order;
}
