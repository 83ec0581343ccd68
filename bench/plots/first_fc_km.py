#!/usr/bin/python3
"""Kaplan-Meier curves of the candidates to the first force-closure grasp,
per generator (experiment `generator_compare`).

A run that found a force-closure grasp observes its 1-based count; a run
that found none is censored at its candidate count (plotlib.first_fc_observation):
all that is known is that it would have needed more. The curve is the
Kaplan-Meier estimate of P(no force-closure grasp yet after t candidates),
pooled over objects and seeds, the deterministic inertia generator's seed
repeats counted once (plotlib.distinct_runs), so every object weighs alike
within a generator when the seeds are equal. Unlike a median over the runs
that found one, it does not drop the hard runs. Censoring times are marked.

Writes first_fc_km.{png,pdf} and first_fc_km.tsv (the steps drawn).
"""

from collections import defaultdict

import numpy as np

import plotlib as pl


def draw(conn, exp_id, args):
    runs = pl.distinct_runs(pl.comparison_runs(conn, exp_id))
    observations = defaultdict(list)  # generator -> [(count, found)]
    for r in runs:
        observations[r["generator"]].append(pl.first_fc_observation(r))
    generators = sorted(observations, key=pl.generator_sort_key)
    fig, ax = pl.plt.subplots(figsize=(6.5, 4.0))
    lines = ["generator\tcandidates\tsurvival\truns\tcensored"]
    for gi, gen in enumerate(generators):
        times, found = (np.array(v) for v in zip(*observations[gen]))
        event_times, survival = pl.kaplan_meier(times, found)
        end = max(times.max(), 1)
        # Steps from (1, 1): no run can have a grasp before its first candidate.
        xs = np.concatenate([[1], event_times, [end]])
        ys = np.concatenate([[1.0], survival, [survival[-1] if survival.size else 1.0]])
        color = pl.generator_color(gen, gi)
        censored = times[~found]
        median = pl.km_median(event_times, survival)
        ax.step(xs, ys, where="post", color=color,
                label=f"{pl.generator_label(gen)} ({len(times)} runs, {censored.size} censored, median "
                      f"{pl.fmt(median) if median is not None else 'not reached'})")
        if censored.size:
            # The curve's value at each censoring time: the last step at or before it.
            at = ys[np.searchsorted(xs, censored, side="right") - 1]
            ax.scatter(censored, at, marker="|", s=60, color=color)
        for t, s in zip(event_times, survival):
            lines.append(f"{gen}\t{t:g}\t{s:.6g}\t{len(times)}\t{censored.size}")
    ax.set_xscale("log")
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel("candidates evaluated")
    ax.set_ylabel("P(no force-closure grasp yet)")
    ax.set_title("Candidates to the first force-closure grasp (Kaplan-Meier; | censored)", fontsize=10)
    ax.legend(fontsize=7)
    pl.save(fig, args.out, "first_fc_km")
    pl.write_tsv(args.out, "first_fc_km.tsv", lines)


if __name__ == "__main__":
    pl.run_script("first_fc_km", __doc__, "generator_compare", draw)
