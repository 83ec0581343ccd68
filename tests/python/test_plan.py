"""The planner through the bindings: result arrays (shapes, dtypes, rigid
poses, contacts on the surface), identity with the CLI's JSON for the same
options, thread-count invariance, the GIL released while planning, the
progress callback and cancellation, error mapping, zero-copy result views,
environments, and a shared real mesh."""
import gc
import io
import json
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import inertigrasp as ig
from conftest import BOX_CENTER, BOX_SIZE, box_arrays


def box_object(path):
    return ig.GraspObject.load(str(path))


def check_arrays(result, contacts_per_grasp):
    n = len(result)
    assert result.poses.shape == (n, 4, 4) and result.poses.dtype == np.float64
    assert result.scores.shape == (n,) and result.scores.dtype == np.float64
    assert result.candidates.shape == (n,) and result.candidates.dtype == np.uint64
    for name in ("contacts", "normals", "fingertip_centers"):
        array = getattr(result, name)
        assert array.shape == (n, contacts_per_grasp, 3) and array.dtype == np.float64, name
    assert result.mu.shape == (n, contacts_per_grasp)
    for pose in result.poses:
        R = pose[:3, :3]
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-9)
        assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-9)
        np.testing.assert_array_equal(pose[3], [0, 0, 0, 1])
    np.testing.assert_allclose(np.linalg.norm(result.normals, axis=2), 1.0, atol=1e-9)
    if result.higher_is_better:
        assert np.all(np.diff(result.scores) <= 0)
    np.testing.assert_array_equal(result.metrics[result.metric], result.scores)
    assert result.closure[result.closure_test].all()


def test_plan_on_a_box_gives_rigid_poses_and_contacts_on_the_surface(box_off):
    obj = box_object(box_off)
    result = ig.plan(obj, max_grasps=10)
    assert 0 < len(result) <= 10
    assert result.stats.force_closure_grasps >= len(result)
    check_arrays(result, 3)
    # Every contact lies on a face of the box: one coordinate at a half-size.
    offset = np.abs(result.contacts - np.array(BOX_CENTER)) - np.array(BOX_SIZE) / 2
    assert np.all(np.min(np.abs(offset), axis=2) < 1e-9)
    assert np.all(offset < 1e-9)
    # Inward normals point from the contact towards the inside of the box.
    toward_center = np.array(BOX_CENTER) - result.contacts
    assert np.all(np.sum(toward_center * result.normals, axis=2) > 0)


def test_results_are_identical_to_the_cli_json(cli, box_off, tmp_path):
    out = tmp_path / "plan.json"
    subprocess.run([cli, "plan", str(box_off), "--grasps", "10", "--report-metric", "epsilon-linf",
                    "--json", str(out), "--quiet"], check=True, timeout=300)
    expected = json.loads(out.read_text())
    result = ig.plan(box_object(box_off), max_grasps=10, report_metrics=["epsilon-linf"])
    assert len(result) == len(expected["grasps"])
    assert result.closure_test == expected["closure_test"] and result.metric == expected["metric"]
    assert result.conventions.rho.value == expected["conventions"]["rho"]
    assert result.stats.candidates == expected["stats"]["candidates"]
    assert result.stats.force_closure_grasps == expected["stats"]["force_closure_grasps"]
    for i, g in enumerate(expected["grasps"]):
        assert result.candidates[i] == g["candidate"]
        assert result.scores[i] == g["score"]
        np.testing.assert_array_equal(result.poses[i], np.array(g["X_OG"]))
        np.testing.assert_array_equal(result.contacts[i], [c["position"] for c in g["contacts"]])
        np.testing.assert_array_equal(result.normals[i], [c["normal"] for c in g["contacts"]])
        np.testing.assert_array_equal(result.fingertip_centers[i], [c["fingertip_center"] for c in g["contacts"]])
        for metric, value in g["metrics"].items():
            assert result.metrics[metric][i] == value


def test_options_object_keywords_and_thread_counts_agree(box_off):
    obj = box_object(box_off)
    options = ig.PlanOptions(max_grasps=5, generator="surface-random", budget=300, generation={"seed": 7})
    assert options.generation.seed == 7 and options.cone.edges == 8
    one = ig.Planner(obj).plan(options, threads=1)
    two = ig.plan(obj, generator="surface-random", budget=300, max_grasps=5, generation={"seed": 7}, threads=2)
    assert len(one) == len(two) > 0
    np.testing.assert_array_equal(one.poses, two.poses)
    np.testing.assert_array_equal(one.scores, two.scores)
    assert one.stats.candidates == 300


