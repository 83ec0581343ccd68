"""Generated hostile mesh files for hostile_corpus_test.py.

write_all(folder) writes every file and returns {path: Expectation}. An
Expectation says what the tool must do with the file: `refuse` (exit 2),
`accept` (exit 0, and then the volume and centre of mass must match the
closed form), or `either` (exit 0 or 2; when accepted, the volume must still
match if one is given). Every plan call uses --longest-side 0.12, so the
closed forms are in the file's frame times the scale 0.12 / longest side;
the density is 1, so mass = volume.
"""
import math
import os
import random
import struct

LONGEST_SIDE = 0.12

# A unit cube [0,1]^3 with outward faces (checked by signed_volume below).
CUBE_VERTICES = [((i & 1) * 1.0, ((i >> 1) & 1) * 1.0, ((i >> 2) & 1) * 1.0) for i in range(8)]
CUBE_FACES = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
              (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]


def signed_volume(vertices, faces):
    total = 0.0
    for a, b, c in faces:
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = vertices[a], vertices[b], vertices[c]
        total += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)) / 6.0
    return total


assert abs(signed_volume(CUBE_VERTICES, CUBE_FACES) - 1.0) < 1e-12


class Expectation:
    def __init__(self, kind, volume=None, center=None, why="", says=None, volume_rel_tol=1e-6):
        self.kind, self.volume, self.center, self.why, self.says = kind, volume, center, why, says
        self.volume_rel_tol = volume_rel_tol

    def check_accepted(self, plan):
        if self.kind == "refuse":
            return [f"accepted, but it must be refused ({self.why})"]
        problems = []
        obj = plan["object"]
        if self.volume is not None:
            if not math.isclose(obj["mass"], self.volume, rel_tol=self.volume_rel_tol):
                problems.append(f"volume {obj['mass']!r}, closed form {self.volume!r} ({self.why})")
        if self.center is not None:
            c = obj["center_of_mass"]
            tol = 1e-9 * max(1.0, max(abs(x) for x in self.center)) + 1e-6 * LONGEST_SIDE
            if any(abs(a - b) > tol for a, b in zip(c, self.center)):
                problems.append(f"centre of mass {c}, closed form {self.center} ({self.why})")
        return problems

    def check_refused(self, line):
        if self.kind == "accept":
            return [f"refused ({line!r}), but it must be accepted ({self.why})"]
        if self.says and self.says.lower() not in line.lower():
            return [f"the refusal does not say {self.says!r} ({self.why}): {line!r}"]
        return []


def box(lo, size, faces_flipped=False):
    """Vertices and outward (or inward) faces of an axis-aligned box."""
    verts = [tuple(lo[k] + size[k] * v[k] for k in range(3)) for v in CUBE_VERTICES]
    faces = [(a, c, b) if faces_flipped else (a, b, c) for a, b, c in CUBE_FACES]
    return verts, faces


def merge(*parts):
    verts, faces = [], []
    for v, f in parts:
        base = len(verts)
        verts += v
        faces += [tuple(base + i for i in face) for face in f]
    return verts, faces


def fmt(x):
    return repr(float(x)) if isinstance(x, float) else str(x)


def off_text(verts, faces, header=None):
    lines = ["OFF", header or f"{len(verts)} {len(faces)} 0"]
    lines += [" ".join(fmt(x) for x in v) for v in verts]
    lines += [" ".join(str(i) for i in (len(f), *f)) for f in faces]
    return "\n".join(lines) + "\n"


def obj_text(verts, faces):
    lines = ["# hostile corpus"] + ["v " + " ".join(fmt(x) for x in v) for v in verts]
    lines += ["f " + " ".join(str(i + 1) for i in f) for f in faces]
    return "\n".join(lines) + "\n"


def stl_binary(verts, faces, claimed=None):
    out = bytearray(b"hostile corpus binary stl".ljust(80, b" "))
    out += struct.pack("<I", len(faces) if claimed is None else claimed)
    for f in faces:
        out += struct.pack("<3f", 0.0, 0.0, 0.0)
        for i in f:
            out += struct.pack("<3f", *verts[i])
        out += b"\0\0"
    return bytes(out)


