"""Which quality measure predicts whether a grasp holds (experiment
`physics_prediction`, docs/experiments.md): the grasps are the first K
candidates of each run that passed reachability and collision, force
closure or not (harness simulate.select "reached"), each executed in MuJoCo
(close, lift, shake; docs/simulation.md) and scored by every registered
metric, the planner's robust estimates, and the closure filter itself.

A predictor's power on one object is its ROC AUC against the simulated
outcome: the probability that a grasp that held scores higher than one that
did not, ties counting one half (the Mann-Whitney U statistic divided by
n_held * n_lost). Lower-is-better metrics (plotlib.LOWER_IS_BETTER) are
negated first. A metric that could not decide on a grasp scores it below
every decided value, as a planner ranking by it would. Objects where every
trial held or every trial failed have no AUC and are left out of that
metric's summary (their count is reported). The summary over objects is the
mean AUC with a percentile bootstrap interval over objects (objects are the
unit of replication; trials of one object are not independent).

Used by physics_prediction.py (figures, table) and results.py (the
numbers the text quotes), so both read the same computation.
"""

import math
from collections import defaultdict

import numpy as np

import plotlib as pl

EXPERIMENT = "physics_prediction"
# The planner's closure filter (configurations.closure) as a 0/1 predictor.
FORCE_CLOSURE = "force-closure"

TRIALS_SQL = """
SELECT c.object_name, c.generator, c.closure, r.id AS run_id, r.seed, p.idx, p.success, p.mass, p.grip_force,
       p.shake_acceleration, k.stage, k.score
FROM physics p JOIN runs r ON r.id = p.run_id JOIN configurations c ON c.id = r.configuration_id
JOIN candidates k ON k.run_id = p.run_id AND k.idx = p.idx
WHERE c.experiment_id = ? AND c.status = 'ok' AND r.status = 'ok' AND p.status = 'completed'
ORDER BY c.object_name, c.generator, r.seed, p.idx
"""

VALUES_SQL = """
SELECT m.run_id, m.idx, m.metric, m.value FROM metric_values m JOIN physics p ON p.run_id = m.run_id AND p.idx = m.idx
JOIN runs r ON r.id = m.run_id JOIN configurations c ON c.id = r.configuration_id
WHERE c.experiment_id = ? AND c.status = 'ok' AND r.status = 'ok'
"""


def roc_auc(scores, held):
    """P(score of a held grasp > score of a lost one) + P(tie) / 2, from
    midranks; None when either class is empty. `scores` may hold None or
    NaN for "could not decide": they rank below every number."""
    held = np.asarray(held, dtype=bool)
    n_held, n_lost = int(held.sum()), int((~held).sum())
    if n_held == 0 or n_lost == 0:
        return None
    values = np.array([-math.inf if s is None or (isinstance(s, float) and math.isnan(s)) else s for s in scores],
                      dtype=float)
    order = np.argsort(values, kind="mergesort")
    ranks = np.empty(len(values))
    sorted_values = values[order]
    i = 0
    while i < len(values):  # midranks of tied runs (1-based)
        j = i
        while j + 1 < len(values) and sorted_values[j + 1] == sorted_values[i]:
            j += 1
        ranks[order[i:j + 1]] = (i + j) / 2 + 1
        i = j + 1
    u = ranks[held].sum() - n_held * (n_held + 1) / 2
    return float(u / (n_held * n_lost))


def trials(conn, exp_id):
    """One dict per completed trial: object, generator, seed, idx, held
    (bool), force closure by the planner's filter (bool), and `values`
    {predictor: value or None} with lower-is-better metrics negated."""
    rows = [dict(r) for r in conn.execute(TRIALS_SQL, (exp_id,))]
    pl.require(rows, "completed physics trials")
    values = defaultdict(dict)
    for r in conn.execute(VALUES_SQL, (exp_id,)):
        v = r["value"]
        values[(r["run_id"], r["idx"])][r["metric"]] = -v if v is not None and r["metric"] in pl.LOWER_IS_BETTER else v
    out = []
    for r in rows:
        fc = r["stage"] != "closure"
        v = dict(values.get((r["run_id"], r["idx"]), {}))
        v[FORCE_CLOSURE] = 1.0 if fc else 0.0
        out.append(dict(object=r["object_name"], generator=r["generator"], seed=r["seed"], idx=r["idx"],
                        held=bool(r["success"]), force_closure=fc, values=v, mass=r["mass"],
                        grip_force=r["grip_force"], shake_acceleration=r["shake_acceleration"]))
    return out


