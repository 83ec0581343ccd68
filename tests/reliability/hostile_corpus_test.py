#!/usr/bin/env python3
"""Hostile-mesh corpus test (docs/reliability.md): every file goes through import,
repair, mass properties and one `plan` call of the inertigrasp tool, each in
its own subprocess with a wall-time limit and an address-space limit, so a
hang, a crash (a signal) or runaway memory is a failure naming the file.

Each file must end either with exit 0 and a valid plan JSON on stdout, or
with exit 2 and exactly one stderr line `inertigrasp: <message>` that names
the file. Generated files whose outcome is known (a closed cube written
inverted, at 1e-9 or 1e12 scale, with duplicate or zero-area faces, ...)
also have their mass properties checked against the closed form. Every
contact of every accepted plan is measured against the file's own triangles
by surface_check.py (its own readers, brute-force distances): at most 1e-9
of the object's size off.

    hostile_corpus_test.py TOOL --source shared|cgal|generated [--shard K/N] --workdir DIR

Sources: `shared` is ../shared/meshes (INERTIGRASP_SHARED_MESHES; skipped
with exit 77 when absent), `cgal` the meshes of CGAL's demo data (Debian's
libcgal-demo, /usr/share/doc/libcgal-dev/data.tar.gz, extracted into DIR),
`generated` the hostile files written by hostile_files.py. The counts
(repaired / accepted as is / wrapped / refused, with the reasons) are printed
at the end.
"""
import argparse
import collections
import json
import math
import os
import resource
import subprocess
import sys
import tarfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hostile_files  # noqa: E402
import surface_check  # noqa: E402

SKIP = 77                 # CTest SKIP_RETURN_CODE
# Sanitizer builds (scripts/test --sanitize address sets both): the tool runs
# 3-10x slower, so the wall limit is scaled; and ASan reserves terabytes of
# shadow address space at startup, so an address-space limit would kill every
# run: the memory bound becomes ASan's own RSS limit instead (2x for ASan's
# redzones, quarantine and shadow), which ends a runaway run with a report.
TIME_SCALE = float(os.environ.get("INERTIGRASP_TEST_TIME_SCALE", "1"))
UNDER_ASAN = os.environ.get("INERTIGRASP_SANITIZER", "") == "address"
WALL_SECONDS = 90 * TIME_SCALE  # per file: a hang is a failure, not a stuck suite
ADDRESS_SPACE = 2 << 30   # per file: 2 GiB (the 97k-triangle horse runs in 1 GiB)
ASAN_RSS_LIMIT_MB = 2 * (ADDRESS_SPACE >> 20)
CGAL_ARCHIVE = "/usr/share/doc/libcgal-dev/data.tar.gz"
MESH_SUFFIXES = (".off", ".ply", ".stl", ".obj")

# Repair counters that mean "repair changed something".
REPAIR_ACTIONS = ("merged_vertices", "degenerate_faces_removed", "duplicate_faces_removed",
                  "zero_area_faces_removed", "back_to_back_pairs_removed", "faces_flipped_for_consistency",
                  "faces_reversed_to_bound_volume", "hole_faces_added", "holes_filled", "stitched_edges",
                  "unreferenced_vertices", "vertices_split_to_orient")


def limit_child():
    if not UNDER_ASAN:
        resource.setrlimit(resource.RLIMIT_AS, (ADDRESS_SPACE, ADDRESS_SPACE))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))  # no core files from an expected-to-fail run


def child_environment():
    """The tool's environment: under ASan, the RSS limit added to ASAN_OPTIONS."""
    env = dict(os.environ)
    if UNDER_ASAN:
        options = [o for o in env.get("ASAN_OPTIONS", "").split(":") if o]
        env["ASAN_OPTIONS"] = ":".join(options + [f"hard_rss_limit_mb={ASAN_RSS_LIMIT_MB}"])
    return env


