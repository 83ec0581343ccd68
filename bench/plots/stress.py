"""The closure stress set (experiment `closure_stress`, written by
bench/closure_stress into the stress_decisions table; docs/experiments.md):
how often each force-closure test disagrees with the exact referee
(lp-exact) on grasps built on and near the boundary, with a one-sided 95 %
Clopper-Pearson upper bound on the rate, and whether any test contradicts
an answer the construction fixes (rank-deficient sets are never force
closure).

Used by closure_stress.py (table) and results.py (macros).
"""

from collections import defaultdict

import plotlib as pl

EXPERIMENT = "closure_stress"
REFEREE = "lp-exact"

ROWS_SQL = """
SELECT family, grasp, test, decision, known, margin FROM stress_decisions WHERE experiment_id = ?
"""


# The confidence of the one-sided upper bound on every disagreement rate
# (the report quotes it as \res{StressUpperLevelPercent}). The stress set
# has no JSON config (bench/closure_stress writes its own): its analysis
# level lives here, once.
UPPER_LEVEL = 0.95


def upper_bound(failures, trials, level=UPPER_LEVEL):
    """One-sided Clopper-Pearson upper confidence bound on a binomial rate:
    the p with P(X <= failures | trials, p) = 1 - level (1 when no trial)."""
    from scipy.stats import beta
    if trials == 0:
        return 1.0
    if failures >= trials:
        return 1.0
    return float(beta.ppf(level, failures + 1, trials - failures))


def scientific(x):
    """x for LaTeX math mode, e.g. 1.0\\times 10^{-9}."""
    if x == 0:
        return "0"
    mantissa, exponent = f"{x:.1e}".split("e")
    return f"{mantissa}\\times 10^{{{int(exponent)}}}"


def decisions(conn, exp_id):
    """{(family, grasp): {test: (decision, margin)}} and {(family, grasp): known}."""
    by_grasp = defaultdict(dict)
    known = {}
    for r in conn.execute(ROWS_SQL, (exp_id,)):
        by_grasp[(r["family"], r["grasp"])][r["test"]] = (r["decision"], r["margin"])
        if r["known"] is not None:
            known[(r["family"], r["grasp"])] = bool(r["known"])
    return pl.require(by_grasp, "stress decisions"), known


def agreement(by_grasp, known, level=UPPER_LEVEL):
    """Per (family, test) other than the referee: grasps both decided,
    disagreements, their rate and upper bound, the largest |referee margin|
    of a disagreement, and contradictions of a known answer; plus the
    referee's own row (decided, contradictions). Sorted by family, test."""
    cells = defaultdict(lambda: dict(decided=0, disagree=0, worst_margin=0.0, known=0, contradicted=0, undecided=0))
    for key, tests in by_grasp.items():
        family = key[0]
        referee = tests.get(REFEREE, (None, None))
        for test, (decision, margin) in tests.items():
            cell = cells[(family, test)]
            if decision is None:
                cell["undecided"] += 1
                continue
            if key in known:
                cell["known"] += 1
                cell["contradicted"] += int(bool(decision) != known[key])
            if test == REFEREE or referee[0] is None:
                continue
            cell["decided"] += 1
            if bool(decision) != bool(referee[0]):
                cell["disagree"] += 1
                if referee[1] is not None:
                    cell["worst_margin"] = max(cell["worst_margin"], abs(referee[1]))
    for cell in cells.values():
        cell["rate"] = cell["disagree"] / cell["decided"] if cell["decided"] else None
        cell["upper"] = upper_bound(cell["disagree"], cell["decided"], level)
    return dict(sorted(cells.items()))


def results(conn, res):
    """The macros of the closure section's stress paragraph (results.py)."""
    exp_id = pl.experiment_id(conn, EXPERIMENT)
    by_grasp, known = decisions(conn, exp_id)
    cells = agreement(by_grasp, known)
    res.put("StressGrasps", len(by_grasp))
    res.put("StressUpperLevelPercent", f"{100.0 * UPPER_LEVEL:g}")
    res.put("StressFamilies", len({f for f, _ in by_grasp}))
    res.put("StressRefereeDecided", sum(1 for tests in by_grasp.values() if tests.get(REFEREE, (None,))[0] is not None))
    res.put("StressKnown", len(known))
    res.put("StressContradictions", sum(c["contradicted"] for c in cells.values()))
    boundary = [k for k in by_grasp if k[0] in ("friction-boundary", "soft-pair-boundary")]
    res.put("StressBoundaryGrasps", len(boundary))
    for test, key in (("lp-margin", "LpMargin"), ("li-geometric", "Li"), ("hull-qhull", "Qhull"),
                      ("hull-exact", "HullExact"), ("nguyen-antipodal", "Nguyen")):
        mine = {f: c for (f, t), c in cells.items() if t == test and c["decided"]}
        if not mine:
            continue
        decided = sum(c["decided"] for c in mine.values())
        disagree = sum(c["disagree"] for c in mine.values())
        res.put(f"Stress{key}Decided", decided)
        res.put(f"Stress{key}Disagree", disagree)
        res.put(f"Stress{key}Upper", 100.0 * upper_bound(disagree, decided), 2)
        worst = max((c["worst_margin"] for c in mine.values() if c["disagree"]), default=None)
        if worst is not None:
            res.put(f"Stress{key}WorstMargin", scientific(worst))
        if "random" in mine:
            c = mine["random"]
            res.put(f"Stress{key}RandomDisagree", c["disagree"])
            res.put(f"Stress{key}RandomDecided", c["decided"])
            res.put(f"Stress{key}RandomUpper", 100.0 * c["upper"], 2)
