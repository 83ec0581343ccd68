#!/usr/bin/python3
"""Quality metrics compared on the same force-closure grasps (experiment
`metric_compare`): the Spearman rank-correlation matrix and the time per
evaluation.

rho_s(i, j) is computed over the grasps on which both metrics decided
(metric_values.value not NULL). Lower-is-better metrics (cm-distance,
grasp-polygon-shape) are negated first, so a positive correlation always
means "the two metrics rank grasps the same way". Time per evaluation is the
median of metric_values.seconds (single-threaded steady_clock).

Writes metric_correlation.{png,pdf}, metric_time.{png,pdf} and
metric_table.tex.
"""

import numpy as np

import plotlib as pl


def draw(conn, exp_id, args):
    values, seconds = pl.metric_values(conn, exp_id)  # lower-is-better metrics negated
    metrics = sorted(seconds)
    n = len(metrics)
    rho = np.full((n, n), np.nan)
    for i, a in enumerate(metrics):
        for j, b in enumerate(metrics):
            r = pl.spearman(pl.decided_pairs(values, a, b))
            if r is not None:
                rho[i, j] = r
    if not np.isfinite(rho).any():
        raise pl.MissingData("fewer than 3 grasps with two decided, non-constant metrics")
    labels = [m + (" (neg.)" if m in pl.LOWER_IS_BETTER else "") for m in metrics]
    fig, ax = pl.plt.subplots(figsize=(0.9 * n + 3, 0.8 * n + 2))
    image = ax.imshow(rho, vmin=-1, vmax=1, cmap="RdBu_r")
    for i in range(n):
        for j in range(n):
            if np.isfinite(rho[i, j]):
                ax.text(j, i, f"{rho[i, j]:.2f}", ha="center", va="center", fontsize=7,
                        color="white" if abs(rho[i, j]) > 0.6 else "black")
    ax.set_xticks(range(n))
    ax.set_yticks(range(n))
    ax.set_xticklabels(labels, rotation=40, ha="right", fontsize=8)
    ax.set_yticklabels(labels, fontsize=8)
    ax.set_title(f"Spearman rank correlation between metrics ({len(values)} grasps)", fontsize=9)
    fig.colorbar(image, ax=ax, fraction=0.046)
    pl.save(fig, args.out, "metric_correlation")

    medians = [float(np.median(seconds[m])) * 1e6 for m in metrics]
    fig, ax = pl.plt.subplots(figsize=(6, 0.3 * n + 1.5))
    ax.barh(range(n), medians, color="C0")
    ax.set_yticks(range(n))
    ax.set_yticklabels(metrics, fontsize=8)
    ax.set_xscale("log")
    ax.set_xlabel("median time per evaluation (microseconds, log scale)")
    ax.invert_yaxis()
    pl.save(fig, args.out, "metric_time")

    table = pl.tabular_head("lrrr", r"metric & evaluations & undecided & median $\mu$s")
    for m, med in zip(metrics, medians):
        evaluated = [d for d in values.values() if m in d]
        undecided = sum(d[m] is None for d in evaluated)
        table.append(f"{pl.latex_escape(m)} & {len(evaluated)} & {undecided} & {pl.fmt(med)} \\\\")
    pl.write_tabular(args.out, "metric_table.tex", table)


if __name__ == "__main__":
    pl.run_script("metric_correlation", __doc__, "metric_compare", draw)
