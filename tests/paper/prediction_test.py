"""Tests of the physics-prediction analysis (bench/plots/prediction.py and
physics_prediction.py), run by CTest with Debian's /usr/bin/python3:

    prediction_test.py REPO

The ROC AUC against hand-worked cases and against SciPy's Mann-Whitney U
(an independent implementation); the per-object grouping, the hold rates
and the bootstrap summary on small known inputs; and the figure script and
results.py end to end on a database built from the harness schema in which
one metric predicts the outcome perfectly, one is reversed and one is
noise, so that the order of the summary is known.
"""

import json
import math
import os
import sqlite3
import subprocess
import sys
import tempfile
import unittest

import numpy as np
from scipy.stats import mannwhitneyu

REPO = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
PLOTS = os.path.join(REPO, "bench", "plots")
sys.path.insert(0, PLOTS)
import prediction as pr  # noqa: E402


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


class RocAuc(unittest.TestCase):
    def test_hand_worked_cases(self):
        self.assertEqual(pr.roc_auc([3, 4, 1, 2], [1, 1, 0, 0]), 1.0)
        self.assertEqual(pr.roc_auc([1, 2, 3, 4], [1, 1, 0, 0]), 0.0)
        self.assertEqual(pr.roc_auc([5, 5, 5], [1, 0, 0]), 0.5)
        # held {2, 4}, lost {1, 3}: pairs (2>1) (2<3) (4>1) (4>3) -> 3 of 4.
        self.assertEqual(pr.roc_auc([2, 4, 1, 3], [1, 1, 0, 0]), 0.75)
        # one tie among 4 pairs: held {1, 3} lost {1, 0}: 1=1 (1/2), 1>0, 3>1, 3>0 -> 3.5 / 4.
        self.assertEqual(pr.roc_auc([1, 3, 1, 0], [1, 1, 0, 0]), 0.875)

    def test_undecided_ranks_below_every_value(self):
        self.assertEqual(pr.roc_auc([None, 0.1, float("nan")], [0, 1, 0]), 1.0)
        self.assertEqual(pr.roc_auc([None, None], [1, 0]), 0.5)

    def test_one_class_has_no_auc(self):
        self.assertIsNone(pr.roc_auc([1, 2], [1, 1]))
        self.assertIsNone(pr.roc_auc([1, 2], [0, 0]))
        self.assertIsNone(pr.roc_auc([], []))

    def test_agrees_with_scipy_mann_whitney(self):
        rng = np.random.default_rng(3)
        for trial in range(50):
            n = int(rng.integers(2, 60))
            scores = list(rng.integers(0, 6, size=n).astype(float))  # many ties
            held = rng.random(n) < 0.4
            if held.all() or not held.any():
                continue
            u = mannwhitneyu([s for s, h in zip(scores, held) if h], [s for s, h in zip(scores, held) if not h]).statistic
            self.assertAlmostEqual(pr.roc_auc(scores, held), u / (held.sum() * (~held).sum()), places=12, msg=trial)


def trial(obj, held, values, generator="inertia", fc=True):
    return dict(object=obj, generator=generator, seed=0, idx=0, held=held, force_closure=fc,
                values=dict(values, **{pr.FORCE_CLOSURE: 1.0 if fc else 0.0}))


class Grouping(unittest.TestCase):
    def test_auc_per_object_leaves_out_single_outcome_objects_and_unscored_trials(self):
        rows = [trial("a", True, {"m": 2.0}), trial("a", False, {"m": 1.0}), trial("a", False, {}),
                trial("b", True, {"m": 0.0}), trial("b", True, {"m": 1.0})]
        per = pr.auc_per_object(rows)
        self.assertEqual(per["m"], {"a": 1.0})
        self.assertEqual(per[pr.FORCE_CLOSURE], {"a": 0.5})  # every trial in force closure: ties
        self.assertEqual(pr.predictors(rows), [pr.FORCE_CLOSURE, "m"])

    def test_summary_orders_by_mean_and_brackets_it(self):
        per = {"good": {"a": 0.9, "b": 0.8, "c": 1.0}, "poor": {"a": 0.4, "b": 0.6}, "none": {}}
        stats = pr.summary(per, 1000, 0.95)
        self.assertEqual(list(stats), ["good", "poor"])
        mean, lo, hi, n = stats["good"]
        self.assertAlmostEqual(mean, 0.9)
        self.assertTrue(lo <= mean <= hi)
        self.assertEqual(n, 3)

    def test_hold_rates_count_force_closure_grasps_only(self):
        rows = [trial("a", True, {}), trial("a", False, {}), trial("a", True, {}, fc=False),
                trial("a", False, {}, generator="surface-random")]
        rates = pr.hold_rates(rows)
        self.assertEqual(rates[("a", "inertia")], (0.5, 2))
        self.assertEqual(rates[("a", "surface-random")], (0.0, 1))
        self.assertEqual(pr.paired_hold_rates(rates, "surface-random"), [(0.5, 0.0)])


