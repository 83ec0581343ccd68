#!/usr/bin/python3
"""The generator comparison per object (experiment `generator_compare`) as a
LaTeX table: for each object and generator, the median candidates to the first
force-closure grasp (over the seeds that found one, with how many did), and
the mean best quality after the small budget (the config's "analysis"
small_budget, as in results.py's tests; the script skips without it) and
after the full budget. The best value of each object's row group is set in
bold (fewest candidates, highest quality).

Same run selection and curve definition as budget_curves.py (largest budget
per configuration family; quality 0 before the first force-closure grasp).

Writes generator_table.tex and generator_table.tsv.
"""

from collections import defaultdict

import numpy as np

import plotlib as pl


def bold(text, is_best):
    return f"\\textbf{{{text}}}" if is_best else text


def small_budget(conn, exp_id):
    """The "analysis" small_budget of the experiment's config: a budget of
    the experiment's design, so not a default of this script."""
    value = pl.experiment_analysis(conn, exp_id).get("small_budget")
    if not (isinstance(value, int) and not isinstance(value, bool) and value >= 1):
        raise pl.MissingData('its config has no "analysis" small_budget (a positive integer)')
    return value


def draw(conn, exp_id, args):
    small = small_budget(conn, exp_id)
    runs = pl.comparison_runs(conn, exp_id)
    scores = pl.accepted_scores(conn, exp_id)
    budget = max(r["budget"] or 0 for r in runs) or max(r["candidates"] or 0 for r in runs)
    groups = defaultdict(list)
    for r in runs:
        groups[(r["object_name"], r["generator"])].append(r)
    objects, generators = pl.objects_and_generators(groups)
    rows = {}
    for (obj, gen), rs in groups.items():
        first = pl.first_fc_counts(rs)
        at = [float(np.mean([pl.best_at_budget(r, scores, b) for r in rs])) for b in (small, budget)]
        rows[(obj, gen)] = dict(seeds=len(rs), found=len(first), first=pl.median_or_none(first), small=at[0],
                                full=at[1])
    tex = pl.tabular_head("ll" + "r" * 4,
                          f"object & generator & first FC (found) & best @{small} & best @{budget} & seeds")
    tsv = ["object\tgenerator\tseeds\tfound\tmedian_first_fc\tbest_at_small_budget\tbest_at_budget\t"
           "small_budget\tbudget"]
    for obj in objects:
        present = [g for g in generators if (obj, g) in rows]
        firsts = [rows[(obj, g)]["first"] for g in present if rows[(obj, g)]["first"] is not None]
        best_small = max(rows[(obj, g)]["small"] for g in present)
        bestfull = max(rows[(obj, g)]["full"] for g in present)
        for k, gen in enumerate(present):
            v = rows[(obj, gen)]
            first = (bold(pl.fmt(v["first"]), bool(firsts) and v["first"] == min(firsts)) + f" ({v['found']})"
                     if v["first"] is not None else "none (0)")
            tex.append(f"{pl.latex_escape(obj) if k == 0 else ''} & {pl.latex_escape(pl.generator_label(gen))} & "
                       f"{first} & {bold(pl.fmt(v['small']), v['small'] == best_small and best_small > 0)} & "
                       f"{bold(pl.fmt(v['full']), v['full'] == bestfull and bestfull > 0)} & {v['seeds']} \\\\")
            tsv.append(f"{obj}\t{gen}\t{v['seeds']}\t{v['found']}\t{v['first'] if v['first'] is not None else ''}\t"
                       f"{v['small']:.6g}\t{v['full']:.6g}\t{small}\t{budget}")
        tex.append(r"\midrule")
    pl.write_tabular(args.out, "generator_table.tex", tex)
    pl.write_tsv(args.out, "generator_table.tsv", tsv)


if __name__ == "__main__":
    pl.run_script("generator_table", __doc__, "generator_compare", draw)