def stl_ascii(verts, faces):
    lines = ["solid hostile"]
    for f in faces:
        lines += ["facet normal 0 0 0", "outer loop"]
        lines += ["vertex " + " ".join(fmt(x) for x in verts[i]) for i in f]
        lines += ["endloop", "endfacet"]
    return "\n".join(lines + ["endsolid hostile"]) + "\n"


def ply_ascii(verts, faces, claimed_vertices=None):
    header = ["ply", "format ascii 1.0", f"element vertex {claimed_vertices or len(verts)}",
              "property float x", "property float y", "property float z", f"element face {len(faces)}",
              "property list uchar int vertex_indices", "end_header"]
    body = [" ".join(fmt(x) for x in v) for v in verts] + [" ".join(map(str, (len(f), *f))) for f in faces]
    return "\n".join(header + body) + "\n"


def ply_binary(verts, faces):
    header = ("ply\nformat binary_little_endian 1.0\n"
              f"element vertex {len(verts)}\nproperty double x\nproperty double y\nproperty double z\n"
              f"element face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n").encode()
    body = b"".join(struct.pack("<3d", *v) for v in verts)
    body += b"".join(struct.pack("<B3i", 3, *f) for f in faces)
    return header + body


def scaled(volume_file_units, longest_file_units):
    s = LONGEST_SIDE / longest_file_units
    return volume_file_units * s ** 3, s