def test_inertia_ablation_options_by_name_and_json(box_off):
    o = ig.GeneratorOptions(seed=3)
    assert o.inertia.center == ig.InertiaCenter.center_of_mass and o.inertia.jitter == 0.0
    o.inertia.center = "bounding-box"
    o.inertia.directions = "random"
    o.inertia.order = ig.InertiaOrder.shuffled
    o.inertia.jitter = 0.25
    text = o.to_json()
    for key in ('"center":"bounding-box"', '"directions":"random"', '"order":"shuffled"', '"jitter":0.25'):
        assert key in text
    assert ig.GeneratorOptions.from_json(text).inertia.order == ig.InertiaOrder.shuffled
    with pytest.raises(ig.InputError, match="center-of-mass"):
        ig.InertiaCenter("middle")
    # A randomised option makes the inertia plan follow the seed.
    obj = box_object(box_off)
    plans = [ig.plan(obj, budget=200, generation={"seed": s, "inertia": {"jitter": 0.5}}, threads=1) for s in (0, 1)]
    assert plans[0].stats.candidates == 200
    assert not np.array_equal(plans[0].poses, plans[1].poses)


def test_result_views_are_read_only_and_keep_the_result_alive(box_off):
    result = ig.plan(box_object(box_off), max_grasps=3)
    poses, scores = result.poses, result.scores
    assert not poses.flags.writeable and not scores.flags.writeable
    with pytest.raises(ValueError):
        poses[0, 0, 0] = 2.0
    assert np.shares_memory(poses, result.poses)  # views of the same C++ vector
    assert result.grasps[0].score == scores[0]
    np.testing.assert_array_equal(result.grasps[0].grasp.X_OG, poses[0])
    expected = np.array(poses)
    del result
    gc.collect()
    np.testing.assert_array_equal(poses, expected)
    assert isinstance(poses.base, ig.PlanResult)


def test_progress_callback_reports_every_chunk(box_off):
    calls = []
    result = ig.plan(box_object(box_off), progress=lambda done, total: calls.append((done, total)))
    assert calls, "progress never called"
    assert [d for d, _ in calls] == sorted(d for d, _ in calls)
    assert calls[-1][0] == result.stats.candidates == calls[-1][1]
    with ig.TqdmProgress(file=io.StringIO()) as bar:  # the documented tqdm wrapper
        ig.plan(box_object(box_off), progress=bar)
        assert bar.bar.n == bar.bar.total > 0


def _long_plan_options():
    # Random surface candidates on the box: no early end, a few seconds.
    return dict(generator="surface-random", budget=20000, threads=1, max_grasps=1)


def test_the_gil_is_released_while_planning(box_off):
    obj = box_object(box_off)
    start = time.perf_counter()
    ig.plan(obj, **_long_plan_options())
    plan_seconds = time.perf_counter() - start

    # Pure-Python work sized to a quarter of the plan's duration.
    def spin(n):
        x = 0
        for i in range(n):
            x += i
        return x

    n = 100000
    start = time.perf_counter()
    spin(n)
    n = max(n, int(n * 0.25 * plan_seconds / (time.perf_counter() - start)))

    worker = threading.Thread(target=lambda: ig.plan(obj, **_long_plan_options()))
    worker.start()
    time.sleep(0.01)
    spin(n)  # with the GIL held by plan() this would only run in the progress callbacks' gaps
    still_planning = worker.is_alive()
    worker.join()
    assert still_planning, f"Python work of ~{0.25 * plan_seconds:.2f} s did not finish before a {plan_seconds:.2f} s plan"