def shard_of(items, shard):
    k, n = shard
    return [x for i, x in enumerate(sorted(items)) if i % n == k]


def shared_files(shard, default_folder):
    folder = os.environ.get("INERTIGRASP_SHARED_MESHES", default_folder)
    if not folder or not os.path.isdir(folder):
        return None
    names = [f for f in os.listdir(folder) if not f.endswith(".tsv") and os.path.isfile(os.path.join(folder, f))]
    return [os.path.join(folder, f) for f in shard_of(names, shard)]


def cgal_files(shard, workdir):
    if not os.path.isfile(CGAL_ARCHIVE):
        return None
    # Each shard extracts its own members into its own folder: shards run in
    # parallel under CTest and must not race on one extraction.
    out = os.path.join(workdir, f"cgal-{shard[0]}-of-{shard[1]}")
    with tarfile.open(CGAL_ARCHIVE) as tar:
        members = [m for m in tar.getmembers()
                   if m.isfile() and m.name.startswith("data/meshes/") and m.name.lower().endswith(MESH_SUFFIXES)]
        mine = set(shard_of([m.name for m in members], shard))
        todo = [m for m in members if m.name in mine and not os.path.isfile(os.path.join(out, m.name))]
        if todo:
            tar.extractall(out, members=todo)
    return sorted(os.path.join(out, name) for name in mine)


def finite_numbers(value):
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return True
    if isinstance(value, (int, float)):
        return math.isfinite(value)
    if isinstance(value, list):
        return all(finite_numbers(v) for v in value)
    if isinstance(value, dict):
        return all(finite_numbers(v) for v in value.values())
    return True


def check_plan(plan):
    """Problems with a plan JSON that claims success (empty: none)."""
    problems = []
    obj = plan.get("object", {})
    for key in ("file", "facets", "center_of_mass", "principal_axes", "principal_moments", "mass", "repair"):
        if key not in obj:
            problems.append(f"object.{key} missing")
    if problems:
        return problems
    if not (obj["mass"] > 0 and math.isfinite(obj["mass"])):
        problems.append(f"mass {obj['mass']}")
    if obj["facets"] < 4:
        problems.append(f"{obj['facets']} facets bound a volume")
    for key in ("center_of_mass", "principal_axes", "principal_moments"):
        if not finite_numbers(obj[key]):
            problems.append(f"object.{key} not finite: {obj[key]}")
    moments = obj["principal_moments"]
    if any(m < 0 for m in moments) or moments != sorted(moments):
        problems.append(f"principal moments {moments} (non-negative, ascending)")
    if len(moments) == 3 and moments[0] + moments[1] < moments[2] * (1 - 1e-9):
        problems.append(f"principal moments {moments} break the triangle inequality")
    for g in plan.get("grasps", []):
        if not finite_numbers({k: g[k] for k in ("score", "X_OG", "contacts")}):
            problems.append(f"grasp {g.get('candidate')} has non-finite numbers")
            break
    if plan.get("stats", {}).get("candidates", 0) > 200:
        problems.append("more candidates than --budget 200")
    return problems


# Contacts may lie at most this fraction of the object's size off the file's
# own triangles (docs/geometry.md, "Two surfaces").
SURFACE_TOLERANCE = 1e-9
CHECKED = collections.Counter()  # files and contacts measured, and the worst relative deviation


