"""End-to-end test of bench/closure_stress (the closure stress set) and its
analysis (bench/plots/stress.py, closure_stress.py) at --size tiny:

    closure_stress_test.py CLOSURE_STRESS REPO

Checks the experiment row and its families; that every rank-deficient set
(contacts on a line or at a point) is refused or decided not force
closure by every test; that the friction-boundary grasps do lie at the
boundary (the referee's |t*| is small on every one); that a finished size
is not recomputed; and that the table and the macros come out.
"""
import json
import os
import sqlite3
import subprocess
import sys
import tempfile
import unittest

EXE, REPO = sys.argv.pop(1), sys.argv.pop(1)
PLOTS = os.path.join(REPO, "bench", "plots")


class ClosureStress(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.directory = tempfile.TemporaryDirectory()
        cls.db = os.path.join(cls.directory.name, "stress.sqlite")
        cls.proc = subprocess.run([EXE, "--db", cls.db, "--size", "tiny"], capture_output=True, text=True, timeout=300)
        cls.con = sqlite3.connect(cls.db)
        cls.con.row_factory = sqlite3.Row

    @classmethod
    def tearDownClass(cls):
        cls.con.close()
        cls.directory.cleanup()

    def q(self, sql, *args):
        return self.con.execute(sql, args).fetchall()

    def test_the_experiment_and_its_families(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        ((name, size, config, finished),) = self.q("SELECT name, size, config_json, finished_at FROM experiments")
        self.assertEqual((name, size), ("closure_stress", "tiny"))
        self.assertTrue(finished)
        families = json.loads(config)["families"]
        found = {r["family"]: r["n"] for r in self.q(
            "SELECT family, count(DISTINCT grasp) AS n FROM stress_decisions GROUP BY family")}
        self.assertEqual(found, families)
        # The referee decides every grasp it is given except the degenerate ones.
        undecided = self.q("SELECT family, count(*) AS n FROM stress_decisions WHERE test = 'lp-exact' "
                           "AND decision IS NULL GROUP BY family")
        self.assertEqual({r["family"] for r in undecided}, {"coincident"})

    def test_rank_deficient_sets_are_never_force_closure(self):
        rows = self.q("SELECT test, decision, known FROM stress_decisions WHERE family IN ('collinear', 'coincident')")
        self.assertTrue(rows)
        for r in rows:
            self.assertEqual(r["known"], 0)
            self.assertIn(r["decision"], (None, 0), r["test"])

    def test_boundary_grasps_are_at_the_boundary(self):
        margins = [r[0] for r in self.q("SELECT margin FROM stress_decisions WHERE family = 'friction-boundary' "
                                        "AND test = 'lp-exact'")]
        self.assertTrue(margins)
        # |delta| <= 1e-3 relative to friction: t* stays far below the random grasps' spread.
        self.assertLess(max(abs(m) for m in margins), 1e-2)
        decided = [r[0] for r in self.q("SELECT decision FROM stress_decisions WHERE family = 'friction-boundary' "
                                        "AND test = 'lp-exact'")]
        self.assertTrue(0 < sum(decided) < len(decided), "both sides of the boundary occur")

    def test_a_finished_size_is_not_recomputed(self):
        before = self.q("SELECT count(*) FROM stress_decisions")[0][0]
        proc = subprocess.run([EXE, "--db", self.db, "--size", "tiny"], capture_output=True, text=True, timeout=60)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        self.assertIn("already", proc.stderr)
        self.assertEqual(self.q("SELECT count(*) FROM stress_decisions")[0][0], before)

    def test_bad_options_exit_with_one_line(self):
        proc = subprocess.run([EXE, "--db", self.db, "--size", "huge"], capture_output=True, text=True, timeout=60)
        self.assertNotEqual(proc.returncode, 0)
        self.assertIn("size", proc.stderr)

    def test_the_table_and_the_macros(self):
        out = os.path.join(self.directory.name, "out")
        for script in ("closure_stress", "results"):
            proc = subprocess.run([sys.executable, os.path.join(PLOTS, script + ".py"), "--db", self.db, "--out", out],
                                  capture_output=True, text=True, timeout=120)
            self.assertEqual(proc.returncode, 0, proc.stderr)
        with open(os.path.join(out, "closure_stress.tsv"), encoding="utf-8") as f:
            rows = [line.split("\t") for line in f.read().splitlines()[1:]]
        self.assertTrue(any(r[0] == "collinear" and r[1] == "lp-margin" and r[8] == "0" for r in rows))
        with open(os.path.join(out, "results.tex"), encoding="utf-8") as f:
            results = f.read()
        self.assertIn("\\defres{StressContradictions}{0}", results)
        self.assertIn("\\defres{StressFamilies}{5}", results)


class UpperBound(unittest.TestCase):
    def test_clopper_pearson_against_closed_forms(self):
        sys.path.insert(0, PLOTS)
        import stress
        # No failure in n trials: the bound solves (1 - p)^n = 0.05.
        self.assertAlmostEqual(stress.upper_bound(0, 100), 1 - 0.05 ** (1 / 100), places=12)
        # One trial, one failure: nothing bounds it.
        self.assertEqual(stress.upper_bound(1, 1), 1.0)
        self.assertEqual(stress.upper_bound(0, 0), 1.0)
        # Monotone in the failures.
        self.assertLess(stress.upper_bound(2, 1000), stress.upper_bound(3, 1000))


if __name__ == "__main__":
    unittest.main()
