#!/usr/bin/python3
"""Force-closure tests compared on the same candidates (experiment
`closure_compare`): the agreement matrix as a heat map and a decisions-per-second
table.

Agreement(i, j) = the fraction of candidates, among those both tests
decided, on which tests i and j give the same answer; the diagonal holds the
fraction of candidates test i decided at all (1 - undecided). Decisions/s =
evaluations / the sum of their measured seconds (closure_decisions.seconds,
single-threaded steady_clock per evaluation, including undecided ones).

Writes closure_agreement.{png,pdf} and closure_table.tex (a LaTeX tabular).
"""

import numpy as np

import plotlib as pl


def draw(conn, exp_id, args):
    decisions, seconds = pl.closure_decisions(conn, exp_id)  # (run, idx) -> test -> decision
    tests = sorted(seconds)
    n = len(tests)
    agreement = np.full((n, n), np.nan)
    counts = np.zeros((n, n), dtype=int)
    for i, a in enumerate(tests):
        for j, b in enumerate(tests):
            both = pl.decided_pairs(decisions, a, b)
            if i == j:
                evaluated = [d for d in decisions.values() if a in d]
                agreement[i, j] = len(both) / len(evaluated) if evaluated else np.nan
                counts[i, j] = len(evaluated)
            elif both:
                agreement[i, j] = sum(x == y for x, y in both) / len(both)
                counts[i, j] = len(both)
    fig, ax = pl.plt.subplots(figsize=(1.1 * n + 2.5, 1.0 * n + 1.5))
    # The colour scale is for agreement only; the diagonal (fraction
    # decided) is drawn in grey so it does not read as agreement.
    off_diagonal = agreement.copy()
    np.fill_diagonal(off_diagonal, np.nan)
    finite = off_diagonal[np.isfinite(off_diagonal)]
    low = min(0.9, float(finite.min())) if finite.size else 0.9
    image = ax.imshow(np.ma.masked_invalid(off_diagonal), vmin=low, vmax=1.0, cmap="viridis")
    ax.imshow(np.ma.masked_where(~np.eye(n, dtype=bool), np.ones((n, n))), cmap="Greys", vmin=0, vmax=4)
    for i in range(n):
        for j in range(n):
            if not np.isfinite(agreement[i, j]):
                ax.text(j, i, "never both\ndecided", ha="center", va="center", fontsize=6, color="0.4")
            elif i == j:
                ax.text(j, i, f"decided\n{agreement[i, j]:.3f}\n(n={counts[i, j]})", ha="center", va="center",
                        fontsize=6.5, color="black")
            else:
                shade = (agreement[i, j] - low) / (1.0 - low) if low < 1.0 else 1.0
                ax.text(j, i, f"{agreement[i, j]:.3f}\n(n={counts[i, j]})", ha="center", va="center",
                        fontsize=7, color="white" if shade < 0.6 else "black")
    ax.set_xticks(range(n))
    ax.set_yticks(range(n))
    ax.set_xticklabels(tests, rotation=35, ha="right")
    ax.set_yticklabels(tests)
    ax.set_title(f"Force-closure tests: agreement on {len(decisions)} candidates\n"
                 "(diagonal, grey: fraction of candidates the test decided)", fontsize=9)
    fig.colorbar(image, ax=ax, fraction=0.046)
    pl.save(fig, args.out, "closure_agreement")

    table = pl.tabular_head("lrrrrr", r"test & evaluations & force closure & not decided & median $\mu$s & decisions/s")
    for t in tests:
        values = [d[t] for d in decisions.values() if t in d]
        decided = [v for v in values if v is not None]
        total_seconds = float(np.sum(seconds[t]))
        rate = len(values) / total_seconds if total_seconds > 0 else float("nan")
        table.append(f"{pl.latex_escape(t)} & {len(values)} & {sum(decided)} & {len(values) - len(decided)} & "
                     f"{pl.fmt(1e6 * float(np.median(seconds[t])))} & {pl.fmt(rate)} \\\\")
    pl.write_tabular(args.out, "closure_table.tex", table)


if __name__ == "__main__":
    pl.run_script("closure_agreement", __doc__, "closure_compare", draw)