def test_an_exception_in_the_progress_callback_cancels_the_plan(box_off):
    class Stop(Exception):
        pass

    def stop(done, total):
        raise Stop(f"{done}/{total}")

    with pytest.raises(Stop, match="^16/20000$"):
        ig.plan(box_object(box_off), progress=stop, **_long_plan_options())


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(), reason="signals need the main thread")
def test_ctrl_c_cancels_the_plan_at_a_chunk_boundary(box_off):
    obj = box_object(box_off)
    timer = threading.Timer(0.2, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        ig.plan(obj, generator="surface-random", budget=10**7, threads=1)
    timer.join()
    assert time.perf_counter() - start < 60


def test_errors_map_to_input_error_with_the_cli_message(cli, box_off):
    obj = box_object(box_off)
    with pytest.raises(ig.InputError) as error:
        ig.plan(obj, metric="no-such-metric")
    assert isinstance(error.value, ValueError)
    cli_run = subprocess.run([cli, "plan", str(box_off), "--metric", "no-such-metric", "--quiet"],
                             capture_output=True, text=True, timeout=300)
    assert cli_run.returncode == 2
    assert cli_run.stderr.strip() == "inertigrasp: " + str(error.value)
    with pytest.raises(ig.InputError, match="no-such-gripper"):
        ig.plan(obj, gripper="no-such-gripper")
    with pytest.raises(TypeError, match="unknown option 'max_grapss'"):
        ig.plan(obj, max_grapss=3)
    with pytest.raises(ig.InputError):
        ig.plan(obj, threads=-1)


def test_grippers_and_environments(box_off, tmp_path):
    obj = box_object(box_off)
    assert ig.builtin_gripper_names() == ["two-finger-three-contact", "parallel-jaw", "three-finger"]
    jaw = ig.gripper("parallel-jaw")
    assert jaw.kind == ig.GripperKind.parallel_jaw and jaw.fingertips == 2
    jaw.save(str(tmp_path / "jaw.json"))
    assert ig.gripper(str(tmp_path / "jaw.json")) == jaw
    check_arrays(ig.plan(obj, gripper=jaw, max_grasps=4), 2)

    free = ig.plan(obj, max_grasps=0)
    # A table just below the box's bottom face rejects the grasps reaching under it.
    bottom = BOX_CENTER[2] - BOX_SIZE[2] / 2
    on_table = ig.plan(obj, environment=ig.Environment(table_height=bottom), max_grasps=0)
    assert on_table.stats.rejected_reachability > 0 and len(on_table) < len(free)
    assert np.all(on_table.fingertip_centers[:, :, 2] >= bottom)
    # A wall box placed by a pose adds collisions.
    v, f = box_arrays(size=(0.01, 0.3, 0.3), center=(0, 0, 0))
    X_OB = np.eye(4)
    X_OB[:3, 3] = [BOX_CENTER[0] + 0.06, BOX_CENTER[1], BOX_CENTER[2]]
    wall = ig.Obstacle(v, f, X_OB=X_OB, name="wall")
    walled = ig.plan(obj, environment=ig.Environment(obstacles=[wall]), max_grasps=0)
    assert walled.stats.rejected_collision > free.stats.rejected_collision
    with pytest.raises(ig.InputError, match="not a rigid pose"):
        ig.Obstacle(v, f, X_OB=2 * np.eye(4))


def test_plan_on_a_shared_mesh(shared_mesh):
    obj = ig.GraspObject.load(str(shared_mesh("bunny_decimated.off")))
    result = ig.plan(obj, max_grasps=5, stop_when_found=True, report_metrics=["epsilon-linf"])
    assert len(result) == 5
    check_arrays(result, 3)
    assert result.metrics["epsilon-linf"].shape == (5,)
    # Contacts lie on the repaired surface: within round-off of a vertex's scale.
    points = result.contacts.reshape(-1, 3)
    assert np.all(obj.distance_to_feature_edge(points) >= 0)
    lo, hi = obj.bounds.min, obj.bounds.max
    assert np.all(points >= lo - 1e-9) and np.all(points <= hi + 1e-9)


def test_candidate_log_has_one_record_per_candidate(box_off):
    result = ig.plan(box_object(box_off), budget=64, record_candidates=True, record_candidate_grasps=True)
    log = result.candidate_log
    assert [c.index for c in log] == list(range(result.stats.candidates))
    accepted = [c for c in log if c.stage == "accepted"]
    assert len(accepted) == result.stats.force_closure_grasps == len(result)
    assert sorted(c.score for c in accepted) == sorted(result.scores)
    assert all(c.grasp is not None for c in accepted)
    assert ig.plan(box_object(box_off), budget=16).candidate_log == []


def test_one_planner_serves_two_python_threads_at_once(box_off):
    planner = ig.Planner(box_object(box_off), "three-finger")
    results = [None, None]

    def run(i):
        results[i] = planner.plan(generator="borst-random", budget=400, generation={"seed": 5}, threads=1)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results[0]) > 0
    np.testing.assert_array_equal(results[0].poses, results[1].poses)
    np.testing.assert_array_equal(results[0].contacts, results[1].contacts)
    check_arrays(results[0], 3)


