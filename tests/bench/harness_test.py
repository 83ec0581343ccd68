"""End-to-end tests of inertigrasp-bench (bench/harness/) on bench/experiments/tiny.json.

The tiny config: a box written for the tests (always present), the knight
from the shared meshes (skipped when the folder is absent) and a missing
file, x {inertia, surface-random} x {no refinement, cobyla} x seeds {0, 1},
budget 40, comparing li-geometric and lp-margin on every candidate that
reached the closure stage and epsilon-l1/fast and gws-volume on every
force-closure grasp (gws-volume on the first three only, compare_limits),
and the best grasp of every run executed in MuJoCo at 500 kg/m^3 (simulate).

    harness_test.py BENCH_BINARY TINY_JSON SHARED_MESHES_DIR
"""
import json
import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
import unittest

BENCH, TINY, SHARED = sys.argv[1], sys.argv[2], sys.argv[3]
KNIGHT_PRESENT = os.path.isfile(os.path.join(SHARED, "decimated-knight.off"))
OK_OBJECTS = 2 if KNIGHT_PRESENT else 1
CONFIGS_PER_OBJECT = 4  # 2 generators x 2 refine settings
SEEDS = 2
BUDGET = 40


def run_bench(config, db, *extra, check=True):
    env = dict(os.environ, SHARED_MESHES=SHARED)
    proc = subprocess.run([BENCH, config, "--db", db, "--size", "tiny", *extra], env=env,
                          capture_output=True, text=True, timeout=600)
    if check and proc.returncode != 0:
        raise AssertionError(f"inertigrasp-bench failed ({proc.returncode}):\n{proc.stderr}")
    return proc


def counts(db):
    con = sqlite3.connect(db)
    try:
        return {t: con.execute(f"SELECT count(*) FROM {t}").fetchone()[0]
                for t in ("experiments", "configurations", "runs", "candidates", "closure_decisions",
                          "metric_values", "refinements", "physics")}
    finally:
        con.close()


def content(db):
    """Everything a rerun must reproduce, keyed independently of row ids and timings."""
    con = sqlite3.connect(db)
    try:
        rows = con.execute(
            "SELECT c.key, r.seed, k.idx, k.stage, k.reason, k.score FROM candidates k "
            "JOIN runs r ON r.id = k.run_id JOIN configurations c ON c.id = r.configuration_id").fetchall()
        decisions = con.execute(
            "SELECT c.key, r.seed, d.idx, d.test, d.decision FROM closure_decisions d "
            "JOIN runs r ON r.id = d.run_id JOIN configurations c ON c.id = r.configuration_id").fetchall()
        values = con.execute(
            "SELECT c.key, r.seed, m.idx, m.metric, m.value FROM metric_values m "
            "JOIN runs r ON r.id = m.run_id JOIN configurations c ON c.id = r.configuration_id").fetchall()
        return sorted(rows, key=repr), sorted(decisions, key=repr), sorted(values, key=repr)
    finally:
        con.close()


class Reference:
    """One uninterrupted tiny run, shared by the tests that compare against it."""
    directory = tempfile.TemporaryDirectory()
    db = os.path.join(directory.name, "reference.sqlite")
    proc = None

    @classmethod
    def get(cls):
        if cls.proc is None:
            cls.proc = run_bench(TINY, cls.db)
        return cls.db


