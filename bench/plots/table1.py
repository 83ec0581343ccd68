#!/usr/bin/python3
"""Table I of the seed paper reproduced (experiment `table1`), as a LaTeX
table: for each of the paper's objects, the paper's own row (from
bench/experiments/paper_table1.tsv: object, facets, FC grasps, total time,
quality; copied from the paper) above our rows from the database, one per
configuration of the `table1` experiment (full resolution and decimated to
about the paper's facet count). A mesh that is not the paper's own model
(all but the horse and the cube) is labelled "stand-in: <what it is>".

Our columns: facets after repair/decimation, preprocessing
(configurations.preprocessing_seconds: import, repair, decimation, mass
properties, BVH; once per configuration), planning (runs.total_seconds:
setup + plan(), wall clock) and its CPU time (runs.cpu_seconds: plan()
only, setup excluded), each the median over the seeds with their
interquartile range in brackets (the seeds of the deterministic inertia
sequence are timing repeats), the planning median plus preprocessing as
the total of the paper's "whole process", force-closure grasps found
and best quality (the ranking metric; the inertia generator is deterministic
so seeds agree, the median is shown). A configuration the harness skipped
(e.g. a missing mesh file) is listed with its reason, never left out.

Writes table1.tex (a complete table environment body: tabular only) and
table1.tsv (the same numbers, machine-readable).
"""

import csv
import os
import statistics

import plotlib as pl

# Paper object -> words that identify our mesh for it (object_name or file).
OBJECT_KEYWORDS = {
    "horse": ["horse"],
    "couch": ["couch", "sofa"],
    "spaceship": ["spaceship", "fighter", "gl117", "gl-29"],
    "doll": ["doll", "mannequin", "cheburashka", "knight"],
    "cube": ["cube"],
}

# The meshes that are the paper's own object: the horse from the archive the
# paper took it from, and the cube. Every other mesh under a paper object is
# a stand-in and is named as one in the table.
PAPER_OWN_FILES = {"horse_gatech.ply", "cube.off"}
# What each stand-in file is, for the table (else its object name).
STAND_IN_FILES = {
    "sofa_sh3d.obj": "Sweet Home 3D sofa",
    "sofa2_sh3d.obj": "Sweet Home 3D sofa",
    "gl117_fighter_gl-29.3ds": "GL-117 fighter",
    "mannequin_sh3d.obj": "Sweet Home 3D mannequin",
    "cheburashka.off": "Cheburashka figure",
    "decimated-knight.off": "knight figure",
}

DEFAULT_PAPER_TABLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "experiments",
                                   "paper_table1.tsv")


def read_paper_table(path):
    """Rows of the paper's Table I as dicts with keys object, facets, grasps,
    seconds, quality. Header names are matched loosely (the file is hand-made)."""
    with open(path, encoding="utf-8") as f:
        lines = [l for l in f if l.strip() and not l.startswith("#")]
    reader = csv.reader(lines, delimiter="\t")
    header = [h.strip().lower() for h in next(reader)]

    def column(*words):
        for i, h in enumerate(header):
            if any(w in h for w in words):
                return i
        raise SystemExit(f"table1: {path}: no column like {words[0]!r} in header {header}")

    c_obj, c_fac = column("object"), column("facet")
    c_gr, c_t, c_q = column("grasp", "fc"), column("time", "second"), column("quality")
    rows = []
    for cells in reader:
        value = lambda i: cells[i].strip().rstrip("s").strip()  # noqa: E731 ("7.41 s" -> "7.41")
        rows.append(dict(object=cells[c_obj].strip(), facets=int(float(value(c_fac))),
                         grasps=int(float(value(c_gr))), seconds=float(value(c_t)), quality=float(value(c_q))))
    return rows


def matches(paper_object, configuration):
    name = paper_object.lower()
    ours = (configuration["object_name"] + " " + os.path.basename(configuration["object_file"])).lower()
    if name == configuration["object_name"].lower():
        return True
    return any(w in ours for w in OBJECT_KEYWORDS.get(name, [name]))


def stand_in(configuration):
    """What our mesh is when it is not the paper's own model, else None."""
    file = os.path.basename(configuration["object_file"])
    if file in PAPER_OWN_FILES:
        return None
    return STAND_IN_FILES.get(file, configuration["object_name"])


def our_rows(conn, exp_id):
    configurations = [dict(r) for r in conn.execute(
        "SELECT * FROM configurations WHERE experiment_id = ? ORDER BY id", (exp_id,))]
    pl.require(configurations, "configurations")
    runs = pl.ok_runs(conn, exp_id)
    out = []
    for c in configurations:
        rs = [r for r in runs if r["config_id"] == c["id"]]
        row = dict(configuration=c, runs=len(rs), status=c["status"], reason=c["skip_reason"])
        if rs:
            # runs.total_seconds is setup + planning; the configuration's
            # preprocessing (import, repair, decimation, mass properties, BVH)
            # is measured once and added for the paper's "whole process".
            # The inertia sequence is deterministic: its seeds are timing
            # repeats, summarised by their median and interquartile range.
            # Databases older than runs.cpu_seconds have no CPU times.
            wall = [r["total_seconds"] for r in rs if r["total_seconds"] is not None]
            cpu = [r["cpu_seconds"] for r in rs if r.get("cpu_seconds") is not None]
            row["planning"], row["planning_iqr"] = statistics.median(wall), pl.quartiles(wall)
            row["cpu"], row["cpu_iqr"] = pl.median_or_none(cpu), pl.quartiles(cpu)
            row["preprocessing"] = c["preprocessing_seconds"]
            row["seconds"] = row["planning"] + (c["preprocessing_seconds"] or 0.0)
            row["grasps"] = statistics.median(pl.fc_grasp_counts(rs))
            row["quality"] = pl.median_or_none(pl.best_qualities(rs))
            row["first"] = pl.median_or_none(pl.first_fc_counts(rs))
            row["candidates"] = statistics.median(r["candidates"] or 0 for r in rs)
        out.append(row)
    return out


