"""Unit tests of the shared helpers of the plot scripts (bench/plots/plotlib.py),
each against values worked out by hand, run by CTest with Debian's
/usr/bin/python3:

    plotlib_test.py REPO

The scripts' end-to-end runs are plots_test.py; this file pins the helpers
they share, so that a change to one of them shows here with the value that
moved, not only as a changed figure.
"""

import json
import math
import os
import sqlite3
import sys
import tempfile
import unittest

import numpy as np

# The repository is the first argument (CTest), else two levels up; an
# argument that is not a repository (pytest's own, e.g. tests/paper) is left alone.
REPO = (sys.argv.pop(1) if len(sys.argv) > 1 and os.path.isdir(os.path.join(sys.argv[1], "bench", "plots"))
        else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(REPO, "bench", "plots"))
import plotlib as pl  # noqa: E402


def schema_database(directory):
    """A database of the harness's schema holding one experiment (id 1):
    its path and an open connection."""
    path = os.path.join(directory, "db.sqlite")
    conn = sqlite3.connect(path)
    with open(os.path.join(REPO, "bench", "harness", "schema.sql"), encoding="utf-8") as schema:
        conn.executescript(schema.read())
    conn.execute("INSERT INTO experiments (id, name, size, config_json) VALUES (1, 'e', 'tiny', '{}')")
    return path, conn


def run(**fields):
    """A runs-with-configuration row as ok_runs returns it, with defaults."""
    row = dict(id=1, config_id=1, seed=0, object_name="box", facets=12, gripper="g", generator="inertia",
               closure="lp-margin", metric="epsilon-l1/fast", budget=100, stop_after=None, obstacle=None,
               refine=None, decimate_to=None, candidates=100, force_closure_grasps=0,
               first_force_closure_candidate=None, best_quality=None, planning_seconds=0.01)
    row.update(fields)
    return row