def predictors(rows):
    """Every predictor scored on the trials, the closure filter first."""
    names = sorted({m for t in rows for m in t["values"]} - {FORCE_CLOSURE})
    return [FORCE_CLOSURE] + names


def auc_per_object(rows):
    """{predictor: {object: AUC}} over the objects whose trials include
    both outcomes; a trial the predictor was not evaluated on (a metric
    limited by compare_limits) is left out of that predictor's AUC."""
    by_object = defaultdict(list)
    for t in rows:
        by_object[t["object"]].append(t)
    result = {}
    for name in predictors(rows):
        per = {}
        for obj, ts in by_object.items():
            scored = [t for t in ts if name in t["values"]]
            auc = roc_auc([t["values"][name] for t in scored], [t["held"] for t in scored])
            if auc is not None:
                per[obj] = auc
        result[name] = per
    return result


def summary(per_object, resamples, level):
    """{predictor: (mean AUC, low, high, objects)}: the percentile
    bootstrap interval at `level` over objects, best predictor first."""
    out = {}
    for name, per in per_object.items():
        if per:
            mean, lo, hi = pl.bootstrap_mean_ci(list(per.values()), level=level, resamples=resamples)
            out[name] = (mean, lo, hi, len(per))
    return dict(sorted(out.items(), key=lambda kv: -kv[1][0]))


def subset_predictors(rows):
    """The predictors evaluated on fewer trials than the closure filter
    (limited by the config's compare_limits): their AUC is over another
    sample, so they are shown but not ranked against the others."""
    scored = defaultdict(int)
    for t in rows:
        for name in t["values"]:
            scored[name] += 1
    return {name for name, n in scored.items() if n < len(rows)}


def hold_rates(rows):
    """{(object, generator): (held fraction of the force-closure grasps,
    their count)} over all seeds: how often the grasps a generator's
    pipeline would keep (past the closure filter) hold."""
    counts = defaultdict(lambda: [0, 0])
    for t in rows:
        if t["force_closure"]:
            c = counts[(t["object"], t["generator"])]
            c[0] += t["held"]
            c[1] += 1
    return {k: (held / n, n) for k, (held, n) in counts.items() if n}


def paired_hold_rates(rates, baseline):
    """Objects where both inertia and `baseline` kept grasps: the pairs of
    their hold rates (inertia, baseline)."""
    objects = sorted({o for o, _ in rates})
    return [(rates[(o, "inertia")][0], rates[(o, baseline)][0]) for o in objects
            if (o, "inertia") in rates and (o, baseline) in rates]


ANALYSIS_KEYS = {"alpha", "bootstrap_resamples", "interval_level"}


def analysis(conn, exp_id):
    """The experiment config's "analysis" object: the family-wise alpha of
    the tests, the bootstrap resamples and the interval level; MissingData
    when absent or out of range (the numbers are the config's, not ours)."""
    a = pl.experiment_analysis(conn, exp_id)
    if set(a) != ANALYSIS_KEYS:
        raise pl.MissingData(f'its config has no "analysis" object with exactly {sorted(ANALYSIS_KEYS)}')
    return pl.analysis_values(conn, exp_id, {
        "alpha": (pl.is_fraction, "in (0, 1)"), "interval_level": (pl.is_fraction, "in (0, 1)"),
        "bootstrap_resamples": (lambda v: pl.is_count(v) and v >= 100, "an integer >= 100")})


def paired_auc(per_object, a, b):
    """Objects where both predictors have an AUC: the pairs (AUC a, AUC b)."""
    common = sorted(set(per_object.get(a, {})) & set(per_object.get(b, {})))
    return [(per_object[a][o], per_object[b][o]) for o in common]


