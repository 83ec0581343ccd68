"""Shared fixtures of the Python binding tests (run by CTest through
tests/python/CMakeLists.txt with PYTHONPATH at <build>/python).

- `box_off`: a 6 x 10 x 8 cm box centred at (0.01, -0.02, 0.03), written as
  OFF into a temporary folder (the closed forms in test_geometry.py use it);
- `shared_mesh(name)`: the path of a mesh under /work/shared/meshes, or a
  pytest skip with the reason, with the C++ tests' lookup
  (tests/support/shared_meshes.hpp): $INERTIGRASP_SHARED_MESHES, else the
  folder CMake configured ($INERTIGRASP_SHARED_MESHES_DEFAULT), else
  ../shared/meshes next to the repository;
- `cli`: the inertigrasp executable ($INERTIGRASP_CLI), or a skip.
"""
import os
import pathlib

import pytest

BOX_SIZE = (0.06, 0.10, 0.08)
BOX_CENTER = (0.01, -0.02, 0.03)

# Outward (counter-clockwise seen from outside) triangles of the unit box
# corners i = x + 2 y + 4 z.
BOX_FACES = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
             (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]


def box_arrays(size=BOX_SIZE, center=BOX_CENTER):
    """(vertices 8 x 3 list, faces 12 x 3 list) of an outward box."""
    sx, sy, sz = size
    cx, cy, cz = center
    vertices = [(cx + (sx if i & 1 else -sx) / 2, cy + (sy if i & 2 else -sy) / 2, cz + (sz if i & 4 else -sz) / 2)
                for i in range(8)]
    return vertices, [list(f) for f in BOX_FACES]


def write_off(path, vertices, faces):
    lines = ["OFF", f"{len(vertices)} {len(faces)} 0"]
    lines += [f"{x!r} {y!r} {z!r}" for x, y, z in vertices]
    lines += [f"3 {a} {b} {c}" for a, b, c in faces]
    path.write_text("\n".join(lines) + "\n")
    return path


@pytest.fixture
def box_off(tmp_path):
    vertices, faces = box_arrays()
    return write_off(tmp_path / "box.off", vertices, faces)


def shared_meshes_dir():
    for variable in ("INERTIGRASP_SHARED_MESHES", "INERTIGRASP_SHARED_MESHES_DEFAULT"):
        if os.environ.get(variable):
            return pathlib.Path(os.environ[variable])
    return pathlib.Path(__file__).resolve().parents[2].parent / "shared" / "meshes"


@pytest.fixture
def shared_mesh():
    def find(name):
        path = shared_meshes_dir() / name
        if not path.is_file():
            pytest.skip(f"shared mesh {name} not found under {shared_meshes_dir()} (../shared/meshes absent?)")
        return path

    return find


@pytest.fixture
def cli():
    tool = os.environ.get("INERTIGRASP_CLI")
    if not tool or not os.access(tool, os.X_OK):
        pytest.skip("INERTIGRASP_CLI is not set to the inertigrasp executable (CTest sets it)")
    return tool
