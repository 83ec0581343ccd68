"""Shared helpers for the plot and table scripts of bench/plots.

Every script reads ONLY the SQLite database written by `inertigrasp-bench`
(schema: bench/harness/schema.sql) and writes PNG + PDF figures or LaTeX
tables into an output directory. When the experiment a script needs is not in
the database (or has no usable rows), the script says so on stderr and writes
nothing: the report (paper/) then prints "not measured in this build" instead
of a figure, so an empty picture is never presented as data.

Conventions used by all scripts:
- An experiment is selected by its config name (experiments.name), the most
  recent row when several sizes were run, or the one of `--size`.
- Runs count when both the configuration and the run have status 'ok'.
- Quality values are the ranking metric's (configurations.metric); for the
  metrics whose registry direction is "lower is better" the scripts say so.
"""

import argparse
import math
import os
import sqlite3
import sys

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
       c.stop_after, c.obstacle, c.refine, c.decimate_to, c.longest_side, c.preprocessing_seconds, c.id AS config_id
FROM runs r JOIN configurations c ON c.id = r.configuration_id
WHERE c.experiment_id = ? AND c.status = 'ok' AND r.status = 'ok'
ORDER BY c.id, r.seed
"""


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


# Generators whose candidates do not depend on the seed (planner/generator.hpp):
# their runs with different seeds repeat one run.
DETERMINISTIC_GENERATORS = {"inertia"}


def distinct_runs(runs):
    """Drops the seed repeats of deterministic generators (keeps the lowest
    seed per configuration), so pooled counts do not count one run n times."""
    lowest = {}
    for r in runs:
        if r["generator"] in DETERMINISTIC_GENERATORS:
            lowest[r["config_id"]] = min(lowest.get(r["config_id"], r["seed"]), r["seed"])
    return [r for r in runs if r["generator"] not in DETERMINISTIC_GENERATORS or r["seed"] == lowest[r["config_id"]]]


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


def save(fig, out_dir, name):
    """Writes name.png and name.pdf; returns the PNG path."""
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


def run_main(script, body):
    """Runs body(); a MissingData becomes one clear stderr line and exit 0
    (absence is a normal state of a partial database, not an error)."""
    try:
        body()
    except MissingData as e:
        print(f"{script}: skipped, {e}", file=sys.stderr)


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


def latex_escape(text):
    text = str(text)
    for a, b in (("\\", r"\textbackslash{}"), ("&", r"\&"), ("%", r"\%"), ("$", r"\$"), ("#", r"\#"),
                 ("_", r"\_"), ("{", r"\{"), ("}", r"\}"), ("~", r"\textasciitilde{}"), ("^", r"\^{}")):
        text = text.replace(a, b)
    return text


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
