"""inertigrasp: grasp planning from inertial properties, from Python.

Bindings of the C++ library (pybind11; module ``inertigrasp._core``):

- geometry: ``GraspObject.load(file, scale=..., repair={...})`` (import,
  repair, mass properties, principal frame), ``import_mesh``,
  ``repair_mesh``, ``mass_properties``, ``principal_frame``, ``TriangleMesh``;
- wrench: ``primitive_wrenches``, ``friction_cone_edges``, ``grasp_matrix``,
  ``tangent_frame``, ``torque_scale``;
- closure and quality: ``closure_tests()`` / ``test_force_closure(id, ...)``,
  ``quality_metrics()`` / ``evaluate_quality(id, ...)`` /
  ``evaluate_qualities(...)`` on contacts given as N x 3 positions, N x 3
  INWARD normals and mu;
- planner: ``plan(object, gripper, environment, max_grasps=10, ...)`` or
  ``Planner(...).plan(...)`` with every ``PlanOptions`` field as a keyword,
  ``gripper(name_or_file)``, ``Environment``, ``Obstacle``; results as numpy
  arrays (``PlanResult.poses`` N x 4 x 4, ``contacts`` N x k x 3, ...);
- simulation: ``simulate(object, result, gripper, density=..., mass=...)``
  executes the plan's grasps in MuJoCo (close, lift, shake) and returns one
  dict per grasp (``success``, ``slip_translation``, ...).

Conventions: object frame of the mesh file after scaling, metres; contact
normals point into the object; wrenches (f, tau / rho) about the centre of
mass. Bad input raises ``inertigrasp.InputError`` (a ValueError) with the
C++ message. ``TqdmProgress`` (inertigrasp.progress) draws a tqdm bar for
``plan(..., progress=...)``.

The module imports without numpy (e.g. under an interpreter that lacks it),
but every function taking or returning arrays then raises ImportError.
"""
from ._core import *  # noqa: F401,F403  (the bindings are the API)
from ._core import InputError  # noqa: F401  (not picked up by * on some pybind11 versions)
from .progress import TqdmProgress  # noqa: F401

__version__ = "0.1.0"