class RunSelections(unittest.TestCase):
    def test_first_fc_counts_are_one_based_and_skip_runs_without_one(self):
        runs = [run(first_force_closure_candidate=0), run(), run(first_force_closure_candidate=4)]
        self.assertEqual(pl.first_fc_counts(runs), [1, 5])

    def test_success_summary(self):
        runs = [run(force_closure_grasps=3, best_quality=0.2, first_force_closure_candidate=2),
                run(force_closure_grasps=None, best_quality=None),
                run(force_closure_grasps=1, best_quality=None, first_force_closure_candidate=9)]
        ok, qualities, first = pl.success_summary(runs)
        self.assertEqual([r["force_closure_grasps"] for r in ok], [3, 1])
        self.assertEqual(qualities, [0.2])
        self.assertEqual(first, [3, 10])
        self.assertEqual(pl.fc_grasp_counts(runs), [3, 0, 1])

    def test_largest_budget_and_unrefined_run_of_a_family(self):
        small = run(id=1, config_id=1, budget=10)
        large = run(id=2, config_id=2, budget=100)
        refined = run(id=3, config_id=3, budget=100, refine="cobyla")
        other_object = run(id=4, config_id=4, budget=10, object_name="cup")
        kept = pl.largest_budget_runs([small, large, refined, other_object])
        self.assertEqual([r["id"] for r in kept], [2, 4])

    def test_distinct_runs_count_a_deterministic_generator_once(self):
        runs = [run(id=1, seed=3), run(id=2, seed=1), run(id=3, seed=0, generator="borst-random"),
                run(id=4, seed=1, generator="borst-random")]
        self.assertEqual([r["id"] for r in pl.distinct_runs(runs)], [2, 3, 4])

    def test_distinct_runs_keep_every_seed_of_a_random_configuration(self):
        def key(generator, options):  # configurations.params_json as the harness writes it
            return json.dumps({"generator": generator, "generator_options": options})

        pairs = [  # (generator as the run row names it, params_json, both seeds kept)
            ("inertia", key("inertia", {"inertia": {"jitter": 0.5}}), True),
            ("inertia", key("inertia", {"inertia": {"order": "shuffled"}}), True),
            ("inertia", key("inertia", {"inertia": {"directions": "random"}}), True),
            ("inertia", key("inertia", {"inertia": {"jitter": 0, "order": "central"}}), False),
            ("inertia", key("inertia", {}), False),
            ("surface-random", key("surface-random", {"seed": 5}), False),  # the options fix the seed
            ("surface-random", key("surface-random", {}), True),
            # ablation_runs names the row by its option set; the key keeps the generator id.
            ("jitter", key("inertia", {"inertia": {"jitter": 0.25}}), True),
            ("finer-grid", key("inertia", {"inertia": {"tilt_steps": 4}}), False),
        ]
        runs, expected = [], []
        for c, (generator, params, random) in enumerate(pairs, start=1):
            runs += [run(id=2 * c, config_id=c, seed=1, generator=generator, params_json=params),
                     run(id=2 * c + 1, config_id=c, seed=0, generator=generator, params_json=params)]
            expected += [2 * c, 2 * c + 1] if random else [2 * c + 1]  # the lowest seed, 0
        self.assertEqual([r["id"] for r in pl.distinct_runs(runs)], expected)

    def test_distinct_runs_read_the_options_from_the_database(self):
        with tempfile.TemporaryDirectory() as tmp:
            path, conn = schema_database(tmp)
            for cid, params in ((1, '{"generator": "inertia", "generator_options": {"inertia": {"jitter": 0.5}}}'),
                                (2, '{"generator": "inertia", "generator_options": {}}')):
                conn.execute("INSERT INTO configurations (id, experiment_id, key, object_name, object_file, gripper,"
                             " generator, closure, metric, budget, params_json, status)"
                             " VALUES (?, 1, ?, 'box', 'box.off', 'g', 'inertia', 'c', 'm', 10, ?, 'ok')",
                             (cid, str(cid), params))
                for seed in (0, 1, 2):
                    conn.execute("INSERT INTO runs (id, configuration_id, seed, threads, status)"
                                 " VALUES (?, ?, ?, 1, 'ok')", (10 * cid + seed, cid, seed))
            conn.commit()
            conn.close()
            ro = pl.connect(path)
            # The jittered configuration keeps its three seeds, the exact grid its seed 0.
            self.assertEqual([r["id"] for r in pl.distinct_runs(pl.ok_runs(ro, 1))], [10, 11, 12, 20])
            ro.close()

    def test_median_or_none(self):
        self.assertIsNone(pl.median_or_none([]))
        self.assertEqual(pl.median_or_none([4, 1, 2, 10]), 3)

    def test_quartiles_interpolate_between_order_statistics(self):
        # Sorted 1, 2, 4: the 25th percentile is halfway from 1 to 2, the 75th from 2 to 4.
        self.assertEqual(pl.quartiles([4, 1, 2]), (1.5, 3.0))
        # Sorted 1, 2, 3, 4: positions 0.75 and 2.25.
        self.assertEqual(pl.quartiles([3, 1, 4, 2]), (1.75, 3.25))
        self.assertIsNone(pl.quartiles([5.0]))  # one repeat has no spread
        self.assertIsNone(pl.quartiles([]))


class BudgetCurve(unittest.TestCase):
    accepted = [(7, 0.6), (2, 0.3), (5, 0.1)]  # (candidate index, score), any order

    def test_best_so_far_higher_is_better(self):
        q = pl.budget_curve([1, 2, 3, 6, 8, 100], self.accepted, 10, False)
        np.testing.assert_array_equal(q, [0.0, 0.0, 0.3, 0.3, 0.6, 0.6])

    def test_budget_past_the_last_candidate_holds_the_last_value(self):
        q = pl.budget_curve([8, 100], self.accepted, 6, False)  # index 7 was never evaluated
        np.testing.assert_array_equal(q, [0.3, 0.3])

    def test_lower_is_better_has_no_value_before_the_first_grasp(self):
        q = pl.budget_curve([2, 3, 6], self.accepted, 10, True)
        self.assertTrue(math.isnan(q[0]))
        np.testing.assert_array_equal(q[1:], [0.3, 0.1])

    def test_best_at_budget(self):
        scores = {5: self.accepted}
        self.assertEqual(pl.best_at_budget(run(id=5, candidates=10), scores, 6), 0.3)
        self.assertEqual(pl.best_at_budget(run(id=6, candidates=10), scores, 6), 0.0)  # no accepted candidate