def test_obstacle_from_a_file_matches_the_cli(cli, box_off, tmp_path):
    from conftest import write_off

    v, f = box_arrays(size=(0.01, 0.3, 0.3), center=(0, 0, 0))
    wall_file = write_off(tmp_path / "wall.off", v, f)
    x = BOX_CENTER[0] + 0.06
    X_OB = np.eye(4)
    X_OB[:3, 3] = [x, BOX_CENTER[1], BOX_CENTER[2]]
    wall = ig.Obstacle.from_file(str(wall_file), X_OB=X_OB)
    np.testing.assert_array_equal(wall.X_OB, X_OB)
    result = ig.plan(box_object(box_off), environment=ig.Environment(obstacles=[wall]), max_grasps=10)
    out = tmp_path / "plan.json"
    subprocess.run([cli, "plan", str(box_off), "--obstacle", str(wall_file), "--obstacle-pose",
                    f"{x!r},{BOX_CENTER[1]!r},{BOX_CENTER[2]!r}", "--json", str(out), "--quiet"],
                   check=True, timeout=300)
    expected = json.loads(out.read_text())
    assert result.stats.rejected_collision == expected["stats"]["rejected"]["collision"]
    assert [int(c) for c in result.candidates] == [g["candidate"] for g in expected["grasps"]]


def test_refinement_options_reach_the_planner_like_the_cli(cli, box_off, tmp_path):
    out = tmp_path / "plan.json"
    subprocess.run([cli, "plan", str(box_off), "--grasps", "3", "--refine", "--refine-method", "bobyqa",
                    "--refine-evaluations", "20", "--refine-grasps", "2", "--json", str(out), "--quiet"],
                   check=True, timeout=300)
    expected = json.loads(out.read_text())
    result = ig.plan(box_object(box_off), max_grasps=3,
                     refine={"enabled": True, "method": "bobyqa", "max_evaluations": 20, "grasps": 2})
    refined = [g.refinement for g in result.grasps if g.refinement is not None]
    assert len(refined) == 2 and all(r.method == ig.RefineMethod.bobyqa for r in refined)
    assert all(r.quality_after >= r.quality_before for r in refined)
    assert result.stats.refine_evaluations == expected["stats"]["refine_evaluations"]
    for i, g in enumerate(expected["grasps"]):
        assert result.scores[i] == g["score"]
        np.testing.assert_array_equal(result.poses[i], np.array(g["X_OG"]))
        if g["refinement"] is not None:
            assert result.grasps[i].refinement.evaluations == g["refinement"]["evaluations"]


def test_simulate_matches_the_cli_physics(cli, box_off, tmp_path):
    """ig.simulate gives the physics `plan --simulate` writes for the same
    plan (wall-clock seconds aside), at the given density."""
    out = tmp_path / "plan.json"
    subprocess.run([cli, "plan", str(box_off), "--grasps", "2", "--threads", "1", "--simulate", "--density", "700",
                    "--json", str(out), "--quiet"], check=True, timeout=300)
    expected = json.loads(out.read_text())
    obj = box_object(box_off)
    result = ig.plan(obj, max_grasps=2, threads=1)
    trials = ig.simulate(obj, result, "two-finger-three-contact", density=700, threads=1)
    assert len(trials) == len(expected["grasps"]) == 2
    volume = BOX_SIZE[0] * BOX_SIZE[1] * BOX_SIZE[2]
    for trial, grasp in zip(trials, expected["grasps"]):
        physics = grasp["physics"]
        for key in ("success", "slip_translation", "slip_rotation", "grip_force", "shake_acceleration", "mass",
                    "sim_seconds", "status", "reason", "contacts_at_end"):
            assert trial[key] == physics[key], key
        assert trial["mass"] == pytest.approx(700 * volume, rel=1e-12)
    assert len(ig.simulate(obj, result, grasps=1, mass=0.3)) == 1
    with pytest.raises(ig.InputError):
        ig.simulate(obj, result, density=-1)
    with pytest.raises(ig.InputError):
        ig.simulate(obj, result, density=700, mass=0.3)
