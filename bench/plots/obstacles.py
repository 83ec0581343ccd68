#!/usr/bin/python3
"""Obstacles near the centre-of-mass grasp (experiment `obstacles`; the seed
paper's Figs. 3-4): how the force-closure grasps found, the best quality and
the candidates to the first force-closure grasp change with each obstacle
setting, per object and generator.

Configurations whose `obstacle` is NULL, empty or "none" are the free
baseline ("no obstacle"); every other obstacle name is its own group. A run
succeeds when it found at least one force-closure grasp. Values are means
over seeds.

Writes obstacles.{png,pdf}, obstacles_table.tex (per obstacle setting and
generator, pooled over objects) and obstacles.tsv.
"""

import sys
from collections import defaultdict

import numpy as np

import plotlib as pl

FREE = "no obstacle"


def label_of(run):
    return run["obstacle"] if pl.has_obstacle(run["obstacle"]) else FREE


def draw(conn, exp_id, args):
    runs = pl.require(pl.ok_runs(conn, exp_id), "finished runs")
    groups = defaultdict(list)  # (generator, object, obstacle) -> runs
    for r in runs:
        groups[(r["generator"], r["object_name"], label_of(r))].append(r)
    generators = sorted({g for g, _, _ in groups}, key=pl.generator_sort_key)
    objects = sorted({o for _, o, _ in groups})
    labels = sorted({l for _, _, l in groups}, key=lambda l: (l != FREE, l))
    if len(labels) < 2:
        print("obstacles: only one obstacle setting in the experiment; nothing to compare against",
              file=sys.stderr)
    panels = [(pl.fc_grasp_counts, "force-closure grasps per run", False),
              (pl.best_qualities, "best quality", False),
              (pl.first_fc_counts, "candidates to the first FC grasp", True)]
    fig, axes = pl.plt.subplots(len(generators), len(panels), figsize=(4.3 * len(panels), 3.1 * len(generators)),
                                squeeze=False)
    width = 0.8 / len(labels)
    lines = ["generator\tobject\tobstacle\truns\tsucceeded\tmean_fc_grasps\tmean_best_quality\tmean_first_fc"]
    for gi, gen in enumerate(generators):
        for pi, (per_run, title, log) in enumerate(panels):
            ax = axes[gi][pi]
            for li, label in enumerate(labels):
                xs, ys = [], []
                for oi, obj in enumerate(objects):
                    rs = groups.get((gen, obj, label))
                    if not rs:
                        continue
                    values = per_run(rs)
                    if values:
                        xs.append(pl.group_offset(oi, li, len(labels), width))
                        ys.append(float(np.mean(values)))
                ax.bar(xs, ys, width=width * 0.9, color="0.55" if label == FREE else f"C{li}",
                       label=label if pi == 0 else None)
            if log:
                ax.set_yscale("log")
            ax.set_xticks(range(len(objects)))
            ax.set_xticklabels(objects, rotation=30, ha="right", fontsize=7)
            ax.set_title(f"{pl.generator_label(gen)}: {title}", fontsize=9)
        axes[gi][0].legend(fontsize=7)
    pl.save(fig, args.out, "obstacles", tight_layout=True)

    for (gen, obj, label), rs in sorted(groups.items()):
        ok, q, first = pl.success_summary(rs)
        lines.append(f"{gen}\t{obj}\t{label}\t{len(rs)}\t{len(ok)}\t"
                     f"{np.mean(pl.fc_grasp_counts(rs)):.6g}\t"
                     f"{np.mean(q) if q else float('nan'):.6g}\t{np.mean(first) if first else float('nan'):.6g}")
    pl.write_tsv(args.out, "obstacles.tsv", lines)

    table = pl.tabular_head("llrrrrr", r"obstacle & generator & runs & with FC (\%) & FC grasps & best quality & "
                                       "first FC")
    for label in labels:
        for gen in generators:
            rs = [r for (g, _, l), group in groups.items() if g == gen and l == label for r in group]
            if not rs:
                continue
            ok, q, first = pl.success_summary(rs)
            table.append(f"{pl.latex_escape(label)} & {pl.latex_escape(pl.generator_label(gen))} & {len(rs)} & "
                         f"{pl.fmt(100.0 * len(ok) / len(rs))} & "
                         f"{pl.fmt(float(np.mean(pl.fc_grasp_counts(rs))))} & "
                         f"{pl.fmt(float(np.mean(q)) if q else None)} & "
                         f"{pl.fmt(float(np.median(first)) if first else None)} \\\\")
    pl.write_tabular(args.out, "obstacles_table.tex", table)


if __name__ == "__main__":
    pl.run_script("obstacles", __doc__, "obstacles", draw)
