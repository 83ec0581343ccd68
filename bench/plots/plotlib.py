"""Shared helpers for the plot and table scripts of bench/plots.

Every script reads ONLY the SQLite database written by `inertigrasp-bench`
(schema: bench/harness/schema.sql) and writes PNG + PDF figures or LaTeX
tables into an output directory. When the experiment a script needs is not in
the database (or has no usable rows), the script says so on stderr and writes
nothing: the report (paper/) then prints "not measured in this build" instead
of a figure, so an empty picture is never presented as data.

Every script's main() is run_script(...) with a draw(conn, exp_id, args);
what two scripts compute alike (the run selections, the candidates to the
first force-closure grasp, the budget curve, the closure decisions and metric
values on the same candidates, the table and figure set-up) is here once, so
the figures and results.tex cannot drift apart.

Conventions used by all scripts:
- An experiment is selected by its config name (experiments.name), the most
  recent row when several sizes were run, or the one of `--size`.
- Runs count when both the configuration and the run have status 'ok'.
- Quality values are the ranking metric's (configurations.metric); for the
  metrics whose registry direction is "lower is better" the scripts say so.
"""

import argparse
import json
import math
import os
import re
import sqlite3
import statistics
import sys
import warnings
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")  # no display on CI machines
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# Metric ids whose registry direction is lower-is-better (quality/src:
# cm_distance.cpp, grasp_polygon_shape.cpp); everything else is higher-is-better.
LOWER_IS_BETTER = {"cm-distance", "grasp-polygon-shape"}

# Short labels for the generator ids (planner/generator.hpp).
GENERATOR_LABELS = {
    "inertia": "inertia (paper)",
    "borst-random": "Borst random",
    "surface-random": "surface random",
}
GENERATOR_ORDER = ["inertia", "borst-random", "surface-random"]
GENERATOR_COLORS = {"inertia": "#1f77b4", "borst-random": "#d62728", "surface-random": "#2ca02c"}


class MissingData(Exception):
    """The experiment or the rows a plot needs are absent from the database."""


def parse_args(description, default_experiment, extra=None):
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--db", required=True, help="results database written by inertigrasp-bench")
    parser.add_argument("--out", required=True, help="output directory (created)")
    parser.add_argument("--experiment", default=default_experiment,
                        help=f"experiment (config) name in the database (default {default_experiment})")
    parser.add_argument("--size", default=None, help="experiment size to read (default: the most recent row)")
    if extra:
        extra(parser)
    args = parser.parse_args()
    if not os.path.isfile(args.db):
        sys.exit(f"{parser.prog}: database {args.db} does not exist")
    os.makedirs(args.out, exist_ok=True)
    return args


def connect(path):
    # Read-only: the plots never change the results.
    conn = sqlite3.connect(f"file:{os.path.abspath(path)}?mode=ro", uri=True)
    conn.row_factory = sqlite3.Row
    return conn


def experiment_id(conn, name, size=None):
    """id of the experiment row, or MissingData naming what was looked for."""
    if size is None:
        row = conn.execute("SELECT id FROM experiments WHERE name = ? ORDER BY id DESC LIMIT 1", (name,)).fetchone()
    else:
        row = conn.execute("SELECT id FROM experiments WHERE name = ? AND size = ? ORDER BY id DESC LIMIT 1",
                           (name, size)).fetchone()
    if row is None:
        known = [f"{r['name']}/{r['size']}" for r in conn.execute("SELECT name, size FROM experiments ORDER BY id")]
        raise MissingData(f"experiment '{name}'{'' if size is None else ' size ' + size} is not in the database"
                          f" (present: {', '.join(known) or 'none'})")
    return row["id"]


OK_RUNS_SQL = """
SELECT r.*, c.object_name, c.object_file, c.facets, c.gripper, c.generator, c.closure, c.metric, c.budget,
       c.stop_after, c.obstacle, c.refine, c.decimate_to, c.longest_side, c.preprocessing_seconds, c.id AS config_id,
       c.params_json
FROM runs r JOIN configurations c ON c.id = r.configuration_id
WHERE c.experiment_id = ? AND c.status = 'ok' AND r.status = 'ok'
ORDER BY c.id, r.seed
"""


