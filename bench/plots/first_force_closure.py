#!/usr/bin/python3
"""Candidates to the first force-closure grasp, per generator and object
(experiment `generator_compare`).

The count is runs.first_force_closure_candidate + 1 (the index is 0-based:
the first candidate being force closure counts 1). A run that found none
within its budget is censored: it is drawn as an open triangle at its
candidate count, labelled "none found", and left out of the medians.

Writes first_force_closure.{png,pdf} and first_force_closure.tsv.
"""

from collections import defaultdict

import numpy as np

import plotlib as pl


def draw(conn, exp_id, args):
    runs = pl.comparison_runs(conn, exp_id)
    found = defaultdict(list)
    censored = defaultdict(list)
    for r in runs:
        key = (r["object_name"], r["generator"])
        if r["first_force_closure_candidate"] is None:
            censored[key].append(r["candidates"] or r["budget"])
        else:
            found[key] += pl.first_fc_counts([r])
    objects, generators = pl.objects_and_generators(set(found) | set(censored))
    fig, ax = pl.grouped_figure(len(objects), len(generators))
    width = 0.8 / len(generators)
    rng = np.random.default_rng(3)  # jitter only
    lines = ["object\tgenerator\truns\tfound\tmedian\tmean\tmin\tmax"]
    for gi, gen in enumerate(generators):
        color = pl.generator_color(gen, gi)
        labelled = False
        for oi, obj in enumerate(objects):
            pos = pl.group_offset(oi, gi, len(generators), width)
            values = found.get((obj, gen), [])
            lost = censored.get((obj, gen), [])
            if values:
                ax.boxplot([values], positions=[pos], widths=width * 0.7, showfliers=False,
                           medianprops={"color": color}, boxprops={"color": color},
                           whiskerprops={"color": color}, capprops={"color": color})
                ax.scatter(pos + rng.uniform(-0.15, 0.15, len(values)) * width, values, s=8, color=color,
                           alpha=0.6, label=None if labelled else pl.generator_label(gen))
                labelled = True
            if lost:
                ax.scatter([pos] * len(lost), lost, marker="^", facecolors="none", edgecolors=color, s=30,
                           label=None if labelled else pl.generator_label(gen))
                labelled = True
            if values or lost:
                lines.append(f"{obj}\t{gen}\t{len(values) + len(lost)}\t{len(values)}\t"
                             + ("\t".join(f"{v:g}" for v in (np.median(values), np.mean(values), min(values),
                                                              max(values))) if values else "\t".join(["nan"] * 4)))
    if any(censored.values()):
        ax.scatter([], [], marker="^", facecolors="none", edgecolors="k", label="none found (at budget)")
    ax.set_yscale("log")
    ax.set_xticks(range(len(objects)))
    ax.set_xticklabels(objects, rotation=30, ha="right")
    ax.set_ylabel("candidates to the first force-closure grasp")
    ax.set_title("Candidates to the first force-closure grasp (one point per seed)")
    ax.legend(fontsize=8)
    pl.save(fig, args.out, "first_force_closure")
    pl.write_tsv(args.out, "first_force_closure.tsv", lines)


if __name__ == "__main__":
    pl.run_script("first_force_closure", __doc__, "generator_compare", draw)