class SameCandidateComparisons(unittest.TestCase):
    def test_decided_pairs_skip_missing_and_undecided(self):
        by_candidate = {(1, 0): {"a": 1, "b": None}, (1, 1): {"a": 1, "b": 0}, (1, 2): {"a": 0},
                        (1, 3): {"a": 0, "b": 0}}
        self.assertEqual(pl.decided_pairs(by_candidate, "a", "b"), [(1, 0), (0, 0)])

    def test_spearman_against_the_rank_formula(self):
        # Ranks differ by d = (-1, 1, -1, 1, 0): rho = 1 - 6 * 4 / (5 * 24) = 0.8.
        pairs = list(zip([1, 2, 3, 4, 5], [2, 1, 4, 3, 5]))
        self.assertAlmostEqual(pl.spearman(pairs), 0.8, places=12)
        self.assertAlmostEqual(pl.spearman([(x, x ** 3) for x in (0.1, 2, 5, 9)]), 1.0, places=12)
        self.assertAlmostEqual(pl.spearman([(x, -x) for x in range(4)]), -1.0, places=12)

    def test_spearman_undefined(self):
        self.assertIsNone(pl.spearman([(1, 2), (2, 3)]))  # fewer than 3 pairs
        self.assertIsNone(pl.spearman([(1, 5), (2, 5), (3, 5)]))  # one side constant

    def test_closure_decisions_and_metric_values_from_a_database(self):
        with tempfile.TemporaryDirectory() as tmp:
            path, conn = schema_database(tmp)
            for cid, status in ((1, "ok"), (2, "skipped")):
                conn.execute("INSERT INTO configurations (id, experiment_id, key, object_name, object_file, gripper,"
                             " generator, closure, metric, budget, params_json, status)"
                             " VALUES (?, 1, ?, 'box', 'box.off', 'g', 'inertia', 'c', 'm', 10, '{}', ?)",
                             (cid, str(cid), status))
                conn.execute("INSERT INTO runs (id, configuration_id, seed, threads, status) VALUES (?, ?, 0, 1, 'ok')",
                             (cid, cid))
            conn.executemany("INSERT INTO closure_decisions (run_id, idx, test, decision, seconds) VALUES (?, ?, ?, ?, ?)",
                             [(1, 0, "lp", 1, 0.5), (1, 0, "li", None, 0.25), (1, 1, "lp", 0, 1.5),
                              (2, 0, "lp", 1, 9.0)])  # the skipped configuration's row does not count
            conn.executemany("INSERT INTO metric_values (run_id, idx, metric, value, seconds) VALUES (?, ?, ?, ?, ?)",
                             [(1, 0, "cm-distance", 0.25, 1.0), (1, 0, "epsilon-linf", 0.5, 2.0),
                              (1, 1, "cm-distance", None, 3.0)])
            conn.commit()
            conn.close()
            ro = pl.connect(path)
            decisions, seconds = pl.closure_decisions(ro, 1)
            self.assertEqual(dict(decisions), {(1, 0): {"lp": 1, "li": None}, (1, 1): {"lp": 0}})
            self.assertEqual(sorted(seconds["lp"]), [0.5, 1.5])
            self.assertEqual(seconds["li"], [0.25])
            values, metric_seconds = pl.metric_values(ro, 1)
            # cm-distance is lower-is-better: negated; an undecided value stays None.
            self.assertEqual(dict(values), {(1, 0): {"cm-distance": -0.25, "epsilon-linf": 0.5},
                                            (1, 1): {"cm-distance": None}})
            self.assertEqual(sorted(metric_seconds["cm-distance"]), [1.0, 3.0])
            with self.assertRaises(pl.MissingData):
                pl.closure_decisions(ro, 2)  # no such experiment: no rows
            ro.close()


class GeneratorOptionNames(unittest.TestCase):
    def test_names_come_from_the_configuration_key(self):
        with tempfile.TemporaryDirectory() as tmp:
            path, conn = schema_database(tmp)
            conn.execute("INSERT INTO experiments (id, name, size, config_json) VALUES (2, 'f', 'tiny', '{}')")
            for cid, exp, params in ((1, 1, '{"generator_options_name": "jitter"}'), (2, 1, "{}"),
                                     (3, 1, "not json"), (4, 2, '{"generator_options_name": "other"}')):
                conn.execute("INSERT INTO configurations (id, experiment_id, key, object_name, object_file, gripper,"
                             " generator, closure, metric, budget, params_json, status)"
                             " VALUES (?, ?, ?, 'box', 'box.off', 'g', 'inertia', 'c', 'm', 10, ?, 'ok')",
                             (cid, exp, str(cid), params))
            conn.commit()
            conn.close()
            ro = pl.connect(path)
            self.assertEqual(pl.generator_option_names(ro, 1), {1: "jitter", 2: None, 3: None})
            ro.close()


