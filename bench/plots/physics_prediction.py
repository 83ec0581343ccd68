#!/usr/bin/python3
"""Which quality measure predicts simulated success (experiment
`physics_prediction`; the computation and its conventions are in
prediction.py): ROC AUC of every predictor per object against the MuJoCo
outcome, and how often each generator's force-closure grasps hold.

Writes physics_auc.{png,pdf} (per predictor: the mean AUC over objects
with its 95 % bootstrap interval, and each object's AUC as a dot),
physics_hold.{png,pdf} (per object and generator: the fraction of
force-closure grasps that held), physics_auc_table.tex and
physics_auc.tsv (predictor, objects, mean, interval, whether it was
evaluated on a subset of the trials: marked, not ranked; prediction.py).
"""

import numpy as np

import plotlib as pl
import prediction as pr


def draw_auc(per_object, stats, subset, out):
    names = list(stats)
    fig, ax = pl.plt.subplots(figsize=(7, 0.32 * len(names) + 1.6))
    for y, name in enumerate(names):
        mean, lo, hi, _ = stats[name]
        ax.plot([lo, hi], [y, y], color="C0", lw=2)
        ax.plot(mean, y, "o", color="C0")
        dots = list(per_object[name].values())
        ax.plot(dots, np.full(len(dots), y + 0.22), ".", color="0.55", ms=4)
    ax.axvline(0.5, color="0.3", lw=0.8, ls="--")
    ax.set_yticks(range(len(names)))
    ax.set_yticklabels([n + (" (neg.)" if n in pl.LOWER_IS_BETTER else "") + (" (subset)" if n in subset else "")
                        for n in names], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlim(0, 1)
    ax.set_xlabel("ROC AUC against simulated success (0.5: chance)")
    ax.set_title("mean over objects, bootstrap interval over objects; grey: one object", fontsize=9)
    pl.save(fig, out, "physics_auc")


def draw_hold(rates, out):
    objects, generators = pl.objects_and_generators(rates)
    fig, ax = pl.grouped_figure(len(objects), len(generators))
    width = 0.8 / len(generators)
    for gi, gen in enumerate(generators):
        xs = [pl.group_offset(oi, gi, len(generators), width) for oi, o in enumerate(objects) if (o, gen) in rates]
        ys = [rates[(o, gen)][0] for o in objects if (o, gen) in rates]
        ax.bar(xs, ys, width, color=pl.generator_color(gen, gi), label=pl.generator_label(gen))
    ax.set_xticks(range(len(objects)))
    ax.set_xticklabels(objects, rotation=40, ha="right", fontsize=8)
    ax.set_ylim(0, 1)
    ax.set_ylabel("force-closure grasps that held")
    ax.legend(fontsize=8)
    pl.save(fig, out, "physics_hold")


def draw(conn, exp_id, args):
    rows = pr.trials(conn, exp_id)
    settings = pr.analysis(conn, exp_id)
    per_object = pr.auc_per_object(rows)
    stats = pr.summary(per_object, int(settings["bootstrap_resamples"]), settings["interval_level"])
    pl.require(stats, "object whose trials include a grasp that held and one that did not")
    subset = pr.subset_predictors(rows)
    draw_auc(per_object, stats, subset, args.out)
    rates = pr.hold_rates(rows)
    if rates:
        draw_hold(rates, args.out)
    table = pl.tabular_head("lrrr", r"predictor & objects & mean AUC & interval")
    tsv = ["predictor\tobjects\tmean_auc\tlow\thigh\tsubset"]
    for name, (mean, lo, hi, n) in stats.items():
        mark = r"$^\ast$" if name in subset else ""
        table.append(f"{pl.texttt(name)}{mark} & {n} & {pl.fmt(mean, 2)} & [{pl.fmt(lo, 2)}, {pl.fmt(hi, 2)}] \\\\")
        tsv.append(f"{name}\t{n}\t{mean:.6g}\t{lo:.6g}\t{hi:.6g}\t{int(name in subset)}")
    pl.write_tabular(args.out, "physics_auc_table.tex", table)
    pl.write_tsv(args.out, "physics_auc.tsv", tsv)


if __name__ == "__main__":
    pl.run_script("physics_prediction", __doc__, pr.EXPERIMENT, draw)
