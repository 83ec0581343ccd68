#!/usr/bin/python3
"""NLopt refinement (experiment `refinement`): quality before and after, and
its cost.

Each row of `refinements` is one planned grasp refined by one method; the
left panel puts quality_after against quality_before (points on the diagonal
were not improved: refinement never returns a worse grasp), the right panel
the objective evaluations and seconds each refinement took.

Writes refinement.{png,pdf} and refinement_table.tex.
"""

from collections import defaultdict

import numpy as np

import plotlib as pl


def draw(conn, exp_id, args):
    rows = pl.require(conn.execute(
        """SELECT f.method, f.quality_before, f.quality_after, f.evaluations, f.seconds, c.object_name
           FROM refinements f JOIN runs r ON r.id = f.run_id JOIN configurations c ON c.id = r.configuration_id
           WHERE c.experiment_id = ? AND c.status = 'ok' AND r.status = 'ok'
             AND f.quality_before IS NOT NULL AND f.quality_after IS NOT NULL""", (exp_id,)).fetchall(),
        "refinements with qualities before and after")
    by_method = defaultdict(list)
    for r in rows:
        by_method[r["method"]].append(r)
    fig, (ax1, ax2) = pl.plt.subplots(1, 2, figsize=(10, 4))
    table = pl.tabular_head("lrrrrrr", "method & grasps & improved & mean before & mean after & evaluations & seconds")
    for i, (method, rs) in enumerate(sorted(by_method.items())):
        before = np.array([r["quality_before"] for r in rs])
        after = np.array([r["quality_after"] for r in rs])
        ax1.scatter(before, after, s=14, color=f"C{i}", label=f"{method} (n={len(rs)})")
        evals = [r["evaluations"] or 0 for r in rs]
        secs = [r["seconds"] or 0.0 for r in rs]
        ax2.scatter(evals, secs, s=14, color=f"C{i}", label=method)
        improved = int(np.sum(pl.refinement_improved(before, after)))
        table.append(f"{pl.latex_escape(method)} & {len(rs)} & {improved} & {pl.fmt(float(before.mean()))} & "
                     f"{pl.fmt(float(after.mean()))} & {pl.fmt(float(np.mean(evals)))} & "
                     f"{pl.fmt(float(np.mean(secs)))} \\\\")
    all_q = [r["quality_before"] for r in rows] + [r["quality_after"] for r in rows]
    lo, hi = min(all_q), max(all_q)
    ax1.plot([lo, hi], [lo, hi], color="0.5", linewidth=0.8, label="no change")
    ax1.set_xlabel("quality before refinement")
    ax1.set_ylabel("quality after refinement")
    ax1.set_title("Quality before and after", fontsize=10)
    ax1.legend(fontsize=7)
    ax2.set_xlabel("objective evaluations")
    ax2.set_ylabel("seconds per refined grasp")
    ax2.set_title("Cost of refinement", fontsize=10)
    ax2.legend(fontsize=7)
    pl.save(fig, args.out, "refinement", tight_layout=True)
    pl.write_tabular(args.out, "refinement_table.tex", table)


if __name__ == "__main__":
    pl.run_script("refinement", __doc__, "refinement", draw)
