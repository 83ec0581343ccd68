#!/usr/bin/python3
"""Quality distributions (experiment `generator_compare`): the ranking metric's value
of every force-closure candidate, per generator, pooled over objects and
seeds (histograms), and per object and generator (violins).

Reads candidates (stage 'accepted', score) of the runs with the largest
budget of each configuration family (plotlib.largest_budget_runs), the
deterministic inertia generator counted once, not once per seed. Writes quality_histogram.{png,pdf}, quality_histogram_objects.{png,pdf}
(one panel per object) and quality_violins.{png,pdf}.
"""

from collections import defaultdict

import numpy as np

import plotlib as pl


def load(conn, exp_id):
    runs = pl.distinct_runs(pl.comparison_runs(conn, exp_id))
    scores = pl.accepted_scores(conn, exp_id)
    by_gen = defaultdict(list)
    by_obj_gen = defaultdict(list)
    metrics = set()
    for r in runs:
        values = [s for _, s in scores.get(r["id"], [])]
        by_gen[r["generator"]] += values
        by_obj_gen[(r["object_name"], r["generator"])] += values
        if values:
            metrics.add(r["metric"])
    if not metrics:
        raise pl.MissingData("no accepted candidates with a score")
    by_gen = {g: v for g, v in by_gen.items() if v}
    by_obj_gen = {k: v for k, v in by_obj_gen.items() if v}
    return by_gen, by_obj_gen, sorted(metrics)


def metric_axis_label(metrics):
    name = ", ".join(metrics)
    lower = [m for m in metrics if m in pl.LOWER_IS_BETTER]
    return f"quality ({name}{'; lower is better' if lower else ''})"


def histogram(by_gen, metrics, out):
    fig, ax = pl.plt.subplots(figsize=(6, 3.6))
    all_values = np.concatenate([np.asarray(v) for v in by_gen.values()])
    bins = np.linspace(all_values.min(), all_values.max(), 31) if all_values.max() > all_values.min() else 10
    for i, gen in enumerate(sorted(by_gen, key=pl.generator_sort_key)):
        values = by_gen[gen]
        ax.hist(values, bins=bins, density=True, histtype="step", linewidth=1.6, color=pl.generator_color(gen, i),
                label=f"{pl.generator_label(gen)} (n={len(values)})")
    ax.set_xlabel(metric_axis_label(metrics))
    ax.set_ylabel("density")
    ax.set_title("Quality of the force-closure candidates, all objects and seeds")
    ax.legend(fontsize=8)
    return pl.save(fig, out, "quality_histogram")


def violins(by_obj_gen, metrics, out):
    objects, generators = pl.objects_and_generators(by_obj_gen)
    fig, ax = pl.grouped_figure(len(objects), len(generators))
    width = 0.8 / len(generators)
    for gi, gen in enumerate(generators):
        positions, data = [], []
        for oi, obj in enumerate(objects):
            values = by_obj_gen.get((obj, gen))
            if values:
                positions.append(pl.group_offset(oi, gi, len(generators), width))
                data.append(values)
        if not data:
            continue
        # A violin needs two distinct values; single values are drawn as points.
        spread = [(p, d) for p, d in zip(positions, data) if len(set(d)) > 1]
        if spread:
            parts = ax.violinplot([d for _, d in spread], positions=[p for p, _ in spread], widths=width * 0.9,
                                  showmedians=True)
            for body in parts["bodies"]:
                body.set_facecolor(pl.generator_color(gen, gi))
                body.set_alpha(0.5)
            for key in ("cmedians", "cmins", "cmaxes", "cbars"):
                if key in parts:
                    parts[key].set_color(pl.generator_color(gen, gi))
        ax.scatter([p for p, d in zip(positions, data) for _ in d], [v for d in data for v in d], s=3,
                   color=pl.generator_color(gen, gi), alpha=0.3, label=pl.generator_label(gen))
    ax.set_xticks(range(len(objects)))
    ax.set_xticklabels(objects, rotation=30, ha="right")
    ax.set_ylabel(metric_axis_label(metrics))
    ax.set_title("Quality of force-closure candidates per object and generator")
    ax.legend(fontsize=8, markerscale=4)
    return pl.save(fig, out, "quality_violins")


def histograms_per_object(by_obj_gen, metrics, out):
    objects, generators = pl.objects_and_generators(by_obj_gen)
    fig, axes = pl.panel_grid(len(objects), 4, 3.4, 2.5)
    for ax, obj in zip(axes, objects):
        values = np.concatenate([np.asarray(by_obj_gen.get((obj, g), []), dtype=float) for g in generators])
        bins = np.linspace(values.min(), values.max(), 21) if values.max() > values.min() else 5
        for gi, gen in enumerate(generators):
            v = by_obj_gen.get((obj, gen))
            if v:
                ax.hist(v, bins=bins, density=True, histtype="step", linewidth=1.3, color=pl.generator_color(gen, gi),
                        label=f"{pl.generator_label(gen)} ({len(v)})")
        ax.set_title(obj, fontsize=9)
        ax.tick_params(labelsize=7)
        ax.legend(fontsize=6)
    fig.suptitle(f"Quality of the force-closure candidates per object ({metric_axis_label(metrics)}; density)",
                 fontsize=10)
    return pl.save(fig, out, "quality_histogram_objects", tight_layout=True)


def draw(conn, exp_id, args):
    by_gen, by_obj_gen, metrics = load(conn, exp_id)
    histogram(by_gen, metrics, args.out)
    violins(by_obj_gen, metrics, args.out)
    histograms_per_object(by_obj_gen, metrics, args.out)


if __name__ == "__main__":
    pl.run_script("quality_distributions", __doc__, "generator_compare", draw)
