"""GraspObject loading, repair report, mass properties and the read-only,
owner-keeping mesh views, against closed forms (docs/algorithms.md section 1)."""
import gc
import pathlib

import numpy as np
import pytest

import inertigrasp as ig
from conftest import BOX_CENTER, BOX_SIZE, box_arrays, write_off


def box_inertia(mass, size):
    a, b, c = size
    return mass / 12.0 * np.diag([b * b + c * c, a * a + c * c, a * a + b * b])


def test_box_mass_properties_match_the_closed_form(box_off):
    # assimp reads coordinates in single precision: 1e-7 relative from a file.
    obj = ig.GraspObject.load(str(box_off), mass={"density": 1000.0})
    a, b, c = BOX_SIZE
    m = obj.mass
    assert m.volume == pytest.approx(a * b * c, rel=1e-6)
    assert m.mass == pytest.approx(1000.0 * m.volume, rel=1e-14)
    np.testing.assert_allclose(m.center_of_mass, BOX_CENTER, atol=1e-8)
    np.testing.assert_allclose(m.inertia, box_inertia(m.mass, BOX_SIZE), rtol=1e-6, atol=1e-14)
    # Principal moments ascending: about the long (y) axis smallest.
    expected = np.sort(np.diag(box_inertia(m.mass, BOX_SIZE)))
    np.testing.assert_allclose(m.principal.moments, expected, rtol=1e-6)
    assert abs(m.principal.axes[1, 0]) == pytest.approx(1.0)  # smallest moment about Y
    X_OP = obj.X_OP
    assert X_OP.shape == (4, 4)
    np.testing.assert_allclose(X_OP[:3, 3], BOX_CENTER, atol=1e-8)
    np.testing.assert_allclose(X_OP[:3, :3] @ X_OP[:3, :3].T, np.eye(3), atol=1e-12)
    assert np.linalg.det(X_OP[:3, :3]) == pytest.approx(1.0)


def test_both_integration_methods_on_arrays_agree_with_the_closed_form():
    vertices, faces = box_arrays()  # double precision all the way
    for method in ("mirtich", "signed-tetrahedra", ig.MassMethod.mirtich):
        m = ig.mass_properties(np.array(vertices), np.array(faces), method=method, mass=2.0)
        assert m.mass == pytest.approx(2.0)
        assert m.volume == pytest.approx(np.prod(BOX_SIZE), rel=1e-12)
        np.testing.assert_allclose(m.center_of_mass, BOX_CENTER, atol=1e-15)
        np.testing.assert_allclose(m.inertia, box_inertia(2.0, BOX_SIZE), rtol=1e-12, atol=1e-18)


def test_options_objects_and_keywords_are_the_same():
    options = ig.GraspObjectOptions(scale=2.0, mass={"density": 10.0}, repair={"fill_holes": True})
    assert options.import_options.scale == 2.0 and options.scale == 2.0
    assert options.mass.density == 10.0 and options.repair.fill_holes
    assert options.repair.wrap == ig.WrapPolicy.when_not_closed
    options.repair.wrap = "never"  # enums accept the library's names
    assert options.repair.wrap == ig.WrapPolicy.never
    assert options.to_dict()["repair"]["wrap"] == "never"
    with pytest.raises(TypeError, match="unknown option 'colour'"):
        ig.GraspObjectOptions(colour=1)
    with pytest.raises(ig.InputError, match="accepted: never, when-not-closed, always"):
        ig.WrapPolicy("sometimes")
    with pytest.raises(TypeError):  # pybind11's implicit conversion reports a type mismatch
        options.repair.wrap = "sometimes"
    assert str(ig.MassMethod.signed_tetrahedra) == "signed-tetrahedra"


def test_scaling_and_repair_report(tmp_path):
    vertices, faces = box_arrays(size=(1.0, 2.0, 3.0), center=(0.0, 0.0, 0.0))
    inward = write_off(tmp_path / "inward.off", vertices, [list(reversed(f)) for f in faces])
    obj = ig.GraspObject.load(str(inward), scale=0.01)
    report = obj.repair_report
    assert report.orientation_reversed and report.closed and report.volume_valid
    assert report.input_triangles == 12
    assert "orientation_reversed" in report.to_dict()
    assert str(report)  # the C++ text report
    assert obj.scale == pytest.approx(0.01)
    assert obj.mass.volume == pytest.approx(6e-6, rel=1e-12)  # integers are exact in float
    np.testing.assert_allclose(obj.bounds.extent, [0.01, 0.02, 0.03], rtol=1e-12)


def test_mesh_views_are_read_only_zero_copy_and_keep_the_object_alive(box_off):
    obj = ig.GraspObject.load(str(box_off))
    v, t = obj.vertices, obj.triangles
    assert v.dtype == np.float64 and v.shape == (obj.mesh.num_vertices, 3)
    assert t.dtype == np.uint32 and t.shape == (obj.mesh.num_triangles, 3)
    assert not v.flags.writeable and not t.flags.writeable
    with pytest.raises(ValueError):
        v[0, 0] = 1.0
    # The same C++ memory, not copies.
    assert np.shares_memory(v, obj.mesh.vertices) and np.shares_memory(t, obj.mesh.triangles)
    mesh_vertices = obj.mesh.vertices
    expected = np.array(v)
    del obj
    gc.collect()
    np.testing.assert_array_equal(v, expected)  # the base keeps the GraspObject alive
    np.testing.assert_array_equal(mesh_vertices, expected)
    assert isinstance(v.base, ig.GraspObject)
    assert isinstance(mesh_vertices.base, ig.TriangleMesh)


