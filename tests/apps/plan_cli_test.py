"""End-to-end checks of `inertigrasp plan` on a generated 6 x 10 x 8 cm box
with the seed paper's gripper: the JSON schema (object, grasps with a 4x4
X_OG, contacts, metrics, closure, refinement, stats), the table, refinement
never lowering the quality, the GLB scene (glTF binary header, JSON chunk,
one mesh per part, distinct colours, and assimp re-importing it through
`inertigrasp inspect` with the same triangle count), the PNG (signature,
IHDR size, CRCs, non-uniform pixels; also for a plan without grasps), an obstacle on the best grasp moving
the plan, and one-line errors with exit code 2 for bad options.
Run by CTest: plan_cli_test.py TOOL."""
import json
import os
import struct
import subprocess
import sys
import tempfile
import zlib

TOOL = sys.argv[1]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def run(*args):
    return subprocess.run([TOOL, *args], capture_output=True, text=True, timeout=300)


def box_off(sx, sy, sz, cx=0.0, cy=0.0, cz=0.0):
    """A box centred on (cx, cy, cz), outward triangles."""
    v = [(cx + (sx if i & 1 else -sx) / 2, cy + (sy if i & 2 else -sy) / 2, cz + (sz if i & 4 else -sz) / 2)
         for i in range(8)]
    faces = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
             (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]
    lines = ["OFF", "8 12 0"] + [f"{x:.9g} {y:.9g} {z:.9g}" for x, y, z in v] + [f"3 {a} {b} {c}" for a, b, c in faces]
    return "\n".join(lines) + "\n"


