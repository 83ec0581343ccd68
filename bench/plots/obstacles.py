#!/usr/bin/python3
"""Obstacles near the centre-of-mass grasp (issue 6, experiment 6; the seed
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


def main():
    args = pl.parse_args(__doc__, "obstacles")

    def body():
        conn = pl.connect(args.db)
        exp_id = pl.experiment_id(conn, args.experiment, args.size)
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
        panels = [("force_closure_grasps", "force-closure grasps per run", False),
                  ("best_quality", "best quality", False),
                  ("first", "candidates to the first FC grasp", True)]
        fig, axes = pl.plt.subplots(len(generators), len(panels), figsize=(4.3 * len(panels), 3.1 * len(generators)),
                                    squeeze=False)
        width = 0.8 / len(labels)
        lines = ["generator\tobject\tobstacle\truns\tsucceeded\tmean_fc_grasps\tmean_best_quality\tmean_first_fc"]
        for gi, gen in enumerate(generators):
            for pi, (key, title, log) in enumerate(panels):
                ax = axes[gi][pi]
                for li, label in enumerate(labels):
                    xs, ys = [], []
                    for oi, obj in enumerate(objects):
                        rs = groups.get((gen, obj, label))
                        if not rs:
                            continue
                        if key == "first":
                            values = [r["first_force_closure_candidate"] + 1 for r in rs
                                      if r["first_force_closure_candidate"] is not None]
                        elif key == "best_quality":
                            values = [r["best_quality"] for r in rs if r["best_quality"] is not None]
                        else:
                            values = [r["force_closure_grasps"] or 0 for r in rs]
                        if values:
                            xs.append(oi + (li - (len(labels) - 1) / 2) * width)
                            ys.append(float(np.mean(values)))
                    ax.bar(xs, ys, width=width * 0.9, color="0.55" if label == FREE else f"C{li}",
                           label=label if pi == 0 else None)
                if log:
                    ax.set_yscale("log")
                ax.set_xticks(range(len(objects)))
                ax.set_xticklabels(objects, rotation=30, ha="right", fontsize=7)
                ax.set_title(f"{pl.generator_label(gen)}: {title}", fontsize=9)
            axes[gi][0].legend(fontsize=7)
        fig.tight_layout()
        pl.save(fig, args.out, "obstacles")

        for (gen, obj, label), rs in sorted(groups.items()):
            ok = [r for r in rs if (r["force_closure_grasps"] or 0) > 0]
            q = [r["best_quality"] for r in ok if r["best_quality"] is not None]
            first = [r["first_force_closure_candidate"] + 1 for r in ok if r["first_force_closure_candidate"] is not None]
            lines.append(f"{gen}\t{obj}\t{label}\t{len(rs)}\t{len(ok)}\t"
                         f"{np.mean([r['force_closure_grasps'] or 0 for r in rs]):.6g}\t"
                         f"{np.mean(q) if q else float('nan'):.6g}\t{np.mean(first) if first else float('nan'):.6g}")
        pl.write_text(args.out, "obstacles.tsv", "\n".join(lines) + "\n")

        table = [r"\begin{tabular}{llrrrrr}", r"\toprule",
                 r"obstacle & generator & runs & with FC (\%) & FC grasps & best quality & first FC \\",
                 r"\midrule"]
        for label in labels:
            for gen in generators:
                rs = [r for (g, _, l), group in groups.items() if g == gen and l == label for r in group]
                if not rs:
                    continue
                ok = [r for r in rs if (r["force_closure_grasps"] or 0) > 0]
                q = [r["best_quality"] for r in ok if r["best_quality"] is not None]
                first = [r["first_force_closure_candidate"] + 1 for r in ok
                         if r["first_force_closure_candidate"] is not None]
                table.append(f"{pl.latex_escape(label)} & {pl.latex_escape(pl.generator_label(gen))} & {len(rs)} & "
                             f"{pl.fmt(100.0 * len(ok) / len(rs))} & "
                             f"{pl.fmt(float(np.mean([r['force_closure_grasps'] or 0 for r in rs])))} & "
                             f"{pl.fmt(float(np.mean(q)) if q else None)} & "
                             f"{pl.fmt(float(np.median(first)) if first else None)} \\\\")
        table += [r"\bottomrule", r"\end{tabular}", ""]
        pl.write_text(args.out, "obstacles_table.tex", "\n".join(table))

    pl.run_main("obstacles", body)


if __name__ == "__main__":
    main()