class TinyDatabase(unittest.TestCase):
    def setUp(self):
        self.db = Reference.get()
        self.con = sqlite3.connect(self.db)
        self.con.row_factory = sqlite3.Row

    def tearDown(self):
        self.con.close()

    def q(self, sql, *args):
        return self.con.execute(sql, args).fetchall()

    def test_experiment_row_describes_the_machine_and_build(self):
        (e,) = self.q("SELECT * FROM experiments")
        self.assertEqual((e["name"], e["size"]), ("tiny", "tiny"))
        for column in ("host", "cpu", "compiler", "build_type", "git_commit", "library_version", "started_at",
                       "finished_at"):
            self.assertTrue(e[column], column)
        self.assertGreaterEqual(e["cores"], 1)
        self.assertEqual(json.loads(e["config_json"])["experiment"], "tiny")

    def test_configurations_ok_and_skipped(self):
        rows = self.q("SELECT * FROM configurations")
        self.assertEqual(len(rows), 3 * CONFIGS_PER_OBJECT)
        by_object = {}
        for r in rows:
            by_object.setdefault(r["object_name"], []).append(r)
            self.assertEqual(json.loads(r["params_json"]), json.loads(r["key"]))
        for r in by_object["missing"]:
            self.assertEqual(r["status"], "skipped")
            self.assertIn("not found", r["skip_reason"])
        for r in by_object["box"]:
            self.assertEqual(r["status"], "ok")
            self.assertEqual(r["facets"], 12)
            self.assertGreater(r["preprocessing_seconds"], 0)
        for r in by_object["knight"]:
            if KNIGHT_PRESENT:
                self.assertEqual(r["status"], "ok")
                self.assertEqual(r["decimate_to"], 400)
                self.assertTrue(396 <= r["facets"] <= 400, r["facets"])
            else:
                self.assertEqual(r["status"], "skipped")
        self.assertEqual({r["generator"] for r in rows}, {"inertia", "surface-random"})
        self.assertEqual({r["refine"] for r in rows}, {None, "cobyla"})

    def test_runs_count_and_stage_totals(self):
        runs = self.q("SELECT * FROM runs")
        self.assertEqual(len(runs), OK_OBJECTS * CONFIGS_PER_OBJECT * SEEDS)
        for r in runs:
            self.assertEqual(r["status"], "ok", r["error"])
            self.assertEqual(r["candidates"], BUDGET)
            self.assertEqual(r["threads"], 1)
            stages = dict(self.q("SELECT stage, count(*) FROM candidates WHERE run_id = ? GROUP BY stage", r["id"]))
            self.assertEqual(sum(stages.values()), r["candidates"])
            self.assertEqual(stages.get("generation", 0), r["generation_failures"])
            self.assertEqual(stages.get("reachability", 0), r["rejected_reachability"])
            self.assertEqual(stages.get("collision", 0), r["rejected_collision"])
            self.assertEqual(stages.get("closure", 0), r["rejected_closure"])
            self.assertEqual(stages.get("quality", 0), r["rejected_quality"])
            self.assertEqual(stages.get("accepted", 0), r["force_closure_grasps"])
            self.assertEqual(sum(json.loads(r["generation_failure_reasons"]).values()), r["generation_failures"])
            self.assertGreater(r["total_seconds"], 0)
            self.assertGreaterEqual(r["total_seconds"], r["planning_seconds"])
            self.assertGreater(r["cpu_seconds"], 0)
            self.assertGreaterEqual(r["load_average"], 0)
            (first,) = self.q("SELECT min(idx) FROM candidates WHERE run_id = ? AND stage = 'accepted'", r["id"])[0]
            self.assertEqual(first, r["first_force_closure_candidate"])

    def test_scores_and_best_quality(self):
        box = self.q("SELECT r.* FROM runs r JOIN configurations c ON c.id = r.configuration_id "
                     "WHERE c.object_name = 'box' AND c.generator = 'inertia'")
        self.assertTrue(all(r["force_closure_grasps"] > 0 for r in box))
        for r in self.q("SELECT r.* FROM runs r JOIN configurations c ON c.id = r.configuration_id "
                        "WHERE c.refine IS NULL"):
            (best,) = self.q("SELECT max(score) FROM candidates WHERE run_id = ? AND stage = 'accepted'", r["id"])[0]
            self.assertEqual(best, r["best_quality"])
        self.assertEqual(self.q("SELECT count(*) FROM candidates WHERE stage = 'accepted' AND score IS NULL")[0][0], 0)
        self.assertEqual(self.q("SELECT count(*) FROM candidates WHERE stage != 'accepted' AND score IS NOT NULL")[0][0], 0)
        # Epsilon is positive on force-closure grasps, and 0.01-0.1 on a hand-sized box (rho = max radius).
        low, high = self.q("SELECT min(score), max(score) FROM candidates WHERE stage = 'accepted'")[0]
        self.assertGreater(low, 0)
        self.assertLess(high, 1)

    def test_inertia_seeds_are_identical_distinct_rows(self):
        pairs = self.q("SELECT c.id AS cid FROM configurations c WHERE c.generator = 'inertia' AND c.status = 'ok'")
        for p in pairs:
            seeds = self.q("SELECT id FROM runs WHERE configuration_id = ? ORDER BY seed", p["cid"])
            self.assertEqual(len(seeds), 2)
            a, b = ([tuple(x) for x in self.q("SELECT idx, stage, score FROM candidates WHERE run_id = ? ORDER BY idx",
                                              s["id"])] for s in seeds)
            self.assertEqual(a, b)

    def test_closure_decisions_cover_the_closure_stage(self):
        for r in self.q("SELECT id FROM runs"):
            reached = {row[0]: row[1] for row in self.q(
                "SELECT idx, stage FROM candidates WHERE run_id = ? AND stage IN ('closure', 'quality', 'accepted')",
                r["id"])}
            decisions = self.q("SELECT idx, test, decision, seconds FROM closure_decisions WHERE run_id = ?", r["id"])
            self.assertEqual(len(decisions), 2 * len(reached))
            for d in decisions:
                self.assertIn(d["idx"], reached)
                self.assertGreater(d["seconds"], 0)
                # The planner filtered with li-geometric: the harness's own li-geometric agrees.
                if d["test"] == "li-geometric":
                    if reached[d["idx"]] == "closure":
                        self.assertIn(d["decision"], (0, None))
                    else:
                        self.assertEqual(d["decision"], 1)

    def test_metric_values_on_every_force_closure_grasp(self):
        for r in self.q("SELECT id, force_closure_grasps FROM runs"):
            values = self.q("SELECT m.idx, m.metric, m.value, m.seconds, k.score, k.stage FROM metric_values m "
                            "JOIN candidates k ON k.run_id = m.run_id AND k.idx = m.idx WHERE m.run_id = ?", r["id"])
            # compare_limits caps gws-volume at the first 3 force-closure grasps of each run.
            self.assertEqual(len(values), r["force_closure_grasps"] + min(3, r["force_closure_grasps"]))
            first_three = [row[0] for row in self.q(
                "SELECT idx FROM candidates WHERE run_id = ? AND stage = 'accepted' ORDER BY idx LIMIT 3", r["id"])]
            self.assertEqual(sorted(v["idx"] for v in values if v["metric"] == "gws-volume"), first_three)
            for v in values:
                self.assertEqual(v["stage"], "accepted")
                self.assertGreater(v["seconds"], 0)
                if v["metric"] == "epsilon-l1/fast":  # the ranking metric, recomputed: the same number
                    self.assertAlmostEqual(v["value"], v["score"], delta=1e-12)
                else:
                    self.assertGreater(v["value"], 0)

    def test_refinements_never_lower_the_quality(self):
        rows = self.q("SELECT f.*, c.refine FROM refinements f JOIN runs r ON r.id = f.run_id "
                      "JOIN configurations c ON c.id = r.configuration_id")
        runs_with_grasps = self.q("SELECT count(*) FROM runs r JOIN configurations c ON c.id = r.configuration_id "
                                  "WHERE c.refine = 'cobyla' AND r.force_closure_grasps > 0")[0][0]
        self.assertEqual(len(rows), runs_with_grasps)
        for f in rows:
            self.assertEqual((f["refine"], f["method"]), ("cobyla", "cobyla"))
            self.assertGreaterEqual(f["quality_after"], f["quality_before"])
            self.assertTrue(1 <= f["evaluations"] <= 8)


