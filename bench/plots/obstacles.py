#!/usr/bin/python3
"""Obstacles near the centre-of-mass grasp (issue 6, experiment 6; the seed
paper's Figs. 3-4): success rate and best quality with and without the
obstacle, per object.

A run succeeds when it found at least one force-closure grasp
(runs.force_closure_grasps > 0). Configurations whose `obstacle` is NULL,
empty or "none" are the free baseline; every other obstacle value is its own
group. Best quality = runs.best_quality over the successful runs (mean and
min-max bar).

Writes obstacles.{png,pdf} and obstacles.tsv.
"""

import sys
from collections import defaultdict

import numpy as np

import plotlib as pl


def main():
    args = pl.parse_args(__doc__, "obstacles")

    def body():
        conn = pl.connect(args.db)
        exp_id = pl.experiment_id(conn, args.experiment, args.size)
        runs = pl.require(pl.ok_runs(conn, exp_id), "finished runs")
        groups = defaultdict(list)  # (object, obstacle label) -> runs
        for r in runs:
            label = r["obstacle"] if pl.has_obstacle(r["obstacle"]) else "no obstacle"
            groups[(r["object_name"], label)].append(r)
        objects = sorted({o for o, _ in groups})
        labels = sorted({l for _, l in groups}, key=lambda l: (l != "no obstacle", l))
        if len(labels) < 2:
            print("obstacles: only one obstacle setting in the experiment; nothing to compare against",
                  file=sys.stderr)
        width = 0.8 / len(labels)
        fig, (ax1, ax2) = pl.plt.subplots(1, 2, figsize=(10, 3.6))
        lines = ["object\tobstacle\truns\tsucceeded\tmean_best_quality\tmean_fc_grasps\tmean_first_fc"]
        for li, label in enumerate(labels):
            xs, rates, means, lows, highs = [], [], [], [], []
            for oi, obj in enumerate(objects):
                rs = groups.get((obj, label))
                if not rs:
                    continue
                ok = [r for r in rs if (r["force_closure_grasps"] or 0) > 0]
                q = [r["best_quality"] for r in ok if r["best_quality"] is not None]
                x = oi + (li - (len(labels) - 1) / 2) * width
                xs.append(x)
                rates.append(len(ok) / len(rs))
                means.append(np.mean(q) if q else np.nan)
                lows.append(np.mean(q) - min(q) if q else 0)
                highs.append(max(q) - np.mean(q) if q else 0)
                first = [r["first_force_closure_candidate"] + 1 for r in ok
                         if r["first_force_closure_candidate"] is not None]
                lines.append(f"{obj}\t{label}\t{len(rs)}\t{len(ok)}\t{np.mean(q) if q else float('nan'):.6g}\t"
                             f"{np.mean([r['force_closure_grasps'] or 0 for r in rs]):.6g}\t"
                             f"{np.mean(first) if first else float('nan'):.6g}")
            color = "0.5" if label == "no obstacle" else f"C{li}"
            ax1.bar(xs, rates, width=width * 0.9, color=color, label=label)
            ax2.bar(xs, means, width=width * 0.9, color=color, yerr=[lows, highs], capsize=3, label=label)
        for ax in (ax1, ax2):
            ax.set_xticks(range(len(objects)))
            ax.set_xticklabels(objects, rotation=20)
            ax.legend(fontsize=7)
        ax1.set_ylim(0, 1.05)
        ax1.set_ylabel("runs with a force-closure grasp")
        ax1.set_title("Success rate", fontsize=10)
        ax2.set_ylabel("best quality (successful runs)")
        ax2.set_title("Best quality (mean, min-max)", fontsize=10)
        fig.tight_layout()
        pl.save(fig, args.out, "obstacles")
        pl.write_text(args.out, "obstacles.tsv", "\n".join(lines) + "\n")

    pl.run_main("obstacles", body)


if __name__ == "__main__":
    main()
