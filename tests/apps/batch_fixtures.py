"""Shared fixtures of the batch tests (batch_cli_test.py, batch_dask_test.py):
a 10-object dataset in a temporary folder, half CGAL demo meshes (extracted
from Debian's libcgal-demo archive the way scripts/demo does) and half
analytic solids written as OFF (boxes, a cylinder, a hexagonal prism), with
every manifest option used once (scale, longest_side, mass, density, name),
and the small planning options that keep a whole batch around 2 s."""
import math
import os
import subprocess

CGAL_ARCHIVE = "/usr/share/doc/libcgal-dev/data.tar.gz"
CGAL_MESHES = ["elephant.off", "camel.off", "fandisk.off", "pinion.off", "sphere.off"]

# The same for every run that must give identical files.
PLAN_OPTIONS = ["--budget", "300", "--grasps", "5", "--report-metric", "epsilon-linf"]


def off_text(vertices, faces):
    lines = ["OFF", f"{len(vertices)} {len(faces)} 0"]
    lines += [f"{x:.9g} {y:.9g} {z:.9g}" for x, y, z in vertices]
    lines += ["3 " + " ".join(str(i) for i in f) for f in faces]
    return "\n".join(lines) + "\n"


def box_off(sx, sy, sz):
    """A box centred on the origin, outward triangles."""
    v = [((sx if i & 1 else -sx) / 2, (sy if i & 2 else -sy) / 2, (sz if i & 4 else -sz) / 2) for i in range(8)]
    f = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
         (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]
    return off_text(v, f)


def prism_off(radius, height, sides):
    """A right prism over a regular polygon (a cylinder for many sides), axis z."""
    n = sides
    v = [(radius * math.cos(2 * math.pi * i / n), radius * math.sin(2 * math.pi * i / n), z)
         for z in (-height / 2, height / 2) for i in range(n)]
    v += [(0.0, 0.0, -height / 2), (0.0, 0.0, height / 2)]
    f = []
    for i in range(n):
        j = (i + 1) % n
        f += [(i, j, n + j), (i, n + j, n + i), (2 * n, j, i), (2 * n + 1, n + i, n + j)]
    return off_text(v, f)


def write(path, text):
    with open(path, "w") as out:
        out.write(text)
    return path


def make_dataset(folder):
    """Writes meshes/ and manifest.tsv (10 objects) under folder; returns
    (manifest path, list of manifest rows as dicts, note). Without the CGAL
    archive the CGAL half is replaced by more analytic solids."""
    meshes = os.path.join(folder, "meshes")
    os.makedirs(meshes, exist_ok=True)
    rows = [
        {"file": "meshes/box_a.off", "longest_side": "0.1", "density": "500"},
        {"file": "meshes/box_b.off", "name": "tall-box", "mass": "0.3"},
        {"file": "meshes/cylinder_cm.off", "name": "cylinder", "scale": "0.01"},
        {"file": "meshes/hex.off", "density": "1200"},
        {"file": "meshes/flat box.off", "longest_side": "0.12"},  # a space: default name flat_box
    ]
    write(os.path.join(meshes, "box_a.off"), box_off(0.06, 0.10, 0.08))
    write(os.path.join(meshes, "box_b.off"), box_off(0.05, 0.05, 0.09))
    write(os.path.join(meshes, "cylinder_cm.off"), prism_off(3.0, 10.0, 32))  # centimetres
    write(os.path.join(meshes, "hex.off"), prism_off(0.035, 0.06, 6))
    write(os.path.join(meshes, "flat box.off"), box_off(0.12, 0.07, 0.04))
    note = "5 CGAL demo meshes"
    if os.path.exists(CGAL_ARCHIVE):
        members = [f"data/meshes/{m}" for m in CGAL_MESHES]
        subprocess.run(["tar", "xzf", CGAL_ARCHIVE, "-C", folder, *members], check=True)
        for m in CGAL_MESHES:
            rows.append({"file": f"data/meshes/{m}", "longest_side": "0.12", "density": "1000"})
    else:
        note = f"{CGAL_ARCHIVE} absent (libcgal-demo): 5 more analytic solids instead"
        for i in range(5):
            name = f"extra_box_{i}.off"
            write(os.path.join(meshes, name), box_off(0.04 + 0.01 * i, 0.06, 0.05 + 0.005 * i))
            rows.append({"file": f"meshes/{name}", "density": "1000"})
    return write_tsv(os.path.join(folder, "manifest.tsv"), rows), rows, note


def write_tsv(path, rows):
    columns = ["file", "name", "scale", "longest_side", "mass", "density"]
    lines = ["# the batch test's objects", "\t".join(columns)]
    lines += ["\t".join(r.get(c, "") for c in columns) for r in rows]
    return write(path, "\n".join(lines) + "\n")


def default_name(file):
    stem = os.path.splitext(os.path.basename(file))[0]
    return "".join(c if c.isalnum() or c in "._+-" else "_" for c in stem)


def names(rows):
    return [r.get("name") or default_name(r["file"]) for r in rows]


def same_bytes(a, b):
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()
