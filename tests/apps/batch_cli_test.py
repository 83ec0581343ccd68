"""End-to-end checks of `inertigrasp batch` on a 10-object dataset
(batch_fixtures.py):
- one process (--jobs 2), then --shard 0/3, 1/3, 2/3 into another folder,
  then a JSON-lines manifest of the same objects with 2 planner threads
  per object: byte-identical files;
  a second one-process run into a third folder a second later: identical
  too (no time stamps);
- the HDF5 layout (h5py): transforms N x 4 x 4 rigid, contacts/normals
  N x k x 3 (unit normals), the options and version as attributes, no
  absolute path anywhere in the file; values equal `inertigrasp plan --json`
  (transforms, ranking and report qualities, contacts) and mass properties
  equal `inertigrasp inspect --json` on the same object and options;
- an interrupted run (the process group killed after the first file)
  leaves only complete files, and the resumed run skips them and ends
  identical;
- a planning child killed by SIGABRT (as by a crashing reader): that
  object fails, the others complete, a rerun plans it;
- a manifest with a truncated OFF and a missing file: both reported
  (error files, summary, exit status 1), the others complete; a rerun
  skips the good ones and retries the failed ones;
- bad --shard values, --only out of range, bad manifests: exit 2 and a
  one-line message.
Run by CTest: batch_cli_test.py TOOL."""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import batch_fixtures as fx  # noqa: E402

TOOL = sys.argv[1]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message, file=sys.stderr)


def run(*args, timeout=300):
    return subprocess.run([TOOL, *args], capture_output=True, text=True, timeout=timeout)


def batch(manifest, out, *extra):
    return run("batch", manifest, "--out", out, *fx.PLAN_OPTIONS, *extra)


def h5_files(folder):
    return sorted(f for f in os.listdir(folder) if f.endswith(".h5"))


def compare_folders(reference, other, label):
    ref, got = h5_files(reference), h5_files(other)
    check(ref == got, f"{label}: files {got} != {ref}")
    for f in set(ref) & set(got):
        check(fx.same_bytes(os.path.join(reference, f), os.path.join(other, f)), f"{label}: {f} differs (cmp)")
    leftovers = [f for f in os.listdir(other) if f.endswith(".partial")]
    check(not leftovers, f"{label}: temporary files left: {leftovers}")


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def check_layout(path, row, folder):
    with h5py.File(path, "r") as f:
        X = f["grasps/transforms"][()]
        n = X.shape[0]
        check(X.ndim == 3 and X.shape[1:] == (4, 4), f"{path}: transforms shape {X.shape}")
        check(n == 5, f"{path}: {n} grasps (expected 5, --grasps 5)")
        for i in range(n):
            R = X[i, :3, :3]
            check(np.allclose(R.T @ R, np.eye(3), atol=1e-9) and abs(np.linalg.det(R) - 1) < 1e-9,
                  f"{path}: transform {i} is not a rotation")
            check(np.array_equal(X[i, 3], [0, 0, 0, 1]), f"{path}: transform {i} last row {X[i, 3]}")
        c, nrm = f["grasps/contacts"][()], f["grasps/normals"][()]
        check(c.shape == (n, 3, 3) and nrm.shape == (n, 3, 3), f"{path}: contacts {c.shape}, normals {nrm.shape}")
        check(np.allclose(np.linalg.norm(nrm, axis=2), 1.0, atol=1e-9), f"{path}: normals not unit")
        q = f["grasps/qualities/epsilon-l1/fast"][()]
        check(q.shape == (n,) and np.all(q > 0) and np.all(np.diff(q) <= 0), f"{path}: ranking qualities {q}")
        check("epsilon-linf" in f["grasps/qualities"], f"{path}: no report metric epsilon-linf")
        check(text(f["grasps"].attrs["ranking_metric"]) == "epsilon-l1/fast", f"{path}: ranking_metric")
        attrs = {k: text(v) for k, v in f.attrs.items()}
        for key, expected in [("format", "inertigrasp-grasps"), ("generator", "inertia"), ("budget", "300"),
                              ("max_grasps", "5"), ("report_metrics", "epsilon-linf"), ("seed", "0"),
                              ("gripper", "two-finger-three-contact"), ("inertigrasp_version", "0.1.0")]:
            check(attrs.get(key) == expected, f"{path}: attribute {key} = {attrs.get(key)} (expected {expected})")
        check(text(f["object/file"][()]) == row["file"], f"{path}: object/file {f['object/file'][()]}")
        gripper = json.loads(text(f["gripper/configuration"][()]))
        check(text(f["gripper/type"][()]) == "two-finger-three-contact" and gripper.get("fingertip_radius") == 0.008,
              f"{path}: gripper {gripper}")
        check(f["object/inertia"].shape == (3, 3) and f["object/com"].shape == (3,), f"{path}: object shapes")
        if "mass" in row:
            check(abs(f["object/mass"][()] - float(row["mass"])) < 1e-12, f"{path}: mass {f['object/mass'][()]}")
    with open(path, "rb") as raw:
        data = raw.read()
    for absolute in {folder, os.path.realpath(folder), "/tmp", "/work"}:
        check(absolute.encode() not in data, f"{path}: contains the absolute path {absolute}")