def test_bad_input_raises_input_error_with_the_library_message(tmp_path):
    missing = tmp_path / "missing.off"
    with pytest.raises(ig.InputError) as error:
        ig.GraspObject.load(str(missing))
    assert isinstance(error.value, ValueError)
    assert str(missing) in str(error.value)
    with pytest.raises(ig.InputError, match=r"vertices: shape \(4, 2\) \(accepted: N x 3\)"):
        ig.mass_properties(np.zeros((4, 2)), [[0, 1, 2]])
    with pytest.raises(ig.InputError):
        ig.mass_properties([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 7]])  # index out of range
    with pytest.raises(ig.InputError):
        ig.mass_properties([[0, 0, 0], [1, 0, np.nan], [0, 1, 0]], [[0, 1, 2]])
    with pytest.raises(ig.InputError):
        ig.mass_properties(np.zeros((0, 3)), np.zeros((0, 3), dtype=int))


def test_a_file_tripping_an_assimp_assert_is_refused_not_aborted(tmp_path):
    # Debian's assimp aborts the process on a failed internal check; the
    # library's Assimp::aiAssertViolation (import_header_check.cpp) must
    # replace it in this module too. The fuzzer's regression input: a flags
    # byte (bits 0-1 = 3: written as .ply), then the file.
    regression = (pathlib.Path(__file__).parents[1] / "fuzz" / "regressions" / "mesh_pipeline_fuzz"
                  / "ply_unknown_list_type_assert.bin").read_bytes()
    assert regression[0] & 3 == 3
    ply = tmp_path / "unknown_list_type.ply"
    ply.write_bytes(regression[1:])
    with pytest.raises(ig.InputError, match="assimp internal check failed"):
        ig.GraspObject.load(str(ply), import_options={"reader": "assimp"})
    # The library's own PLY reader refuses it by itself.
    with pytest.raises(ig.InputError, match="unknown list types"):
        ig.GraspObject.load(str(ply))


def test_open_mesh_has_a_contact_surface_and_a_solid():
    # The box of conftest without two triangles of one face: planned on its
    # ten triangles, weighed as the hole-filled box (docs/geometry.md).
    vertices, triangles = box_arrays()
    whole = ig.GraspObject.from_mesh(vertices, triangles)
    holed = ig.GraspObject.from_mesh(vertices, triangles[2:], repair={"max_hole_fraction": 0.9})
    assert holed.repair_report.solid_source == ig.SolidSource("hole-filled")
    assert holed.mesh.num_triangles == 10 and holed.solid.num_triangles == 12
    assert not holed.mass_is_approximate
    assert holed.mass.volume == pytest.approx(whole.mass.volume, rel=1e-12)
    assert holed.contains(np.array([BOX_CENTER, np.array(BOX_CENTER) + 10 * np.array(BOX_SIZE)])) == [True, False]
    assert holed.import_report.reader == "in-memory"
    wrapped = ig.GraspObject.from_mesh(vertices, triangles[2:])
    assert wrapped.mass_is_approximate and wrapped.repair_report.volume_uncertainty > 0


def test_file_reader_and_precision_are_reported(box_off):
    report = ig.GraspObject.load(str(box_off)).import_report
    assert report.reader == "inertigrasp-off" and report.precision == ig.CoordinatePrecision("double")
    assert ig.GraspObject.load(str(box_off), import_options={"reader": "assimp"}).import_report.precision == \
        ig.CoordinatePrecision("float32-reader")


def test_principal_frame_of_a_diagonal_tensor():
    frame = ig.principal_frame(np.diag([3.0, 1.0, 2.0]))
    np.testing.assert_allclose(frame.moments, [1.0, 2.0, 3.0])
    assert frame.distinct_moments == 3
    np.testing.assert_allclose(np.abs(frame.axes), [[0, 0, 1], [1, 0, 0], [0, 1, 0]], atol=1e-12)


def test_same_object_as_the_cli_inspect_command(cli, shared_mesh):
    import json
    import subprocess

    path = shared_mesh("bunny_decimated.off")
    out = subprocess.run([cli, "inspect", str(path), "--json", "--density", "1000"], capture_output=True, text=True,
                         timeout=300, check=True)
    expected = json.loads(out.stdout)
    obj = ig.GraspObject.load(str(path), mass={"density": 1000.0})
    m = obj.mass
    assert (obj.mesh.num_vertices, obj.mesh.num_triangles) == (expected["vertices"], expected["triangles"])
    assert m.volume == expected["volume"] and m.mass == expected["mass"]
    np.testing.assert_array_equal(m.center_of_mass, expected["center_of_mass"])
    np.testing.assert_array_equal(m.inertia, expected["inertia"])
    np.testing.assert_array_equal(m.principal.moments, expected["principal_moments"])
    np.testing.assert_array_equal(m.principal.axes, expected["principal_axes"])
    report = obj.repair_report.to_dict()
    for key, value in expected["repair"].items():
        assert report[key] == value, key
