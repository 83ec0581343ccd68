#!/usr/bin/python3
"""Scaling with the facet count (experiment `scaling`): time per candidate
and preprocessing time against the number of facets, on log axes.

Time per candidate = runs.planning_seconds / runs.candidates (wall clock of
plan(), setup excluded): the median over seeds (for the deterministic
inertia generator the seeds repeat the same work, so they are timing
repeats), with the range over them as error bars; preprocessing =
configurations.preprocessing_seconds (import, repair, decimation or
subdivision, mass properties, ray scene: what the harness measured once per
configuration). The fitted log-log slope (least squares) is printed in the
legend (plotlib.loglog_slope): 0 means independent of the facet count, 1 linear.

Writes scaling.{png,pdf} and scaling.tsv.
"""

import numpy as np

import plotlib as pl


def draw(conn, exp_id, args):
    runs = pl.timed_runs(conn, exp_id, "finished runs with facets and candidates")
    per_candidate, preprocessing = pl.scaling_series(runs)
    objects = sorted({o for o, _ in per_candidate})
    fig, (ax1, ax2) = pl.plt.subplots(1, 2, figsize=(10, 3.8))
    lines = ["series\tobject\tgenerator\tfacets\tseconds\tmin_seconds\tmax_seconds"]
    for i, ((obj, gen), by_facets) in enumerate(sorted(per_candidate.items(),
                                                       key=lambda kv: (kv[0][0], pl.generator_sort_key(kv[0][1])))):
        f = sorted(by_facets)
        t = [float(np.median(by_facets[x])) for x in f]
        low = [1e6 * (v - min(by_facets[x])) for x, v in zip(f, t)]
        high = [1e6 * (max(by_facets[x]) - v) for x, v in zip(f, t)]
        s = pl.loglog_slope(f, t)
        ax1.errorbar(f, [1e6 * v for v in t], yerr=[low, high], marker="o", capsize=3,
                     color=pl.generator_color(gen, i), linestyle=["-", "--", ":", "-."][objects.index(obj) % 4],
                     label=f"{obj}, {pl.generator_label(gen)}" + ("" if s is None else f" (slope {s:.2f})"))
        lines += [f"per_candidate\t{obj}\t{gen}\t{x}\t{v:.6g}\t{min(by_facets[x]):.6g}\t{max(by_facets[x]):.6g}"
                  for x, v in zip(f, t)]
    ax1.set_xscale("log")
    ax1.set_yscale("log")
    ax1.set_xlabel("facets")
    ax1.set_ylabel("planning time per candidate (us)")
    ax1.set_title("Time per candidate", fontsize=10)
    ax1.legend(fontsize=7)
    if preprocessing:
        for i, (obj, by_facets) in enumerate(sorted(preprocessing.items())):
            f = sorted(by_facets)
            t = [by_facets[x] for x in f]
            s = pl.loglog_slope(f, t)
            ax2.plot(f, t, marker="s", color=f"C{i}", label=obj + ("" if s is None else f" (slope {s:.2f})"))
            lines += [f"preprocessing\t{obj}\t\t{x}\t{v:.6g}\t\t" for x, v in zip(f, t)]
        ax2.set_xscale("log")
        ax2.set_yscale("log")
        ax2.legend(fontsize=7)
    else:
        ax2.text(0.5, 0.5, "no preprocessing times recorded", ha="center", va="center", transform=ax2.transAxes)
    ax2.set_xlabel("facets")
    ax2.set_ylabel("preprocessing (s)")
    ax2.set_title("Preprocessing (import, repair, mass properties, BVH)", fontsize=10)
    pl.save(fig, args.out, "scaling", tight_layout=True)
    pl.write_tsv(args.out, "scaling.tsv", lines)


if __name__ == "__main__":
    pl.run_script("scaling", __doc__, "scaling", draw)
