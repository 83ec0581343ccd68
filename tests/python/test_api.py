"""The shape of the Python API itself: every public function and class of
inertigrasp._core has a docstring, option classes share the keyword /
to_dict / copy protocol, result records are read-only, Eigen-typed fields
of records are read-only zero-copy views, and C++ errors other than
InputError surface as RuntimeError or TypeError, never as a crash."""
import gc
import inspect

import numpy as np
import pytest

import inertigrasp as ig
from inertigrasp import _core

OPTION_CLASSES = [ig.ImportOptions, ig.RepairOptions, ig.MassOptions, ig.FeatureOptions, ig.GraspObjectOptions,
                  ig.Contact, ig.ConeOptions, ig.GripperDescription, ig.ApproachCone, ig.Environment,
                  ig.GeneratorOptions, ig.CollisionOptions, ig.RefineOptions, ig.PlanOptions]


def public_members():
    return [(name, getattr(_core, name)) for name in dir(_core) if not name.startswith("_")]


def test_every_public_function_and_class_has_a_docstring():
    undocumented = []
    for name, member in public_members():
        doc = member.__doc__ or ""
        if inspect.isclass(member):
            if not doc.strip():
                undocumented.append(name)
        elif callable(member):
            # pybind11 puts the signature on the first line.
            if not doc.partition("\n")[2].strip():
                undocumented.append(name)
    assert undocumented == []
    assert "INTO the object" in ig.test_force_closure.__doc__


@pytest.mark.parametrize("cls", OPTION_CLASSES, ids=lambda c: c.__name__)
def test_option_classes_share_one_protocol(cls):
    default = cls()
    assert set(default.to_dict()) == set(cls._fields)
    copy = default.copy()
    assert copy is not default and copy.to_dict() == default.to_dict()
    assert repr(default).startswith(cls.__name__ + "(")
    with pytest.raises(TypeError, match="unknown option"):
        cls(no_such_field=1)


def test_records_are_read_only_and_eigen_fields_are_views():
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    faces = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
    obj = ig.GraspObject.from_mesh(vertices, faces, name="tetrahedron")
    mass = obj.mass
    with pytest.raises(AttributeError):
        mass.volume = 2.0
    inertia, com = mass.inertia, mass.center_of_mass
    assert not inertia.flags.writeable and np.shares_memory(inertia, obj.mass.inertia)
    np.testing.assert_allclose(com, [0.25, 0.25, 0.25], atol=1e-15)  # the tetrahedron's centroid
    assert mass.volume == pytest.approx(1.0 / 6.0, rel=1e-14)
    del obj, mass
    gc.collect()
    np.testing.assert_allclose(com, [0.25, 0.25, 0.25], atol=1e-15)  # still alive through the view's base
    assert obj_name_of(ig.GraspObject.from_mesh(vertices, faces, name="t2")) == "t2"


def obj_name_of(obj):
    return obj.name


def test_wrong_argument_types_raise_type_error():
    with pytest.raises(TypeError):
        ig.GraspObject.load(42)
    with pytest.raises(TypeError):
        ig.plan("not an object")
    with pytest.raises(ig.InputError, match="triangles: dtype float64"):
        ig.mass_properties([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0.0, 1.0, 2.0]])


def test_options_and_environments_pickle_for_worker_processes():
    import pickle

    options = ig.PlanOptions(max_grasps=4, generation={"seed": 9, "mu": 0.3}, rho_policy="bbox-median",
                             report_metrics=["epsilon-linf"], refine={"enabled": True, "method": "sbplx"})
    back = pickle.loads(pickle.dumps(options))
    assert back.to_dict() == options.to_dict()
    assert back.rho_policy == ig.TorqueScalePolicy.bbox_median and back.generation.mu == 0.3
    X_OB = np.eye(4)
    X_OB[:3, 3] = [0.1, 0.0, 0.0]
    wall = ig.Obstacle([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]], X_OB=X_OB, name="wall")
    env = ig.Environment(obstacles=[wall], table_height=-0.02, approach_cone=ig.ApproachCone(half_angle=0.5))
    env2 = pickle.loads(pickle.dumps(env))
    assert env2.table_height == -0.02 and env2.approach_cone.half_angle == 0.5
    (obstacle,) = env2.obstacles
    assert obstacle.name == "wall"
    np.testing.assert_array_equal(obstacle.X_OB, X_OB)
    np.testing.assert_array_equal(obstacle.mesh.vertices, [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    jaw = pickle.loads(pickle.dumps(ig.gripper("parallel-jaw")))
    assert jaw == ig.gripper("parallel-jaw")