def results(conn, res):
    """The macros of the report's physics section (results.py)."""
    exp_id = pl.experiment_id(conn, EXPERIMENT)
    settings = analysis(conn, exp_id)
    resamples, level = int(settings["bootstrap_resamples"]), settings["interval_level"]
    rows = trials(conn, exp_id)
    objects = sorted({t["object"] for t in rows})
    res.put("PhysObjects", len(objects))
    res.put("PhysTrials", len(rows))
    res.put("PhysAlpha", settings["alpha"], 2)
    res.put("PhysLevelPercent", 100.0 * level, 2)
    res.put("PhysClosure", pl.texttt(conn.execute("SELECT closure FROM configurations WHERE experiment_id = ? LIMIT 1",
                                                  (exp_id,)).fetchone()["closure"]))
    masses = [t["mass"] for t in rows if t["mass"] is not None]
    if masses:
        res.put("PhysMassMin", min(masses), 2)
        res.put("PhysMassMax", max(masses), 2)
    for column, key in (("grip_force", "GripForce"), ("shake_acceleration", "ShakeAcceleration")):
        values = [t[column] for t in rows if t[column] is not None]
        if values:
            res.put(f"Phys{key}", float(np.median(values)), 3)

    def held_percent(ts):
        return 100.0 * float(np.mean([t["held"] for t in ts])) if ts else None

    res.put("PhysHeldPercent", held_percent(rows))
    res.put("PhysFcHeldPercent", held_percent([t for t in rows if t["force_closure"]]))
    res.put("PhysNonFcHeldPercent", held_percent([t for t in rows if not t["force_closure"]]))
    for gen, key in (("inertia", "Inertia"), ("borst-random", "Borst"), ("surface-random", "Surface")):
        res.put(f"Phys{key}FcHeldPercent", held_percent([t for t in rows if t["generator"] == gen and t["force_closure"]]))

    subset = subset_predictors(rows)
    per_object = auc_per_object(rows)
    stats = summary({n: v for n, v in per_object.items() if n not in subset}, resamples, level)
    pl.require(stats, "object whose trials include a grasp that held and one that did not")
    res.put("PhysSubsetPredictors", ", ".join(pl.texttt(n) for n in sorted(subset)) if subset else "none")
    res.put("PhysAucObjects", max(s[3] for s in stats.values()))
    ranked = list(stats.items())
    res.put("PhysBestPredictor", pl.texttt(ranked[0][0]))
    res.put("PhysBestAuc", ranked[0][1][0], 2)
    res.put("PhysBestAucLow", ranked[0][1][1], 2)
    res.put("PhysBestAucHigh", ranked[0][1][2], 2)
    res.put("PhysWorstPredictor", pl.texttt(ranked[-1][0]))
    res.put("PhysWorstAuc", ranked[-1][1][0], 2)
    for name, key in ((FORCE_CLOSURE, "Fc"), ("epsilon-l1/fast", "Epsilon"), ("robust-force-closure", "RobustFc"),
                      ("robust-epsilon", "RobustEpsilon"), ("tws-ellipsoid", "Tws")):
        if name in stats:
            mean, lo, hi, _ = stats[name]
            res.put(f"Phys{key}Auc", mean, 2)
            res.put(f"Phys{key}AucLow", lo, 2)
            res.put(f"Phys{key}AucHigh", hi, 2)
    # Predictors whose whole interval lies above chance (0.5), and below it.
    above = [n for n, s in stats.items() if s[1] > 0.5]
    below = [n for n, s in stats.items() if s[2] < 0.5]
    res.put("PhysAboveChance", ", ".join(pl.texttt(n) for n in above) if above else "none")
    res.put("PhysAboveChanceCount", len(above))
    res.put("PhysBelowChance", ", ".join(pl.texttt(n) for n in below) if below else "none")
    res.put("PhysPredictorCount", len(stats))

    # The family of paired tests over objects, Holm-corrected together: does
    # the robust estimate predict better than its nominal counterpart, and
    # do the inertia generator's force-closure grasps hold more often?
    rates = hold_rates(rows)
    family = []
    for a, b, key in (("robust-epsilon", "epsilon-l1/fast", "RobustEpsilonVsEpsilon"),
                      ("robust-force-closure", FORCE_CLOSURE, "RobustFcVsFc")):
        pairs = paired_auc(per_object, a, b)
        if pairs:
            family.append((key, pairs))
    for baseline, key in (("borst-random", "InertiaVsBorst"), ("surface-random", "InertiaVsSurface")):
        pairs = paired_hold_rates(rates, baseline)
        if pairs:
            family.append((key, pairs))
    if not family:
        return
    tests = [pl.paired_wilcoxon([x for x, _ in pairs], [y for _, y in pairs]) for _, pairs in family]
    adjusted = pl.holm([t["p"] for t in tests])
    for (key, pairs), t, p_holm in zip(family, tests, adjusted):
        differences = [x - y for x, y in pairs]
        scale = 1.0 if key.startswith("Robust") else 100.0  # AUC differences; hold rates in percentage points
        res.put(f"Phys{key}Objects", t["n"])
        res.put(f"Phys{key}Better", t["plus"])
        res.put(f"Phys{key}MedianDiff", scale * float(np.median(differences)), 2)
        res.put(f"Phys{key}P", t["p"], 2)
        res.put(f"Phys{key}PHolm", p_holm, 2)
        significant = p_holm <= settings["alpha"]
        direction = "higher" if t["rank_plus"] > t["rank_minus"] else "lower"
        res.put(f"Phys{key}Verdict", f"{direction}, significant at the family-wise level" if significant else
                "no significant difference at the family-wise level")
