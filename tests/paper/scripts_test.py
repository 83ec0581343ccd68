"""The plot and table scripts of bench/plots on small databases of
hand-chosen rows, against values worked out by hand (plots_test.py runs
them end to end on random data). Run by CTest with Debian's /usr/bin/python3:

    scripts_test.py REPO
"""

import json
import os
import re
import sqlite3
import subprocess
import sys
import tempfile
import unittest

REPO = (sys.argv.pop(1) if len(sys.argv) > 1 and os.path.isdir(os.path.join(sys.argv[1], "bench", "plots"))
        else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


class Database:
    """A database of the harness's schema, filled row by row."""

    def __init__(self, directory):
        self.path = os.path.join(directory, "db.sqlite")
        self.conn = sqlite3.connect(self.path)
        with open(os.path.join(REPO, "bench", "harness", "schema.sql"), encoding="utf-8") as schema:
            self.conn.executescript(schema.read())

    def experiment(self, name, config):
        return self.conn.execute("INSERT INTO experiments (name, size, config_json) VALUES (?, 'tiny', ?)",
                                 (name, json.dumps(config))).lastrowid

    def configuration(self, exp, obj="cube", file="cube.off", generator="inertia", budget=10, preprocessing=None,
                      facets=12, decimate_to=None):
        key = json.dumps({"object": obj, "generator": generator, "budget": budget, "facets": facets})
        return self.conn.execute(
            "INSERT INTO configurations (experiment_id, key, object_name, object_file, facets, gripper, generator,"
            " closure, metric, budget, params_json, status, preprocessing_seconds, decimate_to)"
            " VALUES (?, ?, ?, ?, ?, 'g', ?, 'li-geometric', 'epsilon-l1/fast', ?, ?, 'ok', ?, ?)",
            (exp, key, obj, file, facets, generator, budget, key, preprocessing, decimate_to)).lastrowid

    def run(self, config, seed, accepted=(), candidates=10, **seconds):
        """A finished run whose accepted candidates are [(index, score)]."""
        columns = ", ".join(["configuration_id", "seed", "threads", "status", "candidates", "force_closure_grasps",
                             "first_force_closure_candidate", "best_quality", *seconds])
        values = [config, seed, 1, "ok", candidates, len(accepted), min((i for i, _ in accepted), default=None),
                  max((s for _, s in accepted), default=None), *seconds.values()]
        run_id = self.conn.execute(f"INSERT INTO runs ({columns}) VALUES ({', '.join('?' * len(values))})",
                                   values).lastrowid
        self.conn.executemany("INSERT INTO candidates (run_id, idx, stage, score) VALUES (?, ?, 'accepted', ?)",
                              [(run_id, i, s) for i, s in accepted])
        return run_id

    def close(self):
        self.conn.commit()
        self.conn.close()


def macros(path):
    """{name: value} of the \\defres lines of a results.tex."""
    pattern = re.compile(r"^\\defres\{([^}]*)\}\{(.*)\}$")
    return dict(m.groups() for m in map(pattern.match, read(path).splitlines()) if m)


def script(name, db, out, *extra):
    """Runs bench/plots/NAME.py; returns its stderr."""
    proc = subprocess.run([sys.executable, os.path.join(REPO, "bench", "plots", name + ".py"), "--db", db,
                           "--out", out, *extra], capture_output=True, text=True, timeout=300)
    if proc.returncode != 0:
        raise AssertionError(f"{name} exited {proc.returncode}: {proc.stderr[-800:]}")
    return proc.stderr


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def tsv(path):
    with open(path, encoding="utf-8") as f:
        header, *rows = [line.rstrip("\n").split("\t") for line in f]
    return [dict(zip(header, row)) for row in rows]


class QualityCpu(unittest.TestCase):
    def test_the_axis_is_the_runs_cpu_time_not_its_wall_clock(self):
        with tempfile.TemporaryDirectory() as tmp:
            db = Database(tmp)
            exp = db.experiment("generator_compare", {})
            # 10 candidates in 1 CPU second (0.1 s each) but 0.5 wall seconds;
            # force closure at candidates 2 (quality 0.3) and 5 (0.6).
            db.run(db.configuration(exp), 0, [(2, 0.3), (5, 0.6)], cpu_seconds=1.0, planning_seconds=0.5)
            db.close()
            script("quality_cpu", db.path, tmp)
            rows = tsv(os.path.join(tmp, "quality_cpu.tsv"))
            seconds = [float(list(r.values())[1]) for r in rows]  # the x column, whatever its header
            # From one candidate's CPU time to the run's: 0.1 to 1 s (the wall clock would give 0.05 to 0.5).
            self.assertAlmostEqual(seconds[0], 0.1)
            self.assertAlmostEqual(seconds[-1], 1.0)
            self.assertEqual(list(rows[0])[1], "cpu_seconds")
            self.assertEqual(float(rows[0]["median"]), 0.0)  # one candidate done, no grasp yet
            self.assertEqual(float(rows[-1]["median"]), 0.6)
            # Quality 0.6 needs candidates 0-5, 0.6 CPU seconds; the grid's steps are 1.05 apart.
            first_best = min(s for s, r in zip(seconds, rows) if float(r["median"]) == 0.6)
            self.assertTrue(0.6 <= first_best < 0.6 * 1.05, first_best)

    def test_skips_when_no_cpu_time_was_recorded(self):
        with tempfile.TemporaryDirectory() as tmp:
            db = Database(tmp)
            exp = db.experiment("generator_compare", {})
            db.run(db.configuration(exp), 0, [(2, 0.3)], planning_seconds=0.5)  # an older database's run
            db.close()
            self.assertIn("no run with a CPU time", script("quality_cpu", db.path, tmp))
            self.assertFalse(os.path.exists(os.path.join(tmp, "quality_cpu.png")))


class TableOne(unittest.TestCase):
    def test_times_are_medians_with_their_interquartile_range_over_the_seeds(self):
        with tempfile.TemporaryDirectory() as tmp:
            db = Database(tmp)
            exp = db.experiment("table1", {})
            c = db.configuration(exp, budget=0, preprocessing=0.25)
            # Wall 4, 1, 2 s and CPU 1.0, 0.5, 0.6 s: medians 2 and 0.6; linear quartiles
            # 1 + (2 - 1) / 2 = 1.5 and 2 + (4 - 2) / 2 = 3, 0.55 and 0.8.
            for seed, (wall, cpu) in enumerate(((4.0, 1.0), (1.0, 0.5), (2.0, 0.6))):
                db.run(c, seed, total_seconds=wall, cpu_seconds=cpu)
            one = db.configuration(exp, obj="cube-once", file="cube.off", budget=0, preprocessing=0.25)
            db.run(one, 0, total_seconds=3.0, cpu_seconds=2.0)  # a single run has no spread
            db.close()
            script("table1", db.path, tmp)
            tex = read(os.path.join(tmp, "table1.tex"))
            self.assertIn(r" & ours, full resolution & 12 & 0.250 & 2.00 [1.50, 3.00] & 0.600 [0.550, 0.800] & "
                          r"2.25 & 0 & -- & 10 \\", tex)
            self.assertIn(r" & ours, full resolution (cube-once) & 12 & 0.250 & 3.00 & 2.00 & 3.25 & 0 & -- & 10 \\",
                          tex)
            row = next(r for r in tsv(os.path.join(tmp, "table1.tsv")) if r["object_name"] == "cube")
            self.assertEqual([row[k] for k in ("plan_seconds", "plan_q25", "plan_q75", "cpu_seconds", "cpu_q25",
                                               "cpu_q75", "seeds", "total_seconds")],
                             ["2", "1.5", "3", "0.6", "0.55", "0.8", "3", "2.25"])


class GeneratorTable(unittest.TestCase):
    def database(self, tmp, config):
        db = Database(tmp)
        exp = db.experiment("generator_compare", config)
        c = db.configuration(exp, generator="borst-random", budget=10)
        db.run(c, 0, [(1, 0.2), (4, 0.5)])  # best 0.2 after 3 candidates, 0.5 after 10
        db.run(c, 1, [(6, 0.4)])  # none after 3, 0.4 after 10
        db.close()
        return db.path

    def test_the_small_budget_is_the_configs(self):
        with tempfile.TemporaryDirectory() as tmp:
            script("generator_table", self.database(tmp, {"analysis": {"small_budget": 3}}), tmp)
            (row,) = tsv(os.path.join(tmp, "generator_table.tsv"))
            self.assertEqual((row["small_budget"], row["budget"]), ("3", "10"))
            self.assertAlmostEqual(float(row["best_at_small_budget"]), (0.2 + 0.0) / 2)  # mean over the seeds
            self.assertAlmostEqual(float(row["best_at_budget"]), (0.5 + 0.4) / 2)
            tex = read(os.path.join(tmp, "generator_table.tex"))
            self.assertIn("best @3 & best @10", tex)
            self.assertIn(r"\textbf{0.100} & \textbf{0.450}", tex)  # the only generator is the best

    def test_skips_without_the_configs_small_budget(self):
        with tempfile.TemporaryDirectory() as tmp:
            stderr = script("generator_table", self.database(tmp, {"analysis": {"alpha": 0.05}}), tmp)
            self.assertIn("small_budget", stderr)
            self.assertFalse(os.path.exists(os.path.join(tmp, "generator_table.tex")))


class AnalysisThresholds(unittest.TestCase):
    """results.py words its findings at the thresholds of the experiment's
    config ("analysis"), not at numbers of its own; values chosen so that
    the thresholds the script once hard-coded (rho 0.9, 0.4 / 0.7; slopes
    0.15 / 0.85 / 1.15; decimation 1.5 x) would give other words."""

    def metric_database(self, tmp, analysis):
        db = Database(tmp)
        exp = db.experiment("metric_compare", {"analysis": analysis})
        run_id = db.run(db.configuration(exp, generator="borst-random"), 0)
        # Q1 1, 2, 3, 4 and CM distances 4, 2, 3, 1 (lower is better, so ranks
        # 1, 3, 2, 4): sum d^2 = 2, rho_s = 1 - 6 * 2 / (4 * 15) = 0.8.
        for idx, (q1, cm) in enumerate(((1, 4), (2, 2), (3, 3), (4, 1))):
            db.conn.executemany("INSERT INTO metric_values (run_id, idx, metric, value, seconds) VALUES (?, ?, ?, ?, ?)",
                                [(run_id, idx, "epsilon-l1/fast", q1, 1e-5), (run_id, idx, "cm-distance", cm, 1e-6)])
        db.close()
        return db.path

    def test_metric_clusters_and_strength_at_the_configs_rho(self):
        with tempfile.TemporaryDirectory() as tmp:
            db = self.metric_database(tmp, {"cluster_rho": 0.75, "moderate_rho": 0.4, "strong_rho": 0.85})
            script("results", db, tmp)
            m = macros(os.path.join(tmp, "results.tex"))
            self.assertEqual(m["MetricEpsCmRho"], "0.80")
            self.assertEqual(m["MetricClusters"], r"\{\texttt{cm-distance}, \texttt{epsilon-l1}\}")  # 0.8 >= 0.75
            self.assertEqual(m["MetricEpsCmStrength"], "moderate")  # 0.4 <= 0.8 < 0.85
            self.assertEqual((m["MetricClusterRho"], m["MetricModerateRho"], m["MetricStrongRho"]),
                             ("0.75", "0.4", "0.85"))

    def test_a_missing_threshold_names_the_config_and_key(self):
        with tempfile.TemporaryDirectory() as tmp:
            stderr = script("results", self.metric_database(tmp, {"cluster_rho": 0.9, "moderate_rho": 0.4}), tmp)
            self.assertIn('bench/experiments/metric_compare.json has no valid "analysis" strong_rho', stderr)
            m = macros(os.path.join(tmp, "results.tex"))
            self.assertNotIn("MetricEpsCmStrength", m)  # no default word
            self.assertNotIn("MetricClusters", m)
            self.assertEqual(m["MetricStrongestRho"], "0.80")  # the section's other numbers stay

    def test_scaling_verdict_at_the_configs_slopes(self):
        with tempfile.TemporaryDirectory() as tmp:
            db = Database(tmp)
            exp = db.experiment("scaling", {"analysis": {
                "constant_slope_below": 0.6, "linear_slope_from": 0.85, "linear_slope_to": 1.15,
                "bootstrap_resamples": 100, "interval_level": 0.9}})
            # 1 ms per candidate at 100 facets, 10 ms at 10,000: slope log 10 / log 100 = 0.5.
            for facets, seconds in ((100, 0.01), (10000, 0.1)):
                db.run(db.configuration(exp, facets=facets), 0, planning_seconds=seconds)
            db.close()
            script("results", db.path, tmp)
            m = macros(os.path.join(tmp, "results.tex"))
            self.assertEqual(m["ScalingCandidateSlope"], "0.50")
            self.assertEqual(m["ScalingCandidateVerdict"], "nearly independent of the facet count")  # 0.5 < 0.6
            self.assertEqual((m["ScalingConstantSlopeBelow"], m["ScalingIntervalPercent"]), ("0.6", "90"))

    def test_decimation_misses_at_the_configs_factor(self):
        sys.path.insert(0, os.path.join(REPO, "bench", "plots"))
        import results  # noqa: E402
        # 800 facets for a target of 600 is 1.33 x: a miss above 1.25 x, not above 1.5 x.
        ours = [{"configuration": {"object_name": "horse", "facets": 800, "decimate_to": 600}}]
        for factor, count, percent in ((1.25, "1", "25"), (1.5, "0", "50")):
            res = results.Results()
            results.decimation(res, ours, factor)
            m = dict(re.match(r"\\defres\{([^}]*)\}\{(.*)\}$", line).groups() for line in res.lines[1:])
            self.assertEqual((m["TabOneDecimationMissCount"], m["TabOneDecimationMissPercent"]), (count, percent))
        self.assertIn("to within 50\\% on all 1 decimated objects", m["TabOneDecimationSentence"])


class BudgetCurves(unittest.TestCase):
    def database(self, tmp, analysis):
        db = Database(tmp)
        exp = db.experiment("generator_compare", {"analysis": analysis})
        c = db.configuration(exp, generator="borst-random")
        db.run(c, 0, [(0, 1.0)])  # quality 1 from the first candidate on
        db.run(c, 1, [])  # no grasp: 0 at every budget
        db.close()
        return db.path

    def test_the_band_is_at_the_configs_level(self):
        # Bootstrap means of (1, 0): 0, 0.5, 1 with chances 1/4, 1/2, 1/4. At
        # level 0.4 the quantiles 0.3 and 0.7 both fall on 0.5; at 0.95 the
        # band would be [0, 1].
        with tempfile.TemporaryDirectory() as tmp:
            script("budget_curves", self.database(tmp, {"interval_level": 0.4, "bootstrap_resamples": 2000}), tmp)
            for row in tsv(os.path.join(tmp, "budget_curves.tsv")):
                self.assertEqual((row["mean"], row["ci_low"], row["ci_high"]), ("0.5", "0.5", "0.5"), row)

    def test_skips_without_the_configs_level(self):
        with tempfile.TemporaryDirectory() as tmp:
            stderr = script("budget_curves", self.database(tmp, {"bootstrap_resamples": 2000}), tmp)
            self.assertIn('generator_compare.json has no valid "analysis" interval_level', stderr)
            self.assertFalse(os.path.exists(os.path.join(tmp, "budget_curves.png")))


class PaperValues(unittest.TestCase):
    """The seed paper's figures the text quotes come from its data file."""

    def paper_macros(self, tmp, *extra):
        db = Database(tmp)  # no experiment: the paper's values need none
        db.close()
        script("results", db.path, tmp, *extra)
        return macros(os.path.join(tmp, "results.tex"))

    def test_ranges_and_facets_from_the_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            table = os.path.join(tmp, "paper.tsv")
            with open(table, "w", encoding="utf-8") as f:
                f.write("object\tfacets\tfc_grasps\ttotal_seconds\tquality\n"
                        "Horse\t600\t17\t7.41\t0.66\nCube\t12\t30\t2.45\t0.13\n")
            m = self.paper_macros(tmp, "--paper-table", table)
            self.assertEqual([m[f"TabOnePaper{k}"] for k in ("MinGrasps", "MaxGrasps", "MinSeconds", "MaxSeconds",
                                                             "MinQuality", "MaxQuality", "HorseFacets", "CubeFacets")],
                             ["17", "30", "2.45", "7.41", "0.13", "0.66", "600", "12"])

    def test_the_committed_file_holds_the_published_ranges(self):
        # The paper's Table I: 17 to 30 grasps, 2.45 to 10.77 s, quality 0.13 to 0.87.
        with tempfile.TemporaryDirectory() as tmp:
            m = self.paper_macros(tmp)
            self.assertEqual([m[f"TabOnePaper{k}"] for k in ("MinGrasps", "MaxGrasps", "MinSeconds", "MaxSeconds",
                                                             "MinQuality", "MaxQuality", "HorseFacets")],
                             ["17", "30", "2.45", "10.77", "0.13", "0.87", "600"])


class TableSizes(unittest.TestCase):
    def test_each_experiment_has_the_size_of_the_row_the_scripts_read(self):
        with tempfile.TemporaryDirectory() as tmp:
            db = Database(tmp)
            # Two sizes of table1: the scripts read the latest row (paper), not the first (tiny).
            for name, size in (("table1", "tiny"), ("table1", "paper"), ("generator_compare", "full")):
                db.conn.execute("INSERT INTO experiments (name, size, config_json) VALUES (?, ?, '{}')", (name, size))
            db.close()
            script("results", db.path, tmp)
            m = macros(os.path.join(tmp, "results.tex"))
            self.assertEqual((m["SizeTable1"], m["SizeGeneratorCompare"]), ("paper", "full"))

    def test_the_full_run_wall_clock_spans_its_experiments_side_by_side(self):
        with tempfile.TemporaryDirectory() as tmp:
            db = Database(tmp)
            # Two full experiments overlapping (one per core) and a paper one
            # outside the span: first start 10:00, last finish 11:30.
            for name, size, start, finish in (("table1", "full", "10:00", "11:00"),
                                               ("corpus_generators", "full", "10:20", "11:30"),
                                               ("scaling", "paper", "08:00", "12:00")):
                db.conn.execute("INSERT INTO experiments (name, size, config_json, started_at, finished_at)"
                                " VALUES (?, ?, '{}', ?, ?)",
                                (name, size, f"2026-12-25T{start}:00Z", f"2026-12-25T{finish}:00Z"))
            db.close()
            script("results", db.path, tmp)
            m = macros(os.path.join(tmp, "results.tex"))
            self.assertEqual((m["FullExperiments"], m["FullWallMinutes"]), ("2", "90"))


if __name__ == "__main__":
    unittest.main(verbosity=1)