class Numbers(unittest.TestCase):
    def test_loglog_slope(self):
        self.assertAlmostEqual(pl.loglog_slope([10, 100, 1000], [3e2, 3e4, 3e6]), 2.0, places=12)
        self.assertAlmostEqual(pl.loglog_slope([0, 10, 100], [5, 7, 7]), 0.0, places=12)  # x = 0 dropped
        self.assertIsNone(pl.loglog_slope([10, 10], [1, 2]))  # a single x
        self.assertIsNone(pl.loglog_slope([10, 100], [0, 1]))  # one point left

    def test_refinement_improved_ignores_round_off(self):
        before = np.array([1.0, 1.0, 0.0, 0.0])
        after = np.array([1.0 + 1e-12, 1.1, 1e-16, 2e-15])
        self.assertEqual(list(pl.refinement_improved(before, after)), [False, True, False, True])

    def test_bootstrap_interval_contains_the_mean_and_is_reproducible(self):
        values = [1.0, 2.0, 3.0, 10.0]
        mean, lo, hi = pl.bootstrap_mean_ci(values)
        self.assertEqual(mean, 4.0)
        self.assertTrue(1.0 <= lo < mean < hi <= 10.0)
        self.assertEqual(pl.bootstrap_mean_ci(values), (mean, lo, hi))
        self.assertEqual(pl.bootstrap_mean_ci([2.5, 2.5]), (2.5, 2.5, 2.5))