def check_against_plan(folder, out, row, name):
    """The batch file against `plan --json` and `inspect --json` on the same object and options."""
    mesh = os.path.join(folder, row["file"])
    scale = ["--scale", row["scale"]] if "scale" in row else []
    scale += ["--longest-side", row["longest_side"]] if "longest_side" in row else []
    plan_json = os.path.join(folder, name + ".plan.json")
    r = run("plan", mesh, *scale, *fx.PLAN_OPTIONS, "--threads", "1", "--quiet", "--json", plan_json)
    check(r.returncode == 0, f"plan {name}: {r.stderr}")
    if r.returncode != 0:
        return
    with open(plan_json) as f:
        plan = json.load(f)
    mass = ["--density", row["density"]] if "density" in row else []
    mass += ["--mass", row["mass"]] if "mass" in row else []
    r = run("inspect", mesh, *scale, *mass, "--json")
    check(r.returncode == 0, f"inspect {name}: {r.stderr}")
    inspect = json.loads(r.stdout)
    with h5py.File(os.path.join(out, name + ".h5"), "r") as f:
        grasps = plan["grasps"]
        check(len(grasps) == f["grasps/transforms"].shape[0], f"{name}: {len(grasps)} plan grasps")
        for i, g in enumerate(grasps):
            check(np.allclose(f["grasps/transforms"][i], np.array(g["X_OG"]), rtol=0, atol=1e-12),
                  f"{name}: transform {i} differs from plan --json")
            check(abs(f["grasps/qualities/epsilon-l1/fast"][i] - g["score"]) <= 1e-12 * max(1, abs(g["score"])),
                  f"{name}: quality {i} {f['grasps/qualities/epsilon-l1/fast'][i]} != {g['score']}")
            linf = g["metrics"].get("epsilon-linf")
            stored = f["grasps/qualities/epsilon-linf"][i]
            check((linf is None and np.isnan(stored)) or (linf is not None and abs(stored - linf) <= 1e-12),
                  f"{name}: epsilon-linf {i} {stored} != {linf}")
            for j, c in enumerate(g["contacts"]):
                check(np.allclose(f["grasps/contacts"][i, j], c["position"], rtol=0, atol=1e-12) and
                      np.allclose(f["grasps/normals"][i, j], c["normal"], rtol=0, atol=1e-12),
                      f"{name}: contact {i}.{j} differs from plan --json")
        check(f["grasps/candidate"][()].tolist() == [g["candidate"] for g in grasps], f"{name}: candidates")
        check(f["object/facets"][()] == plan["object"]["facets"], f"{name}: facets")
        check(abs(f["object/scale"][()] - plan["object"]["scale"]) <= 1e-15, f"{name}: scale")
        check(abs(f["object/mass"][()] - inspect["mass"]) <= 1e-12 * inspect["mass"], f"{name}: mass vs inspect")
        check(np.allclose(f["object/com"][()], inspect["center_of_mass"], rtol=0, atol=1e-12), f"{name}: com")
        check(np.allclose(f["object/inertia"][()], np.array(inspect["inertia"]), rtol=1e-12, atol=1e-18),
              f"{name}: inertia vs inspect")


