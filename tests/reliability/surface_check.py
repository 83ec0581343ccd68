"""Contacts on the object's own triangles (docs/geometry.md, "Two surfaces"):
an independent check of a plan against the mesh file it was made from.

read_polygons(path) reads OFF, OBJ, PLY (ASCII and binary) and STL (ASCII
and binary) with code of its own (numpy and the struct module, nothing of
the library's); distances(points, vertices, polygons) measures, by brute
force over every polygon, how far each point is from the file's surface:
plane distance when the point projects inside the polygon (an even-odd test
in the polygon's plane), else the distance to its nearest edge. A polygon
that is not planar defines no unique surface; it is measured to the slab
its corners span (a lower bound for any triangulation of it), and counted.
"""
import math
import os
import struct

import numpy as np


def _tokens(text):
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            yield line


def read_off(data):
    lines = list(_tokens(data.decode("latin-1")))
    head = lines[0].split()
    rest = head[1:] if len(head) > 1 else lines[1].split()
    body = lines[1:] if len(head) > 1 else lines[2:]
    nv, nf = int(rest[0]), int(rest[1])
    vertices = np.array([[float(x) for x in body[i].split()[:3]] for i in range(nv)])
    polygons = []
    for line in body[nv:nv + nf]:
        w = line.split()
        n = int(w[0])
        polygons.append([int(x) for x in w[1:1 + n]])
    return vertices, polygons


def read_obj(data):
    text = data.decode("latin-1").replace("\\\r\n", " ").replace("\\\n", " ")
    vertices, polygons = [], []
    for line in text.splitlines():
        w = line.split("#", 1)[0].split()
        if not w:
            continue
        if w[0] == "v":
            vertices.append([float(x) for x in w[1:4]])
        elif w[0] == "f":
            face = []
            for corner in w[1:]:
                i = int(corner.split("/")[0])
                face.append(i - 1 if i > 0 else len(vertices) + i)
            polygons.append(face)
    return np.array(vertices), polygons


PLY_TYPES = {"char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h", "int16": "h",
             "ushort": "H", "uint16": "H", "int": "i", "int32": "i", "uint": "I", "uint32": "I",
             "float": "f", "float32": "f", "double": "d", "float64": "d"}


def read_ply(data):
    end = data.index(b"end_header") + len(b"end_header")
    end = data.index(b"\n", end) + 1
    header = data[:end].decode("latin-1").splitlines()
    encoding, elements = "ascii", []
    for line in header:
        w = line.split()
        if not w:
            continue
        if w[0] == "format":
            encoding = w[1]
        elif w[0] == "element":
            elements.append((w[1], int(w[2]), []))
        elif w[0] == "property":
            elements[-1][2].append(("list", w[2], w[3], w[4]) if w[1] == "list" else ("scalar", w[1], w[2]))
    body = data[end:]
    vertices, polygons = [], []
    if encoding == "ascii":
        values = iter(body.decode("latin-1").split())
        def read(kind):
            return float(next(values))
    else:
        order = "<" if encoding == "binary_little_endian" else ">"
        pos = [0]
        def read(kind):
            fmt = order + PLY_TYPES[kind]
            (value,) = struct.unpack_from(fmt, body, pos[0])
            pos[0] += struct.calcsize(fmt)
            return value
    for name, count, props in elements:
        for _ in range(count):
            record = {}
            for p in props:
                if p[0] == "scalar":
                    record[p[2]] = read(p[1])
                else:
                    n = int(read(p[1]))
                    record[p[3]] = [int(read(p[2])) for _ in range(n)]
            if name == "vertex":
                vertices.append([record["x"], record["y"], record["z"]])
            elif name == "face":
                polygons.append(record.get("vertex_indices", record.get("vertex_index")))
    return np.array(vertices, dtype=float), polygons


def read_stl(data):
    if len(data) >= 84:
        (n,) = struct.unpack_from("<I", data, 80)
        if len(data) == 84 + 50 * n:
            raw = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]),
                                count=n, offset=84)
            vertices = raw["v"].reshape(-1, 3).astype(float)
            return vertices, [[3 * i, 3 * i + 1, 3 * i + 2] for i in range(n)]
    words = data.decode("latin-1").split()
    vertices, polygons, face = [], [], []
    for i, w in enumerate(words):
        lw = w.lower()
        if lw == "vertex":
            face.append(len(vertices))
            vertices.append([float(x) for x in words[i + 1:i + 4]])
        elif lw == "endloop":
            polygons.append(face)
            face = []
    return np.array(vertices), polygons


READERS = {".off": read_off, ".obj": read_obj, ".ply": read_ply, ".stl": read_stl}


def read_polygons(path):
    """(vertices, polygons) of the file, or None for a format read elsewhere."""
    reader = READERS.get(os.path.splitext(path)[1].lower())
    if reader is None:
        return None
    with open(path, "rb") as f:
        return reader(f.read())