class ClaimStatistics(unittest.TestCase):
    # Six runs: counts 1, 3, 4, 7 observed; 3 and 6 censored (no grasp
    # within that many candidates). By hand, with the run censored at 3
    # still at risk at 3:
    #   t=1: 6 at risk, 1 event -> S = 5/6
    #   t=3: 5 at risk, 1 event -> S = 5/6 * 4/5 = 2/3
    #   t=4: 3 at risk, 1 event -> S = 2/3 * 2/3 = 4/9
    #   t=7: 1 at risk, 1 event -> S = 0
    times = [3, 1, 7, 4, 3, 6]
    observed = [True, True, True, True, False, False]

    def test_kaplan_meier_hand_example_with_censoring(self):
        t, s = pl.kaplan_meier(self.times, self.observed)
        np.testing.assert_array_equal(t, [1, 3, 4, 7])
        np.testing.assert_allclose(s, [5 / 6, 2 / 3, 4 / 9, 0.0], rtol=0, atol=1e-15)

    def test_kaplan_meier_without_censoring_is_the_empirical_survival(self):
        t, s = pl.kaplan_meier([2, 2, 5, 9], [True] * 4)
        np.testing.assert_array_equal(t, [2, 5, 9])
        np.testing.assert_allclose(s, [0.5, 0.25, 0.0])

    def test_km_median(self):
        self.assertEqual(pl.km_median(*pl.kaplan_meier(self.times, self.observed)), 4)  # S(4) = 4/9 <= 0.5
        self.assertEqual(pl.km_median(*pl.kaplan_meier([2, 2, 5, 9], [True] * 4)), 2)  # S(2) = 0.5 exactly
        self.assertIsNone(pl.km_median(*pl.kaplan_meier([1, 50, 50, 50], [True, False, False, False])))

    def test_km_restricted_mean_is_the_area_under_the_steps(self):
        km = pl.kaplan_meier(self.times, self.observed)
        # [0,1): 1, [1,3): 5/6, [3,4): 2/3, [4,7): 4/9, [7,10): 0.
        self.assertAlmostEqual(pl.km_restricted_mean(*km, 10), 1 + 2 * 5 / 6 + 2 / 3 + 3 * 4 / 9, places=12)
        self.assertAlmostEqual(pl.km_restricted_mean(*km, 5), 1 + 2 * 5 / 6 + 2 / 3 + 4 / 9, places=12)

    def test_km_restricted_mean_counts_runs_censored_at_the_horizon_as_the_horizon(self):
        times, observed = [2, 5, 20, 20], [True, True, False, False]
        self.assertAlmostEqual(pl.km_restricted_mean(*pl.kaplan_meier(times, observed), 20), (2 + 5 + 20 + 20) / 4)
        # Censored short of the horizon (a finite generator that ran out): S held at its last value.
        self.assertAlmostEqual(pl.km_restricted_mean(*pl.kaplan_meier([4, 12], [True, False]), 20), 4 + 16 * 0.5)

    def test_first_fc_observation(self):
        self.assertEqual(pl.first_fc_observation(run(first_force_closure_candidate=0)), (1, True))
        self.assertEqual(pl.first_fc_observation(run(candidates=37)), (37, False))
        self.assertEqual(pl.first_fc_observation(run(candidates=None, budget=50)), (50, False))

    def test_holm_textbook_example(self):
        # Sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1 = 0.02, 0.03, 0.06, 0.04;
        # step-down keeps them non-decreasing: 0.02, 0.03, 0.06, 0.06.
        np.testing.assert_allclose(pl.holm([0.01, 0.04, 0.03, 0.005]), [0.03, 0.06, 0.06, 0.02])
        self.assertEqual(pl.holm([0.5, 0.6]), [1.0, 1.0])  # capped at 1
        self.assertEqual(pl.holm([0.02]), [0.02])  # a family of one is not corrected

    def test_paired_wilcoxon(self):
        # Eight positive differences: exact two-sided p = 2 / 2^8, W = 0.
        t = pl.paired_wilcoxon([2, 3, 4, 5, 6, 7, 8, 9], [1] * 8)
        self.assertEqual((t["n"], t["used"], t["plus"], t["minus"]), (8, 8, 8, 0))
        self.assertEqual((t["statistic"], t["rank_plus"], t["rank_minus"]), (0.0, 36.0, 0.0))
        self.assertAlmostEqual(t["p"], 2 / 256, places=15)
        # A zero difference is dropped; the signed ranks of 1, -2, 3 are 1, -2, 3.
        t = pl.paired_wilcoxon([1, 0, 3, 5], [0, 2, 0, 5])
        self.assertEqual((t["n"], t["used"], t["rank_plus"], t["rank_minus"], t["statistic"]), (4, 3, 4.0, 2.0, 2.0))
        self.assertAlmostEqual(t["p"], 0.75, places=12)  # 6 of the 8 sign patterns are as extreme
        # Nothing to test: p = 1.
        self.assertEqual(pl.paired_wilcoxon([1, 2], [1, 2])["p"], 1.0)

    def test_ratio(self):
        self.assertEqual(pl.ratio(3.0, 1.5), 2.0)
        self.assertEqual(pl.ratio(0.0, 0.0), 1.0)
        self.assertEqual(pl.ratio(0.2, 0.0), math.inf)

    def test_bootstrap_median_ratio_is_reproducible_and_contains_the_estimate(self):
        x, y = [2.0, 3.0, 1.0, 8.0, 5.0, 0.9], [1.0, 1.0, 1.0, 2.0, 2.0, 1.0]  # ratios 2, 3, 1, 4, 2.5, 0.9
        point, lo, hi = pl.bootstrap_median_ratio(x, y, 2000, 0.95)
        self.assertEqual(point, 2.25)
        self.assertTrue(0.9 <= lo <= point <= hi <= 4.0)
        self.assertLess(lo, hi)
        self.assertEqual(pl.bootstrap_median_ratio(x, y, 2000, 0.95), (point, lo, hi))
        # An infinite ratio (baseline 0) gives an infinite bound, not NaN.
        point, lo, hi = pl.bootstrap_median_ratio([1, 1, 1], [0, 0, 1], 200, 0.95)
        self.assertEqual((point, hi), (math.inf, math.inf))
        self.assertFalse(math.isnan(lo))

    def test_best_at_seconds_spreads_the_run_cpu_time_over_its_candidates(self):
        scores = {1: [(2, 0.3), (5, 0.6)]}
        # 0.1 CPU second per candidate; the wall clock (0.05 s each) is not the axis.
        r = run(id=1, candidates=10, cpu_seconds=1.0, planning_seconds=0.5)
        # After 0.55 s five candidates (0-4) are done, after 0.65 s six (0-5).
        np.testing.assert_allclose(pl.best_at_seconds(r, scores, [0.05, 0.3, 0.55, 0.65, 5.0]),
                                   [0.0, 0.3, 0.3, 0.6, 0.6])
        # No CPU time recorded (an older database): no curve, whatever the wall clock.
        self.assertIsNone(pl.best_at_seconds(run(candidates=10, planning_seconds=1.0), scores, [1.0]))
        self.assertIsNone(pl.best_at_seconds(run(candidates=10, cpu_seconds=None), scores, [1.0]))

    def test_object_summaries_keep_censored_runs(self):
        scores = {1: [(0, 0.5)], 2: [(4, 0.2)]}
        runs = [run(id=1, seed=0, first_force_closure_candidate=0, budget=20, candidates=20),
                run(id=2, seed=1, first_force_closure_candidate=4, budget=20, candidates=20),
                run(id=3, seed=2, budget=20, candidates=20)]  # found none: censored at 20
        s = pl.object_summaries(runs, scores, 3)[("box", "inertia")]
        self.assertEqual(s["seeds"], 3)
        self.assertEqual(s["small"], 0.0)  # 0.5, 0, 0 after 3 candidates
        self.assertEqual(s["full"], 0.2)  # 0.5, 0.2, 0
        self.assertAlmostEqual(s["first_fc"], (1 + 5 + 20) / 3)  # the censored run counts as the budget