def check_contacts(path, plan):
    """Problems with contacts that are not on the file's triangles (measured
    by surface_check, independent of the tool), after the plan's scale."""
    grasps = plan.get("grasps", [])
    points = [c["position"] for g in grasps for c in g["contacts"]]
    if not points:
        return []
    read = surface_check.read_polygons(path)
    if read is None:  # a format only assimp reads: its coordinates are the library's
        CHECKED["files without an independent reader"] += 1
        return []
    vertices, polygons = read
    vertices = vertices * plan["object"]["scale"]
    used = sorted({i for f in polygons for i in f})
    size = float(np.linalg.norm(vertices[used].max(axis=0) - vertices[used].min(axis=0)))
    d, non_planar = surface_check.distances(points, vertices, polygons)
    CHECKED["files"] += 1
    CHECKED["contacts"] += len(points)
    CHECKED["non-planar polygons"] += non_planar
    worst = float(d.max()) / size
    CHECKED["worst"] = max(CHECKED["worst"], worst)
    problems = []
    if worst > SURFACE_TOLERANCE:
        problems.append(f"a contact lies {worst:.2e} of the object's size off the file's triangles "
                        f"({int((d > SURFACE_TOLERANCE * size).sum())} of {len(points)} contacts)")
    reported = max(g.get("surface_deviation", 0.0) for g in grasps) / size
    if reported > SURFACE_TOLERANCE:
        problems.append(f"the plan reports a surface deviation of {reported:.2e} of the object's size")
    return problems


def classify(plan):
    r = plan["object"]["repair"]
    if r.get("wrapped"):
        return "wrapped"
    if r.get("orientation_reversed") or any(r.get(k, 0) for k in REPAIR_ACTIONS):
        return "repaired"
    return "accepted as is"


def refusal_reason(line, path):
    """A short reason class from the one-line message, for the counts."""
    text = line.replace(path, "").lower()  # the file's name must not decide the class
    for needle, reason in (("header claims", "header claims more than the file holds"),
                           ("open inventor", "unsupported format"), ("no suitable reader", "unsupported format"),
                           ("assimp could not read", "unreadable"), ("bad_alloc", "unreadable"),
                           ("nan", "non-finite coordinates"), ("finite", "non-finite coordinates"),
                           ("does not exist", "missing"), ("not a regular file", "not a file"),
                           ("zero extent", "zero extent"), ("coincide", "zero extent"), ("zero area", "degenerate"),
                           ("out of range", "index out of range"), ("index", "index out of range"),
                           ("no triangle", "no triangles"), ("no face", "no triangles"), ("empty", "empty"),
                           ("wrap", "wrap refused"), ("volume", "does not bound a volume"),
                           ("open", "open surface"), ("closed", "open surface"), ("cannot read", "unreadable"),
                           ("unable", "unreadable"), ("read", "unreadable"), ("no such", "missing"),
                           ("opening", "too small for the gripper"), ("degenerate", "degenerate")):
        if needle in text:
            return reason
    return "other"