def make_db(path):
    """Three objects x two generators; per trial a 'perfect' metric equal
    to the outcome plus a small rank-preserving offset, a 'reversed' one
    (lower-is-better cm-distance equal to the outcome: negated, it ranks
    held grasps last) and 'noise'."""
    rng = np.random.default_rng(11)
    conn = sqlite3.connect(path)
    conn.executescript(read(os.path.join(REPO, "bench", "harness", "schema.sql")))
    config = {"analysis": {"alpha": 0.05, "bootstrap_resamples": 500, "interval_level": 0.9}}
    exp = conn.execute("INSERT INTO experiments (name, size, config_json) VALUES (?, 'synthetic', ?)",
                       (pr.EXPERIMENT, json.dumps(config))).lastrowid
    for obj in ("a", "b", "c"):
        for gen in ("inertia", "surface-random"):
            key = f"{obj}/{gen}"
            cfg = conn.execute(
                "INSERT INTO configurations (experiment_id, key, object_name, object_file, gripper, generator, closure,"
                " metric, budget, params_json, status) VALUES (?, ?, ?, 'x.off', 'g', ?, 'li-geometric',"
                " 'epsilon-l1/fast', 40, ?, 'ok')", (exp, key, obj, gen, key)).lastrowid
            run = conn.execute("INSERT INTO runs (configuration_id, seed, threads, status) VALUES (?, 0, 1, 'ok')",
                               (cfg,)).lastrowid
            for idx in range(30):
                held = bool(rng.random() < (0.6 if gen == "inertia" else 0.3)) or idx == 0
                held = held and idx != 1  # both outcomes on every object
                fc = held or rng.random() < 0.5
                conn.execute("INSERT INTO candidates (run_id, idx, stage) VALUES (?, ?, ?)",
                             (run, idx, "accepted" if fc else "closure"))
                conn.execute("INSERT INTO physics (run_id, idx, success, status, mass, grip_force, shake_acceleration)"
                             " VALUES (?, ?, ?, 'completed', 0.2, 20, 4.9)", (run, idx, int(held)))
                for metric, value in (("perfect", float(held) + 0.01 * rng.random()), ("cm-distance", float(held)),
                                      ("noise", float(rng.random()))):
                    conn.execute("INSERT INTO metric_values (run_id, idx, metric, value, seconds) VALUES (?, ?, ?, ?,"
                                 " 1e-6)", (run, idx, metric, value))
    conn.commit()
    conn.close()


def run_script(script, db, out):
    return subprocess.run([sys.executable, os.path.join(PLOTS, script + ".py"), "--db", db, "--out", out],
                          capture_output=True, text=True, timeout=300)


class EndToEnd(unittest.TestCase):
    def expect_skipped(self, db, out, needle):
        """physics_prediction.py skips with `needle` in its message and draws nothing."""
        proc = run_script("physics_prediction", db, out)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        self.assertIn(needle, proc.stderr)
        self.assertFalse(os.path.exists(os.path.join(out, "physics_auc.png")))

    def test_figure_table_and_results_on_a_known_database(self):
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "p.sqlite")
            make_db(db)
            out = os.path.join(tmp, "out")
            for script in ("physics_prediction", "results"):
                proc = run_script(script, db, out)
                self.assertEqual(proc.returncode, 0, proc.stderr)
            for name in ("physics_auc.png", "physics_auc.pdf", "physics_hold.png", "physics_auc_table.tex"):
                self.assertGreater(os.path.getsize(os.path.join(out, name)), 100, name)
            lines = read(os.path.join(out, "physics_auc.tsv")).splitlines()[1:]
            order = [line.split("\t")[0] for line in lines]
            self.assertEqual(order[0], "perfect")
            self.assertEqual(order[-1], "cm-distance")
            perfect = lines[0].split("\t")
            self.assertEqual((perfect[1], float(perfect[2])), ("3", 1.0))
            results = read(os.path.join(out, "results.tex"))
            self.assertIn("\\defres{PhysBestPredictor}{\\texttt{perfect}}", results)
            self.assertIn("\\defres{PhysBestAuc}{1.0}", results)
            self.assertIn("\\defres{PhysObjects}{3}", results)
            self.assertIn("\\defres{PhysTrials}{180}", results)
            self.assertIn("\\defres{PhysInertiaVsSurfaceObjects}{3}", results)
            self.assertIn("\\defres{PhysAlpha}{0.050}", results)
            # Three objects: no paired test can reach 0.05 (the exact p is at least 0.25).
            self.assertIn("\\defres{PhysInertiaVsSurfaceVerdict}{no significant difference", results)
            self.assertIn("\\texttt{cm-distance}", results.split("PhysBelowChance}")[1].splitlines()[0])

    def test_a_config_without_its_analysis_settings_is_not_analysed(self):
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "p.sqlite")
            make_db(db)
            conn = sqlite3.connect(db)
            conn.execute("UPDATE experiments SET config_json = '{}'")
            conn.commit()
            conn.close()
            self.expect_skipped(db, os.path.join(tmp, "out"), "analysis")

    def test_an_invalid_analysis_value_names_the_config_and_key(self):
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "p.sqlite")
            make_db(db)
            conn = sqlite3.connect(db)
            conn.execute("UPDATE experiments SET config_json = ?", (json.dumps(
                {"analysis": {"alpha": 0.05, "bootstrap_resamples": 50, "interval_level": 0.9}}),))  # 50 < 100
            conn.commit()
            conn.close()
            self.expect_skipped(db, os.path.join(tmp, "out"), 'bench/experiments/physics_prediction.json has no '
                                                              'valid "analysis" bootstrap_resamples (an integer >= 100)')

    def test_an_absent_experiment_is_skipped_with_a_message(self):
        with tempfile.TemporaryDirectory() as tmp:
            db = os.path.join(tmp, "empty.sqlite")
            conn = sqlite3.connect(db)
            conn.executescript(read(os.path.join(REPO, "bench", "harness", "schema.sql")))
            conn.close()
            self.expect_skipped(db, os.path.join(tmp, "out"), "skipped")


if __name__ == "__main__":
    unittest.main()
