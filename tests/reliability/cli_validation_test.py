#!/usr/bin/env python3
"""Every bad option of inspect, evaluate and plan (docs/reliability.md,
"Validation and determinism"): the tool exits 2 with exactly one stderr line
`inertigrasp: ...` that names the option (or the input) and says what is
accepted. A good value of each option is run too, so a validator that
rejects everything would fail here.

    cli_validation_test.py TOOL
"""
import json
import os
import subprocess
import sys
import tempfile

tool = sys.argv[1]
failures = []


def run(*args):
    return subprocess.run([tool, *args], capture_output=True, text=True, timeout=120)


def expect_refused(name, args, must_contain):
    """Exit 2, one line, naming `must_contain` (all of them, case-insensitive)."""
    r = run(*args)
    lines = r.stderr.strip().splitlines()
    if r.returncode != 2:
        failures.append(f"{name}: exit {r.returncode} (expected 2); stderr {r.stderr.strip()[:300]!r}")
        return
    if len(lines) != 1 or not lines[0].startswith("inertigrasp: "):
        failures.append(f"{name}: stderr is not one 'inertigrasp: ' line: {r.stderr!r}")
        return
    for needle in must_contain:
        if needle.lower() not in lines[0].lower():
            failures.append(f"{name}: message lacks {needle!r}: {lines[0]!r}")


def expect_ok(name, args):
    r = run(*args)
    if r.returncode != 0:
        failures.append(f"{name}: a good value was refused: exit {r.returncode}, {r.stderr.strip()[:300]!r}")


BOX = ["OFF", "8 12 0"] + [f"{0.03 * (1 if i & 1 else -1)} {0.05 * (1 if i & 2 else -1)} {0.04 * (1 if i & 4 else -1)}"
                           for i in range(8)]