def write_all(folder):
    os.makedirs(folder, exist_ok=True)
    rng = random.Random(8)
    cases = {}

    def put(name, content, expectation):
        path = os.path.join(folder, name)
        mode = "wb" if isinstance(content, bytes) else "w"
        with open(path, mode) as f:
            f.write(content)
        cases[path] = expectation

    cube_v, cube_f = box((0, 0, 0), (1, 1, 1))
    cube_center = [0.06, 0.06, 0.06]
    cube = lambda why: Expectation("accept", LONGEST_SIDE ** 3, cube_center, why)  # noqa: E731

    # --- refused: nothing usable in the file ---
    for ext in ("off", "stl", "obj", "ply"):
        put(f"empty.{ext}", b"", Expectation("refuse", why="empty file", says="empty"))
    put("empty_no_extension", b"", Expectation("refuse", why="empty file"))
    put("header_only.off", "OFF\n0 0 0\n", Expectation("refuse", why="no vertices"))
    put("only_vertices.off", off_text(cube_v, []), Expectation("refuse", why="vertices, no faces"))
    put("text_garbage.off", "hello, this is not a mesh\n" * 20, Expectation("refuse", why="not OFF"))
    for ext in ("bin", "stl", "ply", "obj", "off", "3ds", "glb"):
        put(f"binary_garbage.{ext}", bytes(rng.getrandbits(8) for _ in range(4096)),
            Expectation("refuse", why="random bytes"))
    nan_v = list(cube_v)
    nan_v[3] = (float("nan"), 1.0, 0.0)
    put("nan_vertex.off", off_text(nan_v, cube_f), Expectation("refuse", why="NaN coordinate", says="non-finite"))
    inf_v = list(cube_v)
    inf_v[5] = (1.0, 0.0, float("inf"))
    put("inf_vertex.off", off_text(inf_v, cube_f), Expectation("refuse", why="inf coordinate", says="non-finite"))
    put("nan_vertex.obj", obj_text(nan_v, cube_f), Expectation("refuse", why="NaN coordinate"))
    put("inf_vertex_binary.stl", stl_binary(inf_v, cube_f), Expectation("refuse", why="inf coordinate"))
    put("index_out_of_range.off", off_text(cube_v, cube_f[:-1] + [(3, 7, 99)]),
        Expectation("refuse", why="face index 99 of 8 vertices", says="out of range"))
    put("negative_index.off", off_text(cube_v, cube_f[:-1] + [(3, 7, -1)]),
        Expectation("refuse", why="face index -1", says="index -1"))
    put("single_triangle.off", off_text(cube_v[:3], [(0, 1, 2)]), Expectation("refuse", why="bounds no volume"))
    put("back_to_back_square.off", off_text([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)],
                                            [(0, 1, 2), (0, 2, 3), (0, 2, 1), (0, 3, 2)]),
        Expectation("refuse", why="zero volume"))
    put("all_vertices_equal.off", off_text([(0.5, 0.5, 0.5)] * 8, cube_f), Expectation("refuse", why="one point"))
    put("collinear.off", off_text([(float(i), 0.0, 0.0) for i in range(8)], cube_f),
        Expectation("refuse", why="all on a line", says="zero area"))
    put("planar_closed.off", off_text([(v[0], v[1], 0.0) for v in cube_v], cube_f),
        Expectation("refuse", why="a cube squashed flat"))
    # Headers that claim far more than the file holds: reading must not try
    # to allocate what the header says (runaway memory is a failure).
    put("huge_vertex_count.off", "OFF\n2000000000 12 0\n0 0 0\n1 0 0\n0 1 0\n",
        Expectation("refuse", why="header claims 2e9 vertices", says="header claims"))
    put("huge_face_count.off", off_text(cube_v, cube_f, header="8 2000000000 0"),
        Expectation("refuse", why="header claims 2e9 faces"))
    # Claims small enough to be allocated: assimp reserved 5.9 GB for this
    # 60-byte file before import checked the header against the file size.
    put("claims_5e8_vertices.off", "OFF\n500000000 12 0\n0 0 0\n1 0 0\n0 1 0\n",
        Expectation("refuse", why="header claims 5e8 vertices", says="header claims"))
    put("claims_3e8_vertices.ply", ply_ascii(cube_v, cube_f, claimed_vertices=300000000),
        Expectation("refuse", why="header claims 3e8 vertices", says="header claims"))
    put("huge_vertex_count.ply", ply_ascii(cube_v, cube_f, claimed_vertices=4000000000),
        Expectation("refuse", why="header claims 4e9 vertices", says="header claims"))
    put("huge_triangle_count.stl", stl_binary(cube_v, cube_f, claimed=0xFFFFFFFF),
        Expectation("either", why="binary STL header claims 2^32-1 triangles"))
    cases[os.path.join(folder, "does_not_exist.off")] = Expectation("refuse", why="missing file")
    os.makedirs(os.path.join(folder, "a_directory.off"), exist_ok=True)
    cases[os.path.join(folder, "a_directory.off")] = Expectation("refuse", why="a directory")

    # --- accepted, with the closed-form volume and centre of mass ---
    put("cube.off", off_text(cube_v, cube_f), cube("the reference cube"))
    put("cube_crlf_comments.off", ("# a comment\r\n" + off_text(cube_v, cube_f)).replace("\n", "\r\n"),
        cube("CRLF line ends and a comment"))
    put("cube ünïcödé name.off", off_text(cube_v, cube_f), cube("a space and non-ASCII in the name"))
    inv_v, inv_f = box((0, 0, 0), (1, 1, 1), faces_flipped=True)
    put("inverted_cube.off", off_text(inv_v, inv_f), cube("every face inward"))
    put("inverted_cube_binary.stl", stl_binary(inv_v, inv_f), cube("inward, unindexed binary STL"))
    put("cube_ascii.stl", stl_ascii(cube_v, cube_f), cube("unindexed ASCII STL"))
    put("cube_ascii.ply", ply_ascii(cube_v, cube_f), cube("ASCII PLY"))
    put("cube_binary.ply", ply_binary(cube_v, cube_f), cube("binary PLY, doubles"))
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    put("cube_quads.obj", "\n".join(["o quads"] + [f"v {x} {y} {z}" for x, y, z in cube_v] +
                                   ["f " + " ".join(str(i - 8) for i in q) for q in quads]) + "\n",
        cube("quads with negative (relative) OBJ indices"))
    for exponent in (-9, 12):
        side = 10.0 ** exponent
        v, f = box((0, 0, 0), (side, side, side))
        put(f"cube_side_1e{exponent}.off", off_text(v, f), cube(f"side 1e{exponent}"))
    offset = 1e6
    v, f = box((offset, -offset, offset), (1, 1, 1))
    c = [0.12 * (offset + 0.5), 0.12 * (-offset + 0.5), 0.12 * (offset + 0.5)]
    put("cube_offset_1e6.off", off_text(v, f), Expectation("accept", LONGEST_SIDE ** 3, c, "unit cube 1e6 away"))
    # 1e12 + 1 is exact in double (53-bit mantissa), so the library's OFF
    # reader keeps this cube whole (through assimp's float, 1e12 + 1 rounds
    # to 1e12 and the cube collapsed to a point). Scaled to 0.12 it sits at
    # 1.2e11, where doubles are 1.5e-5 apart: the volume is right to about
    # 3 x 1.5e-5 / 0.12 of itself.
    v, f = box((1e12, -1e12, 1e12), (1, 1, 1))
    c = [0.12 * (1e12 + 0.5), 0.12 * (-1e12 + 0.5), 0.12 * (1e12 + 0.5)]
    put("cube_offset_1e12.off", off_text(v, f),
        Expectation("accept", LONGEST_SIDE ** 3, c, "unit cube 1e12 away, read in double", volume_rel_tol=4e-4))
    put("duplicate_faces.off", off_text(cube_v, cube_f + cube_f), cube("every face twice"))
    put("zero_area_faces.off", off_text(cube_v + [(0.5, 0.0, 0.0)], cube_f + [(0, 1, 1), (0, 8, 1), (2, 2, 2)]),
        cube("a repeated-index, a collinear and a one-point face"))
    put("unreferenced_vertices.off", off_text(cube_v + [(5.0, 5.0, 5.0), (-3.0, 0.0, 0.0)], cube_f),
        Expectation("either", LONGEST_SIDE ** 3, None, "two unreferenced vertices far away"))
    v, f = merge(box((0, 0, 0), (1, 1, 1)), box((3, 0, 0), (1, 1, 1)))
    vol, s = scaled(2.0, 4.0)
    put("two_cubes.off", off_text(v, f), Expectation("accept", vol, [2.0 * s, 0.5 * s, 0.5 * s], "two cubes"))
    tet_v = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
    tet_f = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
    vol, s = scaled(1.0 / 6.0, 1.0)
    put("tetrahedron.off", off_text(tet_v, tet_f), Expectation("accept", vol, [0.25 * s] * 3, "corner tetrahedron"))
    # A 64-gon prism as two polygon faces and 64 quads.
    n = 64
    ring = [(math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n)) for k in range(n)]
    prism_v = [(x, y, 0.0) for x, y in ring] + [(x, y, 2.0) for x, y in ring]
    prism_faces = ["f " + " ".join(str(n - k) for k in range(n)), "f " + " ".join(str(n + 1 + k) for k in range(n))]
    prism_faces += [f"f {k + 1} {(k + 1) % n + 1} {(k + 1) % n + n + 1} {k + n + 1}" for k in range(n)]
    area = 0.5 * n * math.sin(2 * math.pi / n)
    vol, s = scaled(area * 2.0, 2.0)
    put("prism_64gon.obj", "\n".join([f"v {x!r} {y!r} {z!r}" for x, y, z in prism_v] + prism_faces) + "\n",
        Expectation("accept", vol, [0.0, 0.0, 1.0 * s], "64-gon prism with n-gon caps"))
    # A 20000-gon cap: assimp's triangulation plus the repair of its slivers
    # took 66 s and 1.2 GB before import bounded polygons to 4096 vertices.
    n = 20000
    ring = [(math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n)) for k in range(n)]
    big_v = [(x, y, 0.0) for x, y in ring] + [(x, y, 2.0) for x, y in ring]
    big_f = ["f " + " ".join(str(n - k) for k in range(n)), "f " + " ".join(str(n + 1 + k) for k in range(n))]
    big_f += [f"f {k + 1} {(k + 1) % n + 1} {(k + 1) % n + n + 1} {k + n + 1}" for k in range(n)]
    put("prism_20000gon.obj", "\n".join([f"v {x!r} {y!r} {z!r}" for x, y, z in big_v] + big_f) + "\n",
        Expectation("refuse", why="a 20000-vertex polygon", says="4096"))
    v, f = box((0, 0, 0), (1.0, 1e-3, 1e-3))
    vol, s = scaled(1e-6, 1.0)
    put("needle.off", off_text(v, f), Expectation("accept", vol, [0.5 * s, 0.5e-3 * s, 0.5e-3 * s], "1 x 1e-3 needle"))
    # Two tetrahedra sharing one vertex (a non-manifold vertex, a bowtie).
    bow_v = tet_v + [(-1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, -1.0)]
    bow_f = tet_f + [(0, 4, 5), (0, 6, 4), (0, 5, 6), (4, 6, 5)]
    vol, s = scaled(2.0 / 6.0, 2.0)
    put("bowtie_vertex.off", off_text(bow_v, bow_f), Expectation("either", vol, None, "two tetrahedra on one vertex"))

    # --- either outcome, as long as it is clean ---
    put("truncated.off", off_text(cube_v, cube_f)[:-40], Expectation("either", why="cut off mid-face"))
    put("truncated_binary.stl", stl_binary(cube_v, cube_f)[:84 + 50 * 5 + 17], Expectation("either", why="cut off"))
    put("truncated_binary.ply", ply_binary(cube_v, cube_f)[:-30], Expectation("either", why="cut off"))
    put("open_cube.off", off_text(cube_v, cube_f[:-2]), Expectation("either", why="one side missing"))
    put("fin_edge.off", off_text(cube_v + [(0.5, -1.0, 0.5)], cube_f + [(0, 1, 8)]),
        Expectation("either", why="a fin on a cube edge (non-manifold edge)"))
    v, f = merge(box((0, 0, 0), (1, 1, 1)), box((1, 1, 0), (1, 1, 1)))
    put("cubes_sharing_edge.off", off_text(v, f), Expectation("either", 2 * scaled(1.0, 2.0)[0], None,
                                                              "two cubes touching along an edge"))
    v, f = merge(box((0, 0, 0), (1, 1, 1)), box((0.5, 0.5, 0.5), (1, 1, 1)))
    put("overlapping_cubes.off", off_text(v, f), Expectation("either", why="self-intersecting union"))
    v, f = merge(box((0, 0, 0), (2, 2, 2)), box((0.5, 0.5, 0.5), (1, 1, 1), faces_flipped=True))
    vol, s = scaled(8.0 - 1.0, 2.0)
    put("hollow_cube.off", off_text(v, f), Expectation("accept", vol, [s, s, s], "a cube with an inward cavity"))
    put("nan_unreferenced.off", off_text(cube_v + [(float("nan"), 0.0, 0.0)], cube_f),
        Expectation("either", LONGEST_SIDE ** 3, None, "a NaN vertex no face uses"))
    put("obj_index_zero.obj", obj_text(cube_v, cube_f).replace("f 1 3 2", "f 0 3 2"),
        Expectation("either", why="OBJ index 0 (indices start at 1)"))
    put("two_index_face.off", off_text(cube_v, cube_f).replace("3 0 2 1\n", "2 0 2\n3 0 2 1\n", 1)
        .replace("8 12 0", "8 13 0"), Expectation("either", why="a face with two vertices"))
    for exponent in (300, -300):
        side = 10.0 ** exponent
        v, f = box((0, 0, 0), (side, side, side))
        put(f"cube_side_1e{exponent}.off", off_text(v, f),
            Expectation("either", LONGEST_SIDE ** 3, None, f"side 1e{exponent} (near overflow / denormal)"))
    v, f = box((0, 0, 0), (1, 1, 1))
    v[7] = (1e30, 1e30, 1e30)
    put("spike_1e30.off", off_text(v, f), Expectation("either", why="one vertex at 1e30"))
    soup_v, soup_f = [], []
    for _ in range(300):
        base = len(soup_v)
        soup_v += [tuple(rng.uniform(0, 1) for _ in range(3)) for _ in range(3)]
        soup_f.append((base, base + 1, base + 2))
    put("triangle_soup.off", off_text(soup_v, soup_f), Expectation("either", why="300 random triangles"))
    many = [box((3.0 * (k % 10), 3.0 * (k // 10 % 10), 3.0 * (k // 100)), (1, 1, 1)) for k in range(300)]
    put("300_cubes.off", off_text(*merge(*many)), Expectation("accept", 300 * scaled(1.0, 28.0)[0], None,
                                                              "300 separate cubes"))
    return cases
