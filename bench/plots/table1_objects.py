#!/usr/bin/python3
"""Lists the mesh file of each seed-paper Table I object in the `table1`
experiment of the database, one "paper_object<TAB>file<TAB>longest_side" line
each, for scripts/paper to render the best grasp of each with
`inertigrasp plan FILE --longest-side L --png OUT`.

The full-resolution configuration is preferred (the CLI plans the file as it
is). ${SHARED_MESHES} and ${CGAL_DATA} in a stored path are expanded the way
the harness does (environment, else ../shared/meshes next to the repository
and <build>/cgal-data/data); other relative paths are relative to
bench/experiments/. Objects with no usable file are reported on stderr.

    table1_objects.py --db FILE [--build DIR]
"""

import argparse
import os
import sys

import plotlib as pl
import table1 as table1_mod

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def expand(path, build_dir):
    env = {
        "SHARED_MESHES": os.environ.get("SHARED_MESHES")
        or os.environ.get("INERTIGRASP_SHARED_MESHES") or os.path.join(REPO, "..", "shared", "meshes"),
        "CGAL_DATA": os.environ.get("CGAL_DATA") or os.path.join(build_dir, "cgal-data", "data"),
    }
    for key, value in env.items():
        path = path.replace("${" + key + "}", value)
    if not os.path.isabs(path):
        path = os.path.join(REPO, "bench", "experiments", path)
    return os.path.normpath(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--db", required=True)
    parser.add_argument("--build", default=os.path.join(REPO, "build"))
    parser.add_argument("--experiment", default="table1")
    table1_mod.add_paper_table_option(parser)
    args = parser.parse_args()
    conn = pl.connect(args.db)
    try:
        exp_id = pl.experiment_id(conn, args.experiment)
    except pl.MissingData as e:
        sys.exit(f"table1_objects: {e}")
    configurations = [dict(r) for r in conn.execute(
        "SELECT * FROM configurations WHERE experiment_id = ? AND status = 'ok' ORDER BY decimate_to IS NOT NULL, id",
        (exp_id,))]
    for paper in table1_mod.read_paper_table(args.paper_table):
        mine = [c for c in configurations if table1_mod.matches(paper["object"], c)]
        files = [(expand(c["object_file"], args.build), c["longest_side"]) for c in mine]
        files = [(f, l) for f, l in files if os.path.isfile(f)]
        if not files:
            print(f"table1_objects: no readable mesh for {paper['object']} in the database", file=sys.stderr)
            continue
        path, longest = files[0]
        print(f"{paper['object'].lower()}\t{path}\t{longest if longest else 0.12}")


if __name__ == "__main__":
    main()