class Resumption(unittest.TestCase):
    def test_second_run_adds_nothing(self):
        before = counts(Reference.get())
        proc = run_bench(TINY, Reference.db)
        self.assertEqual(counts(Reference.db), before)
        self.assertIn("already in the database", proc.stderr)

    def test_a_rerun_with_nothing_to_do_leaves_the_experiment_row(self):
        with tempfile.TemporaryDirectory() as d:
            db = os.path.join(d, "rerun.sqlite")
            shutil.copyfile(Reference.get(), db)
            con = sqlite3.connect(db)
            con.execute("UPDATE experiments SET finished_at = '2000-01-01T00:00:00Z', git_commit = 'the-writer'")
            con.commit()
            con.close()
            run_bench(TINY, db)
            con = sqlite3.connect(db)
            self.assertEqual(con.execute("SELECT finished_at, git_commit FROM experiments").fetchone(),
                             ("2000-01-01T00:00:00Z", "the-writer"))
            con.close()

    def test_stopped_run_resumes_to_the_same_database(self):
        with tempfile.TemporaryDirectory() as d:
            db = os.path.join(d, "stopped.sqlite")
            run_bench(TINY, db, "--max-runs", "3")
            self.assertEqual(counts(db)["runs"], 3)
            con = sqlite3.connect(db)
            self.assertIsNone(con.execute("SELECT finished_at FROM experiments").fetchone()[0])
            con.close()
            run_bench(TINY, db)
            self.assertEqual(counts(db), counts(Reference.get()))
            self.assertEqual(content(db), content(Reference.db))

    def test_killed_run_loses_only_the_unfinished_run(self):
        with tempfile.TemporaryDirectory() as d:
            db = os.path.join(d, "killed.sqlite")
            env = dict(os.environ, SHARED_MESHES=SHARED)
            proc = subprocess.Popen([BENCH, TINY, "--db", db, "--size", "tiny"], env=env,
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            deadline = time.time() + 120
            written = 0
            while time.time() < deadline and proc.poll() is None:
                try:
                    con = sqlite3.connect(db, timeout=5)
                    written = con.execute("SELECT count(*) FROM runs").fetchone()[0]
                    con.close()
                except sqlite3.OperationalError:
                    written = 0  # schema not created yet
                if written >= 1:
                    break
                time.sleep(0.005)
            if proc.poll() is None:
                proc.send_signal(signal.SIGKILL)
            killed = proc.wait() == -signal.SIGKILL
            con = sqlite3.connect(db)
            if killed:  # (a machine fast enough to finish first still checks the resumption)
                self.assertLess(con.execute("SELECT count(*) FROM runs").fetchone()[0],
                                OK_OBJECTS * CONFIGS_PER_OBJECT * SEEDS)
            # Every run written is complete: its candidate rows are all there.
            for run_id, n in con.execute("SELECT id, candidates FROM runs").fetchall():
                self.assertEqual(con.execute("SELECT count(*) FROM candidates WHERE run_id = ?", (run_id,))
                                 .fetchone()[0], n)
            self.assertGreaterEqual(con.execute("SELECT count(*) FROM runs").fetchone()[0], 1)
            con.close()
            run_bench(TINY, db)
            self.assertEqual(counts(db), counts(Reference.get()))
            self.assertEqual(content(db), content(Reference.db))


class Physics(TinyDatabase):
    def test_the_best_grasp_of_every_run_is_simulated(self):
        runs = self.q("SELECT r.id, c.object_name, r.force_closure_grasps FROM runs r "
                      "JOIN configurations c ON c.id = r.configuration_id WHERE r.status = 'ok'")
        self.assertTrue(runs)
        simulated = 0
        for run in runs:
            rows = self.q("SELECT * FROM physics WHERE run_id = ?", run["id"])
            best = self.q("SELECT idx FROM candidates WHERE run_id = ? AND stage = 'accepted' "
                          "ORDER BY score DESC, idx LIMIT 1", run["id"])
            self.assertEqual(len(rows), len(best), f"run {run['id']}")
            for row in rows:
                self.assertEqual(row["idx"], best[0]["idx"])
                self.assertIn(row["success"], (0, 1))
                self.assertEqual(row["status"], "completed")
                self.assertGreater(row["sim_seconds"], 0)
                if run["object_name"] == "box":  # 4 x 6 x 8 cm at 500 kg/m^3
                    self.assertAlmostEqual(row["mass"], 500 * 0.04 * 0.06 * 0.08, delta=1e-9)
                simulated += 1
        self.assertGreater(simulated, 0)


def open_box_off(path, n=8):
    """A 4 x 6 x 8 cm box of n x n quads per face, without its top face
    (an open surface, as the Sweet Home 3D models of Table I are)."""
    size = (0.04, 0.06, 0.08)
    vertices, index, triangles = [], {}, []

    def vertex(p):
        key = tuple(round(c, 12) for c in p)
        if key not in index:
            index[key] = len(vertices)
            vertices.append(key)
        return index[key]

    for axis in range(3):
        for side in (0, 1):
            if axis == 2 and side == 1:
                continue  # the missing top
            u, v = [k for k in range(3) if k != axis]
            for i in range(n):
                for j in range(n):
                    quad = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = [0.0, 0.0, 0.0]
                        p[axis] = side * size[axis]
                        p[u] = (i + di) / n * size[u]
                        p[v] = (j + dj) / n * size[v]
                        quad.append(vertex(p))
                    # Outward orientation: flip on the low side and for the odd axis order.
                    flip = (side == 0) != (axis == 1)
                    a, b, c, d = quad[::-1] if flip else quad
                    triangles += [(a, b, c), (a, c, d)]
    with open(path, "w") as f:
        f.write(f"OFF\n{len(vertices)} {len(triangles)} 0\n")
        f.writelines(f"{x} {y} {z}\n" for x, y, z in vertices)
        f.writelines(f"3 {a} {b} {c}\n" for a, b, c in triangles)
    return len(triangles)


class DecimatingAnOpenSurface(unittest.TestCase):
    def test_it_is_decimated_through_its_closed_solid(self):
        with tempfile.TemporaryDirectory() as d:
            mesh = os.path.join(d, "open_box.off")
            facets = open_box_off(mesh)
            config = os.path.join(d, "open.json")
            with open(config, "w") as f:
                json.dump({"experiment": "open", "objects": [{"name": "open-box", "file": mesh, "decimate_to": 100}],
                           "budgets": [20], "seeds": [0]}, f)
            db = os.path.join(d, "open.sqlite")
            run_bench(config, db)
            con = sqlite3.connect(db)
            try:
                ((status, reason, decimated),) = con.execute(
                    "SELECT status, skip_reason, facets FROM configurations").fetchall()
            finally:
                con.close()
            self.assertEqual(status, "ok", reason)
            self.assertLess(decimated, facets)
            self.assertLessEqual(decimated, 100)


class OlderDatabases(unittest.TestCase):
    def test_a_database_without_the_added_columns_gets_them(self):
        here = os.path.dirname(os.path.abspath(__file__))
        schema = os.path.join(here, "..", "..", "bench", "harness", "schema.sql")
        with open(schema, encoding="utf-8") as f:
            old = "\n".join(line for line in f.read().splitlines()
                            if not line.lstrip().startswith(("cpu_seconds", "load_average")))
        with tempfile.TemporaryDirectory() as d:
            db = os.path.join(d, "old.sqlite")
            con = sqlite3.connect(db)
            con.executescript(old)
            self.assertNotIn("cpu_seconds", [r[1] for r in con.execute("PRAGMA table_info(runs)")])
            con.close()
            run_bench(TINY, db, "--max-runs", "1")
            con = sqlite3.connect(db)
            try:
                ((cpu,),) = con.execute("SELECT cpu_seconds FROM runs").fetchall()
                self.assertGreater(cpu, 0)
            finally:
                con.close()


class PhysicsOfReachedCandidates(unittest.TestCase):
    """simulate.select "reached": the first K candidates past collision are
    executed, force closure or not, and every compare metric (the planner's
    robust estimates included) is evaluated on each of them."""
    K = 6
    LIMITED = 4  # compare_limits of robust-force-closure: the first 4 scored candidates only
    METRICS = ["epsilon-l1/fast", "robust-force-closure", "robust-epsilon-q05"]

    @classmethod
    def setUpClass(cls):
        cls.directory = tempfile.TemporaryDirectory()
        config = os.path.join(cls.directory.name, "reached.json")
        box = os.path.join(os.path.dirname(os.path.abspath(TINY)), "meshes", "box_4x6x8cm.off")
        with open(config, "w") as f:
            json.dump({"experiment": "reached", "objects": [{"name": "box", "file": box}],
                       "generators": ["surface-random"], "budgets": [60], "seeds": [3],
                       "compare_metrics": cls.METRICS, "compare_limits": {"robust-force-closure": cls.LIMITED},
                       "simulate": {"grasps": cls.K, "select": "reached", "density": 500}}, f)
        db = os.path.join(cls.directory.name, "reached.sqlite")
        run_bench(config, db)
        cls.con = sqlite3.connect(db)
        cls.con.row_factory = sqlite3.Row

    @classmethod
    def tearDownClass(cls):
        cls.con.close()
        cls.directory.cleanup()

    def test_the_first_reached_candidates_are_simulated_and_scored(self):
        (run,) = self.con.execute("SELECT id FROM runs WHERE status = 'ok'").fetchall()
        reached = [r["idx"] for r in self.con.execute(
            "SELECT idx FROM candidates WHERE run_id = ? AND stage IN ('closure', 'quality', 'accepted') "
            "ORDER BY idx", (run["id"],))]
        self.assertGreaterEqual(len(reached), self.K)
        stages = {r["idx"]: r["stage"] for r in self.con.execute(
            "SELECT idx, stage FROM candidates WHERE run_id = ?", (run["id"],))}
        simulated = [r["idx"] for r in self.con.execute(
            "SELECT idx FROM physics WHERE run_id = ? ORDER BY idx", (run["id"],))]
        self.assertEqual(simulated, reached[:self.K])
        # Random contacts on a box: the sample holds grasps the closure test refused.
        self.assertTrue(any(stages[i] == "closure" for i in simulated), [stages[i] for i in simulated])
        for n, idx in enumerate(simulated):
            values = {r["metric"]: r["value"] for r in self.con.execute(
                "SELECT metric, value FROM metric_values WHERE run_id = ? AND idx = ?", (run["id"], idx))}
            expected = [m for m in self.METRICS if n < self.LIMITED or m != "robust-force-closure"]
            self.assertEqual(sorted(values), sorted(expected), idx)
            if n < self.LIMITED:
                p = values["robust-force-closure"]
                self.assertTrue(0.0 <= p <= 1.0, p)
            self.assertGreaterEqual(values["robust-epsilon-q05"], 0.0)
            if stages[idx] == "closure":  # not force closure: epsilon is 0 (or undecided)
                self.assertIn(values["epsilon-l1/fast"], (None, 0.0))
            else:
                self.assertGreater(values["epsilon-l1/fast"], 0.0)

    def test_the_robust_options_are_recorded_with_the_configuration(self):
        (c,) = self.con.execute("SELECT key FROM configurations").fetchall()
        key = json.loads(c["key"])
        self.assertEqual(key["simulate"]["select"], "reached")
        self.assertEqual(key["robust"]["samples"], 100)
        self.assertGreater(key["robust"]["sigma_translation"], 0)


class Manifest(unittest.TestCase):
    """An objects entry {"manifest": ...} (scripts/objects' MANIFEST.tsv): one
    object per usable row, a missing manifest recorded as skipped."""
    BOX = os.path.join(os.path.dirname(os.path.abspath(TINY)), "meshes", "box_4x6x8cm.off")
    HEADER = ["name", "file", "usable", "reason", "licence", "longest_side_m", "scale"]

    def write_manifest(self, directory):
        rows = [["box", self.BOX, "yes", "", "test", "0.16", "0.02"],
                ["gone", "no_such_mesh.off", "yes", "", "test", "0.12", ""],
                ["refused", "refused.off", "no", "no closed solid", "test", "0.12", ""]]
        path = os.path.join(directory, "MANIFEST.tsv")
        with open(path, "w") as f:
            f.write("\t".join(self.HEADER) + "\n" + "".join("\t".join(r) + "\n" for r in rows))
        return path

    def run_config(self, directory, objects, **env):
        config = os.path.join(directory, "manifest.json")
        with open(config, "w") as f:
            json.dump({"experiment": "manifest", "objects": objects, "generators": ["inertia"], "budgets": [20],
                       "seeds": [0]}, f)
        db = os.path.join(directory, "manifest.sqlite")
        saved = {k: os.environ.get(k) for k in env}
        os.environ.update(env)
        try:
            proc = run_bench(config, db)
        finally:
            for k, v in saved.items():
                if v is None:
                    os.environ.pop(k, None)
                else:
                    os.environ[k] = v
        con = sqlite3.connect(db)
        con.row_factory = sqlite3.Row
        try:
            return proc, [dict(r) for r in con.execute("SELECT * FROM configurations ORDER BY id")]
        finally:
            con.close()

    def test_one_object_per_usable_row(self):
        with tempfile.TemporaryDirectory() as d:
            self.write_manifest(d)
            _, rows = self.run_config(d, [{"manifest": "${OBJECTS}/MANIFEST.tsv"}], OBJECTS=d)
            self.assertEqual([r["object_name"] for r in rows], ["box", "gone"])
            box, gone = rows
            self.assertEqual(box["status"], "ok", box["skip_reason"])
            self.assertEqual(box["facets"], 12)
            self.assertAlmostEqual(box["longest_side"], 0.16)  # the row's longest_side_m
            self.assertEqual(gone["status"], "skipped")
            self.assertIn("not found", gone["skip_reason"])
            key = json.loads(gone["key"])
            self.assertEqual(key["object"]["file"], "${OBJECTS}/no_such_mesh.off")  # as written, via the manifest

    def test_the_entry_overrides_the_rows_and_takes_the_first(self):
        with tempfile.TemporaryDirectory() as d:
            manifest = self.write_manifest(d)
            _, rows = self.run_config(d, [{"manifest": manifest, "scale": 0.01, "first": 1}])
            self.assertEqual([r["object_name"] for r in rows], ["box"])
            self.assertIsNone(rows[0]["longest_side"])
            self.assertEqual(json.loads(rows[0]["key"])["object"]["scale"], 0.01)

    def test_a_missing_manifest_is_skipped_with_the_reason(self):
        with tempfile.TemporaryDirectory() as d:
            proc, rows = self.run_config(d, [{"manifest": "${OBJECTS}/MANIFEST.tsv"},
                                             {"name": "box", "file": self.BOX}], OBJECTS=os.path.join(d, "none"))
            self.assertEqual(len(rows), 2)
            self.assertEqual(rows[0]["status"], "skipped")
            self.assertIn("manifest not found", rows[0]["skip_reason"])
            self.assertIn("scripts/objects", rows[0]["skip_reason"])
            self.assertEqual(rows[1]["status"], "ok")
            self.assertIn("SKIPPED", proc.stderr)


class GeneratorOptionSets(unittest.TestCase):
    """generator_options as an axis: named sets of the inertia generator's
    ablation options on the test box, each its own configuration whose name
    is in the key (configurations.params_json); an unnamed single set keeps
    the key it always had."""
    SETS = [{"name": "paper"},
            {"name": "bounding-box", "inertia": {"center": "bounding-box"}},
            {"name": "jitter", "inertia": {"jitter": 0.5}}]

    @classmethod
    def setUpClass(cls):
        cls.directory = tempfile.TemporaryDirectory()
        cls.box = os.path.join(os.path.dirname(os.path.abspath(TINY)), "meshes", "box_4x6x8cm.off")
        cls.con = cls.run_config("sets", cls.SETS)

    @classmethod
    def run_config(cls, name, generator_options):
        config = os.path.join(cls.directory.name, name + ".json")
        with open(config, "w") as f:
            json.dump({"experiment": name, "objects": [{"name": "box", "file": cls.box}], "generators": ["inertia"],
                       "budgets": [30], "seeds": [0, 1], "generator_options": generator_options}, f)
        db = os.path.join(cls.directory.name, name + ".sqlite")
        run_bench(config, db)
        con = sqlite3.connect(db)
        con.row_factory = sqlite3.Row
        return con

    @classmethod
    def tearDownClass(cls):
        cls.con.close()
        cls.directory.cleanup()

    def candidates(self, con, name, seed):
        return [tuple(r) for r in con.execute(
            "SELECT k.idx, k.stage, k.origin_tilt_x, k.origin_offset FROM candidates k JOIN runs r ON r.id = k.run_id "
            "JOIN configurations c ON c.id = r.configuration_id "
            "WHERE json_extract(c.params_json, '$.generator_options_name') IS ? AND r.seed = ? ORDER BY k.idx",
            (name, seed))]

    def test_each_named_set_is_a_configuration_with_its_name(self):
        rows = self.con.execute("SELECT key, params_json FROM configurations ORDER BY id").fetchall()
        self.assertEqual(len(rows), len(self.SETS))
        for row, written in zip(rows, self.SETS):
            params = json.loads(row["params_json"])
            self.assertEqual(row["key"], row["params_json"])
            self.assertEqual(params["generator_options_name"], written["name"])
            # The planner's options without the label.
            self.assertEqual(params["generator_options"], {k: v for k, v in written.items() if k != "name"})
        self.assertEqual(self.con.execute("SELECT count(*) FROM runs WHERE status = 'ok'").fetchone()[0],
                         2 * len(self.SETS))

    def test_the_sets_reach_the_planner(self):
        paper, box = self.candidates(self.con, "paper", 0), self.candidates(self.con, "bounding-box", 0)
        self.assertEqual(len(paper), 30)
        # The box is centrally symmetric: its principal-box centre is its CM.
        self.assertEqual(paper, box)
        jitter0, jitter1 = self.candidates(self.con, "jitter", 0), self.candidates(self.con, "jitter", 1)
        self.assertEqual(self.candidates(self.con, "paper", 1), paper)  # deterministic
        self.assertNotEqual(jitter0, jitter1)  # the randomised variant follows the seed
        tilts = [t for _, _, t, _ in jitter0 if t is not None]
        self.assertTrue(tilts and all(t != 0.0 and abs(t) <= 0.5 * 3.141592653589793 / 12 for t in tilts[:10]), tilts)

    def test_an_unnamed_single_set_keeps_its_key(self):
        con = self.run_config("single", {"inertia": {"tilt_steps": 1}})
        try:
            (row,) = con.execute("SELECT key FROM configurations").fetchall()
            key = json.loads(row["key"])
            self.assertNotIn("generator_options_name", key)
            self.assertEqual(key["generator_options"], {"inertia": {"tilt_steps": 1}})
        finally:
            con.close()


class BadConfigs(unittest.TestCase):
    def expect_error(self, config_text, *needles, extra=()):
        with tempfile.TemporaryDirectory() as d:
            config = os.path.join(d, "bad.json")
            with open(config, "w") as f:
                f.write(config_text if isinstance(config_text, str) else json.dumps(config_text))
            db = os.path.join(d, "bad.sqlite")
            proc = run_bench(config, db, *extra, check=False)
            self.assertEqual(proc.returncode, 2, proc.stderr)
            lines = proc.stderr.strip().splitlines()
            self.assertEqual(len(lines), 1, proc.stderr)
            self.assertTrue(lines[0].startswith("inertigrasp-bench: "), lines[0])
            for needle in needles:
                self.assertIn(needle, lines[0])
            self.assertFalse(os.path.exists(db), "a bad config must not create the database")

    def base(self, **changes):
        config = {"experiment": "bad", "objects": [{"file": "x.off"}]}
        config.update(changes)
        return config

    def test_unknown_top_level_key(self):
        self.expect_error(self.base(generatorz=["inertia"]), "generatorz", "unknown key")

    def test_unknown_object_key(self):
        self.expect_error(self.base(objects=[{"file": "x.off", "decimate": 5}]), "objects[0].decimate", "unknown key")

    def test_unknown_key_in_a_size(self):
        self.expect_error(self.base(sizes={"tiny": {"seedz": [1]}}), "sizes.tiny.seedz")

    def test_unknown_generator_id(self):
        self.expect_error(self.base(generators=["inertia", "magic"]), "generators[1]", "magic", "surface-random")

    def test_limit_of_an_id_not_compared(self):
        self.expect_error(self.base(compare_closures=["lp-margin"], compare_limits={"hull-exact": 3}),
                          "compare_limits.hull-exact")

    def test_unknown_closure_and_metric(self):
        self.expect_error(self.base(compare_closures=["hull-magic"]), "compare_closures[0]", "hull-magic")
        self.expect_error(self.base(metrics=["epsilon-l7"]), "metrics[0]", "epsilon-l7")

    def test_wrong_types_and_ranges(self):
        self.expect_error(self.base(budgets=["many"]), "budgets[0]", "integer")
        self.expect_error(self.base(objects=[{"file": "x.off", "longest_side": -1}]), "longest_side", "> 0")
        self.expect_error(self.base(stop_after=[0]), "stop_after[0]")
        self.expect_error(self.base(seeds=[1, 1]), "seeds", "repeated")
        self.expect_error(self.base(obstacles=[{"kind": "wall"}]), "obstacles[0].kind", "palm-box")
        self.expect_error(self.base(refine=[{"method": "newton"}]), "refine[0].method")
        self.expect_error(self.base(objects=[{"file": "x.off", "subdivide": 1, "subdivision": "sqrt3"}]),
                          "objects[0].subdivision", "midpoint")
        self.expect_error(self.base(simulate={"grasps": 0}), "simulate.grasps", ">= 1")
        self.expect_error(self.base(simulate={"density": 1, "mass": 1}), "simulate", "not both")
        self.expect_error(self.base(simulate={"grasp": 2}), "simulate.grasp", "unknown key")
        self.expect_error(self.base(simulate={"select": "worst"}), "simulate.select", "reached")
        self.expect_error(self.base(obstacles=[{"kind": "box", "distance": 0.01}]), "obstacles[0].distance",
                          "random-box")
        self.expect_error(self.base(obstacles=[{"kind": "random-box", "count": 0}]), "obstacles[0].count", "1 to 100")
        self.expect_error(self.base(obstacles=[{"kind": "random-box", "distance": -1}]), "obstacles[0].distance", "> 0")
        self.expect_error(self.base(obstacles=[{"kind": "random-box", "offset": [0, 0, 1]}]), "obstacles[0].offset")
        self.expect_error(self.base(compare_metrics=["robust-epsilon-q10"]), "compare_metrics[0]",
                          "robust-epsilon-q05")

    def test_bad_manifest_entries(self):
        self.expect_error(self.base(objects=[{"manifest": "m.tsv", "file": "x.off"}]), "objects[0].file", "unknown key")
        self.expect_error(self.base(objects=[{"manifest": "m.tsv", "first": 0}]), "objects[0].first", ">= 1")
        with tempfile.TemporaryDirectory() as d:
            manifest = os.path.join(d, "m.tsv")
            with open(manifest, "w") as f:
                f.write("name\tfile\tusable\n")
            self.expect_error(self.base(objects=[{"manifest": manifest}]), "m.tsv:1", "longest_side_m")
            with open(manifest, "w") as f:
                f.write("name\tfile\tusable\tlongest_side_m\na\ta.off\tyes\t0.1\na\tb.off\tyes\tbig\n")
            self.expect_error(self.base(objects=[{"manifest": manifest}]), "m.tsv:3", "repeated")

    def test_generator_options_are_the_planners_json_form(self):
        self.expect_error(self.base(generator_options={"inertia": {"tilt_stepz": 2}}),
                          "generator_options.inertia.tilt_stepz", "unknown key", "tilt_steps")
        self.expect_error(self.base(generator_options={"inertia": {"tilt_steps": 91}}), "tilt_steps", "[0, 90]")
        self.expect_error(self.base(generator_options={"early_link_rejection": 1}), "early_link_rejection", "true or false")

    def test_generator_option_sets(self):
        self.expect_error(self.base(generator_options=[]), "generator_options", "empty list")
        self.expect_error(self.base(generator_options=[{"name": "a"}, 3]), "generator_options[1]", "expected an object")
        self.expect_error(self.base(generator_options=[{"name": "a"}, {"name": "a", "seed": 1}]),
                          "generator_options[1].name", "'a' names two sets")
        self.expect_error(self.base(generator_options=[{"name": ""}]), "generator_options[0].name", "non-empty")
        self.expect_error(self.base(generator_options=[{"name": 7}]), "generator_options[0].name", "string")
        self.expect_error(self.base(generator_options=[{"name": "x", "inertia": {"order": "random"}}]),
                          "generator_options[0]", "inertia.order", "central, shuffled")
        self.expect_error(self.base(generator_options=[{"name": "x", "inertia": {"jitter": 1.5}}]),
                          "generator_options[0]", "jitter", "[0, 1)")
        self.expect_error(self.base(generator_options=[{}, {}]), "two identical configurations")

    def test_missing_name_and_bad_json(self):
        self.expect_error({"objects": [{"file": "x.off"}]}, "experiment")
        self.expect_error('{"experiment": "bad", ', "not valid JSON")

    def test_missing_config_file_and_bad_size(self):
        with tempfile.TemporaryDirectory() as d:
            proc = run_bench(os.path.join(d, "none.json"), os.path.join(d, "x.sqlite"), check=False)
            self.assertEqual(proc.returncode, 2)
            self.assertIn("none.json", proc.stderr)
            self.assertEqual(len(proc.stderr.strip().splitlines()), 1)
            proc = subprocess.run([BENCH, TINY, "--db", os.path.join(d, "x.sqlite"), "--size", "huge"],
                                  capture_output=True, text=True, timeout=60)
            self.assertEqual(proc.returncode, 2)
            self.assertIn("size", proc.stderr)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
