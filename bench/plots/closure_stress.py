#!/usr/bin/python3
"""The closure stress set against the exact referee (experiment
`closure_stress`; the computation is stress.py): per grasp family and
test, the grasps decided by both, the disagreements, their rate with a
one-sided Clopper-Pearson upper bound at the level stress.UPPER_LEVEL, the
largest |t*| of the referee (its LP margin) on a disagreement, and contradictions of an answer
fixed by construction.

Writes closure_stress_table.tex and closure_stress.tsv.
"""

import plotlib as pl
import stress as st


def draw(conn, exp_id, args):
    by_grasp, known = st.decisions(conn, exp_id)
    cells = st.agreement(by_grasp, known)
    table = pl.tabular_head("llrrrrrl", rf"family & test & decided & disagree & rate & "
                                        rf"{100.0 * st.UPPER_LEVEL:g}\,\% upper & "
                                        r"max $|t^\ast|$ & known wrong")
    tsv = ["family\ttest\tdecided\tdisagree\trate\tupper\tworst_margin\tknown\tcontradicted\tundecided"]
    family = None
    for (fam, test), c in cells.items():
        if family is not None and fam != family:
            table.append(r"\midrule")
        family = fam
        referee = test == st.REFEREE
        table.append(f"{pl.latex_escape(fam)} & {pl.texttt(test)} & "
                     f"{'referee' if referee else c['decided']} & {'' if referee else c['disagree']} & "
                     f"{'' if referee else pl.fmt(c['rate'], 2)} & {'' if referee else pl.fmt(c['upper'], 2)} & "
                     f"{'' if referee or not c['disagree'] else pl.fmt(c['worst_margin'], 2)} & "
                     f"{c['contradicted']} of {c['known']} \\\\" if c["known"] else
                     f"{pl.latex_escape(fam)} & {pl.texttt(test)} & "
                     f"{'referee' if referee else c['decided']} & {'' if referee else c['disagree']} & "
                     f"{'' if referee else pl.fmt(c['rate'], 2)} & {'' if referee else pl.fmt(c['upper'], 2)} & "
                     f"{'' if referee or not c['disagree'] else pl.fmt(c['worst_margin'], 2)} & -- \\\\")
        rate = "" if c["rate"] is None else f"{c['rate']:.6g}"
        tsv.append(f"{fam}\t{test}\t{c['decided']}\t{c['disagree']}\t{rate}\t{c['upper']:.6g}\t"
                   f"{c['worst_margin']:.6g}\t{c['known']}\t{c['contradicted']}\t{c['undecided']}")
    pl.write_tabular(args.out, "closure_stress_table.tex", table)
    pl.write_tsv(args.out, "closure_stress.tsv", tsv)


if __name__ == "__main__":
    pl.run_script("closure_stress", __doc__, st.EXPERIMENT, draw)
