"""Wrenches, every registered force-closure test and quality metric through
the bindings, on the canonical equator grasp of docs/algorithms.md section 4
(unit sphere, three contacts at 0/120/240 degrees, inward normals, mu 0.5,
m = 8): Q1 = 0.275925, Q_inf = 0.670820, not FC with mu = 0; grasp matrix
G G^T = diag(3, 3, 3, 1.5, 1.5, 3). When the CLI is available the same
contacts go through `inertigrasp evaluate` and every metric and decision
must be identical."""
import json
import math
import subprocess

import numpy as np
import pytest

import inertigrasp as ig

ANGLES = [0.0, 2 * math.pi / 3, 4 * math.pi / 3]
POSITIONS = np.array([[math.cos(a), math.sin(a), 0.0] for a in ANGLES])
NORMALS = -POSITIONS  # inward


def test_registries_list_every_test_and_metric():
    closure_ids = [t["id"] for t in ig.closure_tests()]
    assert closure_ids == ["li-geometric", "li-geometric-coulomb", "nguyen-antipodal", "lp-margin", "lp-exact",
                           "hull-qhull", "hull-exact"]
    metric_ids = [q["id"] for q in ig.quality_metrics()]
    assert "epsilon-l1/fast" in metric_ids and "epsilon-linf" in metric_ids and "tws-ellipsoid" in metric_ids
    assert all(q["direction"] in ("higher-is-better", "lower-is-better") for q in ig.quality_metrics())


def test_epsilon_of_the_equator_grasp_matches_the_closed_form():
    for metric in [q["id"] for q in ig.quality_metrics() if q["id"].startswith("epsilon-l1")]:
        r = ig.evaluate_quality(metric, POSITIONS, NORMALS, mu=0.5)
        assert r.status == "decided", (metric, r.reason)
        assert r.value == pytest.approx(0.275925, abs=5e-7), metric
        assert r.conventions.cone.edges == 8 and r.conventions.rho.value == 1.0
    assert ig.evaluate_quality("epsilon-linf", POSITIONS, NORMALS, mu=0.5).value == pytest.approx(0.670820, abs=5e-7)
    # Sphere of radius r with rho = r: the same Q1 (docs/algorithms.md section 4).
    r = ig.evaluate_quality("epsilon-l1/fast", 3.0 * POSITIONS, NORMALS, rho=3.0)
    assert r.value == pytest.approx(0.275925, abs=5e-7)


def test_every_applicable_closure_test_decides_force_closure():
    decided = 0
    for test in ig.closure_tests():
        r = ig.test_force_closure(test["id"], POSITIONS, NORMALS, mu=0.5)
        if r.status == "not-applicable":
            continue
        decided += 1
        assert r.status == "decided" and r.force_closure and bool(r), (test["id"], r.reason)
        assert r.method == test["id"]
        frictionless = ig.test_force_closure(test["id"], POSITIONS, NORMALS, mu=0.0)
        assert not frictionless.force_closure, test["id"]
    assert decided >= 5


def test_grasp_matrix_and_primitive_wrenches_of_the_equator_grasp():
    G = ig.grasp_matrix(POSITIONS, NORMALS)
    assert G.shape == (6, 9)
    np.testing.assert_allclose(G @ G.T, np.diag([3, 3, 3, 1.5, 1.5, 3]), atol=1e-12)
    W, index = ig.primitive_wrenches(POSITIONS, NORMALS, mu=0.5, edges=8)
    assert W.shape == (6, 24) and list(index) == [i // 8 for i in range(24)]
    # Pinned cone: unit normal component, first edge along t1 = z x n.
    np.testing.assert_allclose(W[:3, 0], NORMALS[0] + 0.5 * np.cross([0, 0, 1], NORMALS[0]), atol=1e-12)
    edges = ig.friction_cone_edges(NORMALS[0], 0.5, edges=8)
    np.testing.assert_allclose(edges, W[:3, :8], atol=1e-15)
    assert ig.wrench_rank(W) == 6


def test_degenerate_contacts_give_a_status_and_bad_options_raise():
    bad = NORMALS.copy()
    bad[1] = [np.nan, 0, 0]
    assert ig.test_force_closure("lp-margin", POSITIONS, bad).status == "degenerate-input"
    assert ig.evaluate_quality("epsilon-l1/fast", POSITIONS, bad).status == "degenerate-input"
    with pytest.raises(ig.InputError, match="unknown force-closure test 'nope' \\(known: li-geometric"):
        ig.test_force_closure("nope", POSITIONS, NORMALS)
    with pytest.raises(ig.InputError, match="nope"):
        ig.evaluate_quality("nope", POSITIONS, NORMALS)
    with pytest.raises(ig.InputError, match="friction cone edges m = 2"):
        ig.evaluate_quality("epsilon-l1/fast", POSITIONS, NORMALS, edges=2)
    with pytest.raises(ig.InputError, match="normals: 2 rows for 3 positions"):
        ig.test_force_closure("lp-margin", POSITIONS, NORMALS[:2])
    with pytest.raises(ig.InputError, match="needs object="):
        ig.evaluate_quality("epsilon-l1/fast", POSITIONS, NORMALS, rho="bbox-median")


def test_same_values_as_the_cli_evaluate_command(cli, tmp_path):
    contacts = {"contacts": [{"position": list(p), "normal": list(n), "mu": 0.5} for p, n in zip(POSITIONS, NORMALS)]}
    path = tmp_path / "contacts.json"
    path.write_text(json.dumps(contacts))
    out = subprocess.run([cli, "evaluate", str(path)], capture_output=True, text=True, timeout=300, check=True)
    expected = json.loads(out.stdout)
    results = ig.evaluate_qualities(POSITIONS, NORMALS, mu=0.5)
    assert set(results) == set(expected["metrics"])
    for metric, r in results.items():
        e = expected["metrics"][metric]
        assert r.status == e["status"], metric
        if e["value"] is not None:
            assert r.value == e["value"], metric  # the same library: bit-identical
    for test in ig.closure_tests():
        r = ig.test_force_closure(test["id"], POSITIONS, NORMALS, mu=0.5)
        e = expected["closure"][test["id"]]
        assert (r.force_closure, r.status) == (e["force_closure"], e["status"]), test["id"]
        assert r.margin == e.get("margin"), test["id"]