class Tables(unittest.TestCase):
    def test_tabular_with_a_trailing_group_rule(self):
        lines = pl.tabular_head("lr", "name & value") + [r"a & 1 \\", r"\midrule"]
        self.assertEqual(pl.tabular_text(lines),
                         "\\begin{tabular}{lr}\n\\toprule\nname & value \\\\\n\\midrule\na & 1 \\\\\n"
                         "\\bottomrule\n\\end{tabular}\n")

    def test_latex_escape_escapes_each_character_once(self):
        # The braces of \textbackslash{} are LaTeX, not text: escaped again
        # they would print "\{\}" after the backslash.
        self.assertEqual(pl.latex_escape("a\\b"), r"a\textbackslash{}b")
        self.assertEqual(pl.latex_escape("{x}_1 & 5% ~$#^"), r"\{x\}\_1 \& 5\% \textasciitilde{}\$\#\^{}")

    def test_texttt_and_fmt(self):
        self.assertEqual(pl.texttt("epsilon_l1/fast"), r"\texttt{epsilon\_l1/fast}")
        self.assertEqual(pl.fmt(0.012345), "0.0123")
        self.assertEqual(pl.fmt(1234.5), "1234")  # %f rounds half to even
        self.assertEqual(pl.fmt(None), "--")
        self.assertEqual(pl.fmt(np.int64(7)), "7")


class Figures(unittest.TestCase):
    def test_objects_and_generators_order(self):
        keys = {("b", "surface-random"), ("a", "inertia"), ("a", "zzz"), ("a", "borst-random")}
        objects, generators = pl.objects_and_generators(keys)
        self.assertEqual(objects, ["a", "b"])
        self.assertEqual(generators, ["inertia", "borst-random", "surface-random", "zzz"])

    def test_group_offset_centres_the_members(self):
        self.assertAlmostEqual(pl.group_offset(2, 0, 3, 0.2), 1.8)
        self.assertAlmostEqual(pl.group_offset(2, 1, 3, 0.2), 2.0)
        self.assertAlmostEqual(pl.group_offset(2, 2, 3, 0.2), 2.2)
        self.assertEqual(pl.group_offset(4, 0, 1, 0.5), 4)

    def test_panel_grid_hides_the_cells_past_the_panels(self):
        fig, axes = pl.panel_grid(5, 3, 4.0, 3.0)
        self.assertEqual(len(axes), 5)
        self.assertEqual(list(fig.get_size_inches()), [12.0, 6.0])
        self.assertEqual([ax.get_visible() for ax in fig.axes], [True] * 5 + [False])
        self.assertTrue(all(ax.get_visible() for ax in axes))
        pl.plt.close(fig)
        fig, axes = pl.panel_grid(2, 4, 3.0, 2.0)  # fewer panels than a row: one row of 2
        self.assertEqual(list(fig.get_size_inches()), [6.0, 2.0])
        pl.plt.close(fig)


if __name__ == "__main__":
    unittest.main(verbosity=1)
