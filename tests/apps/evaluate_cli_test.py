"""End-to-end checks of `inertigrasp evaluate`: the closed-form values of the
unit-sphere equator grasp (docs/algorithms.md section 4), per-contact mu, the
object-aware metrics with --object, and one-line errors for bad input.
Run by CTest: evaluate_cli_test.py TOOL."""
import json
import math
import os
import subprocess
import sys
import tempfile

TOOL = sys.argv[1]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def evaluate(*args):
    r = subprocess.run([TOOL, "evaluate", *args], capture_output=True, text=True, timeout=300)
    return r, (json.loads(r.stdout) if r.returncode == 0 else None)


def equator(mu=None, radius=1.0):
    contacts = []
    for k in range(3):
        a = 2 * math.pi * k / 3
        p = [radius * math.cos(a), radius * math.sin(a), 0.0]
        c = {"position": p, "normal": [-p[0] / radius, -p[1] / radius, 0.0]}
        if mu is not None:
            c["mu"] = mu
        contacts.append(c)
    return {"contacts": contacts, "center_of_mass": [0, 0, 0]}


with tempfile.TemporaryDirectory() as tmp:
    def write(name, content):
        path = os.path.join(tmp, name)
        with open(path, "w") as f:
            f.write(content if isinstance(content, str) else json.dumps(content))
        return path

    eq = write("eq.json", equator())
    r, j = evaluate(eq, "--closure", "hull-qhull", "--closure", "li-geometric", "--metric", "epsilon-l1/fast",
                    "--metric", "epsilon-l1/qhull", "--metric", "epsilon-linf", "--metric", "gm-isotropy")
    check(r.returncode == 0, f"evaluate failed: {r.stderr}")
    if j:
        check(set(j) >= {"metrics", "closure", "conventions"}, f"top-level keys {sorted(j)}")
        check(set(j["metrics"]) == {"epsilon-l1/fast", "epsilon-l1/qhull", "epsilon-linf", "gm-isotropy"},
              f"metrics {sorted(j['metrics'])}")
        for metric in ("epsilon-l1/fast", "epsilon-l1/qhull"):
            check(abs(j["metrics"][metric]["value"] - 0.275925) < 5e-7, f"{metric} {j['metrics'][metric]}")
        check(abs(j["metrics"]["epsilon-linf"]["value"] - 0.670820) < 5e-7, "Q_inf")
        check(abs(j["metrics"]["gm-isotropy"]["value"] - 0.707107) < 5e-7, "isotropy")
        check(all(j["closure"][t]["force_closure"] is True for t in ("hull-qhull", "li-geometric")), "closure")
        conv = j["conventions"]
        check(conv["mu"] == 0.5 and conv["edges"] == 8 and conv["cone"] == "inscribed" and conv["rho"] == 1.0,
              f"conventions {conv}")
        check(all(m["seconds"] >= 0 for m in j["metrics"].values()), "seconds")

    # mu = 0 on every contact: frictionless three-contact grasps are never force closure.
    r, j = evaluate(write("eq0.json", equator(mu=0.0)), "--closure", "lp-margin", "--metric", "epsilon-l1/fast")
    check(j is not None and j["closure"]["lp-margin"]["force_closure"] is False, f"mu=0: {r.stdout} {r.stderr}")
    check(j is not None and (j["metrics"]["epsilon-l1/fast"]["value"] in (0, 0.0, None)), "mu=0 epsilon")

    # Naming one family runs only it; a test that did not decide gives null,
    # as a metric that did not decide does.
    r, j = evaluate(eq, "--metric", "epsilon-l1/fast")
    check(j is not None and j["closure"] == {} and list(j["metrics"]) == ["epsilon-l1/fast"],
          f"only --metric: {r.stdout}")
    r, j = evaluate(eq, "--closure", "nguyen-antipodal")
    check(j is not None and j["metrics"] == {}, f"only --closure: {r.stdout}")
    if j:
        c = j["closure"]["nguyen-antipodal"]  # two-contact test, three contacts given
        check(c["status"] == "not-applicable" and c["force_closure"] is None, f"not applicable: {c}")

    # All registered tests and metrics by default; --repeat gives medians.
    r, j = evaluate(eq, "--repeat", "3")
    check(j is not None and len(j["closure"]) >= 6 and len(j["metrics"]) >= 10, "defaults list every member")

    # --object: an OFF unit sphere-like octahedron is enough for object-aware metrics and size policies.
    octa = write("octa.off", "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
                 "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n")
    r, j = evaluate(eq, "--object", octa, "--metric", "tws-ellipsoid", "--metric", "stability-border",
                    "--rho", "max-radius")
    check(r.returncode == 0, f"--object failed: {r.stderr}")
    if j:
        check(j["conventions"]["rho_policy"] == "max-radius" and abs(j["conventions"]["rho"] - 1.0) < 1e-12,
              f"rho {j['conventions']}")
        check(j["metrics"]["tws-ellipsoid"]["status"] == "decided", f"tws {j['metrics']['tws-ellipsoid']}")
        check(j["metrics"]["stability-border"]["status"] == "decided", "stability-border")

    # Bad input: one line naming the problem, non-zero exit.
    for name, content, extra in (("bad.json", "{not json", []), ("nocontacts.json", {"x": 1}, []),
                                 ("shortvec.json", {"contacts": [{"position": [1, 2], "normal": [0, 0, 1]}]}, []),
                                 ("eq.json", equator(), ["--metric", "no-such-metric"]),
                                 ("eq.json", equator(), ["--rho", "bbox-median"]),
                                 ("eq.json", equator(), ["--rho", "-2"])):
        r, _ = evaluate(write(name, content), *extra)
        lines = [l for l in r.stderr.splitlines() if l.strip()]
        check(r.returncode != 0 and len(lines) == 1, f"{name} {extra}: exit {r.returncode}, stderr {r.stderr!r}")

    # A zero normal is a status with a reason, not a crash; NaN is not JSON and is refused as such.
    zero = equator()
    zero["contacts"][0]["normal"] = [0, 0, 0]
    r, j = evaluate(write("zero.json", zero), "--closure", "lp-margin", "--metric", "epsilon-l1/fast")
    check(j is not None and j["closure"]["lp-margin"]["status"] == "degenerate-input"
          and j["metrics"]["epsilon-l1/fast"]["status"] == "degenerate-input"
          and j["metrics"]["epsilon-l1/fast"]["value"] is None, f"zero normal: {r.stdout[:400]} {r.stderr}")
    nan = json.dumps(equator()).replace("-1.0, -0.0", "NaN, -0.0", 1)
    r, _ = evaluate(write("nan.json", nan))
    check(r.returncode != 0 and "nan.json" in r.stderr, f"NaN in JSON: {r.stderr!r}")

if failures:
    print("\n".join(failures))
    print(f"0 passed, {len(failures)} failed")
    sys.exit(1)
print("evaluate CLI: all checks passed")