def run_one(tool, path, expectation):
    """(outcome, detail, problems) for one file."""
    cmd = [tool, "plan", path, "--longest-side", "0.12", "--budget", "200", "--json", "-", "--threads", "1"]
    start = time.monotonic()
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=WALL_SECONDS,
                           preexec_fn=limit_child, env=child_environment())
    except subprocess.TimeoutExpired:
        return "failed", f"hang: no result in {WALL_SECONDS:g} s", [f"timeout after {WALL_SECONDS:g} s"]
    seconds = time.monotonic() - start
    problems = []
    name = os.path.basename(path)
    if r.returncode < 0:
        problems.append(f"killed by signal {-r.returncode} (stderr {r.stderr.strip()[-300:]!r})")
        return "failed", "crash", problems
    if r.returncode == 0:
        try:
            plan = json.loads(r.stdout)
        except json.JSONDecodeError as e:
            return "failed", "bad JSON", [f"exit 0 but stdout is not JSON ({e}): {r.stdout[:200]!r}"]
        problems += check_plan(plan)
        if not problems:
            problems += check_contacts(path, plan)
        outcome = classify(plan) if not problems else "failed"
        detail = f"{plan['object'].get('facets')} facets, {len(plan.get('grasps', []))} grasps, {seconds:.2f} s"
        if expectation is not None:
            problems += expectation.check_accepted(plan)
        return outcome, detail, problems
    lines = r.stderr.strip().splitlines()
    if r.returncode != 2:
        problems.append(f"exit {r.returncode} (accepted: 0 or 2), stderr {r.stderr.strip()[-400:]!r}")
        return "failed", "bad exit", problems
    if len(lines) != 1 or not lines[0].startswith("inertigrasp: "):
        problems.append(f"exit 2 but stderr is not one 'inertigrasp: ' line: {r.stderr[-400:]!r}")
        return "failed", "bad message", problems
    if "bad_alloc" in lines[0] or "memory" in lines[0].lower():
        problems.append(f"ran out of memory under the {ADDRESS_SPACE >> 30} GiB limit (runaway allocation): {lines[0]!r}")
    if name not in lines[0]:
        problems.append(f"the message does not name the file: {lines[0]!r}")
    if expectation is not None:
        problems += expectation.check_refused(lines[0])
    return "refused", f"{refusal_reason(lines[0], path)}: {lines[0][len('inertigrasp: '):]}", problems


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("tool")
    parser.add_argument("--source", choices=("shared", "cgal", "generated"), required=True)
    parser.add_argument("--shard", default="0/1")
    parser.add_argument("--workdir", required=True)
    parser.add_argument("--shared-meshes", default="", help="../shared/meshes (INERTIGRASP_SHARED_MESHES overrides)")
    parser.add_argument("--verbose", action="store_true")
    args = parser.parse_args()
    k, n = (int(x) for x in args.shard.split("/"))
    os.makedirs(args.workdir, exist_ok=True)

    expectations = {}
    if args.source == "shared":
        files = shared_files((k, n), args.shared_meshes)
        if files is None:
            print("SKIP: the shared meshes are absent (set INERTIGRASP_SHARED_MESHES)")
            return SKIP
    elif args.source == "cgal":
        files = cgal_files((k, n), args.workdir)
        if files is None:
            print(f"SKIP: {CGAL_ARCHIVE} is absent (Debian package libcgal-demo)")
            return SKIP
    else:
        written = hostile_files.write_all(os.path.join(args.workdir, "generated"))
        files = shard_of(list(written), (k, n))
        expectations = written

    counts = collections.Counter()
    reasons = collections.Counter()
    failures = []
    start = time.monotonic()
    times = []
    for path in files:
        file_start = time.monotonic()
        outcome, detail, problems = run_one(args.tool, path, expectations.get(path))
        times.append((time.monotonic() - file_start, os.path.basename(path)))
        if problems:
            outcome = "failed"
            failures.append(f"{path}: " + "; ".join(problems))
        counts[outcome] += 1
        if outcome == "refused":
            reasons[detail.split(":")[0]] += 1
        if args.verbose or problems:
            print(f"{outcome:15s} {os.path.basename(path)}: {detail}")
    total = time.monotonic() - start
    print(f"{args.source} shard {k}/{n}: {len(files)} files in {total:.1f} s: " +
          ", ".join(f"{counts[c]} {c}" for c in ("repaired", "accepted as is", "wrapped", "refused", "failed")))
    print("  slowest: " + ", ".join(f"{name} {seconds:.1f} s" for seconds, name in sorted(times, reverse=True)[:3]))
    if reasons:
        print("  refused because: " + ", ".join(f"{c} {r}" for r, c in sorted(reasons.items())))
    if CHECKED["files"]:
        print(f"  contacts on the files' own triangles: {CHECKED['contacts']} contacts of {CHECKED['files']} files, "
              f"worst {CHECKED['worst']:.1e} of the object's size (tolerance {SURFACE_TOLERANCE:g})"
              + (f"; {CHECKED['non-planar polygons']} non-planar polygons measured to their slab"
                 if CHECKED["non-planar polygons"] else "")
              + (f"; {CHECKED['files without an independent reader']} files only assimp reads, not measured"
                 if CHECKED["files without an independent reader"] else ""))
    if failures:
        print("FAILURES:\n" + "\n".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
