#!/usr/bin/python3
"""The generator comparison per object (issue 6, experiment 4) as a LaTeX
table: for each object and generator, the median candidates to the first
force-closure grasp (over the seeds that found one, with how many did), and
the mean best quality after 10 candidates and after the full budget. The
best value of each object's row group is set in bold (fewest candidates,
highest quality).

Same run selection and curve definition as budget_curves.py (largest budget
per configuration family; quality 0 before the first force-closure grasp).

Writes generator_table.tex and generator_table.tsv.
"""

import statistics
from collections import defaultdict

import numpy as np

import budget_curves
import plotlib as pl


def main():
    args = pl.parse_args(__doc__, "generator_compare")

    def body():
        conn = pl.connect(args.db)
        exp_id = pl.experiment_id(conn, args.experiment, args.size)
        runs = pl.largest_budget_runs(pl.require(pl.ok_runs(conn, exp_id), "finished runs"))
        scores = pl.accepted_scores(conn, exp_id)
        budget = max(r["budget"] or 0 for r in runs) or max(r["candidates"] or 0 for r in runs)
        groups = defaultdict(list)
        for r in runs:
            groups[(r["object_name"], r["generator"])].append(r)
        objects = sorted({o for o, _ in groups})
        generators = sorted({g for _, g in groups}, key=pl.generator_sort_key)
        rows = {}
        for (obj, gen), rs in groups.items():
            first = [r["first_force_closure_candidate"] + 1 for r in rs if r["first_force_closure_candidate"] is not None]
            at = [float(np.mean([budget_curves.curve([b], scores.get(r["id"], []), r["candidates"], False)[0]
                                 for r in rs])) for b in (10, budget)]
            rows[(obj, gen)] = dict(seeds=len(rs), found=len(first),
                                    first=statistics.median(first) if first else None, at10=at[0], full=at[1])
        tex = [r"\begin{tabular}{ll" + "r" * 4 + "}", r"\toprule",
               f"object & generator & first FC (found) & best @10 & best @{budget} & seeds \\\\", r"\midrule"]
        tsv = ["object\tgenerator\tseeds\tfound\tmedian_first_fc\tbest_at_10\tbest_at_budget"]
        for obj in objects:
            present = [g for g in generators if (obj, g) in rows]
            firsts = [rows[(obj, g)]["first"] for g in present if rows[(obj, g)]["first"] is not None]
            best10 = max(rows[(obj, g)]["at10"] for g in present)
            bestfull = max(rows[(obj, g)]["full"] for g in present)

            def bold(text, is_best):
                return f"\\textbf{{{text}}}" if is_best else text

            for k, gen in enumerate(present):
                v = rows[(obj, gen)]
                first = (bold(pl.fmt(v["first"]), bool(firsts) and v["first"] == min(firsts)) + f" ({v['found']})"
                         if v["first"] is not None else "none (0)")
                tex.append(f"{pl.latex_escape(obj) if k == 0 else ''} & {pl.latex_escape(pl.generator_label(gen))} & "
                           f"{first} & {bold(pl.fmt(v['at10']), v['at10'] == best10 and best10 > 0)} & "
                           f"{bold(pl.fmt(v['full']), v['full'] == bestfull and bestfull > 0)} & {v['seeds']} \\\\")
                tsv.append(f"{obj}\t{gen}\t{v['seeds']}\t{v['found']}\t{v['first'] if v['first'] is not None else ''}\t"
                           f"{v['at10']:.6g}\t{v['full']:.6g}")
            tex.append(r"\midrule")
        if tex[-1] == r"\midrule":
            tex.pop()
        tex += [r"\bottomrule", r"\end{tabular}", ""]
        pl.write_text(args.out, "generator_table.tex", "\n".join(tex))
        pl.write_text(args.out, "generator_table.tsv", "\n".join(tsv) + "\n")

    pl.run_main("generator_table", body)


if __name__ == "__main__":
    main()
