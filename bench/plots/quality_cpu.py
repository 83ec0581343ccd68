#!/usr/bin/python3
"""Best quality against CPU time per generator (experiment
`generator_compare`): what a planner stopped after s CPU seconds would
return.

The database stores each run's CPU time (runs.cpu_seconds, the process CPU
time of plan() without setup, all threads; the harness plans on one thread
by default, runs.threads), which other jobs on a shared machine do not
inflate as they do the wall clock, but no time per candidate. So each run's
CPU time is spread evenly over its candidates: after s seconds it has
evaluated floor(s * candidates / cpu_seconds) of them
(plotlib.best_at_seconds); runs without a recorded CPU time are left out.
This is an approximation, exact only if every candidate of a run costs
the same; candidates rejected early (generation failure, collision) are
cheaper than those that reach the quality metric.

Per object, the median over seeds; the line is the median over objects and
the band their interquartile range. Writes quality_cpu.{png,pdf} and
quality_cpu.tsv.
"""

from collections import defaultdict

import numpy as np

import plotlib as pl


def seconds_grid(runs):
    """Log-spaced CPU seconds from the cheapest candidate to the longest run."""
    timed = [r for r in runs if pl.cpu_seconds(r) and r["candidates"]]
    if not timed:
        raise pl.MissingData("no run with a CPU time and candidates")
    lo = min(pl.cpu_seconds(r) / r["candidates"] for r in timed)
    hi = max(pl.cpu_seconds(r) for r in timed)
    return np.logspace(np.log10(lo), np.log10(max(hi, lo * 10)), 50)


def draw(conn, exp_id, args):
    runs = pl.comparison_runs(conn, exp_id)
    scores = pl.accepted_scores(conn, exp_id)
    grid = seconds_grid(runs)
    curves = defaultdict(list)  # (object, generator) -> curves over seeds
    for r in runs:
        q = pl.best_at_seconds(r, scores, grid)
        if q is not None:
            curves[(r["object_name"], r["generator"])].append(q)
    objects, generators = pl.objects_and_generators(curves)
    fig, ax = pl.plt.subplots(figsize=(6.5, 4.0))
    lines = ["generator\tcpu_seconds\tobjects\tmedian\tq25\tq75"]
    for gi, gen in enumerate(generators):
        per_object = np.array([np.median(curves[(o, gen)], axis=0) for o in objects if (o, gen) in curves])
        q25, median, q75 = np.percentile(per_object, [25, 50, 75], axis=0)
        color = pl.generator_color(gen, gi)
        ax.plot(grid, median, color=color, label=f"{pl.generator_label(gen)} ({len(per_object)} objects)")
        ax.fill_between(grid, q25, q75, color=color, alpha=0.2, linewidth=0)
        for s, m, a, b in zip(grid, median, q25, q75):
            lines.append(f"{gen}\t{s:.6g}\t{len(per_object)}\t{m:.6g}\t{a:.6g}\t{b:.6g}")
    ax.set_xscale("log")
    ax.set_xlabel("CPU seconds of plan() (run's CPU time spread evenly over its candidates)")
    ax.set_ylabel("best quality")
    ax.set_title("Best quality vs CPU time (median over objects, IQR band)", fontsize=10)
    ax.legend(fontsize=7)
    pl.save(fig, args.out, "quality_cpu")
    pl.write_tsv(args.out, "quality_cpu.tsv", lines)


if __name__ == "__main__":
    pl.run_script("quality_cpu", __doc__, "generator_compare", draw)