def _point_triangle_distances(p, a, b, c):
    """Distances from point p to each triangle (a[i], b[i], c[i])."""
    ab, ac, ap = b - a, c - a, p - a
    n = np.cross(ab, ac)
    area2 = np.einsum("ij,ij->i", n, n)
    proper = area2 > 0
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.einsum("ij,ij->i", ap, n) / area2
        q = p - t[:, None] * n  # projection onto the plane
        inside = proper.copy()
        for u, v in ((a, b), (b, c), (c, a)):
            inside &= np.einsum("ij,ij->i", np.cross(v - u, q - u), n) >= 0
        plane = np.abs(t) * np.sqrt(area2)
    best = np.where(inside, plane, np.inf)
    for u, v in ((a, b), (b, c), (c, a)):
        d = v - u
        dd = np.einsum("ij,ij->i", d, d)
        with np.errstate(invalid="ignore", divide="ignore"):
            s = np.clip(np.einsum("ij,ij->i", p - u, d) / dd, 0.0, 1.0)
        s = np.where(dd > 0, s, 0.0)
        best = np.minimum(best, np.linalg.norm(p - (u + s[:, None] * d), axis=1))
    return best


def _polygon_distance(p, corners):
    """(distance to the polygon, planar?): for a planar polygon exact (even-odd
    inside test in its plane, else its nearest edge); a non-planar one
    defines no unique surface (every triangulation of it is another), so the
    distance is to the slab its corners span about their Newell plane, a
    lower bound of the distance to any of its triangulations."""
    centre = corners.mean(axis=0)
    normal = np.zeros(3)
    for i in range(len(corners)):  # Newell
        normal += np.cross(corners[i], corners[(i + 1) % len(corners)])
    length = np.linalg.norm(normal)
    if length == 0:
        return None, False
    normal /= length
    size = np.linalg.norm(corners.max(axis=0) - corners.min(axis=0))
    thickness = float(np.abs((corners - centre) @ normal).max())
    planar = thickness <= 1e-12 * size
    u = corners[1] - corners[0]
    u = u - (u @ normal) * normal
    if not u.any():
        return None, planar
    u /= np.linalg.norm(u)
    v = np.cross(normal, u)
    xy = np.stack([(corners - centre) @ u, (corners - centre) @ v], axis=1)
    px, py = (p - centre) @ u, (p - centre) @ v
    inside = False
    for i in range(len(xy)):
        (x0, y0), (x1, y1) = xy[i], xy[(i + 1) % len(xy)]
        if (y0 > py) != (y1 > py) and px < x0 + (py - y0) * (x1 - x0) / (y1 - y0):
            inside = not inside
    if inside:
        return max(0.0, abs((p - centre) @ normal) - (0.0 if planar else thickness)), planar
    best = math.inf
    for i in range(len(corners)):
        a, b = corners[i], corners[(i + 1) % len(corners)]
        d = b - a
        s = 0.0 if not d.any() else min(1.0, max(0.0, (p - a) @ d / (d @ d)))
        best = min(best, float(np.linalg.norm(p - (a + s * d))))
    return best, planar


def distances(points, vertices, polygons):
    """(distance of each point to the surface, number of non-planar polygons met, measured to their slab).

    Every polygon is first measured as a fan of triangles (vectorised), a
    lower bound of its distance (up to the slab slack below); polygons are
    then measured exactly in increasing order of that bound until it exceeds
    the best distance found."""
    owner, fan = [], []
    for k, f in enumerate(polygons):
        for i in range(1, len(f) - 1):
            owner.append(k)
            fan.append((f[0], f[i], f[i + 1]))
    owner = np.array(owner, dtype=np.int64)
    fan = np.array(fan, dtype=np.int64).reshape(-1, 3)
    a, b, c = (vertices[fan[:, k]] for k in range(3))
    # A non-planar polygon is measured to its slab, which may be nearer than
    # its fan by up to the slab's thickness: the fan bound is loosened by the
    # thickest slab.
    slack = 0.0
    for f in polygons:
        if len(f) > 3:
            corners = vertices[f]
            normal = sum(np.cross(corners[i], corners[(i + 1) % len(f)]) for i in range(len(f)))
            length = np.linalg.norm(normal)
            if length > 0:
                slack = max(slack, float(np.abs((corners - corners.mean(axis=0)) @ (normal / length)).max()))
    non_planar = set()
    result = []
    for p in np.asarray(points, dtype=float):
        bound = _point_triangle_distances(p, a, b, c)
        best = math.inf
        for t in np.argsort(bound, kind="stable"):
            if bound[t] > best + slack:
                break
            f = polygons[owner[t]]
            if len(f) == 3:
                d = bound[t]
            else:
                d, planar = _polygon_distance(p, vertices[f])
                if not planar:
                    non_planar.add(int(owner[t]))
                if d is None:  # no area: its fan is all it is
                    d = bound[t]
            best = min(best, d)
        result.append(best)
    return np.array(result), len(non_planar)
