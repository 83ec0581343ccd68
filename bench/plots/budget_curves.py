#!/usr/bin/python3
"""Best quality as a function of the candidate budget (experiment
`generator_compare`: the seed paper's central claim that inertia-guided
candidates reach a good grasp with few candidates).

For each run the curve is q(b) (plotlib.budget_curve) = the best ranking-metric value among the
force-closure candidates with index < b (candidates are evaluated in index
order, so this is what a planner stopped after b candidates would return).
Before the first force-closure grasp q(b) = 0, the value of "no grasp" for
the wrench-space metrics (Q1 of a non-force-closure grasp is 0); for a
lower-is-better metric that point is left out instead. Past the run's last
candidate (a finite generator exhausted, or stop_after reached) q(b) holds
its last value. The line is the mean over seeds, the band a percentile
bootstrap interval of that mean at the config's "analysis" interval_level
with its bootstrap_resamples (the script skips without them; the inertia
generator is deterministic, so its band has zero width).

Writes budget_curves.{png,pdf} and budget_curves.tsv (the numbers drawn).
"""

from collections import defaultdict

import numpy as np

import plotlib as pl


def budget_grid(max_budget):
    grid = np.unique(np.round(np.logspace(0, np.log10(max(max_budget, 1)), 40)).astype(int))
    return grid[grid >= 1]


BAND = {"interval_level": (pl.is_fraction, "in (0, 1)"), "bootstrap_resamples": (pl.is_count, "a positive integer")}


def draw(conn, exp_id, args):
    band = pl.analysis_values(conn, exp_id, BAND)
    runs = pl.comparison_runs(conn, exp_id)
    scores = pl.accepted_scores(conn, exp_id)
    max_budget = max(max(r["budget"] or 0, r["candidates"] or 0) for r in runs)
    budgets = budget_grid(max_budget)
    groups = defaultdict(list)  # (object, generator) -> list of curves over seeds
    metrics = set()
    for r in runs:
        lower = r["metric"] in pl.LOWER_IS_BETTER
        metrics.add(r["metric"])
        groups[(r["object_name"], r["generator"])].append(
            pl.budget_curve(budgets, scores.get(r["id"], []), r["candidates"], lower))
    objects, generators = pl.objects_and_generators(groups)
    fig, axes = pl.panel_grid(len(objects), 3, 4.2, 3.2, sharex=True)
    lines = ["object\tgenerator\tbudget\tseeds\tmean\tci_low\tci_high"]
    for ax, obj in zip(axes, objects):
        for gi, gen in enumerate(generators):
            curves = groups.get((obj, gen))
            if not curves:
                continue
            stats = []
            for bi, b in enumerate(budgets):
                column = [c[bi] for c in curves if np.isfinite(c[bi])]
                stats.append(pl.bootstrap_mean_ci(column, band["interval_level"], band["bootstrap_resamples"]) if column else (np.nan,) * 3)
                lines.append(f"{obj}\t{gen}\t{b}\t{len(column)}\t" + "\t".join(f"{v:.6g}" for v in stats[-1]))
            stats = np.array(stats)
            color = pl.generator_color(gen, gi)
            ax.plot(budgets, stats[:, 0], color=color, label=f"{pl.generator_label(gen)} ({len(curves)} seeds)")
            ax.fill_between(budgets, stats[:, 1], stats[:, 2], color=color, alpha=0.2, linewidth=0)
        ax.set_xscale("log")
        ax.set_title(obj, fontsize=10)
        ax.set_xlabel("candidate budget")
        ax.set_ylabel("best quality")
        ax.legend(fontsize=7)
    fig.suptitle(f"Best {', '.join(sorted(metrics))} vs candidate budget (mean over seeds, "
                 f"{100 * band['interval_level']:g}% bootstrap band)",
                 fontsize=10)
    pl.save(fig, args.out, "budget_curves", tight_layout=True)
    pl.write_tsv(args.out, "budget_curves.tsv", lines)


if __name__ == "__main__":
    pl.run_script("budget_curves", __doc__, "generator_compare", draw)