def write(directory, name, text):
    path = os.path.join(directory, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def is_matrix4(m):
    return isinstance(m, list) and len(m) == 4 and all(isinstance(r, list) and len(r) == 4 for r in m)


def check_png(path):
    with open(path, "rb") as f:
        data = f.read()
    check(data[:8] == b"\x89PNG\r\n\x1a\n", "PNG signature")
    pos, chunks, idat = 8, [], b""
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        check(crc == zlib.crc32(kind + body), f"PNG chunk {kind} CRC")
        chunks.append(kind)
        if kind == b"IDAT":
            idat += body
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
        pos += 12 + length
    check(chunks[0] == b"IHDR" and chunks[-1] == b"IEND", f"PNG chunks {chunks}")
    check((width, height, depth, colour) == (640, 480, 8, 2), f"PNG header {(width, height, depth, colour)}")
    raw = zlib.decompress(idat)
    check(len(raw) == height * (3 * width + 1), "PNG pixel data size")
    rows = [raw[r * (3 * width + 1) + 1:(r + 1) * (3 * width + 1)] for r in range(height)]
    pixels = {bytes(row[i:i + 3]) for row in rows[::8] for i in range(0, 3 * width, 24)}
    check(len(pixels) > 20, f"PNG is (nearly) uniform: {len(pixels)} distinct sampled colours")


def check_glb(path, grasps_drawn, tmp):
    with open(path, "rb") as f:
        data = f.read()
    magic, version, length = struct.unpack("<4sII", data[:12])
    check(magic == b"glTF" and version == 2 and length == len(data), f"GLB header {magic} {version} {length}")
    chunk_length, chunk_type = struct.unpack("<II", data[12:20])
    check(chunk_type == 0x4E4F534A, "first GLB chunk is not JSON")
    gltf = json.loads(data[20:20 + chunk_length])
    meshes, materials = gltf.get("meshes", []), gltf.get("materials", [])
    # object + per grasp: 3 fingertips, 3 links, the palm, 3 contacts
    check(len(meshes) == 1 + 10 * grasps_drawn, f"GLB has {len(meshes)} meshes")
    colours = {tuple(m.get("pbrMetallicRoughness", {}).get("baseColorFactor", [])) for m in materials}
    # object; best gripper and contacts; the paler other grippers
    expected = 1 + (2 if grasps_drawn >= 1 else 0) + (1 if grasps_drawn >= 2 else 0)
    check(len(colours) == expected, f"GLB materials' colours {colours}")
    triangles = 0
    for mesh in meshes:
        for prim in mesh["primitives"]:
            triangles += gltf["accessors"][prim["indices"]]["count"] // 3
    # assimp reads it back (inspect imports any format assimp knows).
    back = run("inspect", path, "--json")
    check(back.returncode == 0, f"inspect of the GLB exited {back.returncode}: {back.stderr}")
    if back.returncode == 0:
        imported = json.loads(back.stdout)["repair"]["input_triangles"]
        check(imported == triangles, f"assimp re-imported {imported} triangles, the GLB holds {triangles}")


with tempfile.TemporaryDirectory() as tmp:
    box = write(tmp, "box.off", box_off(0.06, 0.10, 0.08))
    out_json, out_glb, out_png = (os.path.join(tmp, n) for n in ("plan.json", "plan.glb", "plan.png"))
    r = run("plan", box, "--grasps", "5", "--refine", "--refine-grasps", "2", "--refine-method", "bobyqa",
            "--json", out_json, "--glb", out_glb, "--glb-grasps", "2", "--png", out_png, "--threads", "2")
    check(r.returncode == 0, f"plan exited {r.returncode}: {r.stderr}")
    check("total time" in r.stdout and "box.off" in r.stdout, f"table missing: {r.stdout}")
    if r.returncode == 0:
        with open(out_json) as f:
            plan = json.load(f)
        obj = plan["object"]
        check(obj["file"].endswith("box.off"), f"object.file {obj['file']}")
        check(obj["facets"] == 12, f"object.facets {obj['facets']}")
        check(all(abs(c) < 1e-9 for c in obj["center_of_mass"]), f"centre of mass {obj['center_of_mass']}")
        stats = plan["stats"]
        for key in ("total_seconds", "planning_seconds", "candidates", "force_closure_grasps", "refine_seconds"):
            check(key in stats, f"stats.{key} missing")
        check(stats["candidates"] == 3000, f"candidates {stats['candidates']}")
        check(stats["total_seconds"] >= stats["planning_seconds"] > 0, "total_seconds < planning_seconds")
        rej = stats["rejected"]
        check(stats["candidates"] == rej["generation"] + rej["reachability"] + rej["collision"] + rej["closure"]
              + rej["quality"] + stats["force_closure_grasps"], "stats do not add up")
        grasps = plan["grasps"]
        check(len(grasps) == 5, f"{len(grasps)} grasps, asked for 5")
        scores = [g["score"] for g in grasps]
        check(scores == sorted(scores, reverse=True), f"grasps not sorted best first: {scores}")
        refined = 0
        check(obj["solid"] == "contact-surface" and obj["mass_approximate"] is False, f"solid {obj.get('solid')}")
        check(obj["import"]["reader"] == "inertigrasp-off" and obj["import"]["precision"] == "double",
              f"import {obj.get('import')}")
        check("contacts on the object's triangles: worst distance" in r.stdout, f"no deviation line: {r.stdout}")
        for i, g in enumerate(grasps):
            check(0 <= g["surface_deviation"] < 1e-12, f"grasp {i} surface_deviation {g.get('surface_deviation')}")
            check(is_matrix4(g["X_OG"]) and g["X_OG"][3] == [0, 0, 0, 1], f"grasp {i} X_OG {g['X_OG']}")
            check(len(g["contacts"]) == 3, f"grasp {i}: {len(g['contacts'])} contacts")
            for c in g["contacts"]:
                check(len(c["position"]) == 3 and len(c["normal"]) == 3, f"grasp {i} contact {c}")
                # on the box's surface: one coordinate at a half-size
                check(any(abs(abs(p) - h) < 1e-9 for p, h in zip(c["position"], (0.03, 0.05, 0.04))),
                      f"grasp {i} contact off the surface {c['position']}")
            check(g["metrics"].get("epsilon-l1/fast") == g["score"], f"grasp {i} metrics {g['metrics']}")
            check(g["closure"].get("li-geometric") is True, f"grasp {i} closure {g['closure']}")
            if g["refinement"] is not None:
                refined += 1
                ref = g["refinement"]
                check(ref["method"] == "bobyqa", f"refinement method {ref['method']}")
                check(ref["quality_after"] >= ref["quality_before"], f"refinement lowered the quality: {ref}")
                check(ref["quality_after"] == g["score"], "refined score differs from quality_after")
        check(refined == 2, f"{refined} grasps refined, asked for 2")
        check_png(out_png)
        check_glb(out_glb, 2, tmp)

        # An obstacle where the best grasp's palm is moves the plan.
        best = grasps[0]
        X = best["X_OG"]
        z = [X[0][2], X[1][2], X[2][2]]
        palm = [X[k][3] + 0.08 * z[k] for k in range(3)]  # above the fingers (finger length + half palm)
        wall = write(tmp, "wall.off", box_off(0.05, 0.05, 0.05, *palm))
        # The generator's options in their one JSON form: a smaller grid, and
        # the options used are written into the plan file.
        small = os.path.join(tmp, "small.json")
        r3 = run("plan", box, "--json", small, "--generator-options",
                 '{"inertia": {"tilt_steps": 0, "offset_steps": 0}}')
        check(r3.returncode == 0, f"--generator-options: {r3.stderr}")
        if r3.returncode == 0:
            with open(small) as f:
                p3 = json.load(f)
            check(p3["stats"]["candidates"] == 3 * 2 * 4, f"small grid: {p3['stats']['candidates']} candidates")
            check(p3["generator_options"]["inertia"]["tilt_steps"] == 0, f"recorded {p3['generator_options']}")
        # A PA10 beside the box on its table: every grasp kept has the arm's
        # plan with the stable keys (docs/cli.md).
        arm = os.path.join(tmp, "arm.json")
        r4 = run("plan", box, "--json", arm, "--robot", "pa10", "--table-height", "-0.04", "--grasps", "2")
        check(r4.returncode == 0, f"--robot pa10: {r4.stderr}")
        if r4.returncode == 0:
            with open(arm) as f:
                p4 = json.load(f)
            check(all(k in p4["stats"]["rejected"] for k in ("ik", "arm_collision", "path")), "robot rejections")
            check(len(p4["grasps"]) == 2, f"{len(p4['grasps'])} executable grasps")
            for g in p4["grasps"]:
                rb = g["robot"]
                check(set(rb) >= {"name", "joint_names", "q_grasp", "q_pregrasp", "q_home", "path", "X_OB",
                                  "X_flange_G"}, f"robot keys {sorted(rb)}")
                check(rb["name"] == "pa10" and len(rb["joint_names"]) == 6 and len(rb["q_grasp"]) == 6, f"{rb}")
                check(rb["path"][0] == rb["q_home"] and rb["path"][-1] == rb["q_pregrasp"], "path ends")
                check(is_matrix4(rb["X_OB"]) and is_matrix4(rb["X_flange_G"]), "robot poses")
        for args, needle in ((("--robot", "no-such-arm"), "no-such-arm"), (("--robot", "pa10", "--home", "0,0"), "--home"),
                             (("--home", "0,0,0,0,0,0"), "--robot")):
            r5 = run("plan", box, *args)
            check(r5.returncode == 2 and needle in r5.stderr and len(r5.stderr.strip().splitlines()) == 1,
                  f"plan {args}: {r5.returncode} {r5.stderr}")
        bad = run("plan", box, "--generator-options", '{"inertia": {"tilts": 1}}')
        check(bad.returncode == 2 and "unknown key" in bad.stderr and len(bad.stderr.strip().splitlines()) == 1,
              f"bad --generator-options: {bad.returncode} {bad.stderr}")
        r2 = run("plan", box, "--grasps", "5", "--obstacle", wall, "--json", os.path.join(tmp, "blocked.json"))
        check(r2.returncode == 0, f"plan with obstacle exited {r2.returncode}: {r2.stderr}")
        if r2.returncode == 0:
            with open(os.path.join(tmp, "blocked.json")) as f:
                blocked = json.load(f)
            check(blocked["stats"]["rejected"]["collision"] > stats["rejected"]["collision"],
                  "the obstacle rejected nothing more")
            check(blocked["grasps"] and blocked["grasps"][0]["X_OG"] != best["X_OG"],
                  "the best grasp did not move with the obstacle")

    # --late-collision: the same grasps, only the split of the rejections
    # moves (an elongated bar: tilted frames put the first finger's link
    # through it, so early rejections occur).
    bar = write(tmp, "bar.off", box_off(0.12, 0.04, 0.03))
    split = {}
    for flag in ([], ["--late-collision"]):
        path = os.path.join(tmp, f"bar{len(flag)}.json")
        r = run("plan", bar, "--grasps", "0", "--json", path, *flag)
        check(r.returncode == 0, f"plan {flag} exited {r.returncode}: {r.stderr}")
        if r.returncode == 0:
            with open(path) as f:
                split[len(flag)] = json.load(f)
    if len(split) == 2:
        early, late = split[0], split[1]
        check([g["X_OG"] for g in early["grasps"]] == [g["X_OG"] for g in late["grasps"]] and early["grasps"],
              "--late-collision changed the grasps")
        e, l = early["stats"]["rejected"], late["stats"]["rejected"]
        check(early["stats"]["candidates"] == late["stats"]["candidates"], "--late-collision changed the candidates")
        check(e["generation"] + e["collision"] == l["generation"] + l["collision"],
              f"--late-collision: generation + collision differ: {e} vs {l}")
        check(l["generation"] > e["generation"] and l["collision"] < e["collision"],
              f"--late-collision moved no rejection from collision to generation: {e} vs {l}")

    # A box wider than the 11 cm opening: no grasp, yet a valid JSON, GLB and
    # a picture of the object alone.
    wide = write(tmp, "wide.off", box_off(0.2, 0.2, 0.2))
    wide_png = os.path.join(tmp, "wide.png")
    r = run("plan", wide, "--json", os.path.join(tmp, "wide.json"), "--png", wide_png, "--glb",
            os.path.join(tmp, "wide.glb"))
    check(r.returncode == 0, f"plan on the wide box exited {r.returncode}: {r.stderr}")
    if r.returncode == 0:
        with open(os.path.join(tmp, "wide.json")) as f:
            check(json.load(f)["grasps"] == [], "grasps on a box wider than the opening")
        check_png(wide_png)
        check_glb(os.path.join(tmp, "wide.glb"), 0, tmp)

    # Bad options: one line on stderr, exit code 2.
    bad_cases = {
        "generator": ["--generator", "nope"],
        "metric": ["--metric", "nope"],
        "closure": ["--closure", "nope"],
        "refine method": ["--refine", "--refine-method", "simplex"],
        "gripper": ["--gripper", "no-such-gripper"],
        "obstacle pose": ["--obstacle", box, "--obstacle-pose", "1,2"],
        "png path": ["--png", os.path.join(tmp, "no", "such", "dir.png")],
    }
    for name, extra in bad_cases.items():
        r = run("plan", box, *extra)
        lines = r.stderr.strip().splitlines()
        check(r.returncode == 2, f"{name}: exit {r.returncode} (stderr {r.stderr!r})")
        check(len(lines) == 1 and lines[0].startswith("inertigrasp: "), f"{name}: stderr {r.stderr!r}")
    missing = run("plan", os.path.join(tmp, "missing.off"))
    check(missing.returncode != 0 and "missing.off" in missing.stderr, "missing mesh not reported")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("plan_cli_test: all checks passed")