BOX += [f"3 {a} {b} {c}" for a, b, c in [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
                                          (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]]

with tempfile.TemporaryDirectory() as tmp:
    box = os.path.join(tmp, "box.off")
    with open(box, "w") as f:
        f.write("\n".join(BOX) + "\n")
    good_contacts = {"contacts": [{"position": [0.03, 0.0, 0.0], "normal": [-1, 0, 0]},
                                  {"position": [-0.03, 0.01, 0.0], "normal": [1, 0, 0]},
                                  {"position": [-0.03, -0.01, 0.0], "normal": [1, 0, 0]}]}

    def contacts_file(name, data, raw=None):
        path = os.path.join(tmp, name)
        with open(path, "w") as f:
            f.write(raw if raw is not None else json.dumps(data))
        return path

    contacts = contacts_file("contacts.json", good_contacts)

    # --- numbers: NaN, inf, out of range, not a number ---
    number_cases = {
        "inspect": [("--scale", ["0", "-1", "nan", "inf", "abc"], "0.5"),
                    ("--longest-side", ["0", "-0.1", "nan", "1e999"], "0.12"),
                    ("--density", ["0", "-5", "nan"], "1000"),
                    ("--mass", ["0", "nan", "-1"], "0.3")],
        "plan": [("--scale", ["0", "-2", "nan", "inf"], "1.5"),
                 ("--longest-side", ["0", "nan", "-inf"], "0.1"),
                 ("--mu", ["-0.1", "nan", "inf", "x"], "0.3"),
                 ("--edges", ["2", "0", "-8", "4097", "8.5", "x"], "6"),
                 ("--rho", ["0", "-1", "nan", "inf", "1e999", "x"], "0.05"),
                 ("--grasps", ["-1", "1.5", "x"], "3"),
                 ("--budget", ["-1", "1000000000000", "x"], "50"),
                 ("--seed", ["-1", "x", "99999999999999999999999"], "18446744073709551615"),
                 ("--threads", ["-1", "100000", "x"], "1"),
                 ("--table-height", ["nan", "inf", "x"], "-0.04"),
                 ("--refine-evaluations", ["0", "-3", "1000000"], "5"),
                 ("--refine-grasps", ["0", "-1"], "1"),
                 ("--glb-grasps", ["0"], "1")],
        "evaluate": [("--mu", ["-1", "nan"], "0.2"),
                     ("--edges", ["2", "100000", "x"], "4"),
                     ("--rho", ["0", "-0.1", "nan", "abc"], "0.05"),
                     ("--object-scale", ["0", "nan"], "1"),
                     ("--repeat", ["0", "-1", "x"], "2")],
    }
    base = {"inspect": [box], "plan": [box, "--budget", "40", "--quiet"], "evaluate": [contacts]}
    for command, options in number_cases.items():
        for option, bad_values, good in options:
            extra = ["--refine"] if option.startswith("--refine") else []
            if command == "evaluate" and option == "--object-scale":
                extra = ["--object", box]
            if command == "plan" and option == "--glb-grasps":
                extra = ["--glb", os.path.join(tmp, "g.glb")]
            args = base[command]
            if option == "--budget":
                args = [box, "--quiet"]
            for value in bad_values:
                expect_refused(f"{command} {option} {value}", [command, *args, *extra, option, value],
                               [option])
                # The message must also say what would be accepted.
                r = run(command, *args, *extra, option, value)
                if r.returncode == 2 and "accepted" not in r.stderr and "must" not in r.stderr:
                    failures.append(f"{command} {option} {value}: message does not say what is accepted: "
                                    f"{r.stderr.strip()!r}")
            expect_ok(f"{command} {option} {good}", [command, *args, *extra, option, good])

    # --- names: unknown ids list the known ones ---
    for command, option, known_example in [("plan", "--generator", "inertia"), ("plan", "--metric", "epsilon-l1/fast"),
                                           ("plan", "--closure", "lp-margin"), ("plan", "--report-metric", "q"),
                                           ("plan", "--gripper", "parallel-jaw"),
                                           ("evaluate", "--metric", "epsilon-l1/fast"),
                                           ("evaluate", "--closure", "lp-margin"), ("evaluate", "--cone", "inscribed"),
                                           ("inspect", "--method", "mirtich"), ("inspect", "--wrap", "never")]:
        extra = ["--refine"] if option == "--refine-method" else []
        expect_refused(f"{command} {option} unknown", [command, *base[command], *extra, option, "no-such-id"],
                       ["no-such-id" if option not in ("--cone", "--method", "--wrap") else option])
    expect_refused("plan --refine-method", ["plan", box, "--refine", "--refine-method", "simplex"],
                   ["simplex", "cobyla"])
    expect_refused("plan unknown option", ["plan", box, "--no-such-option"], ["--no-such-option"])
    expect_refused("plan no mesh", ["plan"], ["MESH"])
    expect_refused("inspect --density with --mass", ["inspect", box, "--density", "2", "--mass", "1"],
                   ["--density", "--mass"])
    expect_refused("evaluate --rho policy without --object", ["evaluate", contacts, "--rho", "gyration"],
                   ["--rho", "--object"])

    # --- obstacle poses: not rigid, NaN, wrong count, more poses than obstacles ---
    obstacle = os.path.join(tmp, "obstacle.off")
    with open(obstacle, "w") as f:
        f.write("\n".join(BOX) + "\n")
    for name, pose in [("two numbers", "1,2"), ("NaN", "0,0,nan"), ("inf", "inf,0,0"),
                       ("zero quaternion", "0,0,0.2,0,0,0,0"), ("quaternion of length 2", "0,0,0.2,2,0,0,0"),
                       ("five numbers", "0,0,0,1,0"), ("text", "up,down,left")]:
        expect_refused(f"plan --obstacle-pose {name}", ["plan", box, "--obstacle", obstacle, "--obstacle-pose", pose],
                       ["--obstacle-pose"])
    expect_ok("plan --obstacle-pose good", ["plan", box, "--budget", "40", "--quiet", "--obstacle", obstacle,
                                            "--obstacle-pose", "0,0,0.3,0.7071068,0,0.7071068,0"])
    expect_refused("plan --obstacle-pose without --obstacle", ["plan", box, "--obstacle-pose", "0,0,1"],
                   ["--obstacle-pose", "--obstacle"])
    expect_refused("plan --obstacle missing file", ["plan", box, "--obstacle", os.path.join(tmp, "nope.off")],
                   ["nope.off"])

    # --- a gripper too small for its own fingertips, from a JSON file ---
    gripper_dir = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "planner", "grippers")
    paper = None
    for name in sorted(os.listdir(gripper_dir)) if os.path.isdir(gripper_dir) else []:
        if name.endswith(".json"):
            with open(os.path.join(gripper_dir, name)) as f:
                paper = json.load(f)
            break
    if paper is None:
        failures.append(f"no gripper JSON found under {gripper_dir}")
    else:
        def numeric_keys(d, prefix=""):
            for k, v in d.items():
                if isinstance(v, bool):
                    continue
                if isinstance(v, (int, float)):
                    yield prefix + k, v
                elif isinstance(v, dict):
                    yield from numeric_keys(v, prefix + k + ".")

        def with_value(d, dotted, value):
            d = json.loads(json.dumps(d))
            node = d
            *path, last = dotted.split(".")
            for k in path:
                node = node[k]
            node[last] = value
            return d

        # Fingertips wider than the opening: a gripper too small for its own fingertips.
        small = os.path.join(tmp, "small_gripper.json")
        with open(small, "w") as f:
            json.dump(with_value(paper, "fingertip_radius", paper["max_opening"]), f)
        expect_refused("gripper too small for its fingertips", ["plan", box, "--gripper", small],
                       ["small_gripper.json", "max_opening", "fingertip_radius"])
        for key, value in numeric_keys(paper):
            for bad in (-1.0, float("nan")) if value > 0 else (float("nan"),):
                bad_file = os.path.join(tmp, "bad_gripper.json")
                with open(bad_file, "w") as f:
                    f.write(json.dumps(with_value(paper, key, bad)).replace("NaN", "NaN"))
                r = run("plan", box, "--budget", "20", "--quiet", "--gripper", bad_file)
                lines = r.stderr.strip().splitlines()
                # A negative count or length may be legal for a few keys
                # (offsets); NaN never is.
                if r.returncode == 0 and bad != bad:
                    failures.append(f"gripper {key} = NaN accepted")
                elif r.returncode not in (0, 2) or (r.returncode == 2 and len(lines) != 1):
                    failures.append(f"gripper {key} = {bad}: exit {r.returncode}, {r.stderr.strip()[:300]!r}")
                elif r.returncode == 2 and key.split(".")[-1] not in lines[0]:
                    failures.append(f"gripper {key} = {bad}: message does not name the key: {lines[0]!r}")

    # --- contact files: NaN, zero normal, negative mu, unknown model, none ---
    c = good_contacts["contacts"]
    contact_cases = {
        "NaN position": (None, '{"contacts": [{"position": [NaN, 0, 0], "normal": [1, 0, 0]}]}'),
        "unknown model": ({"contacts": [dict(c[0], model="sticky")] + c[1:]}, None),
        "position of two numbers": ({"contacts": [dict(c[0], position=[1, 2])] + c[1:]}, None),
        "no contacts key": ({"points": []}, None),
        "not JSON": (None, "{contacts: oops"),
        "NaN centre of mass": (None, json.dumps(good_contacts)[:-1] + ', "center_of_mass": [0, NaN, 0]}'),
    }
    for i, (name, (data, raw)) in enumerate(contact_cases.items()):
        path = contacts_file(f"bad_contacts_{i}.json", data, raw)
        expect_refused(f"evaluate contacts: {name}", ["evaluate", path], [os.path.basename(path)])

    # Unusable contact VALUES (zero normal, negative mu) are not bad options:
    # evaluate scores grasps from any planner and reports them per metric and
    # test as degenerate input (docs/cli.md; tests/apps/evaluate_cli_test.py).
    for name, contact in [("zero normal", dict(c[0], normal=[0, 0, 0])), ("negative mu", dict(c[0], mu=-0.5)),
                          ("negative torsional mu", dict(c[0], model="soft", torsional_mu=-1))]:
        path = contacts_file("degenerate.json", {"contacts": [contact] + c[1:]})
        r = run("evaluate", path, "--closure", "lp-margin", "--metric", "epsilon-l1/fast")
        try:
            j = json.loads(r.stdout) if r.returncode == 0 else None
        except json.JSONDecodeError:
            j = None
        if j is None or j["closure"]["lp-margin"]["status"] != "degenerate-input" or \
                j["metrics"]["epsilon-l1/fast"]["value"] is not None:
            failures.append(f"evaluate {name}: expected exit 0 with degenerate-input statuses, got exit "
                            f"{r.returncode}: {r.stdout[:300]!r} {r.stderr[:300]!r}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("every bad option refused with one line naming it")
