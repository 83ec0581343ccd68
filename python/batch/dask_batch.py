#!/usr/bin/env python3
"""Runs `inertigrasp batch` on a Dask distributed cluster, one task per
object: each task is `inertigrasp batch MANIFEST --out DIR --only INDEX
[plan options]` in a subprocess on a worker, so a task writes exactly the
file the single-process run writes (byte-identical, same resume and error
files). Dask does the scheduling, retries and placement; this script only
lists the objects, submits the tasks, gathers their statuses and prints the
same summary table as `inertigrasp batch`.

    /usr/bin/python3 python/batch/dask_batch.py MANIFEST --out DIR \\
        [--scheduler tcp://host:8786 | --workers 4] [--shard I/N] [--tool PATH] \\
        [plan options of `inertigrasp batch`: --budget 300 --grasps 20 ...]

Without --scheduler a LocalCluster of --workers processes (one thread each)
runs here. With a scheduler, every worker must see the tool, the manifest,
the meshes and DIR at the same paths (a shared file system); paths are made
absolute before they are sent. Exit status: 0 when every object is planned
or skipped, 1 when any failed, 2 for bad options (reported by the tool
before any task starts).

Needs Debian's python3-dask and python3-distributed (scripts/setup)."""
import argparse
import json
import os
import subprocess
import sys
import tempfile

DEFAULT_TOOL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "apps", "inertigrasp")


def run_object(tool, manifest, out, index, plan_options):
    """One Dask task: plan object `index` through the tool; returns its
    summary row (index, name, status, facets, grasps, best_quality,
    seconds, error)."""
    with tempfile.TemporaryDirectory(prefix="inertigrasp-batch-") as scratch:
        summary = os.path.join(scratch, "summary.json")
        r = subprocess.run([tool, "batch", manifest, "--out", out, "--only", str(index), "--summary-json", summary,
                            *plan_options], capture_output=True, text=True)
        if os.path.exists(summary):
            with open(summary) as f:
                rows = json.load(f)
            if len(rows) == 1:
                return rows[0]
    message = (r.stderr.strip().splitlines() or [f"exit status {r.returncode}"])[-1]
    return {"index": index, "name": None, "status": "failed", "facets": None, "grasps": None,
            "best_quality": None, "seconds": 0.0, "error": f"the task failed: {message}"}


def quality_text(value):
    return "-" if value is None else f"{value:.6g}"


def count_text(value):
    return "-" if value is None else str(value)


def progress_line(row, done, total):
    """The tool's progress line (apps/batch_command.cpp)."""
    line = f"batch: [{done}/{total}] {row['name']} {row['status']}"
    if row["status"] == "failed":
        return line + f": {row['error']}"
    return line + f": {count_text(row['grasps'])} grasps, best {quality_text(row['best_quality'])}, {row['seconds']:.2f} s"


def summary_text(rows):
    """The tool's summary table (apps/batch_command.cpp, print_summary)."""
    lines = [f"{'object':<28}{'facets':>10}{'grasps':>10}{'quality':>14}{'seconds':>10}  status"]
    for r in rows:
        lines.append(f"{r['name']:<28}{count_text(r['facets']):>10}{count_text(r['grasps']):>10}"
                     f"{quality_text(r['best_quality']):>14}{r['seconds']:>10.2f}  {r['status']}")
    counts = {s: sum(r["status"] == s for r in rows) for s in ("planned", "skipped", "failed")}
    lines.append(f"{len(rows)} objects: {counts['planned']} planned, {counts['skipped']} skipped (already done), "
                 f"{counts['failed']} failed")
    lines += [f"failed {r['name']}: {r['error']}" for r in rows if r["status"] == "failed"]
    return "\n".join(lines)


def list_objects(tool, manifest, shard, plan_options):
    """The objects of the shard, from the tool itself (same parser, same
    option checks); exits with the tool's message on bad input."""
    r = subprocess.run([tool, "batch", manifest, "--list", "--shard", shard, *plan_options],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stderr)
        sys.exit(r.returncode)
    return [json.loads(line) for line in r.stdout.splitlines() if line.strip()]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, allow_abbrev=False)
    parser.add_argument("manifest")
    parser.add_argument("--out", required=True, help="folder of the per-object files (created)")
    parser.add_argument("--scheduler", help="address of a running dask scheduler (default: a LocalCluster)")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    parser.add_argument("--shard", default="0/1", help="I/N: only the objects with index %% N == I")
    parser.add_argument("--tool", default=os.environ.get("INERTIGRASP_TOOL", DEFAULT_TOOL),
                        help="the inertigrasp executable (default: $INERTIGRASP_TOOL, else build/apps/inertigrasp)")
    args, plan_options = parser.parse_known_args(argv)
    if args.workers < 1:
        parser.error("--workers must be >= 1")
    tool, manifest, out = (os.path.abspath(p) for p in (args.tool, args.manifest, args.out))
    if not os.access(tool, os.X_OK):
        parser.error(f"--tool {tool}: not an executable (build the inertigrasp target first)")

    objects = list_objects(tool, manifest, args.shard, plan_options)
    os.makedirs(out, exist_ok=True)

    # Imported here so that --help and bad options need no cluster.
    import logging

    from dask.distributed import Client, LocalCluster, as_completed

    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
        where = args.scheduler
    else:
        # One thread per worker: the tool plans one object with one thread.
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
        client = Client(cluster)
        where = f"a LocalCluster of {args.workers} workers"
    print(f"batch: {len(objects)} objects on {where}, into {out}", file=sys.stderr, flush=True)
    try:
        futures = [client.submit(run_object, tool, manifest, out, o["index"], plan_options,
                                 key=f"inertigrasp-batch-{o['index']}-{o['name']}", pure=False)
                   for o in objects]
        rows = []
        index_of = {f.key: o["index"] for f, o in zip(futures, objects)}
        name_of = {o["index"]: o["name"] for o in objects}
        for future in as_completed(futures):
            try:
                row = future.result()
            except Exception as e:  # e.g. KilledWorker: the task's worker died too often
                row = {"index": index_of[future.key], "name": None, "status": "failed", "facets": None,
                       "grasps": None, "best_quality": None, "seconds": 0.0,
                       "error": f"dask: {type(e).__name__}: {e}"}
            if row["name"] is None:
                row["name"] = name_of[row["index"]]
            rows.append(row)
            print(progress_line(row, len(rows), len(objects)), file=sys.stderr, flush=True)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    rows.sort(key=lambda r: r["index"])
    print(summary_text(rows))
    return 1 if any(r["status"] == "failed" for r in rows) else 0


if __name__ == "__main__":
    sys.exit(main())