def interrupted_run(manifest, out, reference):
    """Kills the batch's process group once the first file is complete."""
    proc = subprocess.Popen([TOOL, "batch", manifest, "--out", out, *fx.PLAN_OPTIONS],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        if os.path.isdir(out) and h5_files(out):
            break
        time.sleep(0.005)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    time.sleep(0.2)  # the killed children are gone (same group)
    done = h5_files(out)
    print(f"interrupt: killed with {len(done)} of {len(h5_files(reference))} files complete")
    check(0 < len(done) < len(h5_files(reference)), f"interrupt: {len(done)} files after the kill (not mid-batch)")
    for f in done:  # whatever exists under the final name is complete
        check(fx.same_bytes(os.path.join(out, f), os.path.join(reference, f)), f"interrupt: {f} incomplete/differs")
    r = batch(manifest, out)
    check(r.returncode == 0, f"resume: exit {r.returncode}: {r.stderr}")
    check(f"{len(done)} skipped" in r.stdout, f"resume: expected {len(done)} skipped in\n{r.stdout}")
    compare_folders(reference, out, "interrupted + resumed")


def children_of(pid):
    kids = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                kids.append(int(entry))
    return kids


def crashed_child(manifest, out, reference):
    """SIGABRT to the planning child of one object (what a crashing mesh
    reader does): that object fails, the batch goes on, a rerun completes it."""
    proc = subprocess.Popen([TOOL, "batch", manifest, "--out", out, *fx.PLAN_OPTIONS],
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    # Once the first file is complete, the next new child (--jobs 1: one at a
    # time) has just started its object: kill that one.
    deadline, victim, seen = time.monotonic() + 60, None, None
    while victim is None and time.monotonic() < deadline and proc.poll() is None:
        kids = set(children_of(proc.pid))
        if seen is None and os.path.isdir(out) and h5_files(out):
            seen = kids
        elif seen is not None and kids - seen:
            victim = min(kids - seen)
            os.kill(victim, signal.SIGABRT)
        time.sleep(0.002)
    stdout, _ = proc.communicate(timeout=300)
    check(victim is not None, "crash: found no planning child to kill")
    check(proc.returncode == 1 and stdout.count("crashed (signal 6") == 1, f"crash: exit {proc.returncode}\n{stdout}")
    check(len(h5_files(out)) == 9, f"crash: {len(h5_files(out))} files (expected the 9 others)")
    r = batch(manifest, out)
    check(r.returncode == 0 and "1 planned, 9 skipped" in r.stdout, f"crash rerun: {r.returncode}\n{r.stdout}")
    compare_folders(reference, out, "crashed child + rerun")
    check(not [f for f in os.listdir(out) if f.endswith(".error.txt")], "crash rerun: error files left")


def broken_objects(folder):
    manifest = os.path.join(folder, "broken.jsonl")
    fx.write(os.path.join(folder, "meshes", "truncated.off"), "OFF\n3 1 0\n0 0 0\n")
    with open(manifest, "w") as f:
        f.write('{"file": "meshes/box_a.off", "longest_side": 0.1, "density": 500}\n')
        f.write('{"file": "meshes/truncated.off"}\n')
        f.write('{"file": "meshes/does_not_exist.off"}\n')
        f.write('{"file": "meshes/hex.off", "density": 1200}\n')
    out = os.path.join(folder, "out_broken")
    r = batch(manifest, out, "--jobs", "2")
    check(r.returncode == 1, f"broken: exit {r.returncode} (expected 1): {r.stderr}")
    check(h5_files(out) == ["box_a.h5", "hex.h5"], f"broken: files {h5_files(out)}")
    for name in ("truncated", "does_not_exist"):
        path = os.path.join(out, name + ".error.txt")
        check(os.path.exists(path), f"broken: no {name}.error.txt")
        if os.path.exists(path):
            with open(path) as f:
                message = f.read()
            check(name in message and message.count("\n") == 1, f"broken: {name}.error.txt is {message!r}")
        check(f"failed {name}:" in r.stdout, f"broken: summary does not name {name}:\n{r.stdout}")
    check("4 objects: 2 planned, 0 skipped (already done), 2 failed" in r.stdout, f"broken summary:\n{r.stdout}")
    r = batch(manifest, out)
    check(r.returncode == 1 and "0 planned, 2 skipped (already done), 2 failed" in r.stdout,
          f"broken rerun: exit {r.returncode}\n{r.stdout}")
    # A file under a final name that is not a grasp file is reported, not overwritten.
    fx.write(os.path.join(out, "hex.h5"), "not HDF5\n")
    r = batch(manifest, out)
    check(r.returncode == 1 and "failed hex:" in r.stdout and "not a grasp file" in r.stdout,
          f"foreign hex.h5: exit {r.returncode}\n{r.stdout}")


def bad_inputs(manifest, folder):
    out = os.path.join(folder, "out_bad")
    for shard in ["3/3", "-1/3", "a/b", "1/0", "1", "0/3/4", "", "1/ 3"]:
        r = run("batch", manifest, "--out", out, "--shard", shard)
        check(r.returncode == 2 and "--shard" in r.stderr and r.stderr.count("\n") == 1,
              f"--shard {shard!r}: exit {r.returncode}, {r.stderr!r}")
    r = run("batch", manifest, "--out", out, "--only", "10")
    check(r.returncode == 2 and "--only 10" in r.stderr, f"--only 10: {r.returncode} {r.stderr!r}")
    r = run("batch", manifest, "--out", out, "--only", "1", "--shard", "1/2")
    check(r.returncode == 2, f"--only with --shard: {r.returncode} {r.stderr!r}")
    r = run("batch", manifest, "--out", out, "--metric", "no-such-metric")
    check(r.returncode == 2 and "no-such-metric" in r.stderr, f"bad metric: {r.returncode} {r.stderr!r}")
    cases = {
        "dup.tsv": ("file\tname\nmeshes/box_a.off\tx\nmeshes/hex.off\tx\n", "already used on line 2"),
        "column.tsv": ("file\tsize\nmeshes/box_a.off\t3\n", "unknown column 'size'"),
        "value.jsonl": ('{"file": "meshes/box_a.off", "density": -1}\n', "density '-1'"),
        "both.jsonl": ('{"file": "meshes/box_a.off", "mass": 1, "density": 2}\n', "both mass and density"),
        "name.jsonl": ('{"file": "meshes/box_a.off", "name": "../up"}\n', "name '../up'"),
        "empty.tsv": ("# nothing\n", "no objects"),
    }
    for filename, (content, expected) in cases.items():
        path = fx.write(os.path.join(folder, filename), content)
        r = run("batch", path, "--out", out)
        check(r.returncode == 2 and expected in r.stderr, f"manifest {filename}: {r.returncode} {r.stderr!r}")
    check(not os.path.exists(out) or not h5_files(out), "bad inputs wrote files")


def simulated_objects(manifest, rows, names, folder, plain):
    """--simulate 2: physics_success (0/1) and slips for the best 2 grasps of
    each object, NaN for the rest; every other dataset as without it; the
    box with density 500 simulated at that density."""
    out = os.path.join(folder, "out_simulated")
    r = batch(manifest, out, "--simulate", "2", "--only", "0")
    check(r.returncode == 0, f"--simulate: exit {r.returncode}: {r.stderr}")
    if r.returncode != 0:
        return
    path = os.path.join(out, names[0] + ".h5")
    with h5py.File(path, "r") as f, h5py.File(os.path.join(plain, names[0] + ".h5"), "r") as g:
        success = f["grasps/qualities/physics_success"][()]
        slip = f["grasps/physics/slip_translation"][()]
        check(success.shape == (5,) and set(success[:2]) <= {0.0, 1.0} and np.all(np.isnan(success[2:])),
              f"{path}: physics_success {success}")
        check(np.all(slip[:2] >= 0) and np.all(np.isnan(slip[2:])), f"{path}: slip_translation {slip}")
        check(np.array_equal(f["grasps/transforms"][()], g["grasps/transforms"][()]),
              f"{path}: --simulate changed the grasps")
        check(text(f.attrs["simulate_grasps"]) == "2", f"{path}: simulate_grasps attribute")
        check("physics_success" not in g["grasps/qualities"], "a file without --simulate has physics_success")


def main():
    with tempfile.TemporaryDirectory() as folder:
        manifest, rows, note = fx.make_dataset(folder)
        print("dataset:", note)
        names = fx.names(rows)
        one = os.path.join(folder, "out_one")
        start = time.monotonic()
        r = batch(manifest, one, "--jobs", "2")
        print(f"one process, --jobs 2: {time.monotonic() - start:.2f} s wall")
        check(r.returncode == 0, f"one process: exit {r.returncode}: {r.stderr}")
        check(h5_files(one) == sorted(n + ".h5" for n in names), f"one process: {h5_files(one)}")
        check("10 objects: 10 planned, 0 skipped" in r.stdout, f"summary:\n{r.stdout}")
        check(r.stderr.count("batch: [") == 10, f"progress lines:\n{r.stderr}")
        print(r.stdout)

        sharded = os.path.join(folder, "out_sharded")
        for i in range(3):
            r = batch(manifest, sharded, "--shard", f"{i}/3")
            expected = len(range(i, 10, 3))
            check(r.returncode == 0 and f"{expected} objects: {expected} planned" in r.stdout,
                  f"shard {i}/3: exit {r.returncode}\n{r.stdout}{r.stderr}")
        compare_folders(one, sharded, "--shard i/3")

        jsonl = os.path.join(folder, "manifest.jsonl")
        with open(jsonl, "w") as f:
            for row in rows:
                f.write(json.dumps({k: (float(v) if k != "file" and k != "name" else v) for k, v in row.items()}) + "\n")
        time.sleep(1.1)  # a time stamp, if any were written, would now differ
        again = os.path.join(folder, "out_jsonl")
        r = batch(jsonl, again, "--jobs", "1", "--threads-per-object", "2")
        check(r.returncode == 0, f"JSON lines: exit {r.returncode}: {r.stderr}")
        compare_folders(one, again, "JSON-lines manifest, a second later, --jobs 1, 2 threads per object")

        for row, name in zip(rows, names):
            check_layout(os.path.join(one, name + ".h5"), row, folder)
        for k in (0, 2, 5):
            check_against_plan(folder, one, rows[k], names[k])

        simulated_objects(manifest, rows, names, folder, one)
        interrupted_run(manifest, os.path.join(folder, "out_interrupted"), one)
        crashed_child(manifest, os.path.join(folder, "out_crash"), one)
        broken_objects(folder)
        bad_inputs(manifest, folder)
    if failures:
        print(f"{len(failures)} failure(s)", file=sys.stderr)
        sys.exit(1)
    print("batch_cli_test: all checks passed")


if __name__ == "__main__":
    main()