def generator_option_names(conn, exp_id):
    """{configuration id: its generator_options set's "name"}, from the
    configuration's key (configurations.params_json, generator_options_name,
    present only for a named set: bench/harness/config.hpp); None for an
    unnamed set or a key that is not JSON."""
    names = {}
    for row in conn.execute("SELECT id, params_json FROM configurations WHERE experiment_id = ?", (exp_id,)):
        try:
            params = json.loads(row["params_json"] or "{}")
        except ValueError:
            params = {}
        names[row["id"]] = params.get("generator_options_name") if isinstance(params, dict) else None
    return names


def experiment_analysis(conn, exp_id):
    """The "analysis" object of the experiment's stored config
    (experiments.config_json): the thresholds and budgets of the report's
    statistics, fixed with the experiment rather than in a script; {} when
    the config has none or is not JSON."""
    row = conn.execute("SELECT config_json FROM experiments WHERE id = ?", (exp_id,)).fetchone()
    try:
        config = json.loads(row["config_json"] or "{}") if row else {}
    except ValueError:
        return {}
    analysis = config.get("analysis") if isinstance(config, dict) else None
    return analysis if isinstance(analysis, dict) else {}


def is_number(value):
    """A finite JSON number (not a boolean), the form of every threshold."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def is_fraction(value):
    return is_number(value) and 0 < value < 1


def is_count(value):
    return isinstance(value, int) and not isinstance(value, bool) and value >= 1


def analysis_values(conn, exp_id, keys):
    """{key: value} of the experiment's "analysis" object (experiment_analysis)
    for keys = {key: (is valid, what it must be)}. A threshold belongs to the
    experiment's design, so a missing or invalid one is a MissingData naming
    the config and the key, never a default of the script."""
    analysis = experiment_analysis(conn, exp_id)
    row = conn.execute("SELECT name FROM experiments WHERE id = ?", (exp_id,)).fetchone()
    config = f"bench/experiments/{row['name']}.json" if row else f"experiment {exp_id}"
    bad = [f"{key} ({what})" for key, (valid, what) in keys.items() if key not in analysis or not valid(analysis[key])]
    if bad:
        raise MissingData(f'the config {config} has no valid "analysis" {", ".join(bad)}')
    return {key: analysis[key] for key in keys}


def ok_runs(conn, exp_id):
    """Finished runs of the experiment with their configuration columns."""
    return [dict(r) for r in conn.execute(OK_RUNS_SQL, (exp_id,))]


def largest_budget_runs(runs):
    """The runs that count once each in a comparison of generators.
    Among configurations that differ only in their budget, keeps the largest
    budget: candidates are evaluated in index order, so a run with budget B
    contains every smaller budget's run as its prefix, and mixing budgets
    would count the same candidates twice. Among configurations that differ
    only in refinement, keeps the unrefined one (refinement runs after
    ranking on the same candidates)."""
    def family(r):
        return (r["object_name"], r["facets"], r["gripper"], r["generator"], r["closure"], r["metric"],
                r["stop_after"], r["obstacle"], r["decimate_to"])
    best = {}
    for r in runs:
        rank = (r["budget"] or 0, r["refine"] in (None, "", "none"))
        best[family(r)] = max(best.get(family(r), rank), rank)
    return [r for r in runs if (r["budget"] or 0, r["refine"] in (None, "", "none")) == best[family(r)]]


# Generators whose candidates do not depend on the seed with their default
# options (planner/generator.hpp): their runs with different seeds repeat one run.
DETERMINISTIC_GENERATORS = {"inertia"}
# The inertia options that draw from the seed (InertiaGridOptions), as the
# planner's JSON form names them: (key, is random given the value).
RANDOM_INERTIA_OPTIONS = (("jitter", lambda v: v > 0), ("order", lambda v: v == "shuffled"),
                          ("directions", lambda v: v == "random"))


def repeats_one_run(run):
    """Whether the run's seeds repeat one run, decided from its
    configuration as recorded (configurations.params_json: "generator" and
    "generator_options", bench/harness/config.cpp), not from the generator
    id alone: the inertia generator is random when jittered, shuffled or
    given random directions (the ablations' variants), and any generator
    repeats when its options fix the "seed" (it overrides the run's). Without
    a recorded key (or not JSON) the options are the defaults."""
    try:
        params = json.loads(run.get("params_json") or "{}")
    except ValueError:
        params = {}
    params = params if isinstance(params, dict) else {}
    options = params.get("generator_options") or {}
    if "seed" in options:
        return True
    # ablation_runs relabels "generator" by the option set's name; the key has the id.
    if params.get("generator", run["generator"]) not in DETERMINISTIC_GENERATORS:
        return False
    inertia = options.get("inertia") or {}
    return not any(key in inertia and random(inertia[key]) for key, random in RANDOM_INERTIA_OPTIONS)


def distinct_runs(runs):
    """Drops the seed repeats of deterministic configurations (repeats_one_run;
    keeps the lowest seed per configuration), so pooled counts do not count
    one run n times; every seed of a random one is kept."""
    repeats = [repeats_one_run(r) for r in runs]
    lowest = {}
    for r, repeat in zip(runs, repeats):
        if repeat:
            lowest[r["config_id"]] = min(lowest.get(r["config_id"], r["seed"]), r["seed"])
    return [r for r, repeat in zip(runs, repeats) if not repeat or r["seed"] == lowest[r["config_id"]]]


def accepted_scores(conn, exp_id):
    """run id -> [(candidate index, ranking score)] of the accepted candidates."""
    scores = {}
    for r in conn.execute(
            """SELECT k.run_id, k.idx, k.score FROM candidates k JOIN runs r ON r.id = k.run_id
               JOIN configurations c ON c.id = r.configuration_id
               WHERE c.experiment_id = ? AND k.stage = 'accepted' AND k.score IS NOT NULL
               ORDER BY k.run_id, k.idx""", (exp_id,)):
        scores.setdefault(r["run_id"], []).append((r["idx"], r["score"]))
    return scores


def comparison_runs(conn, exp_id, what="finished runs"):
    """The finished runs of a generator comparison, each candidate counted
    once (largest_budget_runs); MissingData naming `what` when there are none."""
    return largest_budget_runs(require(ok_runs(conn, exp_id), what))


def timed_runs(conn, exp_id, what):
    """Finished runs that have a facet count and candidates (the scaling
    experiment's time per candidate divides by them)."""
    return require([r for r in ok_runs(conn, exp_id) if r["facets"] and r["candidates"]], what)


def seconds_per_candidate(run):
    """Wall clock of plan() (setup excluded) per candidate of the run."""
    return run["planning_seconds"] / run["candidates"]


def scaling_series(runs):
    """The scaling experiment's runs grouped for its plot and its numbers:
    ({(object, generator): {facets: [seconds per candidate, one per run]}},
    {object: {facets: preprocessing seconds}})."""
    per_candidate = defaultdict(lambda: defaultdict(list))
    preprocessing = defaultdict(dict)
    for r in runs:
        per_candidate[(r["object_name"], r["generator"])][r["facets"]].append(seconds_per_candidate(r))
        if r["preprocessing_seconds"] is not None:
            preprocessing[r["object_name"]][r["facets"]] = r["preprocessing_seconds"]
    return per_candidate, preprocessing


def first_fc_counts(runs):
    """Candidates to the first force-closure grasp of each run that found
    one: runs.first_force_closure_candidate is 0-based, so + 1 (the first
    candidate being force closure counts 1). Runs that found none are left out."""
    return [r["first_force_closure_candidate"] + 1 for r in runs if r["first_force_closure_candidate"] is not None]


def best_qualities(runs):
    """runs.best_quality of the runs that have one."""
    return [r["best_quality"] for r in runs if r["best_quality"] is not None]


def fc_grasp_counts(runs):
    """Force-closure grasps of each run (NULL counts 0)."""
    return [r["force_closure_grasps"] or 0 for r in runs]


def succeeded(runs):
    """The runs that found at least one force-closure grasp."""
    return [r for r in runs if (r["force_closure_grasps"] or 0) > 0]


def success_summary(runs):
    """(the runs that found a force-closure grasp, their best qualities,
    their candidates to the first one): what the obstacle comparison reports."""
    ok = succeeded(runs)
    return ok, best_qualities(ok), first_fc_counts(ok)


def median_or_none(values):
    return statistics.median(values) if values else None


def quartiles(values):
    """(25th, 75th percentile) of values, linearly interpolated between
    order statistics (numpy's default): the interquartile range of timing
    repeats. None for fewer than 2 values, which have no spread."""
    if len(values) < 2:
        return None
    q25, q75 = np.percentile(np.asarray(values, dtype=float), [25, 75])
    return float(q25), float(q75)


def budget_curve(budgets, accepted, candidates, lower_is_better):
    """q(b) for each b in budgets: the best ranking-metric value among the
    force-closure candidates with index < b, accepted being the run's
    [(candidate index, score)] (accepted_scores). Candidates are evaluated in
    index order, so this is what a planner stopped after b candidates would
    return. Before the first force-closure grasp q(b) = 0, the value of "no
    grasp" for the wrench-space metrics (Q1 of a non-force-closure grasp is
    0); for a lower-is-better metric it is NaN (no value) instead. Past the
    run's last candidate (a finite generator exhausted, or stop_after
    reached) q(b) holds its last value."""
    values = np.full(len(budgets), np.nan if lower_is_better else 0.0)
    if not accepted:
        return values
    accepted = sorted(accepted)
    idx = np.array([a for a, _ in accepted])
    score = np.array([s for _, s in accepted])
    running = np.minimum.accumulate(score) if lower_is_better else np.maximum.accumulate(score)
    for i, b in enumerate(budgets):
        b_eff = min(b, candidates) if candidates else b
        n = np.searchsorted(idx, b_eff, side="left")  # accepted indices < b_eff
        if n > 0:
            values[i] = running[n - 1]
    return values


def best_at_budget(run, scores, budget):
    """budget_curve of one run at one budget, higher-is-better (0 before the
    first force-closure grasp); scores as returned by accepted_scores."""
    return budget_curve([budget], scores.get(run["id"], []), run["candidates"], False)[0]


CLOSURE_DECISIONS_SQL = """
SELECT d.run_id, d.idx, d.test, d.decision, d.seconds FROM closure_decisions d
JOIN runs r ON r.id = d.run_id JOIN configurations c ON c.id = r.configuration_id
WHERE c.experiment_id = ? AND c.status = 'ok'
"""


def _on_same_candidates(conn, sql, exp_id, what, name, value):
    """Rows of sql (run_id, idx, the column `name`, seconds, ...) as
    (by_candidate, seconds): by_candidate[(run id, idx)][row[name]] =
    value(row), seconds[row[name]] the list of row seconds in row order."""
    rows = require(conn.execute(sql, (exp_id,)).fetchall(), what)
    by_candidate = defaultdict(dict)
    seconds = defaultdict(list)
    for r in rows:
        by_candidate[(r["run_id"], r["idx"])][r[name]] = value(r)
        seconds[r[name]].append(r["seconds"])
    return by_candidate, seconds


def closure_decisions(conn, exp_id):
    """The force-closure tests' decisions on the same candidates, as
    (decisions, seconds): decisions[(run id, candidate index)][test] is 1, 0
    or None (undecided); seconds[test] lists the measured seconds of each of
    its evaluations, in row order. MissingData when there are none."""
    return _on_same_candidates(conn, CLOSURE_DECISIONS_SQL, exp_id, "closure decisions", "test",
                               lambda r: r["decision"])


METRIC_VALUES_SQL = """
SELECT m.run_id, m.idx, m.metric, m.value, m.seconds FROM metric_values m
JOIN runs r ON r.id = m.run_id JOIN configurations c ON c.id = r.configuration_id
WHERE c.experiment_id = ? AND c.status = 'ok'
"""


def metric_values(conn, exp_id):
    """The quality metrics' values on the same grasps, as (values, seconds):
    values[(run id, candidate index)][metric] is the value, negated for the
    LOWER_IS_BETTER metrics so that higher always means better, or None
    (undecided); seconds[metric] lists the seconds of each evaluation, in row
    order. MissingData when there are none."""
    def higher_is_better(r):
        v = r["value"]
        return -v if v is not None and r["metric"] in LOWER_IS_BETTER else v

    return _on_same_candidates(conn, METRIC_VALUES_SQL, exp_id, "metric values", "metric", higher_is_better)


def decided_pairs(by_item, a, b):
    """[(value of a, value of b)] over the items (candidates or grasps) on
    which both a and b decided (neither missing nor None)."""
    return [(d[a], d[b]) for d in by_item.values() if d.get(a) is not None and d.get(b) is not None]


def spearman(pairs):
    """Spearman's rank correlation of decided_pairs, or None when it is not
    defined: fewer than 3 pairs, or one side constant."""
    if len(pairs) < 3:
        return None
    x, y = np.array(pairs).T
    if not (np.ptp(x) > 0 and np.ptp(y) > 0):
        return None
    from scipy import stats  # only the metric comparison needs scipy
    return stats.spearmanr(x, y).statistic


def refinement_improved(before, after):
    """Which refinements improved the quality (arrays of quality before and
    after): by more than a relative 1e-9 and an absolute 1e-15, so a
    round-off change does not count."""
    return after > before * (1 + 1e-9) + 1e-15


def loglog_slope(x, y):
    """Least-squares slope of log10(y) against log10(x) over the points with
    both positive; None with fewer than 2 such points or a single x."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    keep = (x > 0) & (y > 0)
    if keep.sum() < 2 or np.ptp(np.log(x[keep])) == 0:
        return None
    return float(np.polyfit(np.log10(x[keep]), np.log10(y[keep]), 1)[0])


def require(rows, what):
    if not rows:
        raise MissingData(f"no {what}")
    return rows


def has_obstacle(value):
    return value not in (None, "", "none", "null")


def generator_sort_key(gen):
    return (GENERATOR_ORDER.index(gen) if gen in GENERATOR_ORDER else len(GENERATOR_ORDER), gen)


def generator_label(gen):
    return GENERATOR_LABELS.get(gen, gen)


def generator_color(gen, fallback_index=0):
    return GENERATOR_COLORS.get(gen, f"C{3 + fallback_index}")


def objects_and_generators(keys):
    """The sorted objects and the generators in GENERATOR_ORDER of a set of
    (object, generator) keys."""
    return sorted({o for o, _ in keys}), sorted({g for _, g in keys}, key=generator_sort_key)


def grouped_figure(groups, series):
    """Figure and axes for `series` boxes, violins or bars side by side in
    each of `groups` x positions, wide enough for them (at most 16 inches)."""
    return plt.subplots(figsize=(min(16, max(6, 0.45 * groups * series)), 4.0))


def group_offset(group, member, members, width):
    """x of member `member` of `members` side by side around x = group."""
    return group + (member - (members - 1) / 2) * width


def panel_grid(panels, max_cols, panel_width, panel_height, **subplots_kw):
    """Figure and the axes of `panels` panels in rows of at most max_cols
    (the cells of the last row past them hidden), in reading order."""
    cols = min(max_cols, panels)
    rows = (panels + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(panel_width * cols, panel_height * rows), squeeze=False,
                             **subplots_kw)
    for extra in range(panels, rows * cols):
        axes[extra // cols][extra % cols].set_visible(False)
    return fig, [axes[i // cols][i % cols] for i in range(panels)]


def save(fig, out_dir, name, tight_layout=False):
    """Writes name.png and name.pdf (after fig.tight_layout() when asked, for
    figures with several panels or a suptitle); returns the PNG path."""
    if tight_layout:
        fig.tight_layout()
    png = os.path.join(out_dir, name + ".png")
    fig.savefig(png, dpi=150, bbox_inches="tight")
    fig.savefig(os.path.join(out_dir, name + ".pdf"), bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {png} (+ .pdf)", file=sys.stderr)
    return png


def write_text(out_dir, name, text):
    path = os.path.join(out_dir, name)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    print(f"wrote {path}", file=sys.stderr)
    return path


def write_tsv(out_dir, name, lines):
    """Writes the lines (header first) as a tab-separated file ending in a newline."""
    return write_text(out_dir, name, "\n".join(lines) + "\n")


def tabular_head(columns, header):
    """The opening lines of a booktabs LaTeX tabular: column spec, \\toprule,
    the header row (cells joined by &, without the row end) and \\midrule."""
    return [f"\\begin{{tabular}}{{{columns}}}", r"\toprule", header + r" \\", r"\midrule"]


def tabular_text(lines):
    """The tabular begun by tabular_head as text: a trailing \\midrule (left
    after the last row group) is dropped, \\bottomrule and the end added."""
    if lines[-1] == r"\midrule":
        lines = lines[:-1]
    return "\n".join(lines + [r"\bottomrule", r"\end{tabular}", ""])


def write_tabular(out_dir, name, lines):
    return write_text(out_dir, name, tabular_text(lines))


def run_main(script, body):
    """Runs body(); a MissingData becomes one clear stderr line and exit 0
    (absence is a normal state of a partial database, not an error)."""
    try:
        body()
    except MissingData as e:
        print(f"{script}: skipped, {e}", file=sys.stderr)


def run_script(script, description, default_experiment, draw, extra=None, before=None):
    """The whole main() of a plot script that reads one experiment: parses
    the common options (parse_args; extra adds the script's own), runs
    before(args) when given (a check that may raise MissingData before the
    database is opened), opens the database read-only, finds the experiment
    and calls draw(conn, exp_id, args). A MissingData from any of them is the
    skip line of run_main."""
    args = parse_args(description, default_experiment, extra)

    def body():
        if before is not None:
            before(args)
        conn = connect(args.db)
        draw(conn, experiment_id(conn, args.experiment, args.size), args)

    run_main(script, body)


def bootstrap_mean_ci(values, level=0.95, resamples=2000, seed=1):
    """Mean and percentile-bootstrap confidence interval of the mean.
    A fixed seed makes the figure reproducible from the same database."""
    values = np.asarray(values, dtype=float)
    if values.size == 0:
        return math.nan, math.nan, math.nan
    mean = float(values.mean())
    if values.size == 1 or np.all(values == values[0]):
        return mean, mean, mean
    rng = np.random.default_rng(seed)
    means = rng.choice(values, size=(resamples, values.size), replace=True).mean(axis=1)
    lo, hi = np.quantile(means, [(1 - level) / 2, 1 - (1 - level) / 2])
    return mean, float(lo), float(hi)


# --- the generator comparison's statistics, per object ------------------
# The claim is about objects, not about runs: a generator that is better on
# one object in many seeds is not better in general. So each (object,
# generator) is reduced to one number per measure (over its seeds), and the
# generators are compared across objects with a paired test.


def first_fc_observation(run):
    """(candidates to the first force-closure grasp, found) of one run, for
    a survival estimate: a run that found one observes its 1-based count; a
    run that found none is censored at its candidate count (all that is
    known is that the count exceeds it). A run without a recorded candidate
    count is censored at its budget."""
    if run["first_force_closure_candidate"] is not None:
        return run["first_force_closure_candidate"] + 1, True
    return (run["candidates"] if run["candidates"] is not None else run["budget"] or 0), False


def kaplan_meier(times, observed):
    """Kaplan-Meier estimate of S(t) = P(T > t) from right-censored data:
    (event times, S just after each), both ascending arrays. At a time where
    events and censorings tie, the censored runs are still at risk (they
    are known to exceed it), the usual convention. S is 1 before the first
    event time and is undefined past the largest observation."""
    times = np.asarray(times, dtype=float)
    observed = np.asarray(observed, dtype=bool)
    event_times = np.unique(times[observed])
    survival = np.empty(len(event_times))
    s = 1.0
    for i, t in enumerate(event_times):
        at_risk = np.count_nonzero(times >= t)
        events = np.count_nonzero(observed & (times == t))
        s *= 1.0 - events / at_risk
        survival[i] = s
    return event_times, survival


def km_median(event_times, survival):
    """Smallest event time at which the Kaplan-Meier S falls to 0.5 or
    below; None when it never does (over half the runs censored before)."""
    below = np.nonzero(survival <= 0.5)[0]
    if not below.size:
        return None
    t = float(event_times[below[0]])
    return int(t) if t.is_integer() else t  # candidate counts print as integers


def km_restricted_mean(event_times, survival, horizon):
    """Restricted mean of T up to `horizon`: the area under the Kaplan-Meier
    step curve on [0, horizon]. For integer counts T >= 1 this is
    E[min(T, horizon)], and when every censored run was censored at the
    horizon it equals the plain mean with those runs counted as `horizon`:
    unlike a median over the runs that found one, a censored run raises it.
    Past the largest observation S is held at its last value (a finite
    generator that ran out of candidates stays without a grasp)."""
    edges = np.concatenate([[0.0], event_times[event_times < horizon], [float(horizon)]])
    levels = np.concatenate([[1.0], survival[event_times < horizon]])
    return float(np.sum(np.diff(edges) * levels))


def cpu_seconds(run):
    """runs.cpu_seconds: the process CPU time of plan(), setup excluded;
    None where not recorded (databases older than the column)."""
    return run.get("cpu_seconds")


def best_at_seconds(run, scores, seconds):
    """Best quality (higher-is-better, 0 before the first force-closure
    grasp) a run would return if stopped after each of `seconds` CPU
    seconds of planning (cpu_seconds, not the wall clock, which a loaded
    machine inflates). The database stores no time per candidate, so the
    run's CPU time is spread evenly over its candidates: the budget reached
    at s seconds is floor(s * candidates / cpu_seconds). None for a run
    without a CPU time or candidates."""
    if not cpu_seconds(run) or not run["candidates"]:
        return None
    budgets = np.floor(np.asarray(seconds, dtype=float) * run["candidates"] / cpu_seconds(run))
    return budget_curve(budgets.astype(int), scores.get(run["id"], []), run["candidates"], False)


def object_summaries(runs, scores, small_budget):
    """{(object, generator): {"seeds", "small", "full", "first_fc"}}: the
    median over seeds of the best quality after small_budget candidates and
    after the full budget (the largest budget of the runs; 0 before the
    first force-closure grasp), and the Kaplan-Meier restricted mean of the
    candidates to the first force-closure grasp up to that budget, which
    keeps the runs that found none (km_restricted_mean)."""
    full = max(r["budget"] or 0 for r in runs)
    groups = defaultdict(list)
    for r in runs:
        groups[(r["object_name"], r["generator"])].append(r)
    out = {}
    for key, rs in groups.items():
        times, found = zip(*(first_fc_observation(r) for r in rs))
        out[key] = dict(seeds=len(rs),
                        small=float(np.median([best_at_budget(r, scores, small_budget) for r in rs])),
                        full=float(np.median([best_at_budget(r, scores, full) for r in rs])),
                        first_fc=km_restricted_mean(*kaplan_meier(times, found), full))
    return out


def ratio(a, b):
    """a / b for the per-object effect sizes, defined for the values the
    measures take (>= 0): 0 / 0 is 1 (neither found a grasp: no
    difference), a / 0 with a > 0 is infinite."""
    if b == 0:
        return 1.0 if a == 0 else math.inf
    return a / b


def bootstrap_median_ratio(x, y, resamples, level, seed=1):
    """(median over objects of ratio(x_o, y_o), percentile-bootstrap
    interval at `level` resampling the objects, i.e. the pairs). The
    quantiles are order statistics of the resampled medians (no
    interpolation), so infinite ratios give an infinite bound, not NaN.
    A fixed seed makes the report reproducible from the same database."""
    ratios = np.array([ratio(a, b) for a, b in zip(x, y)])
    if ratios.size == 0:
        return math.nan, math.nan, math.nan
    rng = np.random.default_rng(seed)
    picks = rng.integers(0, ratios.size, size=(resamples, ratios.size))
    medians = np.median(ratios[picks], axis=1)
    lo, hi = np.quantile(medians, [(1 - level) / 2, 1 - (1 - level) / 2], method="inverted_cdf")
    return float(np.median(ratios)), float(lo), float(hi)


def paired_wilcoxon(x, y):
    """Two-sided Wilcoxon signed-rank test of the pairs (x_o, y_o):
    {"n" pairs, "used" (non-zero differences), "statistic" (the smaller
    signed-rank sum, scipy's), "p", "plus"/"minus" (objects with x > y and
    x < y), "rank_plus"/"rank_minus" (the signed-rank sums, whose larger
    side gives the direction)}. Zero differences are dropped (Wilcoxon's
    treatment). The p value is exact without ties; with tied |differences|
    scipy's exact distribution does not apply, so the normal approximation
    with its tie correction is used (at small n it is approximate). With no
    non-zero difference there is nothing to test: p = 1."""
    from scipy import stats  # only the generator comparison needs scipy here
    d = np.asarray(x, dtype=float) - np.asarray(y, dtype=float)
    nonzero = d[d != 0]
    out = dict(n=int(d.size), used=int(nonzero.size), plus=int(np.sum(d > 0)), minus=int(np.sum(d < 0)),
               statistic=math.nan, p=1.0, rank_plus=0.0, rank_minus=0.0)
    if nonzero.size == 0:
        return out
    ranks = stats.rankdata(np.abs(nonzero))
    out["rank_plus"] = float(ranks[nonzero > 0].sum())
    out["rank_minus"] = float(ranks[nonzero < 0].sum())
    tied = np.unique(np.abs(nonzero)).size < nonzero.size
    with warnings.catch_warnings():
        # "Sample size too small for normal approximation": known, said above.
        warnings.simplefilter("ignore", UserWarning)
        result = stats.wilcoxon(nonzero, method="approx" if tied else "exact")
    out["statistic"] = float(result.statistic)
    out["p"] = float(result.pvalue)
    return out


def holm(pvalues):
    """Holm's step-down adjusted p values, in the input order: the i-th
    smallest p times (m - i + 1), made non-decreasing along that order and
    capped at 1. A test is rejected at family-wise level alpha when its
    adjusted p <= alpha."""
    p = np.asarray(pvalues, dtype=float)
    m = p.size
    order = np.argsort(p, kind="stable")
    stepped = np.minimum(1.0, np.maximum.accumulate(p[order] * (m - np.arange(m))))
    adjusted = np.empty(m)
    adjusted[order] = stepped
    return adjusted.tolist()


# Each special character and its LaTeX form. Replaced in one pass, so that the
# braces a replacement adds (\textbackslash{}) are not escaped again.
LATEX_SPECIALS = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
                  "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\^{}"}
LATEX_SPECIAL_RE = re.compile("|".join(re.escape(c) for c in LATEX_SPECIALS))


def latex_escape(text):
    return LATEX_SPECIAL_RE.sub(lambda m: LATEX_SPECIALS[m.group(0)], str(text))


def texttt(text):
    """text escaped and set in typewriter (names of tests, metrics, commits)."""
    return f"\\texttt{{{latex_escape(text)}}}"


def fmt(value, digits=3):
    """Number for a table cell: significant digits, '--' for missing."""
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "--"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if value == 0:
        return "0"
    magnitude = math.floor(math.log10(abs(value)))
    decimals = max(0, digits - 1 - magnitude)
    return f"{value:.{decimals}f}"
