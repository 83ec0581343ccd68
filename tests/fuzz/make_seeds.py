#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets (tests/fuzz/corpus/<target>/).

Seeds come from analytic meshes and hand-made grasps, encoded as the targets
decode them (fuzz_bytes.hpp, fuzz_contacts.hpp, mesh_pipeline_fuzz.cpp).
Run from anywhere; it rewrites the corpus folders. Each seed is a few hundred
bytes at most, so that libFuzzer mutates them quickly.
"""
import math
import pathlib
import random
import struct

HERE = pathlib.Path(__file__).resolve().parent

# ---------------------------------------------------------------- meshes
CUBE_V = [(x, y, z) for z in (-1, 1) for y in (-1, 1) for x in (-1, 1)]
CUBE_QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
CUBE_T = [t for q in CUBE_QUADS for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]
TETRA_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TETRA_T = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
OCTA_V = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
OCTA_T = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]

# flags byte of mesh_pipeline_fuzz: bits 0-1 format, 2 assimp (joining), 3 fill holes,
# 4-5 wrap policy, 6 self-intersections, 7 allow inverted.
OFF, OBJ, STL, PLY = 0, 1, 2, 3
JOIN, FILL, SELF = 4, 8, 64
WRAP_NEVER, WRAP_OPEN, WRAP_ALWAYS = 16, 32, 48
INVERTED = 128


def fmt(x):
    return repr(float(x)) if not isinstance(x, str) else x


def off(v, t):
    lines = ["OFF", f"{len(v)} {len(t)} 0"]
    lines += [" ".join(fmt(c) for c in p) for p in v]
    lines += ["3 " + " ".join(str(i) for i in f) for f in t]
    return ("\n".join(lines) + "\n").encode()


def obj(v, t):
    lines = ["v " + " ".join(fmt(c) for c in p) for p in v]
    lines += ["f " + " ".join(str(i + 1) for i in f) for f in t]
    return ("\n".join(lines) + "\n").encode()


def facet_normal(v, f):
    a, b, c = (v[i] for i in f)
    u = [b[k] - a[k] for k in range(3)]
    w = [c[k] - a[k] for k in range(3)]
    n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
    length = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / length for x in n]


def stl_ascii(v, t):
    lines = ["solid seed"]
    for f in t:
        lines.append("facet normal " + " ".join(fmt(x) for x in facet_normal(v, f)))
        lines.append(" outer loop")
        lines += ["  vertex " + " ".join(fmt(c) for c in v[i]) for i in f]
        lines += [" endloop", "endfacet"]
    lines.append("endsolid seed")
    return ("\n".join(lines) + "\n").encode()


def stl_binary(v, t):
    out = bytearray(b"binary seed".ljust(80, b" "))
    out += struct.pack("<I", len(t))
    for f in t:
        out += struct.pack("<3f", *facet_normal(v, f))
        for i in f:
            out += struct.pack("<3f", *v[i])
        out += b"\0\0"
    return bytes(out)


def ply_ascii(v, t):
    head = ["ply", "format ascii 1.0", f"element vertex {len(v)}", "property float x", "property float y",
            "property float z", f"element face {len(t)}", "property list uchar int vertex_indices", "end_header"]
    lines = head + [" ".join(fmt(c) for c in p) for p in v] + ["3 " + " ".join(map(str, f)) for f in t]
    return ("\n".join(lines) + "\n").encode()


def ply_binary(v, t):
    head = ["ply", "format binary_little_endian 1.0", f"element vertex {len(v)}", "property float x",
            "property float y", "property float z", f"element face {len(t)}",
            "property list uchar int vertex_indices", "end_header"]
    out = bytearray(("\n".join(head) + "\n").encode())
    for p in v:
        out += struct.pack("<3f", *p)
    for f in t:
        out += struct.pack("<B3i", 3, *f)
    return bytes(out)


def shifted(v, d):
    return [tuple(c + d[k] for k, c in enumerate(p)) for p in v]


def mesh_seeds():
    flipped = [(a, c, b) for a, b, c in CUBE_T]
    two_v = CUBE_V + shifted(CUBE_V, (1, 0.5, 0.25))
    two_t = CUBE_T + [tuple(i + 8 for i in f) for f in CUBE_T]
    tiny = [tuple(c * 1e-3 for c in p) for p in OCTA_V]
    far = shifted(TETRA_V, (1e6, -1e6, 1e6))
    return {
        "cube.off": bytes([OFF | SELF]) + off(CUBE_V, CUBE_T),
        "tetra.obj": bytes([OBJ | JOIN | SELF]) + obj(TETRA_V, TETRA_T),
        "octahedron_ascii.stl": bytes([STL | JOIN]) + stl_ascii(OCTA_V, OCTA_T),
        "tetra_binary.stl": bytes([STL | SELF]) + stl_binary(TETRA_V, TETRA_T),
        "cube_ascii.ply": bytes([PLY | SELF]) + ply_ascii(CUBE_V, CUBE_T),
        "tetra_binary.ply": bytes([PLY]) + ply_binary(TETRA_V, TETRA_T),
        "cube_hole_fill.off": bytes([OFF | FILL | SELF]) + off(CUBE_V, CUBE_T[:-1]),
        "cube_hole_wrap.obj": bytes([OBJ | SELF]) + obj(CUBE_V, CUBE_T[:-2]),
        "cube_hole_open.off": bytes([OFF | WRAP_OPEN]) + off(CUBE_V, CUBE_T[:-1]),
        "cube_inverted.off": bytes([OFF | INVERTED | WRAP_NEVER]) + off(CUBE_V, flipped),
        "cube_half_flipped.obj": bytes([OBJ | SELF]) + obj(CUBE_V, CUBE_T[:6] + flipped[6:]),
        "two_cubes_overlap.obj": bytes([OBJ | SELF]) + obj(two_v, two_t),
        "two_cubes_wrap_always.off": bytes([OFF | WRAP_ALWAYS]) + off(two_v, two_t),
        "duplicate_faces.obj": bytes([OBJ | SELF]) + obj(TETRA_V, TETRA_T + TETRA_T[:2]),
        "tiny_octahedron.off": bytes([OFF | SELF]) + off(tiny, OCTA_T),
        "far_tetra.off": bytes([OFF | SELF]) + off(far, TETRA_T),
        "nan_vertex.off": bytes([OFF]) + off(TETRA_V[:3] + [("nan", 0, 1)], TETRA_T),
        "inf_vertex.obj": bytes([OBJ]) + obj(TETRA_V[:3] + [("inf", 0, 1)], TETRA_T),
        "index_out_of_range.off": bytes([OFF]) + off(TETRA_V, TETRA_T[:3] + [(1, 2, 9)]),
        "index_out_of_range.obj": bytes([OBJ]) + obj(TETRA_V, TETRA_T[:3] + [(1, 2, 9)]),
        "single_triangle.stl": bytes([STL]) + stl_ascii(TETRA_V, TETRA_T[:1]),
        "zero_area.off": bytes([OFF | SELF]) + off(TETRA_V + [(0.5, 0, 0)], TETRA_T + [(0, 1, 4)]),
        "truncated.ply": bytes([PLY]) + ply_binary(TETRA_V, TETRA_T)[:-7],
        "empty.off": bytes([OFF]),
        "garbage.stl": bytes([STL]) + bytes(random.Random(8).randrange(256) for _ in range(120)),
    }

# ---------------------------------------------------------------- grasps
# Number encoding of fuzz_bytes.hpp.
SPECIAL = {"0": 192, "-0": 193, "nan": 194, "inf": 195, "-inf": 196, "max": 197, "min": 198, "denorm": 199}


def num(x):
    if isinstance(x, str):
        return bytes([SPECIAL[x]])
    g = x * 16 + 64
    if g == int(g) and 0 <= g < 128:
        return bytes([int(g)])
    return bytes([200]) + struct.pack("<d", float(x))


def vec(v):
    return b"".join(num(c) for c in v)


HARD, FRICTIONLESS, SOFT = 1, 0, 2


def contact(p, n, mu=0.5, model=HARD, torsional=0.0):
    return bytes([0]) + vec(p) + vec(n) + num(mu) + bytes([model]) + num(torsional)


def grasp(contacts, edges=8, rho=1.0, ref=(0, 0, 0), tol=0):
    cone = 255 if edges is None else edges - 3
    return bytes([len(contacts), cone]) + num(rho) + vec(ref) + bytes([tol]) + b"".join(contacts)


def on_sphere(theta, phi, tilt=(0, 0, 0), mu=0.5, model=HARD):
    p = (round(16 * math.sin(theta) * math.cos(phi)) / 16, round(16 * math.sin(theta) * math.sin(phi)) / 16,
         round(16 * math.cos(theta)) / 16)
    n = tuple(-c + t for c, t in zip(p, tilt))
    return contact(p, n, mu, model)


def grasp_seeds():
    equator = [on_sphere(math.pi / 2, 2 * math.pi * k / 3) for k in range(3)]
    tetra = [on_sphere(math.acos(1 / 3) if k else 0, 2 * math.pi * k / 3) for k in range(4)]
    cube_faces = [contact(p, tuple(-c for c in p), mu, HARD)
                  for p, mu in zip([(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)],
                                   [0.5, 0.25, 0.5, 0.75, 0.5, 1.0])]
    frictionless7 = [contact(p, n, 0.0, FRICTIONLESS) for p, n in [
        ((1, 0.5, 0), (-1, 0, 0)), ((-1, -0.5, 0), (1, 0, 0)), ((0, 1, 0.5), (0, -1, 0)),
        ((0.5, -1, -0.5), (0, 1, 0)), ((0.5, 0, 1), (0, 0, -1)), ((-0.5, 0.5, -1), (0, 0, 1)),
        ((1, -0.5, 0.5), (-1, 0, 0))]]
    rng = random.Random(20261214)
    many = [on_sphere(rng.uniform(0, math.pi), rng.uniform(0, 2 * math.pi), mu=rng.choice([0.25, 0.5, 1.0]))
            for _ in range(64)]
    copy_first = bytes([5, 0])
    antipode = bytes([6]) + num(2)  # moved 2 along the inward normal: a squeeze
    pushing_apart = bytes([6]) + num(-2)  # moved outward: the fingers push apart (an internal grasp)
    return {
        "equator3.bin": grasp(equator),
        "equator3_circumscribed_m4.bin": bytes([3, 0x80 | 1]) + grasp(equator)[2:],
        "equator3_rho_half_offset_cm.bin": grasp(equator, rho=0.5, ref=(0.25, 0, -0.125)),
        "tetra4.bin": grasp(tetra, edges=6),
        "cube6.bin": grasp(cube_faces, edges=4),
        "soft_antipodal2.bin": bytes([2, 5]) + num(1.0) + vec((0, 0, 0)) + bytes([0]) +
                               contact((1, 0, 0), (-1, 0, 0), 0.5, SOFT, 0.25) + antipode,
        "soft_internal2.bin": bytes([2, 5]) + num(1.0) + vec((0, 0, 0)) + bytes([0]) +
                              contact((1, 0, 0), (-1, 0, 0), 0.5, SOFT, 0.25) + pushing_apart,
        "hard_antipodal2.bin": bytes([2, 5]) + num(1.0) + vec((0, 0, 0)) + bytes([0]) +
                               contact((0, 1, 0), (0, -1, 0), 1.0) + antipode,
        "frictionless7.bin": grasp(frictionless7),
        "mu0_hard3.bin": grasp([on_sphere(math.pi / 2, 2 * math.pi * k / 3, mu=0.0) for k in range(3)]),
        "nan_normal.bin": grasp(equator[:2] + [contact((0, 0, 1), ("nan", 0, -1))]),
        "zero_normal.bin": grasp(equator[:2] + [contact((0, 0, 1), (0, 0, 0))]),
        "inf_position.bin": grasp(equator[:2] + [contact(("inf", 0, 1), (0, 0, -1))]),
        "negative_mu.bin": grasp(equator[:2] + [contact((0, 0, 1), (0, 0, -1), -0.5)]),
        "huge_mu.bin": grasp(equator[:2] + [contact((0, 0, 1), (0, 0, -1), 1e30)]),
        "huge_positions.bin": grasp([contact((1e30, 0, 0), (-1, 0, 0)), contact((-1e30, 1, 0), (1, 0, 0)),
                                     contact((0, 1e-30, 1e30), (0, 0, -1))]),
        "coincident.bin": bytes([3, 5]) + num(1.0) + vec((0, 0, 0)) + bytes([0]) + equator[0] + equator[1] +
                          copy_first,
        "empty.bin": grasp([]),
        "one_contact.bin": grasp(equator[:1]),
        "invalid_edges.bin": grasp(equator, edges=None),
        "invalid_rho.bin": grasp(equator, rho=0.0),
        "nan_reference.bin": grasp(equator, ref=("nan", 0, 0)),
        "invalid_tolerance.bin": grasp(equator, tol=5),
        "tolerance_1e-3.bin": grasp(tetra, tol=4),
        "many64.bin": grasp(many, edges=3),
    }


def write(target, seeds):
    folder = HERE / "corpus" / target
    folder.mkdir(parents=True, exist_ok=True)
    for old in folder.iterdir():
        old.unlink()
    for name, data in seeds.items():
        (folder / name).write_bytes(data)
    print(f"{target}: {len(seeds)} seeds, largest {max(len(d) for d in seeds.values())} bytes")


def main():
    write("mesh_pipeline_fuzz", mesh_seeds())
    grasps = grasp_seeds()
    # closure_fuzz: flags byte (bit 0: also hull-exact) first.
    write("closure_fuzz", {name: bytes([1 if i % 3 == 0 else 0]) + data for i, (name, data) in
                           enumerate(grasps.items())})
    # quality_fuzz: flags byte (bit 0 exact metrics, bits 1-2 the object) first.
    write("quality_fuzz", {name: bytes([(i % 4) << 1 | (1 if i % 5 == 0 else 0)]) + data for i, (name, data) in
                           enumerate(grasps.items())})


if __name__ == "__main__":
    main()