def with_iqr(median, iqr):
    """A time cell: the median, then the interquartile range in brackets
    when there are repeats to have one."""
    return pl.fmt(median) if iqr is None else f"{pl.fmt(median)} [{pl.fmt(iqr[0])}, {pl.fmt(iqr[1])}]"


def iqr_tsv(median, iqr):
    """median, q25, q75 as TSV cells (empty where there is none)."""
    values = [median, *(iqr or (None, None))]
    return "\t".join("" if v is None else f"{v:.6g}" for v in values)


def time_cells(o):
    """prep. & plan & CPU & total, the cells of a measured row."""
    return (f"{pl.fmt(o['preprocessing'])} & {with_iqr(o['planning'], o['planning_iqr'])} & "
            f"{with_iqr(o['cpu'], o['cpu_iqr'])} & {pl.fmt(o['seconds'])}")


def describe(c):
    text = f"ours, decimated to {c['decimate_to']}" if c["decimate_to"] else "ours, full resolution"
    if c["stop_after"]:
        text += f", first {c['stop_after']} FC"
    return text


def check_paper_table(args):
    if not os.path.isfile(args.paper_table):
        raise pl.MissingData(f"the paper's Table I file {args.paper_table} does not exist")


def add_paper_table_option(parser):
    parser.add_argument("--paper-table", default=DEFAULT_PAPER_TABLE, help="the paper's Table I rows (TSV)")


def draw(conn, exp_id, args):
    paper = read_paper_table(args.paper_table)
    ours = our_rows(conn, exp_id)
    used = set()
    tex = pl.tabular_head("llrrrrrrrr", r"object & source & facets & prep.\ (s) & plan (s) & CPU (s) & total (s) & "
                                        "FC grasps & best quality & candidates")
    # total_seconds = preprocessing + the planning median; then each time's median, q25, q75 over the seeds.
    tsv = ["paper_object\tsource\tobject_name\tfacets\ttotal_seconds\tfc_grasps\tbest_quality\tcandidates\t"
           "first_fc\tstatus\tplan_seconds\tplan_q25\tplan_q75\tcpu_seconds\tcpu_q25\tcpu_q75\tseeds"]
    blank_times = "\t".join([""] * 7)
    for p in paper:
        tex.append(f"{pl.latex_escape(p['object'])} & paper & {p['facets']} & -- & -- & -- & "
                   f"{p['seconds']:g} & {p['grasps']} & {p['quality']:g} & -- \\\\")
        tsv.append(f"{p['object']}\tpaper\t\t{p['facets']}\t{p['seconds']}\t{p['grasps']}\t{p['quality']}\t\t\t\t"
                   + blank_times)
        mine = [o for o in ours if matches(p["object"], o["configuration"])]
        if not mine:
            tex.append(r" & ours & \multicolumn{8}{l}{not in this database} \\")
        for o in sorted(mine, key=lambda o: (-(o["configuration"]["decimate_to"] or 0),
                                             o["configuration"]["stop_after"] or 0)):
            c = o["configuration"]
            used.add(c["id"])
            label = describe(c)
            if stand_in(c):
                label += f", stand-in: {pl.latex_escape(stand_in(c))}"
            if c["object_name"].lower() != p["object"].lower():  # name our object when it differs
                label += f" ({pl.latex_escape(c['object_name'])})"
            if o["status"] != "ok" or not o["runs"]:
                reason = o["reason"] or "no finished run"
                tex.append(f" & {label} & \\multicolumn{{8}}{{l}}{{skipped: {pl.latex_escape(reason)[:60]}}} \\\\")
                tsv.append(f"{p['object']}\t{describe(c)}\t{c['object_name']}\t\t\t\t\t\t\t{o['status']}\t"
                           + blank_times)
                continue
            tex.append(f" & {label} & {pl.fmt(c['facets'])} & {time_cells(o)} & {pl.fmt(o['grasps'])} & "
                       f"{pl.fmt(o['quality'])} & {pl.fmt(o['candidates'])} \\\\")
            tsv.append(f"{p['object']}\t{describe(c)}\t{c['object_name']}\t{c['facets']}\t{o['seconds']:.6g}\t"
                       f"{o['grasps']}\t{o['quality'] if o['quality'] is not None else ''}\t{o['candidates']}\t"
                       f"{o['first'] if o['first'] is not None else ''}\tok\t"
                       f"{iqr_tsv(o['planning'], o['planning_iqr'])}\t{iqr_tsv(o['cpu'], o['cpu_iqr'])}\t{o['runs']}")
        tex.append(r"\midrule")
    extra_rows = [o for o in ours if o["configuration"]["id"] not in used and o["runs"]]
    for o in extra_rows:  # objects of the experiment the paper did not have
        c = o["configuration"]
        tex.append(f"{pl.latex_escape(c['object_name'])} & {describe(c)} & {pl.fmt(c['facets'])} & {time_cells(o)} & "
                   f"{pl.fmt(o['grasps'])} & {pl.fmt(o['quality'])} & {pl.fmt(o['candidates'])} \\\\")
    pl.write_tabular(args.out, "table1.tex", tex)
    pl.write_tsv(args.out, "table1.tsv", tsv)


if __name__ == "__main__":
    pl.run_script("table1", __doc__, "table1", draw, extra=add_paper_table_option, before=check_paper_table)
