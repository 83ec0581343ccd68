"""The Dask driver (python/batch/dask_batch.py) on a LocalCluster with 2
workers: the 10-object dataset of batch_fixtures.py gives byte-identical
per-object files to the single-process `inertigrasp batch`, the same
summary table (seconds aside); a rerun through --scheduler (a cluster
started by the test) skips every object; and a broken mesh added to the manifest is
reported (exit 1, error file) while the others complete; a bad option stops
the driver before any task (exit 2). Run by CTest: batch_dask_test.py TOOL."""
import os
import re
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import batch_fixtures as fx  # noqa: E402

TOOL = sys.argv[1]
DRIVER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python", "batch", "dask_batch.py")
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message, file=sys.stderr)


def h5_files(folder):
    return sorted(f for f in os.listdir(folder) if f.endswith(".h5"))


def without_seconds(summary):
    """The table with the seconds column blanked (wall clock differs)."""
    return re.sub(r" +\d+\.\d\d  (planned|skipped|failed)", r" S  \1", summary)


def main():
    with tempfile.TemporaryDirectory() as folder:
        manifest, rows, note = fx.make_dataset(folder)
        print("dataset:", note)
        one = os.path.join(folder, "out_one")
        r = subprocess.run([TOOL, "batch", manifest, "--out", one, *fx.PLAN_OPTIONS],
                           capture_output=True, text=True, timeout=300)
        check(r.returncode == 0, f"one process: {r.returncode} {r.stderr}")
        reference_summary = r.stdout

        out = os.path.join(folder, "out_dask")
        start = time.monotonic()
        d = subprocess.run([sys.executable, DRIVER, manifest, "--out", out, "--workers", "2", "--tool", TOOL,
                            *fx.PLAN_OPTIONS], capture_output=True, text=True, timeout=600)
        print(f"dask LocalCluster(2): {time.monotonic() - start:.2f} s wall (cluster start included)")
        print(d.stdout)
        check(d.returncode == 0, f"dask: exit {d.returncode}\n{d.stderr}")
        check(d.stderr.count("batch: [") == 10, f"dask progress lines:\n{d.stderr}")
        check(h5_files(out) == h5_files(one) and len(h5_files(one)) == 10, f"dask files {h5_files(out)}")
        for f in h5_files(one):
            if os.path.exists(os.path.join(out, f)):
                check(fx.same_bytes(os.path.join(one, f), os.path.join(out, f)), f"dask: {f} differs (cmp)")
        check(without_seconds(d.stdout) == without_seconds(reference_summary),
              f"dask summary differs:\n{d.stdout}\nvs\n{reference_summary}")

        # The same run again through --scheduler (a cluster started here):
        # everything skipped, the summary read back from the files.
        from dask.distributed import LocalCluster
        with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=None) as cluster:
            d = subprocess.run([sys.executable, DRIVER, manifest, "--out", out, "--scheduler",
                                cluster.scheduler_address, "--tool", TOOL, *fx.PLAN_OPTIONS],
                               capture_output=True, text=True, timeout=600)
        check(cluster.scheduler_address in d.stderr, f"--scheduler not used:\n{d.stderr}")
        check(d.returncode == 0 and "10 objects: 0 planned, 10 skipped" in d.stdout, f"dask rerun:\n{d.stdout}")
        check(without_seconds(d.stdout).replace("skipped", "planned").split("\n")[:11] ==
              without_seconds(reference_summary).split("\n")[:11], f"dask rerun table:\n{d.stdout}")

        fx.write(os.path.join(folder, "meshes", "truncated.off"), "OFF\n3 1 0\n0 0 0\n")
        with open(manifest, "a") as f:
            f.write("meshes/truncated.off\n")
        d = subprocess.run([sys.executable, DRIVER, manifest, "--out", out, "--workers", "2", "--tool", TOOL,
                            *fx.PLAN_OPTIONS], capture_output=True, text=True, timeout=600)
        check(d.returncode == 1, f"dask broken: exit {d.returncode}\n{d.stderr}")
        check("11 objects: 0 planned, 10 skipped (already done), 1 failed" in d.stdout and
              "failed truncated:" in d.stdout, f"dask broken summary:\n{d.stdout}")
        check(os.path.exists(os.path.join(out, "truncated.error.txt")), "dask broken: no truncated.error.txt")

        d = subprocess.run([sys.executable, DRIVER, manifest, "--out", out, "--tool", TOOL, "--metric", "nope"],
                           capture_output=True, text=True, timeout=120)
        check(d.returncode == 2 and "nope" in d.stderr, f"dask bad option: {d.returncode} {d.stderr!r}")
    if failures:
        print(f"{len(failures)} failure(s)", file=sys.stderr)
        sys.exit(1)
    print("batch_dask_test: all checks passed")


if __name__ == "__main__":
    main()
